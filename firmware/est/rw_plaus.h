/**
 * @file rw_plaus.h
 * @brief Cylinder-pressure plausibility per engine cycle (docs/ESTIMATOR.md "Plausibility"):
 *        dead, frozen or stuck sensor, offset (thermodynamic pegging), gain (the pegged
 *        intake-stroke level against the charge-air pressure), TDC offset (the pegging offsets
 *        of the compression and of the expansion disagree), missing or rejected samples, crank jumps, and the
 *        first cycles after power-on or a resynchronisation.  A cycle with any flag earns no
 *        wear (rw_est.c holds its wear back until the verdict) and its RING frames are sent
 *        as not available (rw_app.c).  Besides, a live cycle outside the estimator's validated
 *        range is marked out of calibration (RW_PLAUS_F_OOC, not a flag: docs/ESTIMATOR.md "Limits").
 *
 * Work: rw_plaus_sample is O(1) per accepted sample (count and range; inside a window a
 * running sum and one table lookup; on the first sample past a window its 2 x 2 least squares,
 * once a cycle; on the first RW_PLAUS_BK_STEPS + 1 samples of a cycle one step of the last
 * verdict's bookkeeping); rw_plaus_cycle_end is a handful of comparisons.  The table is filled
 * once by rw_plaus_init (RW_PLAUS_TAB_N rw_pow_f32 calls).
 *
 * Memory: all state in the caller-owned rw_plaus_t (inside rw_est_model_t); the calibration
 * rw_plaus_cal_t is borrowed (const, flash) and must outlive the state.  Not reentrant on one
 * instance.
 *
 * Pressures are absolute [Pa], crank angles [deg] in [0, 720) with firing TDC at 360 deg.
 */
#ifndef RW_PLAUS_H
#define RW_PLAUS_H

#include "rw_port.h"

/** Verdict bits of one cycle (rw_plaus_t.flags); 0 = plausible.  The first seven are sensor or
 *  crank faults (a DM1 DTC each, rw_app.c), the last two are states of the estimator. */
#define RW_PLAUS_F_DEAD 0x001u    /**< no compression: peak below p_dead_pa, or the reading below p_zero_pa */
#define RW_PLAUS_F_FROZEN 0x002u  /**< stuck: range (max - min) over the cycle below range_frozen_pa */
#define RW_PLAUS_F_OFFSET 0x004u  /**< pegging offset |o| above offset_max_pa */
#define RW_PLAUS_F_GAIN 0x008u    /**< pegged intake level off the charge-air pressure (or its range) */
#define RW_PLAUS_F_TDC 0x010u     /**< compression and expansion peg to different offsets: TDC offset */
#define RW_PLAUS_F_MISSING 0x020u /**< a gap, too few samples, or samples rejected (NaN, range) */
#define RW_PLAUS_F_CRANK 0x040u   /**< crank angle went backwards or the stream restarted mid-cycle */
#define RW_PLAUS_F_START 0x080u   /**< the cycle did not start at its beginning (power-on, resync) */
#define RW_PLAUS_F_SETTLE 0x100u  /**< one of the cycles after power-on the model needs to settle */
#define RW_PLAUS_N_CHECKS 9u      /**< verdict bits with a hit and a recovery counter (index = bit position) */
#define RW_PLAUS_F_FAULTS 0x07Fu  /**< the bits that are sensor / crank faults */
/** Out of calibration: a live, complete cycle whose speed or peak pressure lies outside the range the
 *  estimator was validated over (rw_plaus_set_valid; inside the accepted range, else its samples are
 *  refused).  Not a fault: reported, and the cycle's wear is credited by the conservative rule of
 *  rw_est (times rw_cal_t ooc_wear_factor), not dropped; counted in rw_plaus_diag_t.ooc. */
#define RW_PLAUS_F_OOC 0x200u
/** rw_plaus_t ooc_dir: which side(s) of the validated range an out-of-calibration cycle lies on */
#define RW_PLAUS_OOC_ABOVE 1u
#define RW_PLAUS_OOC_BELOW 2u
/** The bits whose cycle earns no wear (every bit but RW_PLAUS_F_OOC). */
#define RW_PLAUS_F_NOWEAR 0x1FFu
/** The faults of a wrong signal over the whole cycle: the model's state needs to settle again after
 *  them (the settle_cycles - 1 cycles that follow are flagged SETTLE). */
#define RW_PLAUS_F_SIGNAL (RW_PLAUS_F_DEAD | RW_PLAUS_F_FROZEN | RW_PLAUS_F_OFFSET | RW_PLAUS_F_GAIN | RW_PLAUS_F_TDC)
/** Bookkeeping steps of a verdict, one per sample of the next cycle (counters, windows' reset). */
#define RW_PLAUS_BK_STEPS (RW_PLAUS_N_CHECKS + 1u)

