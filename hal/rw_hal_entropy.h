/**
 * @file rw_hal_entropy.h
 * @brief Entropy source, as a struct of function pointers plus a context.
 *
 * Used by the service (rw_svc) to make its challenges unpredictable.
 * Backends: the target's TRNG (STM32F405 RNG peripheral, RM0090 24), the
 * host's /dev/urandom (build/ringwear-ecu), a seeded generator in tests.
 *
 * Contract: fill(ctx, buf, len) writes len bytes (len <= 64) and returns
 * RW_OK, or a negative rw_status_t (RW_E_IO) when the source failed; it never
 * blocks.  A source whose fill is NULL is absent.  ctx is the backend's state,
 * owned by the caller; one context is not reentrant.
 */
#ifndef RW_HAL_ENTROPY_H
#define RW_HAL_ENTROPY_H

#include <stdint.h>

#include "rw_port.h"

typedef struct {
    void *ctx;                                          /**< backend state, owned by the caller */
    int (*fill)(void *ctx, uint8_t *buf, uint32_t len); /**< RW_OK or < 0; never blocks */
} rw_hal_entropy_t;

#endif /* RW_HAL_ENTROPY_H */
