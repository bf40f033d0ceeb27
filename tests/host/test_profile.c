/*
 * Ring face and bore geometry (host_sim/solver/film/rs_profile) against values written
 * out independently here: parabola and edge formulas, a measured CSV with
 * every kind of error (one line naming file, line and field), PCHIP
 * interpolation properties (exact on linear data, no overshoot, C1, close
 * to a sampled parabola), bore Fourier orders and tip lift against direct
 * evaluation and brute-force minima, and the engine-configuration helpers
 * with their new keys.
 * Run: build/tests/test_profile (from the repository root or with RW_SRCDIR).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_config.h"
#include "rs_film.h"
#include "rs_profile.h"
#include "rs_util.h"
#include "rw_test.h"

#define PI 3.14159265358979323846

static void out(const char *s) { fputs(s, stdout); }

static const char *srcdir(void)
{
    const char *s = getenv("RW_SRCDIR");
    return s != NULL ? s : ".";
}

/* ---------------------------------------------------------------- analytic faces */

static void test_barrel_values(void)
{
    const double B = 4.4e-3, C = 16e-6;
    rs_profile_t p;
    rs_err_t err;
    RW_CHECK(rs_profile_analytic(&p, B, C, 0.0, NULL, NULL, &err) == RS_OK);
    RW_CHECK(p.shift_m == 0.0);
    RW_CHECK(rs_profile_hx_m(&p, 0.0) == 0.0);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, B / 2), C, 0.0, 1e-14);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, -B / 2), C, 0.0, 1e-14);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, B / 4), C / 4, 0.0, 1e-14);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, -0.3e-3), C * pow(2 * 0.3e-3 / B, 2), 0.0, 1e-14);
    /* crown radius R = B^2 / (8 C): h = x^2 / (2 R) */
    {
        const double R = B * B / (8 * C), x = 1.234e-3;
        RW_CHECK_NEAR(rs_profile_hx_m(&p, x), x * x / (2 * R), 0.0, 1e-13);
    }
    /* offset crown: minimum moves, curvature kept */
    {
        const double xc = 0.6e-3;
        RW_CHECK(rs_profile_analytic(&p, B, C, xc, NULL, NULL, &err) == RS_OK);
        RW_CHECK(rs_profile_hx_m(&p, xc) == 0.0);
        RW_CHECK_NEAR(rs_profile_hx_m(&p, -B / 2), C * pow(2 * (-B / 2 - xc) / B, 2), 0.0, 1e-14);
        RW_CHECK_NEAR(rs_profile_hx_m(&p, B / 2), C * pow(2 * (B / 2 - xc) / B, 2), 0.0, 1e-14);
        /* crown at the very edge */
        RW_CHECK(rs_profile_analytic(&p, B, C, B / 2, NULL, NULL, &err) == RS_OK);
        RW_CHECK(rs_profile_hx_m(&p, B / 2) == 0.0);
        RW_CHECK_NEAR(rs_profile_hx_m(&p, -B / 2), 4 * C, 0.0, 1e-14);
    }
    /* bad input: one line each */
    RW_CHECK(rs_profile_analytic(&p, 0.0, C, 0.0, NULL, NULL, &err) == RS_E_VALUE &&
             strstr(err.msg, "face width") != NULL);
    RW_CHECK(rs_profile_analytic(&p, B, -1e-6, 0.0, NULL, NULL, &err) == RS_E_VALUE &&
             strstr(err.msg, "crown height") != NULL);
    RW_CHECK(rs_profile_analytic(&p, B, C, 0.6 * B, NULL, NULL, &err) == RS_E_VALUE &&
             strstr(err.msg, "crown position") != NULL);
    RW_CHECK(rs_profile_analytic(&p, B, NAN, 0.0, NULL, NULL, &err) == RS_E_VALUE);
    RW_CHECK(strchr(err.msg, '\n') == NULL);
}

