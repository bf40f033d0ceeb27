/**
 * @file rs_liner_temp.h
 * @brief Reference liner (and ring) temperature from the operating state: coolant and oil
 *        temperature, load and speed (docs/THERMAL.md).
 *
 * Model (quasi-steady, cycle-averaged; docs/THERMAL.md has the equations and sources):
 *  - gas side: Woschni's correlation (Woschni 1967, SAE 670931, in the SI form of Heywood 1988,
 *    Internal Combustion Engine Fundamentals, Eq. 12.19) on the synthetic cylinder pressure of
 *    rs_trace_synth at this load and speed, gas temperature from the ideal gas law with the
 *    trapped mass (closed cycle IVC..EVO), isentropic after EVO, the charge temperature from IVO
 *    to IVC.  A liner point at depth z below the liner top sees the gas while the crown is below
 *    it (piston travel x(theta) > z, model/engine/rw_kin); while covered by the piston it
 *    receives nothing (the ring-pack and skirt conduction from the piston is neglected).
 *    Per point: h_m(z) = <e h>, T_ge(z) = <e h T_g> / <e h> (<> the cycle mean over crank angle,
 *    e = 1 when exposed), so the mean gas-side flux is q = h_m (T_ge - T_w).
 *  - wall: 1D radial conduction through the liner wall (thickness t, conductivity k) to the
 *    coolant (h_c, T_c) over the jacket depth 0..jacket_bottom_m, below it to the crankcase
 *    oil (h_o, T_o); plane wall (t / bore radius = 0.18: the cylindrical wall has an 11 % lower
 *    wall-plus-coolant resistance, absorbed by the one fitted constant).  Optional axial
 *    conduction along the wall (a fin: k t T_m'' + G_g (T_ge - T_m) + G_c (T_ref - T_m) = 0 for
 *    the mid-wall temperature T_m, adiabatic ends), finite volumes, one tridiagonal solve.
 *    Without axial conduction the wall is T_w = T_ref + q (1/h + t/k) exactly.
 *  - rings: the cycle-time mean of T_w under the ring's face centre over its travel plus the
 *    configured [liner_heat] ring_excess_k.
 * Every temperature enters linearly (T_g does not depend on the wall), so at a fixed load and
 * speed T_w(z) = A(z) + B_c(z) T_c + B_o(z) T_o exactly: the reduced form (rs_liner_temp_table).
 *
 * Units SI (m, K, W/m^2 K, W/m^2, Pa).  Ownership: every struct is caller-owned plain data (no
 * pointers); the functions allocate only temporaries (the trace) and free them.  Reentrant.
 * Cost: one rs_trace_synth (a heat-release calibration, ~0.3 s at -O2) per gas-side evaluation; the
 * wall solve is O(RS_LT_NZ).
 */
#ifndef RS_LINER_TEMP_H
#define RS_LINER_TEMP_H

#include "rs_config.h"
#include "rs_trace.h"

/** Depth nodes of the model grid, 0 .. [liner] length_m, uniform. */
#define RS_LT_NZ 241
/** Crank step of the gas-side cycle mean [deg] (divides 720). */
#define RS_LT_STEP_DEG 0.5

/** Operating state. */
typedef struct {
    double load;        /**< fraction of full load, (0, 1.2] (rs_trace_synth) */
    double speed_rpm;   /**< (0, 20000] */
    double t_coolant_k; /**< jacket coolant [K], (200, 450) */
    double t_oil_k;     /**< crankcase oil wetting the lower liner [K], (200, 450) */
} rs_lt_state_t;

/** Gas side of one (load, speed): depends on neither the coolant nor the oil temperature. */
typedef struct {
    int n_z;                        /**< RS_LT_NZ */
    double dz_m;                    /**< grid step */
    double h_mean_wpm2k[RS_LT_NZ];  /**< <e h>: cycle-mean coefficient (0 where never exposed) */
    double t_gas_eff_k[RS_LT_NZ];   /**< <e h T_g> / <e h> (0 where never exposed) */
    double imep_pa;                 /**< IMEP of the trace (the ECU's load coordinate) */
    double p_max_pa;                /**< peak cylinder pressure of the trace */
    double h_peak_wpm2k;            /**< largest instantaneous Woschni h of the cycle */
    double h_cycle_wpm2k;           /**< cycle mean of h (whole chamber, no exposure) */
    double t_gas_peak_k;            /**< largest gas temperature of the cycle */
    double load, speed_rpm;         /**< the state it was computed for */
} rs_lt_gas_t;

