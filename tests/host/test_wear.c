/*
 * Adhesive wear (host_sim/solver/cycle/rs_wear): the study's Eq. 19 on synthetic cycles
 * whose asperity pressure is known, so every expectation is a hand value or
 * an independent quadrature:
 *   - a constant asperity pressure over a known sliding distance gives the
 *     Archard wear exactly (ring face and liner);
 *   - a face segment sweeping a depth bin partially is credited in
 *     proportion to the overlap (closed form vs brute-force quadrature);
 *   - the liner wear volume on the grid equals the sum of the per-ring
 *     Archard volumes, and the per-ring columns sum to the total;
 *   - the bore under a ring's gap receives no wear from that ring;
 *   - the cold-start stage model (rs_wear_cli.h) is monotone and warm at t -> inf.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_config.h"
#include "rs_cycle.h"
#include "rs_wear.h"
#include "rs_wear_cli.h"
#include "rw_kin.h"
#include "rw_test.h"

static void out(const char *s) { fputs(s, stdout); }

static rs_config_t g_cfg;
static int g_have_cfg;

static const char *engine_path(void)
{
    static char p[4096];
    const char *d = getenv("RW_SRCDIR");
    snprintf(p, sizeof p, "%s/host_sim/engines/study_5ring.ini", d != NULL ? d : ".");
    return p;
}

/* a synthetic reported cycle: n steps of 720/n deg, nx x ny cells, p(ring, k, cell) from fn */
typedef double (*p_fn)(int ring, size_t k, int i, int j);

static int make_res(rs_cycle_res_t *res, int rings, size_t n, int nx, int ny, p_fn fn)
{
    int r, i, j;
    size_t k;
    memset(res, 0, sizeof *res);
    res->rings = rings;
    res->n = n;
    res->nx = nx;
    res->ny = ny;
    res->crank_deg = calloc(n, sizeof(double));
    res->x_frac = calloc((size_t)nx, sizeof(double));
    res->dy_frac = calloc((size_t)ny, sizeof(double));
    if (res->crank_deg == NULL || res->x_frac == NULL || res->dy_frac == NULL) {
        return -1;
    }
    for (k = 0; k < n; ++k) {
        res->crank_deg[k] = (double)(k + 1) * 720.0 / (double)n;
    }
    for (i = 0; i < nx; ++i) {
        res->x_frac[i] = (i + 0.5) / nx - 0.5;
    }
    {
        /* graded rows (sum 1), finer at the gap ends like the film mesh */
        double s = 0.0;
        for (j = 0; j < ny; ++j) {
            res->dy_frac[j] = 1.0 + 3.0 * fabs((j + 0.5) / ny - 0.5);
            s += res->dy_frac[j];
        }
        for (j = 0; j < ny; ++j) {
            res->dy_frac[j] /= s;
        }
    }
    for (r = 0; r < rings; ++r) {
        res->p_asp_pa[r] = calloc(n * (size_t)nx * (size_t)ny, sizeof(double));
        if (res->p_asp_pa[r] == NULL) {
            return -1;
        }
        for (k = 0; k < n; ++k) {
            for (j = 0; j < ny; ++j) {
                for (i = 0; i < nx; ++i) {
                    res->p_asp_pa[r][(k * (size_t)ny + (size_t)j) * (size_t)nx + (size_t)i] = fn(r, k, i, j);
                }
            }
        }
    }
    return 0;
}

static double p_const(int ring, size_t k, int i, int j)
{
    (void)k;
    (void)i;
    (void)j;
    return 1e6 * (ring + 1); /* 1, 2, ... MPa */
}

/* deterministic "random" positive field with zeros */
static double p_rand(int ring, size_t k, int i, int j)
{
    unsigned h = (unsigned)(ring * 7919 + (int)k * 104729 + i * 1299709 + j * 15485863);
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    return (h % 5u == 0u) ? 0.0 : 1e5 * (double)(h % 1000u);
}

static void test_archard_law(void)
{
    /* Eq. 19: dh/ds = kappa p / (3 sigma_s): 1e-6 x 1 MPa x 2 m / (3 x 250 MPa) */
    RW_CHECK_NEAR(rs_wear_archard_depth_m(1e-6, 250e6, 1e6, 2.0), 1e-6 * 1e6 * 2.0 / 750e6, 0.0, 1e-15);
    RW_CHECK(rs_wear_archard_depth_m(1e-6, 250e6, 0.0, 2.0) == 0.0);
}

