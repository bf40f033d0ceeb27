/* ringsim wear.  See rs_wear_cli.h and rs_wear.h. */
#include "rs_wear_cli.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "rs_cycle_cli.h"
#include "rs_pipeline.h"
#include "rs_util.h"

/* The study's calibration point (Table 2, "simulated result"): 0.030 mm at 160 mm after 400 h warm. */
#define FIT_DEPTH_M 0.160
#define FIT_WEAR_M 0.030e-3
/* the two depths of Table 2 */
#define DEPTH_A_M 0.160
#define DEPTH_B_M 0.350

static const char *const g_help_wear =
    "usage: ringsim wear --engine FILE [--trace FILE | --load FRAC] [--rpm N] --hours H\n"
    "                    [--start warm|cold [--duration-s S]] --out DIR [options]\n"
    "       ringsim wear --engine FILE --hours H --fit-kappa [options]\n"
    "\n"
    "Adhesive wear of the ring faces and the liner (study Eq. 19, Archard:\n"
    "dh/ds = kappa p_asp / (3 sigma_s), sigma_s the yield limit of the worn surface)\n"
    "from the asperity pressure of the periodic ring-pack cycle (ringsim cycle),\n"
    "accumulated over H hours at the operating point (rpm/2 cycles per minute) and\n"
    "mapped onto a liner grid through each ring's position on the piston (rs_wear.h).\n"
    "\n"
    "options:\n"
    "  --engine FILE        engine configuration (host_sim/engines/*.ini); kappa from [wear]\n"
    "  --trace FILE         cylinder pressure CSV; default synthetic\n"
    "  --load FRAC          load of the synthetic trace, (0, 1.2] (default 1)\n"
    "  --rpm N              engine speed [rev/min] (default: trace or configuration)\n"
    "  --hours H            running time [h], >= 0 (with --start cold it includes the start)\n"
    "  --start warm|cold    warm: H hours at the warm operating point (default); cold: the first\n"
    "                       S seconds are a cold start, the rest warm\n"
    "  --duration-s S       length of the cold start [s] (default 150, the study's)\n"
    "  --stages N           quasi-steady cycles over the cold start (default 6)\n"
    "  --t-ambient-k T      start temperature of liner and oil (default 293.15)\n"
    "  --t-coolant-k T      warm jacket-water temperature (default 358.15)\n"
    "  --tau-wall-s S       first-order lag of the liner wall over the coolant (default 52)\n"
    "  --tau-coolant-s S    first-order lag of the coolant circuit (default 1200)\n"
    "  --fill-start F       JFO inlet fill fraction at the start, (0, 1] (default 0.2)\n"
    "  --tau-oil-s S        oil-supply build-up time constant (default 60)\n"
    "  --kappa K            wear constant instead of the configuration's (sensitivity runs)\n"
    "  --fit-kappa          fit kappa so that the warm wear at 160 mm after H hours is 0.030 mm\n"
    "                       (study Table 2, simulated); prints JSON, writes nothing\n"
    "  --out DIR            output directory (created)\n"
    "  --nx N  --ny N  --step-deg S  --ny-elastic N  --rigid  --cycles N  --periodic-tol T\n"
    "                       film mesh and cycle as in ringsim cycle (defaults 80, 1, 1, 16, elastic, 6, 1e-6;\n"
    "                       with --start cold and none of these given: nx 40, 2 deg, rigid, for the start\n"
    "                       and its warm reference, since cold starved films make the EHL iteration slow)\n"
    "  --dz-m D             liner depth bin [m] (default 1e-3)\n"
    "  --ntheta N           liner circumferential bins (default 36)\n"
    "  --quiet              no progress on stderr\n"
    "\n"
    "cold-start model: liner T(z,t) = T_amb + (T_warm(z) - T_cool) a(t) + (T_cool - T_amb) c(t),\n"
    "a = 1 - exp(-t/tau_wall), c = 1 - exp(-t/tau_coolant) (lumped capacitance: liner wall\n"
    "7800 kg/m^3 x 460 J/(kg K) x 25 mm over 1/3000 + 0.0125/50 m^2K/W -> 52 s); oil film at the\n"
    "wall temperature; oil supply fill(t) = 1 - (1 - fill_0) exp(-t/tau_oil) (ring-pack oil\n"
    "residence time ~60 s, Stark et al. 2005) as the JFO inlet fill fraction of every ring.\n"
    "Each stage is a periodic cycle at the stage means; the warm reference is flooded.\n"
    "\n"
    "writes: DIR/liner_wear.csv    depth_m,theta_deg,wear_m,wear_ring1_m..wear_ring<n>_m (bin centres)\n"
    "        DIR/liner_profile.csv depth_m,wear_m,wear_ring<i>_m (circumferential means)[,wear_start_m,\n"
    "                              wear_warm_same_time_m]\n"
    "        DIR/ring<i>_wear.csv  x_m,y_m,wear_m (ring face, x from the face centre, + down)\n"
    "        DIR/start_stages.csv  (cold) stage,t0_s,t1_s,fill_in,t_liner_top_k,t_liner_bottom_k,\n"
    "                              max_liner_wear_per_cycle_m,liner_volume_per_cycle_m3\n"
    "        DIR/wear.json         the summary that is also printed on stdout\n";

