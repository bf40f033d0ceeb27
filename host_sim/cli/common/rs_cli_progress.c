/* Progress of the ringsim verbs on stderr.  See rs_cli_progress.h. */
#include "rs_cli_progress.h"

#include <stdarg.h>
#include <stdio.h>
#include <unistd.h>

#include "rs_cli.h"

#define PROGRESS_MIN_INTERVAL_S 0.25

static void erase(rs_cli_progress_t *p)
{
    if (p->shown) {
        fputs("\r\033[K", stderr);
        p->shown = 0;
    }
}

static void draw(rs_cli_progress_t *p, double f)
{
    const double t = rs_cli_now_s();
    const double el = t - p->t0_s;
    char left[32];
    if (f < 1.0 && p->shown && t - p->t_shown_s < PROGRESS_MIN_INTERVAL_S) {
        return;
    }
    p->t_shown_s = t;
    if (f > 0.01 && f < 1.0) {
        const long s = (long)(el * (1.0 - f) / f + 0.5);
        snprintf(left, sizeof left, "%ld:%02ld left", s / 60, s % 60);
    } else {
        snprintf(left, sizeof left, "%s", f >= 1.0 ? "done" : "--:-- left");
    }
    fprintf(stderr, "\r%s: %s %3.0f %%, %s\033[K", p->prog, p->stage != NULL ? p->stage : "", 100.0 * f, left);
    fflush(stderr);
    p->shown = 1;
}

static void on_event(void *ctx, const rs_progress_ev_t *ev)
{
    rs_cli_progress_t *p = (rs_cli_progress_t *)ctx;
    if (p->mode == RS_CLI_PROGRESS_LINE) {
        draw(p, p->base + p->span * ev->frac);
    } else if (p->mode == RS_CLI_PROGRESS_LOG && ev->cycle >= 0) {
        if (ev->ring < 0) {
            fprintf(stderr, "ringsim gas: cycle %d: periodic change %.3e\n", ev->cycle, ev->change);
        } else if (p->log_rings) {
            fprintf(stderr, "ringsim cycle: ring %d cycle %d done%s\n", ev->ring + 1, ev->cycle + 1,
                    ev->cycle > 0 ? "" : " (settling)");
        }
    }
}

void rs_cli_progress_init(rs_cli_progress_t *p, const char *prog, int quiet, int log_rings)
{
    p->prog = prog;
    p->mode = quiet ? RS_CLI_PROGRESS_QUIET : (isatty(STDERR_FILENO) ? RS_CLI_PROGRESS_LINE : RS_CLI_PROGRESS_LOG);
    p->log_rings = log_rings;
    p->stage = NULL;
    p->base = 0.0;
    p->span = 1.0;
    p->t0_s = rs_cli_now_s();
    p->t_shown_s = p->t0_s;
    p->shown = 0;
    p->cb.fn = p->mode == RS_CLI_PROGRESS_QUIET ? NULL : on_event;
    p->cb.ctx = p;
}

void rs_cli_progress_stage(rs_cli_progress_t *p, const char *stage, double base, double span)
{
    p->stage = stage;
    p->base = base;
    p->span = span;
    if (p->mode == RS_CLI_PROGRESS_LINE) {
        p->t_shown_s = 0.0; /* a new stage is shown at once */
        draw(p, base);
    }
}

void rs_cli_progress_note(rs_cli_progress_t *p, const char *fmt, ...)
{
    va_list ap;
    erase(p);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

void rs_cli_progress_done(rs_cli_progress_t *p)
{
    erase(p);
    fflush(stderr);
}
