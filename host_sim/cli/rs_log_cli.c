/* ringsim log: synthetic multi-cycle engine logs of named scenarios.  See rs_verbs.h,
 * host_sim/solver/input/rs_scenario.h and docs/LOGS.md. */
#include <math.h>
#include <stdio.h>

#include "rs_cli.h"
#include "rs_config.h"
#include "rs_engine_bus.h"
#include "rs_log.h"
#include "rs_scenario.h"
#include "rs_util.h"
#include "rs_verbs.h"

#define PROG "ringsim log"

static const char *const g_help =
    "usage: ringsim log --engine FILE --scenario NAME [--cycles N] [--seed N] [--step DEG]\n"
    "                   [--rpm N] [--load L]\n"
    "                   [--noise FRAC | --noise-abs-pa SD] [--format csv|candump] [--fd]\n"
    "                   [--iface NAME] [--epoch-s SEC] [--out FILE]\n"
    "       ringsim log --read LOG [--format csv|candump] [--fd] [--iface NAME] [--epoch-s SEC]\n"
    "                   [--out FILE]\n"
    "\n"
    "Write a synthetic multi-cycle engine log: every sample continuous in time (the speed\n"
    "linear in time within a cycle), the pressure of each cycle from the engine's synthetic\n"
    "trace at that cycle's load and speed (the full-load calibration done once), oil and\n"
    "coolant temperatures always.  Scenarios (their numbers: docs/LOGS.md):\n"
    "  steady     full load, rated speed (or      warmup    load 0.5, oil and coolant 40 C ->\n"
    "             --rpm, --load)                          85 / 80 C, compressed in time\n"
    "  ramp       700 -> 1050 rpm, propeller law\n"
    "  loadstep   load 0.5 -> 1.0 at cycle N/4    misfire   cycle N/2 motored (no combustion)\n"
    "  noise      2 % white noise + 0..50 kPa     idle      500 rpm, load 0.1\n"
    "             offset drift                    overspeed 110 % of rated speed, full load\n"
    "  overload   the load of a 16 MPa peak (bisection)\n"
    "  sensor faults in cycles [N/4, 3N/4), healthy before and after: dead (0 Pa), frozen\n"
    "  (the charge-air pressure), gain2 (reading x2), tdc10 (crank logged +10 deg); in cycle\n"
    "  N/4 only: crankjump (+30 deg from 180 deg on), nanrun (NaN for 20 deg around the peak)\n"
    "  --engine FILE      engine configuration (required)\n"
    "  --scenario NAME    one of the above (required)\n"
    "  --cycles N         engine cycles, 1..100000 (default 20; loadstep, misfire and the\n"
    "                     faults need >= 4)\n"
    "  --seed N           the noise's PRNG seed, 0..2147483647 (default 1)\n"
    "  --rpm N            steady: the speed [rpm], 50..5000 (default the engine's rated\n"
    "                     speed_rpm)\n"
    "  --load L           steady: the load (heat release and charge air as fractions of\n"
    "                     full load), (0, 2] (default 1)\n"
    "  --step DEG         sample spacing, a divisor of 720 in (0, 10] (default 1; candump:\n"
    "                     on the 0.02 deg grid, a frame per sample above 7.5 deg)\n"
    "  --noise FRAC       noise: sd as a fraction of the reading, 0..1 (default 0.02)\n"
    "  --noise-abs-pa SD  noise: an absolute (full-scale) sd [Pa] instead, 0..1e7\n"
    "  --format F         csv (default; rs_log.h: time_s,crank_deg,p_cyl_pa,speed_rpm,\n"
    "                     t_oil_k,t_coolant_k) or candump: the frames the engine would send\n"
    "                     (PCYL classic, PCYL_FD with --fd, EEC1 every 20 ms, ET1 every 1 s)\n"
    "                     as candump -L lines, for canplayer\n"
    "  --fd               candump: CAN FD pressure frames (30 samples a frame)\n"
    "  --iface NAME       candump: the interface name in each line (default can0)\n"
    "  --epoch-s SEC      candump: added to every time (default 0; can-utils' log2asc wants\n"
    "                     a first frame after second 0, e.g. --epoch-s 1700000000)\n"
    "  --out FILE         write FILE (atomically) instead of stdout\n"
    "  --read LOG         no scenario: read LOG (the CSV above, a one-cycle trace with\n"
    "                     speed_rpm, or a candump -L log of the engine's frames; rs_log.h)\n"
    "                     and write it in --format (a converter; a malformed LOG: exit 1\n"
    "                     with LOG:LINE)\n"
    "A summary line (samples, cycles, duration, peak, scenario figures) goes to stderr.\n"
    "\n" RS_CLI_HELP_EXIT;

