/**
 * @file rs_scenario.h
 * @brief Synthetic multi-cycle engine logs (rs_log.h) of named operating scenarios and sensor
 *        faults, for the transient reference and the ECU: `ringsim log` (docs/LOGS.md has every
 *        scenario with its numbers).
 *
 * Every log is continuous in time: cycle c runs from speed n_c to n_{c+1} linearly in time, so
 * it lasts T_c = 240 / (n_c + n_{c+1}) s (720 deg at the mean speed), and a sample at crank
 * offset phi into the cycle is at t = 2 (phi/6) / (n_c + sqrt(n_c^2 + a phi/3)), a = (n_{c+1} -
 * n_c) / T_c (the root of 6 (n_c t + a t^2 / 2) = phi), at speed n_c + a t.  The pressure of a
 * cycle is rs_trace_synth_q at the cycle's load, charge-air load and mean speed, with the
 * full-load heat release calibrated once (rs_trace_calibrate); cycles that repeat the previous
 * one's operating point reuse its trace.  Sensor faults act on the logged reading only.
 *
 * Ownership: the log is the caller's (rs_log_free).  Reentrant, no state between calls.
 */
#ifndef RS_SCENARIO_H
#define RS_SCENARIO_H

#include <stdint.h>

#include "rs_config.h"
#include "rs_log.h"

typedef enum {
    RS_SCN_STEADY = 0,
    RS_SCN_WARMUP,
    RS_SCN_RAMP,
    RS_SCN_LOADSTEP,
    RS_SCN_MISFIRE,
    RS_SCN_NOISE,
    RS_SCN_IDLE,
    RS_SCN_OVERSPEED,
    RS_SCN_OVERLOAD,
    RS_SCN_DEAD,
    RS_SCN_FROZEN,
    RS_SCN_GAIN2,
    RS_SCN_TDC10,
    RS_SCN_CRANKJUMP,
    RS_SCN_NANRUN,
    RS_SCN_COUNT
} rs_scn_kind_t;

/** The scenario names in enum order, '|'-separated ("steady|warmup|...": the CLI's choices). */
#define RS_SCN_NAMES \
    "steady|warmup|ramp|loadstep|misfire|noise|idle|overspeed|overload|dead|frozen|gain2|tdc10|crankjump|nanrun"

/* The numbers of the scenarios (docs/LOGS.md). */
#define RS_SCN_PART_LOAD 0.5          /**< warmup, loadstep before the step */
#define RS_SCN_IDLE_RPM 500.0         /**< idle speed */
#define RS_SCN_IDLE_LOAD 0.1          /**< idle load */
#define RS_SCN_RAMP_RPM0 700.0        /**< ramp start speed */
#define RS_SCN_RAMP_RPM1 1050.0       /**< ramp end speed */
#define RS_SCN_OVERSPEED_FRAC 1.10    /**< overspeed: of [engine] speed_rpm */
#define RS_SCN_OVERLOAD_PEAK_PA 16e6  /**< overload: the peak pressure the load is bisected to */
#define RS_SCN_T_COLD_K 313.15        /**< warmup: oil and coolant at the start, 40 C */
#define RS_SCN_WARMUP_TAU_REAL_S 300.0 /**< warmup: time constant of a real warm-up (~95 % in 15 min) */
#define RS_SCN_NOISE_FRAC 0.02        /**< noise: default sd as a fraction of the reading */
#define RS_SCN_NOISE_DRIFT_PA 50e3    /**< noise: the offset at the end of the log (linear from 0) */
#define RS_SCN_CRANKJUMP_DEG 30.0     /**< crankjump: the skip */
#define RS_SCN_CRANKJUMP_AT_DEG 180.0 /**< crankjump: the true crank angle where it skips */
#define RS_SCN_TDC_OFF_DEG 10.0       /**< tdc10: logged = true + this */
#define RS_SCN_NANRUN_DEG 20.0        /**< nanrun: the NaN run, centred on the cycle's peak */
#define RS_SCN_MAX_CYCLES 100000      /**< most cycles of a generated log */

/** What to generate. */
typedef struct {
    rs_scn_kind_t kind;
    int cycles;          /**< >= 1 (sensor faults and loadstep / misfire: >= 4) */
    uint64_t seed;       /**< noise PRNG seed (splitmix64, rs_util.h) */
    double step_deg;     /**< sample spacing, a divisor of 720 in (0, 10] */
    double noise_frac;   /**< noise: sd / reading (>= 0); used when noise_abs_pa is 0 */
    double noise_abs_pa; /**< noise: absolute sd [Pa] (> 0: replaces noise_frac) */
    double q_full_j;     /**< > 0: the full-load heat release to use (rs_trace_calibrate of the same
                              engine: many logs, one calibration); 0: calibrated here */
    double steady_rpm;   /**< steady only: the speed [rpm] (0: [engine] speed_rpm), 0 or in [50, 5000] */
    double steady_load;  /**< steady only: heat release and charge-air load (0: full load, 1), 0 or in
                              (0, RS_TRACE_SYNTH_MAX_LOAD] */
} rs_scn_opts_t;

/** Defaults: steady (rated speed, full load), 20 cycles, seed 1, 1 deg, 2 % noise, calibrated here. */
void rs_scenario_defaults(rs_scn_opts_t *o);

/** Figures of a generated log (for the summary line and the tests). */
typedef struct {
    double duration_s;     /**< time of the last sample */
    double q_full_j;       /**< calibrated full-load heat release [J] */
    double load_used;      /**< overload: the bisected load; else the scenario's (final) load */
    double p_max_pa;       /**< highest peak of the synthesized (true) cycles [Pa] */
    double p_motored_pa;   /**< misfire: the motored cycle's peak [Pa] (0 otherwise) */
    double p_frozen_pa;    /**< frozen: the stuck reading [Pa] (0 otherwise) */
    double warmup_tau_s;   /**< warmup: the log's time constant [s] (0 otherwise) */
    double warmup_compress; /**< warmup: RS_SCN_WARMUP_TAU_REAL_S / warmup_tau_s */
    int fault_c0, fault_c1; /**< cycles [c0, c1) of the fault / event (misfire, loadstep: c0 = the cycle) */
    int synth_calls;       /**< rs_trace_synth_q calls (the cache's effect) */
} rs_scn_info_t;

/** The kind named name (RS_SCN_NAMES): RS_OK, or RS_E_VALUE with "unknown scenario ...". */
rs_status_t rs_scenario_kind(const char *name, rs_scn_kind_t *kind, rs_err_t *err);
/** The name of kind ("?" when out of range). */
const char *rs_scenario_name(rs_scn_kind_t kind);

/**
 * Generate the log of o for cfg's engine into log (src RS_LOG_CSV, temperature arrays always
 * present, cycles split as rs_log_parse would split the CSV) and info (may be NULL).  Errors:
 * RS_E_VALUE (options out of range, "scenario NAME: ..."), RS_E_SOLVER / RS_E_VALUE from the
 * calibration, RS_E_MEM.
 */
rs_status_t rs_scenario_log(const rs_config_t *cfg, const rs_scn_opts_t *o, rs_log_t *log, rs_scn_info_t *info,
                            rs_err_t *err);

#endif /* RS_SCENARIO_H */
