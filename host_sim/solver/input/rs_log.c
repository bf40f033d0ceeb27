/* Multi-cycle engine logs; see rs_log.h. */
#include "rs_log.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "rs_candump.h"
#include "rs_util.h"
#include "rw_proto.h"

#define LOG_MAX_BYTES ((size_t)2048 * 1024 * 1024) /* RS_LOG_MAX_SAMPLES lines of ~100 characters */
#define LOG_LINE_MAX 512
#define LOG_RPM_MAX 20000.0                        /* the bound of rs_trace's speed_rpm */
#define LOG_P_ABS_MAX_PA 1e9                       /* |p_cyl_pa| below it: a value in Pa, not a unit slip */
#define LOG_T_MIN_K 150.0                          /* temperatures in K: a Celsius value falls below */
#define LOG_T_MAX_K 1000.0

static const char *const g_hdr4 = "time_s,crank_deg,p_cyl_pa,speed_rpm";
static const char *const g_hdr6 = "time_s,crank_deg,p_cyl_pa,speed_rpm,t_oil_k,t_coolant_k";

void rs_log_free(rs_log_t *log)
{
    if (log == NULL) {
        return;
    }
    free(log->time_s);
    free(log->crank_deg);
    free(log->theta_deg);
    free(log->p_pa);
    free(log->speed_rpm);
    free(log->t_oil_k);
    free(log->t_coolant_k);
    free(log->cycle_start);
    memset(log, 0, sizeof *log);
}

/* ---- building a log sample by sample ---------------------------------------- */

typedef struct {
    rs_log_t *log;
    size_t cap;
    size_t max;       /* most samples */
    const char *name; /* for messages */
    const char *hint; /* appended to the time order error ("" or the candump note) */
} build_t;

static rs_status_t grow(double **a, size_t n)
{
    double *b = (double *)realloc(*a, n * sizeof *b);
    if (b == NULL) {
        return RS_E_MEM;
    }
    *a = b;
    return RS_OK;
}

/* Append one sample (line: its line in the file, for messages); checks the order and bounds that
 * every source shares.  Temperatures are stored when the log has them (b->log->t_oil_k != NULL
 * after build_temps). */
static rs_status_t push(build_t *b, int line, double t_s, double crank_deg, double p_pa, double rpm, double t_oil_k,
                        double t_cool_k, rs_err_t *err)
{
    rs_log_t *l = b->log;
    const size_t n = l->n;
    if (n > 0 && !(t_s > l->time_s[n - 1])) {
        return rs_fail(err, RS_E_VALUE, "%s:%d: field 'time_s': expected > %.16g (strictly increasing), got %.16g%s",
                       b->name, line, l->time_s[n - 1], t_s, b->hint);
    }
    if (!(crank_deg >= 0.0 && crank_deg < 720.0)) {
        return rs_fail(err, RS_E_VALUE, "%s:%d: field 'crank_deg': expected a number in [0, 720), got %.10g",
                       b->name, line, crank_deg);
    }
    if (!(rpm > 0.0 && rpm <= LOG_RPM_MAX)) {
        return rs_fail(err, RS_E_VALUE, "%s:%d: field 'speed_rpm': expected a number in (0, %g], got %.10g",
                       b->name, line, LOG_RPM_MAX, rpm);
    }
    if (n >= b->max) {
        return rs_fail(err, RS_E_VALUE, "%s:%d: more than %lu samples", b->name, line, (unsigned long)b->max);
    }
    if (n == b->cap) {
        const size_t nc = b->cap == 0 ? 4096 : 2 * b->cap;
        if (grow(&l->time_s, nc) != RS_OK || grow(&l->crank_deg, nc) != RS_OK || grow(&l->p_pa, nc) != RS_OK ||
            grow(&l->speed_rpm, nc) != RS_OK ||
            (l->t_oil_k != NULL && (grow(&l->t_oil_k, nc) != RS_OK || grow(&l->t_coolant_k, nc) != RS_OK))) {
            return rs_fail(err, RS_E_MEM, "%s:%d: out of memory", b->name, line);
        }
        b->cap = nc;
    }
    l->time_s[n] = t_s;
    l->crank_deg[n] = crank_deg;
    l->p_pa[n] = p_pa;
    l->speed_rpm[n] = rpm;
    if (l->t_oil_k != NULL) {
        l->t_oil_k[n] = t_oil_k;
        l->t_coolant_k[n] = t_cool_k;
    }
    l->n = n + 1;
    return RS_OK;
}

