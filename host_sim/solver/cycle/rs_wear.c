/* Adhesive wear of rings and liner.  See rs_wear.h. */
#include "rs_wear.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rw_kin.h"
#include "rs_util.h"


double rs_wear_archard_depth_m(double kappa, double sigma_s_pa, double p_pa, double s_m)
{
    /* study Eq. 19: dV/ds = kappa W_A / (3 sigma_s), per unit area */
    return kappa * p_pa * s_m / (3.0 * sigma_s_pa);
}

/* int_{z0}^{z1} max(z - c, 0) dz, written without cancellation for c <= z0 */
static double ramp_int(double z0, double z1, double c)
{
    if (c >= z1) {
        return 0.0;
    }
    if (c <= z0) {
        return (z1 - z0) * (0.5 * (z1 + z0) - c);
    }
    return 0.5 * (z1 - c) * (z1 - c);
}

double rs_wear_overlap_m2(double z0_m, double z1_m, double a_m, double b_m, double x_lo_m, double x_hi_m)
{
    /* |[z - b, z - a] ∩ [x_lo, x_hi]| is the convolution of the two boxes, a sum of four ramps:
     * r(z - a - x_lo) - r(z - b - x_lo) - r(z - a - x_hi) + r(z - b - x_hi) */
    double v;
    if (!(z1_m > z0_m) || !(b_m > a_m) || !(x_hi_m > x_lo_m)) {
        return 0.0;
    }
    v = ramp_int(z0_m, z1_m, a_m + x_lo_m) - ramp_int(z0_m, z1_m, b_m + x_lo_m) - ramp_int(z0_m, z1_m, a_m + x_hi_m) +
        ramp_int(z0_m, z1_m, b_m + x_hi_m);
    return v > 0.0 ? v : 0.0; /* rounding */
}

rs_status_t rs_wear_init(rs_wear_t *w, const rs_config_t *cfg, const rs_cycle_res_t *res, double dz_m, int nt,
                         rs_err_t *err)
{
    double zmax = 0.0;
    int r;
    memset(w, 0, sizeof *w);
    if (!(dz_m > 0.0) || nt < 1 || res->nx < 1 || res->ny < 1 || res->x_frac == NULL || res->dy_frac == NULL ||
        cfg->rings < 1 || cfg->rings > RS_MAX_RINGS) {
        return rs_fail(err, RS_E_ARG, "wear: bad grid (dz_m > 0, nt >= 1) or cycle mesh");
    }
    for (r = 0; r < cfg->rings; ++r) {
        zmax = fmax(zmax, cfg->ring[r].position_m + cfg->ring[r].axial_height_m + cfg->stroke_m);
    }
    if (zmax / dz_m > 1e6) {
        return rs_fail(err, RS_E_ARG, "wear: depth bins of %g m give more than 1e6 bins", dz_m);
    }
    w->rings = cfg->rings;
    w->nx = res->nx;
    w->ny = res->ny;
    w->dz_m = dz_m;
    w->nt = nt;
    w->nz = (int)ceil(zmax / dz_m - 1e-9) + 1;
    w->x_frac = calloc((size_t)w->nx, sizeof(double));
    w->dy_frac = calloc((size_t)w->ny, sizeof(double));
    if (w->x_frac == NULL || w->dy_frac == NULL) {
        rs_wear_free(w);
        return rs_fail(err, RS_E_MEM, "wear: out of memory");
    }
    memcpy(w->x_frac, res->x_frac, (size_t)w->nx * sizeof(double));
    memcpy(w->dy_frac, res->dy_frac, (size_t)w->ny * sizeof(double));
    for (r = 0; r < w->rings; ++r) {
        w->ring_wear_m[r] = calloc((size_t)w->nx * (size_t)w->ny, sizeof(double));
        w->liner_wear_m[r] = calloc((size_t)w->nz * (size_t)w->nt, sizeof(double));
        if (w->ring_wear_m[r] == NULL || w->liner_wear_m[r] == NULL) {
            rs_wear_free(w);
            return rs_fail(err, RS_E_MEM, "wear: out of memory");
        }
    }
    return RS_OK;
}