/** Temperatures along the liner for one operating state. */
typedef struct {
    int n_z;                      /**< RS_LT_NZ */
    double dz_m;                  /**< grid step; node i at z = i dz_m */
    double t_wall_k[RS_LT_NZ];    /**< inner (running) surface temperature T_w(z) */
    double q_wpm2[RS_LT_NZ];      /**< cycle-mean gas-side heat flux into the wall */
    double t_ring_k[RS_MAX_RINGS]; /**< ring temperature (ring_excess_k above its mean liner) */
} rs_lt_res_t;

/** Options of the wall solve. */
typedef struct {
    int axial;   /**< 1 (default): axial conduction along the wall; 0: independent radial columns */
} rs_lt_opt_t;

void rs_lt_opt_default(rs_lt_opt_t *opt);

/**
 * Woschni's instantaneous coefficient (Heywood 1988, Eq. 12.19, from Woschni 1967):
 * h = 3.26 B^-0.2 p^0.8 T^-0.55 w^0.8 with B [m], p [kPa], T [K], w [m/s], h [W/m^2 K];
 * here p in Pa.  Returns 0 for non-positive p, T or w.  Pure.
 */
double rs_lt_woschni_wpm2k(double bore_m, double p_pa, double t_k, double w_mps);

/**
 * Gas side at (load, speed) for cfg's engine.  RS_OK; RS_E_VALUE with err for a state outside
 * the bounds of rs_lt_state_t or a failed trace (rs_trace_synth's message).
 */
rs_status_t rs_lt_gas(const rs_config_t *cfg, double load, double speed_rpm, rs_lt_gas_t *gas, rs_err_t *err);

/**
 * Gas side from a given cycle: tr one whole cycle of cylinder pressure (rs_trace_check_cycle; a
 * logged cycle), speed_rpm its speed.  As rs_lt_gas, with the IMEP and the peak of tr (load NAN).
 */
rs_status_t rs_lt_gas_trace(const rs_config_t *cfg, const rs_trace_t *tr, double speed_rpm, rs_lt_gas_t *gas,
                            rs_err_t *err);

/** Wall solve for a computed gas side and the coolant / oil temperatures (no allocation). */
rs_status_t rs_lt_wall(const rs_config_t *cfg, const rs_lt_gas_t *gas, double t_coolant_k, double t_oil_k,
                       const rs_lt_opt_t *opt, rs_lt_res_t *res, rs_err_t *err);

/** Both: the liner temperature profile of one operating state (opt NULL: defaults). */
rs_status_t rs_liner_temp(const rs_config_t *cfg, const rs_lt_state_t *st, const rs_lt_opt_t *opt,
                          rs_lt_res_t *res, rs_err_t *err);

/** T_w at depth z_m [m] from a result: linear between nodes, clamped to 0 .. length. */
double rs_lt_at(const rs_lt_res_t *res, double z_m);

/** Depth of the calibration point: the top ring's top face at TDC, [ring.1] position_m (the depth
 *  rs_cycle gives the ring: position + piston travel). */
double rs_lt_calib_depth_m(const rs_config_t *cfg);

/**
 * The one calibration: the [liner_heat] woschni_scale that puts T_w at rs_lt_calib_depth_m at the
 * rated state (full load, [engine] speed_rpm, [liner_heat] t_coolant_rated_k / t_oil_rated_k) on
 * [liner] t_top_k (the engine file's "180 C at top-ring TDC"), by bisection in [0.01, 10] to 1e-6
 * relative.  cfg is not changed.  RS_E_SOLVER when t_top_k is not reachable in that range.
 */
rs_status_t rs_lt_fit_scale(const rs_config_t *cfg, double *scale, rs_err_t *err);

/* ---- the reduced form for the estimator ---------------------------------------------------- */

#define RS_LT_TAB_MAX_SPEED 4
#define RS_LT_TAB_MAX_LOAD 9
#define RS_LT_TAB_MAX_Z 48

/**
 * Tables of the reduced form
 *   T_w(z) = T_c0 + dt0(z) + s_c(z) (T_c - T_c0) + s_o(z) (T_o - T_o0),
 * each of dt0, s_c, s_o at speed node i, load node j, depth node k; the ECU interpolates linearly
 * in speed, in IMEP between the load nodes of the bracketing speeds (IMEP increases with the
 * load node: checked) and in depth, clamping at the table's edges.  Exact in T_c and T_o (the
 * model is linear in them); the error is the interpolation in speed, load and depth.
 * s_c + s_o < 1: the remainder is the gas side's share.
 */