static void test_flat_and_edges(void)
{
    const double B = 5e-3;
    rs_profile_t p;
    rs_err_t err;
    rs_edge_t par = {RS_EDGE_PARABOLIC, 2e-6, 1e-3, 0.0};
    rs_edge_t circ = {RS_EDGE_CIRCULAR, 0.0, 0.0, 0.3e-3};
    int i;
    /* perfectly flat */
    RW_CHECK(rs_profile_analytic(&p, B, 0.0, 0.0, NULL, NULL, &err) == RS_OK);
    for (i = 0; i <= 50; ++i) {
        RW_CHECK(rs_profile_hx_m(&p, -B / 2 + B * i / 50) == 0.0);
    }
    /* parabolic top edge, circular bottom edge */
    RW_CHECK(rs_profile_analytic(&p, B, 0.0, 0.0, &par, &circ, &err) == RS_OK);
    RW_CHECK(p.shift_m == 0.0);
    RW_CHECK(rs_profile_hx_m(&p, 0.0) == 0.0);
    RW_CHECK(rs_profile_hx_m(&p, -B / 2 + 1e-3) == 0.0);         /* start of the top zone */
    RW_CHECK_NEAR(rs_profile_hx_m(&p, -B / 2), 2e-6, 0.0, 1e-12); /* the drop at the edge */
    RW_CHECK_NEAR(rs_profile_hx_m(&p, -B / 2 + 0.5e-3), 0.5e-6, 0.0, 1e-12);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, -B / 2 + 0.25e-3), 2e-6 * 0.5625, 0.0, 1e-12);
    RW_CHECK(rs_profile_hx_m(&p, B / 2 - 0.3e-3) == 0.0);
    /* quarter round: r - sqrt((r - s)(r + s)) at s = r amplifies the rounding of s (~1e-20 m) */
    RW_CHECK_NEAR(rs_profile_hx_m(&p, B / 2), 0.3e-3, 0.0, 1e-7);
    {
        const double s = 0.1e-3, r = 0.3e-3;
        RW_CHECK_NEAR(rs_profile_hx_m(&p, B / 2 - r + s), r - sqrt(r * r - s * s), 0.0, 1e-12);
    }
    /* C1 at the start of the parabolic zone: one-sided slopes ~ 0 */
    {
        const double x0 = -B / 2 + 1e-3, d = 1e-7;
        const double sl = (rs_profile_hx_m(&p, x0) - rs_profile_hx_m(&p, x0 - d)) / d;
        RW_CHECK(fabs(sl) < 2 * 2e-6 / 1e-3 * d / 1e-3 * 1.01);
    }
    /* circular zone shorter than the radius */
    circ.length_m = 0.1e-3;
    RW_CHECK(rs_profile_analytic(&p, B, 0.0, 0.0, NULL, &circ, &err) == RS_OK);
    RW_CHECK(rs_profile_hx_m(&p, B / 2 - 0.1e-3) == 0.0);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, B / 2), 0.3e-3 - sqrt(0.09e-6 - 0.01e-6), 0.0, 1e-12);
    /* barrel + edges: the minimum is still 0, and >= 0 everywhere */
    {
        double mn = INFINITY;
        RW_CHECK(rs_profile_analytic(&p, B, 4e-6, -2.4e-3, &par, &par, &err) == RS_OK);
        for (i = 0; i <= 20000; ++i) {
            const double h = rs_profile_hx_m(&p, -B / 2 + B * i / 20000);
            RW_CHECK(h >= 0.0);
            mn = fmin(mn, h);
        }
        rw_test_note("barrel+edge min over the face [m]", mn);
        /* sampling at B/20000 bounds the sampled minimum by h'' dx^2 / 8 ~ 4e-14 m */
        RW_CHECK(mn < 5e-14);
        RW_CHECK(p.shift_m > 0.0); /* the crown sits inside the relief zone */
    }
    /* errors */
    par.length_m = 3e-3;
    RW_CHECK(rs_profile_analytic(&p, B, 0.0, 0.0, &par, &par, &err) == RS_E_VALUE &&
             strstr(err.msg, "overlap") != NULL);
    par.length_m = 0.0;
    RW_CHECK(rs_profile_analytic(&p, B, 0.0, 0.0, &par, NULL, &err) == RS_E_VALUE &&
             strstr(err.msg, "top edge: length") != NULL);
    par.length_m = 1e-3;
    par.drop_m = -1e-6;
    RW_CHECK(rs_profile_analytic(&p, B, 0.0, 0.0, NULL, &par, &err) == RS_E_VALUE &&
             strstr(err.msg, "bottom edge: drop") != NULL);
    circ.radius_m = 0.0;
    RW_CHECK(rs_profile_analytic(&p, B, 0.0, 0.0, &circ, NULL, &err) == RS_E_VALUE &&
             strstr(err.msg, "radius") != NULL);
    circ.radius_m = 0.2e-3;
    circ.length_m = 0.3e-3;
    RW_CHECK(rs_profile_analytic(&p, B, 0.0, 0.0, &circ, NULL, &err) == RS_E_VALUE &&
             strstr(err.msg, "zone length") != NULL);
}

/* ---------------------------------------------------------------- measured table */

/* parse text; expect failure with message "t.csv:LINE: ..." containing frag */
static int expect_table_error(const char *text, double width, int line, const char *frag)
{
    rs_profile_t p;
    rs_err_t err;
    char head[32];
    int ok = 1;
    if (rs_profile_table_parse(&p, "t.csv", text, width, 0.0, &err) == RS_OK) {
        rw_test_puts("  parsed without error\n");
        rs_profile_free(&p);
        return 0;
    }
    if (line > 0) {
        snprintf(head, sizeof head, "t.csv:%d: ", line);
        ok = strncmp(err.msg, head, strlen(head)) == 0;
    }
    ok = ok && strstr(err.msg, frag) != NULL && strchr(err.msg, '\n') == NULL;
    ok = ok && p.x_m == NULL && p.n == 0; /* left empty */
    if (!ok) {
        rw_test_puts("  got: ");
        rw_test_puts(err.msg);
        rw_test_puts("\n");
    }
    return ok;
}

