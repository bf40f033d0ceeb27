/* One ring of the estimator over one sample.  See rw_ring_est.h. */
#include "rw_ring_est.h"

#include "rw_film_map.h"
#include "rw_math.h"

/* mean film pressure above the cavity at which the effective viscosity is
 * taken (fraction of the previous step's F' / (B L)); docs/ESTIMATOR.md */
#ifndef RING_P_EFF_FRAC
#define RING_P_EFF_FRAC 1.0f
#endif

void rw_ring_est_init(rw_ring_est_t *s, const rw_cal_t *cal, unsigned ring)
{
    const rw_cal_ring_t *r = &cal->ring[ring];
    s->h0_1 = 3.0f * r->sigma_m;
    s->h0_2 = s->h0_1;
    s->h0_3 = s->h0_1;
    s->dt_1 = 0.0f;
    s->slope = 0.0f;
    s->f_prev_down_n = 0.0f;
    s->mu_prev_pas = cal->roelands.mu0_pas;
    s->p_film_pa = 0.0f;
    s->t_1 = 0.0f;
    s->levels = 0u;
    s->last_noconv = 0u;
    s->pad_ = 0u;
    s->flank = 1;
}

void rw_ring_est_reset_history(rw_ring_est_t *s)
{
    s->levels = 0u;
}

