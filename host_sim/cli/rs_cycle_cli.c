/* ringsim cycle.  See rs_cycle_cli.h. */
#include "rs_cycle_cli.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_cli.h"
#include "rs_cli_progress.h"
#include "rs_json.h"
#include "rs_log.h"
#include "rs_util.h"

#define PROG "ringsim cycle"

static const char *const g_help_cycle =
    "usage: ringsim cycle --engine FILE [--trace FILE | --load FRAC] [--rpm N] --out DIR [options]\n"
    "\n"
    "Run every ring of the pack over the engine cycle, coupled to the periodic gas\n"
    "solution: film (average Reynolds, Patir-Cheng, Roelands/Dowson-Higginson),\n"
    "asperity contact ([contact] asperity_model: Greenwood-Tripp, or elastic-plastic\n"
    "Zhao-Maietta-Chang / Kogut-Etsion), radial force balance for h0 at every step,\n"
    "friction and heat (rs_cycle.h, rs_ringdyn.h).\n"
    "\n"
    "options:\n"
    "  --engine FILE        engine configuration (host_sim/engines/*.ini)\n"
    "  --trace FILE         cylinder pressure: a one-cycle CSV (crank_deg,p_cyl_pa[,speed_rpm]), or a\n"
    "                       multi-cycle log (CSV time_s,crank_deg,p_cyl_pa,speed_rpm[,t_oil_k,t_coolant_k]\n"
    "                       or candump -L, docs/LOGS.md): then every ring steps through the log, no\n"
    "                       periodicity assumed (spun up on its first complete cycle; rs_transient.h),\n"
    "                       and DIR/ring<i>.csv has one row per sample (time_s,cycle,...); with [liner]\n"
    "                       temperature = heat the liner follows each cycle's model profile lagged by the\n"
    "                       wall (the log's coolant and oil, else the rated ones); default synthetic\n"
    "  --load FRAC          load of the synthetic trace, (0, 1.2] (default 1)\n"
    "  --rpm N              engine speed [rev/min] (default: trace or configuration)\n"
    "  --t-coolant-k K      jacket coolant temperature of the liner temperature model, (200, 450) K\n"
    "                       ([liner] temperature = heat only; default [liner_heat] t_coolant_rated_k;\n"
    "                       not with a log: its own temperatures, lagged by the wall, docs/THERMAL.md)\n"
    "  --t-oil-k K          crankcase oil temperature of the model, as --t-coolant-k\n"
    "                       (default [liner_heat] t_oil_rated_k)\n"
    "  --out DIR            output directory (created)\n"
    "  --step-deg S         crank step [deg], divides 720 (default 1)\n"
    "  --nx N               film cells across the face (default 80)\n"
    "  --ny N               film cells along the circumference, graded to the gap (default 1: an\n"
    "                       axial film, the same as the rows away from the gap; 8..24 resolve the gap)\n"
    "  --ny-elastic N       uniform circumferential cells of the elastic-deformation grid (default 16)\n"
    "  --rigid              no elastic deformation\n"
    "  --cycles N           most cycles integrated; stops earlier once periodic (default 6)\n"
    "  --periodic-tol T     periodic when the cycle's minimum film changes by less than T\n"
    "                       (relative, at every step) from the previous cycle (default 1e-6; 0: run all)\n"
    "  --cavitation reynolds|jfo   cavitation model (default reynolds, as the study)\n"
    "  --smooth             flow factors off (smooth surfaces)\n"
    "  --snap-deg D[,D...]  crank angles of field snapshots (default 360)\n"
    "  --quiet              no progress on stderr (docs/CLI.md)\n"
    "\n"
    "writes: DIR/ring<i>.csv  crank_deg,h_min_m,h0_m,w_hydro_n,w_asp_n,f_hydro_n,f_asp_n,power_w,\n"
    "                         heat_flux_wpm2,p_back_pa,t_film_k,p_max_pa,residual_rel,flank\n"
    "        DIR/field_ring<i>_<deg>.csv  x_m,y_m,p_pa,h_m,v_m,p_asp_pa\n"
    "        DIR/cycle.json  the summary that is also printed on stdout (liner_temperature: the profile\n"
    "                        the run used, linear or heat, and its value at ring 1's TDC depth)\n"
    "units: SI; forces per ring (whole circumference); friction + toward BDC on the ring.\n"
    "\n" RS_CLI_HELP_EXIT;

