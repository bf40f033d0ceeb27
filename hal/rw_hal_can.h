/**
 * @file rw_hal_can.h
 * @brief CAN interface and time source of the ECU, as structs of function
 *        pointers plus a context (littlefs / libcanard / Zephyr style).
 *
 * The application (firmware/app/rw_app) is given one rw_hal_can_t and one
 * rw_hal_time_t at init and never knows which backend is behind them:
 *  - hal/sim/loopback.c  : in-memory bus with fault injection (freestanding, unit tests)
 *  - hal/posix/socketcan.c : Linux SocketCAN raw socket (host only; the one file with Linux headers)
 *  - a target driver (bxCAN) later.
 *
 * Contract of every function pointer:
 *  - never blocks (except wait(), which is the idle hook the main loop may
 *    call between polls and is never called by rw_app);
 *  - returns an int: >= 0 success (recv: 1 = a frame was returned, 0 = no
 *    frame pending), < 0 an rw_status_t: RW_E_FULL = transmit queue full /
 *    would block (the frame was NOT sent; retry later, it is counted),
 *    RW_E_IO = interface down or another I/O failure, RW_E_ARG = bad argument;
 *  - ctx is the backend's own state, owned by the caller; one context is
 *    not reentrant (call from one thread / one priority level).
 */
#ifndef RW_HAL_CAN_H
#define RW_HAL_CAN_H

#include <stdint.h>

#include "rw_port.h"

#define RW_CAN_MAX_DLEN 64u /**< CAN FD payload bytes */

/* rw_can_frame_t.flags */
#define RW_CAN_F_EXT 0x01u  /**< 29-bit identifier */
#define RW_CAN_F_FD 0x02u   /**< CAN FD frame (len may be 0..8,12,16,20,24,32,48,64) */
#define RW_CAN_F_BRS 0x04u  /**< FD bit-rate switch */
#define RW_CAN_F_RTR 0x08u  /**< remote request (classic only) */
#define RW_CAN_F_ERR 0x10u  /**< error frame: id holds the RW_CAN_ERR_* class bits, data the details */

/* error classes in rw_can_frame_t.id when RW_CAN_F_ERR (values of linux/can/error.h) */
#define RW_CAN_ERR_TX_TIMEOUT 0x001u
#define RW_CAN_ERR_LOSTARB 0x002u
#define RW_CAN_ERR_CRTL 0x004u      /**< controller problem: data[1] has the RW_CAN_ERR_CRTL_* bits */
#define RW_CAN_ERR_PROT 0x008u      /**< protocol violation (bit, form, stuff error ...) */
#define RW_CAN_ERR_TRX 0x010u
#define RW_CAN_ERR_ACK 0x020u
#define RW_CAN_ERR_BUSOFF 0x040u
#define RW_CAN_ERR_BUSERROR 0x080u
#define RW_CAN_ERR_RESTARTED 0x100u
#define RW_CAN_ERR_CRTL_RX_OVERFLOW 0x01u
#define RW_CAN_ERR_CRTL_TX_OVERFLOW 0x02u
#define RW_CAN_ERR_CRTL_RX_WARNING 0x04u
#define RW_CAN_ERR_CRTL_TX_WARNING 0x08u
#define RW_CAN_ERR_CRTL_RX_PASSIVE 0x10u
#define RW_CAN_ERR_CRTL_TX_PASSIVE 0x20u
#define RW_CAN_ERR_CRTL_ACTIVE 0x40u

/** One CAN or CAN FD frame. */
typedef struct {
    uint64_t t_us;   /**< receive time [us] in the backend's time base (0 if unknown); ignored on send */
    uint32_t id;     /**< 11- or 29-bit identifier (no flag bits), or error class bits */
    uint8_t flags;   /**< RW_CAN_F_* */
    uint8_t len;     /**< payload bytes, <= RW_CAN_MAX_DLEN (<= 8 unless RW_CAN_F_FD) */
    uint8_t data[RW_CAN_MAX_DLEN];
    uint8_t pad_[10]; /**< explicit padding to a multiple of 8, keep 0 */
} rw_can_frame_t;
RW_STATIC_ASSERT(sizeof(rw_can_frame_t) == 88, rw_can_frame_t_size);

/**
 * Copy a frame.  Use this instead of struct assignment on the firmware side:
 * GCC lowers an 88-byte struct copy to a memcpy() call, and the freestanding
 * target image has no libc.  The volatile byte stores keep the loop from
 * being turned back into memcpy by -ftree-loop-distribute-patterns.
 */