static void test_table_errors(void)
{
    RW_CHECK(expect_table_error("", 0.0, 0, "empty profile"));
    RW_CHECK(expect_table_error("# nothing\n\n", 0.0, 2, "empty profile"));
    RW_CHECK(expect_table_error("x,dh\n0,0\n", 0.0, 1, "expected header 'x_m,dh_m'"));
    RW_CHECK(expect_table_error("x_m,dh_m\n0,0\n1e-3\n", 0.0, 3, "expected 2 comma-separated"));
    RW_CHECK(expect_table_error("x_m,dh_m\n0,0\n1e-3,0,5\n", 0.0, 3, "expected 2 comma-separated"));
    RW_CHECK(expect_table_error("x_m,dh_m\n0,0\n1e-3x,0\n", 0.0, 3, "field 'x_m': expected a number"));
    RW_CHECK(expect_table_error("x_m,dh_m\n0,0\n1e-3,\n", 0.0, 3, "field 'dh_m': expected a number"));
    RW_CHECK(expect_table_error("x_m,dh_m\n0,0\n1e-3,nan\n", 0.0, 3, "field 'dh_m'"));
    RW_CHECK(expect_table_error("x_m,dh_m\n0,0\n1e-3,2e-3\n", 0.0, 3, "field 'dh_m'"));
    RW_CHECK(expect_table_error("x_m,dh_m\n0,0\n2,0\n", 0.0, 3, "field 'x_m'"));
    RW_CHECK(expect_table_error("x_m,dh_m\n0,0\n1e-3,0\n1e-3,1e-6\n", 0.0, 4, "strictly increasing"));
    RW_CHECK(expect_table_error("x_m,dh_m\n0,0\n-1e-3,0\n", 0.0, 3, "strictly increasing"));
    RW_CHECK(expect_table_error("x_m,dh_m\n0,0\n", 0.0, 2, "at least 2 points"));
    /* range does not cover the face: rejected, not extrapolated */
    RW_CHECK(expect_table_error("x_m,dh_m\n-1e-3,0\n1e-3,0\n", 2.1e-3, 0, "does not cover the face"));
    RW_CHECK(expect_table_error("x_m,dh_m\n-1.2e-3,0\n0.9e-3,0\n", 2e-3, 0, "no extrapolation"));
    {
        /* too long a line */
        char big[400];
        memset(big, '1', sizeof big);
        memcpy(big, "x_m,dh_m\n0,", 11);
        big[sizeof big - 1] = '\0';
        RW_CHECK(expect_table_error(big, 0.0, 2, "line longer"));
    }
    /* file errors */
    {
        rs_profile_t p;
        rs_err_t err;
        RW_CHECK(rs_profile_table_load(&p, "/nonexistent/prof.csv", 0.0, 0.0, &err) == RS_E_IO &&
                 strstr(err.msg, "cannot open") != NULL);
    }
}

