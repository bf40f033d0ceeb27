/*
 * Tests of host_sim/solver/film/rs_elastic: Love's rectangle against independent values,
 * influence coefficients, the FFT, DC-FFT against direct summation, a
 * uniform patch against the closed form, Hertz against Johnson, linearity,
 * reciprocity, plan reuse across threads, and argument errors.
 *
 * Independent references used here:
 *  - the polar form of the same integral: for a point inside or on the
 *    boundary of a convex region, iint dA / r = int_0^{2 pi} R(theta) dtheta,
 *    R the distance to the boundary along theta (dA = r dr dtheta, so the
 *    1/r singularity disappears).  Integrated by composite Gauss-Legendre
 *    (nodes computed here by Newton) between the corner directions, where
 *    R is smooth.  Outside the rectangle: tensor Gauss-Legendre on panels.
 *  - analytic values from that polar form: from the corner of an L1 x L2
 *    rectangle, int_0^{atan(L2/L1)} L1 sec + int^{pi/2} L2 csc
 *    = L1 asinh(L2/L1) + L2 asinh(L1/L2).  Hence, for |x| <= a, |y| <= b:
 *    centre D = 4 [a asinh(b/a) + b asinh(a/b)]  (square: 8 a ln(1 + sqrt 2));
 *    corner of the square D = 2 (2a) asinh(1) = 4 a ln(1 + sqrt 2);
 *    mid-point of an edge of the square D = 2 [2a asinh(1/2) + a asinh(2)].
 *  - Hertz (Johnson, Contact Mechanics, Eq. 3.41, summed over both bodies):
 *    p = p0 sqrt(1 - r^2/c^2) deflects the pair by
 *    v = pi p0 (2 c^2 - r^2) / (4 c E*) for r <= c, with E* of Eq. 6.
 */
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_elastic.h"
#include "rw_gt.h"
#include "rw_test.h"

#define PI 3.14159265358979323846

static void host_write(const char *s) { fputs(s, stdout); }

/* ------------------------------------------------------------ helpers */

static uint64_t g_rng = 0x9e3779b97f4a7c15ull;

static double urand(void) /* [0, 1) */
{
    g_rng ^= g_rng >> 12;
    g_rng ^= g_rng << 25;
    g_rng ^= g_rng >> 27;
    return (double)((g_rng * 0x2545f4914f6cdd1dull) >> 11) * (1.0 / 9007199254740992.0);
}

static double *dalloc(size_t n)
{
    double *p = calloc(n > 0 ? n : 1, sizeof *p);
    if (p == NULL) {
        fputs("out of memory\n", stderr);
        exit(2);
    }
    return p;
}

static double max_abs(const double *a, size_t n)
{
    double m = 0.0;
    size_t i;
    for (i = 0; i < n; ++i) {
        m = fmax(m, fabs(a[i]));
    }
    return m;
}

static double max_abs_diff(const double *a, const double *b, size_t n)
{
    double m = 0.0;
    size_t i;
    for (i = 0; i < n; ++i) {
        m = fmax(m, fabs(a[i] - b[i]));
    }
    return m;
}

/* Gauss-Legendre nodes/weights on [-1, 1] by Newton on P_n (independent of the library). */
#define GLN 24
static double gl_x[GLN];
static double gl_w[GLN];

