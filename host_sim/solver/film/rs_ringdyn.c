/* One ring over one time step.  See rs_ringdyn.h. */
#include "rs_ringdyn.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_elastic.h"
#include "rw_gt.h"

struct rs_ringdyn {
    rs_ringdyn_model_t m;
    rs_film_t *film;
    int nx, ny;
    double *p_asp;
    double *dyc; /* graded cell sizes */
    /* elastic */
    int ne;
    rs_elastic_plan_t plan;
    rs_elastic_work_t work;
    double *pe, *ve;
    double *amat; /* ny == 1: dense nx x nx influence matrix of the row (built from the plan) */
    /* state */
    double h0_prev, f_prev_down, slope_prev;
    int flank;
    double mu_prev;
    int have_prev;
    double ebs_per_sigma, sob_per_sigma; /* Greenwood-Tripp parameters of the new surfaces / their sigma */
};

/* rebin graded -> uniform, deform, interpolate back (see header) */
static void ring_elastic(const double *p, double *v, void *ctx)
{
    rs_ringdyn_t *r = ctx;
    const int nx = r->nx, ny = r->ny, ne = r->ne;
    const double L = r->m.circ_m, dye = L / ne;
    int i, j, k;
    if (r->amat != NULL) {
        /* one film row: the DC-FFT map of that row is linear in its nx
         * pressures, tabulated once at creation (ring_amat_init) */
        for (i = 0; i < nx; ++i) {
            const double *a = &r->amat[(size_t)i * (size_t)nx];
            double s = 0.0;
            for (k = 0; k < nx; ++k) {
                s += a[k] * p[k];
            }
            v[i] = s;
        }
        return;
    }
    for (i = 0; i < nx; ++i) {
        /* uniform cell k spans [k dye, (k+1) dye]; accumulate overlaps */
        double y0 = 0.0;
        for (k = 0; k < ne; ++k) {
            r->pe[(size_t)i * (size_t)ne + (size_t)k] = 0.0;
        }
        for (j = 0; j < ny; ++j) {
            const double y1 = y0 + r->dyc[j];
            int k0 = (int)floor(y0 / dye), k1 = (int)floor(y1 / dye);
            if (k1 >= ne) {
                k1 = ne - 1;
            }
            if (k0 < 0) {
                k0 = 0;
            }
            for (k = k0; k <= k1; ++k) {
                const double a = fmax(y0, k * dye), b = fmin(y1, (k + 1) * dye);
                if (b > a) {
                    r->pe[(size_t)i * (size_t)ne + (size_t)k] += p[j * nx + i] * (b - a) / dye;
                }
            }
            y0 = y1;
        }
    }
    if (rs_elastic_deform(&r->plan, &r->work, r->pe, r->ve) != RS_OK) {
        memset(v, 0, sizeof(double) * (size_t)(nx * ny));
        return;
    }
    for (j = 0; j < ny; ++j) {
        const double yc = rs_film_yc(r->film, j);
        double s = yc / dye - 0.5;
        int k0;
        double w;
        if (s < 0.0) {
            s = 0.0;
        }
        if (s > ne - 1) {
            s = ne - 1;
        }
        k0 = (int)floor(s);
        if (k0 >= ne - 1) {
            k0 = ne - 2 >= 0 ? ne - 2 : 0;
        }
        w = (ne > 1) ? s - k0 : 0.0;
        for (i = 0; i < nx; ++i) {
            const double *vr = &r->ve[(size_t)i * (size_t)ne];
            v[j * nx + i] = (ne > 1) ? (1.0 - w) * vr[k0] + w * vr[k0 + 1] : vr[0];
        }
    }
}

/* ny == 1: column k of the row's influence matrix is the deformation the
 * full path (rebin, DC-FFT, interpolate) gives for a unit pressure in cell k;
 * nx transforms once instead of one per EHL iteration, same result to
 * rounding (tests/host/test_cycle.c compares the two) */
