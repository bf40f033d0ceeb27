/* Multi-cycle engine logs (rs_log.h): every error path with its one line FILE:LINE, cycle
 * splitting at the wrap, NaN kept, CSV write -> read round trip, the one-cycle trace, and candump -L
 * logs decoded with rw_proto (the syntax variants of can-utils lib.h parse_canframe, padding and
 * NaN slots, skipped frames).  The can-utils tools themselves are the peer in
 * tests/sh/test_ringsim_log.sh.  Run: build/tests/test_log (from the repository root or with RW_SRCDIR). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rw_test.h"
#include "rs_candump.h"
#include "rs_config.h"
#include "rs_engine_bus.h"
#include "rs_log.h"
#include "rs_trace.h"
#include "rs_util.h"
#include "rw_proto.h"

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

#define HDR6 "time_s,crank_deg,p_cyl_pa,speed_rpm,t_oil_k,t_coolant_k\n"
#define HDR4 "time_s,crank_deg,p_cyl_pa,speed_rpm\n"

/* text must fail with a message starting "NAME:LINE: " and containing want */
static void expect_error(const char *text, int line, const char *want)
{
    rs_log_t log;
    rs_err_t err;
    char prefix[64];
    rs_status_t st = rs_log_parse("t.csv", text, &log, &err);
    snprintf(prefix, sizeof prefix, "t.csv:%d: ", line);
    RW_CHECK(st != RS_OK);
    RW_CHECK(strncmp(err.msg, prefix, strlen(prefix)) == 0);
    RW_CHECK(strstr(err.msg, want) != NULL);
    RW_CHECK(strchr(err.msg, '\n') == NULL);
    RW_CHECK(log.n == 0 && log.time_s == NULL && log.cycle_start == NULL);
    if (strncmp(err.msg, prefix, strlen(prefix)) != 0 || strstr(err.msg, want) == NULL) {
        printf("  got '%s', wanted '%s...%s'\n", err.msg, prefix, want);
    }
}

static void test_csv_valid(void)
{
    static const char text[] = "# a comment\n\n" HDR6
                               "0.000,700,1e5,1000,358.15,353.15\n"
                               "0.001,710,nan,1000,NaN,353.15\n"
                               "0.002,5,2e5,1000,358.15,nan\n"
                               "  0.003 , 15 , 3e5 , 1000 , 358.15 , 353.15 \r\n"
                               "# between\n"
                               "0.004,719,4e5,1001,358.15,353.15\n"
                               "0.005,1,5e5,1002,358.15,353.15\n";
    rs_log_t log;
    rs_err_t err;
    RW_CHECK(rs_log_parse("t.csv", text, &log, &err) == RS_OK);
    RW_CHECK(log.n == 6 && log.src == RS_LOG_CSV && log.periodic == 0);
    RW_CHECK(log.t_oil_k != NULL && log.t_coolant_k != NULL);
    RW_CHECK(isnan(log.p_pa[1]) && isnan(log.t_oil_k[1]) && isnan(log.t_coolant_k[2]));
    RW_CHECK(log.n_cycles == 3);
    RW_CHECK(log.cycle_start[0] == 0 && log.cycle_start[1] == 2 && log.cycle_start[2] == 5 && log.cycle_start[3] == 6);
    RW_CHECK_NEAR(log.theta_deg[2], 725.0, 0.0, 0.0);
    RW_CHECK_NEAR(log.theta_deg[4], 1439.0, 0.0, 0.0);
    RW_CHECK_NEAR(log.theta_deg[5], 1441.0, 0.0, 0.0);
    RW_CHECK_NEAR(log.p_pa[3], 3e5, 0.0, 0.0);
    rs_log_free(&log);
    rs_log_free(&log); /* empty: no-op */
    RW_CHECK(rs_log_parse("t.csv", HDR4 "0,0,1e5,1000\n0.1,1,1e5,1000\n", &log, &err) == RS_OK);
    RW_CHECK(log.n == 2 && log.t_oil_k == NULL && log.t_coolant_k == NULL && log.n_cycles == 1);
    rs_log_free(&log);
}