static void gl_init(void)
{
    int i;
    for (i = 0; i < GLN; ++i) {
        double x = cos(PI * (i + 0.75) / (GLN + 0.5));
        double dp = 1.0;
        int it;
        for (it = 0; it < 100; ++it) {
            double p0 = 1.0;
            double p1 = x;
            double dx;
            int k;
            for (k = 2; k <= GLN; ++k) {
                const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = GLN * (x * p1 - p0) / (x * x - 1.0);
            dx = p1 / dp;
            x -= dx;
            if (fabs(dx) < 1e-16) {
                break;
            }
        }
        gl_x[i] = x;
        gl_w[i] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
}

/* distance from (x0, y0) (inside or on the rectangle) to its boundary along theta */
static double ray_len(double x0, double y0, double a, double b, double th)
{
    const double c = cos(th);
    const double s = sin(th);
    double tx = INFINITY;
    double ty = INFINITY;
    if (c > 1e-300) {
        tx = (a - x0) / c;
    } else if (c < -1e-300) {
        tx = (-a - x0) / c;
    }
    if (s > 1e-300) {
        ty = (b - y0) / s;
    } else if (s < -1e-300) {
        ty = (-b - y0) / s;
    }
    return fmax(0.0, fmin(tx, ty));
}

static int cmp_double(const void *pa, const void *pb)
{
    const double a = *(const double *)pa;
    const double b = *(const double *)pb;
    return (a > b) - (a < b);
}

static double gl_ray(double x0, double y0, double a, double b, double t0, double t1)
{
    const double h = t1 - t0;
    double s = 0.0;
    int i;
    for (i = 0; i < GLN; ++i) {
        s += 0.5 * h * gl_w[i] * ray_len(x0, y0, a, b, t0 + 0.5 * h * (1.0 + gl_x[i]));
    }
    return s;
}

/* adaptive bisection (explicit stack) of int_{t0}^{t1} R(theta) dtheta: R is smooth
 * between corner directions but sharply peaked next to a corner close to the point */
static double adapt_ray(double x0, double y0, double a, double b, double t0, double t1)
{
    double lo[200];
    double hi[200];
    double whole[200];
    int top = 0;
    double s = 0.0;
    lo[0] = t0;
    hi[0] = t1;
    whole[0] = gl_ray(x0, y0, a, b, t0, t1);
    while (top >= 0) {
        const double l = lo[top];
        const double h = hi[top];
        const double w = whole[top];
        const double m = 0.5 * (l + h);
        const double s1 = gl_ray(x0, y0, a, b, l, m);
        const double s2 = gl_ray(x0, y0, a, b, m, h);
        --top;
        if (fabs(s1 + s2 - w) <= 1e-15 * fmax(1.0, fabs(w)) || h - l < 1e-12 || top > 190) {
            s += s1 + s2;
        } else {
            ++top;
            lo[top] = l;
            hi[top] = m;
            whole[top] = s1;
            ++top;
            lo[top] = m;
            hi[top] = h;
            whole[top] = s2;
        }
    }
    return s;
}

/* iint dA / r by the polar form (point inside or on the boundary) */
static double polar_d(double x0, double y0, double a, double b)
{
    double br[6];
    double s = 0.0;
    int n = 0;
    int k;
    const double cx[4] = {a, -a, -a, a};
    const double cy[4] = {b, b, -b, -b};
    for (k = 0; k < 4; ++k) {
        const double dx = cx[k] - x0;
        const double dy = cy[k] - y0;
        if (dx * dx + dy * dy > 0.0) {
            double t = atan2(dy, dx);
            if (t < 0.0) {
                t += 2.0 * PI;
            }
            br[n++] = t;
        }
    }
    br[n++] = 0.0;
    br[n++] = 2.0 * PI;
    qsort(br, (size_t)n, sizeof br[0], cmp_double);
    for (k = 0; k + 1 < n; ++k) {
        s += adapt_ray(x0, y0, a, b, br[k], br[k + 1]);
    }
    return s;
}

/* iint dA / r by tensor Gauss-Legendre on np x np panels (point outside the rectangle) */
static double tensor_d(double x0, double y0, double a, double b, int np)
{
    double s = 0.0;
    int pi;
    int pj;
    int i;
    int j;
    const double hx = 2.0 * a / np;
    const double hy = 2.0 * b / np;
    for (pi = 0; pi < np; ++pi) {
        for (i = 0; i < GLN; ++i) {
            const double x = -a + (pi + 0.5) * hx + 0.5 * hx * gl_x[i];
            for (pj = 0; pj < np; ++pj) {
                for (j = 0; j < GLN; ++j) {
                    const double y = -b + (pj + 0.5) * hy + 0.5 * hy * gl_x[j];
                    s += 0.25 * hx * hy * gl_w[i] * gl_w[j] /
                         sqrt((x - x0) * (x - x0) + (y - y0) * (y - y0));
                }
            }
        }
    }
    return s;
}

/* ------------------------------------------------------------ Love */

static void test_love_known_values(void)
{
    const double ln1s2 = log(1.0 + sqrt(2.0));
    const double a = 1.7e-3;
    const double b = 0.6e-3;
    double e;
    /* Love (1929), Johnson (Contact Mechanics, Eq. 3.25): D(0, 0; a = b = 1) = 8 ln(1 + sqrt 2) */
    RW_CHECK_NEAR(rs_elastic_love_d_m(0.0, 0.0, 1.0, 1.0), 7.050989, 1e-6, 0.0);
    RW_CHECK_NEAR(rs_elastic_love_d_m(0.0, 0.0, 1.0, 1.0), 8.0 * ln1s2, 0.0, 1e-14);
    /* square, half-width a: centre, corner, edge mid-point */
    e = rs_elastic_love_d_m(0.0, 0.0, a, a) / (8.0 * a * ln1s2) - 1.0;
    rw_test_note("square_centre_rel_err", e);
    RW_CHECK(fabs(e) < 1e-12);
    e = rs_elastic_love_d_m(a, a, a, a) / (4.0 * a * ln1s2) - 1.0;
    rw_test_note("square_corner_rel_err", e);
    RW_CHECK(fabs(e) < 1e-12);
    e = rs_elastic_love_d_m(a, 0.0, a, a) / (2.0 * (2.0 * a * asinh(0.5) + a * asinh(2.0))) - 1.0;
    rw_test_note("square_edge_mid_rel_err", e);
    RW_CHECK(fabs(e) < 1e-12);
    RW_CHECK_NEAR(rs_elastic_love_d_m(0.0, a, a, a), rs_elastic_love_d_m(a, 0.0, a, a), 0.0, 1e-14);
    /* rectangle: centre and corner */
    RW_CHECK_NEAR(rs_elastic_love_d_m(0.0, 0.0, a, b), 4.0 * (a * asinh(b / a) + b * asinh(a / b)),
                  0.0, 1e-13);
    RW_CHECK_NEAR(rs_elastic_love_d_m(-a, b, a, b),
                  2.0 * a * asinh(b / a) + 2.0 * b * asinh(a / b), 0.0, 1e-13);
    /* w = p / (pi E*) D */
    RW_CHECK_NEAR(rs_elastic_love_w_m(2e7, 1e11, 0.0, 0.0, a, a), 2e7 / (PI * 1e11) * 8.0 * a * ln1s2,
                  0.0, 1e-13);
}

static void test_love_vs_quadrature(void)
{
    /* points inside / on the boundary: polar quadrature; outside: tensor quadrature */
    static const double pts[][2] = {{0.0, 0.0},  {1.0, 1.0},   {1.0, 0.0},  {0.0, 1.0},
                                    {-1.0, 0.3}, {0.37, -0.81}, {0.999, 0.999}, {-0.5, -1.0}};
    static const double outs[][2] = {{1.5, 0.0}, {2.0, 2.0}, {-3.0, 0.4}, {0.2, -1.8}, {12.0, 7.0}};
    const double a = 1.0;
    const double b = 0.45;
    double worst = 0.0;
    size_t k;
    for (k = 0; k < sizeof pts / sizeof pts[0]; ++k) {
        const double x = pts[k][0] * a;
        const double y = pts[k][1] * b;
        const double want = polar_d(x, y, a, b);
        const double got = rs_elastic_love_d_m(x, y, a, b);
        worst = fmax(worst, fabs(got / want - 1.0));
        RW_CHECK_NEAR(got, want, 0.0, 1e-10);
    }
    for (k = 0; k < sizeof outs / sizeof outs[0]; ++k) {
        const double x = outs[k][0] * a;
        const double y = outs[k][1] * b;
        const double want = tensor_d(x, y, a, b, 16);
        const double got = rs_elastic_love_d_m(x, y, a, b);
        worst = fmax(worst, fabs(got / want - 1.0));
        RW_CHECK_NEAR(got, want, 0.0, 1e-9);
    }
    rw_test_note("love_vs_quadrature_max_rel_err", worst);
}

static void test_love_properties(void)
{
    const double a = 2e-3;
    const double b = 5e-4;
    /* even in x and y, homogeneous of degree 1 */
    RW_CHECK_NEAR(rs_elastic_love_d_m(-3e-3, 1e-3, a, b), rs_elastic_love_d_m(3e-3, -1e-3, a, b),
                  0.0, 1e-14);
    RW_CHECK_NEAR(rs_elastic_love_d_m(3e-6, 1e-6, a * 1e-3, b * 1e-3),
                  1e-3 * rs_elastic_love_d_m(3e-3, 1e-3, a, b), 0.0, 1e-13);
    /* far away: total area over distance */
    RW_CHECK_NEAR(rs_elastic_love_d_m(0.0, 10.0, a, b), 4.0 * a * b / 10.0, 0.0, 1e-6);
    /* degenerate and invalid rectangles */
    RW_CHECK(rs_elastic_love_d_m(1.0, 1.0, 0.0, b) == 0.0);
    RW_CHECK(isnan(rs_elastic_love_d_m(1.0, 1.0, -a, b)));
    RW_CHECK(isnan(rs_elastic_love_d_m(NAN, 1.0, a, b)));
    /* huge ratio of coordinates (v/|u| overflow) stays finite */
    RW_CHECK(isfinite(rs_elastic_love_d_m(1e-310, 1e10, 1e-310, 1.0)));
}

/* ------------------------------------------------------------ coefficients */

static void test_coef_near_far_switch(void)
{
    /* the coefficients switch from the closed form to 8x8 Gauss-Legendre at
     * r = 16 max(a, b): both must agree there, for square and flat cells */
    static const double cells[][2] = {{1e-4, 1e-4}, {2e-5, 4e-4}, {5e-4, 1e-5}};
    const double es = 1.2e11;
    double worst = 0.0;
    size_t c;
    for (c = 0; c < sizeof cells / sizeof cells[0]; ++c) {
        const double dx = cells[c][0];
        const double dy = cells[c][1];
        const double h = 0.5 * fmax(dx, dy);
        long k;
        for (k = 0; k < 24; ++k) {
            /* offsets on a circle just outside the switch radius */
            const double th = 0.5 * PI * (double)k / 23.0;
            const long di = lround(ceil(16.5 * h * cos(th) / dx));
            const long dj = lround(ceil(16.5 * h * sin(th) / dy));
            const double got = rs_elastic_coef_m_per_pa(dx, dy, es, di, dj);
            const double want =
                rs_elastic_love_d_m((double)di * dx, (double)dj * dy, 0.5 * dx, 0.5 * dy) / (PI * es);
            worst = fmax(worst, fabs(got / want - 1.0));
        }
    }
    rw_test_note("near_far_switch_max_rel_diff", worst);
    RW_CHECK(worst < 1e-11);
}

static void test_coef_far_multipole(void)
{
    /* far field against the multipole expansion to second order:
     * D = A/r + [3 (x^2 Ixx + y^2 Iyy) - r^2 (Ixx + Iyy)] / (2 r^5) + O(A a^4 / r^5) */
    const double dx = 1e-4;
    const double dy = 3e-4;
    const double a = 0.5 * dx;
    const double b = 0.5 * dy;
    const double area = 4.0 * a * b;
    const double ixx = area * a * a / 3.0;
    const double iyy = area * b * b / 3.0;
    double worst = 0.0;
    double worst_love = 0.0;
    long k;
    for (k = 0; k < 6; ++k) {
        const long di = 700 + 37 * k;
        const long dj = 300 - 41 * k;
        const double x = (double)di * dx;
        const double y = (double)dj * dy;
        const double r = sqrt(x * x + y * y);
        const double want =
            area / r + (3.0 * (x * x * ixx + y * y * iyy) - r * r * (ixx + iyy)) / (2.0 * pow(r, 5.0));
        const double got = rs_elastic_coef_m_per_pa(dx, dy, 1.0, di, dj) * PI;
        worst = fmax(worst, fabs(got / want - 1.0));
        worst_love = fmax(worst_love, fabs(rs_elastic_love_d_m(x, y, a, b) / want - 1.0));
    }
    rw_test_note("far_vs_multipole_max_rel_err", worst);
    rw_test_note("closed_form_far_cancellation_rel_err", worst_love);
    RW_CHECK(worst < 1e-12);
}

static void test_plan_layout(void)
{
    rs_elastic_plan_t pl;
    const size_t nx = 13;
    const size_t ny = 5;
    size_t i;
    size_t j;
    double worst = 0.0;
    RW_CHECK(rs_elastic_plan_init(&pl, nx, ny, 2e-4, 7e-4, 1.1e11) == RS_OK);
    RW_CHECK(pl.mx == 32 && pl.my == 16 && pl.myh == 9);
    for (i = 0; i < nx; ++i) {
        for (j = 0; j < ny; ++j) {
            const double want = rs_elastic_coef_m_per_pa(2e-4, 7e-4, 1.1e11, (long)i, (long)j);
            worst = fmax(worst, fabs(pl.coef_m_per_pa[i * ny + j] - want));
        }
    }
    RW_CHECK(worst == 0.0);
    /* coefficient of the cell itself = centre of a uniform dx x dy rectangle */
    RW_CHECK_NEAR(pl.coef_m_per_pa[0],
                  4.0 * (1e-4 * asinh(3.5e-4 / 1e-4) + 3.5e-4 * asinh(1e-4 / 3.5e-4)) / (PI * 1.1e11),
                  0.0, 1e-13);
    RW_CHECK(rs_elastic_coef_m_per_pa(2e-4, 7e-4, 1.1e11, -3, 2) ==
             rs_elastic_coef_m_per_pa(2e-4, 7e-4, 1.1e11, 3, -2));
    rs_elastic_plan_free(&pl);
    RW_CHECK(rs_elastic_pow2_ceil(1) == 1 && rs_elastic_pow2_ceil(25) == 32 &&
             rs_elastic_pow2_ceil(64) == 64 && rs_elastic_pow2_ceil((1u << 20) + 1) == 0);
}

/* ------------------------------------------------------------ FFT */

static void test_fft_vs_dft(void)
{
    static const size_t ns[] = {1, 2, 4, 8, 16, 64, 256};
    double worst = 0.0;
    size_t t;
    for (t = 0; t < sizeof ns / sizeof ns[0]; ++t) {
        const size_t n = ns[t];
        rs_elastic_fft_t f;
        double *z = dalloc(2 * n);
        double *ref = dalloc(2 * n);
        double *orig = dalloc(2 * n);
        int inv;
        size_t j;
        size_t k;
        RW_CHECK(rs_elastic_fft_init(&f, n) == RS_OK);
        for (inv = 0; inv <= 1; ++inv) {
            const double sg = inv ? 1.0 : -1.0;
            for (j = 0; j < 2 * n; ++j) {
                orig[j] = z[j] = urand() - 0.5;
            }
            for (k = 0; k < n; ++k) {
                long double sr = 0.0L;
                long double si = 0.0L;
                for (j = 0; j < n; ++j) {
                    const double ang = sg * 2.0 * PI * (double)((j * k) % n) / (double)n;
                    sr += (long double)orig[2 * j] * cos(ang) - (long double)orig[2 * j + 1] * sin(ang);
                    si += (long double)orig[2 * j] * sin(ang) + (long double)orig[2 * j + 1] * cos(ang);
                }
                ref[2 * k] = (double)sr;
                ref[2 * k + 1] = (double)si;
            }
            rs_elastic_fft_exec(&f, z, inv);
            worst = fmax(worst, max_abs_diff(z, ref, 2 * n) / max_abs(ref, 2 * n));
        }
        rs_elastic_fft_free(&f);
        free(z);
        free(ref);
        free(orig);
    }
    rw_test_note("fft_vs_dft_max_rel_err", worst);
    RW_CHECK(worst < 1e-13);
}

static void test_fft_roundtrip(void)
{
    size_t n;
    double worst = 0.0;
    double worst2 = 0.0;
    double parseval = 0.0;
    for (n = 1; n <= ((size_t)1 << 16); n <<= 1) {
        rs_elastic_fft_t f;
        double *z = dalloc(2 * n);
        double *orig = dalloc(2 * n);
        double e_t = 0.0;
        double e_f = 0.0;
        size_t j;
        RW_CHECK(rs_elastic_fft_init(&f, n) == RS_OK);
        for (j = 0; j < 2 * n; ++j) {
            orig[j] = z[j] = urand() - 0.5;
            e_t += z[j] * z[j];
        }
        rs_elastic_fft_exec(&f, z, 0);
        for (j = 0; j < 2 * n; ++j) {
            e_f += z[j] * z[j];
        }
        parseval = fmax(parseval, fabs(e_f / ((double)n * e_t) - 1.0));
        rs_elastic_fft_exec(&f, z, 1);
        for (j = 0; j < 2 * n; ++j) {
            z[j] /= (double)n;
        }
        worst = fmax(worst, max_abs_diff(z, orig, 2 * n));
        rs_elastic_fft_free(&f);
        free(z);
        free(orig);
    }
    /* 2D: non-square, and degenerate 1 x n, n x 1 */
    {
        static const size_t dims[][2] = {{16, 64}, {1, 8}, {8, 1}, {32, 2}};
        size_t t;
        for (t = 0; t < sizeof dims / sizeof dims[0]; ++t) {
            const size_t n1 = dims[t][0];
            const size_t n2 = dims[t][1];
            rs_elastic_fft_t f1;
            rs_elastic_fft_t f2;
            double *z = dalloc(2 * n1 * n2);
            double *orig = dalloc(2 * n1 * n2);
            double *scr = dalloc(2 * n1);
            size_t j;
            RW_CHECK(rs_elastic_fft_init(&f1, n1) == RS_OK);
            RW_CHECK(rs_elastic_fft_init(&f2, n2) == RS_OK);
            for (j = 0; j < 2 * n1 * n2; ++j) {
                orig[j] = z[j] = urand() - 0.5;
            }
            rs_elastic_fft2d_exec(&f1, &f2, z, scr, 0);
            /* DC term = sum */
            {
                double sr = 0.0;
                for (j = 0; j < n1 * n2; ++j) {
                    sr += orig[2 * j];
                }
                RW_CHECK_NEAR(z[0], sr, 1e-12, 0.0);
            }
            rs_elastic_fft2d_exec(&f1, &f2, z, scr, 1);
            for (j = 0; j < 2 * n1 * n2; ++j) {
                z[j] /= (double)(n1 * n2);
            }
            worst2 = fmax(worst2, max_abs_diff(z, orig, 2 * n1 * n2));
            rs_elastic_fft_free(&f1);
            rs_elastic_fft_free(&f2);
            free(z);
            free(orig);
            free(scr);
        }
    }
    rw_test_note("fft1d_roundtrip_max_abs_err", worst);
    rw_test_note("fft2d_roundtrip_max_abs_err", worst2);
    rw_test_note("parseval_max_rel_err", parseval);
    RW_CHECK(worst < 1e-14);
    RW_CHECK(worst2 < 1e-14);
    RW_CHECK(parseval < 1e-13);
    {
        rs_elastic_fft_t f;
        RW_CHECK(rs_elastic_fft_init(&f, 12) == RS_E_ARG);
        RW_CHECK(rs_elastic_fft_init(&f, 0) == RS_E_ARG);
        RW_CHECK(rs_elastic_fft_init(&f, (size_t)RS_ELASTIC_MAX_FFT * 2) == RS_E_ARG);
        rs_elastic_fft_free(&f);
        rs_elastic_fft_free(NULL);
    }
}

/* ------------------------------------------------------------ DC-FFT */

static void test_dcfft_equals_direct(void)
{
    static const size_t dims[][2] = {{1, 1},  {1, 9},   {7, 1},   {2, 3},  {13, 5},
                                     {17, 31}, {24, 40}, {33, 65}, {50, 12}, {9, 100}};
    double worst = 0.0;
    size_t t;
    for (t = 0; t < sizeof dims / sizeof dims[0]; ++t) {
        const size_t nx = dims[t][0];
        const size_t ny = dims[t][1];
        const size_t n = nx * ny;
        const double dx = 4.4e-3 / (double)nx;
        const double dy = 3e-3 / (double)ny * (1.0 + (double)t);
        rs_elastic_plan_t pl;
        double *p = dalloc(n);
        double *vf = dalloc(n);
        double *vd = dalloc(n);
        int sign;
        size_t i;
        RW_CHECK(rs_elastic_plan_init(&pl, nx, ny, dx, dy, 1.06e11) == RS_OK);
        for (sign = 0; sign <= 1; ++sign) {
            double rel;
            for (i = 0; i < n; ++i) {
                p[i] = sign ? 2e7 * (urand() - 0.5) : 3e7 * urand();
            }
            RW_CHECK(rs_elastic_deform(&pl, NULL, p, vf) == RS_OK);
            RW_CHECK(rs_elastic_deform_direct(&pl, p, vd) == RS_OK);
            rel = max_abs_diff(vf, vd, n) / max_abs(vd, n);
            worst = fmax(worst, rel);
            RW_CHECK(rel < 1e-10);
        }
        rs_elastic_plan_free(&pl);
        free(p);
        free(vf);
        free(vd);
    }
    rw_test_note("dcfft_vs_direct_max_rel_err", worst);
}

static void test_uniform_patch_equals_closed_form(void)
{
    /* uniform p on a 20 x 30-cell patch inside a 40 x 61 grid: by superposition the
     * grid deflection at every cell centre (inside, edge, corner, outside) is Love's
     * closed form for the whole patch rectangle */
    const size_t nx = 40;
    const size_t ny = 61;
    const size_t i0 = 10;
    const size_t i1 = 30; /* cells i0..i1-1 */
    const size_t j0 = 15;
    const size_t j1 = 45;
    const double dx = 1e-4;
    const double dy = 2.5e-4;
    const double p0 = 5e7;
    const double es = 1.06e11;
    const double xc = 0.5 * (double)(i0 + i1 - 1) * dx; /* patch centre */
    const double yc = 0.5 * (double)(j0 + j1 - 1) * dy;
    const double a = 0.5 * (double)(i1 - i0) * dx;
    const double b = 0.5 * (double)(j1 - j0) * dy;
    rs_elastic_plan_t pl;
    double *p = dalloc(nx * ny);
    double *v = dalloc(nx * ny);
    double worst = 0.0;
    double vmax;
    size_t i;
    size_t j;
    RW_CHECK(rs_elastic_plan_init(&pl, nx, ny, dx, dy, es) == RS_OK);
    for (i = i0; i < i1; ++i) {
        for (j = j0; j < j1; ++j) {
            p[i * ny + j] = p0;
        }
    }
    RW_CHECK(rs_elastic_deform(&pl, NULL, p, v) == RS_OK);
    vmax = max_abs(v, nx * ny);
    for (i = 0; i < nx; ++i) {
        for (j = 0; j < ny; ++j) {
            const double want =
                rs_elastic_love_w_m(p0, es, (double)i * dx - xc, (double)j * dy - yc, a, b);
            worst = fmax(worst, fabs(v[i * ny + j] - want) / vmax);
        }
    }
    rw_test_note("uniform_patch_max_err_over_vmax", worst);
    RW_CHECK(worst < 1e-12);
    /* centre value against the independent analytic centre formula (even patch:
     * the centre lies on a cell corner, average the four cells around it) */
    {
        const double want = p0 / (PI * es) * 4.0 * (a * asinh(b / a) + b * asinh(a / b));
        const size_t ic = (i0 + i1) / 2;
        const size_t jc = (j0 + j1) / 2;
        const double vc = v[ic * ny + jc];
        RW_CHECK(vc < want);
        RW_CHECK(fabs(vc / want - 1.0) < 0.01);
    }
    rs_elastic_plan_free(&pl);
    free(p);
    free(v);
}

static void test_patch_converges_at_corner_and_edge(void)
{
    /* a square patch of side 2A covered by n x n cells.  At cell centres the grid is
     * exact (test above); the true corner and edge mid-point lie on cell faces, so
     * the nearest cell centres (h/2 inside) approach the closed-form values
     * 4 A ln(1+sqrt2) and 2 [2A asinh(1/2) + A asinh 2] at first order in h (times
     * a log: dD/dx ~ ln(A/h) there, error ~ h ln(C/h)), which is what this checks
     * for n = 8..256 */
    const double big_a = 1e-3;
    const double es = 1e11;
    const double p0 = 1e7;
    const double ln1s2 = log(1.0 + sqrt(2.0));
    double prev_c = 0.0;
    double prev_e = 0.0;
    size_t n;
    for (n = 8; n <= 256; n *= 2) {
        const double d = 2.0 * big_a / (double)n;
        rs_elastic_plan_t pl;
        double *p = dalloc(n * n);
        double *v = dalloc(n * n);
        double ec;
        double ee;
        size_t i;
        RW_CHECK(rs_elastic_plan_init(&pl, n, n, d, d, es) == RS_OK);
        for (i = 0; i < n * n; ++i) {
            p[i] = p0;
        }
        RW_CHECK(rs_elastic_deform(&pl, NULL, p, v) == RS_OK);
        ec = v[0] / (p0 / (PI * es) * 4.0 * big_a * ln1s2) - 1.0;
        /* edge mid-point: between cells (0, n/2 - 1) and (0, n/2) */
        ee = 0.5 * (v[n / 2 - 1] + v[n / 2]) /
                 (p0 / (PI * es) * 2.0 * (2.0 * big_a * asinh(0.5) + big_a * asinh(2.0))) -
             1.0;
        RW_CHECK(ec > 0.0 && ee > 0.0); /* the centres lie inside: larger deflection */
        if (n > 8) {
            /* e(h) / e(h/2) = 2 ln(C/h) / ln(2C/h): below 2, tending to 2 */
            RW_CHECK(prev_c / ec > 1.5 && prev_c / ec < 2.0);
            RW_CHECK(prev_e / ee > 1.5 && prev_e / ee < 2.0);
        }
        prev_c = ec;
        prev_e = ee;
        rs_elastic_plan_free(&pl);
        free(p);
        free(v);
    }
    rw_test_note("corner_rel_err_256x256", prev_c);
    rw_test_note("edge_rel_err_256x256", prev_e);
    RW_CHECK(prev_c < 0.02 && prev_e < 0.012);
}

static double hertz_err(size_t n, double *w_err)
{
    /* Hertz pressure of contact radius c on a (2.4 c)^2 grid of n x n cells, study
     * materials (ring 1 and liner, Table 1): E* from Eq. 6 */
    const double es = rw_e_star_pa_f64(206e9, 0.3, 175e9, 0.27);
    const double c = 1e-3;
    const double p0 = 1e8;
    const double d = 2.4 * c / (double)n;
    const double x0 = -1.2 * c + 0.5 * d;
    rs_elastic_plan_t pl;
    double *p = dalloc(n * n);
    double *v = dalloc(n * n);
    double worst = 0.0;
    double load = 0.0;
    size_t i;
    size_t j;
    RW_CHECK(rs_elastic_plan_init(&pl, n, n, d, d, es) == RS_OK);
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            const double x = x0 + (double)i * d;
            const double y = x0 + (double)j * d;
            const double q = 1.0 - (x * x + y * y) / (c * c);
            p[i * n + j] = q > 0.0 ? p0 * sqrt(q) : 0.0;
            load += p[i * n + j] * d * d;
        }
    }
    RW_CHECK(rs_elastic_deform(&pl, NULL, p, v) == RS_OK);
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            const double x = x0 + (double)i * d;
            const double y = x0 + (double)j * d;
            const double r2 = x * x + y * y;
            if (r2 <= 0.64 * c * c) {
                const double want = PI * p0 * (2.0 * c * c - r2) / (4.0 * c * es);
                worst = fmax(worst, fabs(v[i * n + j] / want - 1.0));
            }
        }
    }
    *w_err = fabs(load / (2.0 * PI * p0 * c * c / 3.0) - 1.0);
    rs_elastic_plan_free(&pl);
    free(p);
    free(v);
    return worst;
}

