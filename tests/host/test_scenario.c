/* Scenario logs (rs_scenario.h): each scenario's defining property measured on the generated log
 * (speeds, loads through the peaks, the warm-up, the noise's sd and drift, the motored cycle, the
 * overload peak, the fault's cycles and values), the continuity in time of every log, the PRNG's
 * determinism, and the option errors.  The study engine, the calibration done once.
 * Run: build/tests/test_scenario (from the repository root or with RW_SRCDIR). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rw_test.h"
#include "rs_config.h"
#include "rs_log.h"
#include "rs_scenario.h"
#include "rs_trace.h"

static void out(const char *s)
{
    fputs(s, stdout);
}

static const char *srcdir(void)
{
    const char *s = getenv("RW_SRCDIR");
    return s != NULL ? s : ".";
}

static rs_config_t g_cfg;
static double g_q; /* the calibration, once */

static rs_scn_info_t g_in;

/* the log of kind over cycles (1 deg) into l; 0 when it failed */
static int gen(rs_scn_kind_t kind, int cycles, rs_log_t *l)
{
    rs_scn_opts_t o;
    rs_err_t err;
    rs_status_t st;
    rs_scenario_defaults(&o);
    o.kind = kind;
    o.cycles = cycles;
    o.q_full_j = g_q;
    st = rs_scenario_log(&g_cfg, &o, l, &g_in, &err);
    if (st != RS_OK) {
        printf("  %s: %s\n", rs_scenario_name(kind), err.msg);
    }
    return st == RS_OK;
}

/* peak pressure of cycle c (samples c*720 .. +720 of a 1-deg log), NaN skipped */
static double cycle_peak(const rs_log_t *l, int c, double *at_deg)
{
    double pk = -1.0;
    size_t i;
    for (i = (size_t)c * 720u; i < (size_t)(c + 1) * 720u; ++i) {
        if (!isnan(l->p_pa[i]) && l->p_pa[i] > pk) {
            pk = l->p_pa[i];
            if (at_deg != NULL) {
                *at_deg = (double)(i % 720u);
            }
        }
    }
    return pk;
}

/* peak of the synthetic cycle at load, boost (rs_trace_synth_q: the reference for the log) */
static double synth_peak(double load, double boost, double rpm)
{
    rs_trace_t tr;
    rs_synth_info_t si;
    rs_err_t err;
    double pk = 0.0;
    size_t i;
    if (rs_trace_synth_q(&g_cfg, g_q, load, boost, rpm, 1.0, &tr, &si, &err) != RS_OK) {
        return NAN;
    }
    for (i = 0; i < tr.n; ++i) {
        pk = tr.p_pa[i] > pk ? tr.p_pa[i] : pk;
    }
    rs_trace_free(&tr);
    return pk;
}

/* every sample continuous in time: strictly increasing, each step step/(6 n) at the speeds around it */
static int continuous(const rs_log_t *l)
{
    size_t i;
    int ok = l->n > 1;
    for (i = 1; ok && i < l->n; ++i) {
        const double want = 1.0 / (3.0 * (l->speed_rpm[i - 1] + l->speed_rpm[i]));
        ok &= l->time_s[i] > l->time_s[i - 1] && fabs(l->time_s[i] - l->time_s[i - 1] - want) <= 1e-6 * want;
    }
    return ok;
}

static void test_steady(void)
{
    rs_log_t l;
    size_t i;
    int ok = 1;
    if (!gen(RS_SCN_STEADY, 10, &l)) {
        RW_CHECK(0);
        return;
    }
    RW_CHECK(l.n == 7200 && l.n_cycles == 10 && l.cycle_start[3] == 2160 && l.t_oil_k != NULL);
    RW_CHECK(continuous(&l));
    for (i = 0; i < l.n; ++i) {
        ok &= l.speed_rpm[i] == g_cfg.speed_rpm && l.t_oil_k[i] == g_cfg.lh_t_oil_rated_k &&
              l.t_coolant_k[i] == g_cfg.lh_t_coolant_rated_k && l.crank_deg[i] == (double)(i % 720u);
    }
    RW_CHECK(ok);
    RW_CHECK_NEAR(cycle_peak(&l, 7, NULL), g_cfg.p_peak_pa, 0.0, 2e-3);
    RW_CHECK_NEAR(l.time_s[l.n - 1], (10.0 * 720.0 - 1.0) / (6.0 * g_cfg.speed_rpm), 1e-12, 1e-9);
    RW_CHECK(g_in.synth_calls == 1); /* one operating point, one synthesis */
    rs_log_free(&l);
}