/* a faulty encoder going back by less than 360 deg is no wrap; by more it is */
static void test_wrap_and_backwards(void)
{
    static const char text[] = HDR4 "0.0,100,1e5,1000\n0.1,90,1e5,1000\n0.2,450,1e5,1000\n0.3,91,1e5,1000\n"
                               "0.4,92,1e5,1000\n0.5,600,1e5,1000\n0.6,239.99,1e5,1000\n";
    rs_log_t log;
    rs_err_t err;
    RW_CHECK(rs_log_parse("t.csv", text, &log, &err) == RS_OK);
    /* 100 -> 90 back 10 (kept); 450 -> 91 back 359 (kept); 600 -> 239.99 back 360.01 (wrap) */
    RW_CHECK(log.n_cycles == 2 && log.cycle_start[1] == 6);
    RW_CHECK_NEAR(log.theta_deg[1], 90.0, 0.0, 0.0);
    RW_CHECK_NEAR(log.theta_deg[6], 959.99, 1e-9, 0.0);
    rs_log_free(&log);
}

static void test_csv_errors(void)
{
    char longline[700];
    memset(longline, '1', sizeof longline);
    memcpy(longline, HDR4, strlen(HDR4));
    longline[sizeof longline - 1] = '\0';
    expect_error(HDR6 "0,0,1e5,1000,358,353\n0.1,1,1e5,1000,358\n", 3, "expected 6 comma-separated fields, got 5");
    expect_error(HDR4 "0,0,1e5\n", 2, "truncated line");
    expect_error(HDR4 "0,0,1e5,1000,7\n", 2, "expected 4 comma-separated fields, got 5");
    expect_error(HDR4 "0,0,1e5x,1000\n", 2, "field 'p_cyl_pa': expected a number or nan, got '1e5x'");
    expect_error(HDR4 "0,0,,1000\n", 2, "field 'p_cyl_pa'");
    expect_error(HDR4 "nan,0,1e5,1000\n", 2, "field 'time_s': expected a number, got 'nan'");
    expect_error(HDR4 "0,nan,1e5,1000\n", 2, "field 'crank_deg': expected a number, got 'nan'");
    expect_error(HDR4 "0,0,1e5,1e999\n", 2, "field 'speed_rpm': expected a number");
    expect_error(HDR4 "0,0,1e5,1000\n0,1,1e5,1000\n", 3, "field 'time_s': expected > 0 (strictly increasing)");
    expect_error(HDR4 "0,0,1e5,1000\n-1,1,1e5,1000\n", 3, "strictly increasing");
    expect_error(HDR4 "0,720,1e5,1000\n", 2, "field 'crank_deg': expected a number in [0, 720), got 720");
    expect_error(HDR4 "0,-0.5,1e5,1000\n", 2, "field 'crank_deg': expected a number in [0, 720)");
    expect_error(HDR4 "0,0,1e5,0\n", 2, "field 'speed_rpm': expected a number in (0, 20000], got 0");
    expect_error(HDR4 "0,0,1e5,-3\n", 2, "field 'speed_rpm': expected a number in (0, 20000]");
    expect_error(HDR4 "0,0,2e9,1000\n", 2, "field 'p_cyl_pa': expected a number in (-1e9, 1e9) Pa or nan");
    expect_error(HDR6 "0,0,1e5,1000,85,353\n", 2, "field 't_oil_k': expected a number in [150, 1000] K or nan");
    expect_error(HDR6 "0,0,1e5,1000,358,1e4\n", 2, "field 't_coolant_k'");
    expect_error("time_s,crank_deg,p_cyl_pa\n0,0,1\n", 1, "expected header 'time_s,crank_deg,p_cyl_pa,speed_rpm'");
    expect_error("", 1, "empty log");
    expect_error("# only a comment\n\n", 1, "empty log");
    expect_error(HDR4, 1, "empty log (no samples)");
    expect_error(HDR4 "# nothing\n", 2, "empty log (no samples)");
    expect_error(longline, 2, "line longer than 511 characters");
}

static void test_too_many_samples(void)
{
    static const char text[] = HDR4 "0,0,1e5,1000\n0.1,1,1e5,1000\n0.2,2,1e5,1000\n0.3,3,1e5,1000\n";
    rs_log_t log;
    rs_err_t err;
    RW_CHECK(rs_log_parse_max("t.csv", text, 3, &log, &err) == RS_E_VALUE);
    RW_CHECK(strcmp(err.msg, "t.csv:5: more than 3 samples") == 0);
    RW_CHECK(log.n == 0);
    RW_CHECK(rs_log_parse_max("t.csv", text, 4, &log, &err) == RS_OK && log.n == 4);
    rs_log_free(&log);
}

