/*
 * The liner temperature model in the reference ([liner] temperature = heat): the periodic cycle
 * runs the model's profile of its own trace, speed, coolant and oil (rs_pipeline), the transient
 * reference lags each cycle's quasi-steady profile by the wall (rs_transient, model/engine/rw_lt),
 * linear leaves everything as it was.  Rigid faces, coarse meshes: the temperatures are checked,
 * not the films' convergence.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rs_cycle_cli.h"
#include "rs_pipeline.h"
#include "rs_transient.h"
#include "rw_kin.h"
#include "rw_lt.h"
#include "rw_test.h"

static void out(const char *s) { fputs(s, stdout); }

static const char *engine_path(void)
{
    static char p[4096];
    const char *d = getenv("RW_SRCDIR");
    snprintf(p, sizeof p, "%s/host_sim/engines/study_5ring.ini", d != NULL ? d : ".");
    return p;
}

static char g_heat_ini[64] = "/tmp/rw_test_liner_heat_XXXXXX";
static char g_lin_ini[64] = "/tmp/rw_test_liner_lin_XXXXXX";
static rs_pipeline_t g_heat, g_lin; /* the synthetic full-load trace at rated speed */
static int g_have;

/* the study file with its [liner] temperature set to `model` (whatever it says now) */
static int write_variant(char *path, const char *model)
{
    FILE *in = fopen(engine_path(), "r");
    FILE *f;
    char line[1024];
    int fd, n = 0;
    if (in == NULL || (fd = mkstemp(path)) < 0 || (f = fdopen(fd, "w")) == NULL) {
        if (in != NULL) {
            fclose(in);
        }
        return -1;
    }
    while (fgets(line, sizeof line, in) != NULL) {
        if (strncmp(line, "temperature = ", 14) == 0) {
            fprintf(f, "temperature = %s\n", model);
            ++n;
        } else {
            fputs(line, f);
        }
    }
    fclose(in);
    return (fclose(f) == 0 && n == 1) ? 0 : -1;
}

static void opt_of(rs_cycle_opt_t *opt)
{
    rs_cycle_opt_default(opt);
    opt->nx = 20;
    opt->ny = 1;
    opt->ny_elastic = 0;
    opt->step_deg = 2.0;
    opt->cycles = 3;
    opt->n_snap = 0;
}

static int cycle(const rs_pipeline_t *pl, const rs_cycle_opt_t *opt, rs_cycle_res_t *res)
{
    rs_cycle_shapes_t sh;
    rs_err_t err;
    int rc;
    if (rs_cycle_shapes_init(&sh, &pl->cfg, 0, &err) != RS_OK) {
        return -1;
    }
    rc = rs_cycle_run(&pl->cfg, &pl->gas, opt, &sh.cg, res, &err);
    rs_cycle_shapes_free(&sh);
    if (rc != RS_OK) {
        fprintf(stdout, "  %s\n", err.msg);
    }
    return rc;
}

