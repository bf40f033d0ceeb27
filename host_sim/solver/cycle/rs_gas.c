/* Ring-pack gas network, TR-BDF2 integrator; see rs_gas.h and docs/GAS.md. */
#include "rs_gas.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rw_gas.h"
#include "rs_util.h"

/* TR-BDF2 as an ESDIRK (Hosea & Shampine 1996): c = (0, g, 1),
 * A = [0 0 0; d d 0; w w d], b = (w, w, d), bhat = ((1-w)/3, (3w+1)/3, d/3),
 * g = 2 - sqrt2, d = g/2, w = sqrt2/4. */
#define SQRT2 1.41421356237309504880
#define TB_G (2.0 - SQRT2)
#define TB_D (1.0 - 0.5 * SQRT2)
#define TB_W (0.25 * SQRT2)
#define TB_BH1 ((1.0 - TB_W) / 3.0)
#define TB_BH2 ((3.0 * TB_W + 1.0) / 3.0)
#define TB_BH3 (TB_D / 3.0)

#define NEWTON_MAX_IT 10
#define NEWTON_TOL 1e-3 /* weighted norm of the Newton correction */
#define H_MIN_DEG 1e-9
#define H_INIT_DEG 1e-3
#define MAX_STEPS_PER_ADVANCE 50000000L

static int nstate(const rs_gas_net_t *net)
{
    return net->model == RS_CHAMBER_ADIABATIC ? 2 * net->n_ch : net->n_ch;
}

static double cv_of(const rs_gas_net_t *net)
{
    return net->r_jpkgk / (net->k - 1.0);
}

/* Pressure and temperature of chamber i from a state vector. */
static void chamber_pt(const rs_gas_net_t *net, const double *y, int i, double *p, double *t)
{
    if (net->model == RS_CHAMBER_ADIABATIC) {
        double m = y[i];
        double e = y[net->n_ch + i];
        *p = (net->k - 1.0) * e / net->v_m3[i];
        *t = m > 0.0 && e > 0.0 ? e / (m * cv_of(net)) : net->t_k[i];
    } else {
        *p = y[i] * net->r_jpkgk * net->t_k[i] / net->v_m3[i];
        *t = net->t_k[i];
    }
}

/* Right-hand side per crank degree: f = dy/dtheta; q[g] = gap mass flow [kg/deg]. */
static void rhs(const rs_gas_net_t *net, double theta, const double *y, double *f, double *q)
{
    double pn[RS_GAS_MAX_CH + 2] = {0.0};
    double tn[RS_GAS_MAX_CH + 2] = {0.0};
    double eq[RS_GAS_MAX_GAPS] = {0.0};
    const double per_deg = 1.0 / (6.0 * net->speed_rpm);
    const double cp = net->k * cv_of(net);
    int n = net->n_ch;
    int i;
    pn[0] = net->p_up(net->p_up_ctx, theta);
    tn[0] = net->t_up_k;
    for (i = 0; i < n; ++i) {
        chamber_pt(net, y, i, &pn[i + 1], &tn[i + 1]);
    }
    pn[n + 1] = net->p_down_pa;
    tn[n + 1] = net->t_down_k;
    for (i = 0; i <= n; ++i) {
        double md = rw_gas_orifice_mdot_kgps_f64(net->cd_area_m2[i], pn[i], tn[i], pn[i + 1],
                                                 tn[i + 1], net->k, net->r_jpkgk);
        q[i] = md * per_deg;
        eq[i] = cp * (md > 0.0 ? tn[i] : tn[i + 1]) * q[i];
    }
    for (i = 0; i < n; ++i) {
        f[i] = q[i] - q[i + 1];
        if (net->model == RS_CHAMBER_ADIABATIC) {
            f[n + i] = eq[i] - eq[i + 1];
        }
    }
}

/* Absolute tolerance of each state component. */
static void abs_tol(const rs_gas_net_t *net, double *at)
{
    int i;
    for (i = 0; i < net->n_ch; ++i) {
        at[i] = net->atol_pa * net->v_m3[i] / (net->r_jpkgk * net->t_k[i]);
        if (net->model == RS_CHAMBER_ADIABATIC) {
            at[net->n_ch + i] = net->atol_pa * net->v_m3[i] / (net->k - 1.0);
        }
    }
}

