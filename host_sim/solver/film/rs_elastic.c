/*
 * Normal elastic deformation (study Eqs. 5-6): Love's rectangle, influence
 * coefficients, radix-2 FFT and DC-FFT convolution.  See rs_elastic.h.
 */
#include "rs_elastic.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "rs_config.h" /* RS_PI */

/* columns transformed together in the y-spectrum pass of rs_elastic_deform */
#define COL_BLOCK ((size_t)8)

/* ------------------------------------------------------------ Love 1929 */

/* u asinh(v/|u|): -> 0 as u -> 0 (|u| ln(1/|u|) -> 0); 0 also when v/|u|
 * overflows, where the term is below |v| 1e-305. */
static double love_term(double u, double v)
{
    double t;
    if (u == 0.0) {
        return 0.0;
    }
    t = v / fabs(u);
    if (!isfinite(t)) {
        return 0.0;
    }
    return u * asinh(t);
}

static double love_h(double u, double v) { return love_term(u, v) + love_term(v, u); }

double rs_elastic_love_d_m(double x_m, double y_m, double a_m, double b_m)
{
    if (!(a_m >= 0.0) || !(b_m >= 0.0) || !isfinite(a_m) || !isfinite(b_m) || !isfinite(x_m) ||
        !isfinite(y_m)) {
        return NAN;
    }
    return love_h(x_m + a_m, y_m + b_m) - love_h(x_m + a_m, y_m - b_m) -
           love_h(x_m - a_m, y_m + b_m) + love_h(x_m - a_m, y_m - b_m);
}

double rs_elastic_love_w_m(double p_pa, double e_star_pa, double x_m, double y_m, double a_m,
                           double b_m)
{
    return p_pa / (RS_PI * e_star_pa) * rs_elastic_love_d_m(x_m, y_m, a_m, b_m);
}

/* 8-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun Table 25.4). */
static const double gl8_x[4] = {0.183434642495649804939476142360184,
                                0.525532409916328985817739049189246,
                                0.796666477413626739591553936475831,
                                0.960289856497536231683560868569473};
static const double gl8_w[4] = {0.362683783378361982965150449277196,
                                0.313706645877887287337962201986601,
                                0.222381034453374470544355994426241,
                                0.101228536290376259152531354309962};

/* iint dA/r over the rectangle |x'| <= a, |y'| <= b from a far point (x, y). */
static double far_d_m(double x_m, double y_m, double a_m, double b_m)
{
    double s = 0.0;
    int i;
    int j;
    int si;
    int sj;
    for (i = 0; i < 4; ++i) {
        for (si = -1; si <= 1; si += 2) {
            const double ux = x_m - (double)si * a_m * gl8_x[i];
            double sy = 0.0;
            for (j = 0; j < 4; ++j) {
                for (sj = -1; sj <= 1; sj += 2) {
                    const double uy = y_m - (double)sj * b_m * gl8_x[j];
                    sy += gl8_w[j] / sqrt(ux * ux + uy * uy);
                }
            }
            s += gl8_w[i] * sy;
        }
    }
    return s * a_m * b_m;
}

double rs_elastic_coef_m_per_pa(double dx_m, double dy_m, double e_star_pa, long di, long dj)
{
    const double a = 0.5 * dx_m;
    const double b = 0.5 * dy_m;
    const double x = (double)di * dx_m;
    const double y = (double)dj * dy_m;
    const double rf = RS_ELASTIC_FAR_RATIO * (a > b ? a : b);
    double d;
    if (x * x + y * y < rf * rf) {
        d = rs_elastic_love_d_m(x, y, a, b);
    } else {
        d = far_d_m(x, y, a, b);
    }
    return d / (RS_PI * e_star_pa);
}

/* ------------------------------------------------------------ FFT */

size_t rs_elastic_pow2_ceil(size_t n)
{
    size_t m = 1;
    while (m < n) {
        if (m >= RS_ELASTIC_MAX_FFT) {
            return 0;
        }
        m <<= 1;
    }
    return (m > RS_ELASTIC_MAX_FFT) ? 0 : m;
}

void rs_elastic_fft_free(rs_elastic_fft_t *f)
{
    if (f == NULL) {
        return;
    }
    free(f->tw);
    free(f->rev);
    f->tw = NULL;
    f->rev = NULL;
    f->n = 0;
}