static void test_load_errors(void)
{
    rs_log_t log;
    rs_err_t err;
    RW_CHECK(rs_log_load("/nonexistent/dir/x.csv", &log, &err) == RS_E_IO);
    RW_CHECK(strstr(err.msg, "/nonexistent/dir/x.csv: cannot open") == err.msg);
    RW_CHECK(rs_log_parse(NULL, "", &log, &err) == RS_E_ARG);
}

/* the one-cycle trace format, read through rs_trace_parse: one periodic cycle */
static void test_trace_input(void)
{
    static const char tr[] = "crank_deg,p_cyl_pa,speed_rpm\n0,1e5,1200\n360,1e7,1200\n540,2e5,1200\n";
    rs_log_t log;
    rs_err_t err;
    RW_CHECK(rs_log_parse("t.csv", tr, &log, &err) == RS_OK);
    RW_CHECK(log.n == 3 && log.src == RS_LOG_CSV_CYCLE && log.periodic == 1 && log.n_cycles == 1);
    RW_CHECK(log.t_oil_k == NULL);
    RW_CHECK_NEAR(log.time_s[1], 360.0 / (6.0 * 1200.0), 1e-15, 0.0);
    RW_CHECK_NEAR(log.speed_rpm[2], 1200.0, 0.0, 0.0);
    rs_log_free(&log);
    /* the trace reader's own errors and line numbers; no speed: no time */
    RW_CHECK(rs_log_parse("t.csv", "crank_deg,p_cyl_pa,speed_rpm\n0,1e5,1200\n0,1e5,1200\n", &log, &err) != RS_OK);
    RW_CHECK(strstr(err.msg, "t.csv:3: field 'crank_deg'") == err.msg);
    RW_CHECK(rs_log_parse("t.csv", "crank_deg,p_cyl_pa\n0,1e5\n360,1e7\n", &log, &err) == RS_E_VALUE);
    RW_CHECK(strstr(err.msg, "needs the speed_rpm column") != NULL);
    RW_CHECK(rs_log_parse_max("t.csv", tr, 2, &log, &err) == RS_E_VALUE);
    RW_CHECK(strstr(err.msg, "more than 2 samples") != NULL);
}

/* write -> read -> write: the same values to the printed digits, the same bytes */
static void test_round_trip(void)
{
    rs_trace_t tr;
    rs_log_t a;
    rs_log_t b;
    rs_err_t err;
    char *t1 = NULL;
    char *t2 = NULL;
    size_t n1 = 0;
    size_t n2 = 0;
    size_t i;
    int ok = 1;
    FILE *f;
    RW_CHECK(rs_trace_synth(&g_cfg, 0.8, 900.0, 1.0, &tr, NULL, &err) == RS_OK);
    RW_CHECK(rs_log_from_trace(&tr, 0.0, &a, &err) == RS_OK);
    rs_trace_free(&tr);
    /* temperatures and NaN, as a log of the ECU's inputs has them */
    a.t_oil_k = (double *)malloc(a.n * sizeof(double));
    a.t_coolant_k = (double *)malloc(a.n * sizeof(double));
    for (i = 0; i < a.n; ++i) {
        a.t_oil_k[i] = 330.0 + 1e-3 * (double)i;
        a.t_coolant_k[i] = i == 7 ? NAN : 350.125;
    }
    a.p_pa[100] = NAN;
    a.p_pa[101] = -NAN; /* printf's "-nan": written as nan */
    f = open_memstream(&t1, &n1);
    RW_CHECK(rs_log_write_csv(f, &a) == RS_OK);
    fclose(f);
    RW_CHECK(strstr(t1, "-nan") == NULL);
    RW_CHECK(rs_log_parse("rt.csv", t1, &b, &err) == RS_OK);
    RW_CHECK(b.n == a.n && b.n_cycles == 1 && b.t_oil_k != NULL);
    for (i = 0; i < a.n && b.n == a.n; ++i) {
        ok &= fabs(b.time_s[i] - a.time_s[i]) <= 1e-9 && fabs(b.crank_deg[i] - a.crank_deg[i]) <= 1e-6;
        ok &= (isnan(a.p_pa[i]) && isnan(b.p_pa[i])) || fabs(b.p_pa[i] - a.p_pa[i]) <= 1e-8 * fabs(a.p_pa[i]);
        ok &= b.speed_rpm[i] == a.speed_rpm[i] && fabs(b.t_oil_k[i] - a.t_oil_k[i]) <= 1e-6;
        ok &= (isnan(a.t_coolant_k[i]) && isnan(b.t_coolant_k[i])) || b.t_coolant_k[i] == a.t_coolant_k[i];
    }
    RW_CHECK(ok);
    f = open_memstream(&t2, &n2);
    RW_CHECK(rs_log_write_csv(f, &b) == RS_OK);
    fclose(f);
    RW_CHECK(n1 == n2 && strcmp(t1, t2) == 0);
    free(t1);
    free(t2);
    rs_log_free(&a);
    rs_log_free(&b);
}