/* LU with partial pivoting of the n x n row-major matrix a; 0 on success. */
static int lu_factor(double *a, int n, int *piv)
{
    int i;
    int j;
    int k;
    for (k = 0; k < n; ++k) {
        int p = k;
        double best = fabs(a[k * n + k]);
        for (i = k + 1; i < n; ++i) {
            if (fabs(a[i * n + k]) > best) {
                best = fabs(a[i * n + k]);
                p = i;
            }
        }
        if (!(best > 0.0)) {
            return -1;
        }
        piv[k] = p;
        if (p != k) {
            for (j = 0; j < n; ++j) {
                double t = a[k * n + j];
                a[k * n + j] = a[p * n + j];
                a[p * n + j] = t;
            }
        }
        for (i = k + 1; i < n; ++i) {
            double l = a[i * n + k] / a[k * n + k];
            a[i * n + k] = l;
            for (j = k + 1; j < n; ++j) {
                a[i * n + j] -= l * a[k * n + j];
            }
        }
    }
    return 0;
}

static void lu_solve(const double *a, int n, const int *piv, double *b)
{
    int i;
    int j;
    for (i = 0; i < n; ++i) {
        if (piv[i] != i) {
            double t = b[i];
            b[i] = b[piv[i]];
            b[piv[i]] = t;
        }
        for (j = 0; j < i; ++j) {
            b[i] -= a[i * n + j] * b[j];
        }
    }
    for (i = n - 1; i >= 0; --i) {
        for (j = i + 1; j < n; ++j) {
            b[i] -= a[i * n + j] * b[j];
        }
        b[i] /= a[i * n + i];
    }
}

static double wnorm(const double *v, const double *y, const double *at, double rtol, int n)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        double w = fabs(v[i]) / (at[i] + rtol * fabs(y[i]));
        if (!(w <= m)) { /* also propagates NaN */
            m = w;
        }
    }
    return m;
}

/* Solve Y = base + h d f(theta, Y) by Newton with the factored M = I - h d J.
 * On return f and q hold f(theta, Y).  0 on convergence. */
static int newton(const rs_gas_net_t *net, rs_gas_state_t *st, double theta, double h,
                  const double *base, const double *lu, const int *piv, const double *at,
                  double *y, double *f, double *q)
{
    int n = nstate(net);
    int it;
    int i;
    double prev = 0.0;
    for (it = 0; it < NEWTON_MAX_IT; ++it) {
        double g[RS_GAS_MAX_STATE] = {0.0};
        double nrm;
        rhs(net, theta, y, f, q);
        st->fevals++;
        for (i = 0; i < n; ++i) {
            g[i] = -(y[i] - base[i] - h * TB_D * f[i]);
        }
        lu_solve(lu, n, piv, g);
        for (i = 0; i < n; ++i) {
            y[i] += g[i];
        }
        nrm = wnorm(g, y, at, net->rtol, n);
        if (!(nrm == nrm) || (it > 0 && nrm > 2.0 * prev)) {
            return -1;
        }
        if (nrm < NEWTON_TOL) {
            rhs(net, theta, y, f, q);
            st->fevals++;
            return 0;
        }
        prev = nrm;
    }
    return -1;
}

/* One TR-BDF2 step of size h from st.  Returns 0 and fills y1, dgap, err_w on
 * success (err_w = weighted error estimate), -1 on Newton failure. */