typedef struct {
    const char *engine, *out, *iface, *read;
    int scenario, cycles, seed, format, fd;
    double step, noise, noise_abs, epoch, rpm, load;
} log_args_t;

static int parse(int argc, char **argv, log_args_t *a)
{
    rs_cli_opt_t opts[] = {RS_OPT_STR("--engine", &a->engine),
                           RS_OPT_CHOICE("--scenario", &a->scenario, RS_SCN_NAMES),
                           RS_OPT_INT("--cycles", &a->cycles, 1, RS_SCN_MAX_CYCLES),
                           RS_OPT_INT("--seed", &a->seed, 0, 2147483647L),
                           RS_OPT_DBLB("--step", &a->step, 0.0, 10.0, RS_CLI_LO_OPEN),
                           RS_OPT_DBL("--rpm", &a->rpm, 50.0, 5000.0),
                           RS_OPT_DBLB("--load", &a->load, 0.0, 2.0, RS_CLI_LO_OPEN),
                           RS_OPT_DBL("--noise", &a->noise, 0.0, 1.0),
                           RS_OPT_DBL("--noise-abs-pa", &a->noise_abs, 0.0, 1e7),
                           RS_OPT_CHOICE("--format", &a->format, "csv|candump"),
                           RS_OPT_FLAG("--fd", &a->fd),
                           RS_OPT_STR("--iface", &a->iface),
                           RS_OPT_DBLB("--epoch-s", &a->epoch, 0.0, 1e11, RS_CLI_HI_OPEN),
                           RS_OPT_STR("--out", &a->out),
                           RS_OPT_STR("--read", &a->read),
                           RS_OPT_END};
    rs_cli_t cli = {PROG, g_help, NULL, 0, 0};
    rs_scn_opts_t d;
    int r;
    rs_scenario_defaults(&d);
    a->engine = NULL;
    a->out = NULL;
    a->read = NULL;
    a->iface = "can0";
    a->scenario = -1;
    a->cycles = d.cycles;
    a->seed = (int)d.seed;
    a->format = 0;
    a->fd = 0;
    a->step = d.step_deg;
    a->noise = d.noise_frac;
    a->noise_abs = 0.0;
    a->epoch = 0.0;
    a->rpm = 0.0;
    a->load = 0.0;
    if ((r = rs_cli_parse(&cli, opts, argc, argv)) != RS_CLI_GO) {
        return r;
    }
    if (a->read != NULL) {
        static const char *const gen_only[] = {"--engine", "--scenario", "--cycles", "--seed", "--step",
                                               "--noise", "--noise-abs-pa", "--rpm", "--load"};
        size_t k;
        for (k = 0; k < sizeof gen_only / sizeof gen_only[0]; ++k) {
            if (rs_cli_given(opts, gen_only[k])) {
                return rs_cli_usage(PROG, "%s generates a log: not with --read", gen_only[k]);
            }
        }
    } else if (a->engine == NULL) {
        return rs_cli_usage(PROG, "missing --engine FILE (or --read LOG)");
    } else if (a->scenario < 0) {
        return rs_cli_usage(PROG, "missing --scenario NAME");
    }
    if ((rs_cli_given(opts, "--rpm") || rs_cli_given(opts, "--load")) && a->scenario != (int)RS_SCN_STEADY) {
        return rs_cli_usage(PROG, "--rpm and --load set the steady scenario's point only");
    }
    if (rs_cli_given(opts, "--noise") && rs_cli_given(opts, "--noise-abs-pa")) {
        return rs_cli_usage(PROG, "--noise and --noise-abs-pa exclude each other");
    }
    if ((a->fd || rs_cli_given(opts, "--epoch-s") || rs_cli_given(opts, "--iface")) && a->format != 1) {
        return rs_cli_usage(PROG, "--fd, --iface and --epoch-s need --format candump");
    }
    if (a->iface[0] == '\0' || a->iface[0] == '-') {
        return rs_cli_usage(PROG, "--iface: expected an interface name, got '%s'", a->iface);
    }
    return RS_CLI_GO;
}

static rs_status_t write_log(FILE *f, const log_args_t *a, const rs_log_t *log, unsigned long *frames, rs_err_t *err)
{
    if (a->format == 1) {
        return rs_engine_log_candump(f, log, a->fd, a->iface, a->epoch, frames, err);
    }
    return rs_log_write_csv(f, log) == RS_OK ? RS_OK : rs_fail(err, RS_E_IO, "write error");
}

/* write log to --out (atomically) or stdout in --format, with the frame count on stderr for candump;
 * frees log on failure */