static void test_hertz_convention(void)
{
    /* checks the 1/(pi E*) normalisation with E* of Eq. 6 against Johnson's Hertz
     * solution; E' = 2 E* would be off by a factor 2 */
    double wl;
    const double e48 = hertz_err(48, &wl);
    const double e96 = hertz_err(96, &wl);
    const double e192 = hertz_err(192, &wl);
    rw_test_note("hertz_rel_err_48", e48);
    rw_test_note("hertz_rel_err_96", e96);
    rw_test_note("hertz_rel_err_192", e192);
    rw_test_note("hertz_load_rel_err_192", wl);
    RW_CHECK(e96 < e48 && e192 < e96);
    RW_CHECK(e192 < 2e-3);
}

static void test_linearity_and_reciprocity(void)
{
    const size_t nx = 23;
    const size_t ny = 37;
    const size_t n = nx * ny;
    rs_elastic_plan_t pl;
    rs_elastic_work_t w;
    double *p1 = dalloc(n);
    double *p2 = dalloc(n);
    double *p3 = dalloc(n);
    double *v1 = dalloc(n);
    double *v2 = dalloc(n);
    double *v3 = dalloc(n);
    double *m1 = dalloc(n);
    double *vm = dalloc(n);
    const double al = 2.5;
    const double be = -0.75;
    double s12 = 0.0;
    double s21 = 0.0;
    double lin = 0.0;
    double mir = 0.0;
    size_t i;
    size_t j;
    RW_CHECK(rs_elastic_plan_init(&pl, nx, ny, 1.9e-4, 3.1e-4, 1.06e11) == RS_OK);
    RW_CHECK(rs_elastic_work_init(&w, &pl) == RS_OK);
    for (i = 0; i < n; ++i) {
        p1[i] = 1e7 * urand();
        p2[i] = 1e7 * (urand() - 0.3);
        p3[i] = al * p1[i] + be * p2[i];
    }
    RW_CHECK(rs_elastic_deform(&pl, &w, p1, v1) == RS_OK);
    RW_CHECK(rs_elastic_deform(&pl, &w, p2, v2) == RS_OK);
    RW_CHECK(rs_elastic_deform(&pl, &w, p3, v3) == RS_OK);
    for (i = 0; i < n; ++i) {
        lin = fmax(lin, fabs(v3[i] - (al * v1[i] + be * v2[i])));
        s12 += p1[i] * v2[i];
        s21 += p2[i] * v1[i];
    }
    lin /= max_abs(v3, n);
    rw_test_note("linearity_max_rel_err", lin);
    RW_CHECK(lin < 1e-13);
    /* Maxwell-Betti: the work of load 1 through the deflection of load 2 */
    rw_test_note("reciprocity_rel_err", s12 / s21 - 1.0);
    RW_CHECK_NEAR(s12, s21, 0.0, 1e-12);
    /* mirror in x and y: the deflection mirrors */
    for (i = 0; i < nx; ++i) {
        for (j = 0; j < ny; ++j) {
            m1[i * ny + j] = p1[(nx - 1 - i) * ny + (ny - 1 - j)];
        }
    }
    RW_CHECK(rs_elastic_deform(&pl, &w, m1, vm) == RS_OK);
    for (i = 0; i < nx; ++i) {
        for (j = 0; j < ny; ++j) {
            mir = fmax(mir, fabs(vm[i * ny + j] - v1[(nx - 1 - i) * ny + (ny - 1 - j)]));
        }
    }
    RW_CHECK(mir / max_abs(v1, n) < 1e-13);
    /* zero in, zero out; positive pressure opens the gap everywhere */
    memset(p3, 0, n * sizeof *p3);
    RW_CHECK(rs_elastic_deform(&pl, &w, p3, v3) == RS_OK);
    RW_CHECK(max_abs(v3, n) == 0.0);
    for (i = 0; i < n; ++i) {
        RW_CHECK(v1[i] > 0.0);
    }
    rs_elastic_work_free(&w);
    rs_elastic_plan_free(&pl);
    free(p1);
    free(p2);
    free(p3);
    free(v1);
    free(v2);
    free(v3);
    free(m1);
    free(vm);
}