/* the model's profile at the pipeline's trace and speed, computed here directly */
static void test_pipeline_profile_is_the_model_at_its_trace(void)
{
    rs_lt_gas_t gas;
    rs_lt_res_t want;
    rs_cycle_opt_t opt;
    rs_err_t err;
    int i;
    RW_CHECK(g_have);
    if (!g_have) {
        return;
    }
    RW_CHECK(g_heat.have_liner_t && !g_lin.have_liner_t);
    RW_CHECK(g_heat.t_coolant_k == g_heat.cfg.lh_t_coolant_rated_k && g_heat.t_oil_k == g_heat.cfg.lh_t_oil_rated_k);
    RW_CHECK(rs_lt_gas_trace(&g_heat.cfg, &g_heat.trace, g_heat.rpm, &gas, &err) == RS_OK);
    RW_CHECK(rs_lt_wall(&g_heat.cfg, &gas, g_heat.cfg.lh_t_coolant_rated_k, g_heat.cfg.lh_t_oil_rated_k, NULL, &want,
                        &err) == RS_OK);
    for (i = 0; i < RS_LT_NZ; ++i) {
        RW_CHECK(g_heat.liner_t.t_wall_k[i] == want.t_wall_k[i]);
    }
    /* the cycle options: heat hands the profile over, linear leaves the options as they were */
    opt_of(&opt);
    rs_pipeline_cycle_opt(&g_heat, &opt);
    RW_CHECK(opt.liner_t == &g_heat.liner_t && opt.liner_model == 0);
    /* the rated full-load state at ring 1's TDC depth is the calibration point (docs/THERMAL.md) */
    RW_CHECK_NEAR(rs_pipeline_t_tdc1_k(&g_heat, &opt), g_heat.cfg.liner_t_top_k, 1.0, 0.0);
    opt_of(&opt);
    rs_pipeline_cycle_opt(&g_lin, &opt);
    RW_CHECK(opt.liner_t == NULL && opt.liner_model == 0);
    RW_CHECK(rs_pipeline_t_tdc1_k(&g_lin, &opt) == rs_config_liner_t_k(&g_lin.cfg, rs_lt_calib_depth_m(&g_lin.cfg)));
    /* a temperature outside the model's range is an error */
    RW_CHECK(rs_pipeline_liner_temp(&g_heat, 150.0, NAN, &err) == RS_E_VALUE);
    RW_CHECK(rs_pipeline_liner_temp(&g_heat, NAN, NAN, &err) == RS_OK && g_heat.have_liner_t);
}

/* every ring's film sits on the model's wall temperature at its depth: exactly at the dead centres
 * (no shear heating at u = 0), within the shear rise elsewhere; ring 3's cycle mean is the model's,
 * not the linear profile's */
static void test_periodic_cycle_runs_on_the_model_profile(void)
{
    rs_cycle_opt_t opt, lin;
    rs_cycle_res_t res, rl;
    int r;
    RW_CHECK(g_have);
    if (!g_have) {
        return;
    }
    opt_of(&opt);
    rs_pipeline_cycle_opt(&g_heat, &opt);
    opt_of(&lin);
    RW_CHECK(cycle(&g_heat, &opt, &res) == RS_OK);
    RW_CHECK(cycle(&g_lin, &lin, &rl) == RS_OK);
    for (r = 0; r < res.rings; ++r) {
        double d_dead = 0.0, rise_min = INFINITY, rise_max = -INFINITY, sf = 0.0, sm = 0.0, sl = 0.0, slf = 0.0;
        size_t k;
        for (k = 0; k < res.n; ++k) {
            rw_kin_f64_t kin;
            double z, tm, tl;
            (void)rw_kin_eval_f64(g_heat.cfg.stroke_m, g_heat.cfg.rod_m, g_heat.cfg.speed_rpm, res.crank_deg[k], &kin);
            z = g_heat.cfg.ring[r].position_m + kin.x_m;
            tm = rs_lt_at(&g_heat.liner_t, z);
            tl = rs_config_liner_t_k(&g_lin.cfg, z);
            if (fmod(res.crank_deg[k], 180.0) == 0.0) {
                d_dead = fmax(d_dead, fabs(res.out[r][k].t_film_k - tm));
            }
            rise_min = fmin(rise_min, res.out[r][k].t_film_k - tm);
            rise_max = fmax(rise_max, res.out[r][k].t_film_k - tm);
            sf += res.out[r][k].t_film_k;
            sm += tm;
            sl += tl;
            slf += rl.out[r][k].t_film_k;
        }
        RW_CHECK(d_dead < 1e-6);
        RW_CHECK(rise_min > -1e-6 && rise_max < 10.0);
        if (r == 2) {
            rw_test_note("ring 3 cycle-mean film temperature, heat [K]", sf / (double)res.n);
            rw_test_note("ring 3 cycle-mean model wall temperature [K]", sm / (double)res.n);
            rw_test_note("ring 3 cycle-mean film temperature, linear [K]", slf / (double)res.n);
            RW_CHECK((sf - sm) / (double)res.n < 3.0);
            /* the model's lower liner is tens of kelvin colder than the linear profile (docs/THERMAL.md) */
            RW_CHECK((sl - sm) / (double)res.n > 20.0 && slf - sf > 20.0 * (double)res.n);
        }
    }
    rs_cycle_res_free(&res);
    rs_cycle_res_free(&rl);
}

