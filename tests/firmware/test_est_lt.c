/* The estimator's liner temperature (firmware/est/rw_est.c, docs/ESTIMATOR.md "Liner temperature")
 * on the study calibration, whose engine file sets [liner] temperature = heat: the profile is the
 * tables' at power-on and follows ET1; the cycle's IMEP from the recorded trace; a flagged cycle
 * keeps the IMEP; the ET1 fallback rules and their counters; the viscosity table down to the coldest
 * start.  The tables against the full model, and linear mode, in tests/host/test_est_lt.c.  Freestanding: the same cases
 * run on the host and on the Cortex-M4F. */
#include "rw_cal_study.h"
#include "rw_est.h"
#include "rw_film_map.h"
#include "rw_kin.h"
#include "rw_lube.h"
#include "rw_math.h"
#include "rw_model_tests.h"
#include "rw_trace_study.h"

extern rw_est_model_t rw_test_model; /* test_est_model.c: the one model of the unit suites */
#define g_m rw_test_model
static rw_est_t g_e;
static rw_est_cal_t g_ecal;

static void lt_start(void)
{
    rw_est_cal_from(&rw_cal_study, &g_ecal);
    RW_CHECK(rw_est_init(&g_e, &g_ecal) == RW_OK);
    RW_CHECK(rw_est_model_init(&g_m, &rw_cal_study) == RW_OK);
    RW_CHECK(rw_est_attach(&g_e, &g_m) == RW_OK);
    rw_est_set_charge(&g_e, rw_cal_study_trace_pa[120]);
    (void)rw_est_push_sample(&g_e, 0.0f, rw_cal_study_trace_pa[0], rw_cal_study_TRACE_RPM);
}

/* crank from+1 .. to (to <= 720: 720 is the next cycle's crank 0, the close), the recorded trace or a
 * dead sensor (reading 0) */
static void lt_run(unsigned from, unsigned to, int dead)
{
    unsigned k;
    for (k = from + 1u; k <= to; ++k) {
        const unsigned deg = k % 720u;
        (void)rw_est_push_sample(&g_e, (float)deg, dead ? 0.0f : rw_cal_study_trace_pa[deg], rw_cal_study_TRACE_RPM);
    }
}

/* whole cycles from a close to the next one's window done (crank 300) */
static void lt_cycles(unsigned n, int dead)
{
    unsigned c;
    for (c = 0u; c < n; ++c) {
        lt_run(0u, 720u, dead);
    }
    lt_run(0u, 300u, 0);
    lt_run(300u, 720u, 0);
}

/* largest |profile - the tables at (rpm, imep, t_c, t_o)| over the depths the ring faces reach [K] */
static double lt_table_err_k(float rpm, float imep_pa, float t_c, float t_o)
{
    const rw_cal_t *c = &rw_cal_study;
    const double z0 = (double)c->ring[0].position_m, z1 = (double)c->lt_dz_m * (double)(RW_LT_NZ - 1u);
    rw_lt_tab_f32_t t;
    double e = 0.0;
    unsigned i;
    rw_est_lt_tab_view(c, &t);
    for (i = 0u; z0 + 1e-3 * (double)i <= z1; ++i) {
        const float z = (float)(z0 + 1e-3 * (double)i);
        const double d = rw_fabs_f64((double)rw_est_liner_t_k(&g_m, z) - (double)rw_lt_tab_eval_f32(&t, rpm, imep_pa, t_c, t_o, z));
        e = d > e ? d : e;
    }
    return e;
}