rs_status_t rs_cycle_shapes_init(rs_cycle_shapes_t *s, const rs_config_t *cfg, int with_bore, rs_err_t *err)
{
    int r;
    rs_status_t st;
    memset(s, 0, sizeof *s);
    s->rings = cfg->rings;
    for (r = 0; r < cfg->rings; ++r) {
        if ((st = rs_profile_from_ring(&s->face[r], &cfg->ring[r], err)) != RS_OK) {
            rs_cycle_shapes_free(s);
            return st;
        }
        s->geo[r].face = &s->face[r];
        s->geo[r].bore = NULL;
        if (with_bore) {
            if ((st = rs_bore_from_config(&s->bore[r], cfg, r, err)) != RS_OK) {
                rs_cycle_shapes_free(s);
                return st;
            }
            s->geo[r].bore = &s->bore[r];
        }
        s->cg.fn[r] = rs_geo_h_m;
        s->cg.ctx[r] = &s->geo[r];
    }
    return RS_OK;
}

void rs_cycle_shapes_free(rs_cycle_shapes_t *s)
{
    int r;
    for (r = 0; r < RS_MAX_RINGS; ++r) {
        rs_profile_free(&s->face[r]);
    }
}

rs_status_t rs_cycle_write(const char *dir, const rs_cycle_res_t *res, rs_err_t *err)
{
    char path[4200];
    int r, s;
    size_t k;
    rs_status_t st;
    for (r = 0; r < res->rings; ++r) {
        rs_atomic_t a;
        snprintf(path, sizeof path, "%s/ring%d.csv", dir, r + 1);
        if ((st = rs_atomic_open(&a, path, err)) != RS_OK) {
            return st;
        }
        fprintf(a.f, "crank_deg,h_min_m,h0_m,w_hydro_n,w_asp_n,f_hydro_n,f_asp_n,power_w,heat_flux_wpm2,"
                     "p_back_pa,t_film_k,p_max_pa,residual_rel,flank\n");
        for (k = 0; k < res->n; ++k) {
            const rs_ringdyn_out_t *o = &res->out[r][k];
            fprintf(a.f, "%.6g,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e,%.6g,%.6e,%.3e,%d\n", res->crank_deg[k],
                    o->h_min_m, o->h0_m, o->w_hydro_n, o->w_asp_n, o->f_hydro_n, o->f_asp_n, o->power_w,
                    o->heat_flux_wpm2, o->p_back_pa, o->t_film_k, o->p_max_pa, o->residual_rel, o->flank);
        }
        if ((st = rs_atomic_commit(&a, err)) != RS_OK) {
            return st;
        }
        for (s = 0; s < res->n_snap; ++s) {
            const rs_cycle_snap_t *sn = &res->snap[r][s];
            int i, j;
            snprintf(path, sizeof path, "%s/field_ring%d_%g.csv", dir, r + 1, sn->crank_deg);
            if ((st = rs_atomic_open(&a, path, err)) != RS_OK) {
                return st;
            }
            fprintf(a.f, "x_m,y_m,p_pa,h_m,v_m,p_asp_pa\n");
            for (j = 0; j < sn->ny; ++j) {
                for (i = 0; i < sn->nx; ++i) {
                    const size_t c = (size_t)j * (size_t)sn->nx + (size_t)i;
                    fprintf(a.f, "%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", sn->x_m[i], sn->y_m[j], sn->p_pa[c], sn->h_m[c],
                            sn->v_m[c], sn->p_asp_pa[c]);
                }
                fprintf(a.f, "\n"); /* gnuplot grid blocks */
            }
            if ((st = rs_atomic_commit(&a, err)) != RS_OK) {
                return st;
            }
        }
    }
    return RS_OK;
}

