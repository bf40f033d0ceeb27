/*
 * ringsim: command-line front end of the ringwear reference solver.
 *
 *   ringsim VERB [options]      one verb per sub-command (table g_verbs)
 *   ringsim --help | VERB --help
 *
 * Conventions: results on stdout (CSV for `trace`, one JSON line for `gas`
 *   and `film`),
 * progress and errors on stderr; an error is one line `ringsim: ...`.
 * Exit status: 0 success, 1 bad input or run failure, 2 usage error.
 * Files given with --out are written atomically (temp file + rename).
 *
 * Adding a verb: write `static int verb_x(int argc, char **argv)` and its
 * help text, and add one row to g_verbs.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>

#include "rs_compare.h"
#include "rs_config.h"
#include "rs_cycle_cli.h"
#include "rs_elastic.h"
#include "rs_film.h"
#include "rs_gas.h"
#include "rs_pipeline.h"
#include "rs_play.h"
#include "rs_service.h"
#include "rs_profile.h"
#include "rs_trace.h"
#include "rs_util.h"
#include "rs_wear_cli.h"
#include "rw_gt.h"
#include "rw_lube.h"

#define EXIT_INPUT 1
#define EXIT_USAGE 2

/* Standard conditions for blowby volume: 0 C, 101325 Pa (DIN 1343). */
#define STD_T_K 273.15
#define STD_P_PA 101325.0

static void die_line(const char *msg)
{
    fprintf(stderr, "ringsim: %s\n", msg);
}

/* ---- option parsing ---------------------------------------------------- */

typedef struct {
    const char *name; /* "--engine" */
    int takes_value;
    const char **value; /* where to store (string) */
    int *flag;          /* for value-less flags */
} opt_t;

/* Parse argv[1..] (argv[0] = verb) against opts.  Returns 0, 1 for --help,
 * or -1 after printing a usage error. */
static int parse_opts(const char *verb, int argc, char **argv, opt_t *opts)
{
    int i;
    for (i = 1; i < argc; ++i) {
        opt_t *o;
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            return 1;
        }
        for (o = opts; o->name != NULL; ++o) {
            if (strcmp(argv[i], o->name) == 0) {
                break;
            }
        }
        if (o->name == NULL) {
            fprintf(stderr, "ringsim %s: unknown option '%s' (see 'ringsim %s --help')\n", verb,
                    argv[i], verb);
            return -1;
        }
        if (o->takes_value) {
            if (i + 1 >= argc) {
                fprintf(stderr, "ringsim %s: option '%s' needs a value\n", verb, o->name);
                return -1;
            }
            *o->value = argv[++i];
        } else {
            *o->flag = 1;
        }
    }
    return 0;
}

