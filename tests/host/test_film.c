/*
 * Reference film solver (host_sim/solver/film/rs_film) against independent solutions:
 *  - Martin's fully flooded rigid parabola with the Reynolds exit: load 2.44748 mu U R / h0,
 *    peak 1.07547 mu U sqrt(R) / h0^1.5, exit 0.47513 sqrt(2 R h0) past the minimum;
 *  - the exact 1D integration of a finite-width barrel ring (done here by
 *    quadrature and bisection, independent of the finite-volume code);
 *  - pure squeeze of a flat pad and of a wide parabola (analytic);
 *  - the Almqvist et al. (2014) pocket pad, mass-conserving, solved
 *    analytically here; the Reynolds condition shown to overpredict it;
 *  - a long 2D face reduces to the 1D solution in its middle;
 *  - the banded LU on random systems.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "rs_band.h"
#include "rs_film.h"
#include "rw_test.h"

static void out(const char *s) { fputs(s, stdout); }

typedef struct {
    double c_m, b_m;
} parab_t;
static double geo_parab(double x, double y, void *ctx)
{
    const parab_t *g = ctx;
    const double s = 2.0 * x / g->b_m;
    (void)y;
    return g->c_m * s * s;
}
static double geo_flat(double x, double y, void *ctx)
{
    (void)x;
    (void)y;
    (void)ctx;
    return 0.0;
}
/* pocket 2..5 mm of a 20 mm pad (x from -10 mm): h = 1 um, 10 um in the pocket */
static double geo_pocket(double x, double y, void *ctx)
{
    const double xs = x + 10e-3;
    (void)y;
    (void)ctx;
    return (xs > 2e-3 + 1e-12 && xs < 5e-3 - 1e-12) ? 9e-6 : 0.0;
}

static rs_film_op_t base_op(double mu, double u)
{
    rs_film_op_t op = {0};
    op.isoviscous = 1;
    op.mu_pas = mu;
    op.rho_kgpm3 = 1.0;
    op.smooth = 1;
    op.u_mps = u;
    op.fill_in = 1.0;
    op.cav = RS_CAV_REYNOLDS;
    return op;
}

static void test_band_lu(void)
{
    int t;
    srand(12345);
    for (t = 0; t < 6; ++t) {
        const int n = 60, ml = 1 + t % 4, mu = 1 + (t * 3) % 5;
        static double a[60][60];
        double xs[60], b[60], err = 0.0;
        rs_band_t bd;
        int i, j;
        RW_CHECK(rs_band_init(&bd, n, ml, mu) == 0);
        for (i = 0; i < n; ++i) {
            for (j = 0; j < n; ++j) {
                a[i][j] = 0.0;
                if (j >= i - ml && j <= i + mu) {
                    a[i][j] = (double)rand() / RAND_MAX - 0.5;
                    if (t % 2 == 1 && i == j) {
                        a[i][j] *= 1e-3; /* forces pivoting */
                    }
                    RW_CHECK(rs_band_add(&bd, i, j, a[i][j]) == 0);
                }
            }
            xs[i] = sin(1.0 + i);
        }
        RW_CHECK(rs_band_add(&bd, 0, n - 1, 1.0) == -1); /* outside the band */
        for (i = 0; i < n; ++i) {
            b[i] = 0.0;
            for (j = 0; j < n; ++j) {
                b[i] += a[i][j] * xs[j];
            }
        }
        RW_CHECK(rs_band_factor(&bd) == 0);
        rs_band_solve(&bd, b);
        for (i = 0; i < n; ++i) {
            err = fmax(err, fabs(b[i] - xs[i]));
        }
        RW_CHECK(err < 1e-9);
        rs_band_free(&bd);
    }
}