void rs_cycle_summary_json(FILE *f, const rs_pipeline_t *pl, const rs_cycle_opt_t *opt, const rs_cycle_res_t *res,
                           const char *out_dir)
{
    rs_json_t j;
    int r;
    rs_json_open(&j, f);
    rs_json_str(&j, "verb", "cycle");
    rs_json_num(&j, "speed_rpm", "%.6g", pl->rpm);
    if (!isnan(pl->load)) {
        rs_json_num(&j, "load", "%.6g", pl->load);
    }
    rs_json_num(&j, "step_deg", "%.6g", opt->step_deg);
    rs_json_int(&j, "nx", opt->nx);
    rs_json_int(&j, "ny", opt->ny);
    rs_json_int(&j, "ny_elastic", opt->ny_elastic);
    rs_json_int(&j, "max_cycles", opt->cycles);
    rs_json_num(&j, "periodic_tol", "%.3g", opt->periodic_tol);
    rs_json_str(&j, "cavitation", opt->cav == RS_CAV_JFO ? "jfo" : "reynolds");
    rs_cycle_liner_json(&j, pl, opt);
    rs_json_num(&j, "run_time_s", "%.3f", res->run_time_s);
    rs_json_arr(&j, "rings");
    for (r = 0; r < res->rings; ++r) {
        size_t k, kmin = 0;
        double fh = 0.0, fa = 0.0, pw = 0.0, wa_int = 0.0, fa_nonzero_far = 0.0;
        int n_bdf1 = 0, n_coll = 0;
        for (k = 0; k < res->n; ++k) {
            const rs_ringdyn_out_t *o = &res->out[r][k];
            /* asperity friction away from the dead centres (60..120 deg from any TDC) */
            const double th = fmod(res->crank_deg[k], 180.0);
            if (o->h_min_m < res->out[r][kmin].h_min_m) {
                kmin = k;
            }
            fh += fabs(o->f_hydro_n);
            fa += fabs(o->f_asp_n);
            pw += o->power_w;
            wa_int += o->w_asp_n;
            n_bdf1 += o->bdf1;
            n_coll += o->collapsed;
            if (th > 60.0 && th < 120.0) {
                fa_nonzero_far = fmax(fa_nonzero_far, fabs(o->f_asp_n));
            }
        }
        rs_json_obj(&j, NULL);
        rs_json_int(&j, "ring", r + 1);
        rs_json_num(&j, "h_min_m", "%.4e", res->out[r][kmin].h_min_m);
        rs_json_num(&j, "h_min_deg", "%.6g", res->crank_deg[kmin]);
        rs_json_num(&j, "mean_abs_f_hydro_n", "%.4e", fh / (double)res->n);
        rs_json_num(&j, "mean_abs_f_asp_n", "%.4e", fa / (double)res->n);
        rs_json_num(&j, "mean_power_w", "%.4e", pw / (double)res->n);
        rs_json_num(&j, "mean_w_asp_n", "%.4e", wa_int / (double)res->n);
        rs_json_num(&j, "max_abs_f_asp_mid_stroke_n", "%.4e", fa_nonzero_far);
        rs_json_num(&j, "max_residual_rel", "%.3e", res->max_residual[r]);
        rs_json_int(&j, "failed_steps", res->failed_steps[r]);
        rs_json_bool(&j, "solved", res->failed_steps[r] == 0);
        rs_json_num(&j, "periodic_change", "%.3e", res->periodic_change[r]);
        rs_json_int(&j, "cycles_run", res->cycles_run[r]);
        rs_json_int(&j, "steps_backward_euler", n_bdf1);
        rs_json_int(&j, "steps_collapsed", n_coll);
        rs_json_obj_end(&j);
    }
    rs_json_arr_end(&j);
    rs_json_str(&j, "out", out_dir);
    rs_json_close(&j);
}

