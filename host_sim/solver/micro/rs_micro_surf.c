/* Roughness patterns of the micro-scale model: sinusoids and seeded Gaussian random fields.  See rs_micro.h. */
#include <math.h>
#include <stdlib.h>

#include "rs_config.h" /* RS_PI */
#include "rs_elastic.h" /* radix-2 FFT */
#include "rs_micro.h"
#include "rs_util.h"


static int pow2(int n) { return n >= 1 && (n & (n - 1)) == 0; }

rs_status_t rs_micro_sine(rs_micro_t *m, int surface, rs_micro_sine_t kind, double sigma_m, int waves)
{
    double *d = (m != NULL) ? rs_micro_rough(m, surface) : NULL;
    int i, j, nx, ny;
    if (d == NULL || !(sigma_m >= 0.0) || !isfinite(sigma_m) || waves < 1 ||
        (kind != RS_MICRO_TRANSVERSE && kind != RS_MICRO_LONGITUDINAL && kind != RS_MICRO_ISOTROPIC)) {
        return RS_E_ARG;
    }
    nx = rs_micro_nx(m);
    ny = rs_micro_ny(m);
    for (j = 0; j < ny; ++j) {
        const double cy = cos(2.0 * RS_PI * waves * (j + 0.5) / ny);
        for (i = 0; i < nx; ++i) {
            const double cx = cos(2.0 * RS_PI * waves * (i + 0.5) / nx);
            double v;
            if (kind == RS_MICRO_TRANSVERSE) {
                v = sqrt(2.0) * sigma_m * cx;
            } else if (kind == RS_MICRO_LONGITUDINAL) {
                v = sqrt(2.0) * sigma_m * cy;
            } else {
                v = 2.0 * sigma_m * cx * cy;
            }
            d[j * nx + i] = v;
        }
    }
    return RS_OK;
}

/* signed frequency of DFT index a of length n */
static int freq(int a, int n) { return (a < (n + 1) / 2) ? a : a - n; }

/* square root of the spectrum of the Gaussian autocorrelation exp(-ln2 (t/lambda)^2) at wavenumber k */
static double gauss_amp(double k, double lambda) { return exp(-k * k * lambda * lambda / (8.0 * log(2.0))); }

/* white noise on the base grid, transformed (z: interleaved complex, x contiguous, zeroed by the caller) */
static rs_status_t base_spectrum(int nx0, int ny0, uint64_t seed, double *z)
{
    rs_elastic_fft_t fy = {0}, fx = {0};
    double *scratch = malloc(sizeof(double) * 2u * (size_t)ny0);
    const size_t nw = (size_t)nx0 * (size_t)ny0;
    uint64_t st = seed;
    size_t c;
    rs_status_t s = (scratch == NULL) ? RS_E_MEM : RS_OK;
    for (c = 0; c < nw; c += 2) {
        /* Box-Muller on rs_util's splitmix64: two normal deviates per pair of uniforms (imaginary parts stay 0) */
        const double r = sqrt(-2.0 * log(rs_rand_open01(&st))), t = 2.0 * RS_PI * rs_rand_open01(&st);
        z[2 * c] = r * cos(t);
        if (c + 1 < nw) {
            z[2 * (c + 1)] = r * sin(t);
        }
    }
    if (s == RS_OK) {
        s = rs_elastic_fft_init(&fy, (size_t)ny0);
    }
    if (s == RS_OK) {
        s = rs_elastic_fft_init(&fx, (size_t)nx0);
    }
    if (s == RS_OK) {
        rs_elastic_fft2d_exec(&fy, &fx, z, scratch, 0);
        /* unit modulus, random phase: the periodogram is exactly flat (keeps the symmetry
         * Z(-k) = conj Z(k) of a real field) */
        for (c = 0; c < nw; ++c) {
            const double a = hypot(z[2 * c], z[2 * c + 1]);
            z[2 * c] = (a > 0.0) ? z[2 * c] / a : 0.0;
            z[2 * c + 1] = (a > 0.0) ? z[2 * c + 1] / a : 0.0;
        }
    }
    rs_elastic_fft_free(&fy);
    rs_elastic_fft_free(&fx);
    free(scratch);
    return s;
}