static void test_est_lt_profile_follows_et1(void)
{
    const rw_cal_t *c = &rw_cal_study;
    const float z1 = c->ring[0].position_m;
    float t_rated;
    /* the grid reaches the last ring's lower face at BDC */
    RW_CHECK_NEAR((double)c->lt_dz_m * (double)(RW_LT_NZ - 1u),
                  (double)c->ring[4].position_m + (double)c->ring[4].width_m + (double)c->stroke_m, 1e-6, 0.0);
    lt_start();
    /* power-on: the tables' rated state (rated speed, full load, rated temperatures) */
    rw_test_note("power-on: max |profile - rated tables| [K]",
                 lt_table_err_k(c->lt_rated_rpm, c->lt_rated_imep_pa, c->lt_t_coolant0_k, c->lt_t_oil0_k));
    RW_CHECK(lt_table_err_k(c->lt_rated_rpm, c->lt_rated_imep_pa, c->lt_t_coolant0_k, c->lt_t_oil0_k) < 1e-3);
    t_rated = rw_est_liner_t_k(&g_m, z1);
    /* a 20 C cold start on ET1: the first plausible cycle's quasi-steady profile at its IMEP, at once */
    rw_est_set_temps(&g_e, 293.15f, 293.15f);
    lt_cycles(6u, 0);
    RW_CHECK(g_m.lt.have_imep == 1u && g_m.lt.dtc_k < -60.0f);
    rw_test_note("20 C ET1: max |profile - tables at the cycle's IMEP| [K]",
                 lt_table_err_k(rw_cal_study_TRACE_RPM, g_m.lt.imep_pa, 293.15f, 293.15f));
    RW_CHECK(lt_table_err_k(rw_cal_study_TRACE_RPM, g_m.lt.imep_pa, 293.15f, 293.15f) < 1e-2);
    RW_CHECK(rw_est_liner_t_k(&g_m, z1) < t_rated - 30.0f);
}

/* IMEP of the recorded trace [Pa]: the trapezoidal rule over the piston travel, in double */
static double trace_imep_pa(void)
{
    const rw_cal_t *c = &rw_cal_study;
    double s = 0.0;
    unsigned j;
    for (j = 0u; j < 720u; ++j) {
        rw_kin_f64_t k0, k1;
        (void)rw_kin_eval_f64((double)c->stroke_m, (double)c->rod_m, 1050.0, (double)j, &k0);
        (void)rw_kin_eval_f64((double)c->stroke_m, (double)c->rod_m, 1050.0, (double)((j + 1u) % 720u), &k1);
        s += 0.5 * ((double)rw_cal_study_trace_pa[j] + (double)rw_cal_study_trace_pa[(j + 1u) % 720u]) *
             (k1.x_m - k0.x_m);
    }
    return s / (double)c->stroke_m;
}

static void test_est_lt_imep_and_flagged_cycles(void)
{
    const double imep = trace_imep_pa();
    float held;
    lt_start();
    /* power-on: the rated state, no IMEP yet (the first cycles are flagged: START, SETTLE) */
    RW_CHECK(g_m.lt.have_imep == 0u && g_m.lt.imep_pa == rw_cal_study.lt_rated_imep_pa);
    lt_cycles(6u, 0);
    RW_CHECK(g_m.lt.have_imep == 1u);
    rw_test_note("trace IMEP (trapezoid over x, double) [Pa]", imep);
    rw_test_note("estimator IMEP rel err", rw_relerr((double)g_m.lt.imep_pa, imep));
    RW_CHECK_NEAR((double)g_m.lt.imep_pa, imep, 0.0, 2e-3);
    /* a dead sensor's cycle (reading 0: IMEP 0) is flagged: the IMEP is held */
    held = g_m.lt.imep_pa;
    lt_run(0u, 720u, 1);
    lt_run(0u, 300u, 0); /* the window after the dead cycle's close */
    RW_CHECK(g_m.plaus.flags != 0u);
    RW_CHECK(g_m.lt.imep_pa == held);
    /* healthy again: the next plausible cycles give the trace's IMEP again */
    lt_run(300u, 720u, 0);
    lt_cycles(4u, 0);
    RW_CHECK_NEAR((double)g_m.lt.imep_pa, imep, 0.0, 2e-3);
}