int rs_cycle_cli_liner(const char *prog, rs_pipeline_t *pl, double t_coolant_k, double t_oil_k)
{
    rs_err_t err;
    rs_status_t st;
    if (isnan(t_coolant_k) && isnan(t_oil_k)) {
        return RS_EXIT_OK; /* rs_pipeline_run: the rated ones */
    }
    if (pl->cfg.liner_t_model != RS_LINER_T_HEAT) {
        fprintf(stderr, "%s: --t-coolant-k and --t-oil-k drive the liner temperature model: the engine file's "
                        "[liner] temperature is linear (set heat)\n", prog);
        return RS_EXIT_USAGE;
    }
    if ((st = rs_pipeline_liner_temp(pl, t_coolant_k, t_oil_k, &err)) != RS_OK) {
        return rs_cli_error("ringsim", st, &err);
    }
    return RS_EXIT_OK;
}

void rs_cycle_liner_json(rs_json_t *j, const rs_pipeline_t *pl, const rs_cycle_opt_t *opt)
{
    rs_json_obj(j, "liner_temperature");
    if (opt->liner_t != NULL) {
        rs_json_str(j, "model", "heat");
        rs_json_num(j, "t_coolant_k", "%.6g", pl->t_coolant_k);
        rs_json_num(j, "t_oil_k", "%.6g", pl->t_oil_k);
    } else {
        rs_json_str(j, "model", "linear");
    }
    rs_json_num(j, "t_tdc_ring1_k", "%.6g", rs_pipeline_t_tdc1_k(pl, opt));
    rs_json_obj_end(j);
}

void rs_cycle_liner_json_log(rs_json_t *j, const rs_pipeline_t *pl, const rs_cycle_opt_t *opt,
                             const rs_trans_res_t *t)
{
    rs_json_obj(j, "liner_temperature");
    if (opt->liner_model && t->liner_t != NULL) {
        rs_json_str(j, "model", "heat");
        rs_json_str(j, "temperatures", t->liner_temps_rated ? "rated" : "log");
        rs_json_num(j, "wall_tau_s", "%.6g", pl->cfg.lh_wall_tau_s);
    } else {
        rs_json_str(j, "model", "linear");
        rs_json_num(j, "t_tdc_ring1_k", "%.6g", rs_pipeline_t_tdc1_k(pl, opt));
    }
    rs_json_obj_end(j);
}

rs_status_t rs_cycle_check_step(const char *prog, double step_deg)
{
    const long n = lround(720.0 / step_deg);
    if (fabs((double)n * step_deg - 720.0) > 1e-9) {
        fprintf(stderr, "%s: --step-deg %g does not divide 720\n", prog, step_deg);
        return RS_E_ARG;
    }
    return RS_OK;
}

typedef struct {
    const char *engine, *trace, *out, *snap;
    double load, rpm;
    double t_coolant_k, t_oil_k; /* NAN: not given */
    int quiet, have_rpm, have_step;
    rs_cycle_opt_t opt;
} cycle_args_t;