/* constant p on every cell over whole cycles: the ring face slides 4 strokes per cycle */
static void test_constant_pressure_exact(void)
{
    rs_cycle_res_t res;
    rs_wear_t w;
    rs_err_t err;
    const double kappa = 2e-7, ncyc = 1000.0, s_cycle = 4.0 * g_cfg.stroke_m;
    int r;
    if (!g_have_cfg) {
        RW_CHECK(0);
        return;
    }
    RW_CHECK(make_res(&res, g_cfg.rings, 720, 8, 1, p_const) == 0);
    RW_CHECK(rs_wear_init(&w, &g_cfg, &res, 1e-3, 36, &err) == RS_OK);
    RW_CHECK(rs_wear_add_cycle(&w, &g_cfg, &res, kappa, ncyc, &err) == RS_OK);
    RW_CHECK_NEAR(w.sliding_m, ncyc * s_cycle, 0.0, 1e-12);
    for (r = 0; r < g_cfg.rings; ++r) {
        const double p = 1e6 * (r + 1);
        const double want_ring = rs_wear_archard_depth_m(kappa, g_cfg.ring[r].yield_pa, p, ncyc * s_cycle);
        const double area = g_cfg.ring[r].axial_height_m * (3.14159265358979323846 * g_cfg.bore_m - g_cfg.ring[r].gap_width_m);
        int i;
        for (i = 0; i < w.nx; ++i) {
            RW_CHECK_NEAR(w.ring_wear_m[r][i], want_ring, 0.0, 1e-12);
        }
        RW_CHECK_NEAR(w.liner_volume_m3[r],
                      rs_wear_archard_depth_m(kappa, g_cfg.liner_yield_pa, p, ncyc * s_cycle) * area, 0.0, 1e-12);
        {
            /* a liner depth that every part of the face passes once per stroke (4 per cycle), far from
             * both reversal zones: wear = K p 4 B per cycle */
            const double z = g_cfg.ring[r].position_m + 0.5 * g_cfg.stroke_m;
            const double want_liner = rs_wear_archard_depth_m(kappa, g_cfg.liner_yield_pa, p,
                                                              ncyc * 4.0 * g_cfg.ring[r].axial_height_m);
            const int iz = (int)floor(z / w.dz_m);
            /* angle bin 9 (90..100 deg) holds no ring gap (gaps at 0, 180, 0, 180, 90 deg: ring 5's
             * gap is at 90 deg, so take bin 27, 270..280 deg) */
            RW_CHECK_NEAR(rs_wear_liner_m(&w, r, iz, 27), want_liner, 0.0, 1e-9);
        }
    }
    rs_wear_free(&w);
    rs_cycle_res_free(&res);
}

/* brute force: midpoint rule over z of the measure |[z-b, z-a] ∩ [xlo, xhi]| */
static double overlap_brute(double z0, double z1, double a, double b, double xlo, double xhi)
{
    const int n = 200000;
    double s = 0.0;
    int q;
    for (q = 0; q < n; ++q) {
        const double z = z0 + (q + 0.5) * (z1 - z0) / n;
        const double d = fmin(z - a, xhi) - fmax(z - b, xlo);
        s += d > 0.0 ? d : 0.0;
    }
    return s * (z1 - z0) / n;
}

static void test_partial_bin_overlap(void)
{
    /* hand value: segment [0, 1], travel [0, 2]: trapezoid 0..3; over [0.5, 1.5]: 0.375 + 0.5 */
    RW_CHECK_NEAR(rs_wear_overlap_m2(0.5, 1.5, 0.0, 1.0, 0.0, 2.0), 0.875, 0.0, 1e-14);
    /* a bin wholly covered: (b - a)(x_hi - x_lo) */
    RW_CHECK_NEAR(rs_wear_overlap_m2(0.010, 0.011, 0.0102, 0.0106, 0.0, 0.0003), 0.0004 * 0.0003, 0.0, 1e-10);
    /* nothing outside the swept region, nothing without travel */
    RW_CHECK(rs_wear_overlap_m2(0.0, 0.010, 0.0102, 0.0106, 0.0, 0.0003) == 0.0);
    RW_CHECK(rs_wear_overlap_m2(0.0, 1.0, 0.2, 0.3, 0.1, 0.1) == 0.0);
    {
        /* partial sweeps of a 1 mm bin vs quadrature, the ring cell 55 um, travel 0.01..3 mm */
        const double cases[][6] = {
            {0.100, 0.101, 0.10080, 0.10086, 0.0, 0.00040},  /* enters the next bin */
            {0.100, 0.101, 0.09950, 0.09956, 0.0002, 0.0009}, /* enters from the bin above */
            {0.100, 0.101, 0.09900, 0.09906, 0.0, 0.0030},   /* sweeps across the whole bin */
            {0.100, 0.101, 0.10010, 0.10016, 0.0, 0.00001},  /* tiny travel inside */
            {0.100, 0.101, 0.10095, 0.10101, 0.0, 0.00002},  /* straddles the bin edge */
        };
        size_t c;
        for (c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
            const double *v = cases[c];
            const double got = rs_wear_overlap_m2(v[0], v[1], v[2], v[3], v[4], v[5]);
            const double want = overlap_brute(v[0], v[1], v[2], v[3], v[4], v[5]);
            RW_CHECK_NEAR(got, want, 1e-18, 1e-6);
        }
    }
    {
        /* the bins of a sweep add up to (b - a)(x_hi - x_lo): nothing lost at bin edges */
        const double a = 0.03012, b = 0.03067, xlo = 0.0011, xhi = 0.0047, dz = 1e-3;
        double s = 0.0;
        int iz;
        for (iz = 0; iz < 60; ++iz) {
            s += rs_wear_overlap_m2(iz * dz, (iz + 1) * dz, a, b, xlo, xhi);
        }
        RW_CHECK_NEAR(s, (b - a) * (xhi - xlo), 0.0, 1e-12);
    }
}

