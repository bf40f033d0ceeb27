/* ringsim trace: the synthetic cylinder-pressure trace.  See rs_verbs.h and rs_trace.h. */
#include <stdio.h>

#include "rs_cli.h"
#include "rs_config.h"
#include "rs_trace.h"
#include "rs_verbs.h"

#define PROG "ringsim trace"

static const char *const g_help =
    "usage: ringsim trace --engine FILE [--load FRAC] [--rpm N] [--step DEG]\n"
    "\n"
    "Write a synthetic cylinder-pressure trace (CSV: crank_deg,p_cyl_pa,speed_rpm;\n"
    "firing TDC at 360 deg) for the engine to stdout.  The heat release is\n"
    "calibrated to [combustion] p_peak_pa at full load and [engine] speed_rpm;\n"
    "--load (0 < FRAC <= 2, default 1; above 1 an overload) scales it, --rpm\n"
    "(default: the engine's) sets the speed; charge-air and exhaust gauge pressures scale with\n"
    "load * (rpm/rated)^2.  --step (default 0.5) is the sample spacing [deg].\n"
    "A summary (peak pressure and angle, IMEP, heat release) goes to stderr.\n"
    "\n" RS_CLI_HELP_EXIT;

typedef struct {
    const char *engine;
    double load, rpm, step;
    int have_rpm;
} trace_args_t;

static int parse(int argc, char **argv, trace_args_t *a)
{
    rs_cli_opt_t opts[] = {RS_OPT_STR("--engine", &a->engine),
                           RS_OPT_DBLB("--load", &a->load, 0.0, RS_TRACE_SYNTH_MAX_LOAD, RS_CLI_LO_OPEN),
                           RS_OPT_DBLB("--rpm", &a->rpm, 0.0, 20000.0, RS_CLI_LO_OPEN),
                           RS_OPT_DBLB("--step", &a->step, 0.0, 10.0, RS_CLI_LO_OPEN),
                           RS_OPT_END};
    rs_cli_t cli = {PROG, g_help, NULL, 0, 0};
    int r;
    a->engine = NULL;
    a->load = 1.0;
    a->rpm = 0.0;
    a->step = 0.5;
    if ((r = rs_cli_parse(&cli, opts, argc, argv)) != RS_CLI_GO) {
        return r;
    }
    a->have_rpm = rs_cli_given(opts, "--rpm");
    if (a->engine == NULL) {
        return rs_cli_usage(PROG, "missing --engine FILE");
    }
    return RS_CLI_GO;
}

int rs_trace_main(int argc, char **argv)
{
    static rs_config_t cfg; /* large; one per process */
    trace_args_t a;
    rs_err_t err;
    rs_trace_t tr;
    rs_synth_info_t info;
    rs_status_t st;
    int r = parse(argc, argv, &a);
    if (r != RS_CLI_GO) {
        return r;
    }
    if ((st = rs_config_load(a.engine, &cfg, &err)) != RS_OK) {
        return rs_cli_error("ringsim", st, &err);
    }
    if (!a.have_rpm) {
        a.rpm = cfg.speed_rpm;
    }
    if ((st = rs_trace_synth(&cfg, a.load, a.rpm, a.step, &tr, &info, &err)) != RS_OK) {
        return rs_cli_error("ringsim", st, &err);
    }
    if (rs_trace_write(stdout, &tr) != RS_OK || fflush(stdout) != 0) {
        rs_trace_free(&tr);
        fprintf(stderr, "ringsim: trace: write error on stdout\n");
        return RS_EXIT_IO;
    }
    fprintf(stderr,
            "ringsim trace: load %.3g, %.6g rpm: peak %.4g MPa at %.2f deg, IMEP %.4g MPa, "
            "heat release %.5g kJ/cycle (full load %.5g kJ)\n",
            a.load, a.rpm, info.p_max_pa * 1e-6, info.p_max_deg, info.imep_pa * 1e-6, info.q_j * 1e-3,
            info.q_full_j * 1e-3);
    rs_trace_free(&tr);
    return RS_EXIT_OK;
}
