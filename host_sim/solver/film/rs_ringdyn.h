/**
 * @file rs_ringdyn.h
 * @brief Reference solver: one piston ring over one time step - film
 *        (rs_film), asperity contact, radial force balance for h0, axial
 *        flank, friction, friction power and film temperature.
 *
 * Frame: the ring face, x axial from -B/2 (top, combustion side) to +B/2
 * (bottom), y along the circumference from one gap end to the other
 * (length L = pi D - gap).  The liner slides at U = -v_piston in +x.
 *
 * Radial force balance (study Eq. 14, per ring):
 *   F_G + F_e = F_z + W_A
 *   F_G = p_back * h_b * L_b           gas on the ring's inner face (height h_b, length
 *                                      L_b = pi D_b - gap; docs/GAS.md)
 *   F_e = p_e * B * L                  ring tension as a specific pressure
 *   F_z = integral of the film pressure over the face (absolute, like F_G)
 *   W_A = integral of the Greenwood-Tripp asperity pressure (Eq. 10)
 * solved for h0 by a bracketed secant (Illinois) iteration to a relative
 * residual below RS_RINGDYN_TOL, each evaluation a full film solve with the
 * squeeze term taken by BDF2 from the committed previous steps (a step
 * BDF2 cannot balance is redone with backward Euler and flagged).
 *
 * Axial balance (study Eq. 8, quasi-static): the ring sits on the lower
 * groove flank when (p_above - p_below) w_r L + F_friction,down - M a + M g
 * > 0 and on the upper flank otherwise; the groove behind the ring then
 * holds p_above resp. p_below (gas reaches the back across the free
 * flank).  Evaluated with the friction of the previous step.
 *
 * Friction (Eq. 9): hydrodynamic shear on the liner with the Patir-Cheng
 * shear-stress factors (rs_film) plus asperity friction tau0 A_c + alpha0 W_A.
 * Power = |F| |v|; heat flux = power / (B L).
 *
 * Film temperature: T = T_liner(depth) + mu U^2 / (12 k_oil), the mean
 * temperature rise of a Couette film heated by its own shear and cooled
 * through both walls at the liner temperature (the ring is taken at the
 * liner temperature too); explicit in mu (previous step).
 *
 * Elastic deformation (Eq. 5-6, rs_elastic, DC-FFT): computed on a uniform
 * auxiliary grid (nx x ny_elastic cells over the face), the film's graded
 * y cells rebinned onto it area-conservatively and the deformation
 * interpolated back linearly; the load is the film pressure above the
 * lower of the two edge gas pressures.  With one film row (ny = 1) that
 * whole map is linear in the row's nx pressures: it is tabulated once as a
 * dense nx x nx matrix (nx transforms at creation) and applied as a
 * matrix-vector product, O(nx^2) per iteration instead of a transform.
 *
 * Ownership: rs_ringdyn_t owns its film solver and elastic plan; not
 * thread-safe per object; different rings may run in parallel.
 */
#ifndef RS_RINGDYN_H
#define RS_RINGDYN_H

#include "rs_asp.h"
#include "rs_film.h"
#include "rw_lube.h"

#define RS_RINGDYN_TOL 1e-7
/** Largest h0 [m]: when the film's gas pressure exceeds the back load even
 * here the ring is radially collapsed (pulled back into its groove; the
 * groove's reaction closes the balance, out->collapsed).  100 um: far above
 * any lubricating film (the film then carries only the edge pressures) and
 * well inside a groove's radial back clearance (~0.5..1 mm). */
#define RS_RINGDYN_H0_MAX_M 100e-6
/** Smallest h0 in composite roughnesses: at h = -3 sigma the Greenwood-Tripp
 * load is ~1e4 times that at h = 0; a balance that needs more is failed
 * (clamped, counted) instead of letting the iteration run away. */
#define RS_RINGDYN_H0_MIN_SIGMA (-3.0)
#define RS_RINGDYN_K_OIL_WPMK 0.13 /* thermal conductivity of mineral oil [W/(m K)], e.g. Stachowiak & Batchelor, Engineering Tribology, Table 2.x: 0.12-0.15 */

