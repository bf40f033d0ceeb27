/* ringsim cycle.  See rs_cycle_cli.h. */
#include "rs_cycle_cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "rs_util.h"

static const char *const g_help_cycle =
    "usage: ringsim cycle --engine FILE [--trace FILE | --load FRAC] [--rpm N] --out DIR [options]\n"
    "\n"
    "Run every ring of the pack over the engine cycle, coupled to the periodic gas\n"
    "solution: film (average Reynolds, Patir-Cheng, Roelands/Dowson-Higginson),\n"
    "asperity contact (Greenwood-Tripp), radial force balance for h0 at every step,\n"
    "friction and heat (rs_cycle.h, rs_ringdyn.h).\n"
    "\n"
    "options:\n"
    "  --engine FILE        engine configuration (host_sim/engines/*.ini)\n"
    "  --trace FILE         cylinder pressure CSV (crank_deg,p_cyl_pa[,speed_rpm]); default synthetic\n"
    "  --load FRAC          load of the synthetic trace, (0, 1.2] (default 1)\n"
    "  --rpm N              engine speed [rev/min] (default: trace or configuration)\n"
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
    "  --quiet              no progress on stderr\n"
    "\n"
    "writes: DIR/ring<i>.csv  crank_deg,h_min_m,h0_m,w_hydro_n,w_asp_n,f_hydro_n,f_asp_n,power_w,\n"
    "                         heat_flux_wpm2,p_back_pa,t_film_k,p_max_pa,residual_rel,flank\n"
    "        DIR/field_ring<i>_<deg>.csv  x_m,y_m,p_pa,h_m,v_m,p_asp_pa\n"
    "        DIR/cycle.json  the summary that is also printed on stdout\n"
    "units: SI; forces per ring (whole circumference); friction + toward BDC on the ring.\n";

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
    int r;
    fprintf(f, "{\"verb\":\"cycle\",\"speed_rpm\":%.6g,", pl->rpm);
    if (!isnan(pl->load)) {
        fprintf(f, "\"load\":%.6g,", pl->load);
    }
    fprintf(f, "\"step_deg\":%.6g,\"nx\":%d,\"ny\":%d,\"ny_elastic\":%d,\"max_cycles\":%d,\"periodic_tol\":%.3g,\"cavitation\":\"%s\",",
            opt->step_deg, opt->nx, opt->ny, opt->ny_elastic, opt->cycles, opt->periodic_tol, opt->cav == RS_CAV_JFO ? "jfo" : "reynolds");
    fprintf(f, "\"run_time_s\":%.3f,\"rings\":[", res->run_time_s);
    for (r = 0; r < res->rings; ++r) {
        size_t k, kmin = 0;
        double fh = 0.0, fa = 0.0, pw = 0.0, wa_int = 0.0, fa_nonzero_far = 0.0;
        int n_bdf1 = 0, n_coll = 0;
        for (k = 0; k < res->n; ++k) {
            const rs_ringdyn_out_t *o = &res->out[r][k];
            if (o->h_min_m < res->out[r][kmin].h_min_m) {
                kmin = k;
            }
            fh += fabs(o->f_hydro_n);
            fa += fabs(o->f_asp_n);
            pw += o->power_w;
            wa_int += o->w_asp_n;
            n_bdf1 += o->bdf1;
            n_coll += o->collapsed;
            {
                /* asperity friction away from the dead centres (60..120 deg from any TDC) */
                const double th = fmod(res->crank_deg[k], 180.0);
                if (th > 60.0 && th < 120.0) {
                    fa_nonzero_far = fmax(fa_nonzero_far, fabs(o->f_asp_n));
                }
            }
        }
        fprintf(f,
                "%s{\"ring\":%d,\"h_min_m\":%.4e,\"h_min_deg\":%.6g,\"mean_abs_f_hydro_n\":%.4e,"
                "\"mean_abs_f_asp_n\":%.4e,\"mean_power_w\":%.4e,\"mean_w_asp_n\":%.4e,"
                "\"max_abs_f_asp_mid_stroke_n\":%.4e,\"max_residual_rel\":%.3e,\"failed_steps\":%d,"
                "\"periodic_change\":%.3e,\"cycles_run\":%d,\"steps_backward_euler\":%d,\"steps_collapsed\":%d}",
                r ? "," : "", r + 1, res->out[r][kmin].h_min_m, res->crank_deg[kmin], fh / (double)res->n,
                fa / (double)res->n, pw / (double)res->n, wa_int / (double)res->n, fa_nonzero_far,
                res->max_residual[r], res->failed_steps[r], res->periodic_change[r], res->cycles_run[r], n_bdf1, n_coll);
    }
    fprintf(f, "],\"out\":\"%s\"}\n", out_dir);
}

static int cli_num(const char *opt, const char *s, double lo, double hi, double *v)
{
    return rs_cli_num("cycle", opt, s, lo, hi, v);
}

