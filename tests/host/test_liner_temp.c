/* Tests of host_sim/solver/cycle/rs_liner_temp (liner temperature from coolant, oil, load and
 * speed): the wall conduction against its closed form, Woschni's coefficient against the published
 * constants, monotonicity in load and in coolant / oil temperature, the one calibration of the
 * study engine, and the error of the estimator's reduced form (docs/THERMAL.md).
 * Run: build/tests/test_liner_temp (from the repository root; RW_SRCDIR overrides the location of
 * host_sim/engines). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rw_test.h"
#include "rs_config.h"
#include "rs_liner_temp.h"

static void out(const char *s)
{
    fputs(s, stdout);
}

static rs_config_t g_cfg;
static int g_cfg_ok;

static int load_study(void)
{
    char path[1024];
    const char *s = getenv("RW_SRCDIR");
    rs_err_t err;
    snprintf(path, sizeof path, "%s/host_sim/engines/study_5ring.ini", s != NULL ? s : ".");
    if (rs_config_load(path, &g_cfg, &err) != RS_OK) {
        rw_test_puts(err.msg);
        rw_test_puts("\n");
        return 0;
    }
    return 1;
}

/* A gas side with the same mean coefficient and gas temperature at every depth. */
static void uniform_gas(const rs_config_t *cfg, double hm, double tge, rs_lt_gas_t *g)
{
    int i;
    memset(g, 0, sizeof *g);
    g->n_z = RS_LT_NZ;
    g->dz_m = cfg->liner_length_m / (RS_LT_NZ - 1);
    for (i = 0; i < RS_LT_NZ; ++i) {
        g->h_mean_wpm2k[i] = hm;
        g->t_gas_eff_k[i] = tge;
    }
}

/* Uniform flux through a plane wall: q = (T_ge - T_c) / (1/h_g + t/k + 1/h_c) and the running
 * surface T_w = T_c + q (1/h_c + t/k) exactly (series resistances, Incropera and DeWitt ch. 3);
 * with or without axial conduction (a uniform field has no axial gradient). */
static void test_wall_uniform_flux(void)
{
    rs_config_t c = g_cfg;
    rs_lt_gas_t g;
    rs_lt_res_t r;
    rs_lt_opt_t o;
    rs_err_t err;
    const double hg = 700.0, tge = 900.0, tc = 350.0;
    double q, tw;
    int ax, i;
    c.lh_jacket_bottom_m = c.liner_length_m; /* coolant everywhere */
    q = (tge - tc) / (1.0 / hg + c.lh_wall_thickness_m / c.lh_conductivity_wpmk + 1.0 / c.lh_h_coolant_wpm2k);
    tw = tc + q * (1.0 / c.lh_h_coolant_wpm2k + c.lh_wall_thickness_m / c.lh_conductivity_wpmk);
    uniform_gas(&c, hg, tge, &g);
    for (ax = 0; ax < 2; ++ax) {
        o.axial = ax;
        RW_CHECK(rs_lt_wall(&c, &g, tc, 300.0, &o, &r, &err) == RS_OK);
        for (i = 0; i < RS_LT_NZ; i += 20) {
            RW_CHECK_NEAR(r.t_wall_k[i], tw, 0.0, 1e-9);
            RW_CHECK_NEAR(r.q_wpm2[i], q, 0.0, 1e-9);
        }
    }
    /* no gas: the wall takes the coolant above the jacket bottom and the oil far below it */
    uniform_gas(&c, 0.0, 0.0, &g);
    c = g_cfg;
    o.axial = 0;
    RW_CHECK(rs_lt_wall(&c, &g, 360.0, 330.0, &o, &r, &err) == RS_OK);
    RW_CHECK_NEAR(r.t_wall_k[0], 360.0, 0.0, 1e-12);
    RW_CHECK_NEAR(r.t_wall_k[RS_LT_NZ - 1], 330.0, 0.0, 1e-12);
    rw_test_note("uniform-flux wall T_w [K]", tw);
}

