/* Cylinder-pressure traces; see rs_trace.h. */
#include "rs_trace.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rw_kin.h"
#include "rs_util.h"

void rs_trace_free(rs_trace_t *tr)
{
    if (tr == NULL) {
        return;
    }
    free(tr->crank_deg);
    free(tr->p_pa);
    memset(tr, 0, sizeof *tr);
}

/* p_why NULL: p_cyl_pa in (0, 1e9); else in (0, p_max_pa], p_why saying what the bound is */
static rs_status_t parse_text(const char *name, const char *text, double p_max_pa, const char *p_why,
                              rs_trace_t *tr, rs_err_t *err)
{
    const char *p = text;
    char line[512];
    int ln = 0;
    int ncol = 0;
    size_t cap = 0;
    rs_status_t st = RS_OK;
    if (name == NULL || text == NULL || tr == NULL || err == NULL) {
        return RS_E_ARG;
    }
    memset(tr, 0, sizeof *tr);
    err->msg[0] = '\0';
    while (*p != '\0') {
        const char *nl = strchr(p, '\n');
        size_t len = nl != NULL ? (size_t)(nl - p) : strlen(p);
        char *s;
        char *f[4];
        int nf;
        double th;
        double pr;
        double sp = 0.0;
        ++ln;
        if (len >= sizeof line) {
            st = rs_fail(err, RS_E_SYNTAX, "%s:%d: line longer than %d characters", name, ln,
                         (int)sizeof line - 1);
            goto out;
        }
        memcpy(line, p, len);
        line[len] = '\0';
        p = nl != NULL ? nl + 1 : p + len;
        s = rs_trim(line);
        if (*s == '\0' || *s == '#') {
            continue;
        }
        if (ncol == 0) {
            if (strcmp(s, "crank_deg,p_cyl_pa") == 0) {
                ncol = 2;
            } else if (strcmp(s, "crank_deg,p_cyl_pa,speed_rpm") == 0) {
                ncol = 3;
                tr->has_speed = 1;
            } else {
                st = rs_fail(err, RS_E_SYNTAX,
                             "%s:%d: expected header 'crank_deg,p_cyl_pa' or "
                             "'crank_deg,p_cyl_pa,speed_rpm', got '%.80s'",
                             name, ln, s);
                goto out;
            }
            continue;
        }
        nf = rs_split_csv(s, f, 3);
        if (nf != ncol) {
            st = rs_fail(err, RS_E_SYNTAX, "%s:%d: expected %d comma-separated fields, got %s%d",
                         name, ln, ncol, nf > 3 ? "more than " : "", nf > 3 ? 3 : nf);
            goto out;
        }
        if (!rs_num(f[0], &th) || th < 0.0 || th > 720.0) {
            st = rs_fail(err, RS_E_VALUE,
                         "%s:%d: field 'crank_deg': expected a number in [0, 720], got '%.40s'",
                         name, ln, f[0]);
            goto out;
        }
        if (!rs_num(f[1], &pr) || !(pr > 0.0) || !(pr < 1e9)) {
            st = rs_fail(err, RS_E_VALUE,
                         "%s:%d: field 'p_cyl_pa': expected a number in (0, 1e9) Pa, got '%.40s'",
                         name, ln, f[1]);
            goto out;
        }
        if (p_why != NULL && !(pr <= p_max_pa)) {
            st = rs_fail(err, RS_E_VALUE,
                         "%s:%d: field 'p_cyl_pa': expected a number in (0, %.6g] Pa (%s), got '%.40s'",
                         name, ln, p_max_pa, p_why, f[1]);
            goto out;
        }
        if (ncol == 3) {
            if (!rs_num(f[2], &sp) || !(sp > 0.0) || !(sp <= 20000.0)) {
                st = rs_fail(err, RS_E_VALUE,
                             "%s:%d: field 'speed_rpm': expected a number in (0, 20000], got '%.40s'",
                             name, ln, f[2]);
                goto out;
            }
            if (tr->n > 0 && fabs(sp - tr->speed_rpm) > 1e-9 * tr->speed_rpm) {
                st = rs_fail(err, RS_E_VALUE,
                             "%s:%d: field 'speed_rpm': expected the same value on every line "
                             "(%.10g), got '%.40s'",
                             name, ln, tr->speed_rpm, f[2]);
                goto out;
            }
            tr->speed_rpm = sp;
        }
        if (tr->n > 0 && !(th > tr->crank_deg[tr->n - 1])) {
            st = rs_fail(err, RS_E_VALUE,
                         "%s:%d: field 'crank_deg': expected > %.10g (strictly increasing), got '%.40s'",
                         name, ln, tr->crank_deg[tr->n - 1], f[0]);
            goto out;
        }
        if (tr->n >= RS_TRACE_MAX_SAMPLES) {
            st = rs_fail(err, RS_E_VALUE, "%s:%d: more than %d samples", name, ln,
                         RS_TRACE_MAX_SAMPLES);
            goto out;
        }
        if (tr->n == cap) {
            size_t nc = cap == 0 ? 1024 : 2 * cap;
            double *a = (double *)realloc(tr->crank_deg, nc * sizeof *a);
            double *b;
            if (a == NULL) {
                st = rs_fail(err, RS_E_MEM, "%s:%d: out of memory", name, ln);
                goto out;
            }
            tr->crank_deg = a;
            b = (double *)realloc(tr->p_pa, nc * sizeof *b);
            if (b == NULL) {
                st = rs_fail(err, RS_E_MEM, "%s:%d: out of memory", name, ln);
                goto out;
            }
            tr->p_pa = b;
            cap = nc;
        }
        tr->crank_deg[tr->n] = th;
        tr->p_pa[tr->n] = pr;
        tr->n++;
        if (th == 720.0) {
            if (tr->crank_deg[0] != 0.0 ||
                fabs(pr - tr->p_pa[0]) > 1e-9 * tr->p_pa[0]) {
                st = rs_fail(err, RS_E_VALUE,
                             "%s:%d: a sample at 720 deg must repeat the sample at 0 deg "
                             "(periodic cycle), got p_cyl_pa '%.40s'",
                             name, ln, f[1]);
                goto out;
            }
            tr->n--; /* duplicate of 0 deg */
        }
    }
    if (ncol == 0) {
        st = rs_fail(err, RS_E_SYNTAX, "%s:%d: empty trace (no header 'crank_deg,p_cyl_pa')", name,
                     ln);
        goto out;
    }
    if (tr->n < 2) {
        st = rs_fail(err, RS_E_VALUE, "%s:%d: expected at least 2 samples, got %lu", name, ln,
                     (unsigned long)tr->n);
        goto out;
    }
out:
    if (st != RS_OK) {
        rs_trace_free(tr);
    }
    return st;
}