static int parse(int argc, char **argv, cycle_args_t *a)
{
    int rigid = 0, jfo = 0, r;
    rs_cycle_opt_t *o = &a->opt;
    rs_cli_opt_t opts[] = {RS_OPT_STR("--engine", &a->engine),
                           RS_OPT_STR("--trace", &a->trace),
                           RS_OPT_STR("--out", &a->out),
                           RS_OPT_DBL("--load", &a->load, 1e-3, 1.2),
                           RS_OPT_DBL("--rpm", &a->rpm, 1.0, 20000.0),
                           RS_OPT_DBLB("--t-coolant-k", &a->t_coolant_k, 200.0, 450.0, RS_CLI_LO_OPEN | RS_CLI_HI_OPEN),
                           RS_OPT_DBLB("--t-oil-k", &a->t_oil_k, 200.0, 450.0, RS_CLI_LO_OPEN | RS_CLI_HI_OPEN),
                           RS_OPT_DBL("--step-deg", &o->step_deg, 0.01, 10.0),
                           RS_OPT_INT("--nx", &o->nx, 4, 4000),
                           RS_OPT_INT("--ny", &o->ny, 1, 400),
                           RS_OPT_INT("--ny-elastic", &o->ny_elastic, 1, 4096),
                           RS_OPT_FLAG("--rigid", &rigid),
                           RS_OPT_INT("--cycles", &o->cycles, 2, 50),
                           RS_OPT_DBL("--periodic-tol", &o->periodic_tol, 0.0, 1.0),
                           RS_OPT_CHOICE("--cavitation", &jfo, "reynolds|jfo"),
                           RS_OPT_FLAG("--smooth", &o->smooth),
                           RS_OPT_STR("--snap-deg", &a->snap),
                           RS_OPT_FLAG("--quiet", &a->quiet),
                           RS_OPT_END};
    rs_cli_t cli = {PROG, g_help_cycle, NULL, 0, 0};
    memset(a, 0, sizeof *a);
    a->load = 1.0;
    a->t_coolant_k = NAN;
    a->t_oil_k = NAN;
    rs_cycle_opt_default(o);
    o->nx = 80;
    o->ny = 1;
    o->cycles = 6;
    o->ny_elastic = 16;
    if ((r = rs_cli_parse(&cli, opts, argc, argv)) != RS_CLI_GO) {
        return r;
    }
    if (rigid) {
        o->ny_elastic = 0;
    }
    o->cav = jfo ? RS_CAV_JFO : RS_CAV_REYNOLDS;
    if (a->snap != NULL && rs_cli_num_list(PROG, "--snap-deg", a->snap, 0.0, 720.0, o->snap_deg, RS_CYCLE_MAX_SNAP,
                                           &o->n_snap) != 0) {
        return RS_EXIT_USAGE;
    }
    if (a->engine == NULL || a->out == NULL) {
        return rs_cli_usage(PROG, "missing %s", a->engine == NULL ? "--engine FILE" : "--out DIR");
    }
    a->have_rpm = rs_cli_given(opts, "--rpm");
    a->have_step = rs_cli_given(opts, "--step-deg");
    if (a->trace != NULL && rs_cli_given(opts, "--load")) {
        fprintf(stderr, PROG ": --load applies to the synthetic trace only, not with --trace\n");
        return RS_EXIT_USAGE;
    }
    return rs_cycle_check_step(PROG, o->step_deg) == RS_OK ? RS_CLI_GO : RS_EXIT_USAGE;
}

/* the rings with steps whose force balance failed, each named on stderr: their results are not a
 * solution (the files are written all the same, for the diagnosis; the exit status is 1) */
static int unsolved_rings(const rs_cycle_res_t *res)
{
    int r, n = 0;
    for (r = 0; r < res->rings; ++r) {
        if (res->failed_steps[r] > 0) {
            fprintf(stderr,
                    "ringsim: cycle: ring %d: %d step(s) failed (force balance not converged, largest residual "
                    "%.3g of the load): its results are not a solution (failed_steps, solved false in cycle.json)\n",
                    r + 1, res->failed_steps[r], res->max_residual[r]);
            ++n;
        }
    }
    return n;
}