typedef struct {
    int n_speed, n_load, n_z;
    double speed_rpm[RS_LT_TAB_MAX_SPEED];        /**< increasing */
    double load[RS_LT_TAB_MAX_LOAD];              /**< load fractions of the nodes (increasing) */
    double imep_pa[RS_LT_TAB_MAX_SPEED][RS_LT_TAB_MAX_LOAD];  /**< IMEP at each node: the ECU's axis */
    double p_max_pa[RS_LT_TAB_MAX_SPEED][RS_LT_TAB_MAX_LOAD]; /**< peak pressure at each node (information) */
    double z_m[RS_LT_TAB_MAX_Z];                  /**< increasing depth nodes from the liner top */
    double t_coolant0_k, t_oil0_k;                /**< reference temperatures: the rated ones */
    double dt0_k[RS_LT_TAB_MAX_SPEED][RS_LT_TAB_MAX_LOAD][RS_LT_TAB_MAX_Z]; /**< T_w - T_c0 at T_c0, T_o0 */
    double s_cool[RS_LT_TAB_MAX_SPEED][RS_LT_TAB_MAX_LOAD][RS_LT_TAB_MAX_Z]; /**< dT_w / dT_c */
    double s_oil[RS_LT_TAB_MAX_SPEED][RS_LT_TAB_MAX_LOAD][RS_LT_TAB_MAX_Z];  /**< dT_w / dT_o */
} rs_lt_table_t;

/** Error of the reduced form against the full model over a check grid (rs_lt_table_check). */
typedef struct {
    double max_abs_k;      /**< largest |T_reduced - T_full| over the check grid (depths 0..z_max) */
    double at_speed_rpm, at_load, at_z_m, at_t_coolant_k, at_t_oil_k; /**< where */
    double max_abs_const_k; /**< the same for the cruder form T_ref(z) + dt(z, load) with
                                 T_ref = T_c in the jacket, T_o below (sensitivities 1 and 0) */
    int states;            /**< (speed, load) states checked */
} rs_lt_table_err_t;

/**
 * Generate the tables at the given nodes (host, double): one rs_lt_gas per (speed, load) node,
 * three wall solves each (reference, T_c + 10 K, T_o + 10 K; exact by linearity).
 * n_speed 1..RS_LT_TAB_MAX_SPEED, n_load 2..RS_LT_TAB_MAX_LOAD, n_z 2..RS_LT_TAB_MAX_Z, all node
 * lists increasing, loads in (0, 1.2], depths in [0, length].  RS_OK or RS_E_VALUE / RS_E_ARG.
 */
rs_status_t rs_liner_temp_table(const rs_config_t *cfg, int n_speed, const double *speed_rpm, int n_load,
                                const double *load, int n_z, const double *z_m, rs_lt_table_t *tab,
                                rs_err_t *err);

/** The default nodes of the study engine's tables (docs/THERMAL.md): speeds, loads, depths. */
rs_status_t rs_liner_temp_table_default(const rs_config_t *cfg, rs_lt_table_t *tab, rs_err_t *err);

/** The study nodes (speeds as fractions of [engine] speed_rpm, loads) of the default and the
 *  uniform tables: *n_speed <= RS_LT_TAB_MAX_SPEED, *n_load <= RS_LT_TAB_MAX_LOAD values written. */
void rs_liner_temp_table_nodes(const rs_config_t *cfg, int *n_speed, double *speed_rpm, int *n_load, double *load);

/** The tables at the study's speed and load nodes on the uniform depth grid z_k = k z_max_m / (n_z - 1),
 *  k = 0 .. n_z - 1 (the estimator's grid, rs_calgen): n_z 2..RS_LT_TAB_MAX_Z, z_max_m in (0, length]. */
rs_status_t rs_liner_temp_table_uniform(const rs_config_t *cfg, int n_z, double z_max_m, rs_lt_table_t *tab,
                                        rs_err_t *err);

/** What the ECU computes (the shared model/engine/rw_lt evaluation): T_w [K] at (speed, IMEP, T_c, T_o, z) from the tables (clamped axes). */
double rs_lt_table_eval(const rs_lt_table_t *tab, double speed_rpm, double imep_pa, double t_coolant_k,
                        double t_oil_k, double z_m);

/**
 * Check the tables against the full model on n_speed x n_load states (uniform in the speed nodes'
 * range and in the loads from the first node to load_max, so mostly between nodes; load_max <= 0
 * or above the last node: the last node), coolant and oil each at [liner_heat] t_ambient_k .. the
 * rated value (4 levels, all combinations), depths every grid node in z_min_m .. z_max_m (the ECU
 * needs the depths the rings reach: [ring.1] position_m .. ring N's lower face at BDC).
 */
rs_status_t rs_lt_table_check(const rs_config_t *cfg, const rs_lt_table_t *tab, int n_speed, int n_load,
                              double load_max, double z_min_m, double z_max_m, rs_lt_table_err_t *e, rs_err_t *err);

#endif /* RS_LINER_TEMP_H */
