/* Micro-scale factors next to the solver's and Patir & Cheng's.  See rs_micro_cmp.h. */
#include "rs_micro_cmp.h"

#include <math.h>
#include <string.h>

#include "rs_film.h"
#include "rw_pc.h"

/* correlation length along y [m]; the factors do not depend on it */
#define MICRO_LAMBDA_M 20e-6
/* viscosity of the solver's check films [Pa s]; the factors do not depend on it */
#define CMP_MU_PAS 0.01

void rs_micro_pc_fit(double h_ratio, rs_pc_fit_t *fit)
{
    const double h = h_ratio;
    fit->phi_x = 1.0 - 0.90 * exp(-0.56 * h);
    fit->Phi_s = (h <= 5.0) ? 1.899 * pow(h, 0.98) * exp(-0.92 * h + 0.05 * h * h) : 1.126 * exp(-0.25 * h);
    fit->Phi_fs = (h < 7.0) ? 11.1 * pow(h, 2.31) * exp(-2.38 * h + 0.11 * h * h) : 0.0;
    fit->phi_fp = 1.0 - 1.40 * exp(-0.66 * h);
}

double rs_micro_phi_f_gauss(double h_ratio, double eps_ratio)
{
    /* t = ln(H + z) takes the 1/(H + z) singularity out: the integrand H phi(e^t - H) dt is smooth;
     * composite Simpson up to z = 12 */
    const int n = 4000;
    const double a = log(eps_ratio), b = log(h_ratio + 12.0), dt = (b - a) / n;
    double s = 0.0;
    int k;
    if (!(h_ratio > 0.0) || !(eps_ratio > 0.0) || !(eps_ratio < h_ratio + 12.0)) {
        return NAN;
    }
    for (k = 0; k <= n; ++k) {
        const double z = exp(a + k * dt) - h_ratio;
        const double w = (k == 0 || k == n) ? 1.0 : (k % 2 != 0) ? 4.0 : 2.0;
        s += w * h_ratio * exp(-0.5 * z * z);
    }
    return s * dt / 3.0 / sqrt(2.0 * RS_PI);
}

/* the rigid face: a parabola of crown c over the width b (c = 0: flat) */
typedef struct {
    double c_m, b_m;
} face_t;

static double geo_face(double x_m, double y_m, void *ctx)
{
    const face_t *g = ctx;
    const double s = 2.0 * x_m / g->b_m;
    (void)y_m;
    return g->c_m * s * s;
}

/* an isoviscous rough film with the Reynolds condition: the solver's options under test */
static void film_op(double h0_m, double sigma_m, double gamma, double vr_diff, rs_film_op_t *op)
{
    memset(op, 0, sizeof *op);
    op->h0_m = h0_m;
    op->cav = RS_CAV_REYNOLDS;
    op->fill_in = 1.0;
    op->isoviscous = 1;
    op->mu_pas = CMP_MU_PAS;
    op->rho_kgpm3 = 1.0;
    op->sigma_m = sigma_m;
    op->gamma = gamma;
    op->vr_diff = vr_diff;
}