rs_status_t rs_elastic_fft_init(rs_elastic_fft_t *f, size_t n)
{
    size_t bits = 0;
    size_t i;
    if (f == NULL) {
        return RS_E_ARG;
    }
    f->n = 0;
    f->tw = NULL;
    f->rev = NULL;
    if (n == 0 || n > RS_ELASTIC_MAX_FFT || (n & (n - 1)) != 0) {
        return RS_E_ARG;
    }
    while (((size_t)1 << bits) < n) {
        ++bits;
    }
    f->tw = malloc(2 * n * sizeof *f->tw);
    f->rev = malloc(n * sizeof *f->rev);
    if (f->tw == NULL || f->rev == NULL) {
        rs_elastic_fft_free(f);
        return RS_E_MEM;
    }
    f->n = n;
    for (i = 0; i < n; ++i) {
        size_t r = 0;
        size_t b;
        for (b = 0; b < bits; ++b) {
            r |= ((i >> b) & 1u) << (bits - 1 - b);
        }
        f->rev[i] = r;
        /* direct evaluation (no recurrence): each twiddle is correctly rounded-ish */
        f->tw[2 * i] = cos(2.0 * RS_PI * (double)i / (double)n);
        f->tw[2 * i + 1] = sin(2.0 * RS_PI * (double)i / (double)n);
    }
    return RS_OK;
}

void rs_elastic_fft_exec(const rs_elastic_fft_t *f, double *z, int inverse)
{
    const size_t n = f->n;
    const double sgn = inverse ? 1.0 : -1.0;
    size_t i;
    size_t len;
    if (n < 2) {
        return;
    }
    for (i = 0; i < n; ++i) {
        const size_t j = f->rev[i];
        if (i < j) {
            double t = z[2 * i];
            z[2 * i] = z[2 * j];
            z[2 * j] = t;
            t = z[2 * i + 1];
            z[2 * i + 1] = z[2 * j + 1];
            z[2 * j + 1] = t;
        }
    }
    /* first stage: twiddle 1 */
    for (i = 0; i < n; i += 2) {
        const double ar = z[2 * i];
        const double ai = z[2 * i + 1];
        const double br = z[2 * i + 2];
        const double bi = z[2 * i + 3];
        z[2 * i] = ar + br;
        z[2 * i + 1] = ai + bi;
        z[2 * i + 2] = ar - br;
        z[2 * i + 3] = ai - bi;
    }
    for (len = 4; len <= n; len <<= 1) {
        const size_t half = len >> 1;
        const size_t step = n / len;
        size_t blk;
        for (blk = 0; blk < n; blk += len) {
            double *lo = z + 2 * blk;
            double *hi = lo + 2 * half;
            size_t k;
            for (k = 0; k < half; ++k) {
                const double wr = f->tw[2 * k * step];
                const double wi = sgn * f->tw[2 * k * step + 1];
                const double br = hi[2 * k];
                const double bi = hi[2 * k + 1];
                const double tr = wr * br - wi * bi;
                const double ti = wr * bi + wi * br;
                const double ar = lo[2 * k];
                const double ai = lo[2 * k + 1];
                lo[2 * k] = ar + tr;
                lo[2 * k + 1] = ai + ti;
                hi[2 * k] = ar - tr;
                hi[2 * k + 1] = ai - ti;
            }
        }
    }
}

void rs_elastic_fft2d_exec(const rs_elastic_fft_t *f1, const rs_elastic_fft_t *f2, double *z,
                           double *scratch, int inverse)
{
    const size_t n1 = f1->n;
    const size_t n2 = f2->n;
    size_t r;
    size_t c;
    for (r = 0; r < n1; ++r) {
        rs_elastic_fft_exec(f2, z + 2 * r * n2, inverse);
    }
    for (c = 0; c < n2; ++c) {
        for (r = 0; r < n1; ++r) {
            scratch[2 * r] = z[2 * (r * n2 + c)];
            scratch[2 * r + 1] = z[2 * (r * n2 + c) + 1];
        }
        rs_elastic_fft_exec(f1, scratch, inverse);
        for (r = 0; r < n1; ++r) {
            z[2 * (r * n2 + c)] = scratch[2 * r];
            z[2 * (r * n2 + c) + 1] = scratch[2 * r + 1];
        }
    }
}

/* ------------------------------------------------------------ plan */

/* *out = a * b * c, 0 on size_t overflow */
static int mul3(size_t a, size_t b, size_t c, size_t *out)
{
    if (a != 0 && b > SIZE_MAX / a) {
        return 0;
    }
    if (c != 0 && a * b > SIZE_MAX / c) {
        return 0;
    }
    *out = a * b * c;
    return 1;
}