/* DIR/ring<i>.csv, fields, DIR/cycle.json and the summary on stdout */
static int emit(const cycle_args_t *a, const rs_pipeline_t *pl, const rs_cycle_res_t *res)
{
    char path[4200];
    rs_atomic_t f;
    rs_err_t err;
    rs_status_t st;
    err.msg[0] = '\0';
    if (rs_mkdir1(a->out) != 0 || rs_cycle_write(a->out, res, &err) != RS_OK) {
        fprintf(stderr, "ringsim: cycle: cannot write to '%s'%s%s\n", a->out, err.msg[0] ? ": " : "", err.msg);
        return RS_EXIT_IO;
    }
    snprintf(path, sizeof path, "%s/cycle.json", a->out);
    if ((st = rs_atomic_open(&f, path, &err)) == RS_OK) {
        rs_cycle_summary_json(f.f, pl, &a->opt, res, a->out);
        st = rs_atomic_commit(&f, &err);
    }
    if (st != RS_OK) {
        return rs_cli_error("ringsim", st, &err);
    }
    rs_cycle_summary_json(stdout, pl, &a->opt, res, a->out);
    if (fflush(stdout) != 0) {
        return RS_EXIT_IO;
    }
    return unsolved_rings(res) > 0 ? RS_EXIT_FAIL : RS_EXIT_OK;
}

int rs_cycle_main(int argc, char **argv)
{
    static cycle_args_t a;
    static rs_pipeline_t pl; /* large; one per process */
    rs_cycle_shapes_t shapes;
    rs_cycle_res_t res;
    rs_cli_progress_t prog;
    rs_err_t err;
    rs_status_t st;
    int rc = parse(argc, argv, &a);
    if (rc != RS_CLI_GO) {
        return rc;
    }
    if (a.trace != NULL) {
        /* a multi-cycle log (time stamps): the transient reference */
        int multi;
        if ((st = rs_log_probe(a.trace, &multi, &err)) != RS_OK) {
            return rs_cli_error("ringsim", st, &err);
        }
        if (multi) {
            if (a.have_rpm || a.have_step || a.snap != NULL || !isnan(a.t_coolant_k) || !isnan(a.t_oil_k)) {
                fprintf(stderr, PROG ": --rpm, --step-deg, --snap-deg, --t-coolant-k and --t-oil-k do not apply to a log "
                                "with time stamps (its own speeds and temperatures)\n");
                return RS_EXIT_USAGE;
            }
            return rs_cycle_log_run(a.engine, a.trace, &a.opt, a.out, a.quiet);
        }
    }
    rs_cli_progress_init(&prog, PROG, a.quiet, 1);
    rs_cli_progress_stage(&prog, "gas network", 0.0, 0.02);
    if ((st = rs_pipeline_run(a.engine, a.trace, a.load, a.rpm, &prog.cb, &pl, &err)) != RS_OK) {
        rs_cli_progress_done(&prog);
        return rs_cli_error("ringsim", st, &err);
    }
    if ((rc = rs_cycle_cli_liner(PROG, &pl, a.t_coolant_k, a.t_oil_k)) != RS_EXIT_OK) {
        rs_cli_progress_done(&prog);
        rs_pipeline_free(&pl);
        return rc;
    }
    rs_pipeline_cycle_opt(&pl, &a.opt);
    if ((st = rs_cycle_shapes_init(&shapes, &pl.cfg, a.opt.ny > 1, &err)) != RS_OK) {
        rs_cli_progress_done(&prog);
        rs_pipeline_free(&pl);
        return rs_cli_error("ringsim", st, &err);
    }
    rs_cli_progress_stage(&prog, "ring cycles", 0.02, 0.98);
    a.opt.progress = prog.cb;
    st = rs_cycle_run(&pl.cfg, &pl.gas, &a.opt, &shapes.cg, &res, &err);
    rs_cli_progress_done(&prog);
    if (st != RS_OK) {
        rc = rs_cli_error("ringsim", st, &err);
    } else {
        rc = emit(&a, &pl, &res);
        rs_cycle_res_free(&res);
    }
    rs_cycle_shapes_free(&shapes);
    rs_pipeline_free(&pl);
    return rc;
}