rs_status_t rs_micro_solver_factors(double h_ratio, double sigma_m, double gamma, double vr_diff,
                                    rs_solver_factors_t *out)
{
    const double width = 1e-3, mu = CMP_MU_PAS, u = 1.0, p0 = 1e5, dp = 1e4;
    const double h = h_ratio * sigma_m;
    face_t flat = {0.0, 1e-3};
    rs_film_t *f;
    rs_film_op_t op;
    rs_film_res_t rp, rsl;
    double ht;
    int e1, e2;
    if (out == NULL || !(h_ratio > 0.0) || !(sigma_m > 0.0) || !(gamma > 0.0) || !(fabs(vr_diff) <= 1.0)) {
        return RS_E_ARG;
    }
    f = rs_film_create(8, 1, width, 1.0, 1.0);
    if (f == NULL) {
        return RS_E_MEM;
    }
    rs_film_set_geometry(f, geo_face, &flat);
    film_op(h, sigma_m, gamma, vr_diff, &op);
    /* pressure flow: p falls linearly by dp across the pad, no sliding */
    op.p_left_pa = p0 + dp;
    op.p_right_pa = p0;
    e1 = rs_film_solve(f, &op, &rp);
    /* sliding over a uniform pressure */
    rs_film_reset(f);
    op.p_left_pa = p0;
    op.u_mps = u;
    e2 = rs_film_solve(f, &op, &rsl);
    rs_film_free(f);
    if (e1 != 0 || e2 != 0 || !rp.converged || !rsl.converged) {
        return RS_E_SOLVER;
    }
    ht = rs_film_ht_m(h, sigma_m, NULL);
    out->phi_x = rp.flow_in_m2ps / (h * h * h / (12.0 * mu) * dp / width);
    out->phi_s = (rsl.flow_in_m2ps - 0.5 * u * ht) / (-0.5 * u * sigma_m);
    out->phi_f = rw_pc_phi_f_f64(h_ratio);
    out->phi_fs = rsl.friction_n_per_m / width * h / (mu * u) - out->phi_f;
    out->phi_fp = rp.friction_n_per_m / width / (0.5 * h * (-dp / width));
    return RS_OK;
}

rs_status_t rs_micro_barrel_load(double width_m, double crown_m, double h0_m, double u_mps, double sigma_m,
                                 double gamma, double vr_diff, double *load_n_per_m, double *friction_n_per_m)
{
    face_t g;
    rs_film_op_t op;
    rs_film_res_t res;
    rs_film_t *f;
    int e;
    g.c_m = crown_m;
    g.b_m = width_m;
    f = rs_film_create(400, 1, width_m, 1.0, 1.0);
    if (f == NULL) {
        return RS_E_MEM;
    }
    rs_film_set_geometry(f, geo_face, &g);
    film_op(h0_m, sigma_m, gamma, vr_diff, &op);
    op.u_mps = u_mps;
    e = rs_film_solve(f, &op, &res);
    rs_film_free(f);
    if (e != 0 || !res.converged) {
        return RS_E_SOLVER;
    }
    *load_n_per_m = res.load_n_per_m;
    *friction_n_per_m = res.friction_n_per_m;
    return RS_OK;
}

/* ring-only, liner-only and both-rough factors of one H on the mesh m, one sample */
static rs_status_t micro_cases(rs_micro_t *m, const rs_micro_study_t *st, double h_ratio, uint64_t seed,
                               rs_micro_factors_t out[3])
{
    const double s1 = st->sigma_ring_m, s2 = st->sigma_liner_m, sig = sqrt(s1 * s1 + s2 * s2);
    const double lam = MICRO_LAMBDA_M;
    const int n0 = 4 * st->lambdas;
    const size_t bytes = sizeof(double) * (size_t)rs_micro_nx(m) * (size_t)rs_micro_ny(m);
    rs_micro_fopt_t fo;
    rs_status_t s;
    memset(&fo, 0, sizeof fo);
    fo.h_m = h_ratio * sig;
    fo.sigma_m = sig;
    fo.instants = 1;
    /* one pattern of the composite rms, on the ring, then on the liner */
    s = rs_micro_gauss(m, 1, n0, n0, st->gamma * lam, lam, sig, seed);
    if (s == RS_OK) {
        memset(rs_micro_rough(m, 2), 0, bytes);
        s = rs_micro_factors(m, &fo, &out[0]);
    }
    if (s == RS_OK) {
        memcpy(rs_micro_rough(m, 2), rs_micro_rough(m, 1), bytes);
        memset(rs_micro_rough(m, 1), 0, bytes);
        s = rs_micro_factors(m, &fo, &out[1]);
    }
    /* the engine's split: each surface its own pattern */
    if (s == RS_OK) {
        s = rs_micro_gauss(m, 1, n0, n0, st->gamma * lam, lam, s1, seed);
    }
    if (s == RS_OK) {
        s = rs_micro_gauss(m, 2, n0, n0, st->gamma * lam, lam, s2, seed + 1u);
    }
    if (s == RS_OK) {
        fo.instants = st->instants > 0 ? st->instants : 1;
        s = rs_micro_factors(m, &fo, &out[2]);
    }
    return s;
}