void rs_elastic_plan_free(rs_elastic_plan_t *pl)
{
    if (pl == NULL) {
        return;
    }
    free(pl->coef_m_per_pa);
    free(pl->kspec);
    rs_elastic_fft_free(&pl->fx);
    rs_elastic_fft_free(&pl->fy);
    memset(pl, 0, sizeof *pl);
}

/* signed offset of wrap-around index m on a length-M axis for an n-cell grid, or -1 (zero pad) */
static long wrap_offset(size_t m, size_t n, size_t big_m)
{
    if (m < n) {
        return (long)m;
    }
    if (m + n > big_m) { /* m >= M - n + 1: offset m - M in -(n-1)..-1 */
        return (long)(big_m - m);
    }
    return -1;
}

rs_status_t rs_elastic_plan_init(rs_elastic_plan_t *pl, size_t nx, size_t ny, double dx_m,
                                 double dy_m, double e_star_pa)
{
    size_t bytes;
    size_t i;
    size_t j;
    double *full;
    double *scratch;
    double scale;
    rs_status_t st;
    if (pl == NULL) {
        return RS_E_ARG;
    }
    memset(pl, 0, sizeof *pl);
    if (nx < 1 || ny < 1 || nx > RS_ELASTIC_MAX_CELLS || ny > RS_ELASTIC_MAX_CELLS ||
        !isfinite(dx_m) || !isfinite(dy_m) || !isfinite(e_star_pa) || !(dx_m > 0.0) ||
        !(dy_m > 0.0) || !(e_star_pa > 0.0)) {
        return RS_E_ARG;
    }
    pl->nx = nx;
    pl->ny = ny;
    pl->dx_m = dx_m;
    pl->dy_m = dy_m;
    pl->e_star_pa = e_star_pa;
    pl->mx = rs_elastic_pow2_ceil(2 * nx - 1);
    pl->my = rs_elastic_pow2_ceil(2 * ny - 1);
    pl->myh = pl->my / 2 + 1;
    if (pl->mx == 0 || pl->my == 0 || !mul3(pl->mx, pl->my, 2 * sizeof(double), &bytes)) {
        memset(pl, 0, sizeof *pl);
        return RS_E_ARG;
    }
    st = rs_elastic_fft_init(&pl->fx, pl->mx);
    if (st == RS_OK) {
        st = rs_elastic_fft_init(&pl->fy, pl->my);
    }
    if (st != RS_OK) {
        rs_elastic_plan_free(pl);
        return st;
    }
    pl->coef_m_per_pa = malloc(nx * ny * sizeof *pl->coef_m_per_pa);
    pl->kspec = malloc(pl->mx * pl->myh * sizeof *pl->kspec);
    full = calloc(2 * pl->mx * pl->my, sizeof *full);
    scratch = malloc(2 * pl->mx * sizeof *scratch);
    if (pl->coef_m_per_pa == NULL || pl->kspec == NULL || full == NULL || scratch == NULL) {
        free(full);
        free(scratch);
        rs_elastic_plan_free(pl);
        return RS_E_MEM;
    }
    for (i = 0; i < nx; ++i) {
        for (j = 0; j < ny; ++j) {
            pl->coef_m_per_pa[i * ny + j] =
                rs_elastic_coef_m_per_pa(dx_m, dy_m, e_star_pa, (long)i, (long)j);
        }
    }
    /* K in wrap-around order: offsets 0..n-1 at 0..n-1, -(n-1)..-1 at M-n+1..M-1, zeros between */
    for (i = 0; i < pl->mx; ++i) {
        const long di = wrap_offset(i, nx, pl->mx);
        if (di < 0) {
            continue;
        }
        for (j = 0; j < pl->my; ++j) {
            const long dj = wrap_offset(j, ny, pl->my);
            if (dj >= 0) {
                full[2 * (i * pl->my + j)] = pl->coef_m_per_pa[(size_t)di * ny + (size_t)dj];
            }
        }
    }
    rs_elastic_fft2d_exec(&pl->fx, &pl->fy, full, scratch, 0);
    /* K is even on the circle (K[m] = K[M - m]), so its spectrum is real; keep the half in y */
    scale = 1.0 / ((double)pl->mx * (double)pl->my);
    for (j = 0; j < pl->myh; ++j) {
        for (i = 0; i < pl->mx; ++i) {
            pl->kspec[j * pl->mx + i] = full[2 * (i * pl->my + j)] * scale;
        }
    }
    free(full);
    free(scratch);
    return RS_OK;
}

