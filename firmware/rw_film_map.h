/**
 * @file rw_film_map.h
 * @brief Film maps of the estimator: hydrodynamic film force and friction
 *        of one ring from its tables (rw_cal.h), and the asperity load,
 *        contact area and the sub-strip shares of the asperity load.
 *
 * Pure functions on a const rw_cal_ring_t (flash), float32, reentrant,
 * O(1): no loops beyond fixed table corners.  Inputs outside the tables are
 * clamped to their ends and reported by the return flag (never NaN for
 * finite inputs).  Method: firmware/rw_cal.h, docs/ESTIMATOR.md.
 */
#ifndef RW_FILM_MAP_H
#define RW_FILM_MAP_H

#include "rw_cal.h"

/** Flags returned by the evaluators. */
#define RW_FM_CLAMP_LO 1u /**< film below the table: evaluated at its first node */
#define RW_FM_CLAMP_HI 2u /**< film above the table */

/** Film forcing of one evaluation, prepared once per h0. */
typedef struct {
    float load_n; /**< film force above the cavity pressure, whole ring [N] */
    float fric_n; /**< film friction, whole ring [N] (only when asked for) */
    float dwasp_n; /**< deformation correction of the asperity load at this forcing [N] (add to rw_fm_asp's W_A, clamp >= 0); load_n includes its own */
} rw_fm_out_t;

/**
 * Hydrodynamic film of ring r at h0_m [m] with mu_u = mu U [Pa m] (liner
 * velocity relative to the ring, + down the bore), mu_sq = mu dh0/dt [Pa m]
 * and dp_pa = p_above - p_below [Pa].  want_fric = 0 skips the friction map.
 * @return 0 or RW_FM_CLAMP_* flags
 */
unsigned rw_fm_film(const rw_cal_ring_t *r, float h0_m, float mu_u, float mu_sq, float dp_pa, int want_fric,
                    rw_fm_out_t *out);

/** Distribution of the asperity load over the face: the two cumulative-share rows around h0
 * (rw_cal_ring_t.sub_cum) and the weight of the second. */
typedef struct {
    const uint16_t *cum0, *cum1;
    float w;
} rw_fm_dist_t;

/**
 * Greenwood-Tripp asperity load of the whole ring [N] at h0_m; optionally
 * the real contact area [m^2] (a_c_m2) and the distribution of the load
 * over the face (dist, may be NULL).  Below the
 * table ln W_A is continued linearly; above it W_A = A_c = 0.
 * @return 0 or RW_FM_CLAMP_* flags
 */
unsigned rw_fm_asp(const rw_cal_ring_t *r, float h0_m, float *w_asp_n, float *a_c_m2, rw_fm_dist_t *dist);

/**
 * Viscosity [Pa s] of the oil at t_k [K] and gauge pressure p_gauge_pa [Pa]:
 * Roelands (model/rw_lube) from the calibration's table, ln mu bilinear;
 * clamped to the table (300..500 K, 0..40 MPa).
 */
float rw_fm_mu_pas(const rw_cal_t *c, float t_k, float p_gauge_pa);

/** The same, and the viscosity at the same temperature and p = 0 in *mu0_pas. */
float rw_fm_mu2_pas(const rw_cal_t *c, float t_k, float p_gauge_pa, float *mu0_pas);

#endif /* RW_FILM_MAP_H */
