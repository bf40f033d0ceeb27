/**
 * @file rs_progress.h
 * @brief Progress of a long solver run, reported through a callback: the
 *        solver does no I/O; the program decides what (if anything) to show.
 *
 * The solver calls fn at bounded intervals: at most ~50 times per ring and
 * cycle in rs_cycle_run, once per cycle in the gas network, and at the end
 * of every cycle.  Calls are serialised (never two at once, even when the
 * rings run in parallel) and are made on whichever thread did the work, so
 * fn must not call back into the solver.  fn NULL: no reporting.
 */
#ifndef RS_PROGRESS_H
#define RS_PROGRESS_H

/** One progress event. */
typedef struct {
    double frac;   /**< estimated fraction of this solver run done, 0..1 */
    int ring;      /**< ring of the event (0-based), -1 for the gas network */
    int cycle;     /**< cycle that has just ended (0-based), -1 for an update within a cycle */
    double change; /**< periodic change of that cycle (relative; 0 for the first cycle of a ring) */
} rs_progress_ev_t;

/** The callback and its context (owned by the caller, alive for the run). */
typedef struct {
    void (*fn)(void *ctx, const rs_progress_ev_t *ev);
    void *ctx;
} rs_progress_t;

#endif /* RS_PROGRESS_H */