/* ---- candump -L ---------------------------------------------------------------------- */

/* a small log: 1.5 cycles at 1 deg from a synthetic trace, temperatures, a NaN run */
static void small_log(rs_log_t *l, size_t n, int nan_at)
{
    rs_trace_t tr;
    rs_err_t err;
    size_t i;
    (void)rs_trace_synth(&g_cfg, 1.0, 1000.0, 1.0, &tr, NULL, &err);
    memset(l, 0, sizeof *l);
    l->n = n;
    l->time_s = (double *)malloc(n * sizeof(double));
    l->crank_deg = (double *)malloc(n * sizeof(double));
    l->p_pa = (double *)malloc(n * sizeof(double));
    l->speed_rpm = (double *)malloc(n * sizeof(double));
    l->t_oil_k = (double *)malloc(n * sizeof(double));
    l->t_coolant_k = (double *)malloc(n * sizeof(double));
    for (i = 0; i < n; ++i) {
        l->time_s[i] = (double)i / 6000.0; /* 1000 rpm: 1/6 ms a degree */
        l->crank_deg[i] = (double)(i % 720);
        l->p_pa[i] = tr.p_pa[i % 720];
        l->speed_rpm[i] = 1000.0;
        l->t_oil_k[i] = 358.15;
        l->t_coolant_k[i] = 353.15;
    }
    for (i = 0; nan_at >= 0 && i < 5; ++i) {
        l->p_pa[(size_t)nan_at + i] = NAN;
    }
    rs_trace_free(&tr);
    (void)rs_log_index(l, &err);
}

static char *to_candump(const rs_log_t *l, int fd)
{
    char *t = NULL;
    size_t n = 0;
    rs_err_t err;
    FILE *f = open_memstream(&t, &n);
    if (rs_engine_log_candump(f, l, fd, "vcan0", 1.7e9, NULL, &err) != RS_OK) {
        printf("  candump: %s\n", err.msg);
    }
    fclose(f);
    return t;
}

/* decoded b against the log a that was encoded: crank exact, pressure to the 500 Pa bit, time to
 * the 1 us of the frame stamp, the speed and temperatures to their bits */
static int same_as_encoded(const rs_log_t *a, const rs_log_t *b, double t0_s)
{
    size_t i;
    int ok = b->n == a->n && b->src == RS_LOG_CANDUMP && b->t_oil_k != NULL;
    for (i = 0; ok && i < a->n; ++i) {
        ok &= b->crank_deg[i] == a->crank_deg[i];
        ok &= (isnan(a->p_pa[i]) && isnan(b->p_pa[i])) || fabs(b->p_pa[i] - a->p_pa[i]) <= 250.0;
        ok &= fabs(b->time_s[i] - t0_s - a->time_s[i]) <= 1.5e-6;
        ok &= b->speed_rpm[i] == a->speed_rpm[i];
        ok &= fabs(b->t_oil_k[i] - a->t_oil_k[i]) <= 0.016 && fabs(b->t_coolant_k[i] - a->t_coolant_k[i]) <= 0.5;
        if (!ok) {
            printf("  sample %lu: %.9g %.9g %.9g vs %.9g %.9g %.9g\n", (unsigned long)i, b->time_s[i] - t0_s,
                   b->crank_deg[i], b->p_pa[i], a->time_s[i], a->crank_deg[i], a->p_pa[i]);
        }
    }
    return ok;
}