unsigned rw_ring_est_step(rw_ring_est_t *s, const rw_cal_t *cal, unsigned ring, const rw_ring_in_t *in,
                          unsigned max_evals, rw_ring_out_t *out)
{
    const rw_cal_ring_t *r = &cal->ring[ring];
    const float u = -in->v_piston_mps, pa = in->p_above_pa, pb = in->p_below_pa, dp = pa - pb;
    const float h_lo = RW_RING_H0_MIN_SIGMA * r->sigma_m;
    const float p_cav = pa < pb ? pa : pb;
    const float idt = 1.0f / in->dt_s;
    float t_film, mu, mu0, f_net, mu_u, sq_c0, sq_hist;
    float x, xn = 0.0f, dx = 0.0f, res = 0.0f, jac = 0.0f, lo = h_lo, hi = RW_RING_H0_MAX_M;
    float x_prev = s->h0_1, jac_prev = s->slope; /* the previous evaluation (the curvature estimate) */
    int have_lo = 0, have_hi = 0, conv = 0;
    rw_fm_out_t fo;
    rw_fm_asp_t as;
    unsigned it, evals = 0u, flags = 0u;

    /* axial flank from the previous step's friction (rs_ringdyn), back pressure, viscosity at the
     * film temperature and the effective pressure (docs/ESTIMATOR.md) */
    s->flank = (int8_t)((dp * r->flank_m2 + s->f_prev_down_n - r->mass_kg * in->a_piston_mps2 + r->weight_n >= 0.0f)
                            ? 1
                            : -1);
    t_film = in->t_liner_k + s->mu_prev_pas * u * u * (1.0f / (12.0f * RW_RING_K_OIL_WPMK));
#ifdef RING_NO_PIEZO /* measurement of the pressure effect only (docs/ESTIMATOR.md) */
    mu = rw_fm_mu2_pas(cal, t_film, 0.0f, &mu0);
#else
    mu = rw_fm_mu2_pas(cal, t_film, p_cav - RW_RING_P_ATM_PA + RING_P_EFF_FRAC * s->p_film_pa, &mu0);
#endif
    mu_u = mu * u;
    /* the cavity pressure acts on the whole face: F_z = p_cav B L + F' */
    f_net = (s->flank > 0 ? pa : pb) * r->back_m2 + r->f_elastic_n - p_cav * r->bl_m2;
    if (max_evals < 1u) {
        max_evals = 1u;
    }
    if (max_evals > RW_RING_MAX_EVALS) {
        max_evals = RW_RING_MAX_EVALS;
    }
    /* mu dh0/dt = sq_c0 h0 - sq_hist (variable-step BDF2 from the third level, backward Euler at the
     * second, none at the first step as the reference); predictor: the quadratic through the last
     * three steps (equal steps), else linear, always one (starting an unconverged step's successor
     * from it locks the balance into one-evaluation Newton steps from the last solution, which on the
     * convex residual all land on the thin side: docs/ESTIMATOR.md "Noisy pressure") */
    x = s->h0_1;
    if (s->levels >= 2u && in->dt_s == s->dt_1) {
        sq_c0 = mu * 1.5f * idt;
        sq_hist = mu * (2.0f * s->h0_1 - 0.5f * s->h0_2) * idt;
        /* the quadratic only over three equal steps after a small correction (after a change of step
         * or a large correction, the line: the quadratic's weights 3, -3, 1 carry 4.4x the noise of a
         * history disturbed by noisy pressure, the line's 2, -1 2.2x; docs/ESTIMATOR.md "Noisy pressure") */
        x = (s->levels >= 3u && !s->last_noconv) ? 3.0f * (s->h0_1 - s->h0_2) + s->h0_3
                                                                       : 2.0f * s->h0_1 - s->h0_2;
    } else if (s->levels >= 2u && s->dt_1 > 0.0f) {
        const float om = in->dt_s / s->dt_1, i1 = 1.0f / (1.0f + om);
        sq_c0 = mu * (1.0f + 2.0f * om) * i1 * idt;
        sq_hist = mu * ((1.0f + om) * s->h0_1 - om * om * i1 * s->h0_2) * idt;
        x = s->h0_1 + (s->h0_1 - s->h0_2) * om;
    } else if (s->levels == 1u) {
        sq_c0 = mu * idt;
        sq_hist = mu * s->h0_1 * idt;
    } else {
        sq_c0 = 0.0f;
        sq_hist = 0.0f;
    }
    /* the oil's thermal expansion (docs/ESTIMATOR.md "Squeeze"): the reference's storage term is
     * d(rho hT)/dt per cell with rho of Dowson-Higginson at the film temperature, which changes along the
     * stroke; the map's is rho phi_c dh0/dt.  The difference h0 d ln rho/dt in mu dh0/dt, backward Euler
     * on the film temperature, scaled from the squeeze weight: sq_c0 = 1.5 mu / dt at equal steps, the
     * calibration's factor d ln rho/dT / 1.5 (exact there; after a change of step or a gap a factor
     * k0 dt / 1.5 of 2/3 .. 4/3 off, none at the first step) */
    sq_c0 *= 1.0f + r->th_sq_pk * (t_film - s->t_1);
    if (x < h_lo) {
        x = h_lo;
    }
    if (x > RW_RING_H0_MAX_M) {
        x = RW_RING_H0_MAX_M;
    }
    it = 0u;
    do { /* at least one evaluation (max_evals >= 1), at most max_evals */
        /* residual g(h0) = F' + W_A - f_net (decreasing in h0) and its slope */
        flags |= (rw_fm_film(r, x, mu_u, sq_c0 * x - sq_hist, sq_c0, dp, &fo) != 0u) ? RW_RING_F_CLAMP : 0u;
        (void)rw_fm_asp(r, x, &as);
        ++evals;
        /* the rigid asperity load plus the face-deformation correction (rw_fm_film), >= 0 */
        if (as.w_n + fo.dwasp_n > 0.0f) {
            res = fo.load_n + as.w_n + fo.dwasp_n - f_net;
            jac = fo.dload_npm + as.dw_npm + fo.ddwasp_npm;
        } else {
            res = fo.load_n - f_net;
            jac = fo.dload_npm;
        }
        if (!(jac < 0.0f)) {
            jac = (s->slope < 0.0f) ? s->slope : -f_net / r->sigma_m; /* no usable slope: the last one */
        }
        dx = -res / jac;
        if (it == 0u && rw_fabs_f32(dx) <= RW_RING_DX_ACC * r->sigma_m) {
            xn = x + dx; /* the common case: the predictor's Newton step is already small */
            conv = 1;
            break;
        }
        if (res > 0.0f) {
            if (!have_lo || x > lo) {
                lo = x; /* the root lies above */
            }
            have_lo = 1;
        } else {
            if (!have_hi || x < hi) {
                hi = x;
            }
            have_hi = 1;
        }
        /* Newton, the step bounded by half a sigma plus a quarter of the film (thick films move fast) */
        {
            const float dxm = 0.5f * r->sigma_m + 0.25f * rw_fabs_f32(x + RW_FM_H_SHIFT * r->sigma_m);
            if (dx > dxm) {
                dx = dxm;
            }
            if (dx < -dxm) {
                dx = -dxm;
            }
            xn = x + dx;
            /* past the far end of the bracket (x itself is the near end): bisect */
            if ((res > 0.0f) ? (have_hi && !(xn < hi)) : (have_lo && !(xn > lo))) {
                xn = 0.5f * (lo + hi);
                dx = xn - x;
            }
        }
        if (rw_fabs_f32(dx) <= RW_RING_DX_ACC * r->sigma_m) {
            conv = 1;
            break;
        }
        if (it + 1u < max_evals) {
            x_prev = x;
            jac_prev = jac;
            x = xn;
            if (x < h_lo) {
                x = h_lo;
            }
            if (x > RW_RING_H0_MAX_M) {
                x = RW_RING_H0_MAX_M;
            }
        }
    } while (++it < max_evals);
    if (!conv) {
        /* the correction is large; its remaining error is e = |g''| dx^2 / (2 |g'|) (Newton, quadratic
         * convergence), g'' from the slope change since the previous evaluation: flagged when e exceeds
         * RW_RING_ERR_ACC sigma or cannot be estimated (no previous slope, no distance); division-free,
         * |g' - g'_prev| dx^2 > 2 RW_RING_ERR_ACC sigma |g'| |x - x_prev| */
        const float dh = rw_fabs_f32(x - x_prev);
        if (!(jac_prev < 0.0f) ||
            !(rw_fabs_f32(jac - jac_prev) * dx * dx <= (2.0f * RW_RING_ERR_ACC) * r->sigma_m * rw_fabs_f32(jac) * dh)) {
            flags |= RW_RING_F_NOCONV;
        }
    }
    if (!(xn < RW_RING_H0_MAX_M)) {
        xn = RW_RING_H0_MAX_M;
        if (res > 0.0f) {
            flags |= RW_RING_F_COLLAPSE; /* the groove closes the balance */
        }
    }
    if (!(xn > h_lo)) {
        xn = h_lo;
        flags |= RW_RING_F_CLAMP;
    }
    dx = xn - x;
    s->slope = jac;

    /* results at the final h0: the film linearised at the last evaluation, the asperity contact
     * continued along its logarithmic slope (exact for the table's geometric interpolation inside
     * a node interval; evaluated again after a long step) */
    {
        const float zw = as.dlnw_pm * dx, za = as.dlnac_pm * dx;
        float w_asp, a_c, w_h;
        if (rw_fabs_f32(zw) <= 0.5f && rw_fabs_f32(za) <= 0.5f) {
            w_asp = as.w_n * (1.0f + zw * (1.0f + zw * (0.5f + zw * (1.0f / 6.0f))));
            a_c = as.a_c_m2 * (1.0f + za);
        } else {
            (void)rw_fm_asp(r, xn, &as);
            w_asp = as.w_n;
            a_c = as.a_c_m2;
        }
        /* the deformation correction continued linearly, the sum >= 0 */
        w_asp += fo.dwasp_n + fo.ddwasp_npm * dx;
        if (!(w_asp > 0.0f)) {
            w_asp = 0.0f;
        }
        w_h = fo.load_n + fo.dload_npm * dx; /* above the cavity pressure */
        out->h0_m = xn;
        out->h_min_m = xn + r->h_min_off_m;
        out->w_hydro_n = w_h + p_cav * r->bl_m2;
        out->w_asp_n = w_asp;
        out->a_c_m2 = a_c;
        out->dist_row = as.row;
        out->f_hydro_n = fo.fric_n;
        out->f_asp_n = (u > 0.0f ? 1.0f : (u < 0.0f ? -1.0f : 0.0f)) * (r->tau0_pa * a_c + r->alpha0 * w_asp);
        out->t_film_k = t_film;
        out->mu_pas = mu;
        out->evals = (uint8_t)evals;
        out->flags = (uint8_t)flags;
        /* commit the time level */
        s->h0_3 = s->h0_2;
        s->h0_2 = s->h0_1;
        s->h0_1 = xn;
        /* level 3 (the quadratic predictor) only after two equal steps */
        if (s->levels < 3u) {
            s->levels = (uint8_t)(s->levels + 1u);
        }
        if (s->levels == 3u && !(in->dt_s == s->dt_1)) {
            s->levels = 2u;
        }
        s->dt_1 = in->dt_s;
        s->t_1 = t_film;
        s->last_noconv = (uint8_t)(conv == 0); /* the correction was large (the next predictor is the line) */
        s->f_prev_down_n = out->f_hydro_n + out->f_asp_n;
        s->mu_prev_pas = mu0;
        s->p_film_pa = w_h > 0.0f ? w_h * r->inv_bl_pm2 : 0.0f;
    }
    return flags;
}