/* Axial conduction across the jacket bottom: a fin of length sqrt(k t / G) (Incropera and DeWitt,
 * 3.6): the step from the coolant to the oil is smoothed over a few fin lengths on either side. */
static void test_wall_fin(void)
{
    rs_config_t c = g_cfg;
    rs_lt_gas_t g;
    rs_lt_res_t r;
    rs_lt_opt_t o = {1};
    rs_err_t err;
    const double g_oil = 1.0 / (0.5 * c.lh_wall_thickness_m / c.lh_conductivity_wpmk + 1.0 / c.lh_h_oil_wpm2k);
    const double l_fin = sqrt(c.lh_conductivity_wpmk * c.lh_wall_thickness_m / g_oil);
    const double zb = c.lh_jacket_bottom_m;
    uniform_gas(&c, 0.0, 0.0, &g);
    RW_CHECK(rs_lt_wall(&c, &g, 360.0, 330.0, &o, &r, &err) == RS_OK);
    /* between the two sink temperatures, monotone, and back to the oil within ~6 fin lengths */
    RW_CHECK(rs_lt_at(&r, zb) < 360.0 && rs_lt_at(&r, zb) > 330.0);
    RW_CHECK(rs_lt_at(&r, zb + l_fin) > 330.0 + 0.05 * 30.0);
    RW_CHECK_NEAR(rs_lt_at(&r, zb + 6.0 * l_fin), 330.0, 0.5, 0.0);
    rw_test_note("fin length below the jacket [m]", l_fin);
}

/* Woschni's correlation in Heywood's SI form, Eq. 12.19: h = 3.26 B^-0.2 p^0.8 T^-0.55 w^0.8 with p
 * in kPa.  The constant at unit arguments; in bar the same law has the constant 3.26 x 100^0.8 =
 * 129.8, Woschni's published 130 (SAE 670931; the "130" of his bar form); the exponents by ratios. */
static void test_woschni_constants(void)
{
    const double h1 = rs_lt_woschni_wpm2k(1.0, 1e3, 1.0, 1.0);
    const double hb = rs_lt_woschni_wpm2k(1.0, 1e5, 1.0, 1.0); /* 1 bar */
    const double h = rs_lt_woschni_wpm2k(0.28, 10e6, 1500.0, 10.0);
    RW_CHECK_NEAR(h1, 3.26, 0.0, 1e-12);
    RW_CHECK_NEAR(hb, 130.0, 0.0, 2e-3);
    RW_CHECK_NEAR(rs_lt_woschni_wpm2k(0.28, 20e6, 1500.0, 10.0) / h, pow(2.0, 0.8), 0.0, 1e-12);
    RW_CHECK_NEAR(rs_lt_woschni_wpm2k(0.28, 10e6, 3000.0, 10.0) / h, pow(2.0, -0.55), 0.0, 1e-12);
    RW_CHECK_NEAR(rs_lt_woschni_wpm2k(0.56, 10e6, 1500.0, 10.0) / h, pow(2.0, -0.2), 0.0, 1e-12);
    RW_CHECK_NEAR(rs_lt_woschni_wpm2k(0.28, 10e6, 1500.0, 20.0) / h, pow(2.0, 0.8), 0.0, 1e-12);
    RW_CHECK(rs_lt_woschni_wpm2k(0.28, 0.0, 1500.0, 10.0) == 0.0);
    rw_test_note("Woschni h at B 0.28 m, 10 MPa, 1500 K, 10 m/s [W/m^2 K]", h);
}

/* The study engine's gas side is of the order Heywood gives for diesels (instantaneous peaks of a few
 * kW/m^2 K, 12.4): a loose plausibility bound, not a calibration. */