static void test_candump_classic_and_fd(void)
{
    rs_log_t a;
    rs_log_t b;
    rs_err_t err;
    int fd;
    small_log(&a, 1080, 357); /* NaN 357..361 around TDC */
    for (fd = 0; fd <= 1; ++fd) {
        char *t = to_candump(&a, fd);
        RW_CHECK(t != NULL && strncmp(t, "(1700000000.", 12) == 0);
        RW_CHECK(rs_log_parse("c.log", t, &b, &err) == RS_OK);
        RW_CHECK(same_as_encoded(&a, &b, 1.7e9));
        RW_CHECK(isnan(b.p_pa[357]) && isnan(b.p_pa[361]) && !isnan(b.p_pa[362]));
        RW_CHECK(b.n_cycles == 2 && b.cycle_start[1] == 720);
        RW_CHECK(b.frames_skipped == 0 && b.samples_skipped == 0);
        rs_log_free(&b);
        free(t);
    }
    rs_log_free(&a);
}

/* a run of NaN at the end of a frame is kept when the next frame starts after it; the slots past
 * the log's last sample are padding */
static void test_candump_nan_tail_and_padding(void)
{
    rs_log_t a;
    rs_log_t b;
    rs_err_t err;
    char *t;
    small_log(&a, 75, 25); /* FD: frames 0..29 (NaN 25..29 at its end), 30..59, 60..74 + 15 padding slots */
    t = to_candump(&a, 1);
    RW_CHECK(rs_log_parse("c.log", t, &b, &err) == RS_OK);
    RW_CHECK(b.n == 75 && isnan(b.p_pa[29]) && !isnan(b.p_pa[30]));
    RW_CHECK(same_as_encoded(&a, &b, 1.7e9));
    rs_log_free(&b);
    free(t);
    rs_log_free(&a);
}

/* the same frames in the other spellings of can-utils' format give the same log */
/* receive jitter: a frame stamped 0.4 ms late (over two slots at 1000 rpm) is bounded by the next
 * frame's stamp less the crank advance: its samples back at their times */
static void test_candump_late_frame(void)
{
    rs_log_t a;
    rs_log_t b;
    rs_err_t err;
    char *t;
    char *q;
    int k;
    small_log(&a, 200, -1);
    memset(&b, 0, sizeof b);
    t = to_candump(&a, 0);
    q = t;
    for (k = 0; k < 12 && q != NULL; ++k) { /* the 10th pressure frame */
        q = strstr(q + 1, " vcan0 08FF4000#");
    }
    if (q != NULL) {
        char *ts = q;
        unsigned long us;
        while (ts > t && ts[-1] != '(') {
            --ts;
        }
        us = strtoul(ts + 11, NULL, 10) + 400u;
        ts[11 + snprintf(ts + 11, 7, "%06lu", us)] = ')';
    }
    RW_CHECK(q != NULL && rs_log_parse("j.log", t, &b, &err) == RS_OK);
    RW_CHECK(b.n == 200 && b.frames_late == 1);
    if (b.n == 200) {
        size_t i;
        int ok = 1;
        for (i = 1; i < b.n; ++i) {
            ok &= b.time_s[i] > b.time_s[i - 1] && b.crank_deg[i] == a.crank_deg[i];
        }
        RW_CHECK(ok);
        /* the late frame's slots (samples 22, 23) at their times again */
        RW_CHECK(same_as_encoded(&a, &b, 1.7e9));
    } else {
        printf("  %s\n", err.msg);
    }
    rs_log_free(&b);
    free(t);
    rs_log_free(&a);
}

