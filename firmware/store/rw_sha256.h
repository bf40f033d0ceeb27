/**
 * @file rw_sha256.h
 * @brief SHA-256 (FIPS 180-4) and HMAC-SHA-256 (RFC 2104 / FIPS 198-1),
 *        freestanding: no libc, no heap, bounded loops, constant-time compare.
 *
 * Memory: the caller-owned contexts (rw_sha256_t 112 bytes, rw_hmac_sha256_t
 * 288 bytes) and about 300 bytes of stack per call.  Time: O(len), one
 * 64-round compression per 64-byte block (about 3k instructions on a
 * Cortex-M4).  Reentrant (no global state); not constant-time in the message
 * length, which is public.
 */
#ifndef RW_SHA256_H
#define RW_SHA256_H

#include <stdint.h>

#include "rw_port.h"

#define RW_SHA256_BYTES 32u
#define RW_SHA256_BLOCK 64u

typedef struct {
    uint32_t h[8];
    uint64_t n_bytes;     /**< message bytes so far */
    uint8_t buf[RW_SHA256_BLOCK];
    uint32_t fill;        /**< bytes in buf */
    uint32_t pad_;
} rw_sha256_t;
RW_STATIC_ASSERT(sizeof(rw_sha256_t) == 112, rw_sha256_t_size);

void rw_sha256_init(rw_sha256_t *c);
void rw_sha256_update(rw_sha256_t *c, const uint8_t *data, uint32_t len);
void rw_sha256_final(rw_sha256_t *c, uint8_t out[RW_SHA256_BYTES]);
/** One-shot digest. */
void rw_sha256(const uint8_t *data, uint32_t len, uint8_t out[RW_SHA256_BYTES]);

typedef struct {
    rw_sha256_t inner;
    rw_sha256_t outer;
    uint8_t opad_key[RW_SHA256_BLOCK];
} rw_hmac_sha256_t;
RW_STATIC_ASSERT(sizeof(rw_hmac_sha256_t) == 288, rw_hmac_sha256_t_size);

/** Keys longer than 64 bytes are hashed first (RFC 2104). */
void rw_hmac_sha256_init(rw_hmac_sha256_t *c, const uint8_t *key, uint32_t key_len);
void rw_hmac_sha256_update(rw_hmac_sha256_t *c, const uint8_t *data, uint32_t len);
void rw_hmac_sha256_final(rw_hmac_sha256_t *c, uint8_t out[RW_SHA256_BYTES]);
/** One-shot HMAC. */
void rw_hmac_sha256(const uint8_t *key, uint32_t key_len, const uint8_t *data, uint32_t len,
                    uint8_t out[RW_SHA256_BYTES]);

/** 1 when a[0..n) == b[0..n); time depends on n only (no early exit). */
int rw_ct_equal(const uint8_t *a, const uint8_t *b, uint32_t n);

/** Overwrite n bytes with zeros through a volatile pointer (key material on the stack). */
void rw_wipe(void *p, uint32_t n);

#endif /* RW_SHA256_H */
