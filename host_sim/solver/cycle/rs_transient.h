/**
 * @file rs_transient.h
 * @brief Reference solver through a multi-cycle engine log (rs_log.h): the gas
 *        network and every ring stepped sample by sample, no periodicity
 *        assumed (speed, load and temperature may change from sample to
 *        sample; ring states and chamber gas carried across cycles).
 *
 * Start (rs_trans_start): the log's first complete cycle (every sample finite,
 * no gap wider than RS_TRACE_CYCLE_MAX_GAP_DEG, rs_trace_check_cycle) stands for
 * the engine before the log began: the gas network is run to its periodic
 * state on it (rs_gas_periodic, as `ringsim cycle`) and every ring is spun up
 * over it to the periodic tolerance (opt->cycles, opt->periodic_tol, as
 * rs_cycle).  This is the one periodic assumption: the state the log starts
 * from.  From that cycle's first sample on, every sample of the log is one
 * step of everything:
 *  - gas (rs_gas_advance) from the previous sample's crank angle to this one's
 *    with the interval's mean speed dtheta / (6 dt), the cylinder pressure linear
 *    in crank angle between the two samples;
 *  - each ring (rs_ringdyn_step) with the piston kinematics at the sample's crank
 *    angle and logged speed, dt from the time stamps, the chamber pressures of
 *    the gas step, the liner temperature of rs_cycle (configured profile,
 *    opt->t_liner_scale / t_liner_offset_k, or opt->liner_t) or, with opt->liner_model, the
 *    liner temperature model (rs_liner_temp.h) of each cycle: its quasi-steady profile, the gas
 *    side from the cycle's logged pressure and mean speed (rs_lt_gas_trace), the wall at the
 *    cycle's mean logged coolant and oil temperatures (a log without those columns: the rated
 *    [liner_heat] ones, rs_trans_res_t.liner_temps_rated), then lagged per depth by the wall's
 *    first-order lag, T_c = T_{c-1} + alpha (T_qs,c - T_{c-1}) with alpha =
 *    rw_lt_lag_alpha_f64(dt, [liner_heat] wall_tau_s) (model/engine/rw_lt.h, as the estimator),
 *    dt from the previous cycle's first sample to this one's; the start cycle at its
 *    quasi-steady profile (in equilibrium).  A cycle that is not whole keeps the previous
 *    cycle's quasi-steady profile as the target.
 * Samples the reference cannot use as logged (the estimator sees them as they
 * are; cycles with them are flagged by it, so never compared):
 *  - p_cyl NaN: the pressure interpolated linearly between the nearest finite
 *    samples (counted per cycle in rs_trans_cycle_t.bridged);
 *  - a crank angle not ahead of the previous used sample's (an encoder going
 *    backwards): the sample is skipped (counted in .skipped);
 *  - a crank advance above RS_TRANS_MAX_STEP_DEG: the step is made anyway (the
 *    rings restart their squeeze history) and counted in .bridged.
 * Per cycle and ring: failed force balances, the liner wear of the cycle on the
 * bins given (study Eq. 19 per unit area, rs_wear, circumferential mean), ring
 * face wear (Archard volume / face area).
 *
 * Ownership: rs_trans_res_t owns its arrays (rs_trans_res_free).  Rings run in
 * parallel with OpenMP when available.
 */
#ifndef RS_TRANSIENT_H
#define RS_TRANSIENT_H

#include "rs_cycle.h"
#include "rs_gas.h"
#include "rs_log.h"

/** Widest crank advance stepped as one normal step [deg]: the coarsest trace step (10 deg). */
#define RS_TRANS_MAX_STEP_DEG RS_TRACE_CYCLE_MAX_GAP_DEG

/** One ring at one sample (the step ending there). */
typedef struct {
    double h_min_m, h0_m;
    double w_asp_n;   /**< asperity load [N] */
    double f_n;       /**< hydrodynamic + asperity friction on the ring, + toward BDC [N] */
    double power_w;   /**< friction power [W] */
    double t_film_k;
    int failed;       /**< 1: the force balance did not converge */
    int used;         /**< 0: a sample before the start cycle or skipped (fields of the previous step) */
} rs_trans_rec_t;