/* ------------------------------------------------------------ workspace */

void rs_elastic_work_free(rs_elastic_work_t *w)
{
    if (w == NULL) {
        return;
    }
    free(w->half);
    free(w->cols);
    free(w->row);
    memset(w, 0, sizeof *w);
}

rs_status_t rs_elastic_work_init(rs_elastic_work_t *w, const rs_elastic_plan_t *pl)
{
    if (w == NULL) {
        return RS_E_ARG;
    }
    memset(w, 0, sizeof *w);
    if (pl == NULL || pl->kspec == NULL) {
        return RS_E_ARG;
    }
    w->half = malloc(2 * pl->nx * pl->myh * sizeof *w->half);
    w->cols = malloc(2 * COL_BLOCK * pl->mx * sizeof *w->cols);
    w->row = malloc(2 * pl->my * sizeof *w->row);
    if (w->half == NULL || w->cols == NULL || w->row == NULL) {
        rs_elastic_work_free(w);
        return RS_E_MEM;
    }
    w->nx = pl->nx;
    w->myh = pl->myh;
    w->mx = pl->mx;
    w->my = pl->my;
    return RS_OK;
}

/* ------------------------------------------------------------ deformation */

/* Forward y-transform of real rows i (and i + 1 if two) into the half spectrum. */
static int rows_forward(const rs_elastic_plan_t *pl, rs_elastic_work_t *w, const double *p_pa,
                        size_t i, int two)
{
    const size_t ny = pl->ny;
    const size_t my = pl->my;
    const size_t myh = pl->myh;
    double *row = w->row;
    double *ha = w->half + 2 * i * myh;
    size_t j;
    size_t k;
    memset(row, 0, 2 * my * sizeof *row);
    for (j = 0; j < ny; ++j) {
        const double a = p_pa[i * ny + j];
        const double b = two ? p_pa[(i + 1) * ny + j] : 0.0;
        if (!isfinite(a) || !isfinite(b)) {
            return 0;
        }
        row[2 * j] = a;
        row[2 * j + 1] = b;
    }
    rs_elastic_fft_exec(&pl->fy, row, 0);
    if (!two) {
        memcpy(ha, row, 2 * myh * sizeof *row);
        return 1;
    }
    /* z = a + i b:  A_k = (Z_k + conj Z_{-k}) / 2,  B_k = (Z_k - conj Z_{-k}) / (2i) */
    for (k = 0; k < myh; ++k) {
        const size_t km = (my - k) & (my - 1);
        const double zr = row[2 * k];
        const double zi = row[2 * k + 1];
        const double mr = row[2 * km];
        const double mi = row[2 * km + 1];
        double *hb = ha + 2 * myh;
        ha[2 * k] = 0.5 * (zr + mr);
        ha[2 * k + 1] = 0.5 * (zi - mi);
        hb[2 * k] = 0.5 * (zi + mi);
        hb[2 * k + 1] = -0.5 * (zr - mr);
    }
    return 1;
}

/* Inverse y-transform of half spectra of rows i (and i + 1) into v (real parts). */
static void rows_inverse(const rs_elastic_plan_t *pl, rs_elastic_work_t *w, double *v_m, size_t i,
                         int two)
{
    const size_t ny = pl->ny;
    const size_t my = pl->my;
    const size_t myh = pl->myh;
    double *row = w->row;
    const double *ha = w->half + 2 * i * myh;
    const double *hb = ha + 2 * myh;
    size_t j;
    size_t k;
    /* Z = A + i B with A_{-k} = conj A_k, B_{-k} = conj B_k */
    for (k = 0; k < myh; ++k) {
        const double br = two ? hb[2 * k] : 0.0;
        const double bi = two ? hb[2 * k + 1] : 0.0;
        row[2 * k] = ha[2 * k] - bi;
        row[2 * k + 1] = ha[2 * k + 1] + br;
    }
    for (k = myh; k < my; ++k) {
        const size_t km = my - k;
        const double br = two ? hb[2 * km] : 0.0;
        const double bi = two ? hb[2 * km + 1] : 0.0;
        row[2 * k] = ha[2 * km] + bi;
        row[2 * k + 1] = -ha[2 * km + 1] + br;
    }
    rs_elastic_fft_exec(&pl->fy, row, 1);
    for (j = 0; j < ny; ++j) {
        v_m[i * ny + j] = row[2 * j];
        if (two) {
            v_m[(i + 1) * ny + j] = row[2 * j + 1];
        }
    }
}

