/**
 * @file rw_lt.h
 * @brief Liner wall temperature: the parts the reference (host_sim/solver/cycle/rs_liner_temp,
 *        rs_transient) and the estimator (firmware/est) share.
 *
 * The liner wall follows the quasi-steady profile of the operating state with a first-order lag
 * (lumped capacitance, tau = rho c t R'', Incropera and DeWitt, Fundamentals of Heat and Mass
 * Transfer, ch. 5; [liner_heat] wall_tau_s of the engine file).  Both sides advance it once per
 * engine cycle by the implicit (backward) Euler step of dT/dt = (T_qs - T) / tau:
 *   T_new = T + alpha (T_qs - T),  alpha = dt / (tau + dt)
 * which is unconditionally stable and within dt / (2 tau) relative of the exact 1 - exp(-dt/tau)
 * (0.1 % at 1050 rpm with tau 52 s).  Pure, reentrant, O(1).
 *
 * The reduced form of the quasi-steady profile (docs/THERMAL.md "Reduced form"): the wall is
 * exactly linear in the coolant and oil temperatures, so at speed node i, load node j and depth
 * node k tables carry the rise and the two sensitivities,
 *   T_w = T_c0 + dt0(i, j, k) + s_c(i, j, k) (T_c - T_c0) + s_o(i, j, k) (T_o - T_o0).
 * Between nodes: linear in speed, in IMEP between the load nodes of the two bracketing speeds, and
 * in depth; clamped at every table edge.  The reference generates and checks the tables
 * (host_sim/solver/cycle/rs_liner_temp, double), the estimator evaluates them (firmware/est,
 * float).  Tables are borrowed flat arrays (no allocation); every function is pure, reentrant,
 * O(n_speed + n_load) for the weights and O(1) per node.
 */
#ifndef RW_LT_H
#define RW_LT_H

#include <stddef.h>

#include "rw_real.h"

/**
 * Lag weight of one step.
 * @param dt_s  step (one engine cycle) [s], >= 0
 * @param tau_s wall time constant [s], > 0
 * @return alpha in [0, 1]: 1 when tau is not positive or the inputs are not finite (no lag:
 *         the quasi-steady profile), 0 for dt 0
 */
float rw_lt_lag_alpha_f32(float dt_s, float tau_s);
double rw_lt_lag_alpha_f64(double dt_s, double tau_s);
/**
 * One lag step of one value: t_k + alpha (t_qs_k - t_k) (the backward Euler step above, alpha from
 * rw_lt_lag_alpha_*).  Inline: the estimator takes it once per depth node in its update window.
 */
static inline float rw_lt_lag_step_f32(float t_k, float t_qs_k, float alpha) { return t_k + alpha * (t_qs_k - t_k); }
static inline double rw_lt_lag_step_f64(double t_k, double t_qs_k, double alpha)
{
    return t_k + alpha * (t_qs_k - t_k);
}

/** The coolant and oil temperatures a liner profile is made from: finite and within
 *  (RW_LT_T_MIN_K, RW_LT_T_MAX_K), else unknown (a sensor's garbage: ET1's raw 0 decodes as 0.15 K). */
#define RW_LT_T_MIN_K 200.0
#define RW_LT_T_MAX_K 450.0

/** Which temperatures a profile was made from (rw_lt_temps_*). */
typedef enum {
    RW_LT_TEMPS_OK = 0,          /**< both known */
    RW_LT_TEMPS_COOLANT_SUB = 1, /**< coolant unknown: the oil temperature plus the rated difference */
    RW_LT_TEMPS_OIL_SUB = 2,     /**< oil unknown: the coolant temperature minus the rated difference */
    RW_LT_TEMPS_RATED = 3        /**< both unknown: the rated temperatures (the hottest normal state, the
                                      thinnest films: wear over- rather than under-estimated) */
} rw_lt_temps_t;

/** 1 when t_k is a known temperature (finite, within the range above), else 0. */
int rw_lt_temp_known_f32(float t_k);
int rw_lt_temp_known_f64(double t_k);

/**
 * The one fallback rule of both sides: the deviations *dtc_k = T_c - t_coolant0_k and *dto_k =
 * T_o - t_oil0_k to evaluate the profile at, from the given t_coolant_k, t_oil_k (each NaN, or
 * outside the range above: unknown) and the rated t_coolant0_k, t_oil0_k.  One unknown: it keeps
 * the rated difference to the other (dT_c = dT_o); both: 0, 0.  Pure, O(1).
 */