static void test_table_interpolation(void)
{
    rs_profile_t p;
    rs_err_t err;
    int i;
    /* comments, blank lines, CR-LF, spaces; linear data reproduced exactly */
    RW_CHECK(rs_profile_table_parse(&p, "t.csv",
                                    "# measured\r\n\r\nx_m,dh_m\r\n-2e-3, 4e-6\r\n-1e-3,3e-6\r\n"
                                    "0.5e-3 , 1.5e-6\r\n2e-3,0\r\n",
                                    4e-3, 0.0, &err) == RS_OK);
    RW_CHECK(p.n == 4 && p.shift_m == 0.0);
    for (i = 0; i <= 100; ++i) {
        const double x = -2e-3 + 4e-3 * i / 100;
        RW_CHECK_NEAR(rs_profile_hx_m(&p, x), 2e-6 - 1e-3 * x, 1e-18, 1e-12);
    }
    rs_profile_free(&p);
    rs_profile_free(&p); /* idempotent */
    /* a parabola sampled at 41 points: PCHIP is close, C1, passes the nodes, >= 0 */
    {
        const double B = 4.4e-3, C = 16e-6;
        char *txt = malloc(41 * 64 + 32);
        size_t used = 0;
        double emax = 0.0, jmax = 0.0;
        used += (size_t)sprintf(txt + used, "x_m,dh_m\n");
        for (i = 0; i <= 40; ++i) {
            /* file coordinates from the top edge: 0..B */
            const double xf = B * i / 40, xc = xf - B / 2;
            used += (size_t)sprintf(txt + used, "%.17g,%.17g\n", xf, C * pow(2 * xc / B, 2));
        }
        RW_CHECK(rs_profile_table_parse(&p, "par.csv", txt, B, B / 2, &err) == RS_OK);
        for (i = 0; i <= 4000; ++i) {
            const double x = -B / 2 + B * i / 4000;
            const double h = rs_profile_hx_m(&p, x);
            RW_CHECK(h >= 0.0);
            emax = fmax(emax, fabs(h - C * pow(2 * x / B, 2)));
        }
        rw_test_note("PCHIP vs parabola, 41 points: max err / C", emax / C);
        RW_CHECK(emax < 2e-3 * C);
        for (i = 0; i <= 40; ++i) {
            const double x = -B / 2 + B * i / 40;
            RW_CHECK_NEAR(rs_profile_hx_m(&p, x), C * pow(2 * x / B, 2), 1e-20, 1e-12);
        }
        /* slope continuity at interior nodes */
        for (i = 1; i < 40; ++i) {
            const double x = -B / 2 + B * i / 40, d = 1e-9;
            const double sl = (rs_profile_hx_m(&p, x) - rs_profile_hx_m(&p, x - d)) / d;
            const double sr = (rs_profile_hx_m(&p, x + d) - rs_profile_hx_m(&p, x)) / d;
            jmax = fmax(jmax, fabs(sr - sl));
        }
        rw_test_note("PCHIP slope jump at nodes [-]", jmax);
        RW_CHECK(jmax < 1e-5 * 8 * C / B);
        rs_profile_free(&p);
        /* width 0: the face is the measured range, centred */
        RW_CHECK(rs_profile_table_parse(&p, "par.csv", txt, 0.0, 123.0, &err) == RS_OK);
        RW_CHECK_NEAR(p.width_m, B, 0.0, 1e-12);
        RW_CHECK_NEAR(rs_profile_hx_m(&p, B / 4), C / 4, 1e-20, 1e-9);
        rs_profile_free(&p);
        free(txt);
    }
    /* no overshoot between the points of steps and spikes; minimum shifted to 0 */
    {
        static const double xs[] = {-1e-3, -0.6e-3, -0.5e-3, 0.0, 0.1e-3, 0.7e-3, 1e-3};
        static const double hs[] = {5e-6, 5e-6, 1e-6, 1e-6, 3e-6, -2e-6, 4e-6};
        char txt[512];
        size_t used = 0;
        used += (size_t)sprintf(txt + used, "x_m,dh_m\n");
        for (i = 0; i < 7; ++i) {
            used += (size_t)sprintf(txt + used, "%.17g,%.17g\n", xs[i], hs[i]);
        }
        RW_CHECK(rs_profile_table_parse(&p, "s.csv", txt, 2e-3, 0.0, &err) == RS_OK);
        RW_CHECK_NEAR(p.shift_m, -2e-6, 0.0, 1e-12);
        for (i = 0; i < 6; ++i) {
            int k;
            const double lo = fmin(hs[i], hs[i + 1]) + 2e-6, hi = fmax(hs[i], hs[i + 1]) + 2e-6;
            for (k = 0; k <= 200; ++k) {
                const double x = xs[i] + (xs[i + 1] - xs[i]) * k / 200;
                const double h = rs_profile_hx_m(&p, x);
                RW_CHECK(h >= lo - 1e-18 && h <= hi + 1e-18);
            }
        }
        RW_CHECK(rs_profile_hx_m(&p, 0.7e-3) == 0.0);
        rs_profile_free(&p);
    }
    /* a file on disk */
    {
        char path[256];
        FILE *f;
        snprintf(path, sizeof path, "/tmp/rw_test_profile_%ld.csv", (long)rand());
        f = fopen(path, "w");
        RW_CHECK(f != NULL);
        if (f != NULL) {
            fputs("x_m,dh_m\n-1e-3,1e-6\n1e-3,1e-6\n", f);
            fclose(f);
            RW_CHECK(rs_profile_table_load(&p, path, 2e-3, 0.0, &err) == RS_OK);
            RW_CHECK(rs_profile_hx_m(&p, 0.3e-3) == 0.0 && p.shift_m == 1e-6);
            rs_profile_free(&p);
            remove(path);
        }
    }
}

/* ---------------------------------------------------------------- bore */

typedef struct {
    double D, g, th_gap_deg;
    int n;
    const rs_bore_order_t *o;
    double t, lt;
} bore_ref_t;

/* independent direct evaluation before the shift */
static double bore_ref(const bore_ref_t *r, double y)
{
    const double L = PI * r->D - r->g;
    const double th_deg = r->th_gap_deg + (r->g / 2 + y) / (r->D / 2) * 180.0 / PI;
    double h = 0.0, d = y < L - y ? y : L - y;
    int k;
    for (k = 0; k < r->n; ++k) {
        h += r->o[k].amp_m * cos(r->o[k].order * (th_deg - r->o[k].phase_deg) * PI / 180.0);
    }
    if (d < r->lt) {
        h += r->t * (1 - d / r->lt) * (1 - d / r->lt);
    }
    return h;
}

