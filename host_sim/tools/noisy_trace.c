/*
 * noisy_trace: a one-cycle cylinder-pressure trace with seeded sensor noise (what a piezo
 * transducer adds: white noise proportional to the reading or of a fixed size, an offset),
 * for `ringsim compare --trace` (docs/ESTIMATOR.md "Noisy pressure").  Hosted C.
 *
 * usage: noisy_trace --in FILE [--rel-sd F] [--abs-sd-peak F] [--offset-pa P] [--seed N] > OUT.csv
 *   --rel-sd F       sd as a fraction of each reading (0.015 = 1.5 %)
 *   --abs-sd-peak F  sd of a fixed size, as a fraction of the trace's peak pressure
 *   --offset-pa P    added to every reading [Pa]
 *   --seed N         generator seed (default 1)
 * The noise model is host_sim/solver/input/rs_noise (the same as compare's --noise-*).
 * Writes crank_deg,p_cyl_pa[,speed_rpm] (the speed column when the input has one).
 */
#include <stdio.h>

#include "rs_cli.h"
#include "rs_noise.h"
#include "rs_trace.h"

#define PROG "noisy_trace"

static const char *const g_help =
    "usage: noisy_trace --in FILE [--rel-sd F] [--abs-sd-peak F] [--offset-pa P] [--seed N]\n"
    "\n"
    "Writes the one-cycle trace FILE (crank_deg,p_cyl_pa[,speed_rpm]) with seeded noise to\n"
    "stdout: p (1 + F n1) + F_peak p_max n2 + P, n1 n2 standard normal (host_sim/solver/input/rs_noise).\n"
    "\n" RS_CLI_HELP_EXIT;

int main(int argc, char **argv)
{
    const char *in = NULL;
    double rel = 0.0, abs_peak = 0.0, off = 0.0, pmax = 0.0;
    int seed = 1;
    rs_cli_opt_t opts[] = {RS_OPT_STR("--in", &in),
                           RS_OPT_DBL("--rel-sd", &rel, 0.0, 0.5),
                           RS_OPT_DBL("--abs-sd-peak", &abs_peak, 0.0, 0.5),
                           RS_OPT_DBL("--offset-pa", &off, -1e6, 1e6),
                           RS_OPT_INT("--seed", &seed, 0, 2147483647),
                           RS_OPT_END};
    rs_cli_t cli = {PROG, g_help, NULL, 0, 0};
    rs_trace_t tr;
    rs_noise_t nz;
    rs_err_t err;
    rs_status_t st;
    size_t i;
    int r = rs_cli_parse(&cli, opts, argc, argv);
    if (r != RS_CLI_GO) {
        return r;
    }
    if (in == NULL) {
        fprintf(stderr, PROG ": missing --in FILE\n");
        return RS_EXIT_USAGE;
    }
    if ((st = rs_trace_load(in, &tr, &err)) != RS_OK) {
        return rs_cli_error(PROG, st, &err);
    }
    for (i = 0; i < tr.n; ++i) {
        pmax = tr.p_pa[i] > pmax ? tr.p_pa[i] : pmax;
    }
    rs_noise_init(&nz, rel, abs_peak * pmax, off, 0.0, (uint64_t)seed);
    printf(tr.has_speed ? "crank_deg,p_cyl_pa,speed_rpm\n" : "crank_deg,p_cyl_pa\n");
    for (i = 0; i < tr.n; ++i) {
        const double p = rs_noise_p_pa(&nz, tr.p_pa[i], 0.0);
        if (tr.has_speed) {
            printf("%.6f,%.3f,%.6g\n", tr.crank_deg[i], p, tr.speed_rpm);
        } else {
            printf("%.6f,%.3f\n", tr.crank_deg[i], p);
        }
    }
    rs_trace_free(&tr);
    return fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
}