/* The log gets temperature columns: NaN for the samples already in it. */
static rs_status_t build_temps(build_t *b, rs_err_t *err)
{
    rs_log_t *l = b->log;
    size_t i;
    const size_t nc = b->cap > 0 ? b->cap : 1;
    if (l->t_oil_k != NULL) {
        return RS_OK;
    }
    l->t_oil_k = (double *)malloc(nc * sizeof(double));
    l->t_coolant_k = (double *)malloc(nc * sizeof(double));
    if (l->t_oil_k == NULL || l->t_coolant_k == NULL) {
        return rs_fail(err, RS_E_MEM, "%s: out of memory", b->name);
    }
    for (i = 0; i < l->n; ++i) {
        l->t_oil_k[i] = NAN;
        l->t_coolant_k[i] = NAN;
    }
    return RS_OK;
}

rs_status_t rs_log_index(rs_log_t *l, rs_err_t *err)
{
    size_t i;
    size_t c = 0;
    free(l->theta_deg);
    free(l->cycle_start);
    l->theta_deg = (double *)malloc((l->n > 0 ? l->n : 1) * sizeof(double));
    l->cycle_start = (size_t *)malloc((l->n + 1) * sizeof(size_t));
    if (l->theta_deg == NULL || l->cycle_start == NULL) {
        return rs_fail(err, RS_E_MEM, "log: out of memory");
    }
    l->cycle_start[0] = 0;
    for (i = 0; i < l->n; ++i) {
        if (i > 0 && l->crank_deg[i] < l->crank_deg[i - 1] - 360.0) {
            l->cycle_start[++c] = i;
        }
        l->theta_deg[i] = l->crank_deg[i] + 720.0 * (double)c;
    }
    l->n_cycles = l->n > 0 ? c + 1 : 0;
    l->cycle_start[l->n_cycles] = l->n;
    return RS_OK;
}

/* theta_deg and the cycles; an empty log is an error at line */
static rs_status_t finish(build_t *b, int line, rs_err_t *err)
{
    if (b->log->n == 0) {
        return rs_fail(err, RS_E_VALUE, "%s:%d: empty log (no samples)", b->name, line);
    }
    return rs_log_index(b->log, err);
}

/* ---- CSV ---------------------------------------------------------------------- */

/* s is a finite number, or (nan_ok) "nan" in any case */
static int num_or_nan(const char *s, int nan_ok, double *v)
{
    if (nan_ok && strcasecmp(s, "nan") == 0) {
        *v = NAN;
        return 1;
    }
    return rs_num(s, v);
}

/* one line of text at *p into line[LOG_LINE_MAX]; advances *p; -1 when too long */
static int next_line(const char **p, char *line)
{
    const char *nl = strchr(*p, '\n');
    const size_t len = nl != NULL ? (size_t)(nl - *p) : strlen(*p);
    if (len >= LOG_LINE_MAX) {
        return -1;
    }
    memcpy(line, *p, len);
    line[len] = '\0';
    *p = nl != NULL ? nl + 1 : *p + len;
    return 0;
}

