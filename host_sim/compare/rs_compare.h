/**
 * @file rs_compare.h
 * @brief `ringsim compare`: the reference solver (rs_cycle) and the ECU
 *        estimator (the firmware sources compiled for the host, float32)
 *        on the same trace; per-ring errors as one JSON object.
 *
 * Metrics over the reported (periodic) cycle, per ring, estimator vs
 * reference at the same 1-deg samples:
 *   h_min_rel_err     |min h_est - min h_ref| / |min h_ref|     (h = minimum film of the step)
 *   h_rms_rel_err     rms(h_est - h_ref) / rms(h_ref)
 *   w_asp_rel_err     |int W_A,est dt - int W_A,ref dt| / int W_A,ref dt
 *   friction_rel_err  |mean |F_est| - mean |F_ref|| / mean |F_ref|, F = hydrodynamic + asperity
 * and for the liner wear of the cycle (Eq. 19 per unit area on the same
 * bins, circumferential means; the reference by host_sim/solver/cycle/rs_wear from its
 * asperity-pressure fields):
 *   wear_max_rel_err  max over bins holding > 10 % of the largest reference
 *                     bin of |w_est - w_ref| / w_ref.
 *
 * The estimator's calibration is built from the same engine file by
 * rs_calgen (it depends on the configuration only, not on the operating
 * point) and the estimator runs `--cycles` cycles from its initial state
 * (the gas network and the rings settle; the last one is compared).
 */
#ifndef RS_COMPARE_H
#define RS_COMPARE_H

#include "rs_config.h"
#include "rs_cycle.h"
#include "rw_cal.h"

/**
 * Liner wear of the reference cycle (res with keep_p_asp) on the estimator's
 * bins, by the reference wear model host_sim/solver/cycle/rs_wear (Eq. 19), circumferential
 * mean: wear_m[RW_WEAR_BINS] in m.  RS_OK or an error in err.
 */
rs_status_t rs_compare_ref_liner(const rs_config_t *cfg, const rw_cal_t *cal, const rs_cycle_res_t *res,
                                 double *wear_m, rs_err_t *err);

/**
 * The transient comparison (rs_compare_log.c): `--trace LOG` with a multi-cycle log (rs_log.h).
 * The reference steps through the log (rs_transient.h, nx 80, elastic unless rigid); the
 * estimator runs `spinup` cycles of the log's start cycle from its initial state (as the
 * reference is spun up on it), then every sample of the log from that cycle on.  Per log
 * cycle: today's keys (rs_compare_metric.h), the liner wear of the cycle, whether the
 * estimator flagged it (its plausibility's verdict, none for the log's last cycle, or it refused
 * a sample or bridged a gap in it) and whether the reference
 * solved it; the worst of each key over the compared cycles (complete, solved, not flagged);
 * every counter of the estimator.  A cycle the reference could not solve is never a
 * comparison: its figures are null and the exit status is RS_EXIT_FAIL; so it is when no
 * cycle could be compared.  out != NULL: DIR/compare_log_ring<i>.csv.  cal != NULL: the estimator
 * on that calibration image (rs_calimg_load_for: refused for another engine file or face model)
 * instead of one built from the engine file.
 */
int rs_compare_log(const char *engine, const char *log_path, const char *cal, int spinup, int rigid, int quiet,
                   const char *out);

/** Verb entry; argv[0] = "compare".  Exit codes of rs_cli.h. */
int rs_compare_main(int argc, char **argv);

#endif
