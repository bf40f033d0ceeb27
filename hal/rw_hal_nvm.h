/**
 * @file rw_hal_nvm.h
 * @brief Non-volatile memory with flash semantics, as a struct of function
 *        pointers plus a context (littlefs `struct lfs_config` style).
 *
 * Geometry: n_pages pages of page_bytes each, addresses 0 .. n_pages *
 * page_bytes - 1.  Flash semantics, which every backend enforces:
 *  - erase(page) sets every byte of the page to 0xFF;
 *  - program(addr, buf, len) can only clear bits: the new content is
 *    old AND buf.  addr and len are multiples of write_bytes (the program
 *    unit: 4 bytes on an STM32F405 at x32 parallelism);
 *  - read(addr, buf, len) has no alignment rule.
 *
 * Backends:
 *  - hal/sim/nvm_ram.c  : RAM image with power-cut injection (freestanding, unit tests)
 *  - hal/posix/nvm_file.c : a file on the host (build/ringwear-ecu --nvm FILE; host only)
 *  - the target's flash driver (STM32F405 sectors 1..2, 16 KiB each) later.
 *
 * Contract of every function pointer: returns RW_OK (0) or a negative
 * rw_status_t: RW_E_ARG (out of range / misaligned), RW_E_IO (the device
 * failed or lost power: the operation may have taken partial effect).
 * read/program may block for the device's program time (16 us per word on
 * the STM32F405, 100 us max), erase for the page erase time (16 KiB sector:
 * 250 ms typ, 500 ms max at x32; datasheet DS8626, "Flash memory programming").  ctx is the
 * backend's state, owned by the caller; one context is not reentrant.
 */
#ifndef RW_HAL_NVM_H
#define RW_HAL_NVM_H

#include <stdint.h>

#include "rw_port.h"

/** The NVM interface.  Geometry fields are constant after the backend is opened. */
typedef struct {
    void *ctx; /**< backend state, owned by the caller, outlives the struct */
    /** Read len bytes at addr.  RW_OK, RW_E_ARG, RW_E_IO. */
    int (*read)(void *ctx, uint32_t addr, uint8_t *buf, uint32_t len);
    /** Program (AND) len bytes at addr; addr, len multiples of write_bytes.  RW_OK, RW_E_ARG, RW_E_IO. */
    int (*program)(void *ctx, uint32_t addr, const uint8_t *buf, uint32_t len);
    /** Erase page (< n_pages) to 0xFF.  RW_OK, RW_E_ARG, RW_E_IO. */
    int (*erase)(void *ctx, uint32_t page);
    uint32_t page_bytes;  /**< erase unit [bytes] */
    uint32_t n_pages;     /**< pages in the device (the record store uses all of them) */
    uint32_t write_bytes; /**< program unit [bytes]: 1, 2, 4 or 8 */
} rw_hal_nvm_t;

#endif /* RW_HAL_NVM_H */
