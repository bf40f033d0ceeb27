/**
 * @file rs_gas.h
 * @brief Ring-pack gas network: cylinder -> gap 1 -> chamber 1 -> gap 2 ->
 *        ... -> chamber n -> gap n+1 -> crankcase (study Eqs. 15-16).
 *
 * Nodes: 0 = cylinder (pressure given as a function of crank angle, gas
 * leaving it at t_up_k), 1..n = inter-ring chambers (states), n+1 =
 * crankcase (constant p_down_pa, t_down_k).  Gap g (1..n+1) connects node
 * g-1 to node g; its mass flow mdot_g [kg/s] is positive downward (from g-1
 * to g) and given by model/engine/rw_gas (isentropic orifice, choked or not,
 * direction by sign, Cd*A = cd_area_m2[g-1]).
 *
 * Chamber models:
 *  - RS_CHAMBER_ISOTHERMAL (the study's Eq. 16): state m_i; p_i = m_i R T_i / V_i
 *    at the fixed T_i, so dp_i/dt = R T_i / V_i (mdot_i - mdot_{i+1}).
 *  - RS_CHAMBER_ADIABATIC: states m_i and E_i = m_i c_v T_i (no wall heat
 *    transfer); dE_i/dt = c_p (T_u,i mdot_i - T_u,i+1 mdot_{i+1}) with T_u the
 *    upstream temperature of each gap; p_i = (k-1) E_i / V_i.
 *
 * Integrator: TR-BDF2 (Bank et al. 1985) in the ESDIRK form of Hosea and
 * Shampine (Appl. Numer. Math. 20, 1996): L-stable, 2nd order, with the
 * embedded 3rd-order error estimate filtered by (I - d h J)^-1; Newton with
 * a finite-difference Jacobian, adaptive steps (elementary controller,
 * exponent 1/3).  Masses are updated as y1 = y0 + h sum_j b_j f(Y_j) with the
 * same stage flows that are accumulated per gap, so the mass balance of every
 * chamber and of the whole pack holds to rounding (docs/GAS.md).
 *
 * Independent variable: crank angle [deg]; d/dtheta = d/dt / (6 speed_rpm).
 *
 * Ownership: rs_gas_net_t is plain values plus a borrowed pressure callback;
 * rs_gas_result_t owns malloc'd arrays (rs_gas_result_free).  Reentrant.
 */
#ifndef RS_GAS_H
#define RS_GAS_H

#include <stddef.h>

#include "rs_config.h"

#define RS_GAS_MAX_CH RS_MAX_CHAMBERS
#define RS_GAS_MAX_GAPS (RS_GAS_MAX_CH + 1)
#define RS_GAS_MAX_STATE (2 * RS_GAS_MAX_CH)

/** Cylinder (upstream) pressure [Pa, absolute] at a crank angle [deg]. */
typedef double (*rs_gas_pfn)(void *ctx, double crank_deg);

typedef struct {
    int n_ch;                              /**< chambers, 1..RS_GAS_MAX_CH */
    double cd_area_m2[RS_GAS_MAX_GAPS];    /**< Cd * A of gap 1..n+1 (index 0..n), >= 0 */
    double v_m3[RS_GAS_MAX_CH];            /**< chamber volumes, > 0 */
    double t_k[RS_GAS_MAX_CH];             /**< chamber temperatures (fixed or initial), > 0 */
    int model;                             /**< rs_chamber_model_t */
    double k;                              /**< ratio of specific heats, > 1 */
    double r_jpkgk;                        /**< specific gas constant, > 0 */
    double t_up_k;                         /**< temperature of gas leaving the cylinder */
    double p_down_pa;                      /**< crankcase pressure, >= 0 */
    double t_down_k;                       /**< crankcase gas temperature */
    double speed_rpm;                      /**< > 0 */
    double rtol;                           /**< relative local error per step */
    double atol_pa;                        /**< absolute local error, as chamber pressure */
    double h_max_deg;                      /**< largest step [deg] */
    rs_gas_pfn p_up;                       /**< cylinder pressure (borrowed) */
    void *p_up_ctx;                        /**< its context (borrowed) */
} rs_gas_net_t;