static int tb_step(const rs_gas_net_t *net, rs_gas_state_t *st, double h, double *y1,
                   double *dgap, double *err_w)
{
    int n = nstate(net);
    int ng = net->n_ch + 1;
    double th = st->theta_deg;
    double f1[RS_GAS_MAX_STATE] = {0.0};
    double f2[RS_GAS_MAX_STATE] = {0.0};
    double f3[RS_GAS_MAX_STATE] = {0.0};
    double q1[RS_GAS_MAX_GAPS] = {0.0};
    double q2[RS_GAS_MAX_GAPS] = {0.0};
    double q3[RS_GAS_MAX_GAPS] = {0.0};
    double m[RS_GAS_MAX_STATE * RS_GAS_MAX_STATE] = {0.0};
    int piv[RS_GAS_MAX_STATE] = {0};
    double at[RS_GAS_MAX_STATE] = {0.0};
    double base[RS_GAS_MAX_STATE] = {0.0};
    double y2[RS_GAS_MAX_STATE] = {0.0};
    double y3[RS_GAS_MAX_STATE] = {0.0};
    double e[RS_GAS_MAX_STATE] = {0.0};
    double ymax[RS_GAS_MAX_STATE] = {0.0};
    int i;
    int j;
    abs_tol(net, at);
    rhs(net, th, st->y, f1, q1);
    st->fevals++;
    /* finite-difference Jacobian at (th, y0); M = I - h d J */
    for (j = 0; j < n; ++j) {
        double yp[RS_GAS_MAX_STATE] = {0.0};
        double fp[RS_GAS_MAX_STATE] = {0.0};
        double qp[RS_GAS_MAX_GAPS] = {0.0};
        double dy = 1e-7 * (fabs(st->y[j]) + at[j] * 1e3);
        memcpy(yp, st->y, sizeof(double) * (size_t)n);
        yp[j] += dy;
        rhs(net, th, yp, fp, qp);
        st->fevals++;
        for (i = 0; i < n; ++i) {
            m[i * n + j] = (i == j ? 1.0 : 0.0) - h * TB_D * (fp[i] - f1[i]) / dy;
        }
    }
    if (lu_factor(m, n, piv) != 0) {
        return -1;
    }
    /* stage 2 (trapezoid to th + g h) */
    for (i = 0; i < n; ++i) {
        base[i] = st->y[i] + h * TB_D * f1[i];
        y2[i] = st->y[i] + TB_G * h * f1[i];
    }
    if (newton(net, st, th + TB_G * h, h, base, m, piv, at, y2, f2, q2) != 0) {
        return -1;
    }
    /* stage 3 (BDF2 to th + h) */
    for (i = 0; i < n; ++i) {
        base[i] = st->y[i] + h * TB_W * (f1[i] + f2[i]);
        y3[i] = st->y[i] + h * (TB_W * f1[i] + (TB_W + TB_D) * f2[i]);
    }
    if (newton(net, st, th + h, h, base, m, piv, at, y3, f3, q3) != 0) {
        return -1;
    }
    /* conservative update with the stage flows (b weights) */
    for (i = 0; i < n; ++i) {
        y1[i] = st->y[i] + h * (TB_W * f1[i] + TB_W * f2[i] + TB_D * f3[i]);
        e[i] = h * ((TB_W - TB_BH1) * f1[i] + (TB_W - TB_BH2) * f2[i] + (TB_D - TB_BH3) * f3[i]);
        ymax[i] = fabs(y1[i]) > fabs(st->y[i]) ? fabs(y1[i]) : fabs(st->y[i]);
    }
    for (i = 0; i < ng; ++i) {
        dgap[i] = h * (TB_W * q1[i] + TB_W * q2[i] + TB_D * q3[i]);
    }
    lu_solve(m, n, piv, e); /* Hosea-Shampine filter for stiff components */
    *err_w = wnorm(e, ymax, at, net->rtol, n);
    for (i = 0; i < n; ++i) {
        if (!(y1[i] > 0.0) || !isfinite(y1[i])) {
            return -1; /* non-physical state: retry smaller */
        }
    }
    return 0;
}

