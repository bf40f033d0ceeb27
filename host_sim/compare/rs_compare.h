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

/** Verb entry; argv[0] = "compare".  Exit codes of rs_cli.h. */
int rs_compare_main(int argc, char **argv);

#endif