rs_status_t rs_micro_gauss(rs_micro_t *m, int surface, int nx0, int ny0, double lambda_x_m, double lambda_y_m,
                           double sigma_m, uint64_t seed)
{
    double *d = (m != NULL) ? rs_micro_rough(m, surface) : NULL;
    double *z0, *z, *scratch;
    double lx, ly, sum2 = 0.0, scale;
    int nx, ny, a, b;
    size_t c;
    rs_elastic_fft_t fy = {0}, fx = {0};
    rs_status_t s;
    if (d == NULL || !pow2(nx0) || !pow2(ny0) || !(sigma_m >= 0.0) || !isfinite(sigma_m) ||
        !(lambda_x_m > 0.0) || !(lambda_y_m > 0.0) || !isfinite(lambda_x_m) || !isfinite(lambda_y_m)) {
        return RS_E_ARG;
    }
    nx = rs_micro_nx(m);
    ny = rs_micro_ny(m);
    lx = rs_micro_lx_m(m);
    ly = rs_micro_ly_m(m);
    if (!pow2(nx) || !pow2(ny) || nx % nx0 != 0 || ny % ny0 != 0 || (nx0 > 1 && lambda_x_m < 3.0 * lx / nx0) ||
        (ny0 > 1 && lambda_y_m < 3.0 * ly / ny0)) {
        return RS_E_ARG;
    }
    z0 = calloc(2u * (size_t)nx0 * (size_t)ny0, sizeof(double));
    z = calloc(2u * (size_t)nx * (size_t)ny, sizeof(double));
    scratch = malloc(sizeof(double) * 2u * (size_t)ny);
    s = (z0 == NULL || z == NULL || scratch == NULL) ? RS_E_MEM : RS_OK;
    if (s == RS_OK) {
        s = base_spectrum(nx0, ny0, seed, z0);
    }
    /* filter, and place each base frequency at the same signed frequency of the fine grid;
     * the mean and the base Nyquist lines are left out (there the filter is below 1e-14) */
    for (b = 0; s == RS_OK && b < ny0; ++b) {
        const int kb = freq(b, ny0);
        const double ky = 2.0 * RS_PI * kb / ly;
        for (a = 0; a < nx0; ++a) {
            const int ka = freq(a, nx0);
            const double kx = 2.0 * RS_PI * ka / lx;
            const double w = gauss_amp(kx, lambda_x_m) * gauss_amp(ky, lambda_y_m);
            const size_t src = 2u * ((size_t)b * (size_t)nx0 + (size_t)a);
            const size_t dst = 2u * ((size_t)((kb + ny) % ny) * (size_t)nx + (size_t)((ka + nx) % nx));
            if ((ka == 0 && kb == 0) || (nx0 > 1 && 2 * ka == -nx0) || (ny0 > 1 && 2 * kb == -ny0)) {
                continue;
            }
            z[dst] = w * z0[src];
            z[dst + 1] = w * z0[src + 1];
            sum2 += z[dst] * z[dst] + z[dst + 1] * z[dst + 1];
        }
    }
    if (s == RS_OK) {
        s = rs_elastic_fft_init(&fy, (size_t)ny);
    }
    if (s == RS_OK) {
        s = rs_elastic_fft_init(&fx, (size_t)nx);
    }
    if (s == RS_OK) {
        /* Parseval: f = sum_k c_k exp(i k x) has the mean square sum |c_k|^2 on any grid that
         * holds all its frequencies, so the scaling is the same on every mesh of one surface */
        scale = (sum2 > 0.0) ? sigma_m / sqrt(sum2) : 0.0;
        rs_elastic_fft2d_exec(&fy, &fx, z, scratch, 1);
        for (c = 0; c < (size_t)nx * (size_t)ny; ++c) {
            d[c] = scale * z[2 * c];
        }
    }
    rs_elastic_fft_free(&fy);
    rs_elastic_fft_free(&fx);
    free(z0);
    free(z);
    free(scratch);
    return s;
}
