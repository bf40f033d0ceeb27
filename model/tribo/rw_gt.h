/**
 * @file rw_gt.h
 * @brief Greenwood-Tripp asperity contact (Greenwood & Tripp 1970; study Eq. 10-12).
 *
 * H = h / sigma is the film thickness ratio: nominal film h [m] over the
 * composite rms roughness sigma = sqrt(sigma_1^2 + sigma_2^2) [m].
 *
 *   F_n(H) = (2 pi)^-1/2 int_H^inf (s - H)^n exp(-s^2/2) ds
 *   W_A / A = (16 sqrt2 / 15) pi (eta beta sigma)^2 sqrt(sigma/beta) E* F_5/2(H)  [Pa]
 *   A_c / A = pi^2 (eta beta sigma)^2 F_2(H)                                       [-]
 *
 * Default model (RW_GT_FIT): g(H) = ln F_n(H) + H^2/2 interpolated by a
 * degree-8 Chebyshev series on -1 <= H <= 7 (coefficients from
 * host_sim/tools/fit_gt.c), F_n = exp(g - H^2/2).  Measured against a
 * quadrature of the integral: max rel. error 1.1e-5 (F2) and 6e-6 (F5/2) in
 * float64 on [-1, 7]; float32 adds the rounding of exp (see docs/ACCURACY.md).
 * Tail: for H > 7, g is continued as a + b ln H (the form of its
 * asymptote -(n+1) ln H), matched in value and slope at 7: F stays
 * positive and decreasing, within 5 % of the exact integral up to H = 10,
 * and underflows to 0 near H = 13 in float32; for H < -1, F is continued
 * linearly with its slope at -1 (stays increasing).
 *
 * Option RW_GT_STUDY: the study's fits (Eqs. 11-12 read as
 * F(H) = A exp(a ln(4-H) + b ln(4-H)^2) for H <= 3.5, a power law to H = 4, 0
 * beyond).  They deviate from the exact integral by up to about 30 % inside
 * 0..3.5 and vanish at H = 4 where the exact F is still ~3e-6; kept only to
 * reproduce the study.
 *
 * All functions are pure, reentrant and O(1).
 */
#ifndef RW_GT_H
#define RW_GT_H

#include "rw_real.h"

/** Which F_n(H) approximation to use. */
typedef enum {
    RW_GT_FIT = 0,  /**< Chebyshev fit of the exact integral (default) */
    RW_GT_STUDY = 1 /**< the study's Eqs. 11-12 */
} rw_gt_model_t;

/** Lower and upper end of the range on which RW_GT_FIT is fitted. */
#define RW_GT_FIT_H_MIN (-1.0)
#define RW_GT_FIT_H_MAX 7.0

/** F_2(H) [-]. */
float rw_gt_f2_f32(rw_gt_model_t model, float h_ratio);
double rw_gt_f2_f64(rw_gt_model_t model, double h_ratio);

/** F_5/2(H) [-]. */
float rw_gt_f52_f32(rw_gt_model_t model, float h_ratio);
double rw_gt_f52_f64(rw_gt_model_t model, double h_ratio);

/**
 * Nominal asperity pressure W_A / A [Pa] (study Eq. 10).
 * @param ebs   eta*beta*sigma, roughness parameter [-], typ. 0.03..0.05
 * @param sob   sigma/beta [-], typ. 1e-4..1e-3
 * @param e_star_pa composite modulus E* [Pa] (rw_e_star_pa_*)
 */
float rw_gt_p_asp_pa_f32(rw_gt_model_t model, float h_ratio, float ebs, float sob,
                         float e_star_pa);
double rw_gt_p_asp_pa_f64(rw_gt_model_t model, double h_ratio, double ebs, double sob,
                          double e_star_pa);

/** Real contact area fraction A_c / A [-] (study Eq. 10). */
float rw_gt_area_frac_f32(rw_gt_model_t model, float h_ratio, float ebs);
double rw_gt_area_frac_f64(rw_gt_model_t model, double h_ratio, double ebs);

/**
 * Composite (reduced) modulus E* [Pa] of study Eq. 6:
 * 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2.  This is the Johnson E*, not
 * E' = 2 E*.  Requires e1_pa, e2_pa > 0 and 0 <= nu < 0.5.
 */
float rw_e_star_pa_f32(float e1_pa, float nu1, float e2_pa, float nu2);
double rw_e_star_pa_f64(double e1_pa, double nu1, double e2_pa, double nu2);

#endif /* RW_GT_H */
