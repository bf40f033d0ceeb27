/**
 * @file rw_wear_rec.h
 * @brief The persistent wear record: liner wear table, per-ring totals,
 *        engine cycles and the service state, as stored by rw_nvm (payload
 *        format RW_WEAR_REC_VERSION).  docs/NVM.md has the byte layout.
 *
 * Ownership: one rw_wear_rec_t lives in rw_svc_t (rw_svc_rec() returns it).
 * The estimator accumulates its wear increments into liner_fm /
 * ring_fm there (or copies its table in before a commit); an authenticated
 * service operation (CLEAR / WRITE / REBASE) changes the same table and
 * increments rw_svc_t.generation, so a copy kept elsewhere must be re-read
 * when the generation changes.
 *
 * Units: wear depth in femtometres (1e-15 m, uint64: 18 km full scale, so a
 * sum of per-cycle increments of 1e-15 m or more never loses an increment).
 * Byte layout: the struct itself, little-endian, natural alignment, no
 * implicit padding (sizes and offsets asserted below); host and target are
 * both little-endian.
 */
#ifndef RW_WEAR_REC_H
#define RW_WEAR_REC_H

#include <stddef.h>
#include <stdint.h>

#include "rw_port.h"

#define RW_WEAR_REC_VERSION 1u   /**< payload format written by this firmware */
#define RW_WEAR_REC_BINS 64u     /**< liner axial bins (from TDC) */
#define RW_WEAR_REC_SECTORS 4u   /**< liner circumferential sectors (thrust, anti-thrust, front, rear) */
#define RW_WEAR_REC_RINGS 5u
#define RW_WEAR_REC_LOG 8u       /**< service log entries kept (ring buffer) */
#define RW_WEAR_FM_PER_PM 1000u  /**< CAN carries picometres */

/** One authenticated service operation (logged only when it succeeded). */
typedef struct {
    uint32_t nonce;    /**< challenge counter of the challenge that authorised it */
    uint32_t value_pm; /**< its argument (WRITE / REBASE) [pm] */
    uint32_t cycles;   /**< engine cycles (low 32 bits of rw_wear_rec_t.cycles) when it was done */
    uint16_t seq;      /**< service operation number (low 16 bits of op_seq after it) */
    uint8_t op_table;  /**< bits 0-3 RW_SVC_OP_*, bits 4-7 table */
    uint8_t index;     /**< entry index argument */
} rw_wear_log_t;
RW_STATIC_ASSERT(sizeof(rw_wear_log_t) == 16, rw_wear_log_t_size);

typedef struct {
    uint16_t version;   /**< RW_WEAR_REC_VERSION */
    uint8_t n_bins;     /**< bins in use (estimator), <= RW_WEAR_REC_BINS; 0 = not yet known */
    uint8_t n_sectors;  /**< sectors in use, <= RW_WEAR_REC_SECTORS */
    uint8_t n_rings;    /**< rings in use, <= RW_WEAR_REC_RINGS */
    uint8_t log_head;   /**< next log entry written */
    uint8_t log_count;  /**< entries used, <= RW_WEAR_REC_LOG */
    uint8_t pad0;
    uint32_t boots;     /**< power-ups that mounted this record's chain */
    uint32_t pad1;
    uint64_t cycles;    /**< engine cycles accumulated */
    uint64_t liner_fm[RW_WEAR_REC_BINS * RW_WEAR_REC_SECTORS]; /**< [bin * SECTORS + sector] liner wear [1e-15 m] */
    uint64_t ring_fm[RW_WEAR_REC_RINGS]; /**< radial wear per ring [1e-15 m] */
    uint32_t nonce_reserved;  /**< service challenges below this may have been issued (next boot starts here) */
    uint32_t op_seq;          /**< service operations done */
    uint32_t auth_fail_total; /**< failed authentications (saturating) */
    uint16_t auth_fail_run;   /**< consecutive failures (persisted at the first and at lockout) */
    uint16_t lockouts;        /**< lockouts entered (saturating) */
    rw_wear_log_t log[RW_WEAR_REC_LOG];
} rw_wear_rec_t;
RW_STATIC_ASSERT(sizeof(rw_wear_rec_t) == 2256, rw_wear_rec_t_size);
RW_STATIC_ASSERT(offsetof(rw_wear_rec_t, cycles) == 16, rw_wear_rec_t_cycles_offset);
RW_STATIC_ASSERT(offsetof(rw_wear_rec_t, liner_fm) == 24, rw_wear_rec_t_liner_offset);
RW_STATIC_ASSERT(offsetof(rw_wear_rec_t, nonce_reserved) == 2112, rw_wear_rec_t_svc_offset);
RW_STATIC_ASSERT(offsetof(rw_wear_rec_t, log) == 2128, rw_wear_rec_t_log_offset);

#endif /* RW_WEAR_REC_H */