typedef struct {
    /* geometry */
    double width_m;        /**< axial height B of the running face */
    double radial_width_m; /**< radial width w_r (axial balance) */
    double back_height_m;  /**< height h_b of the ring's inner face loaded by the groove gas */
    double back_circ_m;    /**< circumferential length L_b of that face, pi D_b - gap */
    double circ_m;         /**< circumferential length L of the face */
    rs_film_geo_fn geo;    /**< face + bore shape */
    void *geo_ctx;
    int nx, ny;            /**< film mesh (ny = 1: no circumferential variation) */
    double y_grading;      /**< film mesh grading towards the gap ends */
    int ny_elastic;        /**< uniform auxiliary grid for the deformation; 0 = rigid */
    int elastic_fft_always; /**< 1: DC-FFT at every EHL iteration even for ny = 1 (default 0: tabulated row matrix) */
    /* material and contact */
    double e_star_pa;
    double sigma_m;        /**< composite roughness */
    double vr_diff;        /**< Vr1 - Vr2 (ring surface 1) */
    double gamma;
    double eta_beta_sigma, sigma_over_beta;
    rs_asp_t asp;          /**< asperity contact law (rs_asp.h) at these eta beta sigma, sigma / beta */
    double alpha0, tau0_pa;
    double p_elastic_pa;   /**< ring tension as a specific pressure */
    double mass_kg;
    int smooth;            /**< flow factors off */
    /* oil */
    rw_roelands_f64_t roelands;
    rw_dh_f64_t dh;
    rs_cav_t cav;
    double p_cav_pa;       /**< cavitation pressure above the lower edge gas pressure [Pa] (0: the cavity holds that gas) */
    double fill_in;        /**< JFO inlet fill fraction */
} rs_ringdyn_model_t;

typedef struct {
    double v_piston_mps;   /**< + toward BDC */
    double a_piston_mps2;
    double p_above_pa, p_below_pa;
    double t_liner_k;
    double dt_s;           /**< > 0 */
} rs_ringdyn_in_t;

typedef struct {
    double h0_m, h_min_m;
    double w_hydro_n, w_asp_n;   /**< radial loads [N] */
    double f_hydro_n, f_asp_n;   /**< friction on the ring, + toward BDC [N] */
    double power_w, heat_flux_wpm2;
    double p_back_pa, t_film_k, p_max_pa;
    double residual_rel;         /**< |F_G + F_e - F_z - W_A| / (F_G + F_e) */
    int flank;                   /**< +1 lower, -1 upper */
    int evals;                   /**< film solves in this step */
    int film_iters;              /**< film solver iterations in this step (all solves) */
    int film_converged;
    int film_restarts;           /**< film solves redone damped after a diverged EHL iteration */
    int bdf1;                    /**< 1: redone with backward Euler after BDF2 failed */
    int collapsed;               /**< 1: radial collapse, h0 at RS_RINGDYN_H0_MAX_M (residual_rel 0) */
    /* the step's film forcing (for offline analysis of the reference) */
    double u_mps;                /**< liner velocity relative to the ring, +x [m/s] */
    double p_above_pa, p_below_pa, p_cav_pa;
} rs_ringdyn_out_t;

typedef struct rs_ringdyn rs_ringdyn_t;

rs_ringdyn_t *rs_ringdyn_create(const rs_ringdyn_model_t *m);
void rs_ringdyn_free(rs_ringdyn_t *r);
/** Solve one step; returns 0, or -1 when the force balance could not be bracketed/solved. */
int rs_ringdyn_step(rs_ringdyn_t *r, const rs_ringdyn_in_t *in, rs_ringdyn_out_t *out);
/**
 * Change the surface roughnesses (running-in, rs_runin.h) from the next step on: the composite
 * sigma = sqrt(sigma_ring^2 + sigma_liner^2), Vr1 - Vr2, and the Greenwood-Tripp parameters
 * eta beta sigma and sigma / beta in proportion to sigma (asperity density eta and summit radius
 * 1/beta kept from the model's new surfaces).  Both rms values > 0 [m].
 */
void rs_ringdyn_set_roughness(rs_ringdyn_t *r, double sigma_ring_m, double sigma_liner_m);
/** Accept the last step as the previous time level. */
void rs_ringdyn_commit(rs_ringdyn_t *r);
/**
 * The film solve's operating point of a step of m at liner velocity u_mps, the pressures above and
 * below the ring, film temperature t_film_k and step dt_s (what rs_ringdyn_step solves at each h0;
 * h0_m, dh0dt_mps, the deformation and the time scheme left 0: the caller's).  For tools that
 * re-solve a step from its rs_ringdyn_out_t (host_sim/tools/).
 */
void rs_ringdyn_film_op(const rs_ringdyn_model_t *m, double u_mps, double p_above_pa, double p_below_pa,
                        double t_film_k, double dt_s, rs_film_op_t *op);
/** The film solver (fields of the last step). */
const rs_film_t *rs_ringdyn_film(const rs_ringdyn_t *r);
/** Asperity pressure field of the last step [Pa] (nx*ny, x fastest). */
const double *rs_ringdyn_p_asp(const rs_ringdyn_t *r);
/** ny == 1 with deformation: the row's nx x nx influence matrix [m/Pa] (v_i = sum_k a[i nx + k] p_k,
 * before the crown reference is taken); NULL otherwise. */
const double *rs_ringdyn_amat(const rs_ringdyn_t *r);

#endif