static int ring_amat_init(rs_ringdyn_t *r)
{
    const size_t nx = (size_t)r->nx;
    double *p = calloc(nx, sizeof(double)), *v = calloc(nx, sizeof(double));
    size_t i, k;
    r->amat = calloc(nx * nx, sizeof(double));
    if (p == NULL || v == NULL || r->amat == NULL) {
        free(p);
        free(v);
        return -1;
    }
    {
        double *a = r->amat;
        r->amat = NULL; /* the full path while tabulating */
        for (k = 0; k < nx; ++k) {
            p[k] = 1.0;
            ring_elastic(p, v, r);
            p[k] = 0.0;
            for (i = 0; i < nx; ++i) {
                a[i * nx + k] = v[i];
            }
        }
        r->amat = a;
    }
    free(p);
    free(v);
    return 0;
}

rs_ringdyn_t *rs_ringdyn_create(const rs_ringdyn_model_t *m)
{
    rs_ringdyn_t *r = calloc(1, sizeof *r);
    int j;
    if (r == NULL) {
        return NULL;
    }
    r->m = *m;
    r->nx = m->nx;
    r->ny = m->ny;
    r->film = rs_film_create(m->nx, m->ny, m->width_m, m->circ_m, m->ny > 1 ? m->y_grading : 1.0);
    r->p_asp = calloc((size_t)m->nx * (size_t)m->ny, sizeof(double));
    r->dyc = calloc((size_t)m->ny, sizeof(double));
    if (r->film == NULL || r->p_asp == NULL || r->dyc == NULL) {
        rs_ringdyn_free(r);
        return NULL;
    }
    rs_film_set_geometry(r->film, m->geo, m->geo_ctx);
    {
        /* cell sizes from the centres (faces are midpoints) */
        double yf = 0.0;
        for (j = 0; j < m->ny; ++j) {
            const double yc = rs_film_yc(r->film, j);
            r->dyc[j] = 2.0 * (yc - yf);
            yf += r->dyc[j];
        }
    }
    r->ne = m->ny_elastic;
    if (r->ne > 0) {
        r->pe = calloc((size_t)m->nx * (size_t)r->ne, sizeof(double));
        r->ve = calloc((size_t)m->nx * (size_t)r->ne, sizeof(double));
        if (r->pe == NULL || r->ve == NULL ||
            rs_elastic_plan_init(&r->plan, (size_t)m->nx, (size_t)r->ne, m->width_m / m->nx,
                                 m->circ_m / r->ne, m->e_star_pa) != RS_OK ||
            rs_elastic_work_init(&r->work, &r->plan) != RS_OK ||
            (m->ny == 1 && !m->elastic_fft_always && ring_amat_init(r) != 0)) {
            rs_ringdyn_free(r);
            return NULL;
        }
    }
    r->h0_prev = 3.0 * m->sigma_m;
    r->ebs_per_sigma = m->eta_beta_sigma / m->sigma_m;
    r->sob_per_sigma = m->sigma_over_beta / m->sigma_m;
    r->flank = 1;
    r->mu_prev = m->roelands.mu0_pas;
    return r;
}

void rs_ringdyn_free(rs_ringdyn_t *r)
{
    if (r == NULL) {
        return;
    }
    rs_film_free(r->film);
    free(r->p_asp);
    free(r->dyc);
    free(r->pe);
    free(r->ve);
    free(r->amat);
    if (r->ne > 0) {
        rs_elastic_work_free(&r->work);
        rs_elastic_plan_free(&r->plan);
    }
    free(r);
}

void rs_ringdyn_set_roughness(rs_ringdyn_t *r, double sigma_ring_m, double sigma_liner_m)
{
    const double s1 = sigma_ring_m * sigma_ring_m, s2 = sigma_liner_m * sigma_liner_m;
    rs_ringdyn_model_t *m = &r->m;
    if (sqrt(s1 + s2) == m->sigma_m && (s1 - s2) / (s1 + s2) == m->vr_diff) {
        return; /* unchanged: keep the contact law's fit */
    }
    m->sigma_m = sqrt(s1 + s2);
    m->vr_diff = (s1 - s2) / (s1 + s2);
    m->eta_beta_sigma = r->ebs_per_sigma * m->sigma_m;
    m->sigma_over_beta = r->sob_per_sigma * m->sigma_m;
    (void)rs_asp_init(&m->asp, m->asp.model, m->eta_beta_sigma, m->sigma_over_beta, m->asp.e_star_pa,
                      m->asp.hardness_pa, m->asp.nu, NULL); /* parameters of a checked set, scaled */
}