/* ------------------------------------------------------------ reuse and threads */

static double plan_checksum(const rs_elastic_plan_t *pl)
{
    double s = 0.0;
    size_t i;
    for (i = 0; i < pl->nx * pl->ny; ++i) {
        s += pl->coef_m_per_pa[i] * (double)(i + 1);
    }
    for (i = 0; i < pl->mx * pl->myh; ++i) {
        s += pl->kspec[i] * (double)(i + 7);
    }
    for (i = 0; i < 2 * pl->mx; ++i) {
        s += pl->fx.tw[i] * (double)(i + 3);
    }
    for (i = 0; i < 2 * pl->my; ++i) {
        s += pl->fy.tw[i] * (double)(i + 5);
    }
    return s;
}

typedef struct {
    const rs_elastic_plan_t *pl;
    const double *p;
    double *v;
    int calls;
    int ok;
} thread_job_t;

static void *thread_main(void *arg)
{
    thread_job_t *j = arg;
    rs_elastic_work_t w;
    int k;
    j->ok = rs_elastic_work_init(&w, j->pl) == RS_OK;
    for (k = 0; k < j->calls && j->ok; ++k) {
        j->ok = rs_elastic_deform(j->pl, &w, j->p, j->v) == RS_OK;
    }
    rs_elastic_work_free(&w);
    return NULL;
}

