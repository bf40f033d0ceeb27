/**
 * @file rs_wear.h
 * @brief Reference solver: adhesive wear of the ring faces and of the liner
 *        from the asperity pressure of a periodic ring-pack cycle.
 *
 * Wear law, the study's Eq. 19 (an Archard law, Archard 1953, J. Appl. Phys.
 * 24, 981: V = K W s / (3 p_m), the 3 from a hemispherical wear particle),
 * applied per unit area:
 *
 *     dh_wear / ds = kappa p_asp / (3 sigma_s)
 *
 * h_wear the radial wear depth [m], s the sliding distance [m], p_asp the
 * local Greenwood-Tripp asperity pressure [Pa] (W_A per unit area),
 * sigma_s the yield limit [Pa] of the surface that wears (the study's
 * "yield limits of material": liner [liner] yield_pa for the liner, the
 * ring's [ring.N] yield_pa for its face) and kappa the dimensionless wear
 * constant ([wear] kappa, one value for both surfaces, as in the study).
 *
 * Ring face: every film cell (i across the face, j along the circumference)
 * slides the piston's path |dx| per step; wear_ij += K p_ij |dx|.
 *
 * Liner: a grid of depth bins [k dz, (k+1) dz) from the liner top (the
 * piston crown at TDC; rs_cycle.h) times nt circumferential bins of
 * 360/nt deg from bore angle 0.  Ring face cell i covers the depths
 * [position + x + (x_frac_i -/+ 0.5/nx + 0.5) B] at piston travel x; over a
 * step the piston moves monotonically from x0 to x1 (steps are split at the
 * dead centres), so the liner point z is under the cell for the travel
 * measure |[z - b, z - a] ∩ [x_lo, x_hi]|.  Its integral over a bin
 * (rs_wear_overlap_m2) is exact: the wear credited to a bin that the cell
 * covers partially is proportional to the overlap.  Circumferentially, cell j
 * covers the bore arc from the gap end (the gap centre at the ring's
 * gap_angle_deg, gap_width_m wide) and is credited to the angle bins by arc
 * overlap: the bore under the gap receives no wear from that ring.
 * The asperity pressure of a step is the mean of its two end levels
 * (trapezoidal in time; the cycle is periodic).
 *
 * Conservation: the liner wear volume credited to the grid equals the
 * Archard volume kappa/(3 sigma_s) sum W_A |dx| of each ring (to rounding;
 * rs_wear_t keeps both).
 *
 * Units: SI, wear depths [m], volumes [m^3].  Ownership: rs_wear_t owns its
 * arrays (rs_wear_free).  No global state: reentrant.
 */
#ifndef RS_WEAR_H
#define RS_WEAR_H

#include "rs_config.h"
#include "rs_cycle.h"

/** Eq. 19 over a sliding distance s_m at a constant asperity pressure p_pa: the wear depth [m]. */
double rs_wear_archard_depth_m(double kappa, double sigma_s_pa, double p_pa, double s_m);

/**
 * Integral over the bin z in [z0_m, z1_m] of the piston-travel measure for
 * which a face segment at depths [a_m, b_m] (at zero travel) covers z while the
 * travel sweeps [x_lo_m, x_hi_m]:  int_{z0}^{z1} |[z - b, z - a] ∩ [x_lo, x_hi]| dz  [m^2].
 * Exact (piecewise quadratic antiderivative); over all z it is (b - a)(x_hi - x_lo).
 */
double rs_wear_overlap_m2(double z0_m, double z1_m, double a_m, double b_m, double x_lo_m, double x_hi_m);

typedef struct {
    int rings;
    int nx, ny;                          /**< ring face mesh (the cycle's film mesh) */
    double *x_frac;                      /**< [nx] cell centres across the face / B (-0.5 top .. 0.5 bottom) */
    double *dy_frac;                     /**< [ny] cell sizes along the circumference / L */
    double *ring_wear_m[RS_MAX_RINGS];   /**< [ny][nx] wear depth of each ring face */
    int nz, nt;                          /**< liner grid: depth bins x angle bins */
    double dz_m;                         /**< depth bin size (bins from the liner top) */
    double *liner_wear_m[RS_MAX_RINGS];  /**< [nt][nz] liner wear depth caused by each ring */
    double liner_volume_m3[RS_MAX_RINGS]; /**< Archard volume removed from the liner by each ring */
    double ring_volume_m3[RS_MAX_RINGS];  /**< Archard volume removed from each ring face */
    double sliding_m;                    /**< sliding distance accumulated (one ring point) */
    double cycles;                       /**< engine cycles accumulated */
} rs_wear_t;

/**
 * Set up an empty wear state for the pack of cfg on the cycle mesh of res
 * (nx, ny, x_frac, dy_frac), depth bins of dz_m over every ring's swept
 * length and nt angle bins.  Returns RS_OK, RS_E_ARG or RS_E_MEM.
 */
rs_status_t rs_wear_init(rs_wear_t *w, const rs_config_t *cfg, const rs_cycle_res_t *res, double dz_m, int nt,
                         rs_err_t *err);
void rs_wear_free(rs_wear_t *w);

/**
 * Add n_cycles repetitions of the reported (periodic) cycle of res, whose
 * asperity pressure fields must have been kept (opt.keep_p_asp = 1), with the
 * wear constant kappa.  Kinematics from cfg (stroke, rod, speed_rpm).
 * Returns RS_OK or RS_E_ARG (mesh mismatch, no fields, bad numbers).
 */
rs_status_t rs_wear_add_cycle(rs_wear_t *w, const rs_config_t *cfg, const rs_cycle_res_t *res, double kappa,
                              double n_cycles, rs_err_t *err);

/**
 * Add one step of ring `ring` (a transient, rs_transient.h): the asperity fields p0_pa at its
 * start and p1_pa at its end ([ny][nx] on w's mesh, trapezoidal in time), the piston sweeping
 * from crank angle th0_deg to th1_deg (0 < th1 - th0 <= 180; split at the dead centre inside).
 * The same arithmetic per step as rs_wear_add_cycle; w->cycles and w->sliding_m unchanged (so
 * different rings may be added from different threads).  RS_OK, RS_E_ARG or RS_E_MEM.
 */
rs_status_t rs_wear_add_step(rs_wear_t *w, const rs_config_t *cfg, int ring, const double *p0_pa,
                             const double *p1_pa, double th0_deg, double th1_deg, double kappa, rs_err_t *err);
/** Add b into a (same grid and mesh); returns RS_OK or RS_E_ARG. */
rs_status_t rs_wear_add(rs_wear_t *a, const rs_wear_t *b);

/** Liner wear of ring `ring` (-1: all rings) in bin (iz, it) [m]. */
double rs_wear_liner_m(const rs_wear_t *w, int ring, int iz, int it);

/**
 * Circumferential mean of the liner wear at depth_m [m] (ring -1: all),
 * linear between bin centres (clamped to the first/last bin).
 */
double rs_wear_liner_mean_at_m(const rs_wear_t *w, int ring, double depth_m);

/** Largest liner wear over the grid (all rings) and its bin centre. */
double rs_wear_liner_max_m(const rs_wear_t *w, double *depth_m, double *theta_deg);

/** Liner wear volume credited to the grid by ring `ring` (-1: all) [m^3]. */
double rs_wear_liner_grid_volume_m3(const rs_wear_t *w, const rs_config_t *cfg, int ring);

/** Depth of the centre of depth bin iz [m]; angle of the centre of angle bin it [deg]. */
double rs_wear_depth_m(const rs_wear_t *w, int iz);
double rs_wear_theta_deg(const rs_wear_t *w, int it);

#endif