static void check_bore(const bore_ref_t *r, const char *note)
{
    rs_bore_t b;
    rs_err_t err;
    const double L = PI * r->D - r->g;
    const int N = 200000;
    double mn = INFINITY, emax = 0.0, amax = 0.0;
    int i, k;
    RW_CHECK(rs_bore_init(&b, r->D, r->g, r->th_gap_deg, r->n, r->o, r->t, r->lt, &err) == RS_OK);
    RW_CHECK_NEAR(b.length_m, L, 0.0, 1e-15);
    for (i = 0; i <= N; ++i) {
        mn = fmin(mn, bore_ref(r, L * i / N));
    }
    for (k = 0; k < r->n; ++k) {
        amax += r->o[k].amp_m;
    }
    amax += fabs(r->t);
    for (i = 0; i <= 997; ++i) {
        const double y = L * i / 997;
        emax = fmax(emax, fabs(rs_bore_hy_m(&b, y) - (bore_ref(r, y) - mn)));
        RW_CHECK(rs_bore_hy_m(&b, y) >= 0.0);
    }
    rw_test_note(note, emax / amax);
    RW_CHECK(emax <= 1e-9 * amax);
}

static void test_bore_orders(void)
{
    static const rs_bore_order_t o2[] = {{2, 10e-6, 30.0}};
    static const rs_bore_order_t o234[] = {{2, 8e-6, 10.0}, {3, 4e-6, -50.0}, {4, 3e-6, 200.0}};
    rs_bore_t b;
    rs_err_t err;
    bore_ref_t r = {0.28, 2.4e-3, 0.0, 0, NULL, 0.0, 0.0};
    /* round: 0 everywhere */
    RW_CHECK(rs_bore_init(&b, 0.28, 2.4e-3, 0.0, 0, NULL, 0.0, 0.0, &err) == RS_OK);
    RW_CHECK(rs_bore_hy_m(&b, 0.0) == 0.0 && rs_bore_hy_m(&b, 0.3) == 0.0 && b.shift_m == 0.0);
    /* one order 2: min -a, range [0, 2a]; maxima at phi and phi + 180 deg */
    RW_CHECK(rs_bore_init(&b, 0.28, 2.4e-3, 0.0, 1, o2, 0.0, 0.0, &err) == RS_OK);
    RW_CHECK_NEAR(b.shift_m, -10e-6, 0.0, 1e-9);
    {
        /* y of bore angle 30 deg: theta = (g/2 + y) / (D/2) */
        const double y30 = 30.0 * PI / 180.0 * 0.14 - 1.2e-3;
        const double y120 = 120.0 * PI / 180.0 * 0.14 - 1.2e-3;
        RW_CHECK_NEAR(rs_bore_hy_m(&b, y30), 20e-6, 0.0, 1e-9);
        RW_CHECK_NEAR(rs_bore_hy_m(&b, y120), 0.0, 1e-15, 0.0);
    }
    r.n = 1;
    r.o = o2;
    r.th_gap_deg = 75.0;
    check_bore(&r, "order 2 vs direct: max err / amplitude");
    r.n = 3;
    r.o = o234;
    r.th_gap_deg = -20.0;
    check_bore(&r, "orders 2+3+4 vs direct: max err / amplitudes");
    /* tip lift alone and with orders */
    r.n = 0;
    r.t = 5e-6;
    r.lt = 0.05;
    check_bore(&r, "tip lift vs direct: max err / lift");
    RW_CHECK(rs_bore_init(&b, 0.28, 2.4e-3, 0.0, 0, NULL, 5e-6, 0.05, &err) == RS_OK);
    RW_CHECK_NEAR(rs_bore_hy_m(&b, 0.0), 5e-6, 0.0, 1e-12);
    RW_CHECK_NEAR(rs_bore_hy_m(&b, b.length_m), 5e-6, 0.0, 1e-12);
    RW_CHECK_NEAR(rs_bore_hy_m(&b, 0.025), 1.25e-6, 0.0, 1e-12);
    RW_CHECK(rs_bore_hy_m(&b, 0.05) == 0.0 && rs_bore_hy_m(&b, 0.4) == 0.0);
    r.n = 3;
    r.o = o234;
    r.t = -3e-6; /* tips pressed harder */
    r.lt = 0.02;
    check_bore(&r, "orders + negative tip vs direct: max err / amplitudes");
    /* errors */
    {
        rs_bore_order_t bad = {0, 1e-6, 0.0};
        RW_CHECK(rs_bore_init(&b, 0.28, 2.4e-3, 0.0, 1, &bad, 0.0, 0.0, &err) == RS_E_VALUE &&
                 strstr(err.msg, "bore order 0") != NULL);
        bad.order = 2;
        bad.amp_m = -1e-6;
        RW_CHECK(rs_bore_init(&b, 0.28, 2.4e-3, 0.0, 1, &bad, 0.0, 0.0, &err) == RS_E_VALUE &&
                 strstr(err.msg, "amplitude") != NULL);
        bad.amp_m = 1e-6;
        bad.phase_deg = INFINITY;
        RW_CHECK(rs_bore_init(&b, 0.28, 2.4e-3, 0.0, 1, &bad, 0.0, 0.0, &err) == RS_E_VALUE &&
                 strstr(err.msg, "phase") != NULL);
    }
    RW_CHECK(rs_bore_init(&b, 0.0, 0.0, 0.0, 0, NULL, 0.0, 0.0, &err) == RS_E_VALUE);
    RW_CHECK(rs_bore_init(&b, 0.1, 0.4, 0.0, 0, NULL, 0.0, 0.0, &err) == RS_E_VALUE &&
             strstr(err.msg, "ring gap") != NULL);
    RW_CHECK(rs_bore_init(&b, 0.28, 2.4e-3, 0.0, 0, NULL, 1e-6, 0.0, &err) == RS_E_VALUE &&
             strstr(err.msg, "tip length") != NULL);
    RW_CHECK(rs_bore_init(&b, 0.28, 2.4e-3, 0.0, 0, NULL, 1e-6, 0.5, &err) == RS_E_VALUE);
    RW_CHECK(rs_bore_init(&b, 0.28, 2.4e-3, 0.0, 17, o2, 0.0, 0.0, &err) == RS_E_VALUE);
}