static void test_plan_reuse_and_threads(void)
{
    const size_t nx = 31;
    const size_t ny = 70;
    const size_t n = nx * ny;
    enum { NT = 4 };
    rs_elastic_plan_t pl;
    rs_elastic_work_t w;
    pthread_t th[NT];
    thread_job_t job[NT];
    double *p[NT];
    double *v[NT];
    double *ref = dalloc(n);
    double *alias = dalloc(n);
    double sum0;
    size_t i;
    int t;
    RW_CHECK(rs_elastic_plan_init(&pl, nx, ny, 1.5e-4, 1e-3, 1.06e11) == RS_OK);
    RW_CHECK(rs_elastic_work_init(&w, &pl) == RS_OK);
    sum0 = plan_checksum(&pl);
    for (t = 0; t < NT; ++t) {
        p[t] = dalloc(n);
        v[t] = dalloc(n);
        for (i = 0; i < n; ++i) {
            p[t][i] = 1e7 * urand();
        }
    }
    /* a reused workspace gives bit-identical results to a fresh one */
    RW_CHECK(rs_elastic_deform(&pl, &w, p[1], ref) == RS_OK);
    RW_CHECK(rs_elastic_deform(&pl, &w, p[0], ref) == RS_OK);
    RW_CHECK(rs_elastic_deform(&pl, NULL, p[0], v[0]) == RS_OK);
    RW_CHECK(memcmp(ref, v[0], n * sizeof *ref) == 0);
    /* in place: p == v */
    memcpy(alias, p[0], n * sizeof *alias);
    RW_CHECK(rs_elastic_deform(&pl, &w, alias, alias) == RS_OK);
    RW_CHECK(memcmp(ref, alias, n * sizeof *ref) == 0);
    /* concurrent calls on one plan, one workspace per thread */
    for (t = 0; t < NT; ++t) {
        job[t].pl = &pl;
        job[t].p = p[t];
        job[t].v = v[t];
        job[t].calls = 5;
        job[t].ok = 0;
        RW_CHECK(pthread_create(&th[t], NULL, thread_main, &job[t]) == 0);
    }
    for (t = 0; t < NT; ++t) {
        RW_CHECK(pthread_join(th[t], NULL) == 0);
        RW_CHECK(job[t].ok);
        RW_CHECK(rs_elastic_deform(&pl, &w, p[t], ref) == RS_OK);
        RW_CHECK(memcmp(ref, v[t], n * sizeof *ref) == 0);
    }
    RW_CHECK(plan_checksum(&pl) == sum0);
    for (t = 0; t < NT; ++t) {
        free(p[t]);
        free(v[t]);
    }
    free(ref);
    free(alias);
    rs_elastic_work_free(&w);
    rs_elastic_plan_free(&pl);
}