static void test_martin_wide_ring(void)
{
    const double R = 0.05, h0 = 2e-6, U = 5.0, mu = 0.02;
    const double ell = sqrt(2.0 * R * h0), B = 40.0 * ell;
    parab_t g;
    rs_film_op_t op = base_op(mu, U);
    rs_film_res_t r;
    rs_film_t *f = rs_film_create(4000, 1, B, 1.0, 1.0);
    RW_CHECK(f != NULL);
    if (f == NULL) {
        return;
    }
    g.b_m = B;
    g.c_m = B * B / (8.0 * R); /* h = h0 + x^2 / (2R) */
    rs_film_set_geometry(f, geo_parab, &g);
    op.h0_m = h0;
    RW_CHECK(rs_film_solve(f, &op, &r) == 0 && r.converged);
    rw_test_note("Martin load rel err", r.load_n_per_m / (2.44748 * mu * U * R / h0) - 1.0);
    rw_test_note("Martin p_max rel err", r.p_max_pa / (1.07547 * mu * U * sqrt(R) / pow(h0, 1.5)) - 1.0);
    rw_test_note("Martin exit rel err", r.x_rupture_m / (0.47513 * ell) - 1.0);
    RW_CHECK_NEAR(r.load_n_per_m, 2.44748 * mu * U * R / h0, 0.0, 0.01);
    RW_CHECK_NEAR(r.p_max_pa, 1.07547 * mu * U * sqrt(R) / pow(h0, 1.5), 0.0, 0.01);
    RW_CHECK_NEAR(r.x_rupture_m, 0.47513 * ell, 0.0, 0.01);
    /* mirrored motion: mirrored solution */
    {
        rs_film_res_t m;
        op.u_mps = -U;
        rs_film_reset(f);
        RW_CHECK(rs_film_solve(f, &op, &m) == 0 && m.converged);
        RW_CHECK_NEAR(m.load_n_per_m, r.load_n_per_m, 0.0, 1e-9);
        RW_CHECK_NEAR(m.x_rupture_m, -r.x_rupture_m, 0.0, 1e-9);
        RW_CHECK_NEAR(m.friction_n_per_m, -r.friction_n_per_m, 0.0, 1e-9);
    }
    rs_film_free(f);
}

/* ---- exact 1D solution of a finite barrel ring, Reynolds exit ---- */
typedef struct {
    double B, C, h0, mu, U;
} ring1d_t;
static double r1_h(const ring1d_t *q, double x)
{
    const double s = 2.0 * x / q->B;
    return q->h0 + q->C * s * s;
}
/* Gauss-Legendre 8-point composite on [a,b] of f(x; hs) */
static const double glx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
static const double glw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
typedef double (*r1_fn)(const ring1d_t *, double x, double hs, double xe);
static double r1_int(const ring1d_t *q, r1_fn fn, double a, double b, double hs, double xe)
{
    const int n = 4000;
    const double h = (b - a) / n;
    double s = 0.0;
    int i, k;
    for (i = 0; i < n; ++i) {
        const double c = a + (i + 0.5) * h;
        for (k = 0; k < 4; ++k) {
            s += glw[k] * (fn(q, c - 0.5 * h * glx[k], hs, xe) + fn(q, c + 0.5 * h * glx[k], hs, xe));
        }
    }
    return s * 0.5 * h;
}
static double f_dp(const ring1d_t *q, double x, double hs, double xe) /* dp/dx */
{
    const double h = r1_h(q, x);
    (void)xe;
    return 6.0 * q->mu * q->U * (h - hs) / (h * h * h);
}
static double f_xdp(const ring1d_t *q, double x, double hs, double xe)
{
    return (xe - x) * f_dp(q, x, hs, xe);
}
static double f_tau(const ring1d_t *q, double x, double hs, double xe)
{
    const double h = r1_h(q, x);
    if (x <= xe) {
        return q->mu * q->U / h + 0.5 * h * f_dp(q, x, hs, xe);
    }
    return q->mu * q->U / h * (hs / h); /* striated film of content h* */
}
static double r1_xe(const ring1d_t *q, double hs) { return 0.5 * q->B * sqrt((hs - q->h0) / q->C); }

static void test_finite_width_exact(void)
{
    ring1d_t q;
    double lo, hi, hs = 0.0, xe, load, pmax, fric;
    int it;
    parab_t g;
    rs_film_op_t op;
    rs_film_res_t r;
    rs_film_t *f;
    q.B = 4.4e-3; /* ring 1 of the study: 4.4 mm, crown 16 um */
    q.C = 16e-6;
    q.h0 = 1.5e-6;
    q.mu = 0.01;
    q.U = 10.0;
    /* bisection on h* so that p returns to zero at x_e with h(x_e) = h* */
    lo = q.h0 * (1.0 + 1e-9);
    hi = q.h0 + q.C;
    for (it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double pe = r1_int(&q, f_dp, -0.5 * q.B, r1_xe(&q, mid), mid, 0.0);
        if (pe > 0.0) {
            lo = mid; /* pressure still positive at the candidate exit: exit further downstream */
        } else {
            hi = mid;
        }
        hs = mid;
    }
    xe = r1_xe(&q, hs);
    load = r1_int(&q, f_xdp, -0.5 * q.B, xe, hs, xe);
    pmax = r1_int(&q, f_dp, -0.5 * q.B, -xe, hs, xe); /* dp/dx = 0 where h = h*, upstream side */
    fric = r1_int(&q, f_tau, -0.5 * q.B, 0.5 * q.B, hs, xe);
    f = rs_film_create(2000, 1, q.B, 1.0, 1.0);
    RW_CHECK(f != NULL);
    if (f == NULL) {
        return;
    }
    g.b_m = q.B;
    g.c_m = q.C;
    rs_film_set_geometry(f, geo_parab, &g);
    op = base_op(q.mu, q.U);
    op.h0_m = q.h0;
    RW_CHECK(rs_film_solve(f, &op, &r) == 0 && r.converged);
    rw_test_note("finite ring: exact load N/m", load);
    rw_test_note("finite ring load rel err", r.load_n_per_m / load - 1.0);
    rw_test_note("finite ring p_max rel err", r.p_max_pa / pmax - 1.0);
    rw_test_note("finite ring exit rel err", r.x_rupture_m / xe - 1.0);
    rw_test_note("finite ring friction rel err", r.friction_n_per_m / fric - 1.0);
    RW_CHECK_NEAR(r.load_n_per_m, load, 0.0, 0.01);
    RW_CHECK_NEAR(r.p_max_pa, pmax, 0.0, 0.01);
    RW_CHECK_NEAR(r.x_rupture_m, xe, 0.0, 0.01);
    RW_CHECK_NEAR(r.friction_n_per_m, fric, 0.0, 0.01);
    rs_film_free(f);
}