void rs_wear_free(rs_wear_t *w)
{
    int r;
    free(w->x_frac);
    free(w->dy_frac);
    for (r = 0; r < RS_MAX_RINGS; ++r) {
        free(w->ring_wear_m[r]);
        free(w->liner_wear_m[r]);
    }
    memset(w, 0, sizeof *w);
}

/* overlap length of [u0, u1] with [v0, v1] */
static double overlap_len(double u0, double u1, double v0, double v1)
{
    const double d = fmin(u1, v1) - fmax(u0, v0);
    return d > 0.0 ? d : 0.0;
}

/* frac[j * nt + t]: share of angle bin t covered by ring row j (bore arc from the gap end) */
static void row_angle_fracs(const rs_wear_t *w, const rs_config_t *cfg, int ring, double *frac)
{
    const double c = RS_PI * cfg->bore_m, lrow = c - cfg->ring[ring].gap_width_m, bin = c / w->nt;
    double s = fmod(cfg->ring[ring].gap_angle_deg / 360.0 * c + 0.5 * cfg->ring[ring].gap_width_m, c);
    int j, t;
    if (s < 0.0) {
        s += c;
    }
    for (j = 0; j < w->ny; ++j) {
        const double len = w->dy_frac[j] * lrow;
        double u0 = s, u1 = s + len;
        for (t = 0; t < w->nt; ++t) {
            const double v0 = t * bin, v1 = (t + 1) * bin;
            /* the arc may wrap past angle 360 once (len <= c) */
            frac[(size_t)j * (size_t)w->nt + (size_t)t] =
                (overlap_len(u0, u1, v0, v1) + overlap_len(u0 - c, u1 - c, v0, v1)) / bin;
        }
        s = fmod(u1, c);
    }
}

/* Travel sub-sweeps of the step from crank angle th0 to th1 (deg, 0 < th1 - th0 <= 180): split at
 * the dead centre inside it. */
static int step_sweeps(const rs_config_t *cfg, double th0, double th, double xlo[2], double xhi[2])
{
    rw_kin_f64_t k0, k1, kd;
    const double dc = 180.0 * ceil(th0 / 180.0 + 1e-12);
    (void)rw_kin_eval_f64(cfg->stroke_m, cfg->rod_m, cfg->speed_rpm, th0, &k0);
    (void)rw_kin_eval_f64(cfg->stroke_m, cfg->rod_m, cfg->speed_rpm, th, &k1);
    if (dc > th0 + 1e-9 && dc < th - 1e-9) {
        (void)rw_kin_eval_f64(cfg->stroke_m, cfg->rod_m, cfg->speed_rpm, dc, &kd);
        xlo[0] = fmin(k0.x_m, kd.x_m);
        xhi[0] = fmax(k0.x_m, kd.x_m);
        xlo[1] = fmin(kd.x_m, k1.x_m);
        xhi[1] = fmax(kd.x_m, k1.x_m);
        return 2;
    }
    xlo[0] = fmin(k0.x_m, k1.x_m);
    xhi[0] = fmax(k0.x_m, k1.x_m);
    return 1;
}

/* the scratch of one cycle or step: liner rows [ny][nz], angle fractions [ny][nt], a field [ny][nx];
 * 0, or -1 with nothing allocated */
static int scratch_alloc(const rs_wear_t *w, double **rowacc, double **frac, double **pstep)
{
    *rowacc = calloc((size_t)w->ny * (size_t)w->nz, sizeof(double));
    *frac = calloc((size_t)w->ny * (size_t)w->nt, sizeof(double));
    *pstep = calloc((size_t)w->nx * (size_t)w->ny, sizeof(double));
    if (*rowacc == NULL || *frac == NULL || *pstep == NULL) {
        free(*rowacc);
        free(*frac);
        free(*pstep);
        return -1;
    }
    return 0;
}