/* ---------------------------------------------------------------- callback and film */

static void test_geo_callback_in_film(void)
{
    static const rs_bore_order_t o2[] = {{2, 3e-6, 0.0}};
    rs_profile_t p;
    rs_bore_t b;
    rs_geo_t g;
    rs_err_t err;
    rs_film_t *f;
    const int nx = 40, ny = 64;
    int i, j;
    double emax = 0.0;
    RW_CHECK(rs_profile_analytic(&p, 4.4e-3, 16e-6, 0.0, NULL, NULL, &err) == RS_OK);
    RW_CHECK(rs_bore_init(&b, 0.28, 2.4e-3, 0.0, 1, o2, 0.0, 0.0, &err) == RS_OK);
    g.face = &p;
    g.bore = &b;
    RW_CHECK_NEAR(rs_geo_h_m(1.1e-3, 0.2, &g), rs_profile_hx_m(&p, 1.1e-3) + rs_bore_hy_m(&b, 0.2),
                  0.0, 1e-15);
    g.bore = NULL;
    RW_CHECK(rs_geo_h_m(1.1e-3, 0.2, &g) == rs_profile_hx_m(&p, 1.1e-3));
    g.bore = &b;
    /* the film evaluates the callback on its mesh: its rigid h is h0 + h_x + h_y */
    f = rs_film_create(nx, ny, p.width_m, b.length_m, 1.0);
    RW_CHECK(f != NULL);
    if (f == NULL) {
        return;
    }
    rs_film_set_geometry(f, rs_geo_h_m, &g);
    {
        rs_film_op_t op;
        rs_film_res_t res;
        memset(&op, 0, sizeof op);
        op.h0_m = 2e-6;
        op.u_mps = 1.0;
        op.isoviscous = 1;
        op.mu_pas = 0.01;
        op.rho_kgpm3 = 1.0;
        op.smooth = 1;
        op.fill_in = 1.0;
        RW_CHECK(rs_film_solve(f, &op, &res) == 0);
        for (j = 0; j < ny; ++j) {
            for (i = 0; i < nx; ++i) {
                const double x = rs_film_xc(f, i), y = rs_film_yc(f, j);
                const double want = 2e-6 + 16e-6 * pow(2 * x / 4.4e-3, 2) +
                                    3e-6 * cos(2 * ((1.2e-3 + y) / 0.14)) + 3e-6;
                emax = fmax(emax, fabs(rs_film_h(f)[j * nx + i] - want));
            }
        }
    }
    rw_test_note("film h vs h0 + h_x + h_y, max err [m]", emax);
    RW_CHECK(emax < 1e-15);
    rs_film_free(f);
}

/* ---------------------------------------------------------------- configuration */

static char *g_study;

static char *replace_line(const char *text, const char *section, const char *key_prefix,
                          const char *repl)
{
    const char *p = strstr(text, section);
    const char *e;
    char *res;
    size_t n;
    if (p == NULL) {
        return NULL;
    }
    while (strncmp(p, key_prefix, strlen(key_prefix)) != 0) {
        p = strchr(p, '\n');
        if (p == NULL) {
            return NULL;
        }
        ++p;
    }
    e = strchr(p, '\n');
    e = e != NULL ? e : p + strlen(p);
    n = strlen(text) + strlen(repl) + 1;
    res = malloc(n);
    snprintf(res, n, "%.*s%s%s", (int)(p - text), text, repl, e);
    return res;
}