static void test_warmup(void)
{
    rs_log_t l;
    const double rise_end = 1.0 - exp(-3.0);
    size_t i;
    int mono = 1;
    if (!gen(RS_SCN_WARMUP, 20, &l)) {
        RW_CHECK(0);
        return;
    }
    RW_CHECK_NEAR(l.t_oil_k[0], RS_SCN_T_COLD_K, 1e-9, 0.0);
    RW_CHECK_NEAR(l.t_coolant_k[0], RS_SCN_T_COLD_K, 1e-9, 0.0);
    /* 40 C -> the rated 80 C oil, 85 C coolant of the engine file: 78.0 C and 82.8 C at 95 % */
    RW_CHECK_NEAR(l.t_oil_k[l.n - 1], RS_SCN_T_COLD_K + (g_cfg.lh_t_oil_rated_k - RS_SCN_T_COLD_K) * rise_end, 1e-6, 0.0);
    RW_CHECK_NEAR(l.t_coolant_k[l.n - 1], RS_SCN_T_COLD_K + (g_cfg.lh_t_coolant_rated_k - RS_SCN_T_COLD_K) * rise_end,
                  1e-6, 0.0);
    RW_CHECK_NEAR(l.t_oil_k[l.n - 1], 273.15 + 78.0, 0.1, 0.0);
    for (i = 1; i < l.n; ++i) {
        mono &= l.t_oil_k[i] > l.t_oil_k[i - 1] && l.t_coolant_k[i] > l.t_coolant_k[i - 1];
    }
    RW_CHECK(mono);
    RW_CHECK_NEAR(g_in.warmup_tau_s, l.time_s[l.n - 1] / 3.0, 0.0, 1e-12);
    RW_CHECK_NEAR(g_in.warmup_compress, RS_SCN_WARMUP_TAU_REAL_S / g_in.warmup_tau_s, 0.0, 1e-12);
    RW_CHECK_NEAR(cycle_peak(&l, 5, NULL), synth_peak(0.5, 0.5, g_cfg.speed_rpm), 0.0, 1e-12);
    rw_test_note("warmup compression (20 cycles)", g_in.warmup_compress);
    rs_log_free(&l);
}

static void test_ramp(void)
{
    rs_log_t l;
    const int nc = 20;
    int c;
    int ok = 1;
    if (!gen(RS_SCN_RAMP, nc, &l)) {
        RW_CHECK(0);
        return;
    }
    RW_CHECK(continuous(&l));
    RW_CHECK_NEAR(l.speed_rpm[0], RS_SCN_RAMP_RPM0, 0.0, 0.0);
    for (c = 0; c < nc; ++c) {
        const double n0 = RS_SCN_RAMP_RPM0 + 350.0 * c / nc;
        const double n1 = RS_SCN_RAMP_RPM0 + 350.0 * (c + 1) / nc;
        const size_t i0 = (size_t)c * 720u;
        const double tc = 240.0 / (n0 + n1);
        /* linear in time: the speed at the crank angle where half the cycle's time has passed */
        size_t k = i0;
        while (l.time_s[k] - l.time_s[i0] < 0.5 * tc) {
            ++k;
        }
        ok &= fabs(l.speed_rpm[i0] - n0) < 1e-9 && fabs(l.speed_rpm[k] - (n0 + (n1 - n0) * (l.time_s[k] - l.time_s[i0]) / tc)) < 1e-9;
        ok &= c + 1 == nc || fabs(l.time_s[i0 + 720u] - l.time_s[i0] - tc) < 1e-12;
    }
    RW_CHECK(ok);
    /* propeller law: the last cycle's load (n / rated)^2 at its mean speed, its peak that of the synthesis */
    {
        const double nm = RS_SCN_RAMP_RPM0 + 350.0 * (nc - 0.5) / nc;
        RW_CHECK_NEAR(g_in.load_used, (nm / 1050.0) * (nm / 1050.0), 0.0, 1e-12);
        RW_CHECK_NEAR(cycle_peak(&l, nc - 1, NULL), synth_peak(g_in.load_used, g_in.load_used, nm), 0.0, 1e-12);
        RW_CHECK(cycle_peak(&l, 0, NULL) < 0.6 * cycle_peak(&l, nc - 1, NULL));
    }
    RW_CHECK(g_in.synth_calls == nc);
    rs_log_free(&l);
}