rs_status_t rs_gas_advance(const rs_gas_net_t *net, rs_gas_state_t *st, double theta_end_deg,
                           rs_err_t *err)
{
    int n = nstate(net);
    int ng = net->n_ch + 1;
    long guard = 0;
    while (st->theta_deg < theta_end_deg) {
        double rem = theta_end_deg - st->theta_deg;
        double h = st->h_deg;
        int last = 0;
        double y1[RS_GAS_MAX_STATE] = {0.0};
        double dgap[RS_GAS_MAX_GAPS] = {0.0};
        double errw = 0.0;
        int i;
        if (++guard > MAX_STEPS_PER_ADVANCE) {
            return rs_fail(err, RS_E_SOLVER, "gas: more than %ld steps", MAX_STEPS_PER_ADVANCE);
        }
        if (h > net->h_max_deg) {
            h = net->h_max_deg;
        }
        if (h >= rem * (1.0 - 1e-9)) {
            h = rem;
            last = 1;
        }
        if (tb_step(net, st, h, y1, dgap, &errw) != 0) {
            st->newton_fails++;
            st->rejects++;
            st->h_deg = 0.25 * h;
            if (st->h_deg < H_MIN_DEG) {
                return rs_fail(err, RS_E_SOLVER,
                               "gas: step size underflow at %.6f deg (Newton failure)",
                               st->theta_deg);
            }
            continue;
        }
        if (!(errw <= 1.0)) {
            double fac = errw == errw ? 0.9 * pow(errw, -1.0 / 3.0) : 0.2;
            st->rejects++;
            st->h_deg = h * (fac < 0.2 ? 0.2 : fac);
            if (st->h_deg < H_MIN_DEG) {
                return rs_fail(err, RS_E_SOLVER, "gas: step size underflow at %.6f deg",
                               st->theta_deg);
            }
            continue;
        }
        for (i = 0; i < n; ++i) {
            st->y[i] = y1[i];
        }
        for (i = 0; i < ng; ++i) {
            st->gap_kg[i] += dgap[i];
        }
        st->theta_deg = last ? theta_end_deg : st->theta_deg + h;
        st->steps++;
        {
            double fac = errw > 0.0 ? 0.9 * pow(errw, -1.0 / 3.0) : 4.0;
            if (fac > 4.0) {
                fac = 4.0;
            }
            if (fac < 0.2) {
                fac = 0.2;
            }
            /* a step clipped to the output grid keeps the larger proposal */
            if (!last || h * fac > st->h_deg) {
                st->h_deg = h * fac;
            }
        }
    }
    return RS_OK;
}

rs_status_t rs_gas_net_check(const rs_gas_net_t *net, rs_err_t *err)
{
    int i;
    if (net == NULL || net->n_ch < 1 || net->n_ch > RS_GAS_MAX_CH) {
        return rs_fail(err, RS_E_ARG, "gas: expected 1..%d chambers", RS_GAS_MAX_CH);
    }
    if (net->p_up == NULL) {
        return rs_fail(err, RS_E_ARG, "gas: no cylinder pressure");
    }
    for (i = 0; i <= net->n_ch; ++i) {
        if (!(net->cd_area_m2[i] >= 0.0) || !isfinite(net->cd_area_m2[i])) {
            return rs_fail(err, RS_E_ARG, "gas: gap %d: expected Cd*A >= 0", i + 1);
        }
    }
    for (i = 0; i < net->n_ch; ++i) {
        if (!(net->v_m3[i] > 0.0) || !(net->t_k[i] > 0.0)) {
            return rs_fail(err, RS_E_ARG, "gas: chamber %d: expected volume > 0 and T > 0", i + 1);
        }
    }
    if (!(net->k > 1.0) || !(net->r_jpkgk > 0.0) || !(net->t_up_k > 0.0) ||
        !(net->t_down_k > 0.0) || !(net->p_down_pa >= 0.0) || !(net->speed_rpm > 0.0) ||
        !(net->rtol > 0.0) || !(net->atol_pa > 0.0) || !(net->h_max_deg > 0.0) ||
        (net->model != RS_CHAMBER_ISOTHERMAL && net->model != RS_CHAMBER_ADIABATIC)) {
        return rs_fail(err, RS_E_ARG, "gas: bad k, R, temperatures, speed or tolerances");
    }
    return RS_OK;
}

rs_status_t rs_gas_net_from_config(const rs_config_t *cfg, rs_gas_net_t *net, rs_err_t *err)
{
    int i;
    if (cfg == NULL || net == NULL) {
        return rs_fail(err, RS_E_ARG, "gas: NULL argument");
    }
    memset(net, 0, sizeof *net);
    if (cfg->rings < 2) {
        return rs_fail(err, RS_E_VALUE, "gas: expected at least 2 rings, got %d", cfg->rings);
    }
    net->n_ch = cfg->rings - 1;
    for (i = 0; i < cfg->rings; ++i) {
        net->cd_area_m2[i] = cfg->cd * cfg->ring[i].blowby_area_m2;
    }
    for (i = 0; i < net->n_ch; ++i) {
        net->v_m3[i] = cfg->chamber[i].volume_m3;
        net->t_k[i] = cfg->chamber[i].temperature_k;
    }
    net->model = cfg->chamber_model;
    net->k = cfg->k;
    net->r_jpkgk = cfg->r_jpkgk;
    net->t_up_k = cfg->t_cyl_k;
    net->p_down_pa = cfg->p_crankcase_pa;
    net->t_down_k = cfg->t_crankcase_k;
    net->speed_rpm = cfg->speed_rpm;
    net->rtol = cfg->rtol;
    net->atol_pa = cfg->atol_pa;
    net->h_max_deg = cfg->h_max_deg;
    return RS_OK;
}