rs_status_t rs_trace_parse(const char *name, const char *text, rs_trace_t *tr, rs_err_t *err)
{
    return parse_text(name, text, 0.0, NULL, tr, err);
}

rs_status_t rs_trace_check_cycle(const rs_trace_t *tr, const char *name, rs_err_t *err)
{
    size_t i;
    size_t at = 0;
    double widest = 0.0;
    if (tr == NULL || tr->n < 1) {
        return rs_fail(err, RS_E_VALUE, "%s: no samples", name);
    }
    for (i = 0; i < tr->n; ++i) {
        const double next = i + 1 < tr->n ? tr->crank_deg[i + 1] : tr->crank_deg[0] + 720.0;
        if (next - tr->crank_deg[i] > widest) {
            widest = next - tr->crank_deg[i];
            at = i;
        }
    }
    for (i = 0; i < tr->n; ++i) {
        if (tr->p_pa[i] < RS_TRACE_CYCLE_P_MIN_PA) {
            return rs_fail(err, RS_E_VALUE,
                           "%s: p_cyl_pa %.4g Pa at %.4g deg is below %g Pa absolute: p_cyl_pa is the absolute "
                           "pressure in Pa (is the trace in bar or MPa?)",
                           name, tr->p_pa[i], tr->crank_deg[i], RS_TRACE_CYCLE_P_MIN_PA);
        }
    }
    if (widest > RS_TRACE_CYCLE_MAX_GAP_DEG) {
        return rs_fail(err, RS_E_VALUE,
                       "%s: %lu samples leave a gap of %.4g deg after %.4g deg; a cycle trace needs a "
                       "sample at least every %g deg over 0..720 deg",
                       name, (unsigned long)tr->n, widest, tr->crank_deg[at], RS_TRACE_CYCLE_MAX_GAP_DEG);
    }
    return RS_OK;
}

