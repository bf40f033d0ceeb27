/**
 * @file loopback.h
 * @brief In-memory CAN bus with fault injection, behind rw_hal_can_t
 *        (freestanding; for unit tests on the host and on the target).
 *
 * One rw_loopback_bus_t holds RW_LOOPBACK_PORTS nodes.  A frame sent on one
 * port is delivered, after the bus-level fault injection, to every other
 * open port whose acceptance filters pass it (like a real bus: a sender does
 * not receive its own frames).  Each port has a receive FIFO of
 * RW_LOOPBACK_QLEN frames; a frame arriving at a full FIFO is dropped and
 * counted in that port's rw_can_bus_t.rx_dropped (as SO_RXQ_OVFL reports).
 *
 * Time: the bus owns a manual clock (rw_loopback_advance_us) served through
 * rw_hal_time_t, so tests are deterministic.  Received frames are stamped
 * with the bus time of their send.
 *
 * Memory: all state is in the caller-owned bus struct (about
 * RW_LOOPBACK_PORTS * RW_LOOPBACK_QLEN * 84 bytes).  Not reentrant on one
 * bus; nothing blocks; every function is O(RW_LOOPBACK_PORTS *
 * RW_CAN_MAX_FILTERS) at most.
 */
#ifndef RW_LOOPBACK_H
#define RW_LOOPBACK_H

#include "rw_hal_can.h"

#define RW_LOOPBACK_PORTS 2u
#define RW_LOOPBACK_QLEN 64u

struct rw_loopback_bus;

/** One node on the loopback bus (the ctx of its rw_hal_can_t). */
typedef struct {
    rw_can_frame_t q[RW_LOOPBACK_QLEN];
    rw_can_filter_t filt[RW_CAN_MAX_FILTERS];
    rw_can_bus_t bus;
    struct rw_loopback_bus *owner;
    uint32_t n_filt;
    uint16_t head;  /**< index of the oldest frame */
    uint16_t count; /**< frames queued */
} rw_loopback_port_t;

/** Fault injection settings; all 0 = a perfect bus.  Counts are decremented as used. */
typedef struct {
    uint32_t drop_every;   /**< lose every N-th frame on the bus (0 = never) */
    uint32_t corrupt_next; /**< flip one payload bit (byte 2, bit 0) in the next N frames */
    uint32_t tx_busy_next; /**< the next N sends fail with RW_E_FULL (frame not sent) */
    uint32_t tx_down;      /**< nonzero: sends fail with RW_E_IO (interface down) */
} rw_loopback_faults_t;

typedef struct rw_loopback_bus {
    rw_loopback_port_t port[RW_LOOPBACK_PORTS];
    rw_loopback_faults_t faults;
    uint64_t now_us;       /**< the manual clock */
    uint32_t frames_sent;  /**< frames that reached the bus (before drop_every) */
    uint8_t state;         /**< rw_can_state_t reported by get_bus on every port */
    uint8_t pad_[3];
} rw_loopback_bus_t;

/** Reset the bus: every port open, no filters, clock 0, no faults. */
void rw_loopback_init(rw_loopback_bus_t *bus);

/** Fill *can with port idx (< RW_LOOPBACK_PORTS) of bus.  RW_OK or RW_E_ARG. */
rw_status_t rw_loopback_port(rw_loopback_bus_t *bus, uint32_t idx, rw_hal_can_t *can);

/** Fill *t with the bus clock. */
void rw_loopback_time(rw_loopback_bus_t *bus, rw_hal_time_t *t);

/** Advance the bus clock. */
void rw_loopback_advance_us(rw_loopback_bus_t *bus, uint64_t dt_us);

/** Deliver an error frame (class bits RW_CAN_ERR_*, controller detail byte data1) to every port. */
void rw_loopback_inject_error(rw_loopback_bus_t *bus, uint32_t err_class, uint8_t data1);

/** Put a frame on the bus as if sent by a node outside the ports (delivered to all ports,
 *  subject to faults and filters); used to inject frames the HAL would refuse to send. */
void rw_loopback_inject(rw_loopback_bus_t *bus, const rw_can_frame_t *f);

#endif /* RW_LOOPBACK_H */