/* One step of ring r with the step's asperity field pstep [ny][nx] over the sweep th0 -> th1:
 * ring face wear (times n_cycles), the liner rows rowacc[ny][nz] += p overlap / dz; returns the
 * step's sum of p x cell area x sliding [N m] and its sliding distance in *s_out. */
static double ring_step(rs_wear_t *w, const rs_config_t *cfg, int r, const double *pstep, double th0, double th1,
                        double n_cycles, double kappa, double *rowacc, double *s_out)
{
    const rs_ring_t *rc = &cfg->ring[r];
    const double b = rc->axial_height_m, lrow = RS_PI * cfg->bore_m - rc->gap_width_m;
    const double kr = kappa / (3.0 * rc->yield_pa), half = 0.5 / w->nx;
    double xlo[2], xhi[2], s_step = 0.0, wa_s = 0.0;
    const int nsw = step_sweeps(cfg, th0, th1, xlo, xhi);
    int q, i, j;
    for (q = 0; q < nsw; ++q) {
        s_step += xhi[q] - xlo[q];
    }
    for (j = 0; j < w->ny; ++j) {
        const double area = b / w->nx * w->dy_frac[j] * lrow;
        for (i = 0; i < w->nx; ++i) {
            const double p = pstep[(size_t)j * (size_t)w->nx + (size_t)i];
            const double za = rc->position_m + (w->x_frac[i] - half + 0.5) * b;
            const double zb = rc->position_m + (w->x_frac[i] + half + 0.5) * b;
            if (!(p > 0.0)) {
                continue;
            }
            w->ring_wear_m[r][(size_t)j * (size_t)w->nx + (size_t)i] += n_cycles * kr * p * s_step;
            wa_s += p * area * s_step;
            for (q = 0; q < nsw; ++q) {
                int iz0 = (int)floor((za + xlo[q]) / w->dz_m), iz1 = (int)floor((zb + xhi[q]) / w->dz_m), iz;
                if (iz0 < 0) iz0 = 0;
                if (iz1 > w->nz - 1) iz1 = w->nz - 1;
                for (iz = iz0; iz <= iz1; ++iz) {
                    const double ov = rs_wear_overlap_m2(iz * w->dz_m, (iz + 1) * w->dz_m, za, zb, xlo[q], xhi[q]);
                    rowacc[(size_t)j * (size_t)w->nz + (size_t)iz] += p * ov / w->dz_m;
                }
            }
        }
    }
    *s_out = s_step;
    return wa_s;
}

/* Liner rows of ring r -> its angle bins (frac from row_angle_fracs), times n_cycles k_liner. */
static void rows_to_bins(rs_wear_t *w, int r, const double *rowacc, const double *frac, double scale)
{
    int j, t, iz;
    for (j = 0; j < w->ny; ++j) {
        for (t = 0; t < w->nt; ++t) {
            const double f = frac[(size_t)j * (size_t)w->nt + (size_t)t];
            double *lw = &w->liner_wear_m[r][(size_t)t * (size_t)w->nz];
            if (f <= 0.0) {
                continue;
            }
            for (iz = 0; iz < w->nz; ++iz) {
                lw[iz] += scale * f * rowacc[(size_t)j * (size_t)w->nz + (size_t)iz];
            }
        }
    }
}