static int cfg_error(char *text, const char *f1, const char *f2)
{
    rs_config_t cfg;
    rs_err_t err;
    int ok;
    if (text == NULL) {
        return 0;
    }
    ok = rs_config_parse("cfg", text, &cfg, &err) != RS_OK && strstr(err.msg, f1) != NULL &&
         strstr(err.msg, f2) != NULL && strncmp(err.msg, "cfg:", 4) == 0;
    if (!ok) {
        rw_test_puts("  got: ");
        rw_test_puts(err.msg);
        rw_test_puts("\n");
    }
    free(text);
    return ok;
}

static void test_from_config(void)
{
    rs_config_t cfg;
    rs_err_t err;
    rs_profile_t p;
    rs_bore_t b;
    RW_CHECK(rs_config_parse("study", g_study, &cfg, &err) == RS_OK);
    /* ring 1: the Table 1 barrel, 16 um over 4.4 mm, symmetric */
    RW_CHECK(rs_profile_from_ring(&p, &cfg.ring[0], &err) == RS_OK);
    RW_CHECK(p.kind == RS_PROFILE_ANALYTIC && p.width_m == 4.4e-3 && p.crown_m == 16e-6);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, 2.2e-3), 16e-6, 0.0, 1e-12);
    RW_CHECK(rs_profile_hx_m(&p, 0.0) == 0.0);
    /* ring 2: flat with the assumed 1 um relief over 1 mm at both edges */
    RW_CHECK(rs_profile_from_ring(&p, &cfg.ring[1], &err) == RS_OK);
    RW_CHECK(p.crown_m == 0.0 && p.edge_top.kind == RS_EDGE_PARABOLIC &&
             p.edge_bottom.kind == RS_EDGE_PARABOLIC);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, -2.5e-3), 1e-6, 0.0, 1e-12);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, 2.5e-3), 1e-6, 0.0, 1e-12);
    RW_CHECK(rs_profile_hx_m(&p, 1.5e-3) == 0.0);
    /* round bore by default; face length pi D - g */
    RW_CHECK(rs_bore_from_config(&b, &cfg, 0, &err) == RS_OK);
    RW_CHECK(b.n_orders == 0 && rs_bore_hy_m(&b, 0.1) == 0.0);
    RW_CHECK_NEAR(b.length_m, PI * 0.28 - 2.4e-3, 0.0, 1e-15);
    RW_CHECK(rs_bore_from_config(&b, &cfg, 5, &err) == RS_E_ARG);
    /* an order 3 from [liner] */
    {
        char *t = replace_line(g_study, "[liner]", "bore_order3_amp_m", "bore_order3_amp_m = 5e-6");
        RW_CHECK(t != NULL && rs_config_parse("cfg", t, &cfg, &err) == RS_OK);
        RW_CHECK(rs_bore_from_config(&b, &cfg, 1, &err) == RS_OK);
        RW_CHECK(b.n_orders == 1 && b.orders[0].order == 3 && b.orders[0].amp_m == 5e-6);
        RW_CHECK_NEAR(b.gap_angle_deg, 180.0, 0.0, 0.0);
        free(t);
    }
    /* the new keys' cross-field checks */
    RW_CHECK(cfg_error(replace_line(g_study, "[ring.2]", "crown_offset_m", "crown_offset_m = 1e-4"),
                       "[ring.2] key 'crown_offset_m'", "flat"));
    RW_CHECK(cfg_error(replace_line(g_study, "[ring.1]", "crown_offset_m", "crown_offset_m = 3e-3"),
                       "[ring.1] key 'crown_offset_m'", "axial_height_m/2"));
    RW_CHECK(cfg_error(replace_line(g_study, "[ring.3]", "edge_length_m", "edge_length_m = 0"),
                       "[ring.3] key 'edge_length_m'", "exactly when edge_drop_m"));
    RW_CHECK(cfg_error(replace_line(g_study, "[ring.3]", "edge_length_m", "edge_length_m = 3e-3"),
                       "[ring.3] key 'edge_length_m'", "two edges"));
    RW_CHECK(cfg_error(replace_line(g_study, "[ring.4]", "tip_lift_m", "tip_lift_m = 1e-6"),
                       "[ring.4] key 'tip_length_m'", "(0,"));
    RW_CHECK(cfg_error(replace_line(g_study, "[liner]", "bore_order2_amp_m", "bore_order2_amp_m = -1e-6"),
                       "[liner] key 'bore_order2_amp_m'", "expected a number in [0, 0.001]"));
    RW_CHECK(cfg_error(replace_line(g_study, "[ring.5]", "gap_angle_deg", "gap_angle_deg = 400"),
                       "[ring.5] key 'gap_angle_deg'", "[-360, 360]"));
}