rs_status_t rs_trace_load_max(const char *path, double p_max_pa, const char *why, rs_trace_t *tr,
                              rs_err_t *err)
{
    char *buf = NULL;
    rs_status_t st;
    if (path == NULL || tr == NULL || err == NULL) {
        return RS_E_ARG;
    }
    memset(tr, 0, sizeof *tr);
    st = rs_read_text(path, (size_t)64 * 1024 * 1024, &buf, err);
    if (st != RS_OK) {
        return st;
    }
    st = parse_text(path, buf, p_max_pa, why, tr, err);
    free(buf);
    return st;
}

rs_status_t rs_trace_load(const char *path, rs_trace_t *tr, rs_err_t *err)
{
    return rs_trace_load_max(path, 0.0, NULL, tr, err);
}

double rs_trace_p_pa(const rs_trace_t *tr, double crank_deg)
{
    double th = fmod(crank_deg, 720.0);
    size_t lo;
    size_t hi;
    double t0;
    double t1;
    double p0;
    double p1;
    if (th < 0.0) {
        th += 720.0;
    }
    if (th >= 720.0) {
        th -= 720.0;
    }
    if (th < tr->crank_deg[0] || th >= tr->crank_deg[tr->n - 1]) {
        /* wrap segment: last sample -> first sample + 720 */
        t0 = tr->crank_deg[tr->n - 1];
        t1 = tr->crank_deg[0] + 720.0;
        p0 = tr->p_pa[tr->n - 1];
        p1 = tr->p_pa[0];
        if (th < t0) {
            th += 720.0;
        }
        return p0 + (p1 - p0) * (th - t0) / (t1 - t0);
    }
    lo = 0;
    hi = tr->n - 1; /* crank[lo] <= th < crank[hi] */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (tr->crank_deg[mid] <= th) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    t0 = tr->crank_deg[lo];
    t1 = tr->crank_deg[hi];
    p0 = tr->p_pa[lo];
    p1 = tr->p_pa[hi];
    return p0 + (p1 - p0) * (th - t0) / (t1 - t0);
}

/* ---- synthetic generator ---------------------------------------------- */

typedef struct {
    const rs_config_t *cfg;
    double vc_m3;   /* clearance volume */
    double ap_m2;   /* piston area */
    double q_j;     /* heat release per cycle */
    double p_int;
    double p_exh;
    double p_evo;   /* pressure at EVO (from the closed-cycle integration) */
} synth_t;

static double vol_m3(const synth_t *s, double th)
{
    rw_kin_f64_t k;
    (void)rw_kin_eval_f64(s->cfg->stroke_m, s->cfg->rod_m, 1.0, th, &k);
    return s->vc_m3 + s->ap_m2 * k.x_m;
}

/* dV/dtheta [m^3/deg] from the kinematic velocity at 1 rpm (omega = 6 deg/s). */
static double dvol_m3pdeg(const synth_t *s, double th)
{
    rw_kin_f64_t k;
    (void)rw_kin_eval_f64(s->cfg->stroke_m, s->cfg->rod_m, 1.0, th, &k);
    return s->ap_m2 * k.v_mps / 6.0;
}

/* Wiebe burn-rate dx_b/dtheta [1/deg]. */
static double wiebe_rate(const rs_config_t *c, double th)
{
    double u = (th - c->soc_deg) / c->burn_duration_deg;
    double m1 = c->wiebe_m + 1.0;
    if (u <= 0.0 || u >= 1.0) {
        return 0.0;
    }
    return c->wiebe_a * m1 / c->burn_duration_deg * pow(u, c->wiebe_m) *
           exp(-c->wiebe_a * pow(u, m1));
}

static double closed_rhs(const synth_t *s, double th, double p)
{
    double n = s->cfg->poly_n;
    double v = vol_m3(s, th);
    return -n * p / v * dvol_m3pdeg(s, th) + (n - 1.0) / v * s->q_j * wiebe_rate(s->cfg, th);
}

#define CLOSED_H_DEG 0.02

/* Integrate the closed cycle IVC..EVO by RK4; optionally sample into out at
 * the grid angles; returns the peak pressure and sets p_evo. */
