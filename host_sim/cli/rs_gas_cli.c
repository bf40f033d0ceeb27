/* ringsim gas: the ring-pack gas network to periodic steady state.  See rs_verbs.h and rs_gas.h. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "rs_cli.h"
#include "rs_cli_progress.h"
#include "rs_json.h"
#include "rs_pipeline.h"
#include "rs_util.h"
#include "rs_verbs.h"

#define PROG "ringsim gas"

/* Standard conditions for blowby volume: 0 C, 101325 Pa (DIN 1343). */
#define STD_T_K 273.15
#define STD_P_PA 101325.0

static const char *const g_help =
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
    "gas.csv is replaced atomically.  Progress on stderr unless --quiet (docs/CLI.md).\n"
    "\n" RS_CLI_HELP_EXIT;

typedef struct {
    const char *engine, *trace, *out;
    double load, rpm;
    int quiet;
} gas_args_t;

static int parse(int argc, char **argv, gas_args_t *a)
{
    rs_cli_opt_t opts[] = {RS_OPT_STR("--engine", &a->engine),
                           RS_OPT_STR("--trace", &a->trace),
                           RS_OPT_DBLB("--load", &a->load, 0.0, 1.2, RS_CLI_LO_OPEN),
                           RS_OPT_DBLB("--rpm", &a->rpm, 0.0, 20000.0, RS_CLI_LO_OPEN),
                           RS_OPT_STR("--out", &a->out),
                           RS_OPT_FLAG("--quiet", &a->quiet),
                           RS_OPT_END};
    rs_cli_t cli = {PROG, g_help, NULL, 0, 0};
    int r;
    memset(a, 0, sizeof *a);
    a->load = 1.0;
    if ((r = rs_cli_parse(&cli, opts, argc, argv)) != RS_CLI_GO) {
        return r;
    }
    if (a->engine == NULL || a->out == NULL) {
        return rs_cli_usage(PROG, "missing %s", a->engine == NULL ? "--engine FILE" : "--out DIR");
    }
    if (a->trace != NULL && rs_cli_given(opts, "--load")) {
        fprintf(stderr, PROG ": --load applies to the synthetic trace only, not with --trace\n");
        return RS_EXIT_USAGE;
    }
    return RS_CLI_GO;
}

static rs_status_t write_gas_csv(const char *dir, const rs_gas_result_t *res, rs_err_t *err)
{
    char path[4096];
    rs_atomic_t a;
    rs_status_t st;
    size_t r;
    int i;
    int n = res->n_ch;
    int w = snprintf(path, sizeof path, "%s/gas.csv", dir);
    if (w < 0 || (size_t)w >= sizeof path) {
        return rs_fail(err, RS_E_ARG, "%s: path too long", dir);
    }
    if ((st = rs_atomic_open(&a, path, err)) != RS_OK) {
        return st;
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
    return rs_atomic_commit(&a, err);
}

static rs_status_t ensure_dir(const char *dir, rs_err_t *err)
{
    struct stat sb;
    if (stat(dir, &sb) == 0) {
        return S_ISDIR(sb.st_mode) ? RS_OK : rs_fail(err, RS_E_IO, "--out %s: not a directory", dir);
    }
    if (mkdir(dir, 0777) != 0) {
        return rs_fail(err, RS_E_IO, "--out %s: cannot create directory: %s", dir, strerror(errno));
    }
    return RS_OK;
}

static void emit(const gas_args_t *a, const rs_pipeline_t *pl, double run_s)
{
    const rs_gas_result_t *res = &pl->gas;
    const int n = res->n_ch;
    const double blowby = res->gap_kg_cycle[n];
    const double lpm = blowby * pl->cfg.r_jpkgk * STD_T_K / STD_P_PA * 1e3 * pl->rpm / 2.0;
    char path[4200];
    rs_json_t j;
    snprintf(path, sizeof path, "%s/gas.csv", a->out);
    rs_json_open(&j, stdout);
    rs_json_str(&j, "verb", "gas");
    rs_json_str(&j, "engine", a->engine);
    rs_json_str(&j, "trace", a->trace != NULL ? a->trace : "synthetic");
    rs_json_num(&j, "speed_rpm", "%.6g", pl->rpm);
    if (a->trace == NULL) {
        rs_json_num(&j, "load", "%.6g", a->load);
    }
    rs_json_str(&j, "chamber_model", pl->cfg.chamber_model == RS_CHAMBER_ADIABATIC ? "adiabatic" : "isothermal");
    rs_json_bool(&j, "converged", 1);
    rs_json_int(&j, "cycles", res->cycles);
    rs_json_num(&j, "periodic_change", "%.3e", res->change);
    rs_json_num(&j, "blowby_kg_per_cycle", "%.6g", blowby);
    rs_json_num(&j, "blowby_lpm_std", "%.6g", lpm);
    rs_json_str(&j, "std_conditions", "0 C, 101325 Pa");
    rs_json_nums(&j, "peak_p_pa", "%.6g", res->peak_p_pa, (size_t)n);
    rs_json_nums(&j, "peak_p_deg", "%.6g", res->peak_p_deg, (size_t)n);
    rs_json_nums(&j, "peak_mdot_kgps", "%.6g", res->peak_mdot_kgps, (size_t)n + 1u);
    rs_json_nums(&j, "gap_net_kg_per_cycle", "%.6g", res->gap_kg_cycle, (size_t)n + 1u);
    rs_json_nums(&j, "gap_down_kg_per_cycle", "%.6g", res->gap_down_kg_cycle, (size_t)n + 1u);
    rs_json_num(&j, "mass_residual_rel", "%.3e", res->mass_residual_rel);
    rs_json_int(&j, "steps", res->steps);
    rs_json_int(&j, "rejected_steps", res->rejects);
    rs_json_num(&j, "run_time_s", "%.3f", run_s);
    rs_json_str(&j, "out", path);
    rs_json_close(&j);
}

int rs_gas_main(int argc, char **argv)
{
    gas_args_t a;
    rs_err_t err;
    static rs_pipeline_t pl; /* large; one per process */
    rs_cli_progress_t prog;
    rs_status_t st;
    double t0;
    int r = parse(argc, argv, &a);
    if (r != RS_CLI_GO) {
        return r;
    }
    t0 = rs_cli_now_s();
    /* the output directory first: a bad --out fails before a long run */
    if ((st = ensure_dir(a.out, &err)) != RS_OK) {
        return rs_cli_error("ringsim", st, &err);
    }
    rs_cli_progress_init(&prog, PROG, a.quiet, 0);
    rs_cli_progress_stage(&prog, "gas network", 0.0, 1.0);
    st = rs_pipeline_run(a.engine, a.trace, a.load, a.rpm, &prog.cb, &pl, &err);
    rs_cli_progress_done(&prog);
    if (st != RS_OK) {
        fprintf(stderr, "ringsim: %s%s\n", err.msg,
                strstr(err.msg, "no periodic steady state") != NULL ? "; nothing written" : "");
        return rs_cli_exit(st);
    }
    if ((st = write_gas_csv(a.out, &pl.gas, &err)) != RS_OK) {
        rs_pipeline_free(&pl);
        return rs_cli_error("ringsim", st, &err);
    }
    emit(&a, &pl, rs_cli_now_s() - t0);
    rs_pipeline_free(&pl);
    return fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
}
