/**
 * @file rs_elastic.h
 * @brief Normal elastic deformation of the ring/liner pair under a film
 *        pressure field (study Eqs. 5-6): Love's uniform-rectangle closed
 *        form, influence coefficients on a uniform grid, and DC-FFT
 *        convolution with an own radix-2 FFT.
 *
 * Physics and convention (E' = E*).  Boussinesq: a pressure p on the surface
 * of one elastic half-space (E, nu) deflects it by
 *     u(x0, y0) = (1 - nu^2) / (pi E) * iint p(x, y) / r dA
 * (Johnson, Contact Mechanics, Eq. 3.20).  The film gap opens by the sum of
 * the ring's and the liner's deflections, so
 *     v = [(1 - nu1^2)/E1 + (1 - nu2^2)/E2] / pi * iint p / r dA
 *       = 1 / (pi E*) * iint p / r dA,
 * which is the study's Eq. 5 exactly when its E' is the Eq. 6 modulus
 * 1/E' = (1 - nu1^2)/E1 + (1 - nu2^2)/E2, i.e. the Johnson E*
 * (model/tribo/rw_gt.h rw_e_star_pa_f64).  Everything here takes that E* and
 * uses the prefactor 1/(pi E*).  (In the Hamrock-Dowson convention
 * E' = 2 E*, the same deflection reads 2/(pi E') iint p/r dA; feeding an
 * E' = 2 E* into this module would halve v.)  The Hertz test in
 * tests/host/test_elastic.c checks the convention independently.
 *
 * Pressure: pass the pressure that loads the surfaces relative to the
 * surroundings (gauge, p - p_ambient); v > 0 means the gap opens.
 *
 * Grid and layout.  nx x ny uniform rectangular cells of size dx_m x dy_m
 * (x: first index, axial; y: second index, circumferential).  Arrays are
 * row-major with y contiguous: element (i, j) is at [i * ny + j],
 * 0 <= i < nx, 0 <= j < ny.  The pressure is taken uniform on each cell
 * and the deflection is evaluated at the cell centres.  The patch is a
 * finite area of a half-space (not periodic in either direction).
 *
 * Influence coefficient of offset (di, dj) (cells):
 *     K(di, dj) = D(di dx, dj dy; dx/2, dy/2) / (pi E*)   [m/Pa]
 * v(i, j) = sum_{k, l} K(i - k, j - l) p(k, l).  D is Love's closed form
 * for cells whose centre distance r < RS_ELASTIC_FAR_RATIO * max(dx, dy)/2;
 * beyond that the closed form loses digits to cancellation (four terms
 * ~ r ln r for a result ~ dx dy / r) and the same integral is taken by
 * 8 x 8 Gauss-Legendre quadrature of 1/r over the cell (no singularity
 * there: Bernstein-ellipse bound ~ 30^-16).  Both agree to <= 1e-12 at the
 * switch (the closed form's own cancellation for flat cells, dy = 20 dx).
 *
 * DC-FFT (Liu, Wang & Liu, Wear 243 (2000) 101-111).  K is laid out in
 * wrap-around order on a zero-padded mx x my grid, mx, my the smallest
 * powers of two >= 2 nx - 1 and >= 2 ny - 1 (>= 2n - 1 is what a linear,
 * non-aliased convolution of n points needs; Liu et al. use exactly 2n).
 * Any nx, ny is accepted: sizes are padded to a power of two (no Bluestein).
 * Its spectrum is computed once per mesh by rs_elastic_plan_init.  Each
 * rs_elastic_deform transforms the real pressure (two rows per complex FFT,
 * half spectrum in y by Hermitian symmetry, rows >= nx skipped), multiplies,
 * transforms back and keeps the nx x ny block.
 *   Cost per call O(mx my log(mx my)) ~ O(N log N), N = nx ny;
 *   plan: O(N) coefficients + one full complex 2D FFT of mx x my.
 * Memory: plan ~ 8 (nx ny + mx (my/2 + 1)) bytes + FFT tables (transient
 * 16 mx my during init); workspace 16 (nx (my/2+1) + 8 mx + my) bytes.
 * Accuracy: DC-FFT equals the direct sum to ~1e-15 relative (double).
 *
 * Ownership and threads.  Plans, FFT tables and workspaces own malloc'd
 * buffers: init fills a caller-provided struct, free releases it (NULL-safe,
 * idempotent).  After init a plan is never written: any number of threads
 * may call rs_elastic_deform on one plan concurrently, each with its own
 * workspace (or work == NULL: a private one is allocated per call).  All
 * other functions are pure.
 *
 * Bounds: 1 <= nx, ny <= RS_ELASTIC_MAX_CELLS; dx_m, dy_m, e_star_pa finite
 * and > 0.  Errors are RS_E_ARG (bad argument), RS_E_MEM (allocation),
 * RS_E_VALUE (non-finite pressure; v is then left untouched).
 */
