/* Ring face and bore geometry; see rs_profile.h. */
#include "rs_profile.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_util.h"

#define DEG2RAD (RS_PI / 180.0)

/* ---------------------------------------------------------------- minimiser */

typedef double (*fn1_t)(double x, const void *ctx);

/* Minimum of fn over [a, b]: n + 1 samples, then golden-section search
 * around the best sample (the function is smooth on a sample interval). */
static double min_over(fn1_t fn, const void *ctx, double a, double b, int n)
{
    const double gr = 0.5 * (sqrt(5.0) - 1.0);
    double best = INFINITY;
    int ib = 0;
    int i;
    double lo;
    double hi;
    double c;
    double d;
    double fc;
    double fd;
    for (i = 0; i <= n; ++i) {
        const double x = a + (b - a) * i / n;
        const double v = fn(x, ctx);
        if (v < best) {
            best = v;
            ib = i;
        }
    }
    lo = a + (b - a) * (ib > 0 ? ib - 1 : 0) / n;
    hi = a + (b - a) * (ib < n ? ib + 1 : n) / n;
    c = hi - gr * (hi - lo);
    d = lo + gr * (hi - lo);
    fc = fn(c, ctx);
    fd = fn(d, ctx);
    for (i = 0; i < 80; ++i) {
        if (fc < fd) {
            hi = d;
            d = c;
            fd = fc;
            c = hi - gr * (hi - lo);
            fc = fn(c, ctx);
        } else {
            lo = c;
            c = d;
            fc = fd;
            d = lo + gr * (hi - lo);
            fd = fn(d, ctx);
        }
    }
    return fmin(best, fmin(fc, fd));
}

/* ---------------------------------------------------------------- axial profile */

static double edge_relief(const rs_edge_t *e, double s)
{
    /* s: distance into the relief zone from its start (towards the edge) */
    if (s <= 0.0) {
        return 0.0;
    }
    switch (e->kind) {
    case RS_EDGE_PARABOLIC: {
        const double t = s / e->length_m;
        return e->drop_m * t * t;
    }
    case RS_EDGE_CIRCULAR: {
        const double r = e->radius_m;
        const double ss = fmin(s, r);
        return r - sqrt((r - ss) * (r + ss));
    }
    case RS_EDGE_NONE:
    default:
        return 0.0;
    }
}

static double edge_zone_m(const rs_edge_t *e)
{
    switch (e->kind) {
    case RS_EDGE_PARABOLIC:
        return e->length_m;
    case RS_EDGE_CIRCULAR:
        return e->length_m > 0.0 ? e->length_m : e->radius_m;
    case RS_EDGE_NONE:
    default:
        return 0.0;
    }
}

/* analytic h_x before the shift */
static double analytic_raw(const rs_profile_t *p, double x)
{
    const double hb = 0.5 * p->width_m;
    const double s = 2.0 * (x - p->crown_x_m) / p->width_m;
    const double lt = edge_zone_m(&p->edge_top);
    const double lb = edge_zone_m(&p->edge_bottom);
    double h = p->crown_m * s * s;
    if (lt > 0.0) {
        h += edge_relief(&p->edge_top, x - (-hb + lt) < 0.0 ? (-hb + lt) - x : 0.0);
    }
    if (lb > 0.0) {
        h += edge_relief(&p->edge_bottom, x - (hb - lb) > 0.0 ? x - (hb - lb) : 0.0);
    }
    return h;
}

