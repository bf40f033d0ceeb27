/* ringsim cycle --trace LOG: the reference through a multi-cycle log.  See rs_cycle_cli.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rs_cli.h"
#include "rs_cli_progress.h"
#include "rs_cycle_cli.h"
#include "rs_json.h"
#include "rs_transient.h"
#include "rs_util.h"

#define PROG "ringsim cycle"
/** Liner bins of the per-cycle wear written by the verb [m] (the estimator's, rs_calgen). */
#define CL_WEAR_DZ_M 2.0e-3

static rs_status_t write_rings(const char *dir, const rs_log_t *log, const rs_trans_res_t *t, rs_err_t *err)
{
    char path[4200];
    int r;
    rs_status_t st;
    for (r = 0; r < t->rings; ++r) {
        rs_atomic_t a;
        size_t k, c = t->start_cycle;
        snprintf(path, sizeof path, "%s/ring%d.csv", dir, r + 1);
        if ((st = rs_atomic_open(&a, path, err)) != RS_OK) {
            return st;
        }
        fprintf(a.f, "time_s,cycle,crank_deg,speed_rpm,p_cyl_pa,h_min_m,h0_m,w_asp_n,f_n,power_w,t_film_k,failed,used\n");
        for (k = log->cycle_start[t->start_cycle]; k < log->n; ++k) {
            const rs_trans_rec_t *q = &t->rec[r][k];
            while (k >= log->cycle_start[c + 1]) {
                ++c;
            }
            fprintf(a.f, "%.6f,%zu,%.6g,%.6g,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6g,%d,%d\n", log->time_s[k], c,
                    log->crank_deg[k], log->speed_rpm[k], log->p_pa[k], q->h_min_m, q->h0_m, q->w_asp_n, q->f_n,
                    q->power_w, q->t_film_k, q->failed, q->used);
        }
        if ((st = rs_atomic_commit(&a, err)) != RS_OK) {
            return st;
        }
    }
    {
        rs_atomic_t a;
        int iz;
        snprintf(path, sizeof path, "%s/liner_wear.csv", dir);
        if ((st = rs_atomic_open(&a, path, err)) != RS_OK) {
            return st;
        }
        fprintf(a.f, "depth_m,wear_log_m\n");
        for (iz = 0; iz < t->nz; ++iz) {
            double w = 0.0;
            size_t c;
            for (c = t->start_cycle; c < t->n_cycles; ++c) {
                w += t->liner_wear_m[c * (size_t)t->nz + (size_t)iz];
            }
            fprintf(a.f, "%.6e,%.6e\n", (iz + 0.5) * t->dz_m, w);
        }
        if ((st = rs_atomic_commit(&a, err)) != RS_OK) {
            return st;
        }
    }
    return RS_OK;
}

static void summary(FILE *f, const char *engine, const char *log_path, const rs_pipeline_t *pl,
                    const rs_cycle_opt_t *opt, const rs_trans_res_t *t, const char *out)
{
    const rs_log_t *log = &pl->log;
    rs_json_t j;
    size_t c, k;
    int r;
    rs_json_open(&j, f);
    rs_json_str(&j, "verb", "cycle");
    rs_json_str(&j, "mode", "transient");
    rs_json_str(&j, "engine", engine);
    rs_json_str(&j, "trace", log_path);
    rs_json_int(&j, "log_samples", (long)log->n);
    rs_json_int(&j, "log_cycles", (long)log->n_cycles);
    rs_json_int(&j, "start_cycle", (long)t->start_cycle);
    rs_json_int(&j, "nx", opt->nx);
    rs_json_int(&j, "ny", opt->ny);
    rs_json_bool(&j, "elastic", opt->ny_elastic > 0);
    rs_cycle_liner_json_log(&j, pl, opt, t);
    rs_json_num(&j, "run_time_s", "%.3f", t->run_time_s);
    rs_json_arr(&j, "rings");
    for (r = 0; r < t->rings; ++r) {
        double hmin = INFINITY;
        long failed = 0;
        for (k = log->cycle_start[t->start_cycle]; k < log->n; ++k) {
            hmin = fmin(hmin, t->rec[r][k].h_min_m);
        }
        for (c = t->start_cycle; c < t->n_cycles; ++c) {
            failed += t->cyc[c].failed[r];
        }
        rs_json_obj(&j, NULL);
        rs_json_int(&j, "ring", r + 1);
        rs_json_num(&j, "h_min_m", "%.4e", hmin);
        rs_json_int(&j, "failed_steps", failed);
        rs_json_num(&j, "spinup_change", "%.3e", t->spinup_change[r]);
        rs_json_obj_end(&j);
    }
    rs_json_arr_end(&j);
    rs_json_arr(&j, "cycles");
    for (c = t->start_cycle; c < t->n_cycles; ++c) {
        const rs_trans_cycle_t *q = &t->cyc[c];
        double h[RS_MAX_RINGS], w[RS_MAX_RINGS], fl[RS_MAX_RINGS], rpm = 0.0, wl = 0.0;
        int iz;
        for (r = 0; r < t->rings; ++r) {
            h[r] = INFINITY;
            w[r] = 0.0;
            fl[r] = q->failed[r];
            for (k = q->first; k < q->end; ++k) {
                h[r] = fmin(h[r], t->rec[r][k].h_min_m);
                if (k > log->cycle_start[t->start_cycle]) {
                    w[r] += t->rec[r][k].w_asp_n * (log->time_s[k] - log->time_s[k - 1]);
                }
            }
        }
        for (k = q->first; k < q->end; ++k) {
            rpm += log->speed_rpm[k];
        }
        for (iz = 0; iz < t->nz; ++iz) {
            wl = fmax(wl, t->liner_wear_m[c * (size_t)t->nz + (size_t)iz]);
        }
        rs_json_obj(&j, NULL);
        rs_json_int(&j, "cycle", (long)c);
        rs_json_num(&j, "time_s", "%.6f", log->time_s[q->first]);
        rs_json_num(&j, "speed_rpm", "%.5g", rpm / (double)(q->end - q->first));
        rs_json_bool(&j, "complete", q->complete);
        rs_json_int(&j, "bridged", q->bridged);
        rs_json_int(&j, "skipped", q->skipped);
        rs_json_nums(&j, "h_min_m", "%.4e", h, (size_t)t->rings);
        rs_json_nums(&j, "w_asp_int_ns", "%.4e", w, (size_t)t->rings);
        rs_json_nums(&j, "failed_steps", "%.0f", fl, (size_t)t->rings);
        rs_json_num(&j, "liner_wear_max_m", "%.4e", wl);
        if (t->liner_t != NULL) {
            /* the wall's temperature the cycle ran on, and the quasi-steady one it lags behind */
            rs_json_num(&j, "t_liner_tdc1_k", "%.6g", q->t_liner_tdc1_k);
            rs_json_num(&j, "t_liner_qs_tdc1_k", "%.6g", q->t_liner_qs_tdc1_k);
        }
        rs_json_obj_end(&j);
    }
    rs_json_arr_end(&j);
    rs_json_str(&j, "out", out);
    rs_json_close(&j);
}