/* x-transform, multiply by the kernel spectrum, inverse x-transform, for every y-frequency. */
static void columns_convolve(const rs_elastic_plan_t *pl, rs_elastic_work_t *w)
{
    const size_t nx = pl->nx;
    const size_t mx = pl->mx;
    const size_t myh = pl->myh;
    size_t k0;
    for (k0 = 0; k0 < myh; k0 += COL_BLOCK) {
        size_t nb = myh - k0; /* >= 1 */
        size_t i;
        size_t b;
        if (nb > COL_BLOCK) {
            nb = COL_BLOCK;
        }
        for (i = 0; i < nx; ++i) {
            const double *h = w->half + 2 * (i * myh + k0);
            for (b = 0; b < nb; ++b) {
                w->cols[2 * (b * mx + i)] = h[2 * b];
                w->cols[2 * (b * mx + i) + 1] = h[2 * b + 1];
            }
        }
        for (b = 0; b < nb; ++b) {
            double *c = w->cols + 2 * b * mx;
            const double *ks = pl->kspec + (k0 + b) * mx;
            memset(c + 2 * nx, 0, 2 * (mx - nx) * sizeof *c);
            rs_elastic_fft_exec(&pl->fx, c, 0);
            for (i = 0; i < mx; ++i) {
                c[2 * i] *= ks[i];
                c[2 * i + 1] *= ks[i];
            }
            rs_elastic_fft_exec(&pl->fx, c, 1);
        }
        for (i = 0; i < nx; ++i) {
            double *h = w->half + 2 * (i * myh + k0);
            for (b = 0; b < nb; ++b) {
                h[2 * b] = w->cols[2 * (b * mx + i)];
                h[2 * b + 1] = w->cols[2 * (b * mx + i) + 1];
            }
        }
    }
}

rs_status_t rs_elastic_deform(const rs_elastic_plan_t *pl, rs_elastic_work_t *w,
                              const double *p_pa, double *v_m)
{
    rs_elastic_work_t own;
    rs_elastic_work_t *wk = w;
    size_t i;
    rs_status_t st = RS_OK;
    if (pl == NULL || pl->kspec == NULL || p_pa == NULL || v_m == NULL) {
        return RS_E_ARG;
    }
    if (wk == NULL) {
        st = rs_elastic_work_init(&own, pl);
        if (st != RS_OK) {
            return st;
        }
        wk = &own;
    } else if (wk->half == NULL || wk->nx != pl->nx || wk->myh != pl->myh || wk->mx != pl->mx ||
               wk->my != pl->my) {
        return RS_E_ARG;
    }
    /* all of p is read before v is written: p_pa == v_m is allowed */
    for (i = 0; i < pl->nx; i += 2) {
        if (!rows_forward(pl, wk, p_pa, i, i + 1 < pl->nx)) {
            st = RS_E_VALUE;
            break;
        }
    }
    if (st == RS_OK) {
        columns_convolve(pl, wk);
        for (i = 0; i < pl->nx; i += 2) {
            rows_inverse(pl, wk, v_m, i, i + 1 < pl->nx);
        }
    }
    if (wk == &own) {
        rs_elastic_work_free(&own);
    }
    return st;
}

rs_status_t rs_elastic_deform_direct(const rs_elastic_plan_t *pl, const double *p_pa, double *v_m)
{
    size_t i;
    size_t j;
    size_t k;
    size_t l;
    if (pl == NULL || pl->coef_m_per_pa == NULL || p_pa == NULL || v_m == NULL) {
        return RS_E_ARG;
    }
    for (i = 0; i < pl->nx * pl->ny; ++i) {
        if (!isfinite(p_pa[i])) {
            return RS_E_VALUE;
        }
    }
    for (i = 0; i < pl->nx; ++i) {
        for (j = 0; j < pl->ny; ++j) {
            double s = 0.0;
            for (k = 0; k < pl->nx; ++k) {
                const double *c = pl->coef_m_per_pa + (i > k ? i - k : k - i) * pl->ny;
                const double *p = p_pa + k * pl->ny;
                for (l = 0; l < pl->ny; ++l) {
                    s += c[j > l ? j - l : l - j] * p[l];
                }
            }
            v_m[i * pl->ny + j] = s;
        }
    }
    return RS_OK;
}