static inline void rw_can_frame_copy(rw_can_frame_t *dst, const rw_can_frame_t *src)
{
    uint32_t i;
    dst->t_us = src->t_us;
    dst->id = src->id;
    dst->flags = src->flags;
    dst->len = src->len;
    for (i = 0u; i < RW_CAN_MAX_DLEN; ++i) {
        ((volatile uint8_t *)dst->data)[i] = src->data[i];
    }
    for (i = 0u; i < sizeof dst->pad_; ++i) {
        dst->pad_[i] = 0u;
    }
}

/** Acceptance filter: a frame passes when (frame.id & mask) == (id & mask) and its EXT flag equals ext. */
typedef struct {
    uint32_t id;
    uint32_t mask;
    uint8_t ext;     /**< 1: 29-bit frames, 0: 11-bit frames */
    uint8_t pad_[3];
} rw_can_filter_t;
RW_STATIC_ASSERT(sizeof(rw_can_filter_t) == 12, rw_can_filter_t_size);

#define RW_CAN_MAX_FILTERS 16u /**< most filters set_filters accepts */

/** Controller / interface state, worst first after DOWN. */
typedef enum {
    RW_CAN_STATE_ACTIVE = 0,  /**< error active */
    RW_CAN_STATE_WARNING = 1, /**< an error counter >= 96 */
    RW_CAN_STATE_PASSIVE = 2, /**< an error counter >= 128 */
    RW_CAN_STATE_BUSOFF = 3,
    RW_CAN_STATE_DOWN = 4     /**< interface down / not open */
} rw_can_state_t;

/** Bus state and the backend's own cumulative counters (saturating). */
typedef struct {
    uint32_t rx_dropped;   /**< frames the backend / kernel dropped before we read them (SO_RXQ_OVFL) */
    uint32_t tx_busy;      /**< sends refused because the queue was full (EAGAIN / ENOBUFS) */
    uint32_t io_errors;    /**< other failed calls (ENETDOWN ...) */
    uint8_t state;         /**< rw_can_state_t */
    uint8_t pad_[3];
} rw_can_bus_t;
RW_STATIC_ASSERT(sizeof(rw_can_bus_t) == 16, rw_can_bus_t_size);

/** The CAN interface.  All functions are non-blocking except wait(). */
typedef struct {
    void *ctx; /**< backend state, owned by the caller, outlives the struct */
    /** Send one frame.  RW_OK, RW_E_FULL (not sent), RW_E_IO, RW_E_ARG (bad len/flags). */
    int (*send)(void *ctx, const rw_can_frame_t *f);
    /** Take one received frame (data or error frame): 1 = *f filled, 0 = none pending, < 0 error. */
    int (*recv)(void *ctx, rw_can_frame_t *f);
    /** Replace the acceptance filters (n <= RW_CAN_MAX_FILTERS; n = 0 accepts all).  Error frames
     *  are always delivered.  RW_OK or < 0. */
    int (*set_filters)(void *ctx, const rw_can_filter_t *filt, uint32_t n);
    /** Current bus state and backend counters.  RW_OK or < 0. */
    int (*get_bus)(void *ctx, rw_can_bus_t *bus);
    /** Idle hook for the main loop: return when a frame may be pending or after timeout_us.
     *  The only call that may block; NULL when the backend has nothing to wait on. */
    int (*wait)(void *ctx, uint32_t timeout_us);
} rw_hal_can_t;

/** Monotonic time source. */
typedef struct {
    void *ctx;
    /** Microseconds since an arbitrary origin, monotonic, never blocks. */
    uint64_t (*now_us)(void *ctx);
} rw_hal_time_t;

/** Payload length for a DLC code 0..15 (CAN FD table); 0xFF for > 15. Pure, O(1). */
static inline uint8_t rw_can_dlc_to_len(uint8_t dlc)
{
    static const uint8_t t[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
    return dlc < 16u ? t[dlc] : (uint8_t)0xFFu;
}

/** 1 when len is a valid payload length (classic: 0..8; FD: also 12..64 on the DLC table). */
static inline int rw_can_len_valid(uint8_t len, int fd)
{
    if (len <= 8u) {
        return 1;
    }
    return fd && (len == 12u || len == 16u || len == 20u || len == 24u || len == 32u || len == 48u ||
                  len == 64u);
}

#endif /* RW_HAL_CAN_H */
