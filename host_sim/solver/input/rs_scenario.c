/* Scenario logs; see rs_scenario.h and docs/LOGS.md. */
#include "rs_scenario.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_trace.h"
#include "rs_util.h"

void rs_scenario_defaults(rs_scn_opts_t *o)
{
    o->kind = RS_SCN_STEADY;
    o->cycles = 20;
    o->seed = 1u;
    o->step_deg = 1.0;
    o->noise_frac = RS_SCN_NOISE_FRAC;
    o->noise_abs_pa = 0.0;
    o->q_full_j = 0.0;
    o->steady_rpm = 0.0;
    o->steady_load = 0.0;
}

const char *rs_scenario_name(rs_scn_kind_t kind)
{
    static const char *const names[RS_SCN_COUNT] = {"steady", "warmup", "ramp",   "loadstep", "misfire",
                                                    "noise",  "idle",   "overspeed", "overload", "dead",
                                                    "frozen", "gain2",  "tdc10",  "crankjump", "nanrun"};
    return (int)kind >= 0 && kind < RS_SCN_COUNT ? names[kind] : "?";
}

rs_status_t rs_scenario_kind(const char *name, rs_scn_kind_t *kind, rs_err_t *err)
{
    int k;
    for (k = 0; k < (int)RS_SCN_COUNT; ++k) {
        if (strcmp(name, rs_scenario_name((rs_scn_kind_t)k)) == 0) {
            *kind = (rs_scn_kind_t)k;
            return RS_OK;
        }
    }
    return rs_fail(err, RS_E_VALUE, "unknown scenario '%.40s' (expected one of " RS_SCN_NAMES ")", name);
}

/* a sensor fault on the reading or the crank angle */
static int is_fault(rs_scn_kind_t k)
{
    return k >= RS_SCN_DEAD && k <= RS_SCN_NANRUN;
}

/* one cycle's operating point */
typedef struct {
    double load, boost; /* heat release and charge-air loads (rs_trace_synth_q) */
    int fault;          /* the sensor fault acts on this cycle */
} cyc_t;

/* speed at the start of cycle c (c = 0..n) */
static double speed_at(const rs_config_t *cfg, const rs_scn_opts_t *o, int c, int n)
{
    switch (o->kind) {
    case RS_SCN_STEADY:
        return o->steady_rpm > 0.0 ? o->steady_rpm : cfg->speed_rpm;
    case RS_SCN_IDLE:
        return RS_SCN_IDLE_RPM;
    case RS_SCN_OVERSPEED:
        return RS_SCN_OVERSPEED_FRAC * cfg->speed_rpm;
    case RS_SCN_RAMP:
        return RS_SCN_RAMP_RPM0 + (RS_SCN_RAMP_RPM1 - RS_SCN_RAMP_RPM0) * (double)c / (double)n;
    default:
        return cfg->speed_rpm;
    }
}

static cyc_t plan(const rs_config_t *cfg, const rs_scn_opts_t *o, int c, double rpm_mean, double overload,
                  const rs_scn_info_t *in)
{
    const rs_scn_kind_t k = o->kind;
    cyc_t y = {1.0, 1.0, 0};
    switch (k) {
    case RS_SCN_STEADY:
        if (o->steady_load > 0.0) {
            y.load = y.boost = o->steady_load;
        }
        break;
    case RS_SCN_WARMUP:
        y.load = y.boost = RS_SCN_PART_LOAD;
        break;
    case RS_SCN_RAMP: /* propeller law: power ~ n^3, so torque and the heat release per cycle ~ n^2 */
        y.load = y.boost = (rpm_mean / cfg->speed_rpm) * (rpm_mean / cfg->speed_rpm);
        break;
    case RS_SCN_LOADSTEP:
        y.load = y.boost = c < in->fault_c0 ? RS_SCN_PART_LOAD : 1.0;
        break;
    case RS_SCN_MISFIRE: /* no combustion; the turbocharger keeps the boost of the running load */
        y.load = c == in->fault_c0 ? 0.0 : 1.0;
        break;
    case RS_SCN_IDLE:
        y.load = y.boost = RS_SCN_IDLE_LOAD;
        break;
    case RS_SCN_OVERLOAD:
        y.load = y.boost = overload;
        break;
    default:
        break;
    }
    y.fault = is_fault(k) && c >= in->fault_c0 && c < in->fault_c1;
    return y;
}

/* overload: the load whose peak at rated speed is RS_SCN_OVERLOAD_PEAK_PA (bisection on the peak,
 * which rises monotonically with the load: more heat release and more charge air) */