#ifndef RS_ELASTIC_H
#define RS_ELASTIC_H

#include <stddef.h>

#include "rs_config.h" /* rs_status_t */

/** Largest number of cells per direction. */
#define RS_ELASTIC_MAX_CELLS 65536u
/** Largest FFT length (power of two). */
#define RS_ELASTIC_MAX_FFT (1u << 20)
/** Near/far switch of the influence coefficients, in cell half-widths. */
#define RS_ELASTIC_FAR_RATIO 16.0

/* ------------------------------------------------------------ Love 1929 */

/**
 * Love's closed form of the integral D = iint_R dA / r [m] over the
 * rectangle R = {|x'| <= a, |y'| <= b} seen from (x, y) (any point, inside,
 * on the boundary or outside):
 *     D = H(x+a, y+b) - H(x+a, y-b) - H(x-a, y+b) + H(x-a, y-b),
 *     H(u, v) = u asinh(v/|u|) + v asinh(u/|v|)   (H = 0 terms at u or v = 0),
 * which is Love's four-log form (Johnson Eq. 3.25) with the one-variable
 * terms u ln|u|, v ln|v| removed (they cancel in the four-corner sum).
 * D(0, 0; 1, 1) = 8 ln(1 + sqrt 2) = 7.0509886.  O(1).
 * @param a_m, b_m  half-widths >= 0 (NaN if negative or non-finite)
 */
double rs_elastic_love_d_m(double x_m, double y_m, double a_m, double b_m);

/** Deflection w = p / (pi E*) * D [m] of uniform pressure p_pa on that rectangle. */
double rs_elastic_love_w_m(double p_pa, double e_star_pa, double x_m, double y_m, double a_m,
                           double b_m);

/* ------------------------------------------------------------ FFT */

/** Tables of a complex radix-2 FFT of length n (power of two, 1..RS_ELASTIC_MAX_FFT). */
typedef struct {
    size_t n;
    double *tw;  /**< [n] interleaved (cos, sin) of 2 pi k / n, k < n/2 */
    size_t *rev; /**< [n] bit-reversal permutation */
} rs_elastic_fft_t;

/** Build the tables (malloc).  RS_E_ARG unless n is a power of two <= RS_ELASTIC_MAX_FFT. */
rs_status_t rs_elastic_fft_init(rs_elastic_fft_t *f, size_t n);
/** Release the tables; f becomes empty.  NULL-safe. */
void rs_elastic_fft_free(rs_elastic_fft_t *f);

/**
 * In-place DFT of n complex values z (interleaved re, im: 2n doubles):
 * forward (inverse = 0) Z_k = sum_j z_j exp(-2 pi i jk/n); inverse
 * (inverse != 0) with exp(+...) and NOT divided by n.  O(n log n); f is
 * read only.
 */
void rs_elastic_fft_exec(const rs_elastic_fft_t *f, double *z, int inverse);