static void test_errors(void)
{
    rs_elastic_plan_t pl;
    rs_elastic_plan_t pl2;
    rs_elastic_work_t w;
    double p[12] = {0};
    double v[12];
    size_t i;
    RW_CHECK(rs_elastic_plan_init(&pl, 0, 4, 1e-4, 1e-4, 1e11) == RS_E_ARG);
    RW_CHECK(pl.kspec == NULL && pl.coef_m_per_pa == NULL);
    RW_CHECK(rs_elastic_plan_init(&pl, 3, 0, 1e-4, 1e-4, 1e11) == RS_E_ARG);
    RW_CHECK(rs_elastic_plan_init(&pl, 3, 4, 0.0, 1e-4, 1e11) == RS_E_ARG);
    RW_CHECK(rs_elastic_plan_init(&pl, 3, 4, 1e-4, NAN, 1e11) == RS_E_ARG);
    RW_CHECK(rs_elastic_plan_init(&pl, 3, 4, 1e-4, 1e-4, -1.0) == RS_E_ARG);
    RW_CHECK(rs_elastic_plan_init(&pl, 3, (size_t)RS_ELASTIC_MAX_CELLS + 1, 1e-4, 1e-4, 1e11) ==
             RS_E_ARG);
    RW_CHECK(rs_elastic_plan_init(NULL, 3, 4, 1e-4, 1e-4, 1e11) == RS_E_ARG);
    rs_elastic_plan_free(&pl);
    rs_elastic_plan_free(NULL);
    RW_CHECK(rs_elastic_plan_init(&pl, 3, 4, 1e-4, 1e-4, 1e11) == RS_OK);
    /* a workspace fits any plan of the same grid size (other cell sizes or modulus) */
    RW_CHECK(rs_elastic_plan_init(&pl2, 3, 4, 3e-4, 1e-5, 2e11) == RS_OK);
    RW_CHECK(rs_elastic_work_init(&w, &pl2) == RS_OK);
    RW_CHECK(rs_elastic_deform(&pl, &w, p, v) == RS_OK);
    rs_elastic_work_free(&w);
    rs_elastic_plan_free(&pl2);
    /* and no other (4 x 4 has the same padded sizes but another nx) */
    RW_CHECK(rs_elastic_plan_init(&pl2, 4, 4, 1e-4, 1e-4, 1e11) == RS_OK);
    RW_CHECK(rs_elastic_work_init(&w, &pl2) == RS_OK);
    RW_CHECK(rs_elastic_deform(&pl, &w, p, v) == RS_E_ARG);
    rs_elastic_work_free(&w);
    rs_elastic_work_free(&w);
    rs_elastic_work_free(NULL);
    rs_elastic_plan_free(&pl2);
    RW_CHECK(rs_elastic_work_init(&w, NULL) == RS_E_ARG);
    RW_CHECK(rs_elastic_deform(NULL, NULL, p, v) == RS_E_ARG);
    RW_CHECK(rs_elastic_deform(&pl, NULL, NULL, v) == RS_E_ARG);
    RW_CHECK(rs_elastic_deform(&pl, NULL, p, NULL) == RS_E_ARG);
    /* non-finite pressure: RS_E_VALUE, v untouched */
    for (i = 0; i < 12; ++i) {
        v[i] = -1.0;
    }
    p[7] = NAN;
    RW_CHECK(rs_elastic_deform(&pl, NULL, p, v) == RS_E_VALUE);
    RW_CHECK(rs_elastic_deform_direct(&pl, p, v) == RS_E_VALUE);
    p[7] = INFINITY;
    RW_CHECK(rs_elastic_deform(&pl, NULL, p, v) == RS_E_VALUE);
    for (i = 0; i < 12; ++i) {
        RW_CHECK(v[i] == -1.0);
    }
    rs_elastic_plan_free(&pl);
    rs_elastic_plan_free(&pl);
    RW_CHECK(rs_elastic_deform(&pl, NULL, p, v) == RS_E_ARG); /* freed plan */
}

int main(void)
{
    gl_init();
    rw_test_begin(host_write, "elastic");
    RW_RUN(test_love_known_values);
    RW_RUN(test_love_vs_quadrature);
    RW_RUN(test_love_properties);
    RW_RUN(test_coef_near_far_switch);
    RW_RUN(test_coef_far_multipole);
    RW_RUN(test_plan_layout);
    RW_RUN(test_fft_vs_dft);
    RW_RUN(test_fft_roundtrip);
    RW_RUN(test_dcfft_equals_direct);
    RW_RUN(test_uniform_patch_equals_closed_form);
    RW_RUN(test_patch_converges_at_corner_and_edge);
    RW_RUN(test_hertz_convention);
    RW_RUN(test_linearity_and_reciprocity);
    RW_RUN(test_plan_reuse_and_threads);
    RW_RUN(test_errors);
    return rw_test_end();
}
