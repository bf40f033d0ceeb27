/**
 * @file rs_pipeline.h
 * @brief Reference-solver set-up shared by the ringsim verbs that need the
 *        engine, its cylinder pressure and the periodic gas solution
 *        (cycle, wear, compare): load the configuration, read or
 *        synthesise the trace, run the gas network to periodic steady state.
 *
 * Ownership: rs_pipeline_t owns the trace and the gas result
 * (rs_pipeline_free).  No I/O but the input files: progress goes to a
 * callback (rs_progress.h; one event per gas cycle, ring -1).
 */
#ifndef RS_PIPELINE_H
#define RS_PIPELINE_H

#include "rs_config.h"
#include "rs_gas.h"
#include "rs_log.h"
#include "rs_progress.h"
#include "rs_trace.h"

typedef struct {
    rs_config_t cfg;
    rs_trace_t trace;
    int have_trace;
    rs_gas_result_t gas;
    int have_gas;
    double rpm;
    double load;          /**< synthetic trace load (NAN with a trace file) */
    rs_log_t log;         /**< rs_pipeline_run_log: the log */
    int have_log;
    size_t start_cycle;   /**< rs_pipeline_run_log: the log's cycle in trace (rs_trans_start_cycle) */
} rs_pipeline_t;

/**
 * engine: config path; trace_path: CSV or NULL (synthetic at load, rpm);
 * rpm <= 0: the trace's or the configuration's speed; progress NULL or
 * fn NULL: no reporting.
 * Returns RS_OK or an error with one line in err (a gas network that does
 * not reach a periodic state is an error too).
 */
rs_status_t rs_pipeline_run(const char *engine, const char *trace_path, double load, double rpm,
                            const rs_progress_t *progress, rs_pipeline_t *pl, rs_err_t *err);
/**
 * A multi-cycle log (rs_log.h) instead: load the configuration and the log, take the log's
 * first complete cycle as trace (rs_trans_start_cycle; rpm its mean speed) and run the gas
 * network to periodic steady state on it (the start of rs_trans_run).
 */
rs_status_t rs_pipeline_run_log(const char *engine, const char *log_path, const rs_progress_t *progress,
                                rs_pipeline_t *pl, rs_err_t *err);
void rs_pipeline_free(rs_pipeline_t *pl);

#endif
