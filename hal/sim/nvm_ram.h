/**
 * @file nvm_ram.h
 * @brief NVM backend on a caller-owned RAM image with flash semantics and
 *        power-cut injection (freestanding; unit tests on host and target).
 *
 * Operations are counted: one per erased page and one per program unit
 * (write_bytes), so a program call of len bytes is len / write_bytes
 * operations, done in address order as a flash controller does them.  With
 * cut_at = k > 0 the k-th operation from the last arm is interrupted: the
 * operations before it complete, the k-th takes no effect (tear = 0) or a
 * partial one (tear = 1: a program clears only a pseudo-random subset of
 * the bits it should clear, an erase sets only a pseudo-random subset of
 * bits), and it and every later call fail with RW_E_IO until
 * rw_nvm_ram_power_on() (power is back; the image keeps what was done).
 * Reads work while powered.
 *
 * Memory: the image (n_pages * page_bytes bytes) and this struct, both the
 * caller's.  Every call is O(len) or O(page_bytes).  Not reentrant.
 */
#ifndef RW_NVM_RAM_H
#define RW_NVM_RAM_H

#include "rw_hal_nvm.h"

typedef struct {
    uint8_t *mem;          /**< the image, n_pages * page_bytes bytes (caller-owned) */
    uint32_t page_bytes, n_pages, write_bytes;
    uint32_t ops;          /**< operations done since the last rw_nvm_ram_arm (incl. a torn one) */
    uint32_t cut_at;       /**< 0: never; k: the k-th operation is cut */
    uint32_t rng;          /**< xorshift32 state of the tearing pattern, != 0 */
    uint32_t n_erase, n_program_units, n_read; /**< totals since init (statistics) */
    uint8_t tear;          /**< 1: the cut operation takes a partial effect */
    uint8_t powered;       /**< 0 after a cut */
    uint8_t pad_[2];
} rw_nvm_ram_t;
RW_STATIC_ASSERT(sizeof(rw_nvm_ram_t) <= 64, rw_nvm_ram_t_fits);

/** Set up an image (not erased: call rw_nvm_ram_fill(ram, 0xFF) for a blank device).
 *  @return RW_OK, RW_E_ARG (NULL, zero sizes, write_bytes not 1/2/4/8 or not dividing page_bytes). */
rw_status_t rw_nvm_ram_init(rw_nvm_ram_t *ram, uint8_t *mem, uint32_t page_bytes, uint32_t n_pages,
                            uint32_t write_bytes);
/** Fill *nvm with the interface of ram. */
void rw_nvm_ram_hal(rw_nvm_ram_t *ram, rw_hal_nvm_t *nvm);
/** Set every byte of the image (test set-up, not an operation). */
void rw_nvm_ram_fill(rw_nvm_ram_t *ram, uint8_t v);
/** Count operations from 0 again and cut the cut_at-th (0 = never); seed != 0 picks the tear pattern. */
void rw_nvm_ram_arm(rw_nvm_ram_t *ram, uint32_t cut_at, uint8_t tear, uint32_t seed);
/** Power back on after a cut (the image keeps its content); disarms the cut. */
void rw_nvm_ram_power_on(rw_nvm_ram_t *ram);

#endif /* RW_NVM_RAM_H */