/* PCHIP evaluation before the shift (x clamped to the table) */
static double table_raw(const rs_profile_t *p, double x)
{
    size_t lo = 0;
    size_t hi = p->n - 1;
    double h;
    double t;
    if (x <= p->x_m[0]) {
        return p->dh_m[0];
    }
    if (x >= p->x_m[hi]) {
        return p->dh_m[hi];
    }
    while (hi - lo > 1) {
        const size_t mid = lo + (hi - lo) / 2;
        if (p->x_m[mid] <= x) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    h = p->x_m[hi] - p->x_m[lo];
    t = (x - p->x_m[lo]) / h;
    {
        const double u = 1.0 - t;
        const double h00 = (1.0 + 2.0 * t) * u * u;
        const double h10 = t * u * u;
        const double h01 = t * t * (3.0 - 2.0 * t);
        const double h11 = -t * t * u;
        return h00 * p->dh_m[lo] + h10 * h * p->slope[lo] + h01 * p->dh_m[hi] +
               h11 * h * p->slope[hi];
    }
}

static double profile_raw(double x, const void *ctx)
{
    const rs_profile_t *p = (const rs_profile_t *)ctx;
    return p->kind == RS_PROFILE_TABLE ? table_raw(p, x) : analytic_raw(p, x);
}

double rs_profile_hx_m(const rs_profile_t *p, double x_m)
{
    const double h = profile_raw(x_m, p) - p->shift_m;
    return h > 0.0 ? h : 0.0;
}

void rs_profile_free(rs_profile_t *p)
{
    if (p == NULL) {
        return;
    }
    free(p->x_m);
    free(p->dh_m);
    free(p->slope);
    memset(p, 0, sizeof *p);
}

static rs_status_t check_edge(const rs_edge_t *e, const char *which, double width_m, rs_err_t *err)
{
    switch (e->kind) {
    case RS_EDGE_NONE:
        return RS_OK;
    case RS_EDGE_PARABOLIC:
        if (!(e->drop_m >= 0.0) || !(e->drop_m <= RS_PROFILE_MAX_DH_M)) {
            return rs_fail(err, RS_E_VALUE, "%s edge: drop %.6g m: expected in [0, %g] m", which,
                           e->drop_m, RS_PROFILE_MAX_DH_M);
        }
        if (!(e->length_m > 0.0) || !(e->length_m <= width_m)) {
            return rs_fail(err, RS_E_VALUE,
                           "%s edge: length %.6g m: expected in (0, face width %.6g] m", which,
                           e->length_m, width_m);
        }
        return RS_OK;
    case RS_EDGE_CIRCULAR:
        if (!(e->radius_m > 0.0) || !(e->radius_m <= width_m)) {
            return rs_fail(err, RS_E_VALUE,
                           "%s edge: radius %.6g m: expected in (0, face width %.6g] m", which,
                           e->radius_m, width_m);
        }
        if (!(e->length_m >= 0.0) || !(e->length_m <= e->radius_m)) {
            return rs_fail(err, RS_E_VALUE,
                           "%s edge: zone length %.6g m: expected in [0, radius %.6g] m", which,
                           e->length_m, e->radius_m);
        }
        return RS_OK;
    default:
        return rs_fail(err, RS_E_ARG, "%s edge: unknown kind %d", which, (int)e->kind);
    }
}

rs_status_t rs_profile_analytic(rs_profile_t *p, double width_m, double crown_m, double crown_x_m,
                                const rs_edge_t *top, const rs_edge_t *bottom, rs_err_t *err)
{
    static const rs_edge_t none = {RS_EDGE_NONE, 0.0, 0.0, 0.0};
    rs_status_t st;
    double hb;
    if (p == NULL) {
        return rs_fail(err, RS_E_ARG, "rs_profile_analytic: NULL profile");
    }
    memset(p, 0, sizeof *p);
    if (!(width_m > 0.0) || !isfinite(width_m)) {
        return rs_fail(err, RS_E_VALUE, "face width %.6g m: expected > 0", width_m);
    }
    if (!(crown_m >= 0.0) || !(crown_m <= width_m)) {
        return rs_fail(err, RS_E_VALUE, "crown height %.6g m: expected in [0, face width %.6g] m",
                       crown_m, width_m);
    }
    hb = 0.5 * width_m;
    if (!(fabs(crown_x_m) <= hb)) {
        return rs_fail(err, RS_E_VALUE,
                       "crown position %.6g m: expected within the face [-%.6g, %.6g] m", crown_x_m,
                       hb, hb);
    }
    p->edge_top = top != NULL ? *top : none;
    p->edge_bottom = bottom != NULL ? *bottom : none;
    if ((st = check_edge(&p->edge_top, "top", width_m, err)) != RS_OK ||
        (st = check_edge(&p->edge_bottom, "bottom", width_m, err)) != RS_OK) {
        memset(p, 0, sizeof *p);
        return st;
    }
    if (edge_zone_m(&p->edge_top) + edge_zone_m(&p->edge_bottom) > width_m * (1.0 + 1e-12)) {
        const double zt = edge_zone_m(&p->edge_top);
        const double zb = edge_zone_m(&p->edge_bottom);
        memset(p, 0, sizeof *p);
        return rs_fail(err, RS_E_VALUE,
                       "edge zones %.6g + %.6g m overlap: expected together <= face width %.6g m",
                       zt, zb, width_m);
    }
    p->kind = RS_PROFILE_ANALYTIC;
    p->width_m = width_m;
    p->crown_m = crown_m;
    p->crown_x_m = crown_x_m;
    p->shift_m = 0.0;
    /* the crown itself is a candidate so that a plain barrel has shift 0 exactly */
    p->shift_m = fmin(analytic_raw(p, crown_x_m), min_over(profile_raw, p, -hb, hb, 4096));
    return RS_OK;
}

/* ---------------------------------------------------------------- measured table */

/* Fritsch-Butland PCHIP slopes with the usual one-sided, shape-preserving ends. */
static void pchip_slopes(const double *x, const double *y, double *d, size_t n)
{
    size_t k;
    if (n == 2) {
        d[0] = d[1] = (y[1] - y[0]) / (x[1] - x[0]);
        return;
    }
    for (k = 1; k + 1 < n; ++k) {
        const double h0 = x[k] - x[k - 1];
        const double h1 = x[k + 1] - x[k];
        const double d0 = (y[k] - y[k - 1]) / h0;
        const double d1 = (y[k + 1] - y[k]) / h1;
        if (d0 * d1 <= 0.0) {
            d[k] = 0.0;
        } else {
            const double w1 = 2.0 * h1 + h0;
            const double w2 = h1 + 2.0 * h0;
            d[k] = (w1 + w2) / (w1 / d0 + w2 / d1);
        }
    }
    /* ends: three-point formula, limited */
    {
        const double h0 = x[1] - x[0];
        const double h1 = x[2] - x[1];
        const double d0 = (y[1] - y[0]) / h0;
        const double d1 = (y[2] - y[1]) / h1;
        double e = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if (e * d0 <= 0.0) {
            e = 0.0;
        } else if (d0 * d1 < 0.0 && fabs(e) > fabs(3.0 * d0)) {
            e = 3.0 * d0;
        }
        d[0] = e;
    }
    {
        const double h0 = x[n - 1] - x[n - 2];
        const double h1 = x[n - 2] - x[n - 3];
        const double d0 = (y[n - 1] - y[n - 2]) / h0;
        const double d1 = (y[n - 2] - y[n - 3]) / h1;
        double e = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if (e * d0 <= 0.0) {
            e = 0.0;
        } else if (d0 * d1 < 0.0 && fabs(e) > fabs(3.0 * d0)) {
            e = 3.0 * d0;
        }
        d[n - 1] = e;
    }
}

static rs_status_t grow(rs_profile_t *p, size_t *cap)
{
    const size_t nc = *cap == 0 ? 256 : 2 * *cap;
    double *a = (double *)realloc(p->x_m, nc * sizeof *a);
    double *b;
    if (a == NULL) {
        return RS_E_MEM;
    }
    p->x_m = a;
    b = (double *)realloc(p->dh_m, nc * sizeof *b);
    if (b == NULL) {
        return RS_E_MEM;
    }
    p->dh_m = b;
    *cap = nc;
    return RS_OK;
}

rs_status_t rs_profile_table_parse(rs_profile_t *p, const char *name, const char *text,
                                   double width_m, double x0_m, rs_err_t *err)
{
    const char *s = text;
    char line[256];
    int ln = 0;
    int have_header = 0;
    size_t cap = 0;
    rs_status_t st = RS_OK;
    double hb;
    if (p == NULL || name == NULL || text == NULL) {
        return rs_fail(err, RS_E_ARG, "rs_profile_table_parse: NULL argument");
    }
    memset(p, 0, sizeof *p);
    if (!(width_m >= 0.0) || !isfinite(width_m) || !isfinite(x0_m)) {
        return rs_fail(err, RS_E_ARG, "%s: face width %.6g m / x0 %.6g m: expected finite, width >= 0",
                       name, width_m, x0_m);
    }
    while (*s != '\0') {
        const char *nl = strchr(s, '\n');
        const size_t len = nl != NULL ? (size_t)(nl - s) : strlen(s);
        char *t;
        char *comma;
        const char *fx;
        const char *fh;
        double x;
        double dh;
        ++ln;
        if (len >= sizeof line) {
            st = rs_fail(err, RS_E_SYNTAX, "%s:%d: line longer than %d characters", name, ln,
                         (int)sizeof line - 1);
            goto out;
        }
        memcpy(line, s, len);
        line[len] = '\0';
        s = nl != NULL ? nl + 1 : s + len;
        t = rs_trim(line);
        if (*t == '\0' || *t == '#') {
            continue;
        }
        if (!have_header) {
            if (strcmp(t, "x_m,dh_m") != 0) {
                st = rs_fail(err, RS_E_SYNTAX, "%s:%d: expected header 'x_m,dh_m', got '%.80s'",
                             name, ln, t);
                goto out;
            }
            have_header = 1;
            continue;
        }
        comma = strchr(t, ',');
        if (comma == NULL || strchr(comma + 1, ',') != NULL) {
            st = rs_fail(err, RS_E_SYNTAX, "%s:%d: expected 2 comma-separated fields 'x_m,dh_m', got '%.80s'",
                         name, ln, t);
            goto out;
        }
        *comma = '\0';
        fx = rs_trim(t);
        fh = rs_trim(comma + 1);
        if (!rs_num(fx, &x) || fabs(x) > 1.0) {
            st = rs_fail(err, RS_E_VALUE, "%s:%d: field 'x_m': expected a number in [-1, 1] m, got '%.40s'",
                         name, ln, fx);
            goto out;
        }
        if (!rs_num(fh, &dh) || fabs(dh) > RS_PROFILE_MAX_DH_M) {
            st = rs_fail(err, RS_E_VALUE,
                         "%s:%d: field 'dh_m': expected a number in [-%g, %g] m, got '%.40s'", name,
                         ln, RS_PROFILE_MAX_DH_M, RS_PROFILE_MAX_DH_M, fh);
            goto out;
        }
        if (p->n > 0 && !(x > p->x_m[p->n - 1])) {
            st = rs_fail(err, RS_E_VALUE,
                         "%s:%d: field 'x_m': expected > %.10g (strictly increasing), got '%.40s'",
                         name, ln, p->x_m[p->n - 1], fx);
            goto out;
        }
        if (p->n >= RS_PROFILE_MAX_POINTS) {
            st = rs_fail(err, RS_E_VALUE, "%s:%d: more than %d points", name, ln,
                         RS_PROFILE_MAX_POINTS);
            goto out;
        }
        if (p->n == cap && grow(p, &cap) != RS_OK) {
            st = rs_fail(err, RS_E_MEM, "%s:%d: out of memory", name, ln);
            goto out;
        }
        p->x_m[p->n] = x;
        p->dh_m[p->n] = dh;
        p->n++;
    }
    if (!have_header) {
        st = rs_fail(err, RS_E_SYNTAX, "%s:%d: empty profile (no header 'x_m,dh_m')", name, ln);
        goto out;
    }
    if (p->n < 2) {
        st = rs_fail(err, RS_E_VALUE, "%s:%d: expected at least 2 points, got %lu", name, ln,
                     (unsigned long)p->n);
        goto out;
    }
    if (width_m == 0.0) {
        x0_m = 0.5 * (p->x_m[0] + p->x_m[p->n - 1]);
        width_m = p->x_m[p->n - 1] - p->x_m[0];
    }
    hb = 0.5 * width_m;
    {
        const double tol = 1e-9 * width_m;
        const double lo = p->x_m[0] - x0_m;
        const double hi = p->x_m[p->n - 1] - x0_m;
        if (lo > -hb + tol || hi < hb - tol) {
            st = rs_fail(err, RS_E_VALUE,
                         "%s: measured range x - x0 = [%.6g, %.6g] m does not cover the face "
                         "[-%.6g, %.6g] m (no extrapolation)",
                         name, lo, hi, hb, hb);
            goto out;
        }
    }
    {
        size_t k;
        for (k = 0; k < p->n; ++k) {
            p->x_m[k] -= x0_m;
        }
    }
    p->slope = (double *)malloc(p->n * sizeof *p->slope);
    if (p->slope == NULL) {
        st = rs_fail(err, RS_E_MEM, "%s: out of memory", name);
        goto out;
    }
    pchip_slopes(p->x_m, p->dh_m, p->slope, p->n);
    p->kind = RS_PROFILE_TABLE;
    p->width_m = width_m;
    /* PCHIP stays between the two node values of each interval: the minimum
     * over the face is at a node inside it or at an end of the face */
    {
        double m = fmin(table_raw(p, -hb), table_raw(p, hb));
        size_t k;
        for (k = 0; k < p->n; ++k) {
            if (p->x_m[k] > -hb && p->x_m[k] < hb) {
                m = fmin(m, p->dh_m[k]);
            }
        }
        p->shift_m = m;
    }
out:
    if (st != RS_OK) {
        rs_profile_free(p);
    }
    return st;
}

rs_status_t rs_profile_table_load(rs_profile_t *p, const char *path, double width_m, double x0_m,
                                  rs_err_t *err)
{
    char *text = NULL;
    rs_status_t st;
    if (p == NULL || path == NULL) {
        return rs_fail(err, RS_E_ARG, "rs_profile_table_load: NULL argument");
    }
    memset(p, 0, sizeof *p);
    st = rs_read_text(path, (size_t)16 * 1024 * 1024, &text, err);
    if (st != RS_OK) {
        return st;
    }
    st = rs_profile_table_parse(p, path, text, width_m, x0_m, err);
    free(text);
    return st;
}

rs_status_t rs_profile_from_ring(rs_profile_t *p, const rs_ring_t *r, rs_err_t *err)
{
    rs_edge_t e = {RS_EDGE_NONE, 0.0, 0.0, 0.0};
    if (p == NULL || r == NULL) {
        return rs_fail(err, RS_E_ARG, "rs_profile_from_ring: NULL argument");
    }
    if (r->face == RS_FACE_MEASURED) {
        return rs_profile_table_load(p, r->profile_file, r->axial_height_m, 0.0, err);
    }
    if (r->edge_drop_m > 0.0 && r->edge_length_m > 0.0) {
        e.kind = RS_EDGE_PARABOLIC;
        e.drop_m = r->edge_drop_m;
        e.length_m = r->edge_length_m;
    }
    return rs_profile_analytic(p, r->axial_height_m,
                               r->face == RS_FACE_BARREL ? r->crown_height_m : 0.0,
                               r->face == RS_FACE_BARREL ? r->crown_offset_m : 0.0, &e, &e, err);
}

/* ---------------------------------------------------------------- bore */

static double bore_raw(double y, const void *ctx)
{
    const rs_bore_t *b = (const rs_bore_t *)ctx;
    const double th = b->gap_angle_deg * DEG2RAD + (0.5 * b->gap_m + y) / (0.5 * b->bore_m);
    double h = 0.0;
    int k;
    for (k = 0; k < b->n_orders; ++k) {
        const rs_bore_order_t *o = &b->orders[k];
        h += o->amp_m * cos(o->order * (th - o->phase_deg * DEG2RAD));
    }
    if (b->tip_length_m > 0.0) {
        const double d = fmin(y, b->length_m - y);
        if (d < b->tip_length_m) {
            const double s = 1.0 - fmax(d, 0.0) / b->tip_length_m;
            h += b->tip_lift_m * s * s;
        }
    }
    return h;
}

double rs_bore_hy_m(const rs_bore_t *b, double y_m)
{
    const double h = bore_raw(y_m, b) - b->shift_m;
    return h > 0.0 ? h : 0.0;
}

rs_status_t rs_bore_init(rs_bore_t *b, double bore_m, double gap_m, double gap_angle_deg,
                         int n_orders, const rs_bore_order_t *orders, double tip_lift_m,
                         double tip_length_m, rs_err_t *err)
{
    int k;
    int kmax = 1;
    if (b == NULL) {
        return rs_fail(err, RS_E_ARG, "rs_bore_init: NULL bore");
    }
    memset(b, 0, sizeof *b);
    if (!(bore_m > 0.0) || !(bore_m <= 10.0)) {
        return rs_fail(err, RS_E_VALUE, "bore diameter %.6g m: expected in (0, 10] m", bore_m);
    }
    if (!(gap_m >= 0.0) || !(gap_m < RS_PI * bore_m)) {
        return rs_fail(err, RS_E_VALUE, "ring gap %.6g m: expected in [0, pi D = %.6g) m", gap_m,
                       RS_PI * bore_m);
    }
    if (!isfinite(gap_angle_deg)) {
        return rs_fail(err, RS_E_VALUE, "gap angle: expected a finite angle in deg");
    }
    if (n_orders < 0 || n_orders > RS_BORE_MAX_ORDERS || (n_orders > 0 && orders == NULL)) {
        return rs_fail(err, RS_E_VALUE, "%d bore orders: expected 0..%d", n_orders,
                       RS_BORE_MAX_ORDERS);
    }
    for (k = 0; k < n_orders; ++k) {
        const rs_bore_order_t *o = &orders[k];
        if (o->order < 1 || o->order > RS_BORE_MAX_ORDER) {
            return rs_fail(err, RS_E_VALUE, "bore order %d: expected an order in 1..%d", o->order,
                           RS_BORE_MAX_ORDER);
        }
        if (!(o->amp_m >= 0.0) || !(o->amp_m <= RS_PROFILE_MAX_DH_M)) {
            return rs_fail(err, RS_E_VALUE, "bore order %d: amplitude %.6g m: expected in [0, %g] m",
                           o->order, o->amp_m, RS_PROFILE_MAX_DH_M);
        }
        if (!isfinite(o->phase_deg)) {
            return rs_fail(err, RS_E_VALUE, "bore order %d: phase: expected a finite angle in deg",
                           o->order);
        }
        kmax = o->order > kmax ? o->order : kmax;
    }
    b->length_m = RS_PI * bore_m - gap_m;
    if (!(fabs(tip_lift_m) <= RS_PROFILE_MAX_DH_M)) {
        return rs_fail(err, RS_E_VALUE, "tip lift %.6g m: expected in [-%g, %g] m", tip_lift_m,
                       RS_PROFILE_MAX_DH_M, RS_PROFILE_MAX_DH_M);
    }
    if (!(tip_length_m >= 0.0) || !(tip_length_m <= 0.5 * b->length_m) ||
        (tip_lift_m != 0.0 && !(tip_length_m > 0.0))) {
        return rs_fail(err, RS_E_VALUE,
                       "tip length %.6g m: expected in %s0, L/2 = %.6g] m", tip_length_m,
                       tip_lift_m != 0.0 ? "(" : "[", 0.5 * b->length_m);
    }
    b->bore_m = bore_m;
    b->gap_m = gap_m;
    b->gap_angle_deg = gap_angle_deg;
    b->n_orders = n_orders;
    for (k = 0; k < n_orders; ++k) {
        b->orders[k] = orders[k];
    }
    b->tip_lift_m = tip_lift_m;
    b->tip_length_m = tip_length_m;
    b->shift_m = 0.0;
    if (n_orders > 0 || tip_lift_m != 0.0) {
        /* samples: >= 64 per period of the highest order, and >= 16 over a tip zone */
        int n = 64 * kmax;
        if (tip_length_m > 0.0) {
            const double nt = 16.0 * b->length_m / tip_length_m;
            n = nt > n ? (nt < 1e6 ? (int)nt : 1000000) : n;
        }
        n = n < 4096 ? 4096 : n;
        b->shift_m = fmin(fmin(bore_raw(0.0, b), bore_raw(b->length_m, b)),
                          min_over(bore_raw, b, 0.0, b->length_m, n));
    }
    return RS_OK;
}

rs_status_t rs_bore_from_config(rs_bore_t *b, const rs_config_t *cfg, int ring, rs_err_t *err)
{
    rs_bore_order_t o[RS_CFG_BORE_ORDERS];
    int n = 0;
    int k;
    const rs_ring_t *r;
    if (b == NULL || cfg == NULL || ring < 0 || ring >= cfg->rings) {
        return rs_fail(err, RS_E_ARG, "rs_bore_from_config: bad argument (ring %d)", ring + 1);
    }
    r = &cfg->ring[ring];
    for (k = 0; k < RS_CFG_BORE_ORDERS; ++k) {
        if (cfg->bore_amp_m[k] > 0.0) {
            o[n].order = k + RS_CFG_BORE_ORDER0;
            o[n].amp_m = cfg->bore_amp_m[k];
            o[n].phase_deg = cfg->bore_phase_deg[k];
            ++n;
        }
    }
    return rs_bore_init(b, cfg->bore_m, r->gap_width_m, r->gap_angle_deg, n, o, r->tip_lift_m,
                        r->tip_length_m, err);
}

/* ---------------------------------------------------------------- callback */

double rs_geo_h_m(double x_m, double y_m, void *ctx)
{
    const rs_geo_t *g = (const rs_geo_t *)ctx;
    double h = rs_profile_hx_m(g->face, x_m);
    if (g->bore != NULL) {
        h += rs_bore_hy_m(g->bore, y_m);
    }
    return h;
}