static void test_loadstep_misfire(void)
{
    rs_log_t l;
    const double p_part = synth_peak(0.5, 0.5, g_cfg.speed_rpm);
    const double p_full = synth_peak(1.0, 1.0, g_cfg.speed_rpm);
    const double p_mot = synth_peak(0.0, 1.0, g_cfg.speed_rpm);
    if (gen(RS_SCN_LOADSTEP, 12, &l)) {
        RW_CHECK(g_in.fault_c0 == 3);
        RW_CHECK_NEAR(cycle_peak(&l, 2, NULL), p_part, 0.0, 1e-12);
        RW_CHECK_NEAR(cycle_peak(&l, 3, NULL), p_full, 0.0, 1e-12); /* the step within one cycle */
        RW_CHECK_NEAR(cycle_peak(&l, 11, NULL), p_full, 0.0, 1e-12);
        rs_log_free(&l);
    } else {
        RW_CHECK(0);
    }
    if (gen(RS_SCN_MISFIRE, 12, &l)) {
        double at = 0.0;
        RW_CHECK(g_in.fault_c0 == 6 && g_in.fault_c1 == 7);
        RW_CHECK_NEAR(cycle_peak(&l, 6, &at), p_mot, 0.0, 1e-12);
        RW_CHECK_NEAR(g_in.p_motored_pa, p_mot, 0.0, 1e-3); /* at the RK4 nodes, the log at 1 deg */
        RW_CHECK(fabs(at - 360.0) <= 1.0);                   /* the compression peak at TDC */
        RW_CHECK(p_mot > 0.5 * p_full && p_mot < 0.8 * p_full); /* compression alone: 9.6 of 13.3 MPa */
        RW_CHECK_NEAR(cycle_peak(&l, 5, NULL), p_full, 0.0, 1e-12);
        RW_CHECK_NEAR(cycle_peak(&l, 7, NULL), p_full, 0.0, 1e-12);
        rw_test_note("motored peak [MPa]", p_mot * 1e-6);
        rs_log_free(&l);
    } else {
        RW_CHECK(0);
    }
}