void rs_wear_cold_default(rs_wear_cold_t *c)
{
    c->duration_s = 150.0;     /* study 5.3 */
    c->stages = 6;
    c->t_ambient_k = 293.15;   /* assumed: 20 C engine room, engine not preheated */
    c->t_coolant_k = 358.15;   /* as the [liner] comment of the engine file: coolant ~85..90 C */
    /* lumped capacitance tau = rho c delta R'' (Incropera & DeWitt ch. 5): liner 7800 kg/m^3
     * (Table 1), grey iron 460 J/(kg K), wall 25 mm (assumed, ~0.09 bore), R'' = half-wall
     * conduction 0.0125/50 + jacket-water film 1/3000 m^2 K/W -> 52 s */
    c->tau_wall_s = 52.0;
    /* assumed: coolant circuit of a 4.6 MW engine, ~3e7 J/K of metal and water over ~1.5 MW
     * of jacket heat: ~20 min */
    c->tau_coolant_s = 1200.0;
    c->fill_0 = 0.2;           /* assumed: residual oil layer after standstill, a sensitivity input */
    c->tau_oil_s = 60.0;       /* Stark et al. 2005: ring-pack oil residence time ~60 s */
}

/* mean of exp(-t/tau) over [t0, t1] */
static double mean_exp(double t0, double t1, double tau)
{
    if (!(tau > 0.0)) {
        return 0.0;
    }
    return -tau / (t1 - t0) * exp(-t0 / tau) * expm1(-(t1 - t0) / tau); /* no cancellation for short stages */
}

void rs_wear_cold_stage(const rs_wear_cold_t *c, int s, rs_cycle_opt_t *opt, double *t0_s, double *t1_s)
{
    const double t0 = c->duration_s * s / c->stages, t1 = c->duration_s * (s + 1) / c->stages;
    const double a = 1.0 - mean_exp(t0, t1, c->tau_wall_s), cc = 1.0 - mean_exp(t0, t1, c->tau_coolant_s);
    /* T = T_amb + (T_cfg - T_cool) a + (T_cool - T_amb) c = a T_cfg + T_amb (1 - c) + T_cool (c - a) */
    opt->t_liner_scale = a;
    opt->t_liner_offset_k = c->t_ambient_k * (1.0 - cc) + c->t_coolant_k * (cc - a);
    opt->fill_in = 1.0 - (1.0 - c->fill_0) * mean_exp(t0, t1, c->tau_oil_s);
    opt->cav = RS_CAV_JFO;
    *t0_s = t0;
    *t1_s = t1;
}

static int num_arg(const char *opt, const char *s, double lo, double hi, double *v)
{
    return rs_cli_num("wear", opt, s, lo, hi, v);
}

static int int_arg(const char *opt, const char *s, int lo, int hi, int *v)
{
    double x;
    if (num_arg(opt, s, lo, hi, &x) != 0) {
        return -1;
    }
    if (x != floor(x)) {
        fprintf(stderr, "ringsim wear: %s: expected an integer in [%d, %d], got '%s'\n", opt, lo, hi, s);
        return -1;
    }
    *v = (int)x;
    return 0;
}

typedef struct {
    rs_pipeline_t pl;
    rs_cycle_shapes_t shapes;
    rs_cycle_opt_t base;
    int quiet;
} wear_ctx_t;

/* one periodic cycle at opt; res owned by the caller on success */
static rs_status_t run_cycle(wear_ctx_t *c, const rs_cycle_opt_t *opt, const char *what, rs_cycle_res_t *res,
                             rs_err_t *err)
{
    rs_status_t st;
    int r;
    if (!c->quiet) {
        fprintf(stderr, "ringsim wear: %s: cycle (fill %.3g, liner %.1f..%.1f K)\n", what, opt->fill_in,
                opt->t_liner_offset_k + opt->t_liner_scale * c->pl.cfg.liner_t_top_k,
                opt->t_liner_offset_k + opt->t_liner_scale * c->pl.cfg.liner_t_bottom_k);
    }
    if ((st = rs_cycle_run(&c->pl.cfg, &c->pl.gas, opt, &c->shapes.cg, res, err)) != RS_OK) {
        return st;
    }
    for (r = 0; r < res->rings; ++r) {
        if (res->failed_steps[r] > 0 && !c->quiet) {
            fprintf(stderr, "ringsim wear: %s: warning: ring %d has %d steps whose force balance did not converge\n",
                    what, r + 1, res->failed_steps[r]);
        }
    }
    if (!c->quiet) {
        fprintf(stderr, "ringsim wear: %s: done in %.1f s\n", what, res->run_time_s);
    }
    return RS_OK;
}