static void test_candump_syntax_variants(void)
{
    rw_msg_eec1_t e = {1000.0f, 1u, {0u, 0u, 0u}};
    rw_msg_pcyl_t m;
    rw_can_frame_t fe;
    rw_can_frame_t fp;
    rw_can_frame_t fq;
    char le[RS_CANDUMP_LINE_MAX];
    char lp[RS_CANDUMP_LINE_MAX];
    char lq[RS_CANDUMP_LINE_MAX];
    char text[4096];
    char *s;
    rs_log_t b;
    rs_err_t err;
    size_t i;
    memset(&m, 0, sizeof m);
    m.crank0_raw = 100u * 50u;
    m.step_code = 2u;
    m.n_slots = 2u;
    m.p_raw[0] = 200u;
    m.p_raw[1] = 202u;
    (void)rw_proto_enc_eec1(&e, RW_SA_ENGINE, &fe);
    (void)rw_proto_enc_pcyl(&m, 0, RW_SA_ENGINE, &fp);
    m.counter = 1u;
    m.crank0_raw = 102u * 50u;
    (void)rw_proto_enc_pcyl(&m, 1, RW_SA_ENGINE, &fq);
    (void)rs_candump_format(le, sizeof le, 5000000u, "can0", &fe);
    (void)rs_candump_format(lp, sizeof lp, 5001000u, "can0", &fp);
    (void)rs_candump_format(lq, sizeof lq, 5002000u, "can0", &fq);
    RW_CHECK(strcmp(le, "(0000000005.000000) can0 0CF00400#FFFFFF401FFFFFFF") == 0);
    RW_CHECK(strstr(lq, "08FF6000##1") != NULL);
    /* lower case, dots between bytes, nanoseconds, FD flags 5 (FDF | BRS), the direction field */
    for (s = lp; *s != '\0'; ++s) {
        *s = (char)(*s >= 'A' && *s <= 'F' ? *s - 'A' + 'a' : *s);
    }
    snprintf(text, sizeof text, "%s\n  %.36s.%s R\n", le, lp, lp + 36);
    {
        char *h = strstr(lq, "##1");
        char *ts = strstr(lq, ")");
        h[2] = '5';
        snprintf(text + strlen(text), sizeof text - strlen(text), "(0000000005.002000123%s T\n", ts);
    }
    RW_CHECK(rs_log_parse("v.log", text, &b, &err) == RS_OK);
    /* 2 classic samples, then the FD frame's 2: its 28 "not available" slots at the log's end are padding */
    RW_CHECK(b.n == 4 && b.t_oil_k == NULL);
    for (i = 0; i < 4 && b.n == 4; ++i) {
        RW_CHECK_NEAR(b.crank_deg[i], 100.0 + (double)i, 0.0, 0.0);
        RW_CHECK_NEAR(b.p_pa[i], 500.0 * (i % 2 ? 202.0 : 200.0), 0.0, 0.0);
        RW_CHECK_NEAR(b.speed_rpm[i], 1000.0, 0.0, 0.0);
    }
    if (b.n == 4) {
        RW_CHECK_NEAR(b.time_s[0], 5.001 - 1.0 / 6000.0, 1e-9, 0.0);
        RW_CHECK_NEAR(b.time_s[3], 5.002, 1e-9, 0.0); /* ns beyond the us dropped */
    } else {
        printf("  %s\n%s", err.msg, text);
    }
    rs_log_free(&b);
}

static void expect_candump_error(const char *text, int line, const char *want)
{
    rs_log_t log;
    rs_err_t err;
    char prefix[64];
    snprintf(prefix, sizeof prefix, "d.log:%d: ", line);
    RW_CHECK(rs_log_parse("d.log", text, &log, &err) != RS_OK);
    RW_CHECK(strncmp(err.msg, prefix, strlen(prefix)) == 0 && strstr(err.msg, want) != NULL);
    if (strncmp(err.msg, prefix, strlen(prefix)) != 0 || strstr(err.msg, want) == NULL) {
        printf("  got '%s', wanted '%s...%s'\n", err.msg, prefix, want);
    }
    RW_CHECK(log.n == 0);
}