const rs_film_t *rs_ringdyn_film(const rs_ringdyn_t *r) { return r->film; }
const double *rs_ringdyn_p_asp(const rs_ringdyn_t *r) { return r->p_asp; }
const double *rs_ringdyn_amat(const rs_ringdyn_t *r) { return r->amat; }

typedef struct {
    rs_ringdyn_t *r;
    rs_film_op_t op;
    rs_film_res_t res;
    double w_asp, a_c, f_load;
    int evals;
    int film_iters;
    int restarts;
} ring_eval_t;

/* F_z + W_A - F_load at h0 */
static double ring_residual(ring_eval_t *e, double h0)
{
    rs_ringdyn_t *r = e->r;
    const rs_ringdyn_model_t *m = &r->m;
    const double *h;
    double w = 0.0, acs = 0.0;
    int i, j;
    e->op.h0_m = h0;
    (void)rs_film_solve(r->film, &e->op, &e->res);
    ++e->evals;
    e->film_iters += e->res.iterations;
    if (!e->res.converged && e->op.elastic != NULL) {
        /* the EHL fixed point diverged (a near-flat face at a thin film is
         * stiff in the deflection): restart from scratch, strongly damped */
        rs_film_op_t op = e->op;
        op.relax = 0.25;
        op.max_iter = 800;
        rs_film_restart(r->film);
        (void)rs_film_solve(r->film, &op, &e->res);
        e->film_iters += e->res.iterations;
        ++e->restarts;
    }
    h = rs_film_h(r->film);
    /* Simpson's rule per cell on the film at the two x-faces and the centre:
     * the asperity pressure varies steeply near the crown */
    for (j = 0; j < r->ny; ++j) {
        const double area = m->width_m / r->nx * r->dyc[j];
        double pl, al;
        rs_asp_eval(&m->asp, rs_film_h_xface(r->film, 0, j) / m->sigma_m, &pl, &al);
        for (i = 0; i < r->nx; ++i) {
            double pc, ac, pr, ar, pa;
            rs_asp_eval(&m->asp, h[j * r->nx + i] / m->sigma_m, &pc, &ac);
            rs_asp_eval(&m->asp, rs_film_h_xface(r->film, i + 1, j) / m->sigma_m, &pr, &ar);
            pa = (pl + 4.0 * pc + pr) / 6.0;
            r->p_asp[j * r->nx + i] = pa;
            w += pa * area;
            acs += (al + 4.0 * ac + ar) / 6.0 * area;
            pl = pr;
            al = ar;
        }
    }
    e->w_asp = w;
    e->a_c = acs;
    return e->res.force_n + w - e->f_load;
}

void rs_ringdyn_film_op(const rs_ringdyn_model_t *m, double u_mps, double p_above_pa, double p_below_pa,
                        double t_film_k, double dt_s, rs_film_op_t *op)
{
    memset(op, 0, sizeof *op);
    op->u_mps = u_mps;
    op->p_left_pa = p_above_pa;
    op->p_right_pa = p_below_pa;
    /* the cavity fills with gas from the lower-pressure side (study Eq. 17: p = p2 at the
     * cavitation boundary) */
    op->p_cav_pa = fmin(p_above_pa, p_below_pa) + m->p_cav_pa;
    op->cav = m->cav;
    op->fill_in = m->fill_in;
    op->isoviscous = 0;
    op->roelands = &m->roelands;
    op->dh = &m->dh;
    op->t_k = t_film_k;
    op->smooth = m->smooth;
    op->sigma_m = m->sigma_m;
    op->gamma = m->gamma;
    op->vr_diff = m->vr_diff;
    op->dt_s = dt_s;
    op->relax = (m->ny > 1) ? 0.7 : 1.0; /* the crown-relative deflection couples weakly in 1D; the 2D gap rows need damping */
}