static double closed_cycle(synth_t *s, double *pmax_deg, const double *grid, double *grid_p,
                           size_t ngrid)
{
    const rs_config_t *c = s->cfg;
    double th = c->ivc_deg;
    double p = s->p_int;
    double pmax = p;
    size_t gi = 0;
    long nsteps = (long)ceil((c->evo_deg - c->ivc_deg) / CLOSED_H_DEG);
    double h = (c->evo_deg - c->ivc_deg) / (double)nsteps;
    long i;
    *pmax_deg = th;
    while (grid != NULL && gi < ngrid && grid[gi] < th) {
        ++gi;
    }
    for (i = 0; i < nsteps; ++i) {
        double k1 = closed_rhs(s, th, p);
        double k2 = closed_rhs(s, th + 0.5 * h, p + 0.5 * h * k1);
        double k3 = closed_rhs(s, th + 0.5 * h, p + 0.5 * h * k2);
        double k4 = closed_rhs(s, th + h, p + h * k3);
        double pn = p + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        double thn = c->ivc_deg + h * (double)(i + 1);
        /* samples inside (th, thn]: cubic Hermite between the two RK4 nodes */
        while (grid != NULL && gi < ngrid && grid[gi] <= thn + 1e-12) {
            double u = (grid[gi] - th) / h;
            double f1 = k1;
            double f2 = closed_rhs(s, thn, pn);
            double h00 = 2 * u * u * u - 3 * u * u + 1;
            double h10 = u * u * u - 2 * u * u + u;
            double h01 = -2 * u * u * u + 3 * u * u;
            double h11 = u * u * u - u * u;
            grid_p[gi] = h00 * p + h10 * h * f1 + h01 * pn + h11 * h * f2;
            ++gi;
        }
        th = thn;
        p = pn;
        if (p > pmax) {
            pmax = p;
            *pmax_deg = th;
        }
    }
    s->p_evo = p;
    return pmax;
}

static double smoothstep(double u)
{
    if (u <= 0.0) {
        return 0.0;
    }
    if (u >= 1.0) {
        return 1.0;
    }
    return u * u * (3.0 - 2.0 * u);
}

/* Open-cycle pressure at th in [0, 720) outside IVC..EVO. */
static double open_p(const synth_t *s, double th)
{
    const rs_config_t *c = s->cfg;
    double t = th < c->ivc_deg ? th + 720.0 : th; /* unwrap: EVO .. IVC + 720 */
    double pe = s->p_exh + (s->p_evo - s->p_exh) * exp(-(t - c->evo_deg) / c->blowdown_deg);
    double w = smoothstep((t - c->ivo_deg) / (c->evc_deg + 720.0 - c->ivo_deg));
    return pe + (s->p_int - pe) * w;
}

static void synth_init(const rs_config_t *cfg, synth_t *s)
{
    s->cfg = cfg;
    s->ap_m2 = 0.25 * RS_PI * cfg->bore_m * cfg->bore_m;
    s->vc_m3 = s->ap_m2 * cfg->stroke_m / (cfg->compression_ratio - 1.0);
}

/* the samples of a cycle at step_deg, a divisor of 720 in (0, 10]; 0 (err set) when it is not */
static size_t cycle_samples(double step_deg, rs_err_t *err)
{
    const double nsteps_d = 720.0 / step_deg;
    if (!(step_deg > 0.0) || step_deg > 10.0 || fabs(nsteps_d - floor(nsteps_d + 0.5)) > 1e-9) {
        (void)rs_fail(err, RS_E_VALUE, "step: expected a divisor of 720 in (0, 10], got %.6g", step_deg);
        return 0;
    }
    return (size_t)floor(nsteps_d + 0.5);
}