/* the cycle's scale and offset (the wear CLI's cold start) apply to the model's profile too */
static void test_scale_and_offset_apply_to_the_model(void)
{
    rs_cycle_opt_t opt;
    const double z = 0.17;
    RW_CHECK(g_have);
    if (!g_have) {
        return;
    }
    opt_of(&opt);
    rs_pipeline_cycle_opt(&g_heat, &opt);
    RW_CHECK(rs_cycle_liner_t_k(&g_heat.cfg, &opt, z) == rs_lt_at(&g_heat.liner_t, z));
    opt.t_liner_scale = 0.4;
    opt.t_liner_offset_k = 180.0;
    RW_CHECK(rs_cycle_liner_t_k(&g_heat.cfg, &opt, z) == 180.0 + 0.4 * rs_lt_at(&g_heat.liner_t, z));
}

/* a colder coolant and oil: a colder wall, thicker oil, thicker films on every ring */
static void test_cold_coolant_gives_thicker_films(void)
{
    rs_cycle_opt_t opt;
    rs_cycle_res_t hot, cold;
    rs_err_t err;
    double t_hot, t_cold;
    int r;
    RW_CHECK(g_have);
    if (!g_have) {
        return;
    }
    opt_of(&opt);
    rs_pipeline_cycle_opt(&g_heat, &opt);
    t_hot = rs_pipeline_t_tdc1_k(&g_heat, &opt);
    RW_CHECK(cycle(&g_heat, &opt, &hot) == RS_OK);
    RW_CHECK(rs_pipeline_liner_temp(&g_heat, 313.15, 313.15, &err) == RS_OK);
    t_cold = rs_pipeline_t_tdc1_k(&g_heat, &opt);
    RW_CHECK(t_cold < t_hot - 30.0);
    RW_CHECK(cycle(&g_heat, &opt, &cold) == RS_OK);
    for (r = 0; r < hot.rings; ++r) {
        double hh = 0.0, hc = 0.0;
        size_t k;
        for (k = 0; k < hot.n; ++k) {
            hh += hot.out[r][k].h_min_m;
            hc += cold.out[r][k].h_min_m;
        }
        if (r == 2) {
            rw_test_note("ring 3 cycle-mean h_min, rated 85/80 C [um]", 1e6 * hh / (double)hot.n);
            rw_test_note("ring 3 cycle-mean h_min, 40/40 C [um]", 1e6 * hc / (double)hot.n);
        }
        RW_CHECK(hc > hh);
    }
    RW_CHECK(rs_pipeline_liner_temp(&g_heat, NAN, NAN, &err) == RS_OK);
    rs_cycle_res_free(&hot);
    rs_cycle_res_free(&cold);
}

/* ---- transient ----------------------------------------------------------------------------- */

#define NCYC 5

/* a log of n_cyc copies of tr at rpm (temperatures tc[c], to[c] per cycle; NULL: no columns) */
static int log_make(rs_log_t *log, const rs_trace_t *tr, int n_cyc, double rpm, const double *tc, const double *to)
{
    double r[NCYC];
    rs_err_t err;
    int c;
    for (c = 0; c < NCYC; ++c) {
        r[c] = rpm;
    }
    return n_cyc <= NCYC && rs_log_tile(tr, n_cyc, r, tc, to, log, &err) == RS_OK ? 0 : -1;
}

static int transient(const rs_config_t *cfg, const rs_log_t *log, rs_trans_res_t *res)
{
    rs_cycle_opt_t opt;
    rs_cycle_shapes_t sh;
    rs_err_t err;
    int rc;
    opt_of(&opt);
    opt.cycles = 2;
    opt.liner_model = 1;
    if (rs_cycle_shapes_init(&sh, cfg, 0, &err) != RS_OK) {
        return -1;
    }
    rc = rs_trans_run(cfg, log, 0, &g_heat.gas, &opt, &sh.cg, 2e-3, res, &err);
    rs_cycle_shapes_free(&sh);
    if (rc != RS_OK) {
        fprintf(stdout, "  %s\n", err.msg);
    }
    return rc;
}