static void test_squeeze(void)
{
    /* flat pad: W/L = mu B^3 (-dh/dt) / h^3 */
    {
        const double B = 5e-3, h = 2e-6, V = -1e-3, mu = 0.1;
        rs_film_op_t op = base_op(mu, 0.0);
        rs_film_res_t r;
        rs_film_t *f = rs_film_create(400, 1, B, 1.0, 1.0);
        RW_CHECK(f != NULL);
        if (f != NULL) {
            rs_film_set_geometry(f, geo_flat, NULL);
            op.h0_m = h;
            op.dh0dt_mps = V;
            RW_CHECK(rs_film_solve(f, &op, &r) == 0 && r.converged);
            rw_test_note("flat squeeze load rel err", r.load_n_per_m / (mu * B * B * B * (-V) / (h * h * h)) - 1.0);
            RW_CHECK_NEAR(r.load_n_per_m, mu * B * B * B * (-V) / (h * h * h), 0.0, 0.01);
            rs_film_free(f);
        }
    }
    /* wide parabola: W/L = 13.3286 mu (-dh0/dt) R^1.5 / h0^1.5 */
    {
        const double R = 0.05, h0 = 2e-6, V = -1e-3, mu = 0.1, ell = sqrt(2.0 * R * h0), B = 80.0 * ell;
        parab_t g;
        rs_film_op_t op = base_op(mu, 0.0);
        rs_film_res_t r;
        rs_film_t *f = rs_film_create(8000, 1, B, 1.0, 1.0);
        RW_CHECK(f != NULL);
        if (f != NULL) {
            g.b_m = B;
            g.c_m = B * B / (8.0 * R);
            rs_film_set_geometry(f, geo_parab, &g);
            op.h0_m = h0;
            op.dh0dt_mps = V;
            RW_CHECK(rs_film_solve(f, &op, &r) == 0 && r.converged);
            rw_test_note("parabolic squeeze load rel err",
                         r.load_n_per_m / (13.3286 * mu * (-V) * pow(R, 1.5) / pow(h0, 1.5)) - 1.0);
            RW_CHECK_NEAR(r.load_n_per_m, 13.3286 * mu * (-V) * pow(R, 1.5) / pow(h0, 1.5), 0.0, 0.01);
            rs_film_free(f);
        }
    }
}

