/* The engine's side of the bus.  See rs_engine_bus.h and docs/PROTOCOL.md. */
#include "rs_engine_bus.h"

#include <math.h>
#include <string.h>

#include "rs_candump.h"
#include "rs_util.h"

#define EEC1_PERIOD_US 20000u
#define ET1_PERIOD_US 1000000u

/* sample angles of one cycle [deg, integer], ascending in [0, 720): every degree (full), or every
 * degree in the combustion window [350, 390) and every 5 deg elsewhere (window, PROTOCOL.md) */
static int schedule(int window, int *deg)
{
    int n = 0;
    int a;
    for (a = 0; a < 720; ++a) {
        if (!window || (a >= 350 && a < 390) || a % 5 == 0) {
            deg[n++] = a;
        }
    }
    return n;
}

int rs_engine_pcyl_cycle(const rs_trace_t *tr, int fd, int window, rs_engine_pcyl_t *fr)
{
    int deg[RS_ENGINE_MAX_FRAMES];
    const int nsched = schedule(window, deg);
    const int slots = fd ? (int)RW_PROTO_PCYL_FD_SLOTS : (int)RW_PROTO_PCYL_SLOTS;
    int k = 0;
    int nf = 0;
    while (k < nsched) {
        rw_msg_pcyl_t *m = &fr[nf].m;
        int step = (k + 1 < nsched) ? deg[k + 1] - deg[k] : 720 - deg[k] + deg[0];
        int n = 1;
        int j;
        if (step < 1 || step > 7) {
            step = 1;
        }
        while (n < slots && k + n < nsched && deg[k + n] - deg[k + n - 1] == step) {
            ++n;
        }
        memset(m, 0, sizeof *m);
        m->crank0_raw = (uint16_t)(deg[k] * 50);
        m->step_code = (uint8_t)(step * 2);
        m->n_slots = (uint8_t)n;
        for (j = 0; j < n; ++j) {
            m->p_raw[j] = rw_proto_p_to_raw((float)rs_trace_p_pa(tr, (double)deg[k + j]));
        }
        fr[nf].last_deg = deg[k + n - 1];
        nf++;
        k += n;
    }
    return nf;
}

int rs_engine_slow_next(rs_engine_slow_t *s, double rpm, double t_engine_us, rw_can_frame_t *f, uint64_t *t_us)
{
    if (s->et1_due) {
        rw_msg_et1_t t;
        memset(&t, 0, sizeof t);
        /* without a log: the study engine file's rated temperatures, [liner_heat] t_coolant_rated_k
         * 85 C and t_oil_rated_k 80 C (by field: the struct's order is coolant, oil) */
        t.t_coolant_k = 273.15f + 85.0f;
        t.t_oil_k = 273.15f + 80.0f;
        t.coolant_ok = 1u;
        t.oil_ok = 1u;
        if (s->temps_set) {
            t.t_oil_k = (float)s->t_oil_k;
            t.t_coolant_k = (float)s->t_coolant_k;
            t.oil_ok = isnan(s->t_oil_k) ? 0u : 1u;
            t.coolant_ok = isnan(s->t_coolant_k) ? 0u : 1u;
        }
        s->et1_due = 0;
        *t_us = s->t_eec1_us - EEC1_PERIOD_US;
        s->t_et1_us += ET1_PERIOD_US;
        (void)rw_proto_enc_et1(&t, RW_SA_ENGINE, f);
        return 1;
    }
    if ((double)s->t_eec1_us > t_engine_us) {
        return 0;
    }
    {
        rw_msg_eec1_t e = {(float)rpm, 1u, {0u, 0u, 0u}};
        (void)rw_proto_enc_eec1(&e, RW_SA_ENGINE, f);
    }
    *t_us = s->t_eec1_us;
    s->et1_due = s->t_et1_us <= s->t_eec1_us;
    s->t_eec1_us += EEC1_PERIOD_US;
    return 1;
}

/* one pressure frame being filled from the log's samples */
typedef struct {
    rw_msg_pcyl_t m;
    uint32_t last_raw; /* crank raw of the last slot */
    size_t last;       /* its sample */
} run_t;

typedef struct {
    FILE *out;
    const char *iface;
    uint64_t t0_us; /* added to every time written */
    int fd;
} sink_t;