static void test_gas_side_magnitudes(void)
{
    rs_lt_gas_t g;
    rs_err_t err;
    RW_CHECK(rs_lt_gas(&g_cfg, 1.0, g_cfg.speed_rpm, &g, &err) == RS_OK);
    RW_CHECK(g.h_peak_wpm2k > 1e3 && g.h_peak_wpm2k < 2e4);
    RW_CHECK(g.t_gas_peak_k > 1200.0 && g.t_gas_peak_k < 2500.0);
    RW_CHECK_NEAR(g.p_max_pa, g_cfg.p_peak_pa, 0.0, 1e-6);
    /* never exposed below the stroke, exposed almost always at the top */
    RW_CHECK(g.h_mean_wpm2k[RS_LT_NZ - 1] == 0.0 && g.h_mean_wpm2k[0] > 0.9 * g.h_cycle_wpm2k);
    rw_test_note("rated peak h [W/m^2 K]", g.h_peak_wpm2k);
    rw_test_note("rated cycle-mean h [W/m^2 K]", g.h_cycle_wpm2k);
    rw_test_note("rated peak gas temperature [K]", g.t_gas_peak_k);
}

/* More load: hotter everywhere the gas reaches, never colder; warmer coolant or oil: warmer wall. */
static void test_monotone(void)
{
    static const double loads[] = {0.1, 0.25, 0.5, 0.75, 1.0, 1.1};
    rs_lt_res_t prev, r, rw;
    rs_err_t err;
    int j, i;
    memset(&prev, 0, sizeof prev);
    for (j = 0; j < 6; ++j) {
        rs_lt_state_t st = {loads[j], g_cfg.speed_rpm, g_cfg.lh_t_coolant_rated_k, g_cfg.lh_t_oil_rated_k};
        RW_CHECK(rs_liner_temp(&g_cfg, &st, NULL, &r, &err) == RS_OK);
        for (i = 0; j > 0 && i < RS_LT_NZ; ++i) {
            if (!(r.t_wall_k[i] >= prev.t_wall_k[i] - 1e-9)) {
                RW_CHECK(r.t_wall_k[i] >= prev.t_wall_k[i] - 1e-9);
                break;
            }
        }
        if (j > 0) {
            RW_CHECK(r.t_wall_k[0] > prev.t_wall_k[0] + 1.0);
        }
        prev = r;
    }
    {
        rs_lt_state_t st = {0.5, g_cfg.speed_rpm, 313.15, 313.15};
        RW_CHECK(rs_liner_temp(&g_cfg, &st, NULL, &r, &err) == RS_OK);
        st.t_coolant_k = 343.15;
        RW_CHECK(rs_liner_temp(&g_cfg, &st, NULL, &rw, &err) == RS_OK);
        for (i = 0; i < RS_LT_NZ; ++i) {
            RW_CHECK(rw.t_wall_k[i] >= r.t_wall_k[i]);
        }
        RW_CHECK(rw.t_wall_k[0] > r.t_wall_k[0] + 10.0);
        st.t_coolant_k = 313.15;
        st.t_oil_k = 343.15;
        RW_CHECK(rs_liner_temp(&g_cfg, &st, NULL, &rw, &err) == RS_OK);
        RW_CHECK(rw.t_wall_k[RS_LT_NZ - 1] > r.t_wall_k[RS_LT_NZ - 1] + 29.0);
        RW_CHECK(rw.t_wall_k[0] >= r.t_wall_k[0]);
    }
}

/* The one fitted constant reproduces itself, and the rated profile has the calibrated top-ring TDC
 * temperature, falls with depth over the stroke and sits near the oil below it (predictions). */
