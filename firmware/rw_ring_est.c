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
    s->levels = 0u;
    s->flank = 1;
}

void rw_ring_est_reset_history(rw_ring_est_t *s)
{
    s->levels = 0u;
}

typedef struct {
    const rw_cal_ring_t *r;
    float mu_u, dp, f_net;
    float sq_c0, sq_hist; /* mu dh0/dt = sq_c0 h0 - sq_hist */
    unsigned flags;
    unsigned evals;
    /* the last evaluation (reused as the result when it closed the balance) */
    float last_h0;
    rw_fm_out_t last_fo;
    float last_w, last_ac;
} ring_ctx_t;

/* rigid W_A plus the deformation correction of the film evaluation, >= 0 */
static float rw_ring_wasp_defl(float w_rigid, const rw_fm_out_t *fo)
{
    const float w = w_rigid + fo->dwasp_n;
    return w > 0.0f ? w : 0.0f;
}

/* F' + W_A - f_net at h0; keeps friction and contact area of the evaluation */
static float ring_g(ring_ctx_t *c, float h0)
{
    if (rw_fm_film(c->r, h0, c->mu_u, c->sq_c0 * h0 - c->sq_hist, c->dp, 1, &c->last_fo) != 0u) {
        c->flags |= RW_RING_F_CLAMP;
    }
    (void)rw_fm_asp(c->r, h0, &c->last_w, &c->last_ac, NULL);
    c->last_w = rw_ring_wasp_defl(c->last_w, &c->last_fo);
    c->last_h0 = h0;
    ++c->evals;
    return c->last_fo.load_n + c->last_w - c->f_net;
}