rs_status_t rs_trace_calibrate(const rs_config_t *cfg, double *q_full_j, rs_err_t *err)
{
    synth_t s;
    double q_lo = 0.0;
    double q_hi;
    double pmax;
    double pmax_deg = 0.0;
    int it;
    if (cfg == NULL || q_full_j == NULL || err == NULL) {
        return RS_E_ARG;
    }
    *q_full_j = 0.0;
    synth_init(cfg, &s);
    /* calibration at full load, rated speed */
    s.p_int = cfg->p_intake_pa;
    s.p_exh = cfg->p_exhaust_pa;
    s.q_j = 0.0;
    if (closed_cycle(&s, &pmax_deg, NULL, NULL, 0) >= cfg->p_peak_pa) {
        return rs_fail(err, RS_E_VALUE,
                       "[combustion] key 'p_peak_pa': expected above the motored peak %.6g Pa, got %.6g",
                       closed_cycle(&s, &pmax_deg, NULL, NULL, 0), cfg->p_peak_pa);
    }
    q_hi = 1e3;
    for (it = 0; it < 60; ++it) {
        s.q_j = q_hi;
        if (closed_cycle(&s, &pmax_deg, NULL, NULL, 0) > cfg->p_peak_pa) {
            break;
        }
        q_hi *= 2.0;
    }
    for (it = 0; it < 100 && q_hi - q_lo > 1e-9 * q_hi; ++it) {
        s.q_j = 0.5 * (q_lo + q_hi);
        if (closed_cycle(&s, &pmax_deg, NULL, NULL, 0) > cfg->p_peak_pa) {
            q_hi = s.q_j;
        } else {
            q_lo = s.q_j;
        }
    }
    /* a peak the heat release cannot reach (no step sees the burn, no bracket) ends here */
    s.q_j = 0.5 * (q_lo + q_hi);
    pmax = closed_cycle(&s, &pmax_deg, NULL, NULL, 0);
    if (!(fabs(pmax - cfg->p_peak_pa) <= RS_TRACE_CALIB_RTOL * cfg->p_peak_pa)) {
        return rs_fail(err, RS_E_SOLVER,
                       "[combustion] heat-release calibration failed: peak %.6g Pa with %.6g J per cycle, "
                       "not p_peak_pa %.6g Pa within %g relative (burn_duration_deg, wiebe_a, wiebe_m, soc_deg)",
                       pmax, s.q_j, cfg->p_peak_pa, RS_TRACE_CALIB_RTOL);
    }
    *q_full_j = s.q_j;
    return RS_OK;
}

rs_status_t rs_trace_synth(const rs_config_t *cfg, double load, double rpm, double step_deg,
                           rs_trace_t *out, rs_synth_info_t *info, rs_err_t *err)
{
    double q_full_j;
    rs_status_t st;
    if (cfg == NULL || out == NULL || err == NULL) {
        return RS_E_ARG;
    }
    memset(out, 0, sizeof *out);
    if (!(load > 0.0) || !(load <= RS_TRACE_SYNTH_MAX_LOAD)) {
        return rs_fail(err, RS_E_VALUE, "--load: expected a number in (0, %g], got %.6g", RS_TRACE_SYNTH_MAX_LOAD, load);
    }
    if (!(rpm > 0.0) || !(rpm <= 20000.0)) {
        return rs_fail(err, RS_E_VALUE, "--rpm: expected a number in (0, 20000], got %.6g", rpm);
    }
    if (cycle_samples(step_deg, err) == 0) {
        return RS_E_VALUE;
    }
    if ((st = rs_trace_calibrate(cfg, &q_full_j, err)) != RS_OK) {
        return st;
    }
    return rs_trace_synth_q(cfg, q_full_j, load, load, rpm, step_deg, out, info, err);
}