/** One cycle of the log, as the reference saw it. */
typedef struct {
    size_t first, end;       /**< samples [first, end) of the log */
    int complete;            /**< 1: covers 0..720 with no gap above RS_TRANS_MAX_STEP_DEG and no NaN */
    int bridged;             /**< NaN pressures interpolated + wide advances */
    int skipped;             /**< samples not used (backwards crank) */
    int failed[RS_MAX_RINGS];       /**< failed force balances per ring */
    double ring_wear_m[RS_MAX_RINGS]; /**< mean radial wear of each ring face in the cycle [m] */
    int liner_model;         /**< opt->liner_model: 1 = the cycle's own liner temperature (else the previous cycle's) */
    double t_liner_tdc1_k;   /**< opt->liner_model: the (lagged) liner temperature at ring 1's TDC depth [K] */
    double t_liner_qs_tdc1_k; /**< opt->liner_model: the quasi-steady one it lags behind [K] */
    int liner_temps;         /**< opt->liner_model: the temperatures it was made from (rw_lt_temps_t: 0 the
                                  log's, 1 / 2 coolant / oil unknown in the cycle and substituted, 3 both:
                                  the rated ones; the estimator's rule) */
} rs_trans_cycle_t;

typedef struct {
    int rings;
    size_t n;                           /**< samples (= log->n) */
    rs_trans_rec_t *rec[RS_MAX_RINGS];  /**< [n] */
    double *p_ch_pa;                    /**< [n * (rings - 1)] chamber pressures after each sample's gas step */
    size_t n_cycles;                    /**< = log->n_cycles */
    rs_trans_cycle_t *cyc;              /**< [n_cycles] */
    size_t start_cycle;                 /**< the cycle spun up on (steps begin at its first sample) */
    int nz;                             /**< liner bins (wear_dz_m from the liner top) */
    double dz_m;
    double *liner_wear_m;               /**< [n_cycles * nz]: liner wear of each cycle, all rings, bore mean [m] */
    rs_lt_res_t *liner_t;               /**< opt->liner_model: [n_cycles] each cycle's (lagged) liner temperature (NULL otherwise) */
    int liner_temps_rated;              /**< opt->liner_model: 1 = the log has no temperature columns, the rated ones used */
    double spinup_change[RS_MAX_RINGS]; /**< the rings' last periodic change of the spin-up (rs_cycle) */
    double run_time_s;
} rs_trans_res_t;

/**
 * The log's first complete cycle as a one-cycle trace (crank, p): RS_OK and *cycle,
 * or RS_E_VALUE "NAME: no complete cycle ..." when none is.  tr owned by the caller.
 */
rs_status_t rs_trans_start_cycle(const rs_log_t *log, const char *name, size_t *cycle, rs_trace_t *tr,
                                 rs_err_t *err);

/**
 * Step the pack through log from the start of cycle start_cycle.  gas: the periodic gas
 * solution of that cycle (rs_gas_periodic on its trace at its mean speed); cfg->speed_rpm is
 * not used.  opt: mesh, deformation, cavitation, spin-up (cycles, periodic_tol), liner
 * temperature, progress (opt->keep_p_asp, snapshots, runin unused).  wear_dz_m > 0: the
 * liner bins of the per-cycle wear.
 */
rs_status_t rs_trans_run(const rs_config_t *cfg, const rs_log_t *log, size_t start_cycle,
                         const rs_gas_result_t *gas, const rs_cycle_opt_t *opt, const rs_cycle_geo_t *geo,
                         double wear_dz_m, rs_trans_res_t *res, rs_err_t *err);
void rs_trans_res_free(rs_trans_res_t *res);

#endif /* RS_TRANSIENT_H */