static void test_volume_conservation(void)
{
    int ny;
    if (!g_have_cfg) {
        RW_CHECK(0);
        return;
    }
    for (ny = 1; ny <= 6; ny += 5) {
        rs_cycle_res_t res;
        rs_wear_t w;
        rs_err_t err;
        double vsum = 0.0, vgrid, maxdiff = 0.0;
        int r, iz, t;
        RW_CHECK(make_res(&res, g_cfg.rings, 240, 10, ny, p_rand) == 0); /* 3 deg steps */
        RW_CHECK(rs_wear_init(&w, &g_cfg, &res, 1e-3, 72, &err) == RS_OK);
        RW_CHECK(rs_wear_add_cycle(&w, &g_cfg, &res, 3e-7, 1e4, &err) == RS_OK);
        for (r = 0; r < w.rings; ++r) {
            const double vr = rs_wear_liner_grid_volume_m3(&w, &g_cfg, r);
            RW_CHECK(w.liner_volume_m3[r] > 0.0);
            RW_CHECK_NEAR(vr, w.liner_volume_m3[r], 0.0, 1e-12);
            vsum += w.liner_volume_m3[r];
        }
        vgrid = rs_wear_liner_grid_volume_m3(&w, &g_cfg, -1);
        RW_CHECK_NEAR(vgrid, vsum, 0.0, 1e-12);
        rw_test_note(ny == 1 ? "liner grid volume / sum of ring Archard volumes - 1, ny 1"
                             : "liner grid volume / sum of ring Archard volumes - 1, ny 6",
                     vgrid / vsum - 1.0);
        for (t = 0; t < w.nt; ++t) {
            for (iz = 0; iz < w.nz; ++iz) {
                double s = 0.0;
                for (r = 0; r < w.rings; ++r) {
                    s += rs_wear_liner_m(&w, r, iz, t);
                }
                maxdiff = fmax(maxdiff, fabs(s - rs_wear_liner_m(&w, -1, iz, t)));
            }
        }
        RW_CHECK(maxdiff == 0.0);
        rs_wear_free(&w);
        rs_cycle_res_free(&res);
    }
}

/* the bore under ring 1's gap (2.4 mm at bore angle 0) gets no wear from ring 1 */
static void test_gap_leaves_no_wear(void)
{
    rs_cycle_res_t res;
    rs_wear_t w;
    rs_err_t err;
    const int nt = 3600; /* 0.1 deg = 0.244 mm of bore */
    const double gap_deg = g_cfg.ring[0].gap_width_m / (3.14159265358979323846 * g_cfg.bore_m) * 360.0;
    const int iz = (int)floor((g_cfg.ring[0].position_m + 0.5 * g_cfg.stroke_m) / 1e-3);
    int t, n_zero = 0, bad = 0;
    double ref;
    if (!g_have_cfg) {
        RW_CHECK(0);
        return;
    }
    RW_CHECK(make_res(&res, g_cfg.rings, 360, 8, 1, p_const) == 0);
    RW_CHECK(rs_wear_init(&w, &g_cfg, &res, 1e-3, nt, &err) == RS_OK);
    RW_CHECK(rs_wear_add_cycle(&w, &g_cfg, &res, 1e-7, 1.0, &err) == RS_OK);
    ref = rs_wear_liner_m(&w, 0, iz, nt / 2);
    RW_CHECK(ref > 0.0);
    for (t = 0; t < nt; ++t) {
        const double th = rs_wear_theta_deg(&w, t);
        const double from_gap = fmin(th, 360.0 - th); /* gap centred at 0 deg */
        const double v = rs_wear_liner_m(&w, 0, iz, t);
        if (from_gap < 0.5 * gap_deg - 0.1) {
            n_zero += (v == 0.0);
            bad += (v != 0.0);
        } else if (from_gap > 0.5 * gap_deg + 0.1) {
            bad += (fabs(v - ref) > 1e-12 * ref);
        } else {
            bad += !(v >= 0.0 && v <= ref * (1.0 + 1e-12)); /* partly covered bin */
        }
    }
    rw_test_note("ring 1: angle bins wholly under the gap, zero wear", n_zero);
    RW_CHECK(n_zero >= 6); /* 0.98 deg gap: 8 bins of 0.1 deg wholly inside */
    RW_CHECK(bad == 0);
    /* ring 2's gap is at 180 deg: ring 2 wears angle 0, not 180 */
    RW_CHECK(rs_wear_liner_m(&w, 1, iz, 0) > 0.0);
    RW_CHECK(rs_wear_liner_m(&w, 1, iz, nt / 2) == 0.0 && rs_wear_liner_m(&w, 1, iz, nt / 2 - 1) == 0.0);
    rs_wear_free(&w);
    rs_cycle_res_free(&res);
}