static rs_status_t parse_csv(build_t *b, const char *text, rs_err_t *err)
{
    static const char *const names[6] = {"time_s", "crank_deg", "p_cyl_pa", "speed_rpm", "t_oil_k", "t_coolant_k"};
    const char *p = text;
    char line[LOG_LINE_MAX];
    int ln = 0;
    int ncol = 0;
    rs_status_t st;
    while (*p != '\0') {
        char *s;
        char *f[6];
        double v[6];
        int nf;
        int k;
        ++ln;
        if (next_line(&p, line) != 0) {
            return rs_fail(err, RS_E_SYNTAX, "%s:%d: line longer than %d characters", b->name, ln, LOG_LINE_MAX - 1);
        }
        s = rs_trim(line);
        if (*s == '\0' || *s == '#') {
            continue;
        }
        if (ncol == 0) {
            ncol = strcmp(s, g_hdr4) == 0 ? 4 : strcmp(s, g_hdr6) == 0 ? 6 : 0;
            if (ncol == 0) {
                return rs_fail(err, RS_E_SYNTAX, "%s:%d: expected header '%s' or '%s', got '%.80s'", b->name, ln,
                               g_hdr4, g_hdr6, s);
            }
            if (ncol == 6 && (st = build_temps(b, err)) != RS_OK) {
                return st;
            }
            continue;
        }
        nf = rs_split_csv(s, f, 6);
        if (nf != ncol) {
            return rs_fail(err, RS_E_SYNTAX, "%s:%d: expected %d comma-separated fields, got %s%d (truncated line?)",
                           b->name, ln, ncol, nf > 6 ? "more than " : "", nf > 6 ? 6 : nf);
        }
        v[4] = v[5] = NAN;
        for (k = 0; k < ncol; ++k) {
            const int nan_ok = k == 2 || k >= 4;
            if (!num_or_nan(f[k], nan_ok, &v[k])) {
                return rs_fail(err, RS_E_VALUE, "%s:%d: field '%s': expected a number%s, got '%.40s'", b->name, ln,
                               names[k], nan_ok ? " or nan" : "", f[k]);
            }
        }
        if (!(fabs(v[2]) < LOG_P_ABS_MAX_PA) && !isnan(v[2])) {
            return rs_fail(err, RS_E_VALUE, "%s:%d: field 'p_cyl_pa': expected a number in (-1e9, 1e9) Pa or nan, got '%.40s'",
                           b->name, ln, f[2]);
        }
        for (k = 4; k < ncol; ++k) {
            if (!isnan(v[k]) && !(v[k] >= LOG_T_MIN_K && v[k] <= LOG_T_MAX_K)) {
                return rs_fail(err, RS_E_VALUE, "%s:%d: field '%s': expected a number in [%g, %g] K or nan, got '%.40s'",
                               b->name, ln, names[k], LOG_T_MIN_K, LOG_T_MAX_K, f[k]);
            }
        }
        if ((st = push(b, ln, v[0], v[1], v[2], v[3], v[4], v[5], err)) != RS_OK) {
            return st;
        }
    }
    if (ncol == 0) {
        return rs_fail(err, RS_E_SYNTAX, "%s:%d: empty log (no header '%s')", b->name, ln, g_hdr4);
    }
    return finish(b, ln, err);
}

/* ---- candump -L ---------------------------------------------------------------- */

typedef struct {
    rw_msg_pcyl_t m;
    double t_s;              /* frame time (of its last sample) */
    double rpm;              /* latest EEC1 before the frame (NaN: none valid) */
    double t_oil_k, t_cool_k;
    int line;
    uint32_t keep; /* slots that are samples (kept_slots) */
} pend_t;

#define RAW_PER_DEG ((double)RW_PROTO_CRANK_RAW_CYCLE / 720.0)

/* The slots of pressure frame f that are samples (rs_log.h): up to the last available one, and past
 * it those before the next frame's first angle (a run of NaN samples), the rest being the padding
 * of a frame with fewer samples than slots (rw_proto_enc_pcyl).  next: the next pressure frame,
 * NULL at the end of the log. */
static uint32_t kept_slots(const pend_t *f, const pend_t *next)
{
    const uint32_t step_raw = (uint32_t)f->m.step_code * RW_PROTO_STEP_RAW;
    uint32_t keep = 0;
    uint32_t i;
    for (i = 0; i < f->m.n_slots; ++i) {
        if (f->m.p_raw[i] <= RW_PROTO_U16_MAX_VALID) {
            keep = i + 1;
        } else if (next != NULL) {
            const uint32_t adv_next =
                ((uint32_t)next->m.crank0_raw + RW_PROTO_CRANK_RAW_CYCLE - f->m.crank0_raw) % RW_PROTO_CRANK_RAW_CYCLE;
            if (i * step_raw < adv_next) {
                keep = i + 1;
            }
        }
    }
    return keep;
}