/* a coolant and oil step after the start cycle: each cycle's profile is the exact backward-Euler
 * sequence of the quasi-steady ones (rw_lt_lag_alpha_f64 of the cycle time and [liner_heat]
 * wall_tau_s), the start cycle at its own; the rings run on it */
static void test_transient_lags_a_temperature_step(void)
{
    const double tc[NCYC] = {358.15, 313.15, 313.15, 313.15, 313.15};
    const double to[NCYC] = {353.15, 318.15, 318.15, 318.15, 318.15};
    rs_config_t cfg;
    rs_trace_t tr;
    rs_log_t log;
    rs_trans_res_t res;
    rs_lt_gas_t gas;
    rs_lt_res_t qs[2], want;
    rs_err_t err;
    const double z1 = rs_lt_calib_depth_m(&g_heat.cfg); /* ring 1 at TDC */
    double dmax = 0.0, dt_cycle;
    size_t c;
    int i, j;
    RW_CHECK(g_have);
    if (!g_have) {
        return;
    }
    cfg = g_heat.cfg;
    cfg.lh_wall_tau_s = 0.25; /* a short lag: the step visible within the log (2.2 cycles at 1050 rpm) */
    RW_CHECK(rs_trace_synth(&cfg, 1.0, cfg.speed_rpm, 2.0, &tr, NULL, &err) == RS_OK);
    RW_CHECK(log_make(&log, &tr, NCYC, cfg.speed_rpm, tc, to) == 0);
    dt_cycle = 120.0 / cfg.speed_rpm;
    /* the two quasi-steady profiles: every cycle has the same pressure, so one gas side */
    RW_CHECK(rs_lt_gas_trace(&cfg, &tr, cfg.speed_rpm, &gas, &err) == RS_OK);
    RW_CHECK(rs_lt_wall(&cfg, &gas, tc[0], to[0], NULL, &qs[0], &err) == RS_OK);
    RW_CHECK(rs_lt_wall(&cfg, &gas, tc[1], to[1], NULL, &qs[1], &err) == RS_OK);
    if (transient(&cfg, &log, &res) == RS_OK) {
        const double alpha = rw_lt_lag_alpha_f64(dt_cycle, cfg.lh_wall_tau_s);
        RW_CHECK(res.liner_t != NULL && !res.liner_temps_rated);
        want = qs[0];
        for (c = 0; c < NCYC; ++c) {
            if (c > 0) {
                for (i = 0; i < RS_LT_NZ; ++i) {
                    want.t_wall_k[i] += alpha * (qs[1].t_wall_k[i] - want.t_wall_k[i]);
                }
            }
            for (i = 0; i < RS_LT_NZ; ++i) {
                dmax = fmax(dmax, fabs(res.liner_t[c].t_wall_k[i] - want.t_wall_k[i]));
            }
            RW_CHECK(res.cyc[c].liner_model == 1);
            RW_CHECK_NEAR(res.cyc[c].t_liner_tdc1_k, rs_lt_at(&want, z1), 1e-9, 0.0);
            RW_CHECK_NEAR(res.cyc[c].t_liner_qs_tdc1_k, rs_lt_at(&qs[c > 0], z1), 1e-9, 0.0);
            rw_test_note("cycle t_liner_tdc1_k", res.cyc[c].t_liner_tdc1_k);
        }
        rw_test_note("largest |T - backward Euler| over the nodes and cycles [K]", dmax);
        RW_CHECK(dmax < 1e-9);
        /* the lag: the last cycle between the start and the new quasi-steady state, moving toward it */
        RW_CHECK(res.cyc[NCYC - 1].t_liner_tdc1_k > res.cyc[NCYC - 1].t_liner_qs_tdc1_k + 1.0);
        for (c = 1; c < NCYC; ++c) {
            RW_CHECK(res.cyc[c].t_liner_tdc1_k < res.cyc[c - 1].t_liner_tdc1_k);
        }
        /* ring 1's film at TDC of the last cycle on that temperature (no shear at u = 0) */
        for (j = 0; j < (int)tr.n; ++j) {
            const size_t k = (NCYC - 1) * tr.n + (size_t)j;
            if (log.crank_deg[k] == 360.0) {
                RW_CHECK_NEAR(res.rec[0][k].t_film_k, rs_lt_at(&res.liner_t[NCYC - 1], cfg.ring[0].position_m), 1e-6,
                              0.0);
            }
        }
        rs_trans_res_free(&res);
    }
    /* the engine file's tau (52 s) barely moves the wall over four cycles: alpha 2.2e-3 a cycle */
    cfg.lh_wall_tau_s = g_heat.cfg.lh_wall_tau_s;
    if (transient(&cfg, &log, &res) == RS_OK) {
        const double a52 = rw_lt_lag_alpha_f64(dt_cycle, cfg.lh_wall_tau_s);
        const double t0 = rs_lt_at(&qs[0], z1), t1 = rs_lt_at(&qs[1], z1);
        const double want1 = t1 + (t0 - t1) * pow(1.0 - a52, NCYC - 1);
        RW_CHECK_NEAR(res.cyc[NCYC - 1].t_liner_tdc1_k, want1, 1e-9, 0.0);
        rs_trans_res_free(&res);
    }
    rs_log_free(&log);
    rs_trace_free(&tr);
}