int rs_cycle_log_run(const char *engine, const char *log_path, const rs_cycle_opt_t *opt0, const char *out, int quiet)
{
    static rs_pipeline_t pl; /* large; one per process */
    rs_cycle_opt_t opt = *opt0;
    rs_cycle_shapes_t shapes;
    rs_trans_res_t t;
    rs_cli_progress_t prog;
    rs_err_t err;
    rs_status_t st;
    int rc;
    rs_cli_progress_init(&prog, PROG, quiet, 1);
    rs_cli_progress_stage(&prog, "gas network (start cycle)", 0.0, 0.02);
    if ((st = rs_pipeline_run_log(engine, log_path, &prog.cb, &pl, &err)) != RS_OK) {
        rs_cli_progress_done(&prog);
        return rs_cli_error("ringsim", st, &err);
    }
    if ((st = rs_cycle_shapes_init(&shapes, &pl.cfg, opt.ny > 1, &err)) != RS_OK) {
        rs_cli_progress_done(&prog);
        rs_pipeline_free(&pl);
        return rs_cli_error("ringsim", st, &err);
    }
    rs_pipeline_cycle_opt(&pl, &opt); /* heat: the model cycle by cycle, lagged by the wall */
    rs_cli_progress_stage(&prog, "rings through the log", 0.02, 0.98);
    opt.progress = prog.cb;
    st = rs_trans_run(&pl.cfg, &pl.log, pl.start_cycle, &pl.gas, &opt, &shapes.cg, CL_WEAR_DZ_M, &t, &err);
    rs_cycle_shapes_free(&shapes);
    rs_cli_progress_done(&prog);
    if (st != RS_OK) {
        rs_pipeline_free(&pl);
        return rs_cli_error("ringsim", st, &err);
    }
    if (t.liner_t != NULL && t.liner_temps_rated && !quiet) {
        fprintf(stderr, PROG ": %s has no t_oil_k / t_coolant_k: the liner temperature model runs at the rated "
                        "[liner_heat] ones\n", log_path);
    }
    if (rs_mkdir1(out) != 0 || write_rings(out, &pl.log, &t, &err) != RS_OK) {
        fprintf(stderr, "ringsim: cycle: cannot write to '%s'\n", out);
        rc = RS_EXIT_IO;
    } else {
        char path[4200];
        rs_atomic_t f;
        snprintf(path, sizeof path, "%s/cycle.json", out);
        if ((st = rs_atomic_open(&f, path, &err)) == RS_OK) {
            summary(f.f, engine, log_path, &pl, &opt, &t, out);
            st = rs_atomic_commit(&f, &err);
        }
        if (st != RS_OK) {
            rc = rs_cli_error("ringsim", st, &err);
        } else {
            summary(stdout, engine, log_path, &pl, &opt, &t, out);
            rc = fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
            if (rc == RS_EXIT_OK) {
                size_t c;
                long bad = 0;
                int r;
                for (c = 0; c < t.n_cycles; ++c) {
                    for (r = 0; r < t.rings; ++r) {
                        bad += t.cyc[c].failed[r];
                    }
                }
                if (bad > 0) {
                    fprintf(stderr, "ringsim: cycle: %ld ring step(s) failed in the log (force balance not converged; "
                                    "per cycle and ring: failed_steps in cycle.json): those cycles are not a "
                                    "solution\n", bad);
                    rc = RS_EXIT_FAIL;
                }
            }
        }
    }
    rs_trans_res_free(&t);
    rs_pipeline_free(&pl);
    return rc;
}