static double cycles_per_s(const rs_config_t *cfg) { return cfg->speed_rpm / 120.0; } /* four-stroke */


static rs_status_t write_liner(const char *dir, const rs_wear_t *w, rs_err_t *err)
{
    char path[4200];
    rs_atomic_t a;
    rs_status_t st;
    int iz, t, r;
    snprintf(path, sizeof path, "%s/liner_wear.csv", dir);
    if ((st = rs_atomic_open(&a, path, err)) != RS_OK) {
        return st;
    }
    fprintf(a.f, "depth_m,theta_deg,wear_m");
    for (r = 0; r < w->rings; ++r) {
        fprintf(a.f, ",wear_ring%d_m", r + 1);
    }
    fprintf(a.f, "\n");
    for (t = 0; t < w->nt; ++t) {
        for (iz = 0; iz < w->nz; ++iz) {
            fprintf(a.f, "%.6g,%.6g,%.6e", rs_wear_depth_m(w, iz), rs_wear_theta_deg(w, t), rs_wear_liner_m(w, -1, iz, t));
            for (r = 0; r < w->rings; ++r) {
                fprintf(a.f, ",%.6e", rs_wear_liner_m(w, r, iz, t));
            }
            fprintf(a.f, "\n");
        }
        fprintf(a.f, "\n"); /* gnuplot grid blocks */
    }
    return rs_atomic_commit(&a, err);
}

static double bin_mean(const rs_wear_t *w, int ring, int iz)
{
    double s = 0.0;
    int t;
    for (t = 0; t < w->nt; ++t) {
        s += rs_wear_liner_m(w, ring, iz, t);
    }
    return s / w->nt;
}

static rs_status_t write_profile(const char *dir, const rs_wear_t *w, const rs_wear_t *start, const rs_wear_t *warm1,
                                 double start_cycles, rs_err_t *err)
{
    char path[4200];
    rs_atomic_t a;
    rs_status_t st;
    int iz, r;
    snprintf(path, sizeof path, "%s/liner_profile.csv", dir);
    if ((st = rs_atomic_open(&a, path, err)) != RS_OK) {
        return st;
    }
    fprintf(a.f, "depth_m,wear_m");
    for (r = 0; r < w->rings; ++r) {
        fprintf(a.f, ",wear_ring%d_m", r + 1);
    }
    fprintf(a.f, "%s\n", start != NULL ? ",wear_start_m,wear_warm_same_time_m" : "");
    for (iz = 0; iz < w->nz; ++iz) {
        fprintf(a.f, "%.6g,%.6e", rs_wear_depth_m(w, iz), bin_mean(w, -1, iz));
        for (r = 0; r < w->rings; ++r) {
            fprintf(a.f, ",%.6e", bin_mean(w, r, iz));
        }
        if (start != NULL) {
            fprintf(a.f, ",%.6e,%.6e", bin_mean(start, -1, iz), start_cycles * bin_mean(warm1, -1, iz));
        }
        fprintf(a.f, "\n");
    }
    return rs_atomic_commit(&a, err);
}

static rs_status_t write_rings(const char *dir, const rs_wear_t *w, const rs_config_t *cfg, rs_err_t *err)
{
    char path[4200];
    rs_atomic_t a;
    rs_status_t st;
    int r, i, j;
    for (r = 0; r < w->rings; ++r) {
        const double b = cfg->ring[r].axial_height_m, l = 3.14159265358979323846 * cfg->bore_m - cfg->ring[r].gap_width_m;
        double y = 0.0;
        snprintf(path, sizeof path, "%s/ring%d_wear.csv", dir, r + 1);
        if ((st = rs_atomic_open(&a, path, err)) != RS_OK) {
            return st;
        }
        fprintf(a.f, "x_m,y_m,wear_m\n");
        for (j = 0; j < w->ny; ++j) {
            const double yc = y + 0.5 * w->dy_frac[j] * l;
            for (i = 0; i < w->nx; ++i) {
                fprintf(a.f, "%.6e,%.6e,%.6e\n", w->x_frac[i] * b, yc, w->ring_wear_m[r][(size_t)j * (size_t)w->nx + (size_t)i]);
            }
            fprintf(a.f, "\n");
            y += w->dy_frac[j] * l;
        }
        if ((st = rs_atomic_commit(&a, err)) != RS_OK) {
            return st;
        }
    }
    return RS_OK;
}