rw_lt_temps_t rw_lt_temps_f32(float t_coolant_k, float t_oil_k, float t_coolant0_k, float t_oil0_k, float *dtc_k,
                              float *dto_k);
rw_lt_temps_t rw_lt_temps_f64(double t_coolant_k, double t_oil_k, double t_coolant0_k, double t_oil0_k,
                              double *dtc_k, double *dto_k);

/**
 * A view of reduced-form tables: flat arrays owned by the caller.  Value (i, j, k) of dt0_k, s_cool,
 * s_oil at [i st_speed + j st_load + k]; IMEP node (i, j) at imep_pa[i st_imep + j].
 *  - n_speed >= 1, n_load >= 1, n_z >= 2;
 *  - speed_rpm increasing; each speed's IMEP nodes increasing;
 *  - depths z_m increasing [m from the liner top], or z_m NULL: uniform, z_k = k dz_m (dz_m > 0).
 */
#define RW_LT_TAB_FIELDS(T)                                                                            \
    unsigned n_speed, n_load, n_z;                                                                     \
    unsigned st_speed, st_load, st_imep;                                                               \
    const T *speed_rpm; /**< [n_speed] [rpm] */                                                        \
    const T *imep_pa;   /**< IMEP of each (speed, load) node [Pa] */                                    \
    const T *z_m;       /**< [n_z] depths [m], or NULL (uniform) */                                     \
    T dz_m;             /**< uniform depth step [m] (z_m NULL) */                                        \
    const T *dt0_k;     /**< T_w - T_c0 at (T_c0, T_o0) [K] */                                           \
    const T *s_cool;    /**< dT_w / dT_c [-] */                                                          \
    const T *s_oil;     /**< dT_w / dT_o [-] */                                                          \
    T t_coolant0_k, t_oil0_k; /**< the reference (rated) temperatures [K] */
typedef struct { RW_LT_TAB_FIELDS(float) } rw_lt_tab_f32_t;
typedef struct { RW_LT_TAB_FIELDS(double) } rw_lt_tab_f64_t;

/** The four (speed, load) corners of one operating point and their weights (sum 1): offsets into
 *  dt0_k / s_cool / s_oil of depth node 0. */
#define RW_LT_MIX_FIELDS(T) \
    unsigned off[4];        \
    T w[4];
typedef struct { RW_LT_MIX_FIELDS(float) } rw_lt_mix_f32_t;
typedef struct { RW_LT_MIX_FIELDS(double) } rw_lt_mix_f64_t;

/**
 * Bracket v in the increasing list a[0 .. n-1]: *i and the weight *f of a[*i + 1], clamped
 * (v <= a[0] or NaN: 0, 0; v >= a[n-1]: n - 2, 1; n < 2: 0, 0).  O(n).
 */
void rw_lt_bracket_f32(unsigned n, const float *a, float v, unsigned *i, float *f);
void rw_lt_bracket_f64(unsigned n, const double *a, double v, unsigned *i, double *f);

/** The corners and weights of (speed_rpm, imep_pa) in t (clamped axes). */
void rw_lt_mix_f32(const rw_lt_tab_f32_t *t, float speed_rpm, float imep_pa, rw_lt_mix_f32_t *mx);
void rw_lt_mix_f64(const rw_lt_tab_f64_t *t, double speed_rpm, double imep_pa, rw_lt_mix_f64_t *mx);

/**
 * T_w - T_c0 [K] at depth node k (< n_z) of the operating point mx, with dtc_k = T_c - T_c0 and
 * dto_k = T_o - T_o0: sum over the corners of w (dt0 + s_c dtc + s_o dto).  O(1).
 */
float rw_lt_mix_node_f32(const rw_lt_tab_f32_t *t, const rw_lt_mix_f32_t *mx, unsigned k, float dtc_k, float dto_k);
double rw_lt_mix_node_f64(const rw_lt_tab_f64_t *t, const rw_lt_mix_f64_t *mx, unsigned k, double dtc_k,
                          double dto_k);

/** T_w [K] at (speed, IMEP, coolant, oil, depth z_m): the whole reduced form, depth clamped to the
 *  table's nodes. */
float rw_lt_tab_eval_f32(const rw_lt_tab_f32_t *t, float speed_rpm, float imep_pa, float t_coolant_k, float t_oil_k,
                         float z_m);
double rw_lt_tab_eval_f64(const rw_lt_tab_f64_t *t, double speed_rpm, double imep_pa, double t_coolant_k,
                          double t_oil_k, double z_m);

#endif /* RW_LT_H */