/* a log without temperature columns: the model at the rated coolant and oil, said in the result */
static void test_transient_without_temperatures_uses_the_rated_ones(void)
{
    rs_trace_t tr;
    rs_log_t log;
    rs_trans_res_t res;
    rs_lt_gas_t gas;
    rs_lt_res_t want;
    rs_err_t err;
    const rs_config_t *cfg = &g_heat.cfg;
    int i;
    RW_CHECK(g_have);
    if (!g_have) {
        return;
    }
    RW_CHECK(rs_trace_synth(cfg, 1.0, cfg->speed_rpm, 2.0, &tr, NULL, &err) == RS_OK);
    RW_CHECK(log_make(&log, &tr, 2, cfg->speed_rpm, NULL, NULL) == 0);
    RW_CHECK(rs_lt_gas_trace(cfg, &tr, cfg->speed_rpm, &gas, &err) == RS_OK);
    RW_CHECK(rs_lt_wall(cfg, &gas, cfg->lh_t_coolant_rated_k, cfg->lh_t_oil_rated_k, NULL, &want, &err) == RS_OK);
    if (transient(cfg, &log, &res) == RS_OK) {
        RW_CHECK(res.liner_temps_rated == 1);
        for (i = 0; i < RS_LT_NZ; ++i) {
            RW_CHECK_NEAR(res.liner_t[1].t_wall_k[i], want.t_wall_k[i], 1e-9, 0.0);
        }
        rs_trans_res_free(&res);
    }
    rs_log_free(&log);
    rs_trace_free(&tr);
}

/* a log repeating one cycle at the rated temperatures (no temperature columns) is the periodic cycle
 * on the model's profile: the wall in equilibrium stays there (as test_transient on the linear one) */