static void test_bad_inputs_refused(void)
{
    rs_cycle_res_t res;
    rs_wear_t w;
    rs_err_t err;
    if (!g_have_cfg) {
        RW_CHECK(0);
        return;
    }
    RW_CHECK(make_res(&res, g_cfg.rings, 72, 4, 1, p_const) == 0);
    RW_CHECK(rs_wear_init(&w, &g_cfg, &res, 0.0, 36, &err) == RS_E_ARG);
    RW_CHECK(rs_wear_init(&w, &g_cfg, &res, 1e-3, 0, &err) == RS_E_ARG);
    RW_CHECK(rs_wear_init(&w, &g_cfg, &res, 1e-3, 36, &err) == RS_OK);
    RW_CHECK(rs_wear_add_cycle(&w, &g_cfg, &res, -1.0, 1.0, &err) == RS_E_ARG);
    free(res.p_asp_pa[2]);
    res.p_asp_pa[2] = NULL; /* fields not kept */
    RW_CHECK(rs_wear_add_cycle(&w, &g_cfg, &res, 1e-7, 1.0, &err) == RS_E_ARG);
    RW_CHECK(strstr(err.msg, "ring 3") != NULL);
    rs_wear_free(&w);
    rs_cycle_res_free(&res);
}

static void test_cold_start_stages(void)
{
    rs_wear_cold_t c;
    rs_cycle_opt_t o;
    double t0, t1, prev_t = 0.0, prev_f = 0.0;
    int s;
    rs_wear_cold_default(&c);
    for (s = 0; s < c.stages; ++s) {
        double tt;
        rs_cycle_opt_default(&o);
        rs_wear_cold_stage(&c, s, &o, &t0, &t1);
        tt = o.t_liner_offset_k + o.t_liner_scale * 453.15; /* the warm top temperature */
        RW_CHECK(o.cav == RS_CAV_JFO);
        RW_CHECK(o.fill_in > prev_f && o.fill_in < 1.0 && o.fill_in > c.fill_0);
        RW_CHECK(tt > prev_t && tt > c.t_ambient_k && tt < 453.15);
        RW_CHECK_NEAR(t1 - t0, c.duration_s / c.stages, 0.0, 1e-12);
        prev_t = tt;
        prev_f = o.fill_in;
    }
    /* a start long past every time constant ends warm and flooded */
    c.duration_s = 1e6;
    c.stages = 2;
    rs_wear_cold_stage(&c, 1, &o, &t0, &t1);
    RW_CHECK_NEAR(o.t_liner_scale, 1.0, 1e-12, 0.0);
    RW_CHECK_NEAR(o.t_liner_offset_k, 0.0, 1e-9, 0.0);
    RW_CHECK_NEAR(o.fill_in, 1.0, 1e-12, 0.0);
    /* at t -> 0 the liner is at ambient: the first stage of a very short start */
    c.duration_s = 1e-6;
    c.stages = 1;
    rs_wear_cold_stage(&c, 0, &o, &t0, &t1);
    RW_CHECK_NEAR(o.t_liner_offset_k + o.t_liner_scale * 453.15, c.t_ambient_k, 1e-6, 0.0);
    RW_CHECK_NEAR(o.fill_in, c.fill_0, 1e-6, 0.0);
}

int main(void)
{
    rs_err_t err;
    rw_test_begin(out, "wear (host_sim/solver/cycle/rs_wear)");
    g_have_cfg = rs_config_load(engine_path(), &g_cfg, &err) == RS_OK;
    if (!g_have_cfg) {
        fprintf(stdout, "  config: %s\n", err.msg);
    }
    RW_RUN(test_archard_law);
    RW_RUN(test_constant_pressure_exact);
    RW_RUN(test_partial_bin_overlap);
    RW_RUN(test_volume_conservation);
    RW_RUN(test_gap_leaves_no_wear);
    RW_RUN(test_bad_inputs_refused);
    RW_RUN(test_cold_start_stages);
    return rw_test_end();
}