typedef struct {
    double theta_deg;                 /**< crank angle of the state */
    double y[RS_GAS_MAX_STATE];       /**< m_i [kg], then E_i [J] (adiabatic) */
    double gap_kg[RS_GAS_MAX_GAPS];   /**< cumulative mass through each gap (+ down) */
    double h_deg;                     /**< next step size proposal */
    long steps, rejects, newton_fails, fevals;
} rs_gas_state_t;

/** Periodic-steady-state result (last cycle). */
typedef struct {
    size_t n_rows;       /**< samples 0, out_step, ..., 720 deg */
    int n_ch;
    double *crank_deg;   /**< [n_rows] */
    double *p_cyl_pa;    /**< [n_rows] */
    double *p_pa;        /**< [n_rows * n_ch], row-major */
    double *mdot_kgps;   /**< [n_rows * (n_ch+1)], row-major, + downward */
    int cycles;          /**< cycles integrated (the last one is reported) */
    int converged;       /**< 1 when the periodic criterion was met */
    double change;       /**< last cycle-to-cycle change (criterion value) */
    double gap_kg_cycle[RS_GAS_MAX_GAPS];      /**< net mass through each gap, last cycle */
    double gap_down_kg_cycle[RS_GAS_MAX_GAPS]; /**< downward part only (trapezoid on samples) */
    double stored_change_kg;                   /**< chamber mass end - start, last cycle */
    double mass_residual_rel;  /**< (in gap 1 - out gap n+1 - stored change) / |in gap 1| */
    double peak_p_pa[RS_GAS_MAX_CH];
    double peak_p_deg[RS_GAS_MAX_CH];
    double peak_mdot_kgps[RS_GAS_MAX_GAPS];    /**< largest |mdot| per gap on the samples */
    long steps, rejects, newton_fails, fevals; /**< totals over all cycles */
} rs_gas_result_t;

/** Progress callback: called after each cycle with the criterion value. */
typedef void (*rs_gas_progress_fn)(void *ctx, int cycle, double change);

/** Fill net from cfg (rings -> gaps; chambers; [gas]; [solver]); p_up left NULL. */
rs_status_t rs_gas_net_from_config(const rs_config_t *cfg, rs_gas_net_t *net, rs_err_t *err);

/** Check the invariants documented on rs_gas_net_t. */
rs_status_t rs_gas_net_check(const rs_gas_net_t *net, rs_err_t *err);

/** State at theta_deg with chamber pressures p_pa[n_ch] at temperatures net->t_k. */
void rs_gas_state_init(const rs_gas_net_t *net, const double *p_pa, double theta_deg,
                       rs_gas_state_t *st);

/** Chamber pressures [Pa] and temperatures [K] of a state (either may be NULL). */
void rs_gas_state_pt(const rs_gas_net_t *net, const rs_gas_state_t *st, double *p_pa, double *t_k);

/** Instantaneous gap flows [kg/s] (n_ch+1 values) at the state. */
void rs_gas_flows(const rs_gas_net_t *net, const rs_gas_state_t *st, double *mdot_kgps);

/**
 * Integrate from st->theta_deg to theta_end_deg (> theta) with adaptive
 * steps; the last step ends exactly at theta_end_deg.  RS_E_SOLVER on step
 * size underflow or a non-finite state (message in err).
 */
rs_status_t rs_gas_advance(const rs_gas_net_t *net, rs_gas_state_t *st, double theta_end_deg,
                           rs_err_t *err);

/**
 * Integrate whole cycles from theta = 0 (initial chamber pressures = p_down)
 * until the state at the end of a cycle and the blowby per cycle change by
 * less than periodic_tol (relative) from the previous cycle (at least 3
 * cycles), or max_cycles.  Fills res with the samples of the last cycle.
 * A run that hits max_cycles returns RS_OK with res->converged = 0.
 */
rs_status_t rs_gas_periodic(const rs_gas_net_t *net, int max_cycles, double periodic_tol,
                            double out_step_deg, rs_gas_progress_fn progress, void *progress_ctx,
                            rs_gas_result_t *res, rs_err_t *err);

void rs_gas_result_free(rs_gas_result_t *res);

#endif /* RS_GAS_H */