/* running sums of the sampled quantities (sum, sum of squares) */
typedef struct {
    double s0[6], s1[6];
} sem_acc_t;

static void sem_add(sem_acc_t *acc, const rs_micro_factors_t *f)
{
    const double v[6] = {f->phi_x, f->phi_s, f->phi_f, f->phi_fs, f->phi_fs_tot, f->phi_fp};
    int k;
    for (k = 0; k < 6; ++k) {
        acc->s0[k] += v[k];
        acc->s1[k] += v[k] * v[k];
    }
}

static void sem_end(const sem_acc_t *acc, int n, rs_micro_sem_t *out)
{
    double e[6];
    int k;
    for (k = 0; k < 6; ++k) {
        const double var = (n > 1) ? (acc->s1[k] - acc->s0[k] * acc->s0[k] / n) / (n - 1) : 0.0;
        e[k] = (var > 0.0) ? sqrt(var / n) : 0.0;
    }
    out->phi_x = e[0];
    out->phi_s = e[1];
    out->phi_f = e[2];
    out->phi_fs = e[3];
    out->phi_fs_tot = e[4];
    out->phi_fp = e[5];
}

rs_status_t rs_micro_study_row(const rs_micro_study_t *st, double h_ratio, rs_micro_row_t *row)
{
    sem_acc_t acc_ring, acc_both;
    double s1, s2, sig;
    int n, k, ns;
    rs_micro_t *m;
    rs_status_t s = RS_OK;
    if (st == NULL || row == NULL || !(h_ratio >= 0.5) || !(st->sigma_ring_m >= 0.0) ||
        !(st->sigma_liner_m >= 0.0) || !(st->sigma_ring_m + st->sigma_liner_m > 0.0) || !(st->gamma > 0.0) ||
        st->lambdas < 1 || st->cells_per_lambda < 4 || st->lambdas > 4096 || st->cells_per_lambda > 4096 ||
        st->samples < 0 || st->samples > 1000) {
        return RS_E_ARG;
    }
    ns = st->samples > 0 ? st->samples : 1;
    s1 = st->sigma_ring_m;
    s2 = st->sigma_liner_m;
    sig = sqrt(s1 * s1 + s2 * s2);
    memset(row, 0, sizeof *row);
    memset(&acc_ring, 0, sizeof acc_ring);
    memset(&acc_both, 0, sizeof acc_both);
    row->h_ratio = h_ratio;
    row->vr_diff = (s1 * s1 - s2 * s2) / (sig * sig);
    n = st->lambdas * st->cells_per_lambda;
    m = rs_micro_create(n, n, st->lambdas * st->gamma * MICRO_LAMBDA_M, st->lambdas * MICRO_LAMBDA_M);
    if (m == NULL) {
        return RS_E_ARG;
    }
    for (k = 0; s == RS_OK && k < ns; ++k) {
        rs_micro_factors_t f[3];
        memset(f, 0, sizeof f);
        s = micro_cases(m, st, h_ratio, st->seed + 2u * (uint64_t)k, f);
        if (s != RS_OK) {
            break;
        }
        rs_micro_factors_add(&row->ring, &f[0], 1.0 / ns);
        rs_micro_factors_add(&row->liner, &f[1], 1.0 / ns);
        rs_micro_factors_add(&row->both, &f[2], 1.0 / ns);
        sem_add(&acc_ring, &f[0]);
        sem_add(&acc_both, &f[2]);
    }
    rs_micro_free(m);
    sem_end(&acc_ring, ns, &row->ring_sem);
    sem_end(&acc_both, ns, &row->both_sem);
    if (s == RS_OK) {
        s = rs_micro_solver_factors(h_ratio, sig, st->gamma, 1.0, &row->s_ring);
    }
    if (s == RS_OK) {
        s = rs_micro_solver_factors(h_ratio, sig, st->gamma, -1.0, &row->s_liner);
    }
    if (s == RS_OK) {
        s = rs_micro_solver_factors(h_ratio, sig, st->gamma, row->vr_diff, &row->s_both);
    }
    rs_micro_pc_fit(h_ratio, &row->fit);
    row->phi_f_solver = rw_pc_phi_f_f64(h_ratio);
    row->phi_f_gauss = rs_micro_phi_f_gauss(h_ratio, 0.01);
    return s;
}

