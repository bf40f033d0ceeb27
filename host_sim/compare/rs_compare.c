/* ringsim compare: reference solver vs the ECU estimator.  See rs_compare.h. */
#include "rs_compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "rs_calgen.h"
#include "rs_cycle_cli.h"
#include "rs_pipeline.h"
#include "rs_util.h"
#include "rs_wear.h"
#include "rw_est.h"
#include "rw_kin.h"

static const char *g_help =
    "usage: ringsim compare --engine FILE (--trace FILE | [--load F] [--rpm N]) [options]\n"
    "\n"
    "Runs the reference solver (ringsim cycle, nx 80, elastic unless --rigid) and the ECU\n"
    "estimator (the firmware, float32, calibration built from the same engine file) on the\n"
    "same cylinder-pressure trace and prints one JSON object with, per ring, both values and\n"
    "the relative errors h_min_rel_err, h_rms_rel_err, w_asp_rel_err, friction_rel_err, and\n"
    "wear_max_rel_err for the liner wear of the cycle (docs/ESTIMATOR.md).\n"
    "\n"
    "  --engine FILE   engine configuration (host_sim/engines/study_5ring.ini)\n"
    "  --trace FILE    cylinder pressure CSV crank_deg,p_cyl_pa[,speed_rpm] (else synthetic)\n"
    "  --load F        synthetic trace load 0.001..1.2 (default 1)\n"
    "  --rpm N         speed [rpm] (default: the trace's or the engine's)\n"
    "  --cycles N      estimator cycles from its initial state, the last compared (default 12)\n"
    "  --rigid         reference without elastic deformation\n"
    "  --out DIR       also write DIR/compare_ring<i>.csv and DIR/compare_liner.csv\n"
    "  --quiet         no progress on stderr\n";


rs_status_t rs_compare_ref_liner(const rs_config_t *cfg, const rw_cal_t *cal, const rs_cycle_res_t *res,
                                 double *wear_m, rs_err_t *err)
{
    /* the reference wear model of issue 5 (host_sim/solver/cycle/rs_wear: Eq. 19, exact travel overlap, trapezoidal
     * in time, the gap arc unworn) on the estimator's depth bins, one angle bin (the bore mean) */
    rs_wear_t w;
    rs_status_t st;
    unsigned b;
    if ((double)cal->wear_z0_m != 0.0) {
        return rs_fail(err, RS_E_ARG, "compare: the estimator's wear bins must start at the liner top");
    }
    if ((st = rs_wear_init(&w, cfg, res, (double)cal->wear_dz_m, 1, err)) != RS_OK) {
        return st;
    }
    if ((st = rs_wear_add_cycle(&w, cfg, res, cfg->wear_kappa, 1.0, err)) != RS_OK) {
        rs_wear_free(&w);
        return st;
    }
    for (b = 0; b < RW_WEAR_BINS; ++b) {
        wear_m[b] = ((int)b < w.nz) ? rs_wear_liner_m(&w, -1, (int)b, 0) : 0.0;
    }
    rs_wear_free(&w);
    return RS_OK;
}

typedef struct {
    double h_min_m, w_asp_n, f_n, h0_m;
} cmp_rec_t;

static double relerr(double est, double ref)
{
    const double a = fabs(ref);
    return a > 0.0 ? fabs(est - ref) / a : fabs(est - ref);
}

static int cmp_num(const char *opt, const char *s, double lo, double hi, double *v)
{
    return rs_cli_num("compare", opt, s, lo, hi, v);
}

