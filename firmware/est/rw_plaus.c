/* Cylinder-pressure plausibility per cycle.  See rw_plaus.h and docs/ESTIMATOR.md "Plausibility". */
#include "rw_plaus.h"

#include "rw_kin.h"
#include "rw_math.h"

/* The study engine (host_sim/engines/study_5ring.ini: compression ratio 13, IVC 215 deg, EVC 60 deg,
 * SOC 355 deg, charge air 1.0 .. 4.3 bar abs over load 0.1 .. 1.2 and 500 .. 1155 rpm).  Thresholds:
 * docs/ESTIMATOR.md "Plausibility" (each measured against the healthy variants there). */
static const rw_plaus_cal_t rw_plaus_cal_study_ = {
    13.0f,           /* compression_ratio */
    1.35f,           /* n_poly: Heywood 1988, 9.2 (1.3 .. 1.37 for the compression) */
    240.0f, 310.0f,  /* pegging window A: 25 deg after IVC .. 45 deg before the start of combustion */
    430.0f, 485.0f,  /* window E: 15 deg after the end of combustion (SOC + 60 deg) .. 5 deg before EVO */
    90.0f, 180.0f,   /* intake level: exhaust valve closed (60 deg), intake open, before BDC */
    30.0e3f,         /* p_zero_pa: below any absolute cylinder pressure (vacuum of an intake stroke) */
    1.0e6f,          /* p_dead_pa: a motored compression from 0.5 bar abs reaches 1.6 MPa (13^1.35 x 0.5 bar) */
    0.5e6f,          /* range_frozen_pa */
    150.0e3f,        /* offset_max_pa: 3x the 50 kPa drift a healthy sensor may have */
    60.0e3f, 550.0e3f, /* lvl_min_pa, lvl_max_pa: 0.6 .. 5.5 bar abs */
    0.3f,            /* gain_tol */
    0.09f,           /* tdc_max_rel: 1.4 x the largest of 3958 healthy variant cycles (0.065) */
    60u,             /* min_samples: the window schedule sends 176 a cycle, every degree 720 */
    4u,              /* settle_cycles: from the 5th cycle after power-on every ring's peak asperity load is within 5 % of its value after 12 cycles */
    5u,              /* min_win */
};

const rw_plaus_cal_t *rw_plaus_cal_study(void) { return &rw_plaus_cal_study_; }

void rw_plaus_cal_default(rw_plaus_cal_t *cal)
{
    if (cal != NULL) {
        /* plain bytes: a struct assignment this size is a memcpy call, and there is no libc */
        const uint8_t *src = (const uint8_t *)&rw_plaus_cal_study_;
        uint8_t *dst = (uint8_t *)cal;
        size_t i;
        for (i = 0u; i < sizeof *cal; ++i) {
            dst[i] = src[i];
        }
    }
}

static int plaus_cal_ok(const rw_plaus_cal_t *c)
{
    const float t0 = (float)RW_PLAUS_TAB_DEG0, t1 = (float)(RW_PLAUS_TAB_DEG0 + RW_PLAUS_TAB_N - 1u);
    return rw_isfinite_f32(c->compression_ratio) && c->compression_ratio > 1.0f && c->compression_ratio < 40.0f &&
           c->n_poly > 1.0f && c->n_poly < 1.6f && c->peg_deg0 >= t0 && c->peg_deg0 < c->peg_deg1 &&
           c->peg_deg1 <= t1 && c->exp_deg0 >= 720.0f - t1 && c->exp_deg0 < c->exp_deg1 &&
           c->exp_deg1 <= 720.0f - t0 && c->lvl_deg0 >= 0.0f &&
           c->lvl_deg0 < c->lvl_deg1 && c->lvl_deg1 <= c->peg_deg0 && c->p_zero_pa >= 0.0f &&
           c->p_dead_pa > c->p_zero_pa && c->range_frozen_pa > 0.0f && c->offset_max_pa > 0.0f &&
           c->lvl_min_pa > 0.0f && c->lvl_max_pa > c->lvl_min_pa && c->gain_tol > 0.0f && c->gain_tol < 1.0f &&
           c->tdc_max_rel > 0.0f && c->tdc_max_rel < 1.0f && c->min_win >= 3u && rw_isfinite_f32(c->lvl_max_pa) &&
           rw_isfinite_f32(c->p_dead_pa) && rw_isfinite_f32(c->range_frozen_pa) && rw_isfinite_f32(c->offset_max_pa);
}