/* text with every line of section sec starting with key replaced (first match after sec) */
static char *repl_in(char *text, const char *sec, const char *key, const char *line)
{
    char *t = replace_line(text, sec, key, line);
    free(text);
    return t;
}

static void test_measured_from_config(void)
{
    char dir[] = "/tmp/rw_test_profile_XXXXXX";
    char ini[600], csv[600];
    char *t;
    FILE *f;
    rs_config_t cfg;
    rs_err_t err;
    rs_profile_t p;
    int k;
    if (mkdtemp(dir) == NULL) {
        RW_CHECK(0);
        return;
    }
    snprintf(ini, sizeof ini, "%s/engine.ini", dir);
    snprintf(csv, sizeof csv, "%s/ring2.csv", dir);
    /* ring 2 measured: a 2 um parabolic barrel sampled on 21 points, x from the face centre */
    f = fopen(csv, "w");
    RW_CHECK(f != NULL);
    if (f == NULL) {
        return;
    }
    fputs("# ring 2, measured\nx_m,dh_m\n", f);
    for (k = 0; k <= 20; ++k) {
        const double x = -2.5e-3 + 5e-3 * k / 20;
        fprintf(f, "%.17g,%.17g\n", x, 2e-6 * pow(x / 2.5e-3, 2));
    }
    fclose(f);
    t = malloc(strlen(g_study) + 1);
    memcpy(t, g_study, strlen(g_study) + 1);
    t = repl_in(t, "[ring.2]", "face", "face = measured");
    t = repl_in(t, "[ring.2]", "edge_drop_m", "edge_drop_m = 0");
    t = repl_in(t, "[ring.2]", "edge_length_m", "edge_length_m = 0");
    t = repl_in(t, "[ring.2]", "profile_file", "profile_file = ring2.csv   # relative to the ini");
    RW_CHECK(t != NULL);
    if (t == NULL) {
        return;
    }
    f = fopen(ini, "w");
    if (f != NULL) {
        fputs(t, f);
        fclose(f);
    }
    /* the relative path resolves against the engine file's directory */
    RW_CHECK(rs_config_load(ini, &cfg, &err) == RS_OK);
    RW_CHECK(strcmp(cfg.ring[1].profile_file, csv) == 0 && cfg.ring[1].face == RS_FACE_MEASURED);
    RW_CHECK(cfg.ring[0].profile_file[0] == '\0');
    RW_CHECK(rs_profile_from_ring(&p, &cfg.ring[1], &err) == RS_OK);
    RW_CHECK(p.kind == RS_PROFILE_TABLE && p.n == 21 && p.width_m == 5e-3);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, 2.5e-3), 2e-6, 0.0, 1e-12);
    RW_CHECK_NEAR(rs_profile_hx_m(&p, 1.0e-3), 2e-6 * 0.16, 0.0, 5e-3);
    rs_profile_free(&p);
    /* cross-field errors */
    RW_CHECK(cfg_error(replace_line(t, "[ring.2]", "profile_file", "profile_file = none"),
                       "[ring.2] key 'profile_file'", "expected a file for face = measured"));
    RW_CHECK(cfg_error(replace_line(t, "[ring.3]", "profile_file", "profile_file = x.csv"),
                       "[ring.3] key 'profile_file'", "expected 'none' for face = flat"));
    RW_CHECK(cfg_error(replace_line(t, "[ring.2]", "edge_drop_m", "edge_drop_m = 1e-6"),
                       "[ring.2] key 'face'", "measured"));
    /* a missing measured file is reported by the profile loader */
    remove(csv);
    RW_CHECK(rs_config_load(ini, &cfg, &err) == RS_OK);
    RW_CHECK(rs_profile_from_ring(&p, &cfg.ring[1], &err) == RS_E_IO &&
             strstr(err.msg, "ring2.csv: cannot open") != NULL);
    remove(ini);
    remove(dir);
    free(t);
}

int main(void)
{
    char path[1024];
    rs_err_t err;
    snprintf(path, sizeof path, "%s/host_sim/engines/study_5ring.ini", srcdir());
    rw_test_begin(out, "profile");
    if (rs_read_text(path, 1u << 22, &g_study, &err) != RS_OK) {
        rw_test_fail("read the study engine file", err.msg);
        return rw_test_end();
    }
    RW_RUN(test_barrel_values);
    RW_RUN(test_flat_and_edges);
    RW_RUN(test_table_errors);
    RW_RUN(test_table_interpolation);
    RW_RUN(test_bore_orders);
    RW_RUN(test_geo_callback_in_film);
    RW_RUN(test_from_config);
    RW_RUN(test_measured_from_config);
    free(g_study);
    return rw_test_end();
}