int rs_cycle_main(int argc, char **argv)
{
    const char *engine = NULL, *trace = NULL, *out = NULL;
    double load = 1.0, rpm = 0.0, v;
    int quiet = 0, i, have_load = 0;
    rs_cycle_opt_t opt;
    rs_pipeline_t pl;
    rs_cycle_shapes_t shapes;
    rs_cycle_res_t res;
    rs_err_t err;
    rs_cycle_opt_default(&opt);
    opt.nx = 80;
    opt.ny = 1;
    opt.cycles = 6;
    opt.ny_elastic = 16;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *val = (i + 1 < argc) ? argv[i + 1] : NULL;
        int takes = 1;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(g_help_cycle, stdout);
            return 0;
        } else if (strcmp(a, "--quiet") == 0) {
            quiet = 1;
            takes = 0;
        } else if (strcmp(a, "--rigid") == 0) {
            opt.ny_elastic = 0;
            takes = 0;
        } else if (strcmp(a, "--smooth") == 0) {
            opt.smooth = 1;
            takes = 0;
        } else if (val == NULL) {
            fprintf(stderr, "ringsim cycle: %s needs a value (see 'ringsim cycle --help')\n", a);
            return 2;
        } else if (strcmp(a, "--engine") == 0) {
            engine = val;
        } else if (strcmp(a, "--trace") == 0) {
            trace = val;
        } else if (strcmp(a, "--out") == 0) {
            out = val;
        } else if (strcmp(a, "--load") == 0) {
            if (cli_num(a, val, 1e-3, 1.2, &load) != 0) return 2;
            have_load = 1;
        } else if (strcmp(a, "--rpm") == 0) {
            if (cli_num(a, val, 1.0, 20000.0, &rpm) != 0) return 2;
        } else if (strcmp(a, "--step-deg") == 0) {
            if (cli_num(a, val, 0.01, 10.0, &opt.step_deg) != 0) return 2;
        } else if (strcmp(a, "--nx") == 0) {
            if (cli_num(a, val, 4, 4000, &v) != 0) return 2;
            opt.nx = (int)v;
        } else if (strcmp(a, "--ny") == 0) {
            if (cli_num(a, val, 1, 400, &v) != 0) return 2;
            opt.ny = (int)v;
        } else if (strcmp(a, "--ny-elastic") == 0) {
            if (cli_num(a, val, 1, 4096, &v) != 0) return 2;
            opt.ny_elastic = (int)v;
        } else if (strcmp(a, "--cycles") == 0) {
            if (cli_num(a, val, 2, 50, &v) != 0) return 2;
            opt.cycles = (int)v;
        } else if (strcmp(a, "--periodic-tol") == 0) {
            if (cli_num(a, val, 0.0, 1.0, &opt.periodic_tol) != 0) return 2;
        } else if (strcmp(a, "--cavitation") == 0) {
            if (strcmp(val, "reynolds") == 0) {
                opt.cav = RS_CAV_REYNOLDS;
            } else if (strcmp(val, "jfo") == 0) {
                opt.cav = RS_CAV_JFO;
            } else {
                fprintf(stderr, "ringsim cycle: --cavitation: expected reynolds or jfo, got '%s'\n", val);
                return 2;
            }
        } else if (strcmp(a, "--snap-deg") == 0) {
            char buf[256], *tok, *save = NULL;
            opt.n_snap = 0;
            snprintf(buf, sizeof buf, "%s", val);
            for (tok = strtok_r(buf, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save)) {
                if (opt.n_snap >= RS_CYCLE_MAX_SNAP || cli_num(a, tok, 0.0, 720.0, &opt.snap_deg[opt.n_snap]) != 0) {
                    fprintf(stderr, "ringsim cycle: --snap-deg: at most %d angles in [0, 720]\n", RS_CYCLE_MAX_SNAP);
                    return 2;
                }
                ++opt.n_snap;
            }
        } else {
            fprintf(stderr, "ringsim cycle: unknown option '%s' (see 'ringsim cycle --help')\n", a);
            return 2;
        }
        i += takes;
    }
    if (engine == NULL || out == NULL) {
        fprintf(stderr, "ringsim cycle: missing %s (see 'ringsim cycle --help')\n", engine == NULL ? "--engine FILE" : "--out DIR");
        return 2;
    }
    if (trace != NULL && have_load) {
        fprintf(stderr, "ringsim cycle: --load applies to the synthetic trace only, not with --trace\n");
        return 2;
    }
    {
        const long n = lround(720.0 / opt.step_deg);
        if (fabs((double)n * opt.step_deg - 720.0) > 1e-9) {
            fprintf(stderr, "ringsim cycle: --step-deg %g does not divide 720\n", opt.step_deg);
            return 2;
        }
    }
    opt.progress = !quiet;
    if (rs_pipeline_run(engine, trace, load, rpm, quiet, &pl, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s\n", err.msg);
        return 1;
    }
    if (rs_cycle_shapes_init(&shapes, &pl.cfg, opt.ny > 1, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s\n", err.msg);
        rs_pipeline_free(&pl);
        return 1;
    }
    if (rs_cycle_run(&pl.cfg, &pl.gas, &opt, &shapes.cg, &res, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s\n", err.msg);
        rs_cycle_shapes_free(&shapes);
        rs_pipeline_free(&pl);
        return 1;
    }
    if (rs_mkdir1(out) != 0 || rs_cycle_write(out, &res, &err) != RS_OK) {
        fprintf(stderr, "ringsim: cycle: cannot write to '%s'%s%s\n", out, err.msg[0] ? ": " : "", err.msg);
        rs_cycle_res_free(&res);
        rs_cycle_shapes_free(&shapes);
        rs_pipeline_free(&pl);
        return 1;
    }
    {
        char path[4200];
        rs_atomic_t a;
        snprintf(path, sizeof path, "%s/cycle.json", out);
        if (rs_atomic_open(&a, path, &err) == RS_OK) {
            rs_cycle_summary_json(a.f, &pl, &opt, &res, out);
            (void)rs_atomic_commit(&a, &err);
        }
    }
    rs_cycle_summary_json(stdout, &pl, &opt, &res, out);
    rs_cycle_res_free(&res);
    rs_cycle_shapes_free(&shapes);
    rs_pipeline_free(&pl);
    return fflush(stdout) == 0 ? 0 : 1;
}