/* noise: (noisy - clean) = sd * N(0, 1) (relative or absolute) + a drift 0 -> 50 kPa linear in time */
static void check_noise(double frac, double abs_pa, uint64_t seed, double *first)
{
    rs_scn_opts_t o;
    rs_log_t a;
    rs_log_t b;
    rs_err_t err;
    const int nc = 20;
    size_t i;
    double s1 = 0.0;
    double s2 = 0.0;
    double st = 0.0;
    double stt = 0.0;
    double sd_ = 0.0;
    double sdt = 0.0;
    double slope;
    double icpt;
    double sd;
    double n;
    rs_scenario_defaults(&o);
    o.cycles = nc;
    o.q_full_j = g_q;
    if (!gen(RS_SCN_STEADY, nc, &a)) {
        RW_CHECK(0);
        return;
    }
    o.kind = RS_SCN_NOISE;
    o.seed = seed;
    o.noise_frac = frac;
    o.noise_abs_pa = abs_pa;
    RW_CHECK(rs_scenario_log(&g_cfg, &o, &b, &g_in, &err) == RS_OK);
    n = (double)b.n;
    /* the drift by least squares of the difference on time (the noise has mean 0) */
    for (i = 0; i < b.n; ++i) {
        const double d = b.p_pa[i] - a.p_pa[i];
        st += b.time_s[i];
        stt += b.time_s[i] * b.time_s[i];
        sd_ += d;
        sdt += d * b.time_s[i];
    }
    slope = (n * sdt - st * sd_) / (n * stt - st * st);
    icpt = (sd_ - slope * st) / n;
    /* the regression's own scatter grows with the noise: 5 % at the default 2 % */
    RW_CHECK_NEAR(slope * b.time_s[b.n - 1] + icpt, RS_SCN_NOISE_DRIFT_PA, 0.0,
                  0.05 * (abs_pa > 0.0 ? 1.0 : frac / RS_SCN_NOISE_FRAC));
    /* the residual's sd, exact drift removed */
    for (i = 0; i < b.n; ++i) {
        const double drift = RS_SCN_NOISE_DRIFT_PA * b.time_s[i] / b.time_s[b.n - 1];
        const double r = (b.p_pa[i] - a.p_pa[i] - drift) / (abs_pa > 0.0 ? 1.0 : a.p_pa[i]);
        s1 += r;
        s2 += r * r;
    }
    sd = sqrt(s2 / n - (s1 / n) * (s1 / n));
    RW_CHECK_NEAR(sd, abs_pa > 0.0 ? abs_pa : frac, 0.0, 0.05);
    RW_CHECK_NEAR(b.p_pa[b.n - 1] - a.p_pa[b.n - 1] - RS_SCN_NOISE_DRIFT_PA,
                  0.0, 6.0 * (abs_pa > 0.0 ? abs_pa : frac * a.p_pa[b.n - 1]), 0.0);
    rw_test_note(abs_pa > 0.0 ? "noise sd measured [Pa]" : "noise sd measured [fraction]", sd);
    rw_test_note("drift end value by regression [kPa]", 1e-3 * (slope * b.time_s[b.n - 1] + icpt));
    if (first != NULL) {
        *first = b.p_pa[100];
    }
    rs_log_free(&a);
    rs_log_free(&b);
}

static void test_noise(void)
{
    double x1 = 0.0;
    double x2 = 0.0;
    double x3 = 0.0;
    check_noise(RS_SCN_NOISE_FRAC, 0.0, 1u, &x1);
    check_noise(RS_SCN_NOISE_FRAC, 0.0, 1u, &x2);
    check_noise(0.0, 20e3, 7u, NULL);
    check_noise(0.05, 0.0, 2u, &x3);
    RW_CHECK(x1 == x2); /* seeded: the same log */
    RW_CHECK(x1 != x3);
}

static void test_idle_overspeed_overload(void)
{
    rs_log_t l;
    size_t i;
    int ok = 1;
    if (gen(RS_SCN_IDLE, 4, &l)) {
        for (i = 0; i < l.n; ++i) {
            ok &= l.speed_rpm[i] == RS_SCN_IDLE_RPM;
        }
        RW_CHECK(ok);
        RW_CHECK_NEAR(cycle_peak(&l, 1, NULL), synth_peak(RS_SCN_IDLE_LOAD, RS_SCN_IDLE_LOAD, RS_SCN_IDLE_RPM), 0.0,
                      1e-12);
        RW_CHECK_NEAR(l.time_s[720], 720.0 / (6.0 * RS_SCN_IDLE_RPM), 0.0, 1e-12);
        rs_log_free(&l);
    } else {
        RW_CHECK(0);
    }
    if (gen(RS_SCN_OVERSPEED, 4, &l)) {
        RW_CHECK_NEAR(l.speed_rpm[1000], 1.1 * g_cfg.speed_rpm, 0.0, 1e-12);
        RW_CHECK(cycle_peak(&l, 1, NULL) > g_cfg.p_peak_pa); /* full load, more charge air */
        rs_log_free(&l);
    } else {
        RW_CHECK(0);
    }
    if (gen(RS_SCN_OVERLOAD, 4, &l)) {
        double pk = 0.0;
        for (i = 0; i < l.n; ++i) {
            pk = l.p_pa[i] > pk ? l.p_pa[i] : pk;
        }
        RW_CHECK_NEAR(pk, RS_SCN_OVERLOAD_PEAK_PA, 0.0, 5e-3);
        RW_CHECK(g_in.load_used > 1.0 && g_in.load_used < RS_TRACE_SYNTH_MAX_LOAD);
        rw_test_note("overload load", g_in.load_used);
        rw_test_note("overload peak of the log [MPa]", pk * 1e-6);
        rs_log_free(&l);
    } else {
        RW_CHECK(0);
    }
}