static rs_status_t overload_load(const rs_config_t *cfg, double q, double step, double *load, int *calls,
                                 rs_err_t *err)
{
    double lo = 1.0;
    double hi = RS_TRACE_SYNTH_MAX_LOAD;
    int it;
    for (it = 0; it < 60 && hi - lo > 1e-10; ++it) {
        rs_trace_t tr;
        rs_synth_info_t si;
        const double mid = 0.5 * (lo + hi);
        rs_status_t st = rs_trace_synth_q(cfg, q, mid, mid, cfg->speed_rpm, step, &tr, &si, err);
        ++*calls;
        if (st != RS_OK) {
            return st;
        }
        rs_trace_free(&tr);
        if (it == 0 && cfg->p_peak_pa >= RS_SCN_OVERLOAD_PEAK_PA) {
            return rs_fail(err, RS_E_VALUE, "scenario overload: [combustion] p_peak_pa %.6g Pa is not below %.6g Pa",
                           cfg->p_peak_pa, RS_SCN_OVERLOAD_PEAK_PA);
        }
        if (si.p_max_pa > RS_SCN_OVERLOAD_PEAK_PA) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    if (!(hi < RS_TRACE_SYNTH_MAX_LOAD)) {
        return rs_fail(err, RS_E_VALUE, "scenario overload: a peak of %.6g Pa needs a load above %g",
                       RS_SCN_OVERLOAD_PEAK_PA, RS_TRACE_SYNTH_MAX_LOAD);
    }
    *load = 0.5 * (lo + hi);
    return RS_OK;
}

static rs_status_t check(const rs_scn_opts_t *o, rs_err_t *err)
{
    const char *nm = rs_scenario_name(o->kind);
    const int need4 = is_fault(o->kind) || o->kind == RS_SCN_LOADSTEP || o->kind == RS_SCN_MISFIRE;
    double spc = 720.0 / o->step_deg;
    if ((int)o->kind < 0 || o->kind >= RS_SCN_COUNT) {
        return rs_fail(err, RS_E_ARG, "scenario: unknown kind %d", (int)o->kind);
    }
    if (o->cycles < (need4 ? 4 : 1) || o->cycles > RS_SCN_MAX_CYCLES) {
        return rs_fail(err, RS_E_VALUE, "scenario %s: --cycles: expected an integer in [%d, %d], got %d", nm,
                       need4 ? 4 : 1, RS_SCN_MAX_CYCLES, o->cycles);
    }
    if (!(o->step_deg > 0.0 && o->step_deg <= 10.0) || fabs(spc - floor(spc + 0.5)) > 1e-9) {
        return rs_fail(err, RS_E_VALUE, "scenario %s: --step: expected a divisor of 720 in (0, 10], got %.6g", nm,
                       o->step_deg);
    }
    if ((double)o->cycles * floor(spc + 0.5) > (double)RS_LOG_MAX_SAMPLES) {
        return rs_fail(err, RS_E_VALUE, "scenario %s: %d cycles of %.0f samples exceed %d samples", nm, o->cycles,
                       floor(spc + 0.5), RS_LOG_MAX_SAMPLES);
    }
    if (!(o->noise_frac >= 0.0 && o->noise_frac <= 1.0) || !(o->noise_abs_pa >= 0.0 && o->noise_abs_pa <= 1e7)) {
        return rs_fail(err, RS_E_VALUE, "scenario %s: --noise in [0, 1], --noise-abs-pa in [0, 1e7], got %.6g, %.6g",
                       nm, o->noise_frac, o->noise_abs_pa);
    }
    if ((o->steady_rpm != 0.0 || o->steady_load != 0.0) && o->kind != RS_SCN_STEADY) {
        return rs_fail(err, RS_E_VALUE, "scenario %s: --rpm and --load set the steady scenario's point only", nm);
    }
    if (!(o->steady_rpm == 0.0 || (o->steady_rpm >= 50.0 && o->steady_rpm <= 5000.0)) ||
        !(o->steady_load == 0.0 || (o->steady_load > 0.0 && o->steady_load <= RS_TRACE_SYNTH_MAX_LOAD))) {
        return rs_fail(err, RS_E_VALUE, "scenario %s: --rpm 0 or in [50, 5000], --load 0 or in (0, %g], got %.6g, %.6g",
                       nm, RS_TRACE_SYNTH_MAX_LOAD, o->steady_rpm, o->steady_load);
    }
    return RS_OK;
}

static rs_status_t alloc_log(rs_log_t *l, size_t n)
{
    l->time_s = (double *)malloc(n * sizeof(double));
    l->crank_deg = (double *)malloc(n * sizeof(double));
    l->p_pa = (double *)malloc(n * sizeof(double));
    l->speed_rpm = (double *)malloc(n * sizeof(double));
    l->t_oil_k = (double *)malloc(n * sizeof(double));
    l->t_coolant_k = (double *)malloc(n * sizeof(double));
    return l->time_s == NULL || l->crank_deg == NULL || l->p_pa == NULL || l->speed_rpm == NULL ||
                   l->t_oil_k == NULL || l->t_coolant_k == NULL
               ? RS_E_MEM
               : RS_OK;
}

/* the logged reading and crank angle of one sample under the fault of cycle y */
static void apply_fault(rs_scn_kind_t k, const cyc_t *y, double phi_deg, double p_max_deg, double p_charge_pa,
                        double *p_pa, double *crank_deg)
{
    if (!y->fault) {
        return;
    }
    switch (k) {
    case RS_SCN_DEAD:
        *p_pa = 0.0;
        break;
    case RS_SCN_FROZEN:
        *p_pa = p_charge_pa;
        break;
    case RS_SCN_GAIN2:
        *p_pa *= 2.0;
        break;
    case RS_SCN_TDC10:
        *crank_deg = fmod(phi_deg + RS_SCN_TDC_OFF_DEG, 720.0);
        break;
    case RS_SCN_CRANKJUMP:
        if (phi_deg >= RS_SCN_CRANKJUMP_AT_DEG) {
            *crank_deg = fmod(phi_deg + RS_SCN_CRANKJUMP_DEG, 720.0);
        }
        break;
    case RS_SCN_NANRUN:
        if (fabs(phi_deg - p_max_deg) < 0.5 * RS_SCN_NANRUN_DEG) {
            *p_pa = NAN;
        }
        break;
    default:
        break;
    }
}

rs_status_t rs_scenario_log(const rs_config_t *cfg, const rs_scn_opts_t *o, rs_log_t *log, rs_scn_info_t *info,
                            rs_err_t *err)
{
    rs_scn_info_t in;
    rs_trace_t tr;
    rs_synth_info_t si;
    cyc_t prev = {-1.0, -1.0, 0};
    double prev_rpm = -1.0;
    double overload = 1.0;
    double t0 = 0.0;
    double t_last;
    size_t spc;
    size_t i = 0;
    int c;
    uint64_t rng;
    rs_status_t st;
    if (cfg == NULL || o == NULL || log == NULL || err == NULL) {
        return RS_E_ARG;
    }
    memset(log, 0, sizeof *log);
    memset(&in, 0, sizeof in);
    memset(&tr, 0, sizeof tr);
    memset(&si, 0, sizeof si);
    if ((st = check(o, err)) != RS_OK) {
        return st;
    }
    spc = (size_t)floor(720.0 / o->step_deg + 0.5);
    rng = o->seed;
    if (o->kind == RS_SCN_MISFIRE) {
        in.fault_c0 = o->cycles / 2;
        in.fault_c1 = in.fault_c0 + 1;
    } else if (o->kind == RS_SCN_LOADSTEP) {
        in.fault_c0 = o->cycles / 4;
        in.fault_c1 = o->cycles;
    } else if (o->kind == RS_SCN_CRANKJUMP || o->kind == RS_SCN_NANRUN) {
        in.fault_c0 = o->cycles / 4;
        in.fault_c1 = in.fault_c0 + 1;
    } else if (is_fault(o->kind)) {
        in.fault_c0 = o->cycles / 4;
        in.fault_c1 = 3 * o->cycles / 4;
    }
    in.q_full_j = o->q_full_j;
    if (!(o->q_full_j > 0.0) && (st = rs_trace_calibrate(cfg, &in.q_full_j, err)) != RS_OK) {
        return st;
    }
    if (o->kind == RS_SCN_OVERLOAD &&
        (st = overload_load(cfg, in.q_full_j, o->step_deg, &overload, &in.synth_calls, err)) != RS_OK) {
        return st;
    }
    /* the time of the last sample, for the drift and the warm-up's time constant */
    t_last = 0.0;
    for (c = 0; c < o->cycles; ++c) {
        const double n0 = speed_at(cfg, o, c, o->cycles);
        const double n1 = speed_at(cfg, o, c + 1, o->cycles);
        const double tc = 240.0 / (n0 + n1);
        const double a = (n1 - n0) / tc;
        const double phi = 720.0 - o->step_deg;
        t_last = c + 1 < o->cycles ? t_last + tc : t_last + 2.0 * (phi / 6.0) / (n0 + sqrt(n0 * n0 + a * phi / 3.0));
    }
    if (o->kind == RS_SCN_WARMUP) {
        in.warmup_tau_s = t_last / 3.0; /* 95 % of the rise by the end of the log */
        in.warmup_compress = RS_SCN_WARMUP_TAU_REAL_S / in.warmup_tau_s;
    }
    if (alloc_log(log, (size_t)o->cycles * spc) != RS_OK) {
        rs_log_free(log);
        return rs_fail(err, RS_E_MEM, "scenario %s: out of memory", rs_scenario_name(o->kind));
    }
    for (c = 0; c < o->cycles; ++c) {
        const double n0 = speed_at(cfg, o, c, o->cycles);
        const double n1 = speed_at(cfg, o, c + 1, o->cycles);
        const double tc = 240.0 / (n0 + n1);
        const double a = (n1 - n0) / tc;
        const double rpm_mean = 0.5 * (n0 + n1);
        const cyc_t y = plan(cfg, o, c, rpm_mean, overload, &in);
        size_t k;
        if (tr.p_pa == NULL || y.load != prev.load || y.boost != prev.boost || rpm_mean != prev_rpm) {
            rs_trace_free(&tr);
            st = rs_trace_synth_q(cfg, in.q_full_j, y.load, y.boost, rpm_mean, o->step_deg, &tr, &si, err);
            in.synth_calls++;
            if (st != RS_OK) {
                rs_trace_free(&tr);
                rs_log_free(log);
                return st;
            }
            prev = y;
            prev_rpm = rpm_mean;
            if (si.p_max_pa > in.p_max_pa) {
                in.p_max_pa = si.p_max_pa;
            }
            if (y.load == 0.0) {
                in.p_motored_pa = si.p_max_pa;
            }
        }
        if (y.fault && o->kind == RS_SCN_FROZEN) {
            in.p_frozen_pa = si.p_intake_pa;
        }
        for (k = 0; k < spc; ++k, ++i) {
            const double phi = o->step_deg * (double)k;
            const double dt = 2.0 * (phi / 6.0) / (n0 + sqrt(n0 * n0 + a * phi / 3.0));
            const double t = t0 + dt;
            double p = tr.p_pa[k];
            double crank = phi;
            log->time_s[i] = t;
            log->speed_rpm[i] = n0 + a * dt;
            if (o->kind == RS_SCN_NOISE) {
                const double g = rs_rand_normal(&rng);
                p += (o->noise_abs_pa > 0.0 ? o->noise_abs_pa : o->noise_frac * p) * g;
                p += RS_SCN_NOISE_DRIFT_PA * (t_last > 0.0 ? t / t_last : 0.0);
            }
            apply_fault(o->kind, &y, phi, si.p_max_deg, si.p_intake_pa, &p, &crank);
            log->p_pa[i] = p;
            log->crank_deg[i] = crank;
            if (o->kind == RS_SCN_WARMUP) {
                const double rise = 1.0 - exp(-t / in.warmup_tau_s);
                log->t_oil_k[i] = RS_SCN_T_COLD_K + (cfg->lh_t_oil_rated_k - RS_SCN_T_COLD_K) * rise;
                log->t_coolant_k[i] = RS_SCN_T_COLD_K + (cfg->lh_t_coolant_rated_k - RS_SCN_T_COLD_K) * rise;
            } else {
                log->t_oil_k[i] = cfg->lh_t_oil_rated_k;
                log->t_coolant_k[i] = cfg->lh_t_coolant_rated_k;
            }
        }
        t0 += tc;
        in.load_used = y.load;
    }
    rs_trace_free(&tr);
    log->n = i;
    log->src = RS_LOG_CSV;
    if (log->n == 0) { /* not reached: check() asks for a cycle of samples at least */
        rs_log_free(log);
        return rs_fail(err, RS_E_ARG, "scenario: no samples");
    }
    if (o->kind == RS_SCN_OVERLOAD) {
        in.load_used = overload;
    }
    in.duration_s = log->time_s[log->n - 1];
    if ((st = rs_log_index(log, err)) != RS_OK) {
        rs_log_free(log);
        return st;
    }
    if (info != NULL) {
        *info = in;
    }
    return RS_OK;
}