static int output(const log_args_t *a, rs_log_t *log)
{
    rs_err_t err;
    rs_status_t st;
    unsigned long frames = 0;
    if (a->out != NULL) {
        rs_atomic_t at;
        if ((st = rs_atomic_open(&at, a->out, &err)) == RS_OK) {
            if ((st = write_log(at.f, a, log, &frames, &err)) == RS_OK) {
                st = rs_atomic_commit(&at, &err);
            } else {
                rs_atomic_abort(&at);
            }
        }
    } else {
        st = write_log(stdout, a, log, &frames, &err);
        if (st == RS_OK && fflush(stdout) != 0) {
            st = rs_fail(&err, RS_E_IO, "write error on stdout");
        }
    }
    if (st != RS_OK) {
        rs_log_free(log);
        return rs_cli_error(PROG, st, &err);
    }
    if (a->format == 1) {
        fprintf(stderr, "%s: %lu frames\n", PROG, frames);
    }
    return RS_EXIT_OK;
}

/* --read: a log in, the same log out in --format */
static int convert(const log_args_t *a)
{
    static const char *const src[] = {"csv", "trace (periodic)", "candump"};
    rs_log_t log;
    rs_err_t err;
    rs_status_t st;
    size_t i;
    size_t n_nan = 0;
    double pk = 0.0;
    int r;
    if ((st = rs_log_load(a->read, &log, &err)) != RS_OK) {
        return rs_cli_error(PROG, st, &err);
    }
    for (i = 0; i < log.n; ++i) {
        n_nan += isnan(log.p_pa[i]) ? 1u : 0u;
        pk = log.p_pa[i] > pk ? log.p_pa[i] : pk;
    }
    if ((r = output(a, &log)) != RS_EXIT_OK) {
        return r;
    }
    fprintf(stderr,
            "%s: read %s: %s, %lu samples, %lu cycles over %.6f s, peak %.5g MPa, %lu NaN pressures, "
            "temperatures %s, frames skipped %lu, samples skipped %lu, frames late %lu\n",
            PROG, a->read, src[log.src], (unsigned long)log.n, (unsigned long)log.n_cycles,
            log.time_s[log.n - 1] - log.time_s[0], pk * 1e-6, (unsigned long)n_nan,
            log.t_oil_k != NULL ? "yes" : "no", (unsigned long)log.frames_skipped,
            (unsigned long)log.samples_skipped, (unsigned long)log.frames_late);
    rs_log_free(&log);
    return RS_EXIT_OK;
}

int rs_log_main(int argc, char **argv)
{
    static rs_config_t cfg; /* large; one per process */
    log_args_t a;
    rs_scn_opts_t o;
    rs_scn_info_t in;
    rs_log_t log;
    rs_err_t err;
    rs_status_t st;
    double t0;
    int r = parse(argc, argv, &a);
    if (r != RS_CLI_GO) {
        return r;
    }
    if (a.read != NULL) {
        return convert(&a);
    }
    if ((st = rs_config_load(a.engine, &cfg, &err)) != RS_OK) {
        return rs_cli_error(PROG, st, &err);
    }
    rs_scenario_defaults(&o);
    o.kind = (rs_scn_kind_t)a.scenario;
    o.cycles = a.cycles;
    o.seed = (uint64_t)a.seed;
    o.step_deg = a.step;
    o.noise_frac = a.noise;
    o.noise_abs_pa = a.noise_abs;
    o.steady_rpm = a.rpm;
    o.steady_load = a.load;
    t0 = rs_cli_now_s();
    if ((st = rs_scenario_log(&cfg, &o, &log, &in, &err)) != RS_OK) {
        return rs_cli_error(PROG, st, &err);
    }
    if ((r = output(&a, &log)) != RS_EXIT_OK) {
        return r;
    }
    fprintf(stderr,
            "%s: %s, %d cycles, %lu samples over %.4f s; peak %.5g MPa; load %.6g; %d synthetic cycles computed "
            "in %.2f s",
            PROG, rs_scenario_name(o.kind), o.cycles, (unsigned long)log.n, in.duration_s, in.p_max_pa * 1e-6,
            in.load_used, in.synth_calls, rs_cli_now_s() - t0);
    if (o.kind == RS_SCN_WARMUP) {
        fprintf(stderr, "; warm-up time constant %.4g s (a real one ~%.0f s: compressed %.4gx)", in.warmup_tau_s,
                RS_SCN_WARMUP_TAU_REAL_S, in.warmup_compress);
    }
    if (in.fault_c1 > in.fault_c0) {
        fprintf(stderr, "; event cycles [%d, %d)", in.fault_c0, in.fault_c1);
    }
    fputc('\n', stderr);
    rs_log_free(&log);
    return RS_EXIT_OK;
}