/* the sensor faults: healthy (= steady) outside their cycles, the fault inside */
static void test_faults(void)
{
    static const rs_scn_kind_t kinds[] = {RS_SCN_DEAD, RS_SCN_FROZEN, RS_SCN_GAIN2, RS_SCN_TDC10, RS_SCN_CRANKJUMP,
                                          RS_SCN_NANRUN};
    const int nc = 8;
    rs_log_t s;
    size_t k;
    double peak_deg = 0.0;
    if (!gen(RS_SCN_STEADY, nc, &s)) {
        RW_CHECK(0);
        return;
    }
    (void)cycle_peak(&s, 2, &peak_deg);
    for (k = 0; k < sizeof kinds / sizeof kinds[0]; ++k) {
        rs_log_t l;
        size_t i;
        int healthy = 1;
        int fault = 1;
        size_t n_nan = 0;
        size_t n_moved = 0;
        if (!gen(kinds[k], nc, &l)) {
            RW_CHECK(0);
            continue;
        }
        RW_CHECK(g_in.fault_c0 == 2);
        RW_CHECK(g_in.fault_c1 == (kinds[k] == RS_SCN_CRANKJUMP || kinds[k] == RS_SCN_NANRUN ? 3 : 6));
        RW_CHECK(continuous(&l));
        for (i = 0; i < l.n; ++i) {
            const int c = (int)(i / 720u);
            const int in = c >= g_in.fault_c0 && c < g_in.fault_c1;
            const double phi = (double)(i % 720u);
            const int same = (l.p_pa[i] == s.p_pa[i]) && l.crank_deg[i] == s.crank_deg[i];
            if (!in) {
                healthy &= same && l.time_s[i] == s.time_s[i];
                continue;
            }
            switch (kinds[k]) {
            case RS_SCN_DEAD:
                fault &= l.p_pa[i] == 0.0;
                break;
            case RS_SCN_FROZEN:
                fault &= l.p_pa[i] == g_cfg.p_intake_pa && g_in.p_frozen_pa == g_cfg.p_intake_pa;
                break;
            case RS_SCN_GAIN2:
                fault &= l.p_pa[i] == 2.0 * s.p_pa[i];
                break;
            case RS_SCN_TDC10:
                fault &= l.crank_deg[i] == fmod(phi + 10.0, 720.0) && l.p_pa[i] == s.p_pa[i];
                break;
            case RS_SCN_CRANKJUMP:
                fault &= l.crank_deg[i] == (phi >= 180.0 ? fmod(phi + 30.0, 720.0) : phi);
                n_moved += l.crank_deg[i] != phi;
                break;
            default: /* nanrun */
                n_nan += isnan(l.p_pa[i]) ? 1u : 0u;
                fault &= isnan(l.p_pa[i]) ? fabs(phi - peak_deg) <= 10.5 : l.p_pa[i] == s.p_pa[i];
                break;
            }
        }
        RW_CHECK(healthy);
        RW_CHECK(fault);
        if (!healthy || !fault) {
            printf("  %s: healthy %d fault %d\n", rs_scenario_name(kinds[k]), healthy, fault);
        }
        if (kinds[k] == RS_SCN_NANRUN) {
            RW_CHECK(n_nan >= 19 && n_nan <= 20);
        }
        if (kinds[k] == RS_SCN_CRANKJUMP) {
            RW_CHECK(n_moved == 540u);
            /* the logged wrap comes 30 deg early, the next cycle re-synchronised */
            RW_CHECK(l.n_cycles == (size_t)nc && l.cycle_start[3] == (size_t)3 * 720u - 30u && l.cycle_start[4] == (size_t)4 * 720u);
        }
        if (kinds[k] == RS_SCN_TDC10) {
            double at_f = 0.0;
            double at_s = 0.0;
            (void)cycle_peak(&l, 3, NULL);
            /* the peak's logged angle: 10 deg after the true one */
            for (i = (size_t)3 * 720u; i < (size_t)4 * 720u; ++i) {
                if (l.p_pa[i] == cycle_peak(&s, 3, &at_s)) {
                    at_f = l.crank_deg[i];
                }
            }
            RW_CHECK_NEAR(at_f - at_s, 10.0, 0.0, 0.0);
        }
        rs_log_free(&l);
    }
    rs_log_free(&s);
}

