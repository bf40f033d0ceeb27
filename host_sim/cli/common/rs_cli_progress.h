/**
 * @file rs_cli_progress.h
 * @brief What the ringsim verbs show of a solver run's progress (rs_progress.h)
 *        on stderr.
 *
 * Three modes, chosen once by rs_cli_progress_init:
 *   quiet (--quiet)        nothing;
 *   line (stderr a tty)    one line rewritten in place ('\r'): stage, percent of
 *                          the whole run, time remaining; at most 4 updates a
 *                          second; erased by rs_cli_progress_done;
 *   log (not a tty)        the verbs' plain log lines, one per gas cycle and
 *                          (if asked) per ring cycle; no '\r', no extra lines.
 * A run is split into stages (gas network, cycle, cold-start stage ...), each
 * covering a share of the whole: rs_cli_progress_stage before each solver call.
 *
 * Ownership: caller-owned, one per run; not thread-safe by itself (the solver
 * serialises its calls).
 */
#ifndef RS_CLI_PROGRESS_H
#define RS_CLI_PROGRESS_H

#include "rs_progress.h"

typedef enum { RS_CLI_PROGRESS_QUIET = 0, RS_CLI_PROGRESS_LINE = 1, RS_CLI_PROGRESS_LOG = 2 } rs_cli_progress_mode_t;

typedef struct {
    const char *prog;   /**< "ringsim wear" */
    rs_cli_progress_mode_t mode;
    int log_rings;      /**< log mode: a line per ring cycle ("ring R cycle C done") */
    const char *stage;  /**< label of the current stage */
    double base, span;  /**< the current stage covers [base, base + span] of the run */
    double t0_s, t_shown_s;
    int shown;          /**< line mode: a line is on the terminal */
    rs_progress_t cb;   /**< pass this to the solver */
} rs_cli_progress_t;

/** Mode from quiet and isatty(stderr); log_rings as above. */
void rs_cli_progress_init(rs_cli_progress_t *p, const char *prog, int quiet, int log_rings);
/** The next stage: label, and its share [base, base + span] of the run (fractions). */
void rs_cli_progress_stage(rs_cli_progress_t *p, const char *stage, double base, double span);
/** A message line on stderr that does not garble the progress line (always shown, even quiet). */
void rs_cli_progress_note(rs_cli_progress_t *p, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/** End of the run: erase the progress line. */
void rs_cli_progress_done(rs_cli_progress_t *p);

#endif /* RS_CLI_PROGRESS_H */
