/**
 * @file rw_ring_est.h
 * @brief One ring of the estimator over one crank sample: axial flank,
 *        radial force balance for h0 (study Eq. 14) with the film map
 *        (rw_film_map), asperity load, friction, film temperature.
 *
 * Mirrors host_sim/solver/film/rs_ringdyn step by step with the reduced film: the same
 * flank rule, back load, film temperature (liner temperature plus the mean
 * Couette heating of the previous step's viscosity), cavity pressure (the
 * lower edge pressure) and friction law.  The squeeze velocity is the
 * variable-step BDF2 derivative of h0 (backward Euler for the first step and
 * after a reset), as the reference's storage term.
 *
 * Force balance: Newton on h0 with the maps' exact slope (rw_fm_film and
 * rw_fm_asp give d/dh0, the implicit squeeze included), started from the
 * quadratic extrapolation of the last three steps (the linear one after a
 * step whose correction exceeded RW_RING_DX_ACC sigma); the step ends with the
 * Newton update of its last evaluation (outputs linearised there, the
 * asperity load evaluated at the final h0), so one evaluation per step is a
 * linearly implicit (Rosenbrock-Euler type) step of the stiff squeeze
 * equation.  Another evaluation is made while the Newton step exceeds
 * RW_RING_DX_ACC sigma, up to max_evals <= RW_RING_MAX_EVALS; a bracket of
 * the root (the residual decreases in h0) keeps every iterate inside it.
 * A step whose last Newton step is still above RW_RING_DX_ACC sigma and
 * whose remaining error, estimated from that step and the slope change since
 * the previous evaluation (|g''| dx^2 / 2|g'|), exceeds RW_RING_ERR_ACC sigma
 * (or cannot be estimated) is flagged RW_RING_F_NOCONV; h0 is always clamped to
 * [RW_RING_H0_MIN_SIGMA sigma, RW_RING_H0_MAX_M].
 *
 * State: caller-owned rw_ring_est_t, one per ring; not reentrant per
 * instance.  float32.
 */
#ifndef RW_RING_EST_H
#define RW_RING_EST_H

#include "rw_cal.h"
#include "rw_film_map.h"
#include "rw_lube.h"

#define RW_RING_MAX_EVALS 4          /**< film-map evaluations per step (fixed bound) */
#define RW_RING_DX_ACC 0.02f         /**< Newton step / sigma below which the step ends (residual ~ step^2) */
#define RW_RING_ERR_ACC 0.005f       /**< estimated remaining error / sigma above which a step is unconverged */
#define RW_RING_H0_MAX_M 100e-6f     /**< radial collapse stop, as the reference */
#define RW_RING_H0_MIN_SIGMA (-3.0f) /**< lowest h0 / sigma (physical clamp) */
#define RW_RING_K_OIL_WPMK 0.13f     /**< oil thermal conductivity, as rs_ringdyn */
#define RW_RING_P_ATM_PA 101325.0f   /**< gauge reference of the lubricant laws */

/** Flags of one step. */
#define RW_RING_F_NOCONV 1u    /**< evaluations used up, the estimated remaining error above RW_RING_ERR_ACC sigma */
#define RW_RING_F_COLLAPSE 2u  /**< radial collapse (h0 at the stop) */
#define RW_RING_F_CLAMP 4u     /**< h0 or the film outside the tables (clamped) */

/** Inputs of one step. */
typedef struct {
    float v_piston_mps;   /**< + toward BDC */
    float a_piston_mps2;
    float p_above_pa, p_below_pa; /**< gas pressures at the ring's edges [Pa abs] */
    float t_liner_k;      /**< liner temperature at the ring [K] */
    float dt_s;           /**< time since the previous step [s], > 0 */
} rw_ring_in_t;

/** Results of one step. */
typedef struct {
    float h0_m, h_min_m;
    float w_hydro_n, w_asp_n;   /**< radial loads [N] */
    float f_hydro_n, f_asp_n;   /**< friction on the ring [N], sign as the reference */
    float a_c_m2;               /**< real contact area [m^2] */
    float t_film_k, mu_pas;
    uint8_t dist_row;           /**< face distribution of w_asp (rw_fm_asp_t.row) */
    uint8_t evals, flags;
} rw_ring_out_t;

/** Per-ring state. */
typedef struct {
    float h0_1, h0_2, h0_3; /**< h0 of the previous three steps [m] */
    float dt_1;             /**< the previous step [s] */
    float slope;            /**< d residual / d h0 of the last step [N/m] (< 0; fallback slope) */
    float f_prev_down_n;    /**< previous friction (flank rule) */
    float mu_prev_pas;      /**< viscosity at p = 0 and the previous film temperature */
    float p_film_pa;        /**< previous mean film pressure above the cavity [Pa] (effective viscosity) */
    float t_1;              /**< film temperature of the previous step [K] (the oil's thermal expansion) */
    uint8_t levels;         /**< 0..3 stored time levels (3: and the last two steps equal) */
    int8_t flank;
    uint8_t last_noconv;    /**< the previous step's last correction exceeded RW_RING_DX_ACC sigma (next predictor: the line) */
    uint8_t pad_;
} rw_ring_est_t;

RW_STATIC_ASSERT(sizeof(rw_ring_est_t) <= 44u, rw_ring_est_t_size);
RW_STATIC_ASSERT(sizeof(rw_ring_out_t) <= 40u, rw_ring_out_t_size);

/** Reset the state (h0 = 3 sigma, as the reference starts). */
void rw_ring_est_init(rw_ring_est_t *s, const rw_cal_t *cal, unsigned ring);

/** Forget the time history (after a gap): the next step is backward Euler. */
void rw_ring_est_reset_history(rw_ring_est_t *s);

/** One step with at most max_evals (1..RW_RING_MAX_EVALS) film-map evaluations; always completes
 * (see the file comment).  @return out->flags */
unsigned rw_ring_est_step(rw_ring_est_t *s, const rw_cal_t *cal, unsigned ring, const rw_ring_in_t *in,
                          unsigned max_evals, rw_ring_out_t *out);

#endif /* RW_RING_EST_H */