/* the windows' sums (reset on the first windowed sample of a cycle, not on its closing sample) */
static void plaus_win_reset(rw_plaus_t *p)
{
    const float nan = rw_nan_f32();
    unsigned w;
    for (w = 0u; w < 2u; ++w) {
        rw_plaus_win_t *x = &p->win[w];
        x->s_f = 0.0f;
        x->s_ff = 0.0f;
        x->s_p = 0.0f;
        x->s_fp = 0.0f;
        x->n = 0u;
        x->done = 0u;
        x->pad_ = 0u;
        x->a = nan;
        x->o = nan;
    }
    p->lvl_sum_pa = 0.0f;
    p->lvl_n = 0u;
    p->cal_flags = 0u;
}

/* the last verdict's bookkeeping, one piece per sample on the first samples of the next cycle
 * (its closing sample carries the verdict): step i < RW_PLAUS_N_CHECKS counts check i (a hit, or a
 * recovery: clear after set), then the cycle counters, then the windows' reset */
static void plaus_bookkeep(rw_plaus_t *p)
{
    const unsigned i = p->bk_i++;
    if (i < RW_PLAUS_N_CHECKS) {
        if (((unsigned)p->bk_flags >> i) & 1u) {
            rw_sat_inc_u16(&p->diag.hits[i]);
        } else if (((unsigned)p->bk_rec >> i) & 1u) {
            rw_sat_inc_u16(&p->diag.recovered[i]);
        }
    } else if (i == RW_PLAUS_N_CHECKS) {
        rw_sat_inc_u16(&p->diag.cycles);
        if ((p->bk_flags & RW_PLAUS_F_NOWEAR) != 0u) {
            rw_sat_inc_u16(&p->diag.flagged);
        } else if ((p->bk_flags & RW_PLAUS_F_OOC) != 0u) {
            rw_sat_inc_u16(&p->diag.ooc);
        }
    } else {
        plaus_win_reset(p);
    }
}

static void plaus_cycle_reset(rw_plaus_t *p)
{
    p->p_min_pa = 3.0e38f;
    p->p_max_pa = -3.0e38f;
    p->n_samples = 0u;
    p->pending = 0u;
    p->cal_flags = 0u; /* the closed cycle's checks are in its verdict; the windows reset later */
}

rw_status_t rw_plaus_init(rw_plaus_t *p, const rw_plaus_cal_t *cal, float stroke_m, float rod_m)
{
    unsigned j;
    if (p == NULL || cal == NULL) {
        return RW_E_ARG;
    }
    p->cal = NULL;
    p->bk_flags = 0u;
    p->bk_rec = 0u;
    p->bk_i = RW_PLAUS_BK_STEPS + 1u;
    p->ooc_dir = 0u;
    plaus_cycle_reset(p);
    plaus_win_reset(p);
    p->p_charge_pa = rw_nan_f32();
    p->offset_pa = rw_nan_f32();
    p->level_pa = rw_nan_f32();
    p->tdc_dpa = rw_nan_f32();
    p->tdc_rel = rw_nan_f32();
    p->flags = 0u;
    p->pending = RW_PLAUS_F_START;
    p->settle_left = 0u;
    p->have_verdict = 0u;
    p->diag.cycles = 0u;
    p->diag.flagged = 0u;
    p->diag.ooc = 0u;
    rw_plaus_set_valid(p, 3.0e38f, 0.0f, 3.0e38f);
    for (j = 0u; j < RW_PLAUS_N_CHECKS; ++j) {
        p->diag.hits[j] = 0u;
        p->diag.recovered[j] = 0u;
    }
    for (j = 0u; j < RW_PLAUS_TAB_N; ++j) {
        p->f_tab[j] = 0.0f;
    }
    if (!plaus_cal_ok(cal) || cal->exp_deg1 >= RW_PLAUS_WIN_END_DEG) {
        return RW_E_CONFIG;
    }
    for (j = 0u; j < RW_PLAUS_TAB_N; ++j) {
        rw_kin_f32_t k;
        /* V / V_c = 1 + (r - 1) x / s (x below TDC); f = (V / V_c)^-n */
        if (rw_kin_eval_f32(stroke_m, rod_m, 1000.0f, (float)(RW_PLAUS_TAB_DEG0 + j), &k) != RW_OK) {
            return RW_E_CONFIG;
        }
        p->f_tab[j] = rw_pow_f32(1.0f + (cal->compression_ratio - 1.0f) * k.x_m / stroke_m, -cal->n_poly);
    }
    p->settle_left = cal->settle_cycles;
    p->cal = cal;
    return RW_OK;
}

void rw_plaus_restart(rw_plaus_t *p)
{
    if (p != NULL) {
        p->pending = (uint16_t)(p->pending | RW_PLAUS_F_START);
    }
}

void rw_plaus_set_valid(rw_plaus_t *p, float p_max_pa, float rpm_min, float rpm_max)
{
    if (p != NULL) {
        p->valid_p_max_pa = p_max_pa;
        p->valid_rpm_min = rpm_min;
        p->valid_rpm_max = rpm_max;
    }
}