static void test_est_lt_et1_fallback_counted(void)
{
    const rw_cal_t *c = &rw_cal_study;
    const rw_est_model_diag_t *d = &g_m.diag;
    const float dc = c->lt_t_coolant0_k - c->lt_t_oil0_k; /* the rated difference */
    lt_start();
    lt_cycles(6u, 0); /* until the first plausible cycle; no temperature given: both unknown */
    RW_CHECK(d->lt_rated >= 1u && d->lt_coolant_sub == 0u && d->lt_oil_sub == 0u);
    RW_CHECK(g_m.lt.dtc_k == 0.0f && g_m.lt.dto_k == 0.0f);
    {
        const uint16_t n_rated = d->lt_rated;
        /* both given */
        rw_est_set_temps(&g_e, 340.0f, 330.0f);
        lt_cycles(0u, 0);
        RW_CHECK(d->lt_rated == n_rated && d->lt_coolant_sub == 0u && d->lt_oil_sub == 0u);
        RW_CHECK_NEAR(g_m.lt.dtc_k, 340.0f - c->lt_t_coolant0_k, 1e-4, 0.0);
        RW_CHECK_NEAR(g_m.lt.dto_k, 330.0f - c->lt_t_oil0_k, 1e-4, 0.0);
        /* coolant stale: the oil plus the rated difference */
        rw_est_set_temps(&g_e, rw_nan_f32(), 330.0f);
        lt_cycles(0u, 0);
        RW_CHECK(d->lt_coolant_sub == 1u && d->lt_oil_sub == 0u && d->lt_rated == n_rated);
        RW_CHECK_NEAR(g_m.lt.dtc_k + c->lt_t_coolant0_k, 330.0f + dc, 1e-3, 0.0);
        RW_CHECK_NEAR(g_m.lt.dto_k + c->lt_t_oil0_k, 330.0f, 1e-3, 0.0);
        /* oil stale: the coolant minus the rated difference */
        rw_est_set_temps(&g_e, 340.0f, rw_nan_f32());
        lt_cycles(0u, 0);
        RW_CHECK(d->lt_coolant_sub == 1u && d->lt_oil_sub == 1u && d->lt_rated == n_rated);
        RW_CHECK_NEAR(g_m.lt.dtc_k + c->lt_t_coolant0_k, 340.0f, 1e-3, 0.0);
        RW_CHECK_NEAR(g_m.lt.dto_k + c->lt_t_oil0_k, 340.0f - dc, 1e-3, 0.0);
        /* both stale: the rated temperatures (the hottest normal state, the thinnest films) */
        rw_est_set_temps(&g_e, rw_nan_f32(), rw_nan_f32());
        lt_cycles(0u, 0);
        RW_CHECK(d->lt_rated == n_rated + 1u && g_m.lt.dtc_k == 0.0f && g_m.lt.dto_k == 0.0f);
    }
    /* given every sample (as the host drivers do): the update takes the means since the previous
     * one, as the reference's per-cycle profile takes the cycle's means; a value after a stale one
     * counts, the stale (NaN) ones do not */
    {
        unsigned k;
        lt_run(0u, 300u, 0); /* past this cycle's window: the next update sums a whole cycle */
        for (k = 301u; k <= 720u + 300u; ++k) {
            const float tc = (k & 1u) != 0u ? 330.0f : 350.0f; /* mean 340 */
            rw_est_set_temps(&g_e, k == 400u ? rw_nan_f32() : tc, 320.0f);
            (void)rw_est_push_sample(&g_e, (float)(k % 720u), rw_cal_study_trace_pa[k % 720u], rw_cal_study_TRACE_RPM);
        }
        RW_CHECK_NEAR(g_m.lt.dtc_k + c->lt_t_coolant0_k, 340.0f, 0.05, 0.0);
        RW_CHECK_NEAR(g_m.lt.dto_k + c->lt_t_oil0_k, 320.0f, 1e-3, 0.0);
        lt_run(300u, 720u, 0);
    }
    /* no effect without a model; NULL is refused quietly */
    rw_est_set_temps(NULL, 1.0f, 1.0f);
}