void rs_gas_state_init(const rs_gas_net_t *net, const double *p_pa, double theta_deg,
                       rs_gas_state_t *st)
{
    int i;
    memset(st, 0, sizeof *st);
    st->theta_deg = theta_deg;
    st->h_deg = H_INIT_DEG;
    for (i = 0; i < net->n_ch; ++i) {
        double m = p_pa[i] * net->v_m3[i] / (net->r_jpkgk * net->t_k[i]);
        st->y[i] = m;
        if (net->model == RS_CHAMBER_ADIABATIC) {
            st->y[net->n_ch + i] = m * cv_of(net) * net->t_k[i];
        }
    }
}

void rs_gas_state_pt(const rs_gas_net_t *net, const rs_gas_state_t *st, double *p_pa, double *t_k)
{
    int i;
    for (i = 0; i < net->n_ch; ++i) {
        double p;
        double t;
        chamber_pt(net, st->y, i, &p, &t);
        if (p_pa != NULL) {
            p_pa[i] = p;
        }
        if (t_k != NULL) {
            t_k[i] = t;
        }
    }
}

void rs_gas_flows(const rs_gas_net_t *net, const rs_gas_state_t *st, double *mdot_kgps)
{
    double f[RS_GAS_MAX_STATE] = {0.0};
    double q[RS_GAS_MAX_GAPS] = {0.0};
    int i;
    rhs(net, st->theta_deg, st->y, f, q);
    for (i = 0; i <= net->n_ch; ++i) {
        mdot_kgps[i] = q[i] * 6.0 * net->speed_rpm;
    }
}

void rs_gas_result_free(rs_gas_result_t *res)
{
    if (res == NULL) {
        return;
    }
    free(res->crank_deg);
    free(res->p_cyl_pa);
    free(res->p_pa);
    free(res->mdot_kgps);
    memset(res, 0, sizeof *res);
}