void rw_plaus_set_charge(rw_plaus_t *p, float p_charge_pa)
{
    if (p != NULL) {
        p->p_charge_pa = (rw_isfinite_f32(p_charge_pa) && p_charge_pa > 0.0f) ? p_charge_pa : rw_nan_f32();
    }
}

void rw_plaus_mark(rw_plaus_t *p, uint16_t bits)
{
    if (p != NULL) {
        p->pending = (uint16_t)(p->pending | bits);
    }
}

uint16_t rw_plaus_pending(const rw_plaus_t *p) { return p != NULL ? p->pending : 0u; }

/* least squares p = a f + o over the window's samples (normal equations of two unknowns) */
static void plaus_solve(const rw_plaus_cal_t *c, rw_plaus_win_t *w)
{
    const float n = (float)w->n;
    const float det = n * w->s_ff - w->s_f * w->s_f;
    w->done = 1u;
    /* the spread of f over the window is a few 10 % of its level: det stays well above rounding */
    if (w->n >= c->min_win && det > 1e-6f * n * w->s_ff) {
        w->a = (n * w->s_fp - w->s_f * w->s_p) / det;
        w->o = (w->s_p - w->a * w->s_f) / n;
    }
}

static uint16_t plaus_calibration(rw_plaus_t *p, const rw_plaus_cal_t *c);

/* one sample into a window's sums; table_deg in the table's range (compression side) */
static void plaus_win_add(const rw_plaus_t *pc, rw_plaus_win_t *w, float table_deg, float p_pa)
{
    const float x = table_deg - (float)RW_PLAUS_TAB_DEG0;
    unsigned j = (unsigned)x; /* x >= 0: the windows lie inside the table (plaus_cal_ok) */
    float f;
    if (j > RW_PLAUS_TAB_N - 2u) {
        j = RW_PLAUS_TAB_N - 2u;
    }
    f = pc->f_tab[j] + (x - (float)j) * (pc->f_tab[j + 1u] - pc->f_tab[j]);
    w->s_f += f;
    w->s_ff += f * f;
    w->s_p += p_pa;
    w->s_fp += f * p_pa;
    w->n++;
}

/* out of calibration: the peak so far (past window E the cylinder is open to the exhaust) or the speed
 * outside the validated range; once a cycle, on the first sample past window E */
static uint16_t plaus_ooc(rw_plaus_t *p, float speed_rpm)
{
    const unsigned below = speed_rpm < p->valid_rpm_min ? RW_PLAUS_OOC_BELOW : 0u;
    const unsigned above =
        ((p->p_max_pa > p->valid_p_max_pa) | (speed_rpm > p->valid_rpm_max)) != 0 ? RW_PLAUS_OOC_ABOVE : 0u;
    p->ooc_dir = (uint8_t)(below | above);
    return p->ooc_dir != 0u ? RW_PLAUS_F_OOC : 0u;
}

void rw_plaus_sample_win(rw_plaus_t *p, float crank_deg, float p_pa, float speed_rpm)
{
    const rw_plaus_cal_t *c = p->cal;
    if (c == NULL) {
        return;
    }
    if (p->bk_i <= RW_PLAUS_BK_STEPS) {
        plaus_bookkeep(p);
    }
    if (crank_deg < c->peg_deg0) {
        if (crank_deg >= c->lvl_deg0 && crank_deg < c->lvl_deg1) {
            p->lvl_sum_pa += p_pa;
            p->lvl_n++;
        }
    } else if (crank_deg < c->exp_deg0) {
        if (crank_deg < c->peg_deg1) {
            plaus_win_add(p, &p->win[0], crank_deg, p_pa);
        } else if (!p->win[0].done) {
            plaus_solve(c, &p->win[0]); /* the first sample past A: its fit */
        }
    } else if (crank_deg < c->exp_deg1) {
        plaus_win_add(p, &p->win[1], 720.0f - crank_deg, p_pa); /* V(720 - theta) = V(theta) */
    } else if (!p->win[1].done) {
        /* the first sample past E: its fit and the calibration checks, once a cycle */
        if (!p->win[0].done) {
            plaus_solve(c, &p->win[0]);
        }
        plaus_solve(c, &p->win[1]);
        p->cal_flags = (uint16_t)(plaus_calibration(p, c) | plaus_ooc(p, speed_rpm));
    }
}

