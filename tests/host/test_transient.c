/*
 * The transient reference (host_sim/solver/cycle/rs_transient): the pack stepped through a
 * multi-cycle log.  Checked against the periodic reference (rs_cycle + rs_wear) where the
 * log repeats one cycle, against the periodic state at the new speed after a speed step, and
 * for the samples it cannot use as logged (NaN, encoder backwards).  Rigid faces, nx 40, 1 deg.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rs_cycle_cli.h"
#include "rs_pipeline.h"
#include "rs_transient.h"
#include "rs_wear.h"
#include "rw_test.h"

static void out(const char *s) { fputs(s, stdout); }

static const char *engine_path(void)
{
    static char p[4096];
    const char *d = getenv("RW_SRCDIR");
    snprintf(p, sizeof p, "%s/host_sim/engines/study_5ring.ini", d != NULL ? d : ".");
    return p;
}

#define NCYC 3
#define WEAR_DZ_M 2.0e-3

static rs_pipeline_t g_pl;      /* periodic set-up on the 1-deg trace at the engine's speed */
static rs_pipeline_t g_pl_half; /* the same trace at half speed */
static int g_have;
static rs_trace_t g_tr;         /* the 1-deg trace */

static void opt_of(rs_cycle_opt_t *opt)
{
    rs_cycle_opt_default(opt);
    opt->nx = 40;
    opt->ny = 1;
    opt->ny_elastic = 0;
    opt->cycles = 6;
    opt->n_snap = 0;
}

/* a log of the 1-deg trace: n_cyc cycles, cycle c at rpm[c] (rs_log_tile) */
static int log_make(rs_log_t *log, int n_cyc, const double *rpm)
{
    rs_err_t err;
    return rs_log_tile(&g_tr, n_cyc, rpm, NULL, NULL, log, &err) == RS_OK ? 0 : -1;
}

static int periodic(const rs_pipeline_t *pl, rs_cycle_res_t *res)
{
    rs_cycle_opt_t opt;
    rs_cycle_shapes_t sh;
    rs_err_t err;
    int rc;
    opt_of(&opt);
    opt.keep_p_asp = 1;
    if (rs_cycle_shapes_init(&sh, &pl->cfg, 0, &err) != RS_OK) {
        return -1;
    }
    rc = rs_cycle_run(&pl->cfg, &pl->gas, &opt, &sh.cg, res, &err);
    rs_cycle_shapes_free(&sh);
    if (rc != RS_OK) {
        fprintf(stdout, "  %s\n", err.msg);
    }
    return rc;
}

static int transient(const rs_log_t *log, rs_trans_res_t *res)
{
    rs_cycle_opt_t opt;
    rs_cycle_shapes_t sh;
    rs_err_t err;
    int rc;
    opt_of(&opt);
    if (rs_cycle_shapes_init(&sh, &g_pl.cfg, 0, &err) != RS_OK) {
        return -1;
    }
    rc = rs_trans_run(&g_pl.cfg, log, 0, &g_pl.gas, &opt, &sh.cg, WEAR_DZ_M, res, &err);
    rs_cycle_shapes_free(&sh);
    if (rc != RS_OK) {
        fprintf(stdout, "  %s\n", err.msg);
    }
    return rc;
}

/* largest |h_min| difference [m] and |w_asp| difference relative to the cycle's peak, over the
 * log's cycle c against the periodic result (step s of res holds crank (s + 1) deg; log
 * sample k of a cycle holds crank k deg) */
static void diff_cycle(const rs_trans_res_t *t, const rs_cycle_res_t *p, size_t c, int ring, double *dh, double *dw)
{
    size_t k;
    double wmax = 0.0, dwa = 0.0;
    *dh = 0.0;
    for (k = 0; k < 720; ++k) {
        const rs_trans_rec_t *r = &t->rec[ring][c * 720 + k];
        const rs_ringdyn_out_t *o = &p->out[ring][(k + 719) % 720];
        *dh = fmax(*dh, fabs(r->h_min_m - o->h_min_m));
        dwa = fmax(dwa, fabs(r->w_asp_n - o->w_asp_n));
        wmax = fmax(wmax, o->w_asp_n);
    }
    *dw = wmax > 0.0 ? dwa / wmax : dwa;
}