/* the time of slot i of f, whose kept slots end at keep - 1 at time f->t_s [s] */
static double slot_time(const pend_t *f, uint32_t i)
{
    const double back_deg = (double)((f->keep - 1u - i) * (uint32_t)f->m.step_code * RW_PROTO_STEP_RAW) / RAW_PER_DEG;
    return f->t_s - back_deg / (6.0 * f->rpm);
}

/* The samples of frame f: the frame leaves when its last sample is taken (rs_engine_bus.h), earlier
 * slots earlier by their advance at the speed. */
static rs_status_t emit(build_t *b, const pend_t *f, rs_err_t *err)
{
    uint32_t i;
    rs_status_t st;
    if (f->keep == 0) {
        return RS_OK;
    }
    if (isnan(f->rpm)) {
        b->log->samples_skipped += f->keep;
        return RS_OK;
    }
    if (!(f->rpm > 0.0)) {
        return rs_fail(err, RS_E_VALUE, "%s:%d: field 'speed_rpm': expected a number in (0, %g], got %.10g (the EEC1 "
                       "before this pressure frame)", b->name, f->line, LOG_RPM_MAX, f->rpm);
    }
    for (i = 0; i < f->keep; ++i) {
        const double crank = (double)rw_msg_pcyl_crank_raw(&f->m, i) / RAW_PER_DEG;
        const double p = (double)rw_proto_p_from_raw(f->m.p_raw[i]);
        if ((st = push(b, f->line, slot_time(f, i), crank, p, f->rpm, f->t_oil_k, f->t_cool_k, err)) != RS_OK) {
            return st;
        }
    }
    return RS_OK;
}

/* free the frames, return st */
static rs_status_t lfail(pend_t *fr, rs_status_t st)
{
    free(fr);
    return st;
}

/* Largest crank advance across which a later frame bounds an earlier one's time [deg]: beyond it,
 * lost frames or a faulty encoder leave the advance unknown. */
#define LOG_BOUND_MAX_ADV_DEG 90.0
/* A frame is moved when a bound is earlier than its stamp by more than this [s]: two stamps'
 * rounding to 1 us (candump -L) is no receive delay. */
#define LOG_STAMP_SLACK_S 2e-6

/* The samples of all n pressure frames.  A receive time is an upper bound of the frame's last
 * sample time (a frame is received after it is sent, never before), and so is a later frame's
 * first sample time less the crank advance between the two at the speed: each frame takes the
 * earliest of these bounds over the frames after it (one pass backwards), which undoes the
 * receive jitter of a real-time recording (frames_late counts the frames moved, by more than
 * LOG_STAMP_SLACK_S). */
static rs_status_t emit_all(build_t *b, pend_t *fr, size_t n, rs_err_t *err)
{
    size_t k;
    rs_status_t st;
    for (k = 0; k < n; ++k) {
        fr[k].keep = kept_slots(&fr[k], k + 1 < n ? &fr[k + 1] : NULL);
    }
    for (k = n; k-- > 1;) {
        const pend_t *nx = &fr[k];
        pend_t *f = &fr[k - 1];
        if (f->keep > 0 && nx->keep > 0 && f->rpm > 0.0 && nx->rpm > 0.0) {
            const uint32_t last_raw = rw_msg_pcyl_crank_raw(&f->m, f->keep - 1u);
            const double adv_deg =
                (double)(((uint32_t)nx->m.crank0_raw + RW_PROTO_CRANK_RAW_CYCLE - last_raw) % RW_PROTO_CRANK_RAW_CYCLE) /
                RAW_PER_DEG;
            const double bound = slot_time(nx, 0) - adv_deg / (6.0 * f->rpm);
            if (adv_deg <= LOG_BOUND_MAX_ADV_DEG && bound < f->t_s - LOG_STAMP_SLACK_S) {
                f->t_s = bound;
                b->log->frames_late++;
            }
        }
    }
    for (k = 0; k < n; ++k) {
        if ((st = emit(b, &fr[k], err)) != RS_OK) {
            return st;
        }
    }
    return RS_OK;
}