static void test_errors(void)
{
    rs_scn_opts_t o;
    rs_log_t l;
    rs_err_t err;
    rs_scn_kind_t k;
    rs_scenario_defaults(&o);
    o.q_full_j = g_q;
    o.cycles = 0;
    RW_CHECK(rs_scenario_log(&g_cfg, &o, &l, NULL, &err) == RS_E_VALUE);
    RW_CHECK(strstr(err.msg, "scenario steady: --cycles: expected an integer in [1, 100000], got 0") == err.msg);
    o.cycles = 3;
    o.kind = RS_SCN_DEAD;
    RW_CHECK(rs_scenario_log(&g_cfg, &o, &l, NULL, &err) == RS_E_VALUE);
    RW_CHECK(strstr(err.msg, "expected an integer in [4, 100000], got 3") != NULL);
    o.cycles = 4;
    o.step_deg = 7.0;
    RW_CHECK(rs_scenario_log(&g_cfg, &o, &l, NULL, &err) == RS_E_VALUE);
    RW_CHECK(strstr(err.msg, "--step: expected a divisor of 720") != NULL);
    o.step_deg = 1.0;
    o.noise_frac = 1.5;
    RW_CHECK(rs_scenario_log(&g_cfg, &o, &l, NULL, &err) == RS_E_VALUE);
    RW_CHECK(l.n == 0 && l.time_s == NULL);
    RW_CHECK(rs_scenario_kind("nanrun", &k, &err) == RS_OK && k == RS_SCN_NANRUN);
    RW_CHECK(rs_scenario_kind("sideways", &k, &err) == RS_E_VALUE);
    RW_CHECK(strstr(err.msg, "unknown scenario 'sideways'") == err.msg);
    RW_CHECK(strcmp(rs_scenario_name(RS_SCN_COUNT), "?") == 0);
}

/* the coarser steps and the whole list of names, each scenario once at 5 deg */
static void test_every_scenario_coarse(void)
{
    int k;
    int ok = 1;
    for (k = 0; k < (int)RS_SCN_COUNT; ++k) {
        rs_scn_opts_t o;
        rs_log_t l;
        rs_err_t err;
        rs_scn_kind_t back;
        rs_scenario_defaults(&o);
        o.kind = (rs_scn_kind_t)k;
        o.cycles = 4;
        o.step_deg = 5.0;
        o.q_full_j = g_q;
        ok &= rs_scenario_kind(rs_scenario_name(o.kind), &back, &err) == RS_OK && back == o.kind;
        if (rs_scenario_log(&g_cfg, &o, &l, NULL, &err) != RS_OK) {
            printf("  %s: %s\n", rs_scenario_name(o.kind), err.msg);
            ok = 0;
            continue;
        }
        ok &= l.n == (size_t)4 * 144u && l.t_oil_k != NULL && l.t_coolant_k != NULL;
        rs_log_free(&l);
    }
    RW_CHECK(ok);
}

int main(void)
{
    char path[1024];
    rs_err_t err;
    snprintf(path, sizeof path, "%s/host_sim/engines/study_5ring.ini", srcdir());
    rw_test_begin(out, "scenario");
    if (rs_config_load(path, &g_cfg, &err) != RS_OK || rs_trace_calibrate(&g_cfg, &g_q, &err) != RS_OK) {
        rw_test_fail("load and calibrate the study engine", err.msg);
        return rw_test_end();
    }
    RW_RUN(test_steady);
    RW_RUN(test_warmup);
    RW_RUN(test_ramp);
    RW_RUN(test_loadstep_misfire);
    RW_RUN(test_noise);
    RW_RUN(test_idle_overspeed_overload);
    RW_RUN(test_faults);
    RW_RUN(test_errors);
    RW_RUN(test_every_scenario_coarse);
    return rw_test_end();
}