typedef struct {
    double t0, t1, fill, t_top, t_bottom, max_per_cycle, vol_per_cycle, run_s;
    int failed_steps; /* steps of all rings whose force balance did not converge */
} stage_row_t;

static rs_status_t write_stages(const char *dir, const stage_row_t *sr, int n, rs_err_t *err)
{
    char path[4200];
    rs_atomic_t a;
    rs_status_t st;
    int s;
    snprintf(path, sizeof path, "%s/start_stages.csv", dir);
    if ((st = rs_atomic_open(&a, path, err)) != RS_OK) {
        return st;
    }
    fprintf(a.f, "stage,t0_s,t1_s,fill_in,t_liner_top_k,t_liner_bottom_k,max_liner_wear_per_cycle_m,liner_volume_per_cycle_m3\n");
    for (s = 0; s < n; ++s) {
        fprintf(a.f, "%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6e,%.6e\n", s + 1, sr[s].t0, sr[s].t1, sr[s].fill, sr[s].t_top,
                sr[s].t_bottom, sr[s].max_per_cycle, sr[s].vol_per_cycle);
    }
    return rs_atomic_commit(&a, err);
}

static double sum_vol(const rs_wear_t *w)
{
    double s = 0.0;
    int r;
    for (r = 0; r < w->rings; ++r) {
        s += w->liner_volume_m3[r];
    }
    return s;
}