static rs_status_t parse_candump(build_t *b, const char *text, rs_err_t *err)
{
    const char *p = text;
    char line[LOG_LINE_MAX];
    int ln = 0;
    pend_t *frames = NULL;
    size_t nfr = 0;
    size_t cap = 0;
    double rpm = NAN;
    double t_oil = NAN;
    double t_cool = NAN;
    rs_status_t st;
    while (*p != '\0') {
        rw_can_frame_t fr;
        char why[128];
        char *s;
        uint32_t pgn;
        ++ln;
        if (next_line(&p, line) != 0) {
            return lfail(frames, rs_fail(err, RS_E_SYNTAX, "%s:%d: line longer than %d characters", b->name, ln, LOG_LINE_MAX - 1));
        }
        s = rs_trim(line);
        if (*s == '\0' || *s == '#') {
            continue;
        }
        if (rs_candump_parse(s, &fr, NULL, why, sizeof why) != RS_OK) {
            return lfail(frames, rs_fail(err, RS_E_SYNTAX, "%s:%d: candump -L line: %s, got '%.80s'", b->name, ln, why, s));
        }
        pgn = RW_J1939_PGN(fr.id);
        if (!(fr.flags & RW_CAN_F_EXT) || (fr.flags & (RW_CAN_F_ERR | RW_CAN_F_RTR)) ||
            RW_J1939_SA(fr.id) != RW_SA_ENGINE ||
            (pgn != RW_PGN_PCYL && pgn != RW_PGN_PCYL_FD && pgn != RW_PGN_EEC1 && pgn != RW_PGN_ET1)) {
            b->log->frames_skipped++;
            continue;
        }
        if (pgn == RW_PGN_EEC1) {
            rw_msg_eec1_t e;
            if (rw_proto_dec_eec1(&fr, &e) != RW_OK) {
                return lfail(frames, rs_fail(err, RS_E_VALUE, "%s:%d: EEC1 frame: wrong length or flags (rw_proto_dec_eec1)", b->name, ln));
            }
            rpm = e.speed_ok ? (double)e.speed_rpm : NAN;
        } else if (pgn == RW_PGN_ET1) {
            rw_msg_et1_t t;
            if (rw_proto_dec_et1(&fr, &t) != RW_OK) {
                return lfail(frames, rs_fail(err, RS_E_VALUE, "%s:%d: ET1 frame: wrong length or flags (rw_proto_dec_et1)", b->name, ln));
            }
            if ((st = build_temps(b, err)) != RS_OK) {
                return lfail(frames, st);
            }
            t_oil = t.oil_ok ? (double)t.t_oil_k : NAN;
            t_cool = t.coolant_ok ? (double)t.t_coolant_k : NAN;
        } else {
            pend_t nx;
            const rw_status_t ds = rw_proto_dec_pcyl(&fr, &nx.m);
            if (ds != RW_OK) {
                return lfail(frames, rs_fail(err, RS_E_VALUE, "%s:%d: %s frame: %s (rw_proto_dec_pcyl)", b->name, ln,
                               pgn == RW_PGN_PCYL ? "PCYL" : "PCYL_FD",
                               ds == RW_E_CORRUPT ? "E2E CRC or counter wrong, or crank angle out of range"
                                                  : "wrong length or flags"));
            }
            nx.t_s = (double)fr.t_us * 1e-6;
            nx.rpm = rpm;
            nx.t_oil_k = t_oil;
            nx.t_cool_k = t_cool;
            nx.line = ln;
            nx.keep = 0;
            if (nfr == cap) {
                const size_t nc = cap == 0 ? 1024 : 2 * cap;
                pend_t *g = (pend_t *)realloc(frames, nc * sizeof *g);
                if (g == NULL) {
                    return lfail(frames, rs_fail(err, RS_E_MEM, "%s:%d: out of memory", b->name, ln));
                }
                frames = g;
                cap = nc;
            }
            frames[nfr++] = nx;
        }
    }
    st = emit_all(b, frames, nfr, err);
    free(frames);
    if (st != RS_OK) {
        return st;
    }
    if (b->log->n == 0) {
        return rs_fail(err, RS_E_VALUE, "%s:%d: empty log (no pressure sample after a valid EEC1 speed)", b->name, ln);
    }
    return finish(b, ln, err);
}