/* ---------------------------------------------------------------- below H = 0.5 */

/* E[w(u)] over the fluid of a Gaussian film, u = H + z > eps, z ~ N(0, 1): t = ln u takes the
 * steep part near u -> 0 out (dz = u dt), composite Simpson up to z = 10 */
typedef struct {
    double m0, m1, b0, b1; /* E[(kx - u^3)/(kx + u^3)], E[u], E[1/(u^3 + kx)], E[u/(u^3 + kx)] */
} emt_mom_t;

static emt_mom_t emt_moments(double h_ratio, double eps_ratio, double kx)
{
    const int n = 4000;
    const double a = log(eps_ratio), b = log(h_ratio + 10.0), dt = (b - a) / n;
    emt_mom_t mo = {0.0, 0.0, 0.0, 0.0};
    int k;
    for (k = 0; k <= n; ++k) {
        const double u = exp(a + k * dt), z = u - h_ratio, u3 = u * u * u;
        const double w = ((k == 0 || k == n) ? 1.0 : (k % 2 != 0) ? 4.0 : 2.0) * u * exp(-0.5 * z * z);
        mo.m0 += w * (kx - u3) / (kx + u3);
        mo.m1 += w * u;
        mo.b0 += w / (u3 + kx);
        mo.b1 += w * u / (u3 + kx);
    }
    mo.m0 *= dt / 3.0 / sqrt(2.0 * RS_PI);
    mo.m1 *= dt / 3.0 / sqrt(2.0 * RS_PI);
    mo.b0 *= dt / 3.0 / sqrt(2.0 * RS_PI);
    mo.b1 *= dt / 3.0 / sqrt(2.0 * RS_PI);
    return mo;
}