/**
 * In-place 2D DFT of an n1 x n2 complex array (interleaved, row-major, the
 * n2 index contiguous): fft along n2 of each row, then along n1 of each
 * column; inverse unnormalised (divide by n1 n2).  f1->n = n1, f2->n = n2.
 * scratch: 2 n1 doubles (caller-owned).
 */
void rs_elastic_fft2d_exec(const rs_elastic_fft_t *f1, const rs_elastic_fft_t *f2, double *z,
                           double *scratch, int inverse);

/** Smallest power of two >= n (n >= 1); 0 if it would exceed RS_ELASTIC_MAX_FFT. */
size_t rs_elastic_pow2_ceil(size_t n);

/* ------------------------------------------------------------ grid */

/** Influence coefficients and their padded spectrum for one mesh (read-only after init). */
typedef struct {
    size_t nx, ny;       /**< cells */
    double dx_m, dy_m;   /**< cell sizes [m] */
    double e_star_pa;    /**< composite modulus E* of Eq. 6 [Pa] */
    size_t mx, my;       /**< padded FFT lengths (powers of two >= 2n - 1) */
    size_t myh;          /**< my / 2 + 1: half-spectrum width */
    double *coef_m_per_pa; /**< [nx * ny] K(|di|, |dj|) at [|di| * ny + |dj|] [m/Pa] */
    double *kspec;       /**< [myh * mx] spectrum of K at [k2 * mx + k1] (real: K is even),
                              times 1/(mx my) */
    rs_elastic_fft_t fx; /**< length mx */
    rs_elastic_fft_t fy; /**< length my */
} rs_elastic_plan_t;

/** Per-call scratch of rs_elastic_deform (one per thread). */
typedef struct {
    size_t nx, myh, mx, my; /**< sizes of the plan it was made for */
    double *half;           /**< [2 * nx * myh] half spectrum of the rows */
    double *cols;           /**< [2 * 8 * mx] block of columns */
    double *row;            /**< [2 * my] one complex row */
} rs_elastic_work_t;

/**
 * Plan for an nx x ny grid of dx_m x dy_m cells and modulus e_star_pa (E*,
 * Eq. 6).  Computes the nx ny influence coefficients and the padded
 * spectrum.  On error pl is left empty (safe to free).
 */
rs_status_t rs_elastic_plan_init(rs_elastic_plan_t *pl, size_t nx, size_t ny, double dx_m,
                                 double dy_m, double e_star_pa);
/** Release a plan; pl becomes empty.  NULL-safe. */
void rs_elastic_plan_free(rs_elastic_plan_t *pl);

/**
 * Influence coefficient K(di, dj) [m/Pa]: deflection at the centre of cell
 * (i, j) per unit pressure on cell (i - di, j - dj).  Any integer offsets
 * (not limited to the grid); even in di and dj.  O(1).
 */
double rs_elastic_coef_m_per_pa(double dx_m, double dy_m, double e_star_pa, long di, long dj);

/** Workspace for plan pl (malloc).  On error w is left empty. */
rs_status_t rs_elastic_work_init(rs_elastic_work_t *w, const rs_elastic_plan_t *pl);
/** Release a workspace.  NULL-safe. */
void rs_elastic_work_free(rs_elastic_work_t *w);

/**
 * Deflection v_m [nx * ny] of the pressure p_pa [nx * ny] by DC-FFT.
 * w: a workspace made for pl (same sizes), or NULL to allocate one for this
 * call.  p_pa and v_m may be the same array.  O(mx my log(mx my)).
 * RS_E_ARG (NULL/mismatched work), RS_E_MEM, RS_E_VALUE (non-finite p).
 */
rs_status_t rs_elastic_deform(const rs_elastic_plan_t *pl, rs_elastic_work_t *w,
                              const double *p_pa, double *v_m);

/**
 * Same result by direct summation with the plan's coefficients,
 * O(nx^2 ny^2): a reference for tests.  p_pa and v_m must not overlap.
 */
rs_status_t rs_elastic_deform_direct(const rs_elastic_plan_t *pl, const double *p_pa, double *v_m);

#endif /* RS_ELASTIC_H */
