/**
 * @file rs_trace.h
 * @brief Cylinder-pressure trace: CSV reader, periodic interpolation, and a
 *        synthetic generator for the configured engine.
 *
 * Crank angle convention: firing TDC at 360 deg, one cycle = 0..720 deg.
 *
 * CSV format: first non-comment line is the header `crank_deg,p_cyl_pa` or
 * `crank_deg,p_cyl_pa,speed_rpm`; then one sample per line.  Lines starting
 * with `#` and blank lines are ignored.  crank_deg must lie in [0, 720] and
 * increase strictly; any spacing (>= 2 samples).  A sample at 720 deg is
 * accepted only if it repeats the pressure at 0 deg (it is then dropped).
 * p_cyl_pa is absolute pressure, 0 < p < 1e9.  speed_rpm, when present,
 * must be the same on every line.  Errors: one line `FILE:LINE: ...`.
 *
 * Interpolation is linear in crank angle and periodic over 720 deg (the
 * last sample connects to the first + 720): monotone, no overshoot.
 *
 * Ownership: rs_trace_t owns its two arrays (malloc); free with
 * rs_trace_free().
 */
#ifndef RS_TRACE_H
#define RS_TRACE_H

#include <stdio.h>

#include "rs_config.h"

#define RS_TRACE_MAX_SAMPLES 1000000

typedef struct {
    size_t n;           /**< samples */
    double *crank_deg;  /**< [n], strictly increasing in [0, 720) */
    double *p_pa;       /**< [n], absolute cylinder pressure */
    int has_speed;      /**< 1 when the file gave speed_rpm */
    double speed_rpm;   /**< engine speed of the trace (0 if not given) */
} rs_trace_t;

/** Result figures of the synthetic generator. */
typedef struct {
    double q_full_j;        /**< heat release per cycle at full load, calibrated [J] */
    double q_j;             /**< heat release per cycle of this trace [J] */
    double p_max_pa;        /**< peak pressure [Pa] */
    double p_max_deg;       /**< crank angle of the peak [deg] */
    double imep_pa;         /**< gross + pumping indicated mean effective pressure [Pa] */
    double p_intake_pa;     /**< charge-air pressure used [Pa] */
    double p_exhaust_pa;    /**< exhaust back pressure used [Pa] */
} rs_synth_info_t;

/** Read a CSV trace file.  On error tr is left empty and err holds one line. */
rs_status_t rs_trace_load(const char *path, rs_trace_t *tr, rs_err_t *err);
/** rs_trace_load with p_cyl_pa also at most p_max_pa (why != NULL): a sample above it is refused
 *  at its line, "FILE:LINE: field 'p_cyl_pa': expected a number in (0, P] Pa (WHY), got '...'"; why
 *  says what the bound is (e.g. a frame's range).  why NULL: exactly rs_trace_load. */
rs_status_t rs_trace_load_max(const char *path, double p_max_pa, const char *why, rs_trace_t *tr,
                              rs_err_t *err);
/** Same as rs_trace_load, from text (name used in messages). */
rs_status_t rs_trace_parse(const char *name, const char *text, rs_trace_t *tr, rs_err_t *err);
/** Release the arrays; tr becomes empty.  NULL-safe. */
void rs_trace_free(rs_trace_t *tr);

/** The widest gap a trace used as one periodic cycle may have [deg] (the synthetic trace's
 *  coarsest step): a wider one would be interpolated across, silently. */
#define RS_TRACE_CYCLE_MAX_GAP_DEG 10.0
/** The lowest absolute cylinder pressure a cycle trace may hold [Pa]: 0.1 bar, well below any
 *  intake stroke; a trace written in bar (1..200) or MPa (0.1..20) falls below it. */
#define RS_TRACE_CYCLE_P_MIN_PA 1.0e4

/**
 * Check that tr can stand for one whole periodic cycle: no gap between neighbouring samples,
 * the wrap from the last sample to the first + 720 deg included, wider than
 * RS_TRACE_CYCLE_MAX_GAP_DEG (so at least 72 samples), and no pressure below
 * RS_TRACE_CYCLE_P_MIN_PA (a trace in bar or MPa).  RS_OK, or RS_E_VALUE with a line
 * "NAME: ..." naming the widest gap or the lowest pressure.
 */
rs_status_t rs_trace_check_cycle(const rs_trace_t *tr, const char *name, rs_err_t *err);