/* the profile at ring 1's TDC depth after: 6 cycles at rated ET1, then cold ET1 (300 K) and a pause
 * of pause_s before one more update */
static float lt_after_pause(float pause_s)
{
    lt_start();
    rw_est_set_temps(&g_e, 358.15f, 353.15f);
    lt_cycles(6u, 0);
    rw_est_set_temps(&g_e, 300.0f, 300.0f);
    rw_est_lt_pause(&g_e, pause_s);
    lt_cycles(0u, 0);
    return rw_est_liner_t_k(&g_m, rw_cal_study.ring[0].position_m);
}

/* A time without samples (a pressure timeout, a stop with the ECU on) is time for the wall too: the
 * update after it lags over its cycle plus the pause (alpha = dt / (tau + dt)), as the reference over
 * its log's time; a long pause gives the new quasi-steady profile. */
static void test_est_lt_pause_lags_the_wall(void)
{
    const float t0 = lt_after_pause(-1.0f); /* ignored: no pause */
    const float t_long = lt_after_pause(1.0e6f), t_600 = lt_after_pause(600.0f);
    const float t_bad = lt_after_pause(rw_nan_f32());
    const double dt = 120.0 / (double)rw_cal_study_TRACE_RPM, tau = (double)rw_cal_study.lt_tau_s;
    double t_start, f0, f600;
    /* the state before the last update: 6 cycles at rated ET1, the profile at rest there */
    lt_start();
    rw_est_set_temps(&g_e, 358.15f, 353.15f);
    lt_cycles(6u, 0);
    t_start = (double)rw_est_liner_t_k(&g_m, rw_cal_study.ring[0].position_m);
    f0 = ((double)t0 - t_start) / ((double)t_long - t_start);
    f600 = ((double)t_600 - t_start) / ((double)t_long - t_start);
    rw_test_note("pause: share of the step in one update, no pause", f0);
    rw_test_note("pause: share of the step in one update after 600 s", f600);
    RW_CHECK((double)t_long < t_start - 10.0); /* the cold ET1 cools the liner */
    RW_CHECK_NEAR(f0, dt / (tau + dt), 2e-4, 0.02);
    RW_CHECK_NEAR(f600, (600.0 + dt) / (tau + 600.0 + dt), 2e-4, 0.01);
    RW_CHECK(t_bad == t0);
}

/* A sender's garbage is unknown, not a temperature: ET1's oil raw 0 decodes as 0.15 K, a coolant of
 * 500 K is no engine's; each takes the fallback (counted) as a stale value does, and does not enter
 * the means.  An engine stopped with the ECU on keeps giving temperatures with no update: past 65535
 * values the mean stays the mean (sum and count halve). */