static void test_candump_errors_and_skips(void)
{
    rs_log_t a;
    rs_log_t b;
    rs_err_t err;
    char *t;
    char *bad;
    char *l3;
    size_t n;
    expect_candump_error("(1.5 can0 0CF00400#FFFFFF401FFFFFFF\n", 1, "expected a timestamp '(SEC.USEC)'");
    expect_candump_error("(1.5) can0\n", 1, "candump -L line");
    expect_candump_error("(1.5) can0 0CF0040#FF\n", 1, "identifier of 3 or 8 hex digits");
    expect_candump_error("(1.5) can0 0CF00400#FFF\n", 1, "data bytes");
    expect_candump_error("(1.5) can0 0CF00400#FFFFFF401FFFFFFF00\n", 1, "0..8 data bytes");
    expect_candump_error("(1.5) can0 08FF6000##1FF\n", 1, "PCYL_FD frame: wrong length or flags");
    expect_candump_error("(1.5) can0 0CF00400#FFFFFF401FFFFFFF\n(1.6) can0 0CF00400#FF\n", 2, "EEC1 frame: wrong length");
    small_log(&a, 40, -1);
    t = to_candump(&a, 0);
    n = strlen(t);
    /* a corrupted CRC in the 3rd line (a PCYL frame): an error at its line */
    bad = (char *)malloc(n + 1);
    memcpy(bad, t, n + 1);
    l3 = strchr(strchr(bad, '\n') + 1, '\n') + 1;
    RW_CHECK(strstr(l3, "08FF4000#") == strchr(l3, '#') - 8);
    {
        char *d = strchr(l3, '#') + 1;
        d[0] = d[0] == '0' ? '1' : '0';
    }
    expect_candump_error(bad, 3, "PCYL frame: E2E CRC or counter wrong");
    /* an EEC1 of 0 rpm before pressure frames */
    {
        rw_msg_eec1_t e = {0.0f, 1u, {0u, 0u, 0u}};
        rw_can_frame_t f;
        char l0[RS_CANDUMP_LINE_MAX];
        char *txt = (char *)malloc(n + RS_CANDUMP_LINE_MAX + 2);
        char *second = strchr(t, '\n') + 1; /* after the first EEC1 */
        (void)rw_proto_enc_eec1(&e, RW_SA_ENGINE, &f);
        (void)rs_candump_format(l0, sizeof l0, 1700000000u * 1000000ull, "vcan0", &f);
        snprintf(txt, n + RS_CANDUMP_LINE_MAX + 2, "%s\n%s", l0, second);
        expect_candump_error(txt, 3, "field 'speed_rpm': expected a number in (0, 20000], got 0");
        /* without any EEC1: no sample has a speed */
        {
            const char *p = t;
            size_t k = 0;
            while (*p != '\0') {
                const char *nl = strchr(p, '\n');
                const size_t len = (size_t)(nl - p) + 1;
                if (strstr(p, "0CF00400#") == NULL || strstr(p, "0CF00400#") > nl) {
                    memcpy(txt + k, p, len);
                    k += len;
                }
                p = nl + 1;
            }
            txt[k] = '\0';
        }
        RW_CHECK(rs_log_parse("d.log", txt, &b, &err) == RS_E_VALUE);
        RW_CHECK(strstr(err.msg, "empty log (no pressure sample after a valid EEC1 speed)") != NULL);
        free(txt);
    }
    /* foreign frames (standard id, another source address, another PGN, error and remote frames)
     * are skipped and counted; the samples are those of the clean log */
    {
        size_t m = n + 512;
        char *txt = (char *)malloc(m);
        snprintf(txt, m, "(1699999999.000000) vcan0 123#11\n(1699999999.000001) vcan0 18FF23A0#0102030405060708\n"
                         "(1699999999.000002) vcan0 18FECA00#00\n(1699999999.000003) vcan0 20000004#0000000000000000\n"
                         "(1699999999.000004) vcan0 18EA00F9#R\n%s", t);
        RW_CHECK(rs_log_parse("d.log", txt, &b, &err) == RS_OK);
        RW_CHECK(b.frames_skipped == 5 && same_as_encoded(&a, &b, 1.7e9));
        rs_log_free(&b);
        free(txt);
    }
    free(bad);
    free(t);
    rs_log_free(&a);
}

int main(void)
{
    char path[1024];
    rs_err_t err;
    snprintf(path, sizeof path, "%s/host_sim/engines/study_5ring.ini", srcdir());
    rw_test_begin(out, "log");
    if (rs_config_load(path, &g_cfg, &err) != RS_OK) {
        rw_test_fail("load the study engine file", err.msg);
        return rw_test_end();
    }
    RW_RUN(test_csv_valid);
    RW_RUN(test_wrap_and_backwards);
    RW_RUN(test_csv_errors);
    RW_RUN(test_too_many_samples);
    RW_RUN(test_load_errors);
    RW_RUN(test_trace_input);
    RW_RUN(test_round_trip);
    RW_RUN(test_candump_classic_and_fd);
    RW_RUN(test_candump_nan_tail_and_padding);
    RW_RUN(test_candump_late_frame);
    RW_RUN(test_candump_syntax_variants);
    RW_RUN(test_candump_errors_and_skips);
    return rw_test_end();
}
