/**
 * @file rs_compare_metric.h
 * @brief The error figures of `ringsim compare` over a span of samples (one periodic
 *        cycle, or one cycle of a log), estimator against reference, shared by the
 *        periodic and the transient comparison (rs_compare.c, rs_compare_log.c).
 *
 * Per ring over the span, every sample weighted by its time step dt [s]:
 *   h_min_rel_err    |min h_est - min h_ref| / max(|min h_ref|, sigma)   (sigma: composite roughness)
 *   h_rms_rel_err    sqrt(sum dt (h_est - h_ref)^2 / sum dt h_ref^2)
 *   w_asp_rel_err    |int W_A,est dt - int W_A,ref dt| / int W_A,ref dt
 *   friction_rel_err |mean |F_est| - mean |F_ref|| / mean |F_ref|
 * Plain values; no I/O but rs_cmp_emit (JSON).
 */
#ifndef RS_COMPARE_METRIC_H
#define RS_COMPARE_METRIC_H

#include "rs_json.h"
#include "rw_est.h"

typedef struct {
    double hmin_e, hmin_r;   /**< minimum film [m] */
    double se, sr;           /**< sum dt (h_e - h_r)^2, sum dt h_r^2 [m^2 s] */
    double we, wr;           /**< sum dt W_A [N s] */
    double fe, fr;           /**< sum dt |F| [N s] */
    double t_s;              /**< sum dt [s] */
    long n;                  /**< samples */
} rs_cmp_acc_t;

/** Empty accumulator. */
void rs_cmp_acc_init(rs_cmp_acc_t *a);
/** One sample: estimator (h, W_A, F) and reference (h, W_A, F) over time step dt_s. */
void rs_cmp_acc_add(rs_cmp_acc_t *a, double dt_s, double h_e_m, double w_e_n, double f_e_n, double h_r_m,
                    double w_r_n, double f_r_n);

/** The four relative errors of an accumulator (sigma_m: the composite roughness). */
typedef struct {
    double h_min_rel, h_rms_rel, w_asp_rel, friction_rel;
} rs_cmp_err_t;
void rs_cmp_errors(const rs_cmp_acc_t *a, double sigma_m, rs_cmp_err_t *e);
/** |est - ref| / |ref| (|est - ref| when ref = 0). */
double rs_cmp_relerr(double est, double ref);

/** Emit the ring's keys (h_min_m, h_min_rel_err, h_rms_m, h_rms_rel_err, w_asp_int_ns,
 *  w_asp_rel_err, friction_mean_n, friction_rel_err) into the open object of j. */
void rs_cmp_emit(rs_json_t *j, const rs_cmp_acc_t *a, double sigma_m);

/** Emit "estimator_diag": every counter of the input stage and of the model. */
void rs_cmp_emit_est_diag(rs_json_t *j, const rw_est_t *est, const rw_est_model_t *m);

#endif /* RS_COMPARE_METRIC_H */