int rs_ringdyn_step(rs_ringdyn_t *r, const rs_ringdyn_in_t *in, rs_ringdyn_out_t *out)
{
    const rs_ringdyn_model_t *m = &r->m;
    ring_eval_t e;
    double u = -in->v_piston_mps, p_back, t_film, mu_liner;
    double x = r->h0_prev, fx = 0.0;
    int side, it, ok = 0, attempt, collapsed = 0;
    const double h0_lo = RS_RINGDYN_H0_MIN_SIGMA * m->sigma_m;
    memset(out, 0, sizeof *out);
    memset(&e, 0, sizeof e);
    e.r = r;
    /* axial flank from the previous step's friction */
    {
        const double down = (in->p_above_pa - in->p_below_pa) * m->radial_width_m * m->circ_m + r->f_prev_down -
                            m->mass_kg * in->a_piston_mps2 + m->mass_kg * 9.81;
        r->flank = down >= 0.0 ? 1 : -1;
    }
    p_back = r->flank > 0 ? in->p_above_pa : in->p_below_pa;
    mu_liner = rw_roelands_mu_pas_f64(&m->roelands, 0.0, in->t_liner_k);
    t_film = in->t_liner_k + (r->have_prev ? r->mu_prev : mu_liner) * u * u / (12.0 * RS_RINGDYN_K_OIL_WPMK);
    e.f_load = p_back * m->back_height_m * m->back_circ_m + m->p_elastic_pa * m->width_m * m->circ_m;
    rs_ringdyn_film_op(m, u, in->p_above_pa, in->p_below_pa, t_film, in->dt_s, &e.op);
    if (r->ne > 0) {
        e.op.elastic = ring_elastic;
        e.op.elastic_ctx = r;
    }
    /* BDF2 first; a step whose force balance BDF2 cannot close (its weaker
     * damping can let the coupled EHL iteration wander) is redone with
     * backward Euler, and counted */
    for (attempt = 0; attempt < 2 && !ok; ++attempt) {
        e.op.bdf1 = attempt;
        side = 0;
        collapsed = 0;
        /* Secant iteration on g(h0) = F_z + W_A - F_load, which falls with h0,
         * started from the previous step's h0 and slope; safeguarded by a
         * bracket: once the root is bracketed, a secant step leaving the
         * bracket is replaced by an Illinois (regula falsi) step. */
        {
            double xa = 0.0, fxa = 0.0, xb = 0.0, fxb = 0.0; /* bracket: g(xa) > 0 > g(xb) */
            int have_a = 0, have_b = 0;
            double x0 = r->h0_prev, f0, x1, f1;
            const double tol = RS_RINGDYN_TOL * e.f_load;
            f0 = ring_residual(&e, x0);
            fx = f0;
            x = x0;
            if (f0 > 0.0) { xa = x0; fxa = f0; have_a = 1; } else { xb = x0; fxb = f0; have_b = 1; }
            if (fabs(f0) <= tol) {
                ok = 1;
            } else {
                double slope = (r->slope_prev < 0.0) ? r->slope_prev : -e.f_load / m->sigma_m;
                double dxm = 0.5 * m->sigma_m; /* largest first move */
                double step = -f0 / slope;
                if (step > dxm) step = dxm;
                if (step < -dxm) step = -dxm;
                x1 = fmax(fmin(x0 + step, RS_RINGDYN_H0_MAX_M), h0_lo);
                for (it = 0; it < (attempt == 0 ? 16 : 80); ++it) {
                    f1 = ring_residual(&e, x1);
                    x = x1;
                    fx = f1;
                    if (fabs(f1) <= tol) {
                        ok = 1;
                        break;
                    }
                    if (x1 <= h0_lo && f1 < 0.0) {
                        break; /* the load exceeds even the deepest contact: fail, clamped */
                    }
                    if (x1 >= RS_RINGDYN_H0_MAX_M && f1 > 0.0) {
                        /* the film's gas pressure exceeds the back load even with the
                         * ring pulled back to the stop: radial collapse, the groove
                         * closes the balance */
                        collapsed = 1;
                        ok = 1;
                        break;
                    }
                    if (f1 > 0.0) {
                        if (!have_a || x1 > xa) { xa = x1; fxa = f1; }
                        have_a = 1;
                    } else {
                        if (!have_b || x1 < xb) { xb = x1; fxb = f1; }
                        have_b = 1;
                    }
                    {
                        double xn;
                        if (f1 != f0 && (f1 - f0) / (x1 - x0) < 0.0) {
                            slope = (f1 - f0) / (x1 - x0);
                            xn = x1 - f1 / slope;
                        } else {
                            xn = x1 + ((f1 > 0.0) ? dxm : -dxm);
                        }
                        if (have_a && have_b) {
                            if (!(xn > xa && xn < xb)) {
                                xn = (xa * fxb - xb * fxa) / (fxb - fxa); /* regula falsi */
                                if (side == (f1 > 0.0 ? 1 : -1)) {
                                    /* Illinois: halve the stale end's weight */
                                    xn = (f1 > 0.0) ? (xa * 0.5 * fxb - xb * fxa) / (0.5 * fxb - fxa)
                                                    : (xa * fxb - xb * 0.5 * fxa) / (fxb - 0.5 * fxa);
                                }
                                side = (f1 > 0.0) ? 1 : -1;
                            }
                            if (fabs(xb - xa) < 1e-16) {
                                ok = fabs(f1) <= 1e-5 * e.f_load;
                                break;
                            }
                        } else {
                            /* not bracketed yet: limit the move, grow it geometrically */
                            if (xn - x1 > dxm) xn = x1 + dxm;
                            if (xn - x1 < -dxm) xn = x1 - dxm;
                            dxm *= 2.0;
                        }
                        x0 = x1;
                        f0 = f1;
                        x1 = fmax(fmin(xn, RS_RINGDYN_H0_MAX_M), h0_lo);
                    }
                }
                r->slope_prev = slope;
            }
        }
    }
    r->h0_prev = x;
    out->h0_m = x;
    out->h_min_m = e.res.h_min_m;
    out->w_hydro_n = e.res.force_n;
    out->w_asp_n = e.w_asp;
    out->p_max_pa = e.res.p_max_pa;
    /* friction on the ring, + toward BDC: the film's force against the liner acts on the ring */
    out->f_hydro_n = e.res.friction_n;
    out->f_asp_n = (u > 0.0 ? 1.0 : (u < 0.0 ? -1.0 : 0.0)) * (m->tau0_pa * e.a_c + m->alpha0 * e.w_asp);
    out->power_w = fabs((out->f_hydro_n + out->f_asp_n) * in->v_piston_mps);
    out->heat_flux_wpm2 = out->power_w / (m->width_m * m->circ_m);
    out->p_back_pa = p_back;
    out->t_film_k = t_film;
    out->residual_rel = collapsed ? 0.0 : fabs(fx) / e.f_load;
    out->collapsed = collapsed;
    out->flank = r->flank;
    out->evals = e.evals;
    out->film_iters = e.film_iters;
    out->film_restarts = e.restarts;
    out->film_converged = e.res.converged;
    out->bdf1 = (attempt > 1);
    out->u_mps = u;
    out->p_above_pa = in->p_above_pa;
    out->p_below_pa = in->p_below_pa;
    out->p_cav_pa = e.op.p_cav_pa;
    r->f_prev_down = out->f_hydro_n + out->f_asp_n;
    r->mu_prev = rw_roelands_mu_pas_f64(&m->roelands, 0.0, t_film);
    return ok ? 0 : -1;
}

void rs_ringdyn_commit(rs_ringdyn_t *r)
{
    rs_film_store_step(r->film);
    r->have_prev = 1;
}