int rs_compare_main(int argc, char **argv)
{
    const char *engine = NULL, *trace = NULL, *out = NULL;
    double load = 1.0, rpm = 0.0, v;
    int quiet = 0, rigid = 0, cycles = 12, i, r, have_load = 0;
    rs_pipeline_t pl;
    rs_cycle_opt_t opt;
    rs_cycle_shapes_t shapes;
    rs_cycle_res_t res;
    rs_err_t err;
    static rs_cal_t calb;
    const rw_cal_t *const calp = &calb.cal;
    static rw_est_model_t model;
    static cmp_rec_t est_rec[RW_CAL_RINGS][720];
    static float gas_est[720][RW_CAL_CHAMBERS];
    static double wear_ref[RW_WEAR_BINS], wear_est[RW_WEAR_BINS];
    static uint64_t wear_start[RW_WEAR_BINS], ring_start[RW_CAL_RINGS];
    rw_est_cal_t ecal;
    rw_est_t est;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i], *val = (i + 1 < argc) ? argv[i + 1] : NULL;
        int takes = 1;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(g_help, stdout);
            return 0;
        } else if (strcmp(a, "--quiet") == 0) {
            quiet = 1;
            takes = 0;
        } else if (strcmp(a, "--rigid") == 0) {
            rigid = 1;
            takes = 0;
        } else if (val == NULL) {
            fprintf(stderr, "ringsim compare: %s needs a value (see 'ringsim compare --help')\n", a);
            return 2;
        } else if (strcmp(a, "--engine") == 0) {
            engine = val;
        } else if (strcmp(a, "--trace") == 0) {
            trace = val;
        } else if (strcmp(a, "--out") == 0) {
            out = val;
        } else if (strcmp(a, "--load") == 0) {
            if (cmp_num(a, val, 1e-3, 1.2, &load) != 0) return 2;
            have_load = 1;
        } else if (strcmp(a, "--rpm") == 0) {
            if (cmp_num(a, val, 100.0, 2000.0, &rpm) != 0) return 2;
        } else if (strcmp(a, "--cycles") == 0) {
            if (cmp_num(a, val, 2, 1000, &v) != 0) return 2;
            cycles = (int)v;
        } else {
            fprintf(stderr, "ringsim compare: unknown option '%s' (see 'ringsim compare --help')\n", a);
            return 2;
        }
        i += takes;
    }
    if (engine == NULL) {
        fprintf(stderr, "ringsim compare: missing --engine FILE (see 'ringsim compare --help')\n");
        return 2;
    }
    if (trace != NULL && have_load) {
        fprintf(stderr, "ringsim compare: --load applies to the synthetic trace only, not with --trace\n");
        return 2;
    }
    if (rs_pipeline_run(engine, trace, load, rpm, quiet, &pl, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s\n", err.msg);
        return 1;
    }
    /* the estimator's calibration: from the configuration only, for the reference's face model */
    if (rs_calgen_build_face(&pl.cfg, !rigid, &calb, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s\n", err.msg);
        rs_pipeline_free(&pl);
        return 1;
    }
    /* reference: the cycle verb's defaults, asperity fields kept */
    rs_cycle_opt_default(&opt);
    opt.nx = 80;
    opt.ny = 1;
    opt.cycles = 6;
    opt.ny_elastic = rigid ? 0 : 16;
    opt.keep_p_asp = 1;
    opt.n_snap = 0;
    opt.progress = !quiet;
    if (rs_cycle_shapes_init(&shapes, &pl.cfg, 0, &err) != RS_OK ||
        rs_cycle_run(&pl.cfg, &pl.gas, &opt, &shapes.cg, &res, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s\n", err.msg);
        rs_pipeline_free(&pl);
        return 1;
    }
    rs_cycle_shapes_free(&shapes);
    if (res.n != 720) {
        fprintf(stderr, "ringsim compare: the reference cycle must have 720 steps\n");
        rs_cycle_res_free(&res);
        rs_pipeline_free(&pl);
        return 1;
    }
    if (rs_compare_ref_liner(&pl.cfg, calp, &res, wear_ref, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s\n", err.msg);
        rs_cycle_res_free(&res);
        rs_pipeline_free(&pl);
        return 1;
    }

    /* estimator: the firmware on the same samples, 1 deg, from crank 0 */
    rw_est_cal_from(calp, &ecal);
    if (rw_est_init(&est, &ecal) != RW_OK || rw_est_model_init(&model, calp) != RW_OK ||
        rw_est_attach(&est, &model) != RW_OK) {
        fprintf(stderr, "ringsim compare: estimator calibration rejected\n");
        rs_cycle_res_free(&res);
        rs_pipeline_free(&pl);
        return 1;
    }
    {
        long k, n = (long)cycles * 720L;
        for (k = 0; k <= n; ++k) {
            const long deg = k % 720L;
            const double p = rs_trace_p_pa(&pl.trace, (double)deg);
            if (k == n - 719L) {
                rw_est_wear_flush(&model); /* the table holds everything before the compared cycle */
                memcpy(wear_start, model.wear.liner_lsb, sizeof wear_start);
                memcpy(ring_start, model.wear.ring_lsb, sizeof ring_start);
            }
            (void)rw_est_push_sample(&est, (float)deg, (float)p, (float)pl.rpm);
            if (k >= n - 719L) {
                /* reference step s holds crank (s + 1) deg */
                const long s = k - (n - 719L);
                for (r = 0; r < (int)RW_CAL_RINGS; ++r) {
                    est_rec[r][s].h_min_m = model.out[r].h_min_m;
                    est_rec[r][s].h0_m = model.out[r].h0_m;
                    est_rec[r][s].w_asp_n = model.out[r].w_asp_n;
                    est_rec[r][s].f_n = model.out[r].f_hydro_n + model.out[r].f_asp_n;
                }
                for (i = 0; i < (int)RW_CAL_CHAMBERS; ++i) {
                    gas_est[s][i] = model.gas.p_pa[i];
                }
            }
        }
        rw_est_wear_flush(&model); /* ... and now everything to its end */
        for (i = 0; i < (int)RW_WEAR_BINS; ++i) {
            wear_est[i] = (double)(model.wear.liner_lsb[i] - wear_start[i]) * 1e-18;
        }
    }

    /* metrics and JSON */
    printf("{\"verb\":\"compare\",\"engine\":\"%s\",\"trace\":\"%s\",\"speed_rpm\":%.6g,", engine,
           trace != NULL ? trace : "synthetic", pl.rpm);
    if (trace == NULL) {
        printf("\"load\":%.6g,", load);
    }
    printf("\"estimator_cycles\":%d,\"reference\":{\"nx\":%d,\"elastic\":%s,\"cycles_run\":[", cycles, opt.nx,
           rigid ? "false" : "true");
    for (r = 0; r < res.rings; ++r) {
        printf("%s%d", r ? "," : "", res.cycles_run[r]);
    }
    printf("]},\"rings\":[");
    for (r = 0; r < res.rings; ++r) {
        double hmin_e = INFINITY, hmin_r = INFINITY, se = 0.0, sr = 0.0, we = 0.0, wr = 0.0, fe = 0.0, fr = 0.0;
        double rw_ref = 0.0;
        const double rw_est = (double)(model.wear.ring_lsb[r] - ring_start[r]) * 1e-18;
        size_t s;
        for (s = 0; s < res.n; ++s) {
            const rs_ringdyn_out_t *o = &res.out[r][s];
            const double he = est_rec[r][s].h_min_m;
            hmin_e = fmin(hmin_e, he);
            hmin_r = fmin(hmin_r, o->h_min_m);
            se += (he - o->h_min_m) * (he - o->h_min_m);
            sr += o->h_min_m * o->h_min_m;
            we += est_rec[r][s].w_asp_n;
            wr += o->w_asp_n;
            fe += fabs(est_rec[r][s].f_n);
            fr += fabs(o->f_hydro_n + o->f_asp_n);
            {
                /* ring radial wear of the cycle, Eq. 19 per unit area with the mean asperity pressure */
                rw_kin_f64_t kk;
                const rs_ring_t *rc = &pl.cfg.ring[r];
                const double circ = 3.14159265358979323846 * pl.cfg.bore_m - rc->gap_width_m;
                (void)rw_kin_eval_f64(pl.cfg.stroke_m, pl.cfg.rod_m, pl.rpm, res.crank_deg[s], &kk);
                rw_ref += pl.cfg.wear_kappa * o->w_asp_n / (rc->axial_height_m * circ) * fabs(kk.v_mps) /
                          (6.0 * pl.rpm) / (3.0 * rc->yield_pa);
            }
        }
        {
            const double dt = 1.0 / (6.0 * pl.rpm), nn = (double)res.n;
            printf("%s{\"ring\":%d,\"h_min_m\":{\"est\":%.5e,\"ref\":%.5e},\"h_min_rel_err\":%.4e,"
                   "\"h_rms_m\":{\"est_minus_ref\":%.5e,\"ref\":%.5e},\"h_rms_rel_err\":%.4e,"
                   "\"w_asp_int_ns\":{\"est\":%.5e,\"ref\":%.5e},\"w_asp_rel_err\":%.4e,"
                   "\"friction_mean_n\":{\"est\":%.5e,\"ref\":%.5e},\"friction_rel_err\":%.4e,"
                   "\"ring_wear_cycle_m\":{\"est\":%.5e,\"ref\":%.5e}}",
                   r ? "," : "", r + 1, hmin_e, hmin_r, relerr(hmin_e, hmin_r), sqrt(se / nn), sqrt(sr / nn),
                   sqrt(se / fmax(sr, 1e-300)), we * dt, wr * dt, relerr(we, wr), fe / nn, fr / nn, relerr(fe, fr),
                   rw_est, rw_ref);
        }
    }
    {
        double wmax = 0.0, emax = 0.0, gerr[RW_CAL_CHAMBERS] = {0};
        int n_used = 0;
        for (i = 0; i < (int)RW_WEAR_BINS; ++i) {
            wmax = fmax(wmax, wear_ref[i]);
        }
        for (i = 0; i < (int)RW_WEAR_BINS; ++i) {
            if (wear_ref[i] > 0.1 * wmax) {
                emax = fmax(emax, relerr(wear_est[i], wear_ref[i]));
                ++n_used;
            }
        }
        double emax_w = 0.0;
        for (i = 0; i < (int)RW_WEAR_BINS; ++i) {
            emax_w = fmax(emax_w, wear_est[i]);
        }
        printf("],\"liner\":{\"bins\":%u,\"bin_m\":%.5e,\"bins_compared\":%d,\"wear_cycle_max_m\":{\"est\":%.5e,\"ref\":%.5e},"
               "\"wear_max_rel_err\":%.4e},",
               RW_WEAR_BINS, (double)calp->wear_dz_m, n_used, emax_w, wmax, emax);
        for (i = 0; i < (int)RW_CAL_CHAMBERS; ++i) {
            double pmax = 0.0, dmax = 0.0;
            size_t s;
            for (s = 0; s < 720; ++s) {
                const double pref = pl.gas.p_pa[(2 * (s + 1) % 1440) * (size_t)pl.gas.n_ch + (size_t)i];
                pmax = fmax(pmax, pref);
                dmax = fmax(dmax, fabs(gas_est[s][i] - pref));
            }
            gerr[i] = dmax / pmax;
        }
        printf("\"gas\":{\"p_max_err_rel\":[%.4e,%.4e,%.4e,%.4e]},", gerr[0], gerr[1], gerr[2], gerr[3]);
        printf("\"estimator_diag\":{\"steps\":%u,\"ring_evals_mean\":%.3f,\"ring_evals_max\":%u,\"ring_noconv\":%u,\"ring_clamp\":%u,\"ring_collapse\":%u,"
               "\"gas_clamp\":%u}}\n",
               (unsigned)model.diag.steps, (double)model.diag.ring_evals / (5.0 * (double)model.diag.steps),
               (unsigned)model.diag.ring_evals_max, (unsigned)model.diag.ring_noconv, (unsigned)model.diag.ring_clamp,
               (unsigned)model.diag.ring_collapse, (unsigned)model.diag.gas_clamp);
    }
    if (out != NULL) {
        char path[4200];
        FILE *f;
        if (rs_mkdir1(out) != 0) {
            fprintf(stderr, "ringsim compare: cannot create '%s'\n", out);
        } else {
            for (r = 0; r < res.rings; ++r) {
                size_t s;
                snprintf(path, sizeof path, "%s/compare_ring%d.csv", out, r + 1);
                f = fopen(path, "w");
                if (f == NULL) {
                    continue;
                }
                fprintf(f, "crank_deg,h_min_est_m,h_min_ref_m,w_asp_est_n,w_asp_ref_n,f_est_n,f_ref_n\n");
                for (s = 0; s < res.n; ++s) {
                    const rs_ringdyn_out_t *o = &res.out[r][s];
                    fprintf(f, "%g,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e\n", res.crank_deg[s], est_rec[r][s].h_min_m,
                            o->h_min_m, est_rec[r][s].w_asp_n, o->w_asp_n, est_rec[r][s].f_n,
                            o->f_hydro_n + o->f_asp_n);
                }
                fclose(f);
            }
            snprintf(path, sizeof path, "%s/compare_liner.csv", out);
            f = fopen(path, "w");
            if (f != NULL) {
                fprintf(f, "depth_m,wear_est_m,wear_ref_m\n");
                for (i = 0; i < (int)RW_WEAR_BINS; ++i) {
                    fprintf(f, "%.6e,%.6e,%.6e\n", (double)calp->wear_z0_m + (i + 0.5) * (double)calp->wear_dz_m,
                            wear_est[i], wear_ref[i]);
                }
                fclose(f);
            }
        }
    }
    rs_cycle_res_free(&res);
    rs_pipeline_free(&pl);
    return fflush(stdout) == 0 ? 0 : 1;
}