static void test_calibrated_rated(void)
{
    rs_lt_state_t st = {1.0, g_cfg.speed_rpm, g_cfg.lh_t_coolant_rated_k, g_cfg.lh_t_oil_rated_k};
    rs_lt_res_t r;
    rs_err_t err;
    double s = 0.0;
    const double z1 = rs_lt_calib_depth_m(&g_cfg);
    int i;
    RW_CHECK(rs_lt_fit_scale(&g_cfg, &s, &err) == RS_OK);
    RW_CHECK_NEAR(g_cfg.lh_woschni_scale, s, 0.0, 1e-3);
    RW_CHECK(rs_liner_temp(&g_cfg, &st, NULL, &r, &err) == RS_OK);
    RW_CHECK_NEAR(rs_lt_at(&r, z1), g_cfg.liner_t_top_k, 0.3, 0.0);
    for (i = 1; i * r.dz_m <= g_cfg.stroke_m; ++i) {
        if (!(r.t_wall_k[i] < r.t_wall_k[i - 1])) {
            RW_CHECK(r.t_wall_k[i] < r.t_wall_k[i - 1]);
            break;
        }
    }
    RW_CHECK_NEAR(r.t_wall_k[RS_LT_NZ - 1], g_cfg.lh_t_oil_rated_k, 1.0, 0.0);
    /* ring 1 hotter than ring 5 */
    RW_CHECK(r.t_ring_k[0] > r.t_ring_k[4]);
    rw_test_note("fitted woschni_scale", s);
    rw_test_note("rated T_w(0) [C]", r.t_wall_k[0] - 273.15);
    rw_test_note("rated T_w(ring 1 TDC) [C]", rs_lt_at(&r, z1) - 273.15);
    rw_test_note("rated T_w(0.15 m) [C]", rs_lt_at(&r, 0.15) - 273.15);
    rw_test_note("rated T_w(ring 5 BDC) [C]",
                 rs_lt_at(&r, g_cfg.ring[4].position_m + g_cfg.stroke_m) - 273.15);
    rw_test_note("rated ring 1 [C]", r.t_ring_k[0] - 273.15);
}

/* The reduced form: exact at its nodes (linear in T_c, T_o), and within its stated bound between
 * them over idle .. 110 % load, 500 .. 1050 rpm, coolant and oil from the ambient to the rated
 * values, at every depth a ring reaches. */
static void test_reduced_form(void)
{
    static rs_lt_table_t tab;
    rs_lt_table_err_t e;
    rs_lt_gas_t g;
    rs_lt_res_t r;
    rs_err_t err;
    const double z_max = g_cfg.ring[4].position_m + g_cfg.ring[4].axial_height_m + g_cfg.stroke_m;
    int k;
    RW_CHECK(rs_liner_temp_table_default(&g_cfg, &tab, &err) == RS_OK);
    /* node (speed 1, load 2) at cold fluids: exact at the depth nodes */
    RW_CHECK(rs_lt_gas(&g_cfg, tab.load[2], tab.speed_rpm[1], &g, &err) == RS_OK);
    RW_CHECK(rs_lt_wall(&g_cfg, &g, g_cfg.lh_t_ambient_k, g_cfg.lh_t_ambient_k + 5.0, NULL, &r, &err) == RS_OK);
    for (k = 0; k < tab.n_z; ++k) {
        RW_CHECK_NEAR(rs_lt_table_eval(&tab, tab.speed_rpm[1], tab.imep_pa[1][2], g_cfg.lh_t_ambient_k,
                                       g_cfg.lh_t_ambient_k + 5.0, tab.z_m[k]),
                      rs_lt_at(&r, tab.z_m[k]), 1e-9, 0.0);
        RW_CHECK(tab.s_cool[1][2][k] + tab.s_oil[1][2][k] < 1.0 + 1e-12);
    }
    /* 3 x 4 states (500, 880, 1260 rpm; loads 0.05, 0.53, 1.02, 1.5: mostly between the nodes), 16
     * coolant / oil pairs each, every 2.5 mm from ring 1 at TDC to ring 5's lower face at BDC; 2.3 K at
     * the corner 1260 rpm, load 1.5 since the nodes reach the overspeed trip and 1.5 x load (1.6 K
     * when they stopped at 1050 rpm and load 1.1) */
    RW_CHECK(rs_lt_table_check(&g_cfg, &tab, 3, 4, 1.5, g_cfg.ring[0].position_m, z_max, &e, &err) == RS_OK);
    RW_CHECK(e.max_abs_k <= 2.5);
    rw_test_note("reduced form max |error|, loads to 1.5 [K]", e.max_abs_k);
    /* the last node, load 2.0 (the accepted peak pressure): 2.9 K at 880 rpm, load 2.0 */
    RW_CHECK(rs_lt_table_check(&g_cfg, &tab, 3, 4, 0.0, g_cfg.ring[0].position_m, z_max, &e, &err) == RS_OK);
    RW_CHECK(e.max_abs_k <= 3.5);
    /* the crude form (wall = coolant or oil + a load rise) is not good enough: why the
     * sensitivities are in the tables */
    RW_CHECK(e.max_abs_const_k > 10.0);
    rw_test_note("table depth nodes", tab.n_z);
    rw_test_note("reduced form max |error| [K]", e.max_abs_k);
    rw_test_note("  at speed [rpm]", e.at_speed_rpm);
    rw_test_note("  at load", e.at_load);
    rw_test_note("  at depth [m]", e.at_z_m);
    rw_test_note("  at coolant [K]", e.at_t_coolant_k);
    rw_test_note("crude form T_ref + rise max |error| [K]", e.max_abs_const_k);
}

