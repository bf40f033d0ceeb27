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
 *    = 1: the file stands for a periodic cycle, the old meaning); a trace without
 *    speed_rpm is an error here (rs_log_from_trace takes the speed as an argument).
 *  - `candump -L` logs (can-utils: `(SEC.USEC) IFACE ID#DATA` / `ID##FDATA`) of
 *    the ringwear bus (line syntax: rs_candump.h): PCYL / PCYL_FD samples (crank
 *    angle, pressure; the speed and temperatures from the latest EEC1 / ET1
 *    before each sample), decoded with firmware/can/rw_proto; sample time = frame
 *    time for the frame's last sample, earlier slots earlier by their crank
 *    advance at the speed (a frame leaves when its last sample is taken, as
 *    host_sim/bus/rs_engine_bus sends it); times are the log's (absolute).  A
 *    receive time bounds the sample times from above, and so does a later frame's
 *    (less the crank advance at the speed, across at most 90 deg): every frame
 *    takes the earliest bound, which undoes the receive jitter of a real-time
 *    recording (frames moved by more than 2 us: rs_log_t.frames_late).
 *    A slot "not available" (raw > 0xFAFF) is a NaN sample when a later slot
 *    of the frame is available or its angle lies before the next pressure
 *    frame's first one; otherwise it is the padding of a short frame and
 *    dropped.  Samples before the first valid EEC1 speed (or after one saying
 *    "not available") are dropped, counted in rs_log_t.samples_skipped; an
 *    EEC1 of 0 rpm is an error.  A ringwear frame that does not decode (length,
 *    E2E CRC) is an error.  Frames of other PGNs or source addresses, remote and
 *    error frames are skipped (counted in rs_log_t.frames_skipped).  Temperature
 *    arrays exist once an ET1 was seen (NaN before it).
 *
 * Cycles: a new cycle starts at the first sample whose crank angle is below
 * the previous sample's by more than 360 deg (a wrap).  theta_deg is the
 * unwrapped crank angle (crank_deg + 720 cycle), non-decreasing except where
 * the encoder went backwards.
 *
 * CSV bounds: p_cyl_pa |p| < 1e9 Pa or nan (a dead sensor's 0 Pa is a value),
 * speed_rpm in (0, 20000], t_oil_k / t_coolant_k in [150, 1000] K or nan (a value
 * in Celsius falls below), lines shorter than 512 characters.
 *
 * Errors: one line `FILE:LINE: ...` in rs_err_t (truncated line, bad number,
 * time not increasing, crank outside [0, 720), speed <= 0, too many samples,
 * empty file, undecodable frame).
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
    size_t samples_skipped; /**< candump: pressure samples dropped for want of a valid EEC1 speed */
    size_t frames_late;   /**< candump: pressure frames moved earlier to a later frame's bound (received late) */
} rs_log_t;

/** Read a log file (any source above).  On error log is left empty and err holds one line. */
rs_status_t rs_log_load(const char *path, rs_log_t *log, rs_err_t *err);
/** Same, from text (name used in messages). */
rs_status_t rs_log_parse(const char *name, const char *text, rs_log_t *log, rs_err_t *err);
/** rs_log_parse with at most max_samples samples (0 or above RS_LOG_MAX_SAMPLES: RS_LOG_MAX_SAMPLES). */
rs_status_t rs_log_parse_max(const char *name, const char *text, size_t max_samples, rs_log_t *log, rs_err_t *err);
/** Whether path holds a multi-cycle log (*multi = 1: time stamps, or candump) or a one-cycle trace
 *  (*multi = 0: the periodic meaning); RS_OK, or the error of rs_log_load. */
rs_status_t rs_log_probe(const char *path, int *multi, rs_err_t *err);
/** Release the arrays; log becomes empty.  NULL-safe. */
void rs_log_free(rs_log_t *log);

/** The log of a one-cycle trace (periodic = 1, src RS_LOG_CSV_CYCLE, no temperatures): time_s =
 *  (crank - first crank) / (6 rpm), at rpm when rpm > 0, else at tr's speed_rpm (an error when
 *  it has none). */
rs_status_t rs_log_from_trace(const rs_trace_t *tr, double rpm, rs_log_t *log, rs_err_t *err);

/** A multi-cycle log of n_cyc copies of a one-cycle trace (crank in [0, 720)): cycle c at speed
 *  rpm_cyc[c] (NULL: tr's speed_rpm), starting at the end of cycle c - 1 (720 deg at its speed;
 *  cycle 0 at 0 s), its samples at (crank - first crank) / (6 rpm_cyc[c]) after that; coolant and
 *  oil temperatures t_coolant_k[c], t_oil_k[c] of each cycle (both NULL: no temperature columns).
 *  src RS_LOG_CSV, periodic 0, cycles indexed.  Errors: RS_E_ARG, RS_E_VALUE (n_cyc < 1, a speed,
 *  crank or more than RS_LOG_MAX_SAMPLES samples, as rs_log_parse), RS_E_MEM; log empty then. */
rs_status_t rs_log_tile(const rs_trace_t *tr, int n_cyc, const double *rpm_cyc, const double *t_coolant_k,
                        const double *t_oil_k, rs_log_t *log, rs_err_t *err);

/** theta_deg and the cycles (n_cycles, cycle_start) of a log whose other arrays are set (a log
 *  built in memory, e.g. rs_scenario.h), replacing any there: RS_OK or RS_E_MEM. */
rs_status_t rs_log_index(rs_log_t *log, rs_err_t *err);

/** Write log as CSV (header with the temperature columns when the log has them; time_s %.9f,
 *  crank_deg %.6f, p_cyl_pa and speed_rpm %.9g, temperatures %.6f, NaN as `nan`); RS_E_IO on
 *  error.  rs_log_parse reads it back to these digits, and a second write is byte-identical. */
rs_status_t rs_log_write_csv(FILE *f, const rs_log_t *log);

#endif /* RS_LOG_H */