static void test_periodic_log_is_the_periodic_cycle(void)
{
    const double rpm[NCYC] = {g_pl.rpm, g_pl.rpm, g_pl.rpm};
    rs_log_t log;
    rs_trans_res_t t;
    rs_cycle_res_t p;
    rs_wear_t w;
    rs_err_t err;
    int r, iz;
    size_t c;
    RW_CHECK(g_have);
    if (!g_have || log_make(&log, NCYC, rpm) != 0) {
        return;
    }
    RW_CHECK(periodic(&g_pl, &p) == RS_OK);
    RW_CHECK(transient(&log, &t) == RS_OK);
    for (c = 0; c < NCYC; ++c) {
        RW_CHECK(t.cyc[c].complete == 1 && t.cyc[c].bridged == 0 && t.cyc[c].skipped == 0);
        for (r = 0; r < g_pl.cfg.rings; ++r) {
            double dh, dw;
            const double sig = sqrt(g_pl.cfg.ring[r].sigma_m * g_pl.cfg.ring[r].sigma_m +
                                    g_pl.cfg.liner_sigma_m * g_pl.cfg.liner_sigma_m);
            diff_cycle(&t, &p, c, r, &dh, &dw);
            fprintf(stdout, "  cycle %zu ring %d: |dh_min| %.2e sigma, |dW_A| %.2e of peak, failed %d\n", c, r + 1,
                    dh / sig, dw, t.cyc[c].failed[r]);
            RW_CHECK(t.cyc[c].failed[r] == 0);
            /* the same physics stepped the same way; only the gas path differs (sample by sample
             * against the periodic rows): measured <= 3.9e-4 sigma (ring 1) and 6e-6 of the peak */
            RW_CHECK(dh < 1e-3 * sig);
            RW_CHECK(dw < 1e-4);
        }
    }
    /* the liner wear of each cycle: the periodic cycle's by rs_wear_add_cycle on the same bins */
    RW_CHECK(rs_wear_init(&w, &g_pl.cfg, &p, WEAR_DZ_M, 1, &err) == RS_OK);
    RW_CHECK(rs_wear_add_cycle(&w, &g_pl.cfg, &p, g_pl.cfg.wear_kappa, 1.0, &err) == RS_OK);
    RW_CHECK(w.nz == t.nz);
    for (c = 1; c < NCYC; ++c) {
        double wmax = 0.0, dmax = 0.0;
        for (iz = 0; iz < w.nz && iz < t.nz; ++iz) {
            const double ref = rs_wear_liner_m(&w, -1, iz, 0);
            wmax = fmax(wmax, ref);
            dmax = fmax(dmax, fabs(t.liner_wear_m[c * (size_t)t.nz + (size_t)iz] - ref));
        }
        fprintf(stdout, "  cycle %zu liner wear: max %.4e m, |diff| %.2e of it\n", c, wmax, dmax / wmax);
        RW_CHECK(wmax > 0.0 && dmax < 1e-5 * wmax); /* measured 1.0e-6 */
        for (r = 0; r < g_pl.cfg.rings; ++r) {
            const rs_ring_t *rc = &g_pl.cfg.ring[r];
            const double ref = w.ring_volume_m3[r] / (rc->axial_height_m * (RS_PI * g_pl.cfg.bore_m - rc->gap_width_m));
            RW_CHECK(fabs(t.cyc[c].ring_wear_m[r] - ref) <= 1e-3 * ref + 1e-30);
        }
    }
    rs_wear_free(&w);
    rs_cycle_res_free(&p);
    rs_trans_res_free(&t);
    rs_log_free(&log);
}

static void test_speed_step_settles_to_the_new_periodic_state(void)
{
    const double rpm[NCYC + 2] = {g_pl.rpm, g_pl_half.rpm, g_pl_half.rpm, g_pl_half.rpm, g_pl_half.rpm};
    rs_log_t log;
    rs_trans_res_t t;
    rs_cycle_res_t p;
    int r;
    RW_CHECK(g_have);
    if (!g_have || log_make(&log, NCYC + 2, rpm) != 0) {
        return;
    }
    RW_CHECK(periodic(&g_pl_half, &p) == RS_OK);
    RW_CHECK(transient(&log, &t) == RS_OK);
    for (r = 0; r < g_pl.cfg.rings; ++r) {
        double dh1, dw1, dh4, dw4, dh0, dw0;
        const double sig = sqrt(g_pl.cfg.ring[r].sigma_m * g_pl.cfg.ring[r].sigma_m +
                                g_pl.cfg.liner_sigma_m * g_pl.cfg.liner_sigma_m);
        diff_cycle(&t, &p, 0, r, &dh0, &dw0);
        diff_cycle(&t, &p, 1, r, &dh1, &dw1);
        diff_cycle(&t, &p, NCYC + 1, r, &dh4, &dw4);
        fprintf(stdout, "  ring %d against the half-speed periodic state: |dh_min| %.2e / %.2e / %.2e sigma "
                        "(cycles 0, 1, 4)\n", r + 1, dh0 / sig, dh1 / sig, dh4 / sig);
        /* the step is felt (cycle 0 ran at full speed: a different film) and it settles: the
         * chamber gas carries the step over a few cycles, the rings follow within one */
        RW_CHECK(dh0 > 10.0 * dh4);
        RW_CHECK(dh4 < 3e-2 * sig); /* measured 1.45e-2 (ring 1) .. 5.6e-5 sigma */
        RW_CHECK(t.cyc[NCYC + 1].failed[r] == 0);
    }
    rs_cycle_res_free(&p);
    rs_trans_res_free(&t);
    rs_log_free(&log);
}