unsigned rw_ring_est_step(rw_ring_est_t *s, const rw_cal_t *cal, unsigned ring, const rw_ring_in_t *in,
                          unsigned max_evals, rw_ring_out_t *out)
{
    ring_ctx_t c;
    rw_fm_out_t fo;
    const rw_cal_ring_t *r = &cal->ring[ring];
    const float u = -in->v_piston_mps;
    const float h_lo = RW_RING_H0_MIN_SIGMA * r->sigma_m;
    float p_back, p_cav, t_film, mu, mu0, f_load, tol;
    float x0, f0, x1, f1, xa = 0.0f, fa = 0.0f, xb = 0.0f, fb = 0.0f, x, fx, slope, dxm;
    int have_a = 0, have_b = 0, side = 0, ok = 0, collapsed = 0;
    unsigned it;
    float w_asp, a_c;

    /* axial flank from the previous step's friction (rs_ringdyn) */
    {
        const float down = (in->p_above_pa - in->p_below_pa) * r->radial_width_m * r->circ_m + s->f_prev_down_n -
                           r->mass_kg * in->a_piston_mps2 + r->mass_kg * 9.81f;
        s->flank = (int8_t)(down >= 0.0f ? 1 : -1);
    }
    p_back = s->flank > 0 ? in->p_above_pa : in->p_below_pa;
    p_cav = in->p_above_pa < in->p_below_pa ? in->p_above_pa : in->p_below_pa;
    t_film = in->t_liner_k + s->mu_prev_pas * u * u / (12.0f * RW_RING_K_OIL_WPMK);
#ifdef RING_NO_PIEZO /* measurement of the pressure effect only (docs/ESTIMATOR.md) */
    mu = rw_fm_mu2_pas(cal, t_film, 0.0f, &mu0);
#else
    mu = rw_fm_mu2_pas(cal, t_film, p_cav - RW_RING_P_ATM_PA + RING_P_EFF_FRAC * s->p_film_pa, &mu0);
#endif
    f_load = (p_back * r->back_height_m + r->p_elastic_pa * r->width_m) * r->circ_m;

    c.r = r;
    c.mu_u = mu * u;
    c.dp = in->p_above_pa - in->p_below_pa;
    /* the cavity pressure acts on the whole face: F_z = p_cav B L + F' */
    c.f_net = f_load - p_cav * r->width_m * r->circ_m;
    c.flags = 0u;
    c.evals = 0u;
    c.last_h0 = -1.0f;
    if (max_evals < 2u) {
        max_evals = 2u;
    }
    if (max_evals > RW_RING_MAX_EVALS) {
        max_evals = RW_RING_MAX_EVALS;
    }
    if (s->levels >= 2u && s->dt_1 > 0.0f) {
        const float om = in->dt_s / s->dt_1; /* variable-step BDF2 (levels 2 and 3) */
        c.sq_c0 = mu * (1.0f + 2.0f * om) / ((1.0f + om) * in->dt_s);
        c.sq_hist = mu * ((1.0f + om) * s->h0_1 - om * om / (1.0f + om) * s->h0_2) / in->dt_s;
    } else if (s->levels == 1u) {
        c.sq_c0 = mu / in->dt_s;
        c.sq_hist = mu * s->h0_1 / in->dt_s;
    } else {
        c.sq_c0 = 0.0f; /* first step: no storage term, as the reference */
        c.sq_hist = 0.0f;
    }
    tol = RW_RING_TOL * (f_load > 1.0f ? f_load : 1.0f);

    /* safeguarded secant on g(h0) = F' + W_A - f_net, decreasing in h0,
     * started from the linear extrapolation of the last two steps */
    x0 = s->h0_1;
    if (s->levels >= 3u && in->dt_s == s->dt_1) {
        x0 = 3.0f * (s->h0_1 - s->h0_2) + s->h0_3; /* quadratic through the last three (equal steps) */
    } else if (s->levels >= 2u && s->dt_1 > 0.0f) {
        x0 = s->h0_1 + (s->h0_1 - s->h0_2) * (in->dt_s / s->dt_1);
    }
    if (x0 != s->h0_1) {
        if (x0 < h_lo) {
            x0 = h_lo;
        }
        if (x0 > RW_RING_H0_MAX_M) {
            x0 = RW_RING_H0_MAX_M;
        }
    }
    f0 = ring_g(&c, x0);
    x = x0;
    fx = f0;
    if (f0 > 0.0f) {
        xa = x0;
        fa = f0;
        have_a = 1;
    } else {
        xb = x0;
        fb = f0;
        have_b = 1;
    }
    slope = (s->slope < 0.0f) ? s->slope : -f_load / r->sigma_m;
    dxm = 0.5f * r->sigma_m;
    if (rw_fabs_f32(f0) <= tol) {
        ok = 1;
    } else {
        float step = -f0 / slope;
        if (step > dxm) {
            step = dxm;
        }
        if (step < -dxm) {
            step = -dxm;
        }
        x1 = x0 + step;
        for (it = 1u; it < max_evals; ++it) {
            float xn;
            if (x1 > RW_RING_H0_MAX_M) {
                x1 = RW_RING_H0_MAX_M;
            }
            if (x1 < h_lo) {
                x1 = h_lo;
            }
            f1 = ring_g(&c, x1);
            x = x1;
            fx = f1;
            if (rw_fabs_f32(f1) <= tol) {
                ok = 1;
                break;
            }
            if (x1 >= RW_RING_H0_MAX_M && f1 > 0.0f) {
                collapsed = 1; /* the groove closes the balance */
                ok = 1;
                break;
            }
            if (f1 > 0.0f) {
                if (!have_a || x1 > xa) {
                    xa = x1;
                    fa = f1;
                }
                have_a = 1;
            } else {
                if (!have_b || x1 < xb) {
                    xb = x1;
                    fb = f1;
                }
                have_b = 1;
            }
            if (f1 != f0 && (f1 - f0) / (x1 - x0) < 0.0f) {
                slope = (f1 - f0) / (x1 - x0);
                xn = x1 - f1 / slope;
            } else {
                xn = x1 + ((f1 > 0.0f) ? dxm : -dxm);
            }
            if (have_a && have_b) {
                if (!(xn > xa && xn < xb)) {
                    const float wa = (side == 1) ? 0.5f : 1.0f, wb = (side == -1) ? 0.5f : 1.0f;
                    /* regula falsi, Illinois weighting of a stale end */
                    xn = (xa * wb * fb - xb * wa * fa) / (wb * fb - wa * fa);
                }
                side = (f1 > 0.0f) ? 1 : -1;
            } else {
                if (xn - x1 > dxm) {
                    xn = x1 + dxm;
                }
                if (xn - x1 < -dxm) {
                    xn = x1 - dxm;
                }
                dxm *= 2.0f;
            }
            x0 = x1;
            f0 = f1;
            x1 = xn;
        }
    }
    if (!ok) {
        /* bounded: finish with the best estimate inside the bracket, flagged */
        c.flags |= RW_RING_F_NOCONV;
        if (have_a && have_b) {
            x = (xa * fb - xb * fa) / (fb - fa);
        } else if (x1 > RW_RING_H0_MAX_M) {
            x = RW_RING_H0_MAX_M;
        } else if (x1 < h_lo) {
            x = h_lo;
        } else {
            x = x1;
        }
        if (x <= h_lo) {
            c.flags |= RW_RING_F_CLAMP;
        }
    }
    if (!(x > h_lo)) {
        x = h_lo;
    }
    if (x > RW_RING_H0_MAX_M) {
        x = RW_RING_H0_MAX_M;
    }
    (void)fx;
    if (collapsed) {
        c.flags |= RW_RING_F_COLLAPSE;
    }
    s->slope = slope;

    /* results at the final h0, with friction */
    if (x == c.last_h0) {
        fo = c.last_fo;
        w_asp = c.last_w;
        a_c = c.last_ac;
        (void)rw_fm_asp(r, x, &w_asp, NULL, &out->dist);
        w_asp = rw_ring_wasp_defl(w_asp, &fo);
    } else {
        (void)ring_g(&c, x);
        fo = c.last_fo;
        w_asp = c.last_w;
        a_c = c.last_ac;
        (void)rw_fm_asp(r, x, &w_asp, NULL, &out->dist);
        w_asp = rw_ring_wasp_defl(w_asp, &fo);
    }
    out->h0_m = x;
    out->h_min_m = x + r->h_min_off_m;
    out->w_hydro_n = fo.load_n + p_cav * r->width_m * r->circ_m;
    out->w_asp_n = w_asp;
    out->a_c_m2 = a_c;
    out->f_hydro_n = fo.fric_n;
    out->f_asp_n = (u > 0.0f ? 1.0f : (u < 0.0f ? -1.0f : 0.0f)) * (r->tau0_pa * a_c + r->alpha0 * w_asp);
    out->t_film_k = t_film;
    out->mu_pas = mu;
    out->evals = (uint8_t)c.evals;
    out->flags = (uint8_t)(c.flags & (RW_RING_F_NOCONV | RW_RING_F_COLLAPSE | RW_RING_F_CLAMP));

    /* commit the time level */
    s->h0_3 = s->h0_2;
    s->h0_2 = s->h0_1;
    s->h0_1 = x;
    s->dt_1 = in->dt_s;
    if (s->levels < 3u) {
        s->levels = (uint8_t)(s->levels + 1u);
    }
    s->f_prev_down_n = out->f_hydro_n + out->f_asp_n;
    s->mu_prev_pas = mu0;
    s->p_film_pa = fo.load_n / (r->width_m * r->circ_m);
    if (s->p_film_pa < 0.0f) {
        s->p_film_pa = 0.0f;
    }
    return out->flags;
}