rs_status_t rs_wear_add_cycle(rs_wear_t *w, const rs_config_t *cfg, const rs_cycle_res_t *res, double kappa,
                              double n_cycles, rs_err_t *err)
{
    const size_t ncell = (size_t)w->nx * (size_t)w->ny;
    const double step = (res->n > 0) ? 720.0 / (double)res->n : 0.0;
    double *rowacc, *frac, *pstep;
    int r;
    size_t k;
    if (res->nx != w->nx || res->ny != w->ny || res->rings != w->rings || res->n < 2 || !(kappa >= 0.0) ||
        !(n_cycles >= 0.0) || !(cfg->liner_yield_pa > 0.0)) {
        return rs_fail(err, RS_E_ARG, "wear: cycle result does not match the wear grid, or bad kappa/cycles");
    }
    for (r = 0; r < w->rings; ++r) {
        if (res->p_asp_pa[r] == NULL || !(cfg->ring[r].yield_pa > 0.0)) {
            return rs_fail(err, RS_E_ARG, "wear: ring %d has no asperity pressure fields (keep_p_asp) or yield", r + 1);
        }
    }
    if (scratch_alloc(w, &rowacc, &frac, &pstep) != 0) {
        return rs_fail(err, RS_E_MEM, "wear: out of memory");
    }
    for (r = 0; r < w->rings; ++r) {
        const double kl = kappa / (3.0 * cfg->liner_yield_pa), kr = kappa / (3.0 * cfg->ring[r].yield_pa);
        double wa_s = 0.0; /* sum p * cell area * sliding */
        memset(rowacc, 0, (size_t)w->ny * (size_t)w->nz * sizeof(double));
        row_angle_fracs(w, cfg, r, frac);
        for (k = 0; k < res->n; ++k) {
            const double *p1 = &res->p_asp_pa[r][k * ncell];
            const double *p0 = &res->p_asp_pa[r][((k + res->n - 1) % res->n) * ncell];
            double s_step;
            size_t c;
            for (c = 0; c < ncell; ++c) {
                pstep[c] = 0.5 * (p0[c] + p1[c]); /* trapezoidal in time */
            }
            wa_s += ring_step(w, cfg, r, pstep, res->crank_deg[k] - step, res->crank_deg[k], n_cycles, kappa, rowacc,
                              &s_step);
            if (r == 0) {
                w->sliding_m += n_cycles * s_step;
            }
        }
        rows_to_bins(w, r, rowacc, frac, n_cycles * kl);
        w->liner_volume_m3[r] += n_cycles * kl * wa_s;
        w->ring_volume_m3[r] += n_cycles * kr * wa_s;
    }
    w->cycles += n_cycles;
    free(rowacc);
    free(frac);
    free(pstep);
    return RS_OK;
}

rs_status_t rs_wear_add_step(rs_wear_t *w, const rs_config_t *cfg, int ring, const double *p0_pa,
                             const double *p1_pa, double th0_deg, double th1_deg, double kappa, rs_err_t *err)
{
    const size_t ncell = (size_t)w->nx * (size_t)w->ny;
    double *rowacc, *frac, *pstep, s_step, wa_s;
    size_t c;
    if (ring < 0 || ring >= w->rings || !(th1_deg - th0_deg > 0.0 && th1_deg - th0_deg <= 180.0) ||
        !(kappa >= 0.0) || !(cfg->liner_yield_pa > 0.0) || !(cfg->ring[ring].yield_pa > 0.0)) {
        return rs_fail(err, RS_E_ARG, "wear: bad step (ring, 0 < th1 - th0 <= 180 deg, kappa, yield)");
    }
    if (scratch_alloc(w, &rowacc, &frac, &pstep) != 0) {
        return rs_fail(err, RS_E_MEM, "wear: out of memory");
    }
    for (c = 0; c < ncell; ++c) {
        pstep[c] = 0.5 * (p0_pa[c] + p1_pa[c]);
    }
    row_angle_fracs(w, cfg, ring, frac);
    wa_s = ring_step(w, cfg, ring, pstep, th0_deg, th1_deg, 1.0, kappa, rowacc, &s_step);
    rows_to_bins(w, ring, rowacc, frac, kappa / (3.0 * cfg->liner_yield_pa));
    w->liner_volume_m3[ring] += kappa / (3.0 * cfg->liner_yield_pa) * wa_s;
    w->ring_volume_m3[ring] += kappa / (3.0 * cfg->ring[ring].yield_pa) * wa_s;
    free(rowacc);
    free(frac);
    free(pstep);
    return RS_OK;
}