static void test_periodic_log_on_the_model_is_the_periodic_cycle(void)
{
    char path[] = "/tmp/rw_test_liner_trace_XXXXXX";
    rs_config_t cfg;
    rs_trace_t tr;
    rs_pipeline_t pl;
    rs_log_t log;
    rs_trans_res_t t;
    rs_cycle_res_t p;
    rs_cycle_opt_t opt;
    rs_cycle_shapes_t sh;
    rs_err_t err;
    int fd, r, i, ok_pl = 0;
    size_t c, k;
    FILE *f;
    RW_CHECK(g_have);
    if (!g_have) {
        return;
    }
    cfg = g_heat.cfg;
    RW_CHECK(rs_trace_synth(&cfg, 1.0, cfg.speed_rpm, 1.0, &tr, NULL, &err) == RS_OK);
    fd = mkstemp(path);
    f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (f != NULL && rs_trace_write(f, &tr) == RS_OK && fclose(f) == 0 &&
        rs_pipeline_run(g_heat_ini, path, 1.0, cfg.speed_rpm, NULL, &pl, &err) == RS_OK) {
        ok_pl = 1;
    }
    unlink(path);
    RW_CHECK(ok_pl && pl.have_liner_t);
    if (!ok_pl) {
        rs_trace_free(&tr);
        return;
    }
    RW_CHECK(log_make(&log, &tr, 3, pl.rpm, NULL, NULL) == 0);
    rs_cycle_opt_default(&opt);
    opt.nx = 40;
    opt.ny = 1;
    opt.ny_elastic = 0;
    opt.cycles = 6;
    opt.n_snap = 0;
    rs_pipeline_cycle_opt(&pl, &opt);
    RW_CHECK(cycle(&pl, &opt, &p) == RS_OK);
    opt.liner_t = NULL;
    opt.liner_model = 1;
    RW_CHECK(rs_cycle_shapes_init(&sh, &pl.cfg, 0, &err) == RS_OK);
    RW_CHECK(rs_trans_run(&pl.cfg, &log, 0, &pl.gas, &opt, &sh.cg, 2e-3, &t, &err) == RS_OK);
    rs_cycle_shapes_free(&sh);
    for (c = 0; c < 3 && t.liner_t != NULL; ++c) {
        double dt = 0.0;
        for (i = 0; i < RS_LT_NZ; ++i) {
            dt = fmax(dt, fabs(t.liner_t[c].t_wall_k[i] - pl.liner_t.t_wall_k[i]));
        }
        RW_CHECK(dt < 1e-6); /* the trace file's 9 digits against the log's samples */
        for (r = 0; r < pl.cfg.rings; ++r) {
            const double sig = sqrt(pl.cfg.ring[r].sigma_m * pl.cfg.ring[r].sigma_m +
                                    pl.cfg.liner_sigma_m * pl.cfg.liner_sigma_m);
            double dh = 0.0, dw = 0.0, wmax = 0.0;
            for (k = 0; k < 720; ++k) {
                const rs_trans_rec_t *q = &t.rec[r][c * 720 + k];
                const rs_ringdyn_out_t *o = &p.out[r][(k + 719) % 720];
                dh = fmax(dh, fabs(q->h_min_m - o->h_min_m));
                dw = fmax(dw, fabs(q->w_asp_n - o->w_asp_n));
                wmax = fmax(wmax, o->w_asp_n);
            }
            /* the bounds of test_transient's linear case */
            RW_CHECK(dh < 1e-3 * sig);
            RW_CHECK(dw < 1e-4 * wmax);
        }
    }
    rs_trans_res_free(&t);
    rs_cycle_res_free(&p);
    rs_log_free(&log);
    rs_pipeline_free(&pl);
    rs_trace_free(&tr);
}

int main(void)
{
    rs_err_t err;
    rw_test_begin(out, "liner temperature model in the reference (rs_pipeline, rs_cycle, rs_transient)");
    if (write_variant(g_heat_ini, "heat") == 0 && write_variant(g_lin_ini, "linear") == 0) {
        if (rs_pipeline_run(g_heat_ini, NULL, 1.0, 0.0, NULL, &g_heat, &err) == RS_OK) {
            if (rs_pipeline_run(g_lin_ini, NULL, 1.0, 0.0, NULL, &g_lin, &err) == RS_OK) {
                g_have = 1;
            } else {
                rs_pipeline_free(&g_heat);
            }
        }
    } else {
        snprintf(err.msg, sizeof err.msg, "cannot write the engine-file variants");
    }
    if (!g_have) {
        fprintf(stdout, "  set-up: %s\n", err.msg);
    }
    RW_RUN(test_pipeline_profile_is_the_model_at_its_trace);
    RW_RUN(test_periodic_cycle_runs_on_the_model_profile);
    RW_RUN(test_scale_and_offset_apply_to_the_model);
    RW_RUN(test_cold_coolant_gives_thicker_films);
    RW_RUN(test_transient_lags_a_temperature_step);
    RW_RUN(test_transient_without_temperatures_uses_the_rated_ones);
    RW_RUN(test_periodic_log_on_the_model_is_the_periodic_cycle);
    if (g_have) {
        rs_pipeline_free(&g_heat);
        rs_pipeline_free(&g_lin);
    }
    unlink(g_heat_ini);
    unlink(g_lin_ini);
    return rw_test_end();
}