rs_status_t rs_gas_periodic(const rs_gas_net_t *net, int max_cycles, double periodic_tol,
                            double out_step_deg, rs_gas_progress_fn progress, void *progress_ctx,
                            rs_gas_result_t *res, rs_err_t *err)
{
    rs_gas_state_t st;
    double p0[RS_GAS_MAX_CH] = {0.0};
    double y_start[RS_GAS_MAX_STATE] = {0.0};
    double gap_start[RS_GAS_MAX_GAPS] = {0.0};
    double prev_blowby = 0.0;
    double nd;
    size_t nrows;
    size_t r;
    int n;
    int ng;
    int ns;
    int cyc;
    int i;
    rs_status_t s;
    if (res == NULL) {
        return rs_fail(err, RS_E_ARG, "gas: NULL result");
    }
    memset(res, 0, sizeof *res);
    s = rs_gas_net_check(net, err);
    if (s != RS_OK) {
        return s;
    }
    nd = 720.0 / out_step_deg;
    if (!(out_step_deg > 0.0) || fabs(nd - floor(nd + 0.5)) > 1e-9 || max_cycles < 1 ||
        !(periodic_tol > 0.0)) {
        return rs_fail(err, RS_E_ARG,
                       "gas: expected out_step_deg dividing 720, max_cycles >= 1, tolerance > 0");
    }
    n = net->n_ch;
    ng = n + 1;
    ns = nstate(net);
    nrows = (size_t)floor(nd + 0.5) + 1u;
    res->n_rows = nrows;
    res->n_ch = n;
    res->crank_deg = (double *)malloc(nrows * sizeof(double));
    res->p_cyl_pa = (double *)malloc(nrows * sizeof(double));
    res->p_pa = (double *)malloc(nrows * (size_t)n * sizeof(double));
    res->mdot_kgps = (double *)malloc(nrows * (size_t)ng * sizeof(double));
    if (res->crank_deg == NULL || res->p_cyl_pa == NULL || res->p_pa == NULL ||
        res->mdot_kgps == NULL) {
        rs_gas_result_free(res);
        return rs_fail(err, RS_E_MEM, "gas: out of memory");
    }
    for (i = 0; i < n; ++i) {
        p0[i] = net->p_down_pa > 0.0 ? net->p_down_pa : 1.0;
    }
    rs_gas_state_init(net, p0, 0.0, &st);
    for (cyc = 1; cyc <= max_cycles; ++cyc) {
        double base = 720.0 * (double)(cyc - 1);
        double change = 0.0;
        double blowby;
        memcpy(y_start, st.y, sizeof(double) * (size_t)ns);
        memcpy(gap_start, st.gap_kg, sizeof(double) * (size_t)ng);
        for (r = 0; r < nrows; ++r) {
            double th = base + out_step_deg * (double)r;
            if (r == nrows - 1) {
                th = base + 720.0;
            }
            if (r > 0) {
                s = rs_gas_advance(net, &st, th, err);
                if (s != RS_OK) {
                    rs_gas_result_free(res);
                    return s;
                }
            }
            res->crank_deg[r] = th - base;
            res->p_cyl_pa[r] = net->p_up(net->p_up_ctx, th);
            rs_gas_state_pt(net, &st, res->p_pa + r * (size_t)n, NULL);
            rs_gas_flows(net, &st, res->mdot_kgps + r * (size_t)ng);
        }
        for (i = 0; i < ns; ++i) {
            double c = fabs(st.y[i] - y_start[i]) / fabs(st.y[i]);
            if (c > change) {
                change = c;
            }
        }
        blowby = st.gap_kg[n] - gap_start[n];
        if (cyc > 1) {
            double c = fabs(blowby - prev_blowby) / (fabs(blowby) > 0.0 ? fabs(blowby) : 1.0);
            if (c > change) {
                change = c;
            }
        } else {
            change = change > 1.0 ? change : 1.0;
        }
        prev_blowby = blowby;
        res->cycles = cyc;
        res->change = change;
        if (progress != NULL) {
            progress(progress_ctx, cyc, change);
        }
        if (cyc >= 3 && change < periodic_tol) {
            res->converged = 1;
            break;
        }
    }
    /* summaries of the last cycle */
    {
        double stored = 0.0;
        double dt_s = out_step_deg / (6.0 * net->speed_rpm);
        for (i = 0; i < n; ++i) {
            stored += st.y[i] - y_start[i];
        }
        res->stored_change_kg = stored;
        for (i = 0; i < ng; ++i) {
            res->gap_kg_cycle[i] = st.gap_kg[i] - gap_start[i];
        }
        res->mass_residual_rel =
            (res->gap_kg_cycle[0] - res->gap_kg_cycle[n] - stored) /
            (fabs(res->gap_kg_cycle[0]) > 0.0 ? fabs(res->gap_kg_cycle[0]) : 1.0);
        for (i = 0; i < n; ++i) {
            res->peak_p_pa[i] = 0.0;
        }
        for (r = 0; r < nrows; ++r) {
            for (i = 0; i < n; ++i) {
                double p = res->p_pa[r * (size_t)n + (size_t)i];
                if (p > res->peak_p_pa[i]) {
                    res->peak_p_pa[i] = p;
                    res->peak_p_deg[i] = res->crank_deg[r];
                }
            }
            for (i = 0; i < ng; ++i) {
                double m = res->mdot_kgps[r * (size_t)ng + (size_t)i];
                if (fabs(m) > res->peak_mdot_kgps[i]) {
                    res->peak_mdot_kgps[i] = fabs(m);
                }
                if (r > 0) {
                    double m0 = res->mdot_kgps[(r - 1) * (size_t)ng + (size_t)i];
                    double a = m0 > 0.0 ? m0 : 0.0;
                    double b = m > 0.0 ? m : 0.0;
                    res->gap_down_kg_cycle[i] +=
                        0.5 * (a + b) * (res->crank_deg[r] - res->crank_deg[r - 1]) /
                        out_step_deg * dt_s;
                }
            }
        }
    }
    res->steps = st.steps;
    res->rejects = st.rejects;
    res->newton_fails = st.newton_fails;
    res->fevals = st.fevals;
    return RS_OK;
}