static void summary_json(FILE *f, const wear_ctx_t *c, const rs_wear_t *w, double hours, double kappa, int cold,
                         const rs_wear_cold_t *cs, const rs_wear_t *start, const rs_wear_t *warm1, const stage_row_t *sr,
                         double run_s, const char *out)
{
    const rs_config_t *cfg = &c->pl.cfg;
    const double vtot = sum_vol(w), vgrid = rs_wear_liner_grid_volume_m3(w, cfg, -1);
    double zmax, thmax, wmax;
    int r, i;
    wmax = rs_wear_liner_max_m(w, &zmax, &thmax);
    fprintf(f, "{\"verb\":\"wear\",\"start\":\"%s\",\"hours\":%.6g,\"speed_rpm\":%.6g,", cold ? "cold" : "warm", hours,
            cfg->speed_rpm);
    if (!isnan(c->pl.load)) {
        fprintf(f, "\"load\":%.6g,", c->pl.load);
    }
    fprintf(f, "\"cycles\":%.6e,\"kappa\":%.6e,\"sigma_s_liner_pa\":%.6g,", w->cycles, kappa, cfg->liner_yield_pa);
    fprintf(f, "\"nx\":%d,\"ny\":%d,\"step_deg\":%.6g,\"ny_elastic\":%d,\"dz_m\":%.6g,\"ntheta\":%d,", c->base.nx,
            c->base.ny, c->base.step_deg, c->base.ny_elastic, w->dz_m, w->nt);
    fprintf(f, "\"wear_at_160mm_m\":%.6e,\"wear_at_350mm_m\":%.6e,\"ratio_160_350\":%.6g,",
            rs_wear_liner_mean_at_m(w, -1, DEPTH_A_M), rs_wear_liner_mean_at_m(w, -1, DEPTH_B_M),
            rs_wear_liner_mean_at_m(w, -1, DEPTH_A_M) / rs_wear_liner_mean_at_m(w, -1, DEPTH_B_M));
    fprintf(f, "\"max_wear_m\":%.6e,\"max_wear_depth_m\":%.6g,\"max_wear_theta_deg\":%.6g,", wmax, zmax, thmax);
    fprintf(f, "\"liner_volume_m3\":%.6e,\"volume_check_rel\":%.3e,\"ring_share\":[", vtot,
            vtot > 0.0 ? fabs(vgrid - vtot) / vtot : 0.0);
    for (r = 0; r < w->rings; ++r) {
        fprintf(f, "%s%.6g", r ? "," : "", vtot > 0.0 ? w->liner_volume_m3[r] / vtot : 0.0);
    }
    fprintf(f, "],\"rings\":[");
    for (r = 0; r < w->rings; ++r) {
        const size_t n = (size_t)w->nx * (size_t)w->ny;
        double fmaxv = 0.0, fmean = 0.0, xmax = 0.0, zr = 0.0, lmax = 0.0, wc = 0.0, we = 0.0;
        size_t k;
        int iz, t;
        for (k = 0; k < n; ++k) {
            const double v = w->ring_wear_m[r][k];
            if (v > fmaxv) {
                fmaxv = v;
                xmax = w->x_frac[k % (size_t)w->nx];
            }
        }
        for (k = 0; k < n; ++k) {
            fmean += w->ring_wear_m[r][k] * w->dy_frac[k / (size_t)w->nx] / w->nx;
        }
        for (t = 0; t < w->nt; ++t) {
            for (iz = 0; iz < w->nz; ++iz) {
                if (rs_wear_liner_m(w, r, iz, t) > lmax) {
                    lmax = rs_wear_liner_m(w, r, iz, t);
                    zr = rs_wear_depth_m(w, iz);
                }
            }
        }
        /* face wear at the centre and at the edges (rows averaged over the circumference) */
        for (i = 0; i < w->nx; ++i) {
            double m = 0.0;
            int j;
            for (j = 0; j < w->ny; ++j) {
                m += w->ring_wear_m[r][(size_t)j * (size_t)w->nx + (size_t)i] * w->dy_frac[j];
            }
            if (i == w->nx / 2) {
                wc = m;
            }
            if (i == 0 || i == w->nx - 1) {
                we = fmax(we, m);
            }
        }
        fprintf(f,
                "%s{\"ring\":%d,\"liner_share\":%.6g,\"liner_volume_m3\":%.6e,\"liner_wear_at_160mm_m\":%.6e,"
                "\"liner_wear_at_350mm_m\":%.6e,\"liner_max_wear_m\":%.6e,\"liner_max_wear_depth_m\":%.6g,"
                "\"tdc_zone_m\":[%.6g,%.6g],\"face_wear_max_m\":%.6e,\"face_wear_max_x_frac\":%.4g,"
                "\"face_wear_mean_m\":%.6e,\"face_wear_centre_m\":%.6e,\"face_wear_edge_max_m\":%.6e,\"face_volume_m3\":%.6e}",
                r ? "," : "", r + 1, vtot > 0.0 ? w->liner_volume_m3[r] / vtot : 0.0, w->liner_volume_m3[r],
                rs_wear_liner_mean_at_m(w, r, DEPTH_A_M), rs_wear_liner_mean_at_m(w, r, DEPTH_B_M), lmax, zr,
                cfg->ring[r].position_m, cfg->ring[r].position_m + cfg->ring[r].axial_height_m, fmaxv, xmax, fmean, wc,
                we, w->ring_volume_m3[r]);
    }
    fprintf(f, "]");
    if (cold) {
        double zs, ths;
        const double smax = rs_wear_liner_max_m(start, &zs, &ths);
        const double wrate_min = rs_wear_liner_max_m(warm1, NULL, NULL) * cycles_per_s(cfg) * 60.0;
        int s;
        fprintf(f,
                ",\"cold_start\":{\"duration_s\":%.6g,\"stages\":%d,\"t_ambient_k\":%.6g,\"t_coolant_k\":%.6g,"
                "\"tau_wall_s\":%.6g,\"tau_coolant_s\":%.6g,\"fill_start\":%.6g,\"tau_oil_s\":%.6g,"
                "\"max_wear_m\":%.6e,\"max_wear_depth_m\":%.6g,\"warm_max_wear_per_min_m\":%.6e,"
                "\"warm_equivalent_min\":%.6g,\"study_warm_equivalent_min\":13.8,\"stage_rows\":[",
                cs->duration_s, cs->stages, cs->t_ambient_k, cs->t_coolant_k, cs->tau_wall_s, cs->tau_coolant_s,
                cs->fill_0, cs->tau_oil_s, smax, zs, wrate_min, wrate_min > 0.0 ? smax / wrate_min : 0.0);
        for (s = 0; s < cs->stages; ++s) {
            fprintf(f, "%s{\"t0_s\":%.6g,\"t1_s\":%.6g,\"fill_in\":%.6g,\"t_liner_top_k\":%.6g,\"max_wear_per_cycle_m\":%.6e,\"failed_steps\":%d,\"run_time_s\":%.3f}",
                    s ? "," : "", sr[s].t0, sr[s].t1, sr[s].fill, sr[s].t_top, sr[s].max_per_cycle, sr[s].failed_steps,
                    sr[s].run_s);
        }
        fprintf(f, "]}");
    }
    fprintf(f, ",\"run_time_s\":%.3f", run_s);
    if (out != NULL) {
        fprintf(f, ",\"out\":\"%s\"", out);
    }
    fprintf(f, "}\n");
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int rs_wear_main(int argc, char **argv)
{
    const char *engine = NULL, *trace = NULL, *out = NULL;
    double load = 1.0, rpm = 0.0, hours = -1.0, kappa = -1.0, dz = 1e-3, t_start = now_s();
    int i, mesh_set, have_load = 0, cold = 0, have_start = 0, have_duration = 0, fit = 0, ntheta = 36, rc = 1;
    wear_ctx_t c;
    rs_wear_cold_t cs;
    rs_err_t err;
    rs_cycle_res_t res;
    rs_wear_t total, warm1, start;
    int have_total = 0, have_warm1 = 0, have_start_w = 0;
    stage_row_t sr[64];
    memset(&c, 0, sizeof c);
    memset(sr, 0, sizeof sr);
    rs_wear_cold_default(&cs);
    mesh_set = 0;
    rs_cycle_opt_default(&c.base);
    c.base.nx = 80;
    c.base.ny = 1;
    c.base.cycles = 6;
    c.base.ny_elastic = 16;
    c.base.n_snap = 0;
    c.base.keep_p_asp = 1;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *val = (i + 1 < argc) ? argv[i + 1] : NULL;
        int takes = 1;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(g_help_wear, stdout);
            return 0;
        } else if (strcmp(a, "--quiet") == 0) {
            c.quiet = 1;
            takes = 0;
        } else if (strcmp(a, "--rigid") == 0) {
            c.base.ny_elastic = 0;
            mesh_set = 1;
            takes = 0;
        } else if (strcmp(a, "--fit-kappa") == 0) {
            fit = 1;
            takes = 0;
        } else if (val == NULL) {
            fprintf(stderr, "ringsim wear: %s needs a value (see 'ringsim wear --help')\n", a);
            return 2;
        } else if (strcmp(a, "--engine") == 0) {
            engine = val;
        } else if (strcmp(a, "--trace") == 0) {
            trace = val;
        } else if (strcmp(a, "--out") == 0) {
            out = val;
        } else if (strcmp(a, "--load") == 0) {
            if (num_arg(a, val, 1e-3, 1.2, &load) != 0) return 2;
            have_load = 1;
        } else if (strcmp(a, "--rpm") == 0) {
            if (num_arg(a, val, 1.0, 20000.0, &rpm) != 0) return 2;
        } else if (strcmp(a, "--hours") == 0) {
            if (num_arg(a, val, 0.0, 1e6, &hours) != 0) return 2;
        } else if (strcmp(a, "--start") == 0) {
            if (strcmp(val, "warm") == 0) {
                cold = 0;
            } else if (strcmp(val, "cold") == 0) {
                cold = 1;
            } else {
                fprintf(stderr, "ringsim wear: --start: expected warm or cold, got '%s'\n", val);
                return 2;
            }
            have_start = 1;
        } else if (strcmp(a, "--duration-s") == 0) {
            if (num_arg(a, val, 1e-3, 1e6, &cs.duration_s) != 0) return 2;
            have_duration = 1;
        } else if (strcmp(a, "--stages") == 0) {
            if (int_arg(a, val, 1, 64, &cs.stages) != 0) return 2;
        } else if (strcmp(a, "--t-ambient-k") == 0) {
            if (num_arg(a, val, 200.0, 400.0, &cs.t_ambient_k) != 0) return 2;
        } else if (strcmp(a, "--t-coolant-k") == 0) {
            if (num_arg(a, val, 200.0, 450.0, &cs.t_coolant_k) != 0) return 2;
        } else if (strcmp(a, "--tau-wall-s") == 0) {
            if (num_arg(a, val, 1e-3, 1e6, &cs.tau_wall_s) != 0) return 2;
        } else if (strcmp(a, "--tau-coolant-s") == 0) {
            if (num_arg(a, val, 1e-3, 1e7, &cs.tau_coolant_s) != 0) return 2;
        } else if (strcmp(a, "--fill-start") == 0) {
            if (num_arg(a, val, 1e-3, 1.0, &cs.fill_0) != 0) return 2;
        } else if (strcmp(a, "--tau-oil-s") == 0) {
            if (num_arg(a, val, 1e-3, 1e6, &cs.tau_oil_s) != 0) return 2;
        } else if (strcmp(a, "--kappa") == 0) {
            if (num_arg(a, val, 0.0, 1.0, &kappa) != 0) return 2;
        } else if (strcmp(a, "--nx") == 0) {
            mesh_set = 1;
            if (int_arg(a, val, 4, 4000, &c.base.nx) != 0) return 2;
        } else if (strcmp(a, "--ny") == 0) {
            mesh_set = 1;
            if (int_arg(a, val, 1, 400, &c.base.ny) != 0) return 2;
        } else if (strcmp(a, "--ny-elastic") == 0) {
            mesh_set = 1;
            if (int_arg(a, val, 1, 4096, &c.base.ny_elastic) != 0) return 2;
        } else if (strcmp(a, "--step-deg") == 0) {
            mesh_set = 1;
            if (num_arg(a, val, 0.01, 10.0, &c.base.step_deg) != 0) return 2;
        } else if (strcmp(a, "--cycles") == 0) {
            if (int_arg(a, val, 2, 50, &c.base.cycles) != 0) return 2;
        } else if (strcmp(a, "--periodic-tol") == 0) {
            if (num_arg(a, val, 0.0, 1.0, &c.base.periodic_tol) != 0) return 2;
        } else if (strcmp(a, "--dz-m") == 0) {
            if (num_arg(a, val, 1e-5, 0.05, &dz) != 0) return 2;
        } else if (strcmp(a, "--ntheta") == 0) {
            if (int_arg(a, val, 1, 3600, &ntheta) != 0) return 2;
        } else {
            fprintf(stderr, "ringsim wear: unknown option '%s' (see 'ringsim wear --help')\n", a);
            return 2;
        }
        i += takes;
    }
    if (engine == NULL || hours < 0.0 || (out == NULL && !fit)) {
        fprintf(stderr, "ringsim wear: missing %s (see 'ringsim wear --help')\n",
                engine == NULL ? "--engine FILE" : (hours < 0.0 ? "--hours H" : "--out DIR"));
        return 2;
    }
    if (trace != NULL && have_load) {
        fprintf(stderr, "ringsim wear: --load applies to the synthetic trace only, not with --trace\n");
        return 2;
    }
    if (have_duration && !cold) {
        fprintf(stderr, "ringsim wear: --duration-s needs --start cold\n");
        return 2;
    }
    if (fit && (cold || out != NULL)) {
        fprintf(stderr, "ringsim wear: --fit-kappa runs the warm reference only (no --start cold, no --out)\n");
        return 2;
    }
    if (fit && !(hours > 0.0)) {
        fprintf(stderr, "ringsim wear: --fit-kappa needs --hours H > 0\n");
        return 2;
    }
    if (cold && hours * 3600.0 < cs.duration_s * (1.0 - 1e-12)) {
        fprintf(stderr, "ringsim wear: --hours %g is shorter than the cold start (%g s)\n", hours, cs.duration_s);
        return 2;
    }
    {
        const long n = lround(720.0 / c.base.step_deg);
        if (fabs((double)n * c.base.step_deg - 720.0) > 1e-9) {
            fprintf(stderr, "ringsim wear: --step-deg %g does not divide 720\n", c.base.step_deg);
            return 2;
        }
    }
    (void)have_start;
    if (cold && !mesh_set) {
        /* the cold, starved films make the damped EHL iteration of the default mesh very
         * slow (stage 2 did not finish in 25 min): the start runs on the coarse rigid mesh,
         * the warm reference with it (docs/VALIDATION.md) */
        c.base.nx = 40;
        c.base.step_deg = 2.0;
        c.base.ny_elastic = 0;
    }
    c.base.progress = 0;
    if (rs_pipeline_run(engine, trace, load, rpm, c.quiet, &c.pl, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s\n", err.msg);
        return 1;
    }
    if (kappa < 0.0) {
        kappa = c.pl.cfg.wear_kappa;
    }
    if (rs_cycle_shapes_init(&c.shapes, &c.pl.cfg, c.base.ny > 1, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s\n", err.msg);
        rs_pipeline_free(&c.pl);
        return 1;
    }
    /* ---- warm reference: the steady operating point, flooded, one periodic cycle */
    if (run_cycle(&c, &c.base, "warm", &res, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s\n", err.msg);
        goto done;
    }
    if (rs_wear_init(&warm1, &c.pl.cfg, &res, dz, ntheta, &err) != RS_OK ||
        rs_wear_add_cycle(&warm1, &c.pl.cfg, &res, kappa, 1.0, &err) != RS_OK) {
        rs_cycle_res_free(&res);
        fprintf(stderr, "ringsim: %s\n", err.msg);
        goto done;
    }
    have_warm1 = 1;
    {
        const double warm_s = hours * 3600.0 - (cold ? cs.duration_s : 0.0);
        rs_status_t st = rs_wear_init(&total, &c.pl.cfg, &res, dz, ntheta, &err);
        if (st == RS_OK) {
            have_total = 1;
            st = rs_wear_add_cycle(&total, &c.pl.cfg, &res, kappa, fmax(warm_s, 0.0) * cycles_per_s(&c.pl.cfg), &err);
        }
        if (st == RS_OK && cold) {
            st = rs_wear_init(&start, &c.pl.cfg, &res, dz, ntheta, &err);
            have_start_w = (st == RS_OK);
        }
        rs_cycle_res_free(&res);
        if (st != RS_OK) {
            fprintf(stderr, "ringsim: %s\n", err.msg);
            goto done;
        }
    }
    if (fit) {
        const double w160 = rs_wear_liner_mean_at_m(&total, -1, FIT_DEPTH_M);
        if (!(w160 > 0.0)) {
            fprintf(stderr, "ringsim: wear: no wear at %g m: kappa cannot be fitted\n", FIT_DEPTH_M);
            goto done;
        }
        printf("{\"verb\":\"wear\",\"fit_kappa\":%.6e,\"kappa_used\":%.6e,\"hours\":%.6g,\"fit_depth_m\":%.6g,"
               "\"fit_wear_m\":%.6g,\"wear_at_fit_depth_with_kappa_used_m\":%.6e,\"nx\":%d,\"ny\":%d,\"step_deg\":%.6g,"
               "\"ny_elastic\":%d,\"dz_m\":%.6g,\"run_time_s\":%.3f}\n",
               kappa * FIT_WEAR_M / w160, kappa, hours, FIT_DEPTH_M, FIT_WEAR_M, w160, c.base.nx, c.base.ny,
               c.base.step_deg, c.base.ny_elastic, dz, now_s() - t_start);
        rc = fflush(stdout) == 0 ? 0 : 1;
        goto done;
    }
    /* ---- cold start: quasi-steady stages */
    if (cold) {
        int s;
        for (s = 0; s < cs.stages; ++s) {
            rs_cycle_opt_t opt = c.base;
            rs_wear_t one;
            char what[64];
            double t0, t1;
            rs_status_t st;
            rs_wear_cold_stage(&cs, s, &opt, &t0, &t1);
            snprintf(what, sizeof what, "cold start stage %d/%d (%.0f..%.0f s)", s + 1, cs.stages, t0, t1);
            if (run_cycle(&c, &opt, what, &res, &err) != RS_OK) {
                fprintf(stderr, "ringsim: %s\n", err.msg);
                goto done;
            }
            st = rs_wear_init(&one, &c.pl.cfg, &res, dz, ntheta, &err);
            if (st == RS_OK) {
                st = rs_wear_add_cycle(&one, &c.pl.cfg, &res, kappa, 1.0, &err);
            }
            if (st == RS_OK) {
                sr[s].t0 = t0;
                sr[s].t1 = t1;
                sr[s].fill = opt.fill_in;
                sr[s].t_top = opt.t_liner_offset_k + opt.t_liner_scale * c.pl.cfg.liner_t_top_k;
                sr[s].t_bottom = opt.t_liner_offset_k + opt.t_liner_scale * c.pl.cfg.liner_t_bottom_k;
                sr[s].max_per_cycle = rs_wear_liner_max_m(&one, NULL, NULL);
                sr[s].vol_per_cycle = sum_vol(&one);
                sr[s].run_s = res.run_time_s;
                {
                    int r;
                    for (r = 0; r < res.rings; ++r) {
                        sr[s].failed_steps += res.failed_steps[r];
                    }
                }
                rs_wear_free(&one);
                st = rs_wear_add_cycle(&start, &c.pl.cfg, &res, kappa, (t1 - t0) * cycles_per_s(&c.pl.cfg), &err);
            } else {
                rs_wear_free(&one);
            }
            rs_cycle_res_free(&res);
            if (st != RS_OK) {
                fprintf(stderr, "ringsim: %s\n", err.msg);
                goto done;
            }
        }
        (void)rs_wear_add(&total, &start);
    }
    /* ---- outputs, only now that every run succeeded */
    if (rs_mkdir1(out) != 0 || write_liner(out, &total, &err) != RS_OK ||
        write_profile(out, &total, cold ? &start : NULL, &warm1, cs.duration_s * cycles_per_s(&c.pl.cfg), &err) != RS_OK ||
        write_rings(out, &total, &c.pl.cfg, &err) != RS_OK ||
        (cold && write_stages(out, sr, cs.stages, &err) != RS_OK)) {
        fprintf(stderr, "ringsim: wear: cannot write to '%s'%s%s\n", out, err.msg[0] ? ": " : "", err.msg);
        goto done;
    }
    {
        char path[4200];
        rs_atomic_t a;
        const double run_s = now_s() - t_start;
        snprintf(path, sizeof path, "%s/wear.json", out);
        if (rs_atomic_open(&a, path, &err) != RS_OK) {
            fprintf(stderr, "ringsim: wear: cannot write to '%s': %s\n", out, err.msg);
            goto done;
        }
        summary_json(a.f, &c, &total, hours, kappa, cold, &cs, &start, &warm1, sr, run_s, out);
        if (rs_atomic_commit(&a, &err) != RS_OK) {
            fprintf(stderr, "ringsim: wear: cannot write to '%s': %s\n", out, err.msg);
            goto done;
        }
        summary_json(stdout, &c, &total, hours, kappa, cold, &cs, &start, &warm1, sr, run_s, out);
    }
    rc = fflush(stdout) == 0 ? 0 : 1;
done:
    if (have_total) {
        rs_wear_free(&total);
    }
    if (have_warm1) {
        rs_wear_free(&warm1);
    }
    if (have_start_w) {
        rs_wear_free(&start);
    }
    rs_cycle_shapes_free(&c.shapes);
    rs_pipeline_free(&c.pl);
    return rc;
}
