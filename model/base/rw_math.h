/**
 * @file rw_math.h
 * @brief Elementary functions for the freestanding build (no libm).
 *
 * Each function exists as `_f32` (firmware) and `_f64` (reference solver),
 * generated from one source (rw_math_impl.h, see rw_real.h).  Pure
 * functions, reentrant, no state, O(1) time: every loop has a fixed trip
 * count.
 *
 * Accuracy (measured by tests/model against the host libm on the ranges the
 * model uses; figures in docs/ACCURACY.md, the bounds asserted by the tests):
 *  - exp:  x in [-87, 88] (f32) / [-708, 709] (f64);   rel. err <= 4 eps
 *  - log:  x > 0, finite;                              abs. err <= 4 eps*max(1,|log x|)
 *  - pow:  x > 0;  rel. err <= (4 + 2 |y ln x|) eps
 *  - sqrt: x >= 0 (FPU instruction for f32);           rel. err <= 2 eps
 *  - sincos_deg: |deg| <= 1e4;                          abs. err <= 4 eps
 * where eps = 2^-23 (f32) or 2^-52 (f64).
 *
 * Special values: exp(NaN) = NaN, exp(+inf) = +inf, exp(-inf) = 0, results
 * below the smallest normal flush to 0; log(0) = -inf, log(x < 0) = NaN;
 * pow(0, y > 0) = 0, pow(x, 0) = 1, pow(x < 0, y) = NaN; sqrt(x < 0) = NaN.
 */
#ifndef RW_MATH_H
#define RW_MATH_H

#include "rw_real.h"

/** e^x. */
float rw_exp_f32(float x);
double rw_exp_f64(double x);

/** Natural logarithm. */
float rw_log_f32(float x);
double rw_log_f64(double x);

/** x^y for x >= 0 (computed as exp(y log x)). */
float rw_pow_f32(float x, float y);
double rw_pow_f64(double x, double y);

/** Square root. */
float rw_sqrt_f32(float x);
double rw_sqrt_f64(double x);

/** sin and cos of an angle in degrees (exact reduction by quadrants). */
void rw_sincos_deg_f32(float deg, float *s, float *c);
void rw_sincos_deg_f64(double deg, double *s, double *c);

/** |x| (clears the sign bit: one vabs.f32 / andps, no libm call under GCC and clang; -0 -> +0) */
static inline float rw_fabs_f32(float x) { return __builtin_fabsf(x); }
static inline double rw_fabs_f64(double x) { return __builtin_fabs(x); }

/** Quiet NaN and +infinity, built from bits (no libm). */
float rw_nan_f32(void);
double rw_nan_f64(void);
float rw_inf_f32(void);
double rw_inf_f64(void);

#endif /* RW_MATH_H */