/* The five states of docs/THERMAL.md ("Profiles"): T_w [C] at 0.03, 0.15 and 0.29 m as tabulated
 * there (rounded to 1 K), so the document's figures stay reproducible. */
static void test_five_states(void)
{
    static const struct {
        double load, rpm, tc_c, to_c, t_c[3];
    } s[] = {
        {1.0, 1050.0, 85.0, 80.0, {180.0, 125.0, 93.0}},
        {0.5, 1050.0, 85.0, 80.0, {142.0, 108.0, 88.0}},
        {0.1, 500.0, 85.0, 80.0, {95.0, 88.0, 82.0}},
        {0.25, 1050.0, 40.0, 40.0, {81.0, 58.0, 46.0}},
        {0.25, 1050.0, 20.0, 20.0, {65.0, 40.0, 26.0}},
    };
    static const double z[3] = {0.03, 0.15, 0.29};
    size_t i;
    int k;
    for (i = 0; i < sizeof s / sizeof s[0]; ++i) {
        rs_lt_state_t st = {s[i].load, s[i].rpm, s[i].tc_c + 273.15, s[i].to_c + 273.15};
        rs_lt_res_t r;
        rs_err_t err;
        RW_CHECK(rs_liner_temp(&g_cfg, &st, NULL, &r, &err) == RS_OK);
        for (k = 0; k < 3; ++k) {
            RW_CHECK_NEAR(rs_lt_at(&r, z[k]) - 273.15, s[i].t_c[k], 0.6, 0.0);
        }
    }
}

static void test_bad_input(void)
{
    rs_lt_state_t st = {0.0, 1050.0, 358.15, 353.15};
    rs_lt_res_t r;
    rs_err_t err;
    RW_CHECK(rs_liner_temp(&g_cfg, &st, NULL, &r, &err) == RS_E_VALUE && strstr(err.msg, "load") != NULL);
    st.load = 1.0;
    st.t_coolant_k = 500.0;
    RW_CHECK(rs_liner_temp(&g_cfg, &st, NULL, &r, &err) == RS_E_VALUE && strstr(err.msg, "coolant") != NULL);
}

#define RUN_CFG(fn) RW_RUN_IF(g_cfg_ok, fn, "study engine file did not load")

int main(void)
{
    rw_test_begin(out, "liner_temp");
    g_cfg_ok = load_study();
    RUN_CFG(test_wall_uniform_flux);
    RUN_CFG(test_wall_fin);
    RW_RUN(test_woschni_constants);
    RUN_CFG(test_gas_side_magnitudes);
    RUN_CFG(test_monotone);
    RUN_CFG(test_calibrated_rated);
    RUN_CFG(test_reduced_form);
    RUN_CFG(test_five_states);
    RUN_CFG(test_bad_input);
    return rw_test_end();
}