static void test_est_lt_et1_implausible_and_long_pauses(void)
{
    const rw_cal_t *c = &rw_cal_study;
    const rw_est_model_diag_t *d = &g_m.diag;
    const float dc = c->lt_t_coolant0_k - c->lt_t_oil0_k;
    uint16_t n_oil, n_cool;
    unsigned k;
    lt_start();
    lt_cycles(6u, 0);
    n_oil = d->lt_oil_sub;
    n_cool = d->lt_coolant_sub;
    rw_est_set_temps(&g_e, 340.0f, 0.15f);
    lt_cycles(0u, 0);
    RW_CHECK(d->lt_oil_sub == n_oil + 1u && d->lt_coolant_sub == n_cool);
    RW_CHECK_NEAR(g_m.lt.dto_k + c->lt_t_oil0_k, 340.0f - dc, 1e-3, 0.0);
    rw_est_set_temps(&g_e, 500.0f, 330.0f);
    lt_cycles(0u, 0);
    RW_CHECK(d->lt_coolant_sub == n_cool + 1u && d->lt_oil_sub == n_oil + 1u);
    RW_CHECK_NEAR(g_m.lt.dtc_k + c->lt_t_coolant0_k, 330.0f + dc, 1e-3, 0.0);
    /* a garbage value among good ones is left out of the mean */
    lt_run(0u, 300u, 0);
    for (k = 301u; k <= 720u + 300u; ++k) {
        rw_est_set_temps(&g_e, k == 500u ? 0.15f : 345.0f, k == 600u ? rw_inf_f32() : 325.0f);
        (void)rw_est_push_sample(&g_e, (float)(k % 720u), rw_cal_study_trace_pa[k % 720u], rw_cal_study_TRACE_RPM);
    }
    RW_CHECK_NEAR(g_m.lt.dtc_k + c->lt_t_coolant0_k, 345.0f, 1e-3, 0.0);
    RW_CHECK_NEAR(g_m.lt.dto_k + c->lt_t_oil0_k, 325.0f, 1e-3, 0.0);
    lt_run(300u, 720u, 0);
    /* 100 000 values with no update (the engine stopped): 60 000 at 300 K, then 40 000 at 310 K;
     * the update's mean is a mean of recent values, between the two, and the count never wraps */
    for (k = 0u; k < 100000u; ++k) {
        const float t = k < 60000u ? 300.0f : 310.0f;
        rw_est_set_temps(&g_e, t, t);
    }
    RW_CHECK(g_m.lt.n_coolant >= 0x7FFFu && g_m.lt.n_oil == g_m.lt.n_coolant);
    lt_cycles(0u, 0);
    RW_CHECK(g_m.lt.dtc_k + c->lt_t_coolant0_k > 304.0f && g_m.lt.dtc_k + c->lt_t_coolant0_k < 310.0f);
    RW_CHECK(g_m.lt.dto_k + c->lt_t_oil0_k > 304.0f && g_m.lt.dto_k + c->lt_t_oil0_k < 310.0f);
}

static void test_est_lt_viscosity_cold_start(void)
{
    /* the viscosity table reaches the coldest start the liner tables cover (20 C) and stays within
     * 1.5 % of Roelands there (ln mu0 linear over 10 K; 1 % above 330 K, test_est_model) */
    rw_maxerr_t e = {0.0, 0.0};
    unsigned i;
    RW_CHECK(rw_cal_study.mu_t0_k <= 293.15f);
    RW_CHECK(rw_cal_study.mu_t0_k + rw_cal_study.mu_dt_k * (float)(RW_MU_NT - 1u) >= 500.0f);
    for (i = 0u; i <= 40u; ++i) {
        const float t_k = 293.15f + 0.9f * (float)i, p = 1.0e6f * (float)i;
        float mu0;
        const float mu = rw_fm_mu2_pas(&rw_cal_study, t_k, p, &mu0);
        rw_maxerr_add(&e, rw_relerr((double)mu, (double)rw_roelands_mu_pas_f32(&rw_cal_study.roelands, p, t_k)),
                      (double)t_k);
        rw_maxerr_add(&e, rw_relerr((double)mu0, (double)rw_roelands_mu_pas_f32(&rw_cal_study.roelands, 0.0f, t_k)),
                      (double)t_k);
    }
    rw_test_note("viscosity table max rel err 20..56 C", e.max_err);
    RW_CHECK(e.max_err < 1.5e-2);
}

void rw_tests_est_lt(void)
{
    RW_RUN(test_est_lt_profile_follows_et1);
    RW_RUN(test_est_lt_imep_and_flagged_cycles);
    RW_RUN(test_est_lt_et1_fallback_counted);
    RW_RUN(test_est_lt_et1_implausible_and_long_pauses);
    RW_RUN(test_est_lt_pause_lags_the_wall);
    RW_RUN(test_est_lt_viscosity_cold_start);
}