/** Degrees of the volume table: every degree of [RW_PLAUS_TAB_DEG0, + RW_PLAUS_TAB_N); the
 *  expansion at 720 - theta (V is symmetric about TDC). */
#define RW_PLAUS_TAB_DEG0 200u
#define RW_PLAUS_TAB_N 151u /**< 200 .. 350 deg (expansion 370 .. 520 deg) */

/** Calibration (const, flash).  rw_plaus_cal_default() gives the study engine's. */
typedef struct {
    float compression_ratio; /**< geometric compression ratio (V_BDC / V_TDC), > 1 */
    float n_poly;            /**< polytropic exponent of the fit, (1, 1.6) (1.35: Heywood 1988, 9.2) */
    float peg_deg0, peg_deg1; /**< pegging window in the compression [deg], after IVC and before combustion (A) */
    float exp_deg0, exp_deg1; /**< pegging window in the expansion [deg], after combustion and before EVO (E) */
    float lvl_deg0, lvl_deg1; /**< intake-stroke window for the level [deg] (intake valve open, exhaust closed) */
    float p_zero_pa;         /**< a reading whose peak is below this is no cylinder at all (open / short) */
    float p_dead_pa;         /**< peak below this: no compression (dead sensor) */
    float range_frozen_pa;   /**< max - min below this: frozen */
    float offset_max_pa;     /**< |pegging offset| above this: offset fault */
    float lvl_min_pa, lvl_max_pa; /**< plausible pegged intake level without a charge-air pressure [Pa abs] */
    float gain_tol;          /**< |level / charge-air - 1| above this: gain fault (charge-air pressure known) */
    float tdc_max_rel;       /**< |offset_A - offset_E| / (mean pegged p_A + p_E) above this: TDC offset */
    uint16_t min_samples;    /**< fewer accepted samples in a cycle: missing */
    uint8_t settle_cycles;   /**< cycles after power-on flagged SETTLE (the model's start-up transient) */
    uint8_t min_win;         /**< fewest samples a window's fit needs (else the cycle is MISSING) */
} rw_plaus_cal_t;

/** Running sums of one least-squares window: p = a f + o, f = (V / V_c)^-n. */
typedef struct {
    float s_f, s_ff, s_p, s_fp; /**< sums of f, f^2, p, f p */
    uint16_t n;                 /**< samples in it */
    uint8_t done;               /**< solved this cycle */
    uint8_t pad_;
    float a, o;                 /**< the fit (valid when done and n >= min_win) */
} rw_plaus_win_t;

/** Saturating counters (DIAG). */
typedef struct {
    uint16_t cycles;                        /**< verdicts given */
    uint16_t flagged;                       /**< cycles with a bit of RW_PLAUS_F_NOWEAR (no wear credited) */
    uint16_t hits[RW_PLAUS_N_CHECKS];       /**< cycles with bit i */
    uint16_t recovered[RW_PLAUS_N_CHECKS];  /**< cycles with bit i clear after one with it set */
    uint16_t ooc;                           /**< cycles with RW_PLAUS_F_OOC (their wear credited by the rule) */
} rw_plaus_diag_t;

/** State (caller-owned, inside rw_est_model_t). */
typedef struct {
    const rw_plaus_cal_t *cal;
    float f_tab[RW_PLAUS_TAB_N]; /**< (V / V_c)^-n at every degree of the table */
    rw_plaus_win_t win[2];       /**< A (compression), E (expansion) */
    float p_min_pa, p_max_pa;    /**< over the cycle */
    float lvl_sum_pa;            /**< intake window: sum of p */
    float p_charge_pa;           /**< charge-air pressure [Pa abs] (NaN: unknown) */
    float offset_pa;             /**< last pegging offset [Pa] (NaN when not fitted) */
    float level_pa;              /**< last pegged intake level [Pa abs] (NaN when not measured) */
    float tdc_dpa;               /**< last offset_A - offset_E [Pa] (NaN when not fitted) */
    float tdc_rel;               /**< the same relative to the windows' mean pegged pressures */
    float valid_p_max_pa;        /**< validated range (rw_plaus_set_valid): peak pressure [Pa abs] */
    float valid_rpm_min, valid_rpm_max; /**< and speed [rpm] */
    uint16_t n_samples;          /**< accepted this cycle */
    uint16_t lvl_n;              /**< in the intake window */
    uint16_t flags;              /**< verdict of the last completed cycle (RW_PLAUS_F_*) */
    uint16_t pending;            /**< bits known for the cycle in progress (MISSING, CRANK, START) */
    uint16_t cal_flags;          /**< OFFSET / GAIN / TDC / MISSING / OOC of this cycle's fits (valid when
                                      win[1].done; 0 from the close on) */
    uint16_t bk_flags, bk_rec;   /**< the last verdict's bits and recoveries, counted by the next cycle */
    uint8_t settle_left;         /**< cycles still flagged SETTLE */
    uint8_t have_verdict;        /**< flags valid */
    uint8_t bk_i;                /**< next bookkeeping step of the last verdict (> RW_PLAUS_BK_STEPS: none) */
    uint8_t ooc_dir;             /**< the last out-of-calibration check: RW_PLAUS_OOC_ABOVE (peak or speed above
                                      the validated range) | RW_PLAUS_OOC_BELOW (speed below it) */
    rw_plaus_diag_t diag;
} rw_plaus_t;

