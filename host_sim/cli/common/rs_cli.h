/**
 * @file rs_cli.h
 * @brief The one command-line layer of the host programs (ringsim and its
 *        verbs, ringwear-ecu, rw_hil): option table parser, bounded number
 *        parsers, exit codes, version, status -> exit code.  docs/CLI.md is
 *        the user's side of this header.
 *
 * Options are long (`--name VALUE` or `--name=VALUE`); `-h` / `--help` print
 * the program's help on stdout (status 0), `--version` one line
 * "PROG RS_CLI_VERSION" on stdout (status 0); `--` ends the options.
 * Every error is one line on stderr that starts with the program name
 * ("ringsim play: ..."), and the status is RS_EXIT_USAGE.
 *
 * Numbers: the whole argument must be the number (no trailing characters,
 * not empty, finite: no NaN / inf), inside the option's range; integers are
 * decimal or 0x-hexadecimal and are range-checked before they are stored,
 * so nothing is truncated.
 *
 * Ownership: the option table and the destinations belong to the caller;
 * string values point into argv.  No state between calls (reentrant).
 */
#ifndef RS_CLI_H
#define RS_CLI_H

#include "rs_config.h"

/** The version of every host program (printed by --version). */
#define RS_CLI_VERSION "1.0.0"

/** Exit codes of every host program (documented in docs/CLI.md and each --help). */
typedef enum {
    RS_EXIT_OK = 0,    /**< done */
    RS_EXIT_FAIL = 1,  /**< the run failed, bad input data, or the ECU refused the request */
    RS_EXIT_USAGE = 2, /**< bad command line */
    RS_EXIT_IO = 3     /**< a file cannot be opened / read / written, or a CAN interface cannot be opened */
} rs_exit_t;

/** The exit-code paragraph every --help ends with. */
#define RS_CLI_HELP_EXIT \
    "exit status: 0 ok, 1 run failed or bad input data, 2 usage error, 3 I/O error\n" \
    "(a file or CAN interface cannot be opened, read or written); docs/CLI.md\n"

/** Exit code of a host status: RS_OK 0, RS_E_IO RS_EXIT_IO, every other error RS_EXIT_FAIL. */
int rs_cli_exit(rs_status_t st);

/** Print "PROG: MESSAGE" (err->msg) on stderr; return rs_cli_exit(st). */
int rs_cli_error(const char *prog, rs_status_t st, const rs_err_t *err);

/** Kind of an option (what dst points to). */
typedef enum {
    RS_CLI_FLAG,   /**< no value; int *dst = 1 */
    RS_CLI_STR,    /**< const char **dst = the value */
    RS_CLI_DBL,    /**< double *dst, in [lo, hi] (bounds open with RS_CLI_LO_OPEN / RS_CLI_HI_OPEN) */
    RS_CLI_INT,    /**< int *dst, an integer in [lo, hi] */
    RS_CLI_CHOICE  /**< int *dst = index of the value in choices ("warm|cold") */
} rs_cli_kind_t;

#define RS_CLI_LO_OPEN 1u /**< the range excludes lo */
#define RS_CLI_HI_OPEN 2u /**< the range excludes hi */

/** One option.  `given` is set by rs_cli_parse (count of occurrences). */
typedef struct {
    const char *name;     /**< "--engine"; NULL ends the table */
    void *dst;
    double lo, hi;        /**< RS_CLI_DBL / RS_CLI_INT range (INT: whole numbers, |x| < 2^31) */
    const char *choices;  /**< RS_CLI_CHOICE: names separated by '|' */
    rs_cli_kind_t kind;
    unsigned bounds;      /**< RS_CLI_LO_OPEN | RS_CLI_HI_OPEN */
    int given;
} rs_cli_opt_t;

#define RS_OPT_FLAG(n, p) {(n), (p), 0.0, 0.0, NULL, RS_CLI_FLAG, 0u, 0}
#define RS_OPT_STR(n, p) {(n), (p), 0.0, 0.0, NULL, RS_CLI_STR, 0u, 0}
#define RS_OPT_DBL(n, p, lo, hi) {(n), (p), (lo), (hi), NULL, RS_CLI_DBL, 0u, 0}
#define RS_OPT_DBLB(n, p, lo, hi, b) {(n), (p), (lo), (hi), NULL, RS_CLI_DBL, (b), 0}
#define RS_OPT_INT(n, p, lo, hi) {(n), (p), (double)(lo), (double)(hi), NULL, RS_CLI_INT, 0u, 0}
#define RS_OPT_CHOICE(n, p, ch) {(n), (p), 0.0, 0.0, (ch), RS_CLI_CHOICE, 0u, 0}
#define RS_OPT_END {NULL, NULL, 0.0, 0.0, NULL, RS_CLI_FLAG, 0u, 0}

/** A program (or verb) for the parser. */
typedef struct {
    const char *prog;   /**< "ringsim play", "ringwear-ecu": starts every message */
    const char *help;   /**< the whole --help text (stdout) */
    const char **pos;   /**< positional arguments land here, in order (NULL: none allowed) */
    int max_pos;        /**< capacity of pos */
    int n_pos;          /**< set by rs_cli_parse */
} rs_cli_t;

/** rs_cli_parse: go on with the run. */
#define RS_CLI_GO (-1)

/**
 * Parse argv[1..argc-1] (argv[0] is the program or verb name) against opts.
 * Returns RS_CLI_GO, or the status to exit with: RS_EXIT_OK after printing
 * the help or the version, RS_EXIT_USAGE after one error line on stderr.
 */
int rs_cli_parse(rs_cli_t *cli, rs_cli_opt_t *opts, int argc, char **argv);

/** Occurrences of option name in a parsed table (a name not in the table is a programming error: abort). */
int rs_cli_given(const rs_cli_opt_t *opts, const char *name);

/**
 * One bounded number: the whole of s a finite number in the range (bounds:
 * RS_CLI_LO_OPEN / RS_CLI_HI_OPEN).  0, or -1 after the line
 * "PROG: OPT: expected a number in [lo, hi], got 's'" on stderr.
 */
int rs_cli_num(const char *prog, const char *opt, const char *s, double lo, double hi, unsigned bounds, double *v);

/** One bounded integer (decimal or 0x hex), the same contract; "expected an integer in [lo, hi]". */
int rs_cli_long(const char *prog, const char *opt, const char *s, long lo, long hi, long *v);

/**
 * A list of numbers: s is "A,B,..." (at most max); *n set.  A bad element
 * reports like rs_cli_num; more than max: "PROG: OPT: at most MAX values".
 */
int rs_cli_num_list(const char *prog, const char *opt, const char *s, double lo, double hi, double *v, int max,
                    int *n);

/**
 * names (e.g. "P,S,E") of exactly n integers given as "A,B,C", element i in
 * [lo[i], hi[i]] (e.g. timeouts in ms).  0, or -1 after
 * "PROG: OPT: expected P,S,E: integers in [lo, hi], ..., got 's'".
 */
int rs_cli_ulong_tuple(const char *prog, const char *opt, const char *names, const char *s, int n,
                       const unsigned long *lo, const unsigned long *hi, unsigned long *v);

/** One usage error line "PROG: MESSAGE (see 'PROG --help')"; returns RS_EXIT_USAGE. */
int rs_cli_usage(const char *prog, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/** Seconds of CLOCK_MONOTONIC (run times). */
double rs_cli_now_s(void);

#endif /* RS_CLI_H */
