/**
 * @file socketcan.h
 * @brief Linux SocketCAN backend of rw_hal_can_t (host only).
 *
 * hal/posix/socketcan.c is the only file of the project that includes Linux
 * headers.  One raw CAN socket per context, opened non-blocking:
 *  - CAN_RAW_FILTER from set_filters (29-bit / 11-bit match, RTR excluded);
 *  - CAN_RAW_ERR_FILTER = all error classes: error frames arrive as frames
 *    with RW_CAN_F_ERR and also drive the reported bus state;
 *  - CAN_RAW_FD_FRAMES when asked and the interface's MTU allows CAN FD;
 *  - SO_TIMESTAMP: each received frame carries the kernel's receive time,
 *    converted to the CLOCK_MONOTONIC base of rw_socketcan_time();
 *  - SO_RCVBUF(FORCE) 4 MiB: room for bursts while the process is not scheduled;
 *  - SO_RXQ_OVFL: the kernel's count of frames dropped on this socket's
 *    receive queue, reported as rw_can_bus_t.rx_dropped.
 *
 * Errors, Zephyr style: rw_socketcan_open() returns 0 or -errno and closes
 * the socket on every failure path.  Through the HAL struct the calls
 * return rw_status_t values (EAGAIN / EWOULDBLOCK / ENOBUFS -> RW_E_FULL,
 * ENETDOWN and other failures -> RW_E_IO) and keep -errno of the last
 * failure in last_errno.  Nothing blocks except wait() (poll on the socket).
 * Not thread-safe per context.
 */
#ifndef RW_SOCKETCAN_H
#define RW_SOCKETCAN_H

#include "rw_hal_can.h"

typedef struct {
    int fd;          /**< -1 when closed */
    int fd_frames;   /**< 1 when CAN FD frames can be sent and received */
    int last_errno;  /**< -errno of the last failed call (0 = none) */
    int pad_;
    rw_can_bus_t bus;
    char ifname[16];
} rw_socketcan_t;

/**
 * Open a raw CAN socket on ifname (e.g. "vcan0"), non-blocking.
 * @param want_fd 1: enable CAN FD when the interface supports it (sc->fd_frames tells)
 * @return 0, or -errno (-ENODEV: no such interface, -EAFNOSUPPORT: the kernel has no CAN,
 *         -ENAMETOOLONG ...); on failure the socket is closed and sc->fd = -1
 */
int rw_socketcan_open(rw_socketcan_t *sc, const char *ifname, int want_fd);

/** Close (idempotent). */
void rw_socketcan_close(rw_socketcan_t *sc);

/** Fill *can with the HAL functions on sc (sc must stay open while used). */
void rw_socketcan_hal(rw_socketcan_t *sc, rw_hal_can_t *can);

/** CLOCK_MONOTONIC time source in microseconds. */
void rw_socketcan_time(rw_hal_time_t *t);

#endif /* RW_SOCKETCAN_H */