RW_STATIC_ASSERT(sizeof(rw_plaus_win_t) == 28u, rw_plaus_win_t_size);
RW_STATIC_ASSERT(sizeof(rw_plaus_t) <= 800u, rw_plaus_t_fits_budget);

/** The study engine's calibration (compression ratio 13, IVC 215 deg, SOC 355 deg; the thresholds
 *  of docs/ESTIMATOR.md "Plausibility"). */
void rw_plaus_cal_default(rw_plaus_cal_t *cal);
/** The same, as a constant the estimator's model points to (rw_est_model_init). */
const rw_plaus_cal_t *rw_plaus_cal_study(void);

/**
 * Check cal and reset p (the start of a power-up: the next verdict is START, the following
 * settle_cycles - 1 SETTLE).  stroke_m, rod_m: the crank drive (V from the piston position).
 * @return RW_OK, RW_E_ARG (NULL), RW_E_CONFIG (a field out of its range: p then flags every cycle)
 */
rw_status_t rw_plaus_init(rw_plaus_t *p, const rw_plaus_cal_t *cal, float stroke_m, float rod_m);

/** The crank phase was lost (a resynchronisation): the cycle in progress is flagged START. */
void rw_plaus_restart(rw_plaus_t *p);

/** Charge-air pressure [Pa absolute] for the gain check; NaN: none (the level is then checked
 *  against [lvl_min_pa, lvl_max_pa] only). */
void rw_plaus_set_charge(rw_plaus_t *p, float p_charge_pa);

/** The range the estimator was validated over (rw_cal_t valid_*): a live, complete cycle whose peak
 *  pressure up to the end of window E is above p_max_pa, or whose speed on the first sample past window
 *  E is outside [rpm_min, rpm_max], gets RW_PLAUS_F_OOC.  rw_plaus_init sets no limit (+inf, 0, +inf). */
void rw_plaus_set_valid(rw_plaus_t *p, float p_max_pa, float rpm_min, float rpm_max);

/** The windowed part of rw_plaus_sample (crank below RW_PLAUS_WIN_END_DEG).  Internal. */
void rw_plaus_sample_win(rw_plaus_t *p, float crank_deg, float p_pa, float speed_rpm);

/** The crank angle below which rw_plaus_sample_win has work (the windows and the fits) [deg]. */
#define RW_PLAUS_WIN_END_DEG 500.0f

/** One accepted sample of the cycle in progress (speed_rpm: the engine speed with it).  O(1): count,
 *  range, and below RW_PLAUS_WIN_END_DEG the windows (inline: on the estimator's sample path). */
static inline void rw_plaus_sample(rw_plaus_t *p, float crank_deg, float p_pa, float speed_rpm)
{
    p->n_samples = (uint16_t)(p->n_samples + (p->n_samples != 0xFFFFu ? 1u : 0u));
    if (p_pa < p->p_min_pa) {
        p->p_min_pa = p_pa;
    }
    if (p_pa > p->p_max_pa) {
        p->p_max_pa = p_pa;
    }
    if (crank_deg < RW_PLAUS_WIN_END_DEG) {
        rw_plaus_sample_win(p, crank_deg, p_pa, speed_rpm);
    }
}

/** Mark the cycle in progress (bits RW_PLAUS_F_MISSING / RW_PLAUS_F_CRANK), e.g. a gap. */
void rw_plaus_mark(rw_plaus_t *p, uint16_t bits);

/**
 * Close the cycle: the verdict (also in p->flags), counters updated, sums reset for the next.
 * @param rejected samples the input stage rejected for NaN or range in the cycle
 * @param order_rej samples rejected as repeated or backwards in the cycle
 * @return the verdict bits (0 = plausible)
 */
uint16_t rw_plaus_cycle_end(rw_plaus_t *p, uint32_t rejected, uint32_t order_rej);

/** Bits already known for the cycle in progress (0: nothing against it so far). */
uint16_t rw_plaus_pending(const rw_plaus_t *p);

#endif /* RW_PLAUS_H */
