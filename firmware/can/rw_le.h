/**
 * @file rw_le.h
 * @brief Little-endian byte order of the CAN payloads and the flash record.
 *
 * J1939 transmits multi-byte parameters least significant byte first
 * (SAE J1939-71, 5.1.2); the wear record in flash uses the same order so that
 * one set of helpers serves the protocol (rw_proto), the record store
 * (rw_nvm) and the service (rw_svc).  p must point at 2 or 4 writable /
 * readable bytes; no alignment is required.  Freestanding, O(1).
 */
#ifndef RW_LE_H
#define RW_LE_H

#include <stdint.h>

static inline void rw_le_put_u16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)(v >> 8);
}

static inline void rw_le_put_u32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)((v >> 8) & 0xFFu);
    p[2] = (uint8_t)((v >> 16) & 0xFFu);
    p[3] = (uint8_t)(v >> 24);
}

static inline uint16_t rw_le_get_u16(const uint8_t *p)
{
    return (uint16_t)((uint16_t)p[0] | (uint16_t)((uint16_t)p[1] << 8));
}

static inline uint32_t rw_le_get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

#endif /* RW_LE_H */
