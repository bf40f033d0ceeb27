/**
 * @file rs_log.h
 * @brief Multi-cycle engine logs: what the cylinder-pressure sensor, the crank
 *        encoder and the engine controller reported, sample by sample, over
 *        any number of cycles at varying speed, load and temperature.
 *
 * Sources (rs_log_load picks by content):
 *  - CSV with header `time_s,crank_deg,p_cyl_pa,speed_rpm[,t_oil_k,t_coolant_k]`:
 *    one sample per line, time strictly increasing, crank_deg in [0, 720)
 *    wrapping at 720 (firing TDC at 360).  p_cyl_pa, t_oil_k, t_coolant_k may be
 *    `nan` (a sensor that reported no value: kept, so the estimator sees it);
 *    time_s, crank_deg and speed_rpm must be finite.  A crank angle behind the
 *    previous one by less than 360 deg (not a wrap) is kept as logged (a
 *    faulty encoder).  Lines starting with `#` and blank lines are ignored.
 *  - the one-cycle trace format of rs_trace.h (`crank_deg,p_cyl_pa[,speed_rpm]`):
 *    read as one cycle at constant speed, time from the speed (rs_log_t.periodic
 *    = 1: the file stands for a periodic cycle, the old meaning).
 *  - `candump -L` logs (can-utils: `(SEC.USEC) IFACE ID#DATA` / `ID##FDATA`) of
 *    the ringwear bus: PCYL / PCYL_FD samples (crank angle, pressure; the speed
 *    and temperatures from the latest EEC1 / ET1 before each sample), decoded
 *    with firmware/can/rw_proto; sample time = frame time (every slot of a
 *    frame at the frame's time plus its crank advance at the speed).  Other
 *    frames are skipped (counted in rs_log_t.frames_skipped).
 *
 * Cycles: a new cycle starts at the first sample whose crank angle is below
 * the previous sample's by more than 360 deg (a wrap).  theta_deg is the
 * unwrapped crank angle (crank_deg + 720 cycle), non-decreasing except where
 * the encoder went backwards.
 *
 * Errors: one line `FILE:LINE: ...` in rs_err_t.
 * Ownership: rs_log_t owns its arrays (malloc); free with rs_log_free().
 */
#ifndef RS_LOG_H
#define RS_LOG_H

#include <stddef.h>
#include <stdio.h>

#include "rs_config.h"
#include "rs_trace.h"

#define RS_LOG_MAX_SAMPLES 20000000 /**< most samples of a log (~28 000 cycles at 1 deg) */

typedef enum { RS_LOG_CSV = 0, RS_LOG_CSV_CYCLE = 1, RS_LOG_CANDUMP = 2 } rs_log_src_t;

typedef struct {
    size_t n;             /**< samples */
    double *time_s;       /**< [n] strictly increasing [s] */
    double *crank_deg;    /**< [n] as logged, [0, 720) [deg] */
    double *theta_deg;    /**< [n] unwrapped crank angle [deg] */
    double *p_pa;         /**< [n] absolute cylinder pressure [Pa]; NaN = no value */
    double *speed_rpm;    /**< [n] engine speed [rpm], > 0 */
    double *t_oil_k;      /**< [n] oil temperature [K] (NaN = no value); NULL when the log has none */
    double *t_coolant_k;  /**< [n] coolant temperature [K] (NaN = no value); NULL when the log has none */
    size_t n_cycles;      /**< cycles begun in the log (the first and last may be partial) */
    size_t *cycle_start;  /**< [n_cycles + 1] first sample of each cycle; cycle_start[n_cycles] = n */
    rs_log_src_t src;
    int periodic;         /**< 1: a one-cycle trace standing for a periodic cycle (RS_LOG_CSV_CYCLE) */
    size_t frames_skipped; /**< candump: frames not of the ringwear inputs */
} rs_log_t;

/** Read a log file (any source above).  On error log is left empty and err holds one line. */
rs_status_t rs_log_load(const char *path, rs_log_t *log, rs_err_t *err);
/** Same, from text (name used in messages). */
rs_status_t rs_log_parse(const char *name, const char *text, rs_log_t *log, rs_err_t *err);
/** Release the arrays; log becomes empty.  NULL-safe. */
void rs_log_free(rs_log_t *log);

/** The log of a one-cycle trace (periodic = 1), time from tr's speed or rpm (> 0). */
rs_status_t rs_log_from_trace(const rs_trace_t *tr, double rpm, rs_log_t *log, rs_err_t *err);

/** Write log as CSV (header with the temperature columns when the log has them); RS_E_IO on error. */
rs_status_t rs_log_write_csv(FILE *f, const rs_log_t *log);

#endif /* RS_LOG_H */