/* ---- entry points ---------------------------------------------------------------- */

rs_status_t rs_log_tile(const rs_trace_t *tr, int n_cyc, const double *rpm_cyc, const double *t_coolant_k,
                        const double *t_oil_k, rs_log_t *log, rs_err_t *err)
{
    build_t b;
    size_t i;
    int c;
    rs_status_t st = RS_OK;
    double t0 = 0.0;
    if (tr == NULL || log == NULL || err == NULL || tr->n == 0 || (t_coolant_k == NULL) != (t_oil_k == NULL)) {
        return RS_E_ARG;
    }
    memset(log, 0, sizeof *log);
    b.log = log;
    b.cap = 0;
    b.max = RS_LOG_MAX_SAMPLES;
    b.name = "trace";
    b.hint = "";
    if (n_cyc < 1) {
        st = rs_fail(err, RS_E_VALUE, "trace: expected at least 1 cycle, got %d", n_cyc);
    } else if (rpm_cyc == NULL && !tr->has_speed) {
        st = rs_fail(err, RS_E_VALUE, "trace: a one-cycle trace needs its speed: no speed_rpm column and no rpm given");
    } else if (t_oil_k != NULL) {
        st = build_temps(&b, err);
    }
    for (c = 0; st == RS_OK && c < n_cyc; ++c) {
        const double sp = rpm_cyc != NULL ? rpm_cyc[c] : tr->speed_rpm;
        for (i = 0; st == RS_OK && i < tr->n; ++i) {
            st = push(&b, (int)i + 1, t0 + (tr->crank_deg[i] - tr->crank_deg[0]) / (6.0 * sp), tr->crank_deg[i],
                      tr->p_pa[i], sp, t_oil_k != NULL ? t_oil_k[c] : NAN,
                      t_coolant_k != NULL ? t_coolant_k[c] : NAN, err);
        }
        t0 += 120.0 / sp;
    }
    if (st == RS_OK) {
        st = finish(&b, (int)tr->n, err);
    }
    if (st != RS_OK) {
        rs_log_free(log);
        return st;
    }
    log->src = RS_LOG_CSV;
    log->periodic = 0;
    return RS_OK;
}

rs_status_t rs_log_from_trace(const rs_trace_t *tr, double rpm, rs_log_t *log, rs_err_t *err)
{
    rs_status_t st;
    if (tr == NULL || log == NULL || err == NULL) {
        return RS_E_ARG;
    }
    st = rs_log_tile(tr, 1, rpm > 0.0 ? &rpm : NULL, NULL, NULL, log, err);
    if (st == RS_OK) {
        log->src = RS_LOG_CSV_CYCLE;
        log->periodic = 1;
    }
    return st;
}

/* the first line that is neither blank nor a comment */
static const char *first_line(const char *text)
{
    const char *p = text;
    while (*p != '\0') {
        const char *q = p;
        while (*q == ' ' || *q == '\t' || *q == '\r') {
            ++q;
        }
        if (*q != '\n' && *q != '#' && *q != '\0') {
            return q;
        }
        p = strchr(q, '\n');
        if (p == NULL) {
            break;
        }
        ++p;
    }
    return NULL;
}