static void test_pocket_pad_jfo(void)
{
    /* Almqvist et al. (2014): analytic incompressible JFO solution.
     * Land 1 (0..2 mm, h1): p falls linearly from pa to pc at the step; the
     * flux there fixes q; land 2 (5..20 mm, h1) carries q back to pa, which
     * fixes p(5 mm); the full-film part of the pocket (h2) before 5 mm rises
     * from pc to p(5 mm).  Load = integral of p. */
    const double h1 = 1e-6, h2 = 10e-6, U = 1.0, mu = 0.01, pa = 100e3, pc = 50e3;
    const double L1 = 2e-3, Lp = 3e-3, L3 = 15e-3;
    const double q = U * h1 / 2.0 - h1 * h1 * h1 / (12.0 * mu) * (pc - pa) / L1;
    const double dp3 = (U * h1 / 2.0 - q) * 12.0 * mu / (h1 * h1 * h1);
    const double p5 = pa - dp3 * L3;
    const double dpp = (U * h2 / 2.0 - q) * 12.0 * mu / (h2 * h2 * h2);
    const double lfull = (p5 - pc) / dpp;
    const double load = 0.5 * (pa + pc) * L1 + pc * (Lp - lfull) + 0.5 * (pc + p5) * lfull + 0.5 * (p5 + pa) * L3;
    rs_film_op_t op = base_op(mu, U);
    rs_film_res_t r, rr;
    rs_film_t *f = rs_film_create(2000, 1, 20e-3, 1.0, 1.0);
    RW_CHECK(lfull > 0.0 && lfull < Lp);
    RW_CHECK(f != NULL);
    if (f == NULL) {
        return;
    }
    rs_film_set_geometry(f, geo_pocket, NULL);
    op.h0_m = h1;
    op.p_left_pa = pa;
    op.p_right_pa = pa;
    op.p_cav_pa = pc;
    op.cav = RS_CAV_JFO;
    RW_CHECK(rs_film_solve(f, &op, &r) == 0 && r.converged);
    rw_test_note("pocket pad analytic load N/m", load);
    rw_test_note("pocket pad JFO load rel err", r.load_n_per_m / load - 1.0);
    RW_CHECK_NEAR(r.load_n_per_m, load, 0.0, 0.02);
    /* mass conservation: the flux entering equals q */
    RW_CHECK_NEAR(r.flow_in_m2ps, q, 0.0, 0.01);
    /* cavitation starts at the pocket's divergent step */
    RW_CHECK_NEAR(r.x_rupture_m + 10e-3, L1, 2.0 * 20e-3 / 2000, 0.0);
    op.cav = RS_CAV_REYNOLDS;
    rs_film_reset(f);
    RW_CHECK(rs_film_solve(f, &op, &rr) == 0 && rr.converged);
    rw_test_note("pocket pad Reynolds/JFO load ratio", rr.load_n_per_m / r.load_n_per_m);
    /* the Reynolds condition overpredicts the pocket pad's load "about threefold" (Almqvist et al.,
     * J. Tribol. 136 (2014) 011706) */
    RW_CHECK(rr.load_n_per_m > 2.0 * r.load_n_per_m);
    rs_film_free(f);
}

static void test_long_face_matches_1d(void)
{
    /* a face 40 widths long: its middle row is the 1D solution */
    const double B = 4.4e-3, L = 40.0 * B;
    parab_t g;
    rs_film_op_t op = base_op(0.01, 10.0);
    rs_film_res_t r1, r2;
    rs_film_t *f1 = rs_film_create(200, 1, B, 1.0, 1.0);
    rs_film_t *f2 = rs_film_create(200, 41, B, L, 4.0);
    RW_CHECK(f1 != NULL && f2 != NULL);
    if (f1 == NULL || f2 == NULL) {
        rs_film_free(f1);
        rs_film_free(f2);
        return;
    }
    g.b_m = B;
    g.c_m = 16e-6;
    rs_film_set_geometry(f1, geo_parab, &g);
    rs_film_set_geometry(f2, geo_parab, &g);
    op.h0_m = 1.5e-6;
    op.p_left_pa = 2e5;
    op.p_right_pa = 1e5;
    op.p_cav_pa = 0.5e5;
    RW_CHECK(rs_film_solve(f1, &op, &r1) == 0 && r1.converged);
    RW_CHECK(rs_film_solve(f2, &op, &r2) == 0 && r2.converged);
    {
        const double *p1 = rs_film_p(f1), *p2 = rs_film_p(f2);
        double err = 0.0, pm = 0.0;
        int i;
        for (i = 0; i < 200; ++i) {
            err = fmax(err, fabs(p2[20 * 200 + i] - p1[i]));
            pm = fmax(pm, p1[i]);
        }
        rw_test_note("2D middle row vs 1D max |dp|/p_max", err / pm);
        RW_CHECK(err / pm < 0.01);
    }
    /* the gap ends pull the average below the 1D value, but only near the ends */
    RW_CHECK(r2.load_n_per_m < r1.load_n_per_m && r2.load_n_per_m > 0.9 * r1.load_n_per_m);
    rs_film_free(f1);
    rs_film_free(f2);
}

int main(void)
{
    rw_test_begin(out, "film (host_sim/solver/film/rs_film)");
    RW_RUN(test_band_lu);
    RW_RUN(test_martin_wide_ring);
    RW_RUN(test_finite_width_exact);
    RW_RUN(test_squeeze);
    RW_RUN(test_pocket_pad_jfo);
    RW_RUN(test_long_face_matches_1d);
    return rw_test_end();
}
