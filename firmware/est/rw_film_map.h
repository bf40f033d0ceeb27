/**
 * @file rw_film_map.h
 * @brief Film maps of the estimator: hydrodynamic film force and friction
 *        of one ring from its tables (rw_cal.h), and the asperity load,
 *        contact area and the sub-strip shares of the asperity load.
 *
 * Pure functions on a const rw_cal_ring_t (flash), float32, reentrant,
 * O(1): no loops beyond fixed table corners.  Inputs outside the tables are
 * clamped to their ends and reported by the return flag (never NaN for
 * finite inputs).  Method: firmware/est/rw_cal.h, docs/ESTIMATOR.md.
 */
#ifndef RW_FILM_MAP_H
#define RW_FILM_MAP_H

#include "rw_cal.h"

/** Flags returned by the evaluators. */
#define RW_FM_CLAMP_LO 1u /**< film below the table: evaluated at its first node */
#define RW_FM_CLAMP_HI 2u /**< film above the table */

/** One evaluation of the film maps at h0, with the derivatives along h0. */
typedef struct {
    float load_n;    /**< film force above the cavity pressure, whole ring [N] */
    float fric_n;    /**< film friction, whole ring [N] */
    float dload_npm; /**< d load_n / d h0 [N/m] (the squeeze term through dmu_sq) */
    float dwasp_n;   /**< face-deformation correction of the asperity load at this forcing [N]
                      *   (add to rw_fm_asp's W_A, clamp >= 0); load_n includes its own */
    float ddwasp_npm; /**< its slope along h0 (degree-1 scaling in R1) [N/m] */
} rw_fm_out_t;

RW_STATIC_ASSERT(sizeof(rw_fm_out_t) == 20u, rw_fm_out_t_size);

/**
 * Hydrodynamic film of ring r at h0_m [m] with mu_u = mu U [Pa m] (liner
 * velocity relative to the ring, + down the bore), mu_sq = mu dh0/dt [Pa m],
 * dmu_sq = d mu_sq / d h0 [Pa] (the implicit squeeze: mu_sq is linear in h0)
 * and dp_pa = p_above - p_below [Pa].  The derivatives are exact for the
 * interpolated map (piecewise linear in the direction, linear in q; at a
 * triangle edge one side's).  Friction has no derivative (the balance
 * does not need it; its output is taken at the last evaluation).
 * Face deformation (rw_cal.h dload / dwasp, first order in the compliance):
 * load_n includes dF = R1^2 B L G_dload (bounded by half the rigid load),
 * dwasp_n = R1 B L G_dwasp; their slopes along h0 are taken from the
 * scaling in R1 alone (the maps' own q and direction slopes neglected).  Cost: fixed, one triangle in two q slices.
 * @return 0 or RW_FM_CLAMP_* flags (clamped: the film-axis derivative is 0)
 */
unsigned rw_fm_film(const rw_cal_ring_t *r, float h0_m, float mu_u, float mu_sq, float dmu_sq, float dp_pa,
                    rw_fm_out_t *out);

/** Asperity contact of one ring at one h0. */
typedef struct {
    float w_n;       /**< Greenwood-Tripp asperity load, whole ring [N] */
    float dw_npm;    /**< d w_n / d h0 [N/m] (<= 0) */
    float dlnw_pm;   /**< d ln w_n / d h0 [1/m] (0 above the table) */
    float a_c_m2;    /**< real contact area [m^2] */
    float dlnac_pm;  /**< d ln a_c_m2 / d h0 [1/m] */
    uint8_t row;     /**< nearest row of the face distribution (rw_cal_face_t sub_cum / sub_int) */
} rw_fm_asp_t;

RW_STATIC_ASSERT(sizeof(rw_fm_asp_t) <= 24u, rw_fm_asp_t_size);

/**
 * Greenwood-Tripp asperity load, its slope, the real contact area and the
 * face-distribution row of ring r at h0_m.  Below the table ln W_A and ln A_c
 * are continued linearly; above it everything is 0.
 * @return 0 or RW_FM_CLAMP_* flags
 */
unsigned rw_fm_asp(const rw_cal_ring_t *r, float h0_m, rw_fm_asp_t *a);

/**
 * Viscosity [Pa s] of the oil at t_k [K] and gauge pressure p_gauge_pa [Pa]:
 * Roelands (model/tribo/rw_lube) from the calibration's table: ln mu0 linear in T
 * between 10 K nodes, ln(mu / mu0) = p (c1 + c2 p) fitted per node;
 * clamped to the table (300..500 K, 0..40 MPa).
 */
float rw_fm_mu_pas(const rw_cal_t *c, float t_k, float p_gauge_pa);

/** The same, and the viscosity at the same temperature and p = 0 in *mu0_pas. */
float rw_fm_mu2_pas(const rw_cal_t *c, float t_k, float p_gauge_pa, float *mu0_pas);

#endif /* RW_FILM_MAP_H */