rs_status_t rs_log_parse_max(const char *name, const char *text, size_t max_samples, rs_log_t *log, rs_err_t *err)
{
    build_t b;
    const char *first;
    rs_status_t st;
    if (name == NULL || text == NULL || log == NULL || err == NULL) {
        return RS_E_ARG;
    }
    memset(log, 0, sizeof *log);
    err->msg[0] = '\0';
    b.log = log;
    b.cap = 0;
    b.max = max_samples > 0 && max_samples < RS_LOG_MAX_SAMPLES ? max_samples : RS_LOG_MAX_SAMPLES;
    b.name = name;
    b.hint = "";
    first = first_line(text);
    if (first == NULL) {
        return rs_fail(err, RS_E_SYNTAX, "%s:1: empty log (no header '%s', trace header or candump -L line)", name,
                       g_hdr4);
    }
    if (strncmp(first, "crank_deg,", 10) == 0) {
        rs_trace_t tr;
        if ((st = rs_trace_parse(name, text, &tr, err)) != RS_OK) {
            return st;
        }
        if (!tr.has_speed) {
            rs_trace_free(&tr);
            return rs_fail(err, RS_E_VALUE, "%s: a one-cycle trace read as a log needs the speed_rpm column", name);
        }
        if (tr.n > b.max) {
            rs_trace_free(&tr);
            return rs_fail(err, RS_E_VALUE, "%s: more than %lu samples", name, (unsigned long)b.max);
        }
        st = rs_log_from_trace(&tr, 0.0, log, err);
        rs_trace_free(&tr);
        return st;
    }
    if (first[0] == '(') {
        b.hint = " (a sample's time from its frame's and the EEC1 speed: the frames' times must follow the crank, "
                 "as in a real-time recording)";
        st = parse_candump(&b, text, err);
        log->src = RS_LOG_CANDUMP;
    } else {
        st = parse_csv(&b, text, err);
        log->src = RS_LOG_CSV;
    }
    if (st != RS_OK) {
        rs_log_free(log);
    }
    return st;
}

rs_status_t rs_log_parse(const char *name, const char *text, rs_log_t *log, rs_err_t *err)
{
    return rs_log_parse_max(name, text, RS_LOG_MAX_SAMPLES, log, err);
}

rs_status_t rs_log_load(const char *path, rs_log_t *log, rs_err_t *err)
{
    char *buf = NULL;
    rs_status_t st;
    if (path == NULL || log == NULL || err == NULL) {
        return RS_E_ARG;
    }
    memset(log, 0, sizeof *log);
    if ((st = rs_read_text(path, LOG_MAX_BYTES, &buf, err)) != RS_OK) {
        return st;
    }
    st = rs_log_parse(path, buf, log, err);
    free(buf);
    return st;
}

/* one value: "nan" for NaN (printf may write "-nan"), else fmt */
static int put(FILE *f, const char *fmt, double v, int last)
{
    const int w = isnan(v) ? fputs("nan", f) : fprintf(f, fmt, v);
    return w < 0 || fputc(last ? '\n' : ',', f) == EOF ? -1 : 0;
}

rs_status_t rs_log_write_csv(FILE *f, const rs_log_t *log)
{
    const int temps = log->t_oil_k != NULL && log->t_coolant_k != NULL;
    size_t i;
    if (fprintf(f, "%s\n", temps ? g_hdr6 : g_hdr4) < 0) {
        return RS_E_IO;
    }
    for (i = 0; i < log->n; ++i) {
        if (put(f, "%.9f", log->time_s[i], 0) != 0 || put(f, "%.6f", log->crank_deg[i], 0) != 0 ||
            put(f, "%.9g", log->p_pa[i], 0) != 0 || put(f, "%.9g", log->speed_rpm[i], !temps) != 0 ||
            (temps && (put(f, "%.6f", log->t_oil_k[i], 0) != 0 || put(f, "%.6f", log->t_coolant_k[i], 1) != 0))) {
            return RS_E_IO;
        }
    }
    return ferror(f) ? RS_E_IO : RS_OK;
}

rs_status_t rs_log_probe(const char *path, int *multi, rs_err_t *err)
{
    rs_log_t log;
    const rs_status_t st = rs_log_load(path, &log, err);
    if (st == RS_OK) {
        *multi = !log.periodic;
        rs_log_free(&log);
    }
    return st;
}