static int parse_num(const char *verb, const char *opt, const char *s, double lo, double hi,
                     double *v)
{
    char *end = NULL;
    errno = 0;
    *v = strtod(s, &end);
    if (s[0] == '\0' || *end != '\0' || errno == ERANGE || !isfinite(*v) || !(*v > lo) ||
        !(*v <= hi)) {
        fprintf(stderr, "ringsim %s: option '%s': expected a number in (%g, %g], got '%s'\n",
                verb, opt, lo, hi, s);
        return -1;
    }
    return 0;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- verb: trace ------------------------------------------------------- */

static const char *const g_help_trace =
    "usage: ringsim trace --engine FILE [--load FRAC] [--rpm N] [--step DEG]\n"
    "\n"
    "Write a synthetic cylinder-pressure trace (CSV: crank_deg,p_cyl_pa,speed_rpm;\n"
    "firing TDC at 360 deg) for the engine to stdout.  The heat release is\n"
    "calibrated to [combustion] p_peak_pa at full load and [engine] speed_rpm;\n"
    "--load (0 < FRAC <= 1.2, default 1) scales it, --rpm (default: the engine's)\n"
    "sets the speed; charge-air and exhaust gauge pressures scale with\n"
    "load * (rpm/rated)^2.  --step (default 0.5) is the sample spacing [deg].\n"
    "A summary (peak pressure and angle, IMEP, heat release) goes to stderr.\n";

static int verb_trace(int argc, char **argv)
{
    const char *engine = NULL;
    const char *load_s = NULL;
    const char *rpm_s = NULL;
    const char *step_s = NULL;
    opt_t opts[] = {{"--engine", 1, &engine, NULL},
                    {"--load", 1, &load_s, NULL},
                    {"--rpm", 1, &rpm_s, NULL},
                    {"--step", 1, &step_s, NULL},
                    {NULL, 0, NULL, NULL}};
    rs_config_t cfg;
    rs_err_t err;
    rs_trace_t tr;
    rs_synth_info_t info;
    double load = 1.0;
    double rpm;
    double step = 0.5;
    int r = parse_opts("trace", argc, argv, opts);
    if (r != 0) {
        if (r > 0) {
            fputs(g_help_trace, stdout);
            return 0;
        }
        return EXIT_USAGE;
    }
    if (engine == NULL) {
        fprintf(stderr, "ringsim trace: missing --engine FILE (see 'ringsim trace --help')\n");
        return EXIT_USAGE;
    }
    if ((load_s != NULL && parse_num("trace", "--load", load_s, 0.0, 1.2, &load) != 0) ||
        (rpm_s != NULL && parse_num("trace", "--rpm", rpm_s, 0.0, 20000.0, &rpm) != 0) ||
        (step_s != NULL && parse_num("trace", "--step", step_s, 0.0, 10.0, &step) != 0)) {
        return EXIT_USAGE;
    }
    if (rs_config_load(engine, &cfg, &err) != RS_OK) {
        die_line(err.msg);
        return EXIT_INPUT;
    }
    if (rpm_s == NULL) {
        rpm = cfg.speed_rpm;
    }
    if (rs_trace_synth(&cfg, load, rpm, step, &tr, &info, &err) != RS_OK) {
        die_line(err.msg);
        return EXIT_INPUT;
    }
    if (rs_trace_write(stdout, &tr) != RS_OK || fflush(stdout) != 0) {
        rs_trace_free(&tr);
        die_line("trace: write error on stdout");
        return EXIT_INPUT;
    }
    fprintf(stderr,
            "ringsim trace: load %.3g, %.6g rpm: peak %.4g MPa at %.2f deg, IMEP %.4g MPa, "
            "heat release %.5g kJ/cycle (full load %.5g kJ)\n",
            load, rpm, info.p_max_pa * 1e-6, info.p_max_deg, info.imep_pa * 1e-6, info.q_j * 1e-3,
            info.q_full_j * 1e-3);
    rs_trace_free(&tr);
    return 0;
}

/* ---- verb: gas --------------------------------------------------------- */

static const char *const g_help_gas =
    "usage: ringsim gas --engine FILE [--trace FILE | --load FRAC] [--rpm N] --out DIR [--quiet]\n"
    "\n"
    "Integrate the ring-pack gas network (cylinder, inter-ring chambers, crankcase;\n"
    "isentropic orifice flow through each ring gap) to periodic steady state and\n"
    "write DIR/gas.csv for the last cycle:\n"
    "  crank_deg,p_cyl_pa,p1_pa..pN_pa,mdot1_kgps..mdotN+1_kgps   (mdot_i: gap i, + downward)\n"
    "and one JSON line on stdout: blowby per cycle [kg], blowby [L/min at 0 C,\n"
    "101325 Pa], cycles to converge, peak chamber pressures, run time.\n"
    "Cylinder pressure: --trace FILE (CSV crank_deg,p_cyl_pa[,speed_rpm]), else the\n"
    "synthetic trace of 'ringsim trace' at --load (default 1).  Speed: --rpm, else\n"
    "the trace's speed_rpm, else [engine] speed_rpm.  DIR is created if missing;\n"
    "gas.csv is replaced atomically.  Progress per cycle on stderr unless --quiet.\n";


static int write_gas_csv(const char *dir, const rs_gas_result_t *res, rs_err_t *err)
{
    char path[4096];
    rs_atomic_t a;
    size_t r;
    int i;
    int n = res->n_ch;
    int w = snprintf(path, sizeof path, "%s/gas.csv", dir);
    if (w < 0 || (size_t)w >= sizeof path) {
        rs_fail(err, RS_E_ARG, "%s: path too long", dir);
        return -1;
    }
    if (rs_atomic_open(&a, path, err) != RS_OK) {
        return -1;
    }
    fprintf(a.f, "crank_deg,p_cyl_pa");
    for (i = 0; i < n; ++i) {
        fprintf(a.f, ",p%d_pa", i + 1);
    }
    for (i = 0; i <= n; ++i) {
        fprintf(a.f, ",mdot%d_kgps", i + 1);
    }
    fputc('\n', a.f);
    for (r = 0; r < res->n_rows; ++r) {
        fprintf(a.f, "%.4f,%.9g", res->crank_deg[r], res->p_cyl_pa[r]);
        for (i = 0; i < n; ++i) {
            fprintf(a.f, ",%.9g", res->p_pa[r * (size_t)n + (size_t)i]);
        }
        for (i = 0; i <= n; ++i) {
            fprintf(a.f, ",%.9g", res->mdot_kgps[r * (size_t)(n + 1) + (size_t)i]);
        }
        fputc('\n', a.f);
    }
    if (rs_atomic_commit(&a, err) != RS_OK) {
        return -1;
    }
    return 0;
}

static int ensure_dir(const char *dir, rs_err_t *err)
{
    struct stat sb;
    if (stat(dir, &sb) == 0) {
        if (!S_ISDIR(sb.st_mode)) {
            rs_fail(err, RS_E_IO, "--out %s: not a directory", dir);
            return -1;
        }
        return 0;
    }
    if (mkdir(dir, 0777) != 0) {
        rs_fail(err, RS_E_IO, "--out %s: cannot create directory: %s", dir, strerror(errno));
        return -1;
    }
    return 0;
}

static void json_array(const double *v, int n)
{
    int i;
    putchar('[');
    for (i = 0; i < n; ++i) {
        printf("%s%.6g", i ? "," : "", v[i]);
    }
    putchar(']');
}

static int verb_gas(int argc, char **argv)
{
    const char *engine = NULL;
    const char *trace_path = NULL;
    const char *load_s = NULL;
    const char *rpm_s = NULL;
    const char *out = NULL;
    int quiet = 0;
    opt_t opts[] = {{"--engine", 1, &engine, NULL}, {"--trace", 1, &trace_path, NULL},
                    {"--load", 1, &load_s, NULL},   {"--rpm", 1, &rpm_s, NULL},
                    {"--out", 1, &out, NULL},       {"--quiet", 0, NULL, &quiet},
                    {NULL, 0, NULL, NULL}};
    rs_config_t cfg;
    rs_err_t err;
    rs_pipeline_t pl;
    rs_gas_result_t res;
    double load = 1.0;
    double rpm = 0.0;
    double t0;
    double t1;
    int r = parse_opts("gas", argc, argv, opts);
    if (r != 0) {
        if (r > 0) {
            fputs(g_help_gas, stdout);
            return 0;
        }
        return EXIT_USAGE;
    }
    if (engine == NULL || out == NULL) {
        fprintf(stderr, "ringsim gas: missing %s (see 'ringsim gas --help')\n",
                engine == NULL ? "--engine FILE" : "--out DIR");
        return EXIT_USAGE;
    }
    if (trace_path != NULL && load_s != NULL) {
        fprintf(stderr, "ringsim gas: --load applies to the synthetic trace only, not with --trace\n");
        return EXIT_USAGE;
    }
    if ((load_s != NULL && parse_num("gas", "--load", load_s, 0.0, 1.2, &load) != 0) ||
        (rpm_s != NULL && parse_num("gas", "--rpm", rpm_s, 0.0, 20000.0, &rpm) != 0)) {
        return EXIT_USAGE;
    }
    t0 = now_s();
    /* the output directory first: a bad --out fails before a long run */
    if (ensure_dir(out, &err) != 0) {
        die_line(err.msg);
        return EXIT_INPUT;
    }
    /* configuration, trace and the periodic gas solution: shared with the
     * other verbs (rs_pipeline) */
    if (rs_pipeline_run(engine, trace_path, load, rpm_s != NULL ? rpm : 0.0, quiet, &pl, &err) != RS_OK) {
        fprintf(stderr, "ringsim: %s%s\n", err.msg,
                strstr(err.msg, "no periodic steady state") != NULL ? "; nothing written" : "");
        return EXIT_INPUT;
    }
    cfg = pl.cfg;
    rpm = pl.rpm;
    res = pl.gas;
    if (write_gas_csv(out, &res, &err) != 0) {
        die_line(err.msg);
        rs_pipeline_free(&pl);
        return EXIT_INPUT;
    }
    t1 = now_s();
    {
        int n = res.n_ch;
        double blowby = res.gap_kg_cycle[n];
        double lpm = blowby * cfg.r_jpkgk * STD_T_K / STD_P_PA * 1e3 * rpm / 2.0;
        printf("{\"verb\":\"gas\",\"engine\":\"%s\",\"trace\":\"%s\",\"speed_rpm\":%.6g,", engine,
               trace_path != NULL ? trace_path : "synthetic", rpm);
        if (trace_path == NULL) {
            printf("\"load\":%.6g,", load);
        }
        printf("\"chamber_model\":\"%s\",\"converged\":true,\"cycles\":%d,\"periodic_change\":%.3e,",
               cfg.chamber_model == RS_CHAMBER_ADIABATIC ? "adiabatic" : "isothermal", res.cycles,
               res.change);
        printf("\"blowby_kg_per_cycle\":%.6g,\"blowby_lpm_std\":%.6g,"
               "\"std_conditions\":\"0 C, 101325 Pa\",",
               blowby, lpm);
        printf("\"peak_p_pa\":");
        json_array(res.peak_p_pa, n);
        printf(",\"peak_p_deg\":");
        json_array(res.peak_p_deg, n);
        printf(",\"peak_mdot_kgps\":");
        json_array(res.peak_mdot_kgps, n + 1);
        printf(",\"gap_net_kg_per_cycle\":");
        json_array(res.gap_kg_cycle, n + 1);
        printf(",\"gap_down_kg_per_cycle\":");
        json_array(res.gap_down_kg_cycle, n + 1);
        printf(",\"mass_residual_rel\":%.3e,\"steps\":%ld,\"rejected_steps\":%ld,"
               "\"run_time_s\":%.3f,\"out\":\"%s/gas.csv\"}\n",
               res.mass_residual_rel, res.steps, res.rejects, t1 - t0, out);
    }
    rs_pipeline_free(&pl);
    return fflush(stdout) == 0 ? 0 : EXIT_INPUT;
}

/* ---- verb: film -------------------------------------------------------- */

static const char *const g_help_film =
    "usage: ringsim film --h0-m H0 (--width-m B [--crown-m C] | --profile-file F | --engine FILE\n"
    "                    --ring N) [options]\n"
    "\n"
    "Solve the average Reynolds film of one ring face at one instant with a prescribed\n"
    "minimum film h0 (rs_film.h, rs_profile.h) and print one JSON object on stdout.\n"
    "\n"
    "Face (x across the face, -B/2..B/2, + down the bore; h_geo shifted to min 0):\n"
    "  --width-m B          face width [m] (default: the ring's axial_height_m)\n"
    "  --crown-m C          barrel h = C (2 (x - xc)/B)^2 [m] (default 0: flat)\n"
    "  --crown-offset-m XC  crown position xc [m] (default 0)\n"
    "  --edge-drop-m D --edge-length-m L   parabolic relief D (s/L)^2 at both edges [m]\n"
    "  --edge-radius-m R [--edge-length-m L]  circular edge radius at both edges [m]\n"
    "                       (a perfectly flat face carries load only by squeeze)\n"
    "  --profile-file F     measured CSV 'x_m,dh_m' (PCHIP; must cover the face, no\n"
    "                       extrapolation); without --width-m the face is its range\n"
    "  --profile-x0-m X0    position of the face centre in the file's x [m] (default 0)\n"
    "  --engine FILE --ring N   take face (barrel, flat + edge relief or measured),\n"
    "                       materials, roughness and oil from ring N of the engine\n"
    "                       file; explicit options override\n"
    "Operating point (absolute pressures):\n"
    "  --speed-mps U        liner velocity relative to the ring, +x [m/s] (default 0)\n"
    "  --h0-m H0            minimum nominal film of the rigid face [m] (required)\n"
    "  --dh0dt-mps V        squeeze velocity dh0/dt [m/s] (default 0; < 0 approaching)\n"
    "  --p-in-pa P          gas pressure at the upstream edge (x = -B/2 for U >= 0,\n"
    "                       +B/2 for U < 0) [Pa] (default 0)\n"
    "  --p-out-pa P         gas pressure at the downstream edge [Pa] (default 0)\n"
    "  --p-cav-pa P         cavitation pressure [Pa] (default 0, <= p-in, p-out)\n"
    "  --cavitation M       reynolds (default) or jfo (mass-conserving)\n"
    "  --fill-in F          jfo: oil fill fraction entering upstream, (0, 1] (default 1)\n"
    "Physics:\n"
    "  --isoviscous         constant viscosity (else Roelands / Dowson-Higginson)\n"
    "  --viscosity-pas MU   viscosity at ambient pressure and the film temperature\n"
    "                       [Pa s] (default: the oil's Roelands value at --temp-k)\n"
    "  --temp-k T           film temperature [K] (default: the oil's t0_k)\n"
    "  --smooth             flow and shear factors off (smooth surfaces)\n"
    "  --sigma-ring-m S, --sigma-liner-m S   rms roughness [m] (study: 0.4e-6, 1.8e-6)\n"
    "  --gamma G            Patir-Cheng Peklenik number (default [contact] pc_gamma or 1)\n"
    "  --rigid              no elastic deformation (default: elastic, rs_elastic DC-FFT)\n"
    "  --e-star-pa E        composite modulus E* [Pa]; else from\n"
    "  --e-ring-pa E --nu-ring NU --e-liner-pa E --nu-liner NU   (study ring 1 and liner)\n"
    "  --relax R            EHL pressure under-relaxation (0, 1] (default 0.5)\n"
    "  --max-iter N         outer iteration cap (default 200)\n"
    "Mesh:\n"
    "  --nx N               cells across the face (default 200)\n"
    "  --ny N               cells around the ring (default 1: infinitely long; uniform)\n"
    "  --length-m L         circumferential length [m] (ny = 1: results per L, default\n"
    "                       1; elastic: the strip length); ny > 1: --length-m, or the\n"
    "                       bore: L = pi D - g with\n"
    "  --bore-m D --gap-m G --gap-angle-deg A   bore diameter, ring gap, gap angle\n"
    "  --bore-orders K:AMP:PHASE[,...]   bore radius a cos(K (theta - phase)) [-, m, deg]\n"
    "  --tip-lift-m T --tip-length-m LT  film change at the ring tips [m]\n"
    "Output:\n"
    "  --fields             add the fields x_m, y_m, p_pa, h_m, v_m, theta (x fastest)\n"
    "JSON keys: load_n_per_m, force_n, p_max_pa, x_p_max_m, friction_n_per_m (shear\n"
    "force on the liner against its motion), h_min_m, x_rupture_m (null if none),\n"
    "x_reform_m, flow_in_m2ps, n_cav, v_max_m, v_at_p_max_m, iterations, converged,\n"
    "run_time_s and 'inputs' (every resolved input).  Exit status 1 when the solve did\n"
    "not converge (the JSON is still printed).\n";

/* Study defaults when no --engine is given: host_sim/engines/study_5ring.ini
 * [oil], [liner], [contact] and [ring.1] (tests/sh/test_ringsim_film.sh checks
 * that both give the same result). */
#define FILM_OIL_RHO0 925.0
#define FILM_OIL_MU0 0.13829
#define FILM_OIL_T0 313.15
#define FILM_OIL_MU_R 6.315e-5
#define FILM_OIL_P_R 1.96e8
#define FILM_OIL_T_R 138.0
#define FILM_OIL_Z 0.6
#define FILM_OIL_S0 1.26
#define FILM_OIL_CA 0.6e-9
#define FILM_OIL_CB 1.7e-9
#define FILM_OIL_DT (-0.0007)
#define FILM_E_RING 206e9
#define FILM_NU_RING 0.3
#define FILM_E_LINER 175e9
#define FILM_NU_LINER 0.27
#define FILM_SIGMA_RING 0.4e-6
#define FILM_SIGMA_LINER 1.8e-6
#define FILM_GAMMA 1.0

/* number option: lo/hi inclusive unless *_open */
static int film_num(const char *opt, const char *s, double lo, double hi, int lo_open, int hi_open,
                    double *v)
{
    char *end = NULL;
    errno = 0;
    *v = strtod(s, &end);
    if (s[0] == '\0' || *end != '\0' || errno == ERANGE || !isfinite(*v) ||
        (lo_open ? !(*v > lo) : !(*v >= lo)) || (hi_open ? !(*v < hi) : !(*v <= hi))) {
        fprintf(stderr, "ringsim film: option '%s': expected a number in %c%g, %g%c, got '%s'\n",
                opt, lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']', s);
        return -1;
    }
    return 0;
}

static int film_int(const char *opt, const char *s, long lo, long hi, int *v)
{
    char *end = NULL;
    long n;
    errno = 0;
    n = strtol(s, &end, 10);
    if (s[0] == '\0' || *end != '\0' || errno == ERANGE || n < lo || n > hi) {
        fprintf(stderr, "ringsim film: option '%s': expected an integer in [%ld, %ld], got '%s'\n",
                opt, lo, hi, s);
        return -1;
    }
    *v = (int)n;
    return 0;
}

/* "K:AMP:PHASE[,K:AMP:PHASE...]" */
static int film_orders(const char *s, rs_bore_order_t *o, int *n)
{
    const char *p = s;
    *n = 0;
    while (*p != '\0') {
        char *end = NULL;
        long k;
        double a;
        double ph;
        errno = 0;
        k = strtol(p, &end, 10);
        if (end == p || *end != ':' || k < 1 || k > RS_BORE_MAX_ORDER) {
            goto bad;
        }
        p = end + 1;
        a = strtod(p, &end);
        if (end == p || *end != ':' || !(a >= 0.0) || !(a <= RS_PROFILE_MAX_DH_M)) {
            goto bad;
        }
        p = end + 1;
        ph = strtod(p, &end);
        if (end == p || (*end != ',' && *end != '\0') || !isfinite(ph) || errno == ERANGE) {
            goto bad;
        }
        if (*n >= RS_BORE_MAX_ORDERS) {
            fprintf(stderr, "ringsim film: option '--bore-orders': at most %d orders, got '%s'\n",
                    RS_BORE_MAX_ORDERS, s);
            return -1;
        }
        o[*n].order = (int)k;
        o[*n].amp_m = a;
        o[*n].phase_deg = ph;
        ++*n;
        p = *end == ',' ? end + 1 : end;
    }
    if (*n > 0) {
        return 0;
    }
bad:
    fprintf(stderr,
            "ringsim film: option '--bore-orders': expected K:AMP_M:PHASE_DEG[,...] with K in "
            "1..%d and 0 <= AMP_M <= %g, got '%s'\n",
            RS_BORE_MAX_ORDER, RS_PROFILE_MAX_DH_M, s);
    return -1;
}

/* elastic callback: rs_film is x-fastest [j nx + i], rs_elastic y-contiguous [i ny + j] */
typedef struct {
    rs_elastic_plan_t plan;
    rs_elastic_work_t work;
    double *pt;
    double *vt;
    int nx, ny;
    rs_status_t status;
} film_elastic_t;

static void film_elastic_cb(const double *p_pa, double *v_m, void *ctx)
{
    film_elastic_t *e = (film_elastic_t *)ctx;
    const int nx = e->nx;
    const int ny = e->ny;
    int i;
    int j;
    rs_status_t st;
    for (j = 0; j < ny; ++j) {
        for (i = 0; i < nx; ++i) {
            e->pt[(size_t)i * (size_t)ny + (size_t)j] = p_pa[(size_t)j * (size_t)nx + (size_t)i];
        }
    }
    st = rs_elastic_deform(&e->plan, &e->work, e->pt, e->vt);
    if (st != RS_OK) {
        if (e->status == RS_OK) {
            e->status = st;
        }
        memset(v_m, 0, sizeof(double) * (size_t)nx * (size_t)ny);
        return;
    }
    for (j = 0; j < ny; ++j) {
        for (i = 0; i < nx; ++i) {
            v_m[(size_t)j * (size_t)nx + (size_t)i] = e->vt[(size_t)i * (size_t)ny + (size_t)j];
        }
    }
}

static void film_elastic_free(film_elastic_t *e)
{
    rs_elastic_work_free(&e->work);
    rs_elastic_plan_free(&e->plan);
    free(e->pt);
    free(e->vt);
    e->pt = NULL;
    e->vt = NULL;
}

/* shortest of %.15g / %.17g that reads back as exactly v; null if not finite */
static void put_num(double v)
{
    char b[40];
    if (!isfinite(v)) {
        fputs("null", stdout);
        return;
    }
    snprintf(b, sizeof b, "%.15g", v);
    if (strtod(b, NULL) != v) {
        snprintf(b, sizeof b, "%.17g", v);
    }
    fputs(b, stdout);
}

static void json_num(const char *key, double v, int comma)
{
    printf("\"%s\":", key);
    put_num(v);
    if (comma) {
        putchar(',');
    }
}

static void json_str(const char *key, const char *s, int comma)
{
    const char *c;
    printf("\"%s\":", key);
    if (s == NULL) {
        fputs("null", stdout);
    } else {
        putchar('"');
        for (c = s; *c != '\0'; ++c) {
            if (*c == '"' || *c == '\\') {
                printf("\\%c", *c);
            } else if ((unsigned char)*c < 0x20) {
                printf("\\u%04x", (unsigned)(unsigned char)*c);
            } else {
                putchar(*c);
            }
        }
        putchar('"');
    }
    if (comma) {
        putchar(',');
    }
}

static void json_field(const char *key, const double *v, size_t n, int comma)
{
    size_t i;
    printf("\"%s\":[", key);
    for (i = 0; i < n; ++i) {
        if (i > 0) {
            putchar(',');
        }
        put_num(v[i]);
    }
    printf("]%s", comma ? "," : "");
}

static void json_edge(const char *key, const rs_edge_t *e)
{
    static const char *const kinds[] = {"none", "parabolic", "circular"};
    printf("\"%s\":{\"kind\":\"%s\",", key, kinds[e->kind]);
    json_num("drop_m", e->drop_m, 1);
    json_num("length_m", e->length_m, 1);
    json_num("radius_m", e->radius_m, 0);
    printf("},");
}

/* All values of one film run, resolved from options, engine and defaults. */
typedef struct {
    const char *engine, *profile_file;
    int ring; /* 1-based, 0: none */
    rs_profile_t prof;
    rs_bore_t bore;
    int have_bore;
    rs_film_op_t op;
    rw_roelands_f64_t roel;
    rw_dh_f64_t dh;
    double p_in, p_out, u, mu_report, e_star, e_ring, nu_ring, e_liner, nu_liner;
    double sigma_ring, sigma_liner, length_m;
    int rigid, nx, ny, fields;
} film_run_t;

static int verb_film(int argc, char **argv)
{
    const char *s_engine = NULL, *s_ring = NULL, *s_width = NULL, *s_crown = NULL,
               *s_coff = NULL, *s_edrop = NULL, *s_elen = NULL, *s_erad = NULL, *s_pfile = NULL,
               *s_px0 = NULL, *s_u = NULL, *s_h0 = NULL, *s_v = NULL, *s_mu = NULL, *s_t = NULL,
               *s_pin = NULL, *s_pout = NULL, *s_pcav = NULL, *s_cav = NULL, *s_fill = NULL,
               *s_estar = NULL, *s_ering = NULL, *s_nuring = NULL, *s_eliner = NULL,
               *s_nuliner = NULL, *s_sring = NULL, *s_sliner = NULL, *s_gamma = NULL,
               *s_relax = NULL, *s_maxit = NULL, *s_nx = NULL, *s_ny = NULL, *s_len = NULL,
               *s_bore = NULL, *s_gap = NULL, *s_gapang = NULL, *s_orders = NULL,
               *s_tip = NULL, *s_tiplen = NULL;
    int f_rigid = 0, f_smooth = 0, f_iso = 0, f_fields = 0;
    opt_t opts[] = {{"--engine", 1, &s_engine, NULL},
                    {"--ring", 1, &s_ring, NULL},
                    {"--width-m", 1, &s_width, NULL},
                    {"--crown-m", 1, &s_crown, NULL},
                    {"--crown-offset-m", 1, &s_coff, NULL},
                    {"--edge-drop-m", 1, &s_edrop, NULL},
                    {"--edge-length-m", 1, &s_elen, NULL},
                    {"--edge-radius-m", 1, &s_erad, NULL},
                    {"--profile-file", 1, &s_pfile, NULL},
                    {"--profile-x0-m", 1, &s_px0, NULL},
                    {"--speed-mps", 1, &s_u, NULL},
                    {"--h0-m", 1, &s_h0, NULL},
                    {"--dh0dt-mps", 1, &s_v, NULL},
                    {"--viscosity-pas", 1, &s_mu, NULL},
                    {"--temp-k", 1, &s_t, NULL},
                    {"--p-in-pa", 1, &s_pin, NULL},
                    {"--p-out-pa", 1, &s_pout, NULL},
                    {"--p-cav-pa", 1, &s_pcav, NULL},
                    {"--cavitation", 1, &s_cav, NULL},
                    {"--fill-in", 1, &s_fill, NULL},
                    {"--rigid", 0, NULL, &f_rigid},
                    {"--e-star-pa", 1, &s_estar, NULL},
                    {"--e-ring-pa", 1, &s_ering, NULL},
                    {"--nu-ring", 1, &s_nuring, NULL},
                    {"--e-liner-pa", 1, &s_eliner, NULL},
                    {"--nu-liner", 1, &s_nuliner, NULL},
                    {"--smooth", 0, NULL, &f_smooth},
                    {"--sigma-ring-m", 1, &s_sring, NULL},
                    {"--sigma-liner-m", 1, &s_sliner, NULL},
                    {"--gamma", 1, &s_gamma, NULL},
                    {"--isoviscous", 0, NULL, &f_iso},
                    {"--relax", 1, &s_relax, NULL},
                    {"--max-iter", 1, &s_maxit, NULL},
                    {"--nx", 1, &s_nx, NULL},
                    {"--ny", 1, &s_ny, NULL},
                    {"--length-m", 1, &s_len, NULL},
                    {"--bore-m", 1, &s_bore, NULL},
                    {"--gap-m", 1, &s_gap, NULL},
                    {"--gap-angle-deg", 1, &s_gapang, NULL},
                    {"--bore-orders", 1, &s_orders, NULL},
                    {"--tip-lift-m", 1, &s_tip, NULL},
                    {"--tip-length-m", 1, &s_tiplen, NULL},
                    {"--fields", 0, NULL, &f_fields},
                    {NULL, 0, NULL, NULL}};
    static rs_config_t cfg; /* large; one instance per process */
    const rs_config_t *eng = NULL;
    const rs_ring_t *rg = NULL;
    film_run_t R;
    film_elastic_t el;
    rs_film_t *film = NULL;
    rs_film_res_t res;
    rs_err_t err;
    rs_geo_t geo;
    double t0;
    double d;
    int rc = EXIT_INPUT;
    int r = parse_opts("film", argc, argv, opts);
    memset(&R, 0, sizeof R);
    memset(&el, 0, sizeof el);
    if (r != 0) {
        if (r > 0) {
            fputs(g_help_film, stdout);
            return 0;
        }
        return EXIT_USAGE;
    }
    t0 = now_s();
    /* ---- usage: presence and combinations */
    if (s_h0 == NULL) {
        fprintf(stderr, "ringsim film: missing --h0-m H0 (see 'ringsim film --help')\n");
        return EXIT_USAGE;
    }
    if (s_ring != NULL && s_engine == NULL) {
        fprintf(stderr, "ringsim film: --ring needs --engine FILE\n");
        return EXIT_USAGE;
    }
    if (s_pfile != NULL && (s_crown != NULL || s_coff != NULL || s_edrop != NULL ||
                            s_elen != NULL || s_erad != NULL)) {
        fprintf(stderr, "ringsim film: --profile-file excludes --crown-m, --crown-offset-m and "
                        "the --edge-* options\n");
        return EXIT_USAGE;
    }
    if (s_pfile == NULL && s_px0 != NULL) {
        fprintf(stderr, "ringsim film: --profile-x0-m needs --profile-file\n");
        return EXIT_USAGE;
    }
    if (s_pfile == NULL && s_width == NULL && s_ring == NULL) {
        fprintf(stderr, "ringsim film: missing the face: --width-m B, --profile-file F or "
                        "--engine FILE --ring N (see 'ringsim film --help')\n");
        return EXIT_USAGE;
    }
    if (s_edrop != NULL && s_erad != NULL) {
        fprintf(stderr, "ringsim film: --edge-drop-m and --edge-radius-m exclude each other\n");
        return EXIT_USAGE;
    }
    if ((s_edrop != NULL) != (s_elen != NULL) && s_erad == NULL) {
        fprintf(stderr, "ringsim film: --edge-drop-m and --edge-length-m go together\n");
        return EXIT_USAGE;
    }
    if (s_estar != NULL && (s_ering != NULL || s_nuring != NULL || s_eliner != NULL ||
                            s_nuliner != NULL)) {
        fprintf(stderr, "ringsim film: --e-star-pa excludes --e-ring-pa, --nu-ring, "
                        "--e-liner-pa, --nu-liner\n");
        return EXIT_USAGE;
    }
    if (s_fill != NULL && (s_cav == NULL || strcmp(s_cav, "jfo") != 0)) {
        fprintf(stderr, "ringsim film: --fill-in needs --cavitation jfo\n");
        return EXIT_USAGE;
    }
    /* ---- numbers */
    R.nx = 200;
    R.ny = 1;
    R.op.cav = RS_CAV_REYNOLDS;
    R.op.fill_in = 1.0;
    if ((s_nx != NULL && film_int("--nx", s_nx, 2, 100000, &R.nx) != 0) ||
        (s_ny != NULL && film_int("--ny", s_ny, 1, 100000, &R.ny) != 0) ||
        (s_ring != NULL && film_int("--ring", s_ring, 1, RS_MAX_RINGS, &R.ring) != 0) ||
        (s_maxit != NULL && film_int("--max-iter", s_maxit, 1, 1000000, &R.op.max_iter) != 0) ||
        film_num("--h0-m", s_h0, -1e-4, 1e-3, 0, 0, &R.op.h0_m) != 0 ||
        (s_u != NULL && film_num("--speed-mps", s_u, -100.0, 100.0, 0, 0, &R.u) != 0) ||
        (s_v != NULL && film_num("--dh0dt-mps", s_v, -10.0, 10.0, 0, 0, &R.op.dh0dt_mps) != 0) ||
        (s_pin != NULL && film_num("--p-in-pa", s_pin, 0.0, 1e9, 0, 0, &R.p_in) != 0) ||
        (s_pout != NULL && film_num("--p-out-pa", s_pout, 0.0, 1e9, 0, 0, &R.p_out) != 0) ||
        (s_pcav != NULL && film_num("--p-cav-pa", s_pcav, 0.0, 1e9, 0, 0, &R.op.p_cav_pa) != 0) ||
        (s_fill != NULL && film_num("--fill-in", s_fill, 0.0, 1.0, 1, 0, &R.op.fill_in) != 0) ||
        (s_relax != NULL && film_num("--relax", s_relax, 0.0, 1.0, 1, 0, &R.op.relax) != 0) ||
        (s_len != NULL && film_num("--length-m", s_len, 0.0, 100.0, 1, 0, &R.length_m) != 0)) {
        return EXIT_USAGE;
    }
    if ((double)R.nx * (double)R.ny > 4e6) {
        fprintf(stderr, "ringsim film: --nx * --ny = %.0f cells: expected at most 4e6\n",
                (double)R.nx * (double)R.ny);
        return EXIT_USAGE;
    }
    if (s_cav != NULL) {
        if (strcmp(s_cav, "reynolds") == 0) {
            R.op.cav = RS_CAV_REYNOLDS;
        } else if (strcmp(s_cav, "jfo") == 0) {
            R.op.cav = RS_CAV_JFO;
        } else {
            fprintf(stderr, "ringsim film: option '--cavitation': expected 'reynolds' or 'jfo', "
                            "got '%s'\n",
                    s_cav);
            return EXIT_USAGE;
        }
    }
    if (!(R.op.p_cav_pa <= R.p_in) || !(R.op.p_cav_pa <= R.p_out)) {
        fprintf(stderr, "ringsim film: --p-cav-pa %g: expected <= --p-in-pa %g and --p-out-pa %g\n",
                R.op.p_cav_pa, R.p_in, R.p_out);
        return EXIT_USAGE;
    }
    if (R.ny == 1 && (s_bore != NULL || s_gap != NULL || s_gapang != NULL || s_orders != NULL ||
                      s_tip != NULL || s_tiplen != NULL)) {
        fprintf(stderr, "ringsim film: the bore options (--bore-m, --gap-m, --gap-angle-deg, "
                        "--bore-orders, --tip-*) need --ny > 1\n");
        return EXIT_USAGE;
    }
    if (R.ny > 1 && s_len != NULL && (s_bore != NULL || s_gap != NULL || s_gapang != NULL ||
                                      s_orders != NULL || s_tip != NULL || s_tiplen != NULL)) {
        fprintf(stderr, "ringsim film: --length-m excludes the bore options (the bore gives "
                        "L = pi D - g)\n");
        return EXIT_USAGE;
    }
    /* ---- engine file */
    if (s_engine != NULL) {
        if (rs_config_load(s_engine, &cfg, &err) != RS_OK) {
            die_line(err.msg);
            return EXIT_INPUT;
        }
        eng = &cfg;
        if (R.ring > 0) {
            if (R.ring > cfg.rings) {
                fprintf(stderr, "ringsim film: option '--ring': expected 1..%d ([engine] rings), "
                                "got %d\n",
                        cfg.rings, R.ring);
                return EXIT_USAGE;
            }
            rg = &cfg.ring[R.ring - 1];
        }
    }
    R.engine = s_engine;
    R.profile_file = s_pfile;
    /* ---- oil */
    if (eng != NULL) {
        rs_config_oil(eng, &R.roel, &R.dh);
    } else {
        R.roel.mu0_pas = FILM_OIL_MU0;
        R.roel.t0_k = FILM_OIL_T0;
        R.roel.mu_r_pas = FILM_OIL_MU_R;
        R.roel.p_r_pa = FILM_OIL_P_R;
        R.roel.t_r_k = FILM_OIL_T_R;
        R.roel.z = FILM_OIL_Z;
        R.roel.s0 = FILM_OIL_S0;
        R.dh.rho0_kgpm3 = FILM_OIL_RHO0;
        R.dh.t0_k = FILM_OIL_T0;
        R.dh.c_a_ppa = FILM_OIL_CA;
        R.dh.c_b_ppa = FILM_OIL_CB;
        R.dh.d_t_pk = FILM_OIL_DT;
    }
    R.op.t_k = R.roel.t0_k;
    if (s_t != NULL && film_num("--temp-k", s_t, RW_LUBE_T_MIN_K, 600.0, 0, 0, &R.op.t_k) != 0) {
        return EXIT_USAGE;
    }
    if (s_mu != NULL) {
        if (film_num("--viscosity-pas", s_mu, 0.0, 100.0, 1, 0, &R.mu_report) != 0) {
            return EXIT_USAGE;
        }
        /* the given viscosity at ambient pressure and this temperature */
        R.roel.mu0_pas = R.mu_report;
        R.roel.t0_k = R.op.t_k;
    } else {
        R.mu_report = rw_roelands_mu_pas_f64(&R.roel, 0.0, R.op.t_k);
    }
    R.op.isoviscous = f_iso;
    R.op.mu_pas = R.mu_report;
    R.op.rho_kgpm3 = rw_dh_rho_kgpm3_f64(&R.dh, 0.0, R.op.t_k);
    R.op.roelands = &R.roel;
    R.op.dh = &R.dh;
    /* ---- roughness */
    R.sigma_ring = rg != NULL ? rg->sigma_m : FILM_SIGMA_RING;
    R.sigma_liner = eng != NULL ? eng->liner_sigma_m : FILM_SIGMA_LINER;
    R.op.gamma = eng != NULL ? eng->pc_gamma : FILM_GAMMA;
    if ((s_sring != NULL && film_num("--sigma-ring-m", s_sring, 0.0, 1e-4, 1, 0, &R.sigma_ring) != 0) ||
        (s_sliner != NULL && film_num("--sigma-liner-m", s_sliner, 0.0, 1e-4, 1, 0, &R.sigma_liner) != 0) ||
        (s_gamma != NULL && film_num("--gamma", s_gamma, 1.0 / 9.0, 9.0, 0, 0, &R.op.gamma) != 0)) {
        return EXIT_USAGE;
    }
    R.op.smooth = f_smooth;
    R.op.sigma_m = sqrt(R.sigma_ring * R.sigma_ring + R.sigma_liner * R.sigma_liner);
    R.op.vr_diff = (R.sigma_ring * R.sigma_ring - R.sigma_liner * R.sigma_liner) /
                   (R.op.sigma_m * R.op.sigma_m);
    if (R.op.smooth && !(R.op.h0_m > 0.0)) {
        fprintf(stderr, "ringsim film: --smooth needs --h0-m > 0 (got %g)\n", R.op.h0_m);
        return EXIT_USAGE;
    }
    /* ---- elastic modulus */
    R.rigid = f_rigid;
    R.e_ring = rg != NULL ? rg->e_pa : FILM_E_RING;
    R.nu_ring = rg != NULL ? rg->nu : FILM_NU_RING;
    R.e_liner = eng != NULL ? eng->liner_e_pa : FILM_E_LINER;
    R.nu_liner = eng != NULL ? eng->liner_nu : FILM_NU_LINER;
    if ((s_ering != NULL && film_num("--e-ring-pa", s_ering, 1e9, 1e12, 0, 0, &R.e_ring) != 0) ||
        (s_nuring != NULL && film_num("--nu-ring", s_nuring, 0.0, 0.5, 0, 1, &R.nu_ring) != 0) ||
        (s_eliner != NULL && film_num("--e-liner-pa", s_eliner, 1e9, 1e12, 0, 0, &R.e_liner) != 0) ||
        (s_nuliner != NULL && film_num("--nu-liner", s_nuliner, 0.0, 0.5, 0, 1, &R.nu_liner) != 0)) {
        return EXIT_USAGE;
    }
    R.e_star = rw_e_star_pa_f64(R.e_ring, R.nu_ring, R.e_liner, R.nu_liner);
    if (s_estar != NULL && film_num("--e-star-pa", s_estar, 1e8, 1e12, 0, 0, &R.e_star) != 0) {
        return EXIT_USAGE;
    }
    /* ---- face profile */
    if (s_pfile == NULL && rg != NULL && rg->face == RS_FACE_MEASURED && s_crown == NULL &&
        s_coff == NULL && s_edrop == NULL && s_erad == NULL) {
        s_pfile = rg->profile_file; /* the ring's measured face */
        R.profile_file = s_pfile;
    }
    if (s_pfile != NULL) {
        double w = rg != NULL ? rg->axial_height_m : 0.0;
        double x0 = 0.0;
        rs_status_t st;
        if ((s_width != NULL && film_num("--width-m", s_width, 0.0, 1.0, 1, 0, &w) != 0) ||
            (s_px0 != NULL && film_num("--profile-x0-m", s_px0, -1.0, 1.0, 0, 0, &x0) != 0)) {
            return EXIT_USAGE;
        }
        st = rs_profile_table_load(&R.prof, s_pfile, w, x0, &err);
        if (st != RS_OK) {
            die_line(err.msg);
            return EXIT_INPUT;
        }
    } else {
        double w = rg != NULL ? rg->axial_height_m : 0.0;
        double c = (rg != NULL && rg->face == RS_FACE_BARREL) ? rg->crown_height_m : 0.0;
        double xc = (rg != NULL && rg->face == RS_FACE_BARREL) ? rg->crown_offset_m : 0.0;
        rs_edge_t e = {RS_EDGE_NONE, 0.0, 0.0, 0.0};
        if (rg != NULL && rg->edge_drop_m > 0.0 && rg->edge_length_m > 0.0) {
            e.kind = RS_EDGE_PARABOLIC;
            e.drop_m = rg->edge_drop_m;
            e.length_m = rg->edge_length_m;
        }
        if ((s_width != NULL && film_num("--width-m", s_width, 0.0, 1.0, 1, 0, &w) != 0) ||
            (s_crown != NULL && film_num("--crown-m", s_crown, 0.0, 1.0, 0, 0, &c) != 0) ||
            (s_coff != NULL && film_num("--crown-offset-m", s_coff, -1.0, 1.0, 0, 0, &xc) != 0)) {
            return EXIT_USAGE;
        }
        if (s_edrop != NULL) {
            e.kind = RS_EDGE_PARABOLIC;
            e.radius_m = 0.0;
            if (film_num("--edge-drop-m", s_edrop, 0.0, 1e-3, 0, 0, &e.drop_m) != 0 ||
                film_num("--edge-length-m", s_elen, 0.0, 1.0, 1, 0, &e.length_m) != 0) {
                return EXIT_USAGE;
            }
        } else if (s_erad != NULL) {
            e.kind = RS_EDGE_CIRCULAR;
            e.drop_m = 0.0;
            e.length_m = 0.0;
            if (film_num("--edge-radius-m", s_erad, 0.0, 1.0, 1, 0, &e.radius_m) != 0 ||
                (s_elen != NULL && film_num("--edge-length-m", s_elen, 0.0, 1.0, 1, 0, &e.length_m) != 0)) {
                return EXIT_USAGE;
            }
        }
        if (rs_profile_analytic(&R.prof, w, c, xc, &e, &e, &err) != RS_OK) {
            fprintf(stderr, "ringsim film: face: %s\n", err.msg);
            return EXIT_USAGE;
        }
    }
    /* ---- circumferential extent and bore */
    if (R.ny == 1) {
        if (s_len == NULL) {
            R.length_m = 1.0;
        }
    } else if (s_len == NULL) {
        double D = eng != NULL ? eng->bore_m : 0.0;
        double g = rg != NULL ? rg->gap_width_m : 0.0;
        double ang = rg != NULL ? rg->gap_angle_deg : 0.0;
        double tip = rg != NULL ? rg->tip_lift_m : 0.0;
        double tipl = rg != NULL ? rg->tip_length_m : 0.0;
        rs_bore_order_t o[RS_BORE_MAX_ORDERS];
        int no = 0;
        int k;
        if (eng != NULL) {
            for (k = 0; k < RS_CFG_BORE_ORDERS; ++k) {
                if (eng->bore_amp_m[k] > 0.0) {
                    o[no].order = k + RS_CFG_BORE_ORDER0;
                    o[no].amp_m = eng->bore_amp_m[k];
                    o[no].phase_deg = eng->bore_phase_deg[k];
                    ++no;
                }
            }
        }
        if ((s_bore != NULL && film_num("--bore-m", s_bore, 0.0, 10.0, 1, 0, &D) != 0) ||
            (s_gap != NULL && film_num("--gap-m", s_gap, 0.0, 1.0, 0, 0, &g) != 0) ||
            (s_gapang != NULL && film_num("--gap-angle-deg", s_gapang, -360.0, 360.0, 0, 0, &ang) != 0) ||
            (s_tip != NULL && film_num("--tip-lift-m", s_tip, -1e-3, 1e-3, 0, 0, &tip) != 0) ||
            (s_tiplen != NULL && film_num("--tip-length-m", s_tiplen, 0.0, 10.0, 0, 0, &tipl) != 0) ||
            (s_orders != NULL && film_orders(s_orders, o, &no) != 0)) {
            rs_profile_free(&R.prof);
            return EXIT_USAGE;
        }
        if (!(D > 0.0)) {
            fprintf(stderr, "ringsim film: --ny > 1 needs --length-m L or a bore (--bore-m D or "
                            "--engine FILE)\n");
            rs_profile_free(&R.prof);
            return EXIT_USAGE;
        }
        if (rs_bore_init(&R.bore, D, g, ang, no, o, tip, tipl, &err) != RS_OK) {
            fprintf(stderr, "ringsim film: bore: %s\n", err.msg);
            rs_profile_free(&R.prof);
            return EXIT_USAGE;
        }
        R.have_bore = 1;
        R.length_m = R.bore.length_m;
    }
    /* ---- edges and motion: p-in is upstream for the sign of U */
    R.op.u_mps = R.u;
    R.op.p_left_pa = R.u >= 0.0 ? R.p_in : R.p_out;
    R.op.p_right_pa = R.u >= 0.0 ? R.p_out : R.p_in;
    R.fields = f_fields;
    /* ---- solve */
    film = rs_film_create(R.nx, R.ny, R.prof.width_m, R.length_m, 1.0);
    if (film == NULL) {
        die_line("film: cannot create the solver (out of memory)");
        rs_profile_free(&R.prof);
        return EXIT_INPUT;
    }
    geo.face = &R.prof;
    geo.bore = R.have_bore ? &R.bore : NULL;
    rs_film_set_geometry(film, rs_geo_h_m, &geo);
    if (!R.rigid) {
        const size_t n = (size_t)R.nx * (size_t)R.ny;
        el.nx = R.nx;
        el.ny = R.ny;
        el.status = RS_OK;
        el.pt = (double *)malloc(n * sizeof(double));
        el.vt = (double *)malloc(n * sizeof(double));
        if (el.pt == NULL || el.vt == NULL ||
            rs_elastic_plan_init(&el.plan, (size_t)R.nx, (size_t)R.ny, R.prof.width_m / R.nx,
                                 R.length_m / R.ny, R.e_star) != RS_OK ||
            rs_elastic_work_init(&el.work, &el.plan) != RS_OK) {
            die_line("film: cannot set up the elastic deformation (out of memory)");
            goto done;
        }
        R.op.elastic = film_elastic_cb;
        R.op.elastic_ctx = &el;
    }
    if (rs_film_solve(film, &R.op, &res) != 0) {
        die_line("film: singular film matrix (check h0 and the profile)");
        goto done;
    }
    if (!R.rigid && el.status != RS_OK) {
        die_line("film: elastic deformation failed (non-finite pressure)");
        goto done;
    }
    /* ---- JSON */
    {
        const int n = R.nx * R.ny;
        const double *p = rs_film_p(film);
        const double *v = rs_film_v(film);
        int c;
        int imax = 0;
        double vmax = 0.0;
        for (c = 0; c < n; ++c) {
            if (p[c] > p[imax]) {
                imax = c;
            }
            vmax = fmax(vmax, fabs(v[c]));
        }
        d = now_s() - t0;
        printf("{\"verb\":\"film\",\"converged\":%s,\"iterations\":%d,",
               res.converged ? "true" : "false", res.iterations);
        json_num("load_n_per_m", res.load_n_per_m, 1);
        json_num("force_n", res.force_n, 1);
        json_num("p_max_pa", res.p_max_pa, 1);
        json_num("x_p_max_m", rs_film_xc(film, imax % R.nx), 1);
        json_num("friction_n_per_m", res.friction_n_per_m, 1);
        json_num("friction_n", res.friction_n, 1);
        json_num("h_min_m", res.h_min_m, 1);
        json_num("x_rupture_m", res.x_rupture_m, 1);
        json_num("x_reform_m", res.x_reform_m, 1);
        json_num("flow_in_m2ps", res.flow_in_m2ps, 1);
        printf("\"n_cav\":%d,", res.n_cav);
        json_num("v_max_m", vmax, 1);
        json_num("v_at_p_max_m", v[imax], 1);
        json_num("run_time_s", d, 1);
        printf("\"inputs\":{");
        json_str("engine", R.engine, 1);
        if (R.ring > 0) {
            printf("\"ring\":%d,", R.ring);
        } else {
            printf("\"ring\":null,");
        }
        json_str("profile", R.prof.kind == RS_PROFILE_TABLE ? "measured"
                             : R.prof.crown_m > 0.0           ? "barrel"
                                                              : "flat",
                 1);
        json_str("profile_file", R.profile_file, 1);
        json_num("width_m", R.prof.width_m, 1);
        if (R.prof.kind == RS_PROFILE_ANALYTIC) {
            json_num("crown_m", R.prof.crown_m, 1);
            json_num("crown_offset_m", R.prof.crown_x_m, 1);
            json_edge("edge_top", &R.prof.edge_top);
            json_edge("edge_bottom", &R.prof.edge_bottom);
        } else {
            printf("\"profile_points\":%lu,", (unsigned long)R.prof.n);
        }
        json_num("speed_mps", R.u, 1);
        json_num("h0_m", R.op.h0_m, 1);
        json_num("dh0dt_mps", R.op.dh0dt_mps, 1);
        json_num("p_in_pa", R.p_in, 1);
        json_num("p_out_pa", R.p_out, 1);
        json_num("p_left_pa", R.op.p_left_pa, 1);
        json_num("p_right_pa", R.op.p_right_pa, 1);
        json_num("p_cav_pa", R.op.p_cav_pa, 1);
        json_str("cavitation", R.op.cav == RS_CAV_JFO ? "jfo" : "reynolds", 1);
        json_num("fill_in", R.op.cav == RS_CAV_JFO ? R.op.fill_in : 1.0, 1);
        printf("\"isoviscous\":%s,", R.op.isoviscous ? "true" : "false");
        json_num("viscosity_pas", R.mu_report, 1);
        json_num("temp_k", R.op.t_k, 1);
        json_num("density_kgpm3", R.op.rho_kgpm3, 1);
        printf("\"smooth\":%s,", R.op.smooth ? "true" : "false");
        json_num("sigma_ring_m", R.sigma_ring, 1);
        json_num("sigma_liner_m", R.sigma_liner, 1);
        json_num("sigma_m", R.op.sigma_m, 1);
        json_num("gamma", R.op.gamma, 1);
        json_num("vr_diff", R.op.vr_diff, 1);
        printf("\"rigid\":%s,", R.rigid ? "true" : "false");
        json_num("e_star_pa", R.e_star, 1);
        json_num("relax", R.op.relax > 0.0 ? R.op.relax : 0.5, 1);
        printf("\"max_iter\":%d,\"nx\":%d,\"ny\":%d,", R.op.max_iter > 0 ? R.op.max_iter : 200,
               R.nx, R.ny);
        json_num("length_m", R.length_m, 1);
        if (R.have_bore) {
            int k;
            printf("\"bore\":{");
            json_num("bore_m", R.bore.bore_m, 1);
            json_num("gap_m", R.bore.gap_m, 1);
            json_num("gap_angle_deg", R.bore.gap_angle_deg, 1);
            json_num("tip_lift_m", R.bore.tip_lift_m, 1);
            json_num("tip_length_m", R.bore.tip_length_m, 1);
            printf("\"orders\":[");
            for (k = 0; k < R.bore.n_orders; ++k) {
                printf("%s{\"order\":%d,", k ? "," : "", R.bore.orders[k].order);
                json_num("amp_m", R.bore.orders[k].amp_m, 1);
                json_num("phase_deg", R.bore.orders[k].phase_deg, 0);
                putchar('}');
            }
            printf("]}");
        } else {
            printf("\"bore\":null");
        }
        printf("}");
        if (R.fields) {
            double *xs = (double *)malloc(sizeof(double) * (size_t)(R.nx + R.ny));
            if (xs == NULL) {
                die_line("film: out of memory for --fields");
                goto done;
            }
            for (c = 0; c < R.nx; ++c) {
                xs[c] = rs_film_xc(film, c);
            }
            for (c = 0; c < R.ny; ++c) {
                xs[R.nx + c] = rs_film_yc(film, c);
            }
            printf(",\"fields\":{");
            json_field("x_m", xs, (size_t)R.nx, 1);
            json_field("y_m", xs + R.nx, (size_t)R.ny, 1);
            json_field("p_pa", p, (size_t)n, 1);
            json_field("h_m", rs_film_h(film), (size_t)n, 1);
            json_field("v_m", v, (size_t)n, 1);
            json_field("theta", rs_film_theta(film), (size_t)n, 0);
            printf("}");
            free(xs);
        }
        printf("}\n");
        if (fflush(stdout) != 0) {
            die_line("film: write error on stdout");
            goto done;
        }
        if (!res.converged) {
            fprintf(stderr,
                    "ringsim: film: not converged after %d iterations (try --relax, --max-iter)\n",
                    res.iterations);
            goto done;
        }
    }
    rc = 0;
done:
    if (!R.rigid) {
        film_elastic_free(&el);
    }
    rs_film_free(film);
    rs_profile_free(&R.prof);
    return rc;
}

/* ---- verb table and main ------------------------------------------------ */

typedef struct {
    const char *name;
    const char *summary;
    int (*fn)(int argc, char **argv);
} verb_t;

static const verb_t g_verbs[] = {
    {"trace", "write a synthetic cylinder-pressure trace (CSV) to stdout", verb_trace},
    {"gas", "inter-ring gas pressures and blowby to periodic steady state", verb_gas},
    {"film", "one ring face at one instant: film pressure, load, friction (JSON)", verb_film},
    {"cycle", "all rings over the cycle coupled to the gas network (CSV, fields, JSON)", rs_cycle_main},
    {"wear", "adhesive wear of rings and liner after H hours, warm or cold start (CSV, JSON)", rs_wear_main},
    {"compare", "reference solver vs the ECU estimator on one trace: per-ring errors (JSON)", rs_compare_main},
    {"play", "play the engine onto a CAN bus and record what comes back", rs_play_main},
    {"service", "read / clear / write the ECU's wear table (authenticated, docs/NVM.md)", rs_service_main},
};
#define N_VERBS (sizeof g_verbs / sizeof g_verbs[0])

static void usage(FILE *f)
{
    size_t i;
    fprintf(f, "usage: ringsim VERB [options]   (ringsim VERB --help for each verb)\n\n"
               "ringwear reference solver.  Verbs:\n");
    for (i = 0; i < N_VERBS; ++i) {
        fprintf(f, "  %-8s %s\n", g_verbs[i].name, g_verbs[i].summary);
    }
    fprintf(f, "\nExit status: 0 ok, 1 bad input or failed run, 2 usage error.\n");
}

int main(int argc, char **argv)
{
    size_t i;
    if (argc < 2) {
        fprintf(stderr, "ringsim: missing verb (see 'ringsim --help')\n");
        return EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
        strcmp(argv[1], "help") == 0) {
        usage(stdout);
        return 0;
    }
    for (i = 0; i < N_VERBS; ++i) {
        if (strcmp(argv[1], g_verbs[i].name) == 0) {
            return g_verbs[i].fn(argc - 1, argv + 1);
        }
    }
    fprintf(stderr, "ringsim: unknown verb '%s' (see 'ringsim --help')\n", argv[1]);
    return EXIT_USAGE;
}