rs_status_t rs_wear_add(rs_wear_t *a, const rs_wear_t *b)
{
    int r;
    size_t c;
    if (a->rings != b->rings || a->nx != b->nx || a->ny != b->ny || a->nz != b->nz || a->nt != b->nt ||
        a->dz_m != b->dz_m) {
        return RS_E_ARG;
    }
    for (r = 0; r < a->rings; ++r) {
        for (c = 0; c < (size_t)a->nx * (size_t)a->ny; ++c) {
            a->ring_wear_m[r][c] += b->ring_wear_m[r][c];
        }
        for (c = 0; c < (size_t)a->nz * (size_t)a->nt; ++c) {
            a->liner_wear_m[r][c] += b->liner_wear_m[r][c];
        }
        a->liner_volume_m3[r] += b->liner_volume_m3[r];
        a->ring_volume_m3[r] += b->ring_volume_m3[r];
    }
    a->sliding_m += b->sliding_m;
    a->cycles += b->cycles;
    return RS_OK;
}

double rs_wear_liner_m(const rs_wear_t *w, int ring, int iz, int it)
{
    const size_t c = (size_t)it * (size_t)w->nz + (size_t)iz;
    double s = 0.0;
    int r;
    if (ring >= 0) {
        return w->liner_wear_m[ring][c];
    }
    for (r = 0; r < w->rings; ++r) {
        s += w->liner_wear_m[r][c];
    }
    return s;
}

static double mean_bin(const rs_wear_t *w, int ring, int iz)
{
    double s = 0.0;
    int t;
    for (t = 0; t < w->nt; ++t) {
        s += rs_wear_liner_m(w, ring, iz, t);
    }
    return s / w->nt;
}

double rs_wear_liner_mean_at_m(const rs_wear_t *w, int ring, double depth_m)
{
    const double u = depth_m / w->dz_m - 0.5;
    int iz = (int)floor(u);
    double f;
    if (iz < 0) {
        return mean_bin(w, ring, 0);
    }
    if (iz >= w->nz - 1) {
        return mean_bin(w, ring, w->nz - 1);
    }
    f = u - iz;
    return (1.0 - f) * mean_bin(w, ring, iz) + f * mean_bin(w, ring, iz + 1);
}

double rs_wear_liner_max_m(const rs_wear_t *w, double *depth_m, double *theta_deg)
{
    double m = -1.0;
    int iz, t, bz = 0, bt = 0;
    for (t = 0; t < w->nt; ++t) {
        for (iz = 0; iz < w->nz; ++iz) {
            const double v = rs_wear_liner_m(w, -1, iz, t);
            if (v > m) {
                m = v;
                bz = iz;
                bt = t;
            }
        }
    }
    if (depth_m != NULL) {
        *depth_m = rs_wear_depth_m(w, bz);
    }
    if (theta_deg != NULL) {
        *theta_deg = rs_wear_theta_deg(w, bt);
    }
    return m;
}

double rs_wear_liner_grid_volume_m3(const rs_wear_t *w, const rs_config_t *cfg, int ring)
{
    const double area = w->dz_m * RS_PI * cfg->bore_m / w->nt;
    double s = 0.0;
    int iz, t;
    for (t = 0; t < w->nt; ++t) {
        for (iz = 0; iz < w->nz; ++iz) {
            s += rs_wear_liner_m(w, ring, iz, t);
        }
    }
    return s * area;
}

double rs_wear_depth_m(const rs_wear_t *w, int iz) { return (iz + 0.5) * w->dz_m; }

double rs_wear_theta_deg(const rs_wear_t *w, int it) { return (it + 0.5) * 360.0 / w->nt; }