/** Largest relative error of the calibrated full-load peak against p_peak_pa: the bisection on
 *  the heat release stops at 1e-9 of it, so a larger error means the peak was not reached. */
#define RS_TRACE_CALIB_RTOL 1e-6

/** Periodic linear interpolation at any crank angle [deg] (reduced mod 720). */
double rs_trace_p_pa(const rs_trace_t *tr, double crank_deg);

/**
 * Synthetic trace for cfg's engine (model in docs/GAS.md):
 *  - intake at p_intake from EVC to IVC;
 *  - closed cycle IVC..EVO: first law with a polytropic exponent poly_n,
 *    dp/dth = -n p/V dV/dth + (n-1)/V dQ/dth, Wiebe heat release
 *    x_b = 1 - exp(-a ((th - soc)/dur)^(m+1)), integrated by RK4 at 0.02 deg;
 *  - exhaust blowdown from EVO, p -> p_exhaust with e-folding blowdown_deg;
 *  - overlap IVO..EVC: smoothstep from the exhaust to the intake pressure.
 * The heat release per cycle at full load and cfg->speed_rpm is calibrated by
 * bisection so that the peak pressure equals cfg->p_peak_pa; a calibrated peak off
 * it by more than RS_TRACE_CALIB_RTOL (a heat release that cannot reach it) is
 * RS_E_SOLVER, "[combustion] heat-release calibration failed: ...".  Variants: the
 * heat release scales with load; the charge-air and exhaust gauge pressures
 * scale with load * (rpm / rated)^2 (turbocharger pressure rise ~ mass flow^2).
 * @param load     0 < load <= RS_TRACE_SYNTH_MAX_LOAD (fraction of full load; above 1 an overload)
 * @param rpm      > 0 (speed of this trace; stored in the result)
 * @param step_deg output spacing, 0 < step <= 10, must divide 720 within 1e-9
 */
rs_status_t rs_trace_synth(const rs_config_t *cfg, double load, double rpm, double step_deg,
                           rs_trace_t *out, rs_synth_info_t *info, rs_err_t *err);

/** Largest load of rs_trace_synth_q: the overload points above the CLI's 1.2 (a peak of
 *  16 MPa on the study engine needs more). */
#define RS_TRACE_SYNTH_MAX_LOAD 2.0

/** The first step of rs_trace_synth alone: the full-load heat release per cycle [J] that gives
 *  cfg->p_peak_pa at [engine] speed_rpm (bisection, RS_TRACE_CALIB_RTOL), with its errors.  It is
 *  the costly part (~60 closed-cycle integrations): a log of many cycles calls it once and passes
 *  the result to rs_trace_synth_q. */
rs_status_t rs_trace_calibrate(const rs_config_t *cfg, double *q_full_j, rs_err_t *err);

/**
 * rs_trace_synth with the calibration given (q_full_j > 0 from rs_trace_calibrate; info->q_full_j
 * is it) and the charge air apart from the heat release: the heat release is q_full_j * load,
 * load in [0, RS_TRACE_SYNTH_MAX_LOAD], load 0 = a motored cycle (no combustion: a misfire, whose
 * peak is the compression peak); the charge-air and exhaust gauge pressures scale with
 * boost_load * (rpm / rated)^2, boost_load in [0, RS_TRACE_SYNTH_MAX_LOAD] (rs_trace_synth:
 * boost_load = load; a misfiring cylinder keeps the turbocharger's boost of the running load).
 * rs_trace_synth(cfg, L, ...) is rs_trace_calibrate then rs_trace_synth_q(cfg, q, L, L, ...),
 * sample for sample.  Same step and rpm bounds as rs_trace_synth.
 */
rs_status_t rs_trace_synth_q(const rs_config_t *cfg, double q_full_j, double load, double boost_load, double rpm,
                             double step_deg, rs_trace_t *out, rs_synth_info_t *info, rs_err_t *err);

/** Indicated mean effective pressure of one whole cycle tr (gross + pumping): the closed integral
 *  of p dV over the samples (trapezoid, the wrap included) / the displacement [Pa]. */
double rs_trace_imep_pa(const rs_config_t *cfg, const rs_trace_t *tr);

/** Write tr as CSV with header crank_deg,p_cyl_pa[,speed_rpm]; returns RS_E_IO on error. */
rs_status_t rs_trace_write(FILE *f, const rs_trace_t *tr);

#endif /* RS_TRACE_H */
