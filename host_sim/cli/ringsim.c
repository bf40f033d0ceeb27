/*
 * ringsim: command-line front end of the ringwear reference solver and its
 * bus tools.
 *
 *   ringsim VERB [options]      one verb per sub-command (table g_verbs)
 *   ringsim --help | --version | VERB --help | VERB --version
 *
 * Every verb parses its options with rs_cli (rs_cli.h) and returns one of
 * its exit codes; docs/CLI.md describes the verbs, the common options, the
 * exit codes and the progress line.  Adding a verb: an entry function
 * `int rs_x_main(int argc, char **argv)` (argv[0] = the verb) in its own
 * file, and one row in g_verbs.
 */
#include <stdio.h>
#include <string.h>

#include "rs_cli.h"
#include "rs_compare.h"
#include "rs_cycle_cli.h"
#include "rs_play.h"
#include "rs_service.h"
#include "rs_verbs.h"
#include "rs_wear_cli.h"

typedef struct {
    const char *name;
    const char *summary;
    int (*fn)(int argc, char **argv);
} verb_t;

static const verb_t g_verbs[] = {
    {"trace", "write a synthetic cylinder-pressure trace (CSV) to stdout", rs_trace_main},
    {"gas", "inter-ring gas pressures and blowby to periodic steady state", rs_gas_main},
    {"film", "one ring face at one instant: film pressure, load, friction (JSON)", rs_film_main},
    {"cycle", "all rings over the cycle coupled to the gas network (CSV, fields, JSON)", rs_cycle_main},
    {"wear", "adhesive wear of rings and liner after H hours, warm or cold start (CSV, JSON)", rs_wear_main},
    {"compare", "reference solver vs the ECU estimator on one trace: per-ring errors (JSON)", rs_compare_main},
    {"play", "play the engine onto a CAN bus and record what comes back", rs_play_main},
    {"service", "read / clear / write the ECU's wear table (authenticated, docs/NVM.md)", rs_service_main},
    {"log", "a synthetic multi-cycle engine log of a scenario or sensor fault (CSV, candump -L)", rs_log_main},
    {"soak", "the ECU program over H engine hours with power cuts: the wear record's checks (JSON)", rs_soak_main},
    {"calgen", "build an engine's estimator calibration image for the ECU (--out), or check one (--info)",
     rs_calgen_main},
};
#define N_VERBS (sizeof g_verbs / sizeof g_verbs[0])

static int usage(void)
{
    size_t i;
    printf("usage: ringsim VERB [options]   (ringsim VERB --help for each verb)\n"
           "       ringsim --help | --version\n\n"
           "ringwear reference solver and bus tools.  Verbs:\n");
    for (i = 0; i < N_VERBS; ++i) {
        printf("  %-8s %s\n", g_verbs[i].name, g_verbs[i].summary);
    }
    printf("\nOptions take their value as '--opt VALUE' or '--opt=VALUE'; -h and --help\n"
           "print the help, --version the version.\n\n" RS_CLI_HELP_EXIT);
    return fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
}

int main(int argc, char **argv)
{
    size_t i;
    if (argc < 2) {
        return rs_cli_usage("ringsim", "missing verb");
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
        return usage();
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("ringsim %s\n", RS_CLI_VERSION);
        return fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
    }
    for (i = 0; i < N_VERBS; ++i) {
        if (strcmp(argv[1], g_verbs[i].name) == 0) {
            return g_verbs[i].fn(argc - 1, argv + 1);
        }
    }
    if (argv[1][0] == '-') {
        return rs_cli_usage("ringsim", "unknown option '%s'", argv[1]);
    }
    return rs_cli_usage("ringsim", "unknown verb '%s'", argv[1]);
}