static rs_status_t put_pcyl(const sink_t *k, const rs_log_t *log, run_t *r, rs_engine_slow_t *s, uint8_t *counter,
                            unsigned long *nf, rs_err_t *err)
{
    rw_can_frame_t f;
    uint64_t t_slow;
    const size_t j = r->last;
    const double t_us_d = floor(log->time_s[j] * 1e6 + 0.5);
    const uint64_t t_us = t_us_d > 0.0 ? (uint64_t)t_us_d : 0u;
    s->temps_set = log->t_oil_k != NULL;
    if (s->temps_set) {
        s->t_oil_k = log->t_oil_k[j];
        s->t_coolant_k = log->t_coolant_k[j];
    }
    while (rs_engine_slow_next(s, log->speed_rpm[j], (double)t_us, &f, &t_slow)) {
        if (rs_candump_write(k->out, k->t0_us + t_slow, k->iface, &f) != RS_OK) {
            return rs_fail(err, RS_E_IO, "candump: write error");
        }
        ++*nf;
    }
    r->m.counter = *counter;
    *counter = (uint8_t)((*counter + 1u) % RW_E2E_COUNTER_MOD);
    if (rw_proto_enc_pcyl(&r->m, k->fd, RW_SA_ENGINE, &f) != RW_OK) {
        return rs_fail(err, RS_E_VALUE, "sample %lu: pressure frame not encodable (step code %u, %u slots)",
                       (unsigned long)j, (unsigned)r->m.step_code, (unsigned)r->m.n_slots);
    }
    if (rs_candump_write(k->out, k->t0_us + t_us, k->iface, &f) != RS_OK) {
        return rs_fail(err, RS_E_IO, "candump: write error");
    }
    ++*nf;
    return RS_OK;
}

rs_status_t rs_engine_log_candump(FILE *out, const rs_log_t *log, int fd, const char *iface, double t0_s,
                                  unsigned long *n_frames, rs_err_t *err)
{
    const uint32_t slots = fd ? RW_PROTO_PCYL_FD_SLOTS : RW_PROTO_PCYL_SLOTS;
    const double raw_per_deg = (double)RW_PROTO_CRANK_RAW_CYCLE / 720.0;
    rs_engine_slow_t s;
    run_t r;
    uint8_t counter = 0;
    unsigned long nf = 0;
    size_t i;
    rs_status_t st = RS_OK;
    sink_t k;
    k.out = out;
    k.iface = iface;
    k.fd = fd;
    if (!(t0_s >= 0.0 && t0_s < 1e11)) {
        return rs_fail(err, RS_E_VALUE, "candump: epoch %.6g s: expected a number in [0, 1e11)", t0_s);
    }
    k.t0_us = (uint64_t)floor(t0_s * 1e6 + 0.5);
    memset(&s, 0, sizeof s);
    memset(&r, 0, sizeof r);
    for (i = 0; i < log->n && st == RS_OK; ++i) {
        const double raw_d = log->crank_deg[i] * raw_per_deg;
        const uint32_t raw = (uint32_t)floor(raw_d + 0.5) % RW_PROTO_CRANK_RAW_CYCLE;
        const uint32_t adv = (raw + RW_PROTO_CRANK_RAW_CYCLE - r.last_raw) % RW_PROTO_CRANK_RAW_CYCLE;
        if (fabs(raw_d - floor(raw_d + 0.5)) > 1e-6) {
            return rs_fail(err, RS_E_VALUE, "sample %lu: crank angle %.9g deg is not on the 0.02 deg grid of PCYL",
                           (unsigned long)i, log->crank_deg[i]);
        }
        if (r.m.n_slots > 0 &&
            (r.m.n_slots == slots || (r.m.n_slots == 1 && (adv % RW_PROTO_STEP_RAW != 0 || adv == 0 ||
                                                          adv > 15u * RW_PROTO_STEP_RAW)) ||
             (r.m.n_slots > 1 && adv != (uint32_t)r.m.step_code * RW_PROTO_STEP_RAW))) {
            st = put_pcyl(&k, log, &r, &s, &counter, &nf, err);
            r.m.n_slots = 0;
        }
        if (r.m.n_slots == 0) {
            memset(&r.m, 0, sizeof r.m);
            r.m.crank0_raw = (uint16_t)raw;
            r.m.step_code = 2u; /* 1 deg until a second sample sets it */
        } else if (r.m.n_slots == 1) {
            r.m.step_code = (uint8_t)(adv / RW_PROTO_STEP_RAW);
        }
        r.m.p_raw[r.m.n_slots++] = rw_proto_p_to_raw((float)log->p_pa[i]);
        r.last_raw = raw;
        r.last = i;
    }
    if (st == RS_OK && r.m.n_slots > 0) {
        st = put_pcyl(&k, log, &r, &s, &counter, &nf, err);
    }
    if (n_frames != NULL) {
        *n_frames = nf;
    }
    return st;
}