static void test_unusable_samples_are_bridged_and_counted(void)
{
    const double rpm[NCYC] = {g_pl.rpm, g_pl.rpm, g_pl.rpm};
    rs_log_t log;
    rs_trans_res_t t;
    size_t k;
    int r;
    RW_CHECK(g_have);
    if (!g_have || log_make(&log, NCYC, rpm) != 0) {
        return;
    }
    for (k = 350; k < 370; ++k) {
        log.p_pa[720 + k] = NAN; /* 20 deg missing at the peak of cycle 1 */
    }
    log.crank_deg[720 + 500] = log.crank_deg[720 + 498]; /* the encoder repeats an angle */
    log.theta_deg[720 + 500] = log.theta_deg[720 + 498];
    RW_CHECK(transient(&log, &t) == RS_OK);
    RW_CHECK(t.cyc[1].bridged == 20);
    RW_CHECK(t.cyc[1].skipped == 1);
    RW_CHECK(t.cyc[1].complete == 0);
    RW_CHECK(t.cyc[0].complete == 1 && t.cyc[2].complete == 1);
    RW_CHECK(t.rec[0][720 + 500].used == 0 && t.rec[0][720 + 501].used == 1);
    for (r = 0; r < g_pl.cfg.rings; ++r) {
        RW_CHECK(isfinite(t.rec[r][720 + 360].h_min_m));
    }
    rs_trans_res_free(&t);
    rs_log_free(&log);
}

static void test_no_complete_cycle_is_an_error(void)
{
    const double rpm[1] = {1050.0};
    rs_log_t log;
    rs_trace_t tr;
    rs_err_t err;
    size_t c = 99;
    RW_CHECK(g_have);
    if (!g_have || log_make(&log, 1, rpm) != 0) {
        return;
    }
    log.p_pa[100] = NAN;
    RW_CHECK(rs_trans_start_cycle(&log, "x.csv", &c, &tr, &err) == RS_E_VALUE);
    RW_CHECK(strstr(err.msg, "x.csv: no complete cycle") != NULL);
    log.p_pa[100] = log.p_pa[99];
    RW_CHECK(rs_trans_start_cycle(&log, "x.csv", &c, &tr, &err) == RS_OK && c == 0 && tr.n == 720);
    rs_trace_free(&tr);
    rs_log_free(&log);
}

int main(void)
{
    rs_err_t err;
    char path[] = "/tmp/rw_test_transient_XXXXXX";
    rs_config_t cfg;
    rw_test_begin(out, "transient reference (host_sim/solver/cycle/rs_transient)");
    if (rs_config_load(engine_path(), &cfg, &err) == RS_OK &&
        rs_trace_synth(&cfg, 1.0, cfg.speed_rpm, 1.0, &g_tr, NULL, &err) == RS_OK) {
        const int fd = mkstemp(path);
        FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
        if (f != NULL && rs_trace_write(f, &g_tr) == RS_OK && fclose(f) == 0 &&
            rs_pipeline_run(engine_path(), path, 1.0, cfg.speed_rpm, NULL, &g_pl, &err) == RS_OK &&
            rs_pipeline_run(engine_path(), path, 1.0, 0.5 * cfg.speed_rpm, NULL, &g_pl_half, &err) == RS_OK) {
            g_have = 1;
        }
        unlink(path);
    }
    if (!g_have) {
        fprintf(stdout, "  set-up: %s\n", err.msg);
    }
    RW_RUN(test_periodic_log_is_the_periodic_cycle);
    RW_RUN(test_speed_step_settles_to_the_new_periodic_state);
    RW_RUN(test_unusable_samples_are_bridged_and_counted);
    RW_RUN(test_no_complete_cycle_is_an_error);
    if (g_have) {
        rs_pipeline_free(&g_pl);
        rs_pipeline_free(&g_pl_half);
    }
    rs_trace_free(&g_tr);
    return rw_test_end();
}
