/**
 * @file rw_nvm.h
 * @brief Power-cut-safe record store on flash (docs/NVM.md): the wear table
 *        and the service state survive resets, brown-outs and torn writes.
 *
 * The payload is an opaque byte blob (<= max_payload bytes) plus a 16-bit
 * format version chosen by the caller (firmware/store/rw_wear_rec.h defines the
 * wear record).  Records are appended into fixed-size slots of the NVM's
 * pages, one page after the other, round robin over all n_pages (>= 2): a
 * page is erased only when the store moves into it, and never while it holds
 * the newest valid record.  A slot is
 *
 *   off 0   magic  u32  RW_NVM_MAGIC
 *       4   seq    u32  1, 2, ... (newest wins; 0 and 0xFFFFFFFF never used)
 *       8   len    u16  payload bytes
 *      10   fmt    u16  caller's payload format version
 *      12   crc    u32  CRC-32/IEEE over bytes 0..11 and the payload
 *      16   payload (unprogrammed, i.e. 0xFF, up to the trailer)
 *  slot-8   commit u32  RW_NVM_COMMIT, programmed last
 *  slot-4   ~seq   u32
 *
 * all little-endian.  A commit programs header + payload, then the 8-byte
 * commit trailer; a record counts only with its trailer and its CRC right, so
 * a cut at any program or erase operation leaves either the previous or the
 * new record as the newest valid one (the argument is in docs/NVM.md; the
 * exhaustive power-cut test is tests/firmware/test_nvm.c).
 *
 * Memory: the caller-owned rw_nvm_t (< 128 bytes) and at most 80 bytes of
 * stack; payload buffers are the caller's.  Time: mount reads every slot once
 * (O(n_pages * page_bytes)); a commit is at most one erase plus
 * slot_bytes / write_bytes program units.  Not reentrant on one instance;
 * blocks for as long as the HAL calls block.
 */
#ifndef RW_NVM_H
#define RW_NVM_H

#include <stdint.h>

#include "rw_hal_nvm.h"
#include "rw_port.h"

#define RW_NVM_MAGIC 0x564E5752u  /**< "RWNV" */
#define RW_NVM_COMMIT 0x7A11C0DEu /**< trailer word: the record is complete */
#define RW_NVM_HDR_BYTES 16u
#define RW_NVM_TRAILER_BYTES 8u
#define RW_NVM_MAX_PAYLOAD 16360u /**< largest payload any configuration may use (one slot per 16 KiB page) */
#define RW_NVM_MAX_PAGES 64u      /**< bound of the page loops */
#define RW_NVM_MAX_PAGE_BYTES 131072u
#define RW_NVM_NONE 0xFFFFFFFFu

/** CRC-32/IEEE 802.3 (reflected poly 0xEDB88320, init and xorout 0xFFFFFFFF; check
 *  "123456789" = 0xCBF43926).  16-entry table, 2 lookups per byte. */
uint32_t rw_crc32(const uint8_t *data, uint32_t len);
/** Continue a CRC-32 register (start with 0xFFFFFFFF; the CRC is reg ^ 0xFFFFFFFF). */
uint32_t rw_crc32_update(uint32_t reg, const uint8_t *data, uint32_t len);

/** Saturating counters of the store (also reported over CAN by rw_svc). */
typedef struct {
    uint32_t mounts;          /**< rw_nvm_mount calls */
    uint32_t valid;           /**< valid records seen by the last mount */
    uint32_t corrupt;         /**< slots with a commit trailer but a wrong header / CRC, last mount */
    uint32_t torn;            /**< written slots without a valid trailer (interrupted commits), last mount */
    uint32_t commits;         /**< commits that completed */
    uint32_t commit_errors;   /**< commits that failed (HAL error: the previous record stays the newest) */
    uint32_t erases;          /**< pages erased */
    uint32_t program_units;   /**< write_bytes units programmed */
    uint32_t io_errors;       /**< HAL calls that failed */
} rw_nvm_diag_t;
RW_STATIC_ASSERT(sizeof(rw_nvm_diag_t) == 36, rw_nvm_diag_t_size);

/** Store state (caller-owned). */
typedef struct {
    rw_hal_nvm_t hal;
    rw_nvm_diag_t diag;
    uint32_t max_payload;     /**< bytes, set at init */
    uint32_t slot_bytes;      /**< 16 + align8(max_payload) + 8 */
    uint32_t slots_per_page;
    uint32_t seq;             /**< of the newest valid record, 0 = none */
    uint32_t newest_page;     /**< page of the newest valid record (RW_NVM_NONE when seq == 0) */
    uint32_t wr_page;         /**< page the next commit writes into */
    uint32_t wr_slot;         /**< slot in wr_page the next commit writes; slots_per_page = next page */
    uint8_t mounted;
    uint8_t fault;            /**< 1: the last mount found written slots but no valid record */
    uint8_t pad_[2];
} rw_nvm_t;
RW_STATIC_ASSERT(sizeof(rw_nvm_t) <= 128, rw_nvm_t_fits);

/**
 * Check the geometry (n_pages 2..RW_NVM_MAX_PAGES, write_bytes 1/2/4/8, page_bytes a multiple of 8,
 * <= RW_NVM_MAX_PAGE_BYTES, at least one slot of max_payload per page) and reset the store.
 * hal->ctx is borrowed.  @return RW_OK, RW_E_ARG (NULL), RW_E_CONFIG.
 */
rw_status_t rw_nvm_init(rw_nvm_t *nvm, const rw_hal_nvm_t *hal, uint32_t max_payload);

/**
 * Scan every slot, pick the valid record with the highest sequence number and
 * copy its payload into buf (cap >= max_payload).  Counts corrupt and torn
 * slots.  Never writes the NVM.
 * @return RW_OK with *len, *fmt of the record; RW_OK with *len = 0 on a blank
 *         device (every slot erased: first power-up); RW_E_CORRUPT with
 *         *len = 0 when slots are written but none is valid (nvm->fault = 1:
 *         the caller starts from an empty table and reports it); RW_E_IO when
 *         the HAL failed; RW_E_ARG.
 */
rw_status_t rw_nvm_mount(rw_nvm_t *nvm, uint8_t *buf, uint32_t cap, uint32_t *len, uint16_t *fmt);

/**
 * Append a record (after a mount).  Erases the next page first when the
 * current one is full or its next slot is not blank.  On RW_OK the record is
 * the newest; on any error the previous newest record is still valid (a
 * later commit retries in a fresh slot).
 * @return RW_OK, RW_E_ARG (len > max_payload, not mounted), RW_E_IO, RW_E_FULL
 *         (sequence numbers exhausted: 4e9 commits).
 */
rw_status_t rw_nvm_commit(rw_nvm_t *nvm, const uint8_t *payload, uint32_t len, uint16_t fmt);

/**
 * Take over the newest record found by legacy, a mount of the same NVM in another slot geometry
 * (an older payload size: a store written before a format change), into nvm, initialised but not
 * mounted in its own: nvm continues its sequence numbers, counts it as its newest page and commits
 * next into a fresh page, never legacy's newest one, so a cut before that commit completes leaves
 * the legacy record as it was (found again by the next legacy mount).  @return RW_OK, RW_E_ARG
 * (NULL, legacy not mounted or without a record, other HAL geometry).
 */
rw_status_t rw_nvm_adopt(rw_nvm_t *nvm, const rw_nvm_t *legacy);

/** HAL operations (erases + program units) one commit of len bytes costs without / with a page erase. */
uint32_t rw_nvm_commit_units(const rw_nvm_t *nvm, uint32_t len);

#endif /* RW_NVM_H */