rs_status_t rs_trace_synth_q(const rs_config_t *cfg, double q_full_j, double load, double boost_load, double rpm,
                             double step_deg, rs_trace_t *out, rs_synth_info_t *info, rs_err_t *err)
{
    synth_t s;
    double pmax;
    double pmax_deg = 0.0;
    size_t n;
    size_t i;
    double speed_f;
    rs_synth_info_t inf;
    if (cfg == NULL || out == NULL || err == NULL) {
        return RS_E_ARG;
    }
    memset(out, 0, sizeof *out);
    if (!(q_full_j > 0.0) || !isfinite(q_full_j)) {
        return rs_fail(err, RS_E_VALUE, "heat release: expected a calibrated q_full_j > 0 J, got %.6g", q_full_j);
    }
    if (!(load >= 0.0) || !(load <= RS_TRACE_SYNTH_MAX_LOAD)) {
        return rs_fail(err, RS_E_VALUE, "load: expected a number in [0, %g], got %.6g", RS_TRACE_SYNTH_MAX_LOAD,
                       load);
    }
    if (!(boost_load >= 0.0) || !(boost_load <= RS_TRACE_SYNTH_MAX_LOAD)) {
        return rs_fail(err, RS_E_VALUE, "boost load: expected a number in [0, %g], got %.6g",
                       RS_TRACE_SYNTH_MAX_LOAD, boost_load);
    }
    if (!(rpm > 0.0) || !(rpm <= 20000.0)) {
        return rs_fail(err, RS_E_VALUE, "--rpm: expected a number in (0, 20000], got %.6g", rpm);
    }
    if ((n = cycle_samples(step_deg, err)) == 0) {
        return RS_E_VALUE;
    }
    synth_init(cfg, &s);
    inf.q_full_j = q_full_j;
    /* this trace */
    speed_f = rpm / cfg->speed_rpm;
    s.q_j = inf.q_full_j * load;
    s.p_int = cfg->p_ambient_pa + (cfg->p_intake_pa - cfg->p_ambient_pa) * boost_load * speed_f * speed_f;
    s.p_exh = cfg->p_ambient_pa + (cfg->p_exhaust_pa - cfg->p_ambient_pa) * boost_load * speed_f * speed_f;
    out->crank_deg = (double *)calloc(n, sizeof(double));
    out->p_pa = (double *)calloc(n, sizeof(double));
    if (out->crank_deg == NULL || out->p_pa == NULL) {
        rs_trace_free(out);
        return rs_fail(err, RS_E_MEM, "synthetic trace: out of memory");
    }
    out->n = n;
    out->has_speed = 1;
    out->speed_rpm = rpm;
    for (i = 0; i < n; ++i) {
        out->crank_deg[i] = step_deg * (double)i;
    }
    /* closed part first (sets p_evo), then the open part */
    {
        size_t i0 = 0;
        size_t i1;
        while (i0 < n && out->crank_deg[i0] < cfg->ivc_deg) {
            ++i0;
        }
        i1 = i0;
        while (i1 < n && out->crank_deg[i1] <= cfg->evo_deg) {
            ++i1;
        }
        pmax = closed_cycle(&s, &pmax_deg, out->crank_deg + i0, out->p_pa + i0, i1 - i0);
        for (i = 0; i < n; ++i) {
            if (i < i0 || i >= i1) {
                out->p_pa[i] = open_p(&s, out->crank_deg[i]);
            }
        }
    }
    inf.imep_pa = rs_trace_imep_pa(cfg, out);
    inf.q_j = s.q_j;
    inf.p_max_pa = pmax;
    inf.p_max_deg = pmax_deg;
    inf.p_intake_pa = s.p_int;
    inf.p_exhaust_pa = s.p_exh;
    if (info != NULL) {
        *info = inf;
    }
    return RS_OK;
}

double rs_trace_imep_pa(const rs_config_t *cfg, const rs_trace_t *tr)
{
    /* indicated mean effective pressure: closed integral of p dV (trapezoid on the samples) */
    synth_t s;
    double w = 0.0;
    size_t i;
    memset(&s, 0, sizeof s);
    synth_init(cfg, &s);
    for (i = 0; i < tr->n; ++i) {
        const size_t j = (i + 1) % tr->n;
        const double t1 = tr->crank_deg[j] + (j == 0 ? 720.0 : 0.0);
        w += 0.5 * (tr->p_pa[i] + tr->p_pa[j]) * (vol_m3(&s, t1) - vol_m3(&s, tr->crank_deg[i]));
    }
    return w / (s.ap_m2 * cfg->stroke_m);
}

rs_status_t rs_trace_write(FILE *f, const rs_trace_t *tr)
{
    size_t i;
    if (fprintf(f, tr->has_speed ? "crank_deg,p_cyl_pa,speed_rpm\n" : "crank_deg,p_cyl_pa\n") < 0) {
        return RS_E_IO;
    }
    for (i = 0; i < tr->n; ++i) {
        int w = tr->has_speed
                    ? fprintf(f, "%.6f,%.9g,%.9g\n", tr->crank_deg[i], tr->p_pa[i], tr->speed_rpm)
                    : fprintf(f, "%.6f,%.9g\n", tr->crank_deg[i], tr->p_pa[i]);
        if (w < 0) {
            return RS_E_IO;
        }
    }
    return ferror(f) ? RS_E_IO : RS_OK;
}