/* the signal-level checks of a live signal: offset, gain, TDC (J1939-73 FMI 13, out of calibration) */
static uint16_t plaus_calibration(rw_plaus_t *p, const rw_plaus_cal_t *c)
{
    const rw_plaus_win_t *a = &p->win[0], *b = &p->win[1]; /* compression, expansion */
    uint16_t f = 0u;
    if (!a->done || !b->done || !rw_isfinite_f32(a->o) || !rw_isfinite_f32(b->o) || p->lvl_n < c->min_win) {
        return RW_PLAUS_F_MISSING; /* a window without enough samples */
    }
    /* pegging (Randolph 1990, SAE 900170; Brunt & Pond 1997, SAE 970036): the offset of the fitted
     * polytrope, independent of the gain */
    p->offset_pa = a->o;
    if (rw_fabs_f32(a->o) > c->offset_max_pa) {
        f |= RW_PLAUS_F_OFFSET;
    }
    /* gain: the pegged intake-stroke level is the charge-air pressure times the gain */
    p->level_pa = p->lvl_sum_pa / (float)p->lvl_n - a->o;
    if (rw_isfinite_f32(p->p_charge_pa)) {
        if (rw_fabs_f32(p->level_pa / p->p_charge_pa - 1.0f) > c->gain_tol) {
            f |= RW_PLAUS_F_GAIN;
        }
    } else if (p->level_pa < c->lvl_min_pa || p->level_pa > c->lvl_max_pa) {
        f |= RW_PLAUS_F_GAIN;
    }
    /* TDC: a sensor offset is the same in the compression and in the expansion, an angle offset
     * moves the two pegged offsets apart (V is under- or overestimated before TDC and the opposite
     * after it), in proportion to the pressures of the windows: the difference relative to the sum
     * of the two windows' mean pegged pressures (as are the noise of a reading and the bias of a
     * polytropic exponent off the fit's) */
    {
        const float la = a->s_p / (float)a->n - a->o, le = b->s_p / (float)b->n - b->o;
        p->tdc_dpa = a->o - b->o;
        p->tdc_rel = la + le > 0.0f ? p->tdc_dpa / (la + le) : rw_nan_f32();
        if (!(rw_fabs_f32(p->tdc_rel) <= c->tdc_max_rel)) {
            f |= RW_PLAUS_F_TDC;
        }
    }
    return f;
}

uint16_t rw_plaus_cycle_end(rw_plaus_t *p, uint32_t rejected, uint32_t order_rej)
{
    const rw_plaus_cal_t *c = p->cal;
    uint16_t f = p->pending;
    if (c == NULL) {
        f = RW_PLAUS_F_START; /* no valid calibration: nothing is credited */
    } else {
        if (p->n_samples < c->min_samples || rejected != 0u) {
            f |= RW_PLAUS_F_MISSING;
        }
        if (order_rej != 0u) {
            f |= RW_PLAUS_F_CRANK;
        }
        /* no cylinder at all (open / short), or a stuck reading, or a live one without compression */
        const int none = p->n_samples == 0u || p->p_max_pa < c->p_zero_pa;
        const int stuck = !none && p->p_max_pa - p->p_min_pa < c->range_frozen_pa;
        if (none || (!stuck && p->p_max_pa < c->p_dead_pa)) {
            f |= RW_PLAUS_F_DEAD; /* J1939-73 FMI 1: below the normal range, most severe */
        } else if (stuck) {
            f |= RW_PLAUS_F_FROZEN; /* FMI 2: data erratic / incorrect (stuck) */
        } else if ((f & RW_PLAUS_F_START) == 0u) {
            /* fitted on the first sample past the windows; none came (samples missing): fit now (no
             * out-of-calibration check: a cycle without a sample past window E has a gap, MISSING) */
            if (!p->win[1].done) {
                if (!p->win[0].done) {
                    plaus_solve(c, &p->win[0]);
                }
                plaus_solve(c, &p->win[1]);
                p->cal_flags = plaus_calibration(p, c);
            }
            f |= p->cal_flags;
        }
        if (p->settle_left > 0u) {
            p->settle_left--;
            if ((f & RW_PLAUS_F_START) == 0u) {
                f |= RW_PLAUS_F_SETTLE;
            }
        }
        if ((f & RW_PLAUS_F_SIGNAL) != 0u && c->settle_cycles > 1u) {
            /* the model ran a whole cycle on a wrong pressure: the next ones settle again */
            p->settle_left = (uint8_t)(c->settle_cycles - 1u);
        }
    }
    /* the bookkeeping of the last verdict, if the cycle had too few samples below the windows */
    while (p->bk_i <= RW_PLAUS_BK_STEPS) {
        plaus_bookkeep(p);
    }
    p->bk_i = 0u;
    p->bk_flags = f;
    p->bk_rec = (uint16_t)(p->flags & (uint16_t)~f); /* flags is 0 until the first verdict: no recovery */
    p->flags = f;
    p->have_verdict = 1u;
    plaus_cycle_reset(p);
    return f;
}