rs_status_t rs_micro_emt(double h_ratio, double eps_ratio, rs_micro_emt_t *out)
{
    double lo = log(1e-14), hi, kx = 0.0, a;
    emt_mom_t mo;
    int it;
    if (out == NULL || !isfinite(h_ratio) || !(eps_ratio > 0.0) || !(eps_ratio < h_ratio + 10.0)) {
        return RS_E_ARG;
    }
    a = 0.5 * erfc((h_ratio - eps_ratio) / sqrt(2.0)); /* P(z <= eps - H) */
    hi = log(fmax(1.0, 8.0 * pow(h_ratio + 5.0, 3.0)));
    /* F(kx) = a + E_fluid[(kx - u^3)/(kx + u^3)] rises with kx from 2a - 1; a root iff a < 1/2 */
    if (a < 0.5) {
        for (it = 0; it < 200; ++it) {
            const double mid = 0.5 * (lo + hi);
            mo = emt_moments(h_ratio, eps_ratio, exp(mid));
            if (a + mo.m0 > 0.0) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        kx = exp(0.5 * (lo + hi));
    }
    mo = emt_moments(h_ratio, eps_ratio, kx);
    out->kx = kx;
    out->contact_frac = a;
    out->ht_sigma = a * eps_ratio + mo.m1;
    /* the spots (u^3 = 0, no Couette source) add a / kx to E[1/(u^3 + kx)]: the flow stops at kx = 0 */
    out->Phi_s = (kx > 0.0) ? out->ht_sigma - mo.b1 / (mo.b0 + a / kx) : out->ht_sigma;
    return RS_OK;
}

/* running sums of the low-H readings (sum, sum of squares) */
typedef struct {
    double s0[5], s1[5];
} lowh_acc_t;

static void lowh_add(lowh_acc_t *acc, const rs_micro_factors_t *f)
{
    const double v[5] = {0.5 * (f->kx + f->ky), f->phi_s, f->f_sigma, f->fs_sigma, f->fp_sigma};
    int k;
    for (k = 0; k < 5; ++k) {
        acc->s0[k] += v[k];
        acc->s1[k] += v[k] * v[k];
    }
}

static double lowh_sem(const lowh_acc_t *acc, int n, int k)
{
    const double var = (n > 1) ? (acc->s1[k] - acc->s0[k] * acc->s0[k] / n) / (n - 1) : 0.0;
    return (var > 0.0) ? sqrt(var / n) : 0.0;
}

rs_status_t rs_micro_lowh_row(const rs_micro_study_t *st, double h_ratio, rs_micro_lowh_row_t *row)
{
    const double lam = MICRO_LAMBDA_M;
    lowh_acc_t acc;
    rs_micro_fopt_t fo;
    rs_micro_t *m;
    rs_status_t s = RS_OK;
    double sig;
    int n, k, ns, n0;
    if (st == NULL || row == NULL || !isfinite(h_ratio) || !(st->sigma_ring_m >= 0.0) ||
        !(st->sigma_liner_m >= 0.0) || !(st->sigma_ring_m + st->sigma_liner_m > 0.0) || !(st->gamma > 0.0) ||
        st->lambdas < 1 || st->cells_per_lambda < 4 || st->lambdas > 4096 || st->cells_per_lambda > 4096 ||
        st->samples < 0 || st->samples > 1000) {
        return RS_E_ARG;
    }
    ns = st->samples > 0 ? st->samples : 1;
    sig = sqrt(st->sigma_ring_m * st->sigma_ring_m + st->sigma_liner_m * st->sigma_liner_m);
    memset(row, 0, sizeof *row);
    memset(&acc, 0, sizeof acc);
    row->h_ratio = h_ratio;
    n = st->lambdas * st->cells_per_lambda;
    n0 = 4 * st->lambdas;
    m = rs_micro_create(n, n, st->lambdas * st->gamma * lam, st->lambdas * lam);
    if (m == NULL) {
        return RS_E_ARG;
    }
    memset(&fo, 0, sizeof fo);
    fo.h_m = h_ratio * sig;
    fo.sigma_m = sig;
    fo.instants = 1;
    fo.with_y = 1;
    for (k = 0; s == RS_OK && k < ns; ++k) {
        rs_micro_factors_t f;
        s = rs_micro_gauss(m, 1, n0, n0, st->gamma * lam, lam, sig, st->seed + 2u * (uint64_t)k);
        if (s == RS_OK) {
            s = rs_micro_factors(m, &fo, &f);
        }
        if (s != RS_OK) {
            break;
        }
        rs_micro_factors_add(&row->ring, &f, 1.0 / ns);
        lowh_add(&acc, &f);
    }
    rs_micro_free(m);
    row->k = 0.5 * (row->ring.kx + row->ring.ky);
    row->sem.k = lowh_sem(&acc, ns, 0);
    row->sem.phi_s = lowh_sem(&acc, ns, 1);
    row->sem.f_sigma = lowh_sem(&acc, ns, 2);
    row->sem.fs_sigma = lowh_sem(&acc, ns, 3);
    row->sem.fp_sigma = lowh_sem(&acc, ns, 4);
    if (s == RS_OK) {
        s = rs_micro_emt(h_ratio, 0.01, &row->emt);
    }
    return s;
}
