/* Linux SocketCAN backend.  See socketcan.h.  The only file with Linux headers. */
#define _DEFAULT_SOURCE 1

#include "socketcan.h"

#include <errno.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#define RW_SOCKETCAN_RCVBUF (4 * 1024 * 1024)

#ifndef SO_RXQ_OVFL
#define SO_RXQ_OVFL 40
#endif

static int fail(rw_socketcan_t *sc, int err)
{
    sc->last_errno = -err;
    return -err;
}

int rw_socketcan_open(rw_socketcan_t *sc, const char *ifname, int want_fd)
{
    struct sockaddr_can addr;
    struct ifreq ifr;
    can_err_mask_t errmask = CAN_ERR_MASK;
    int one = 1;
    int e;
    size_t n;
    if (sc == NULL || ifname == NULL) {
        return -EINVAL;
    }
    memset(sc, 0, sizeof *sc);
    sc->fd = -1;
    n = strlen(ifname);
    if (n == 0u || n >= sizeof sc->ifname || n >= IFNAMSIZ) {
        return fail(sc, ENAMETOOLONG);
    }
    memcpy(sc->ifname, ifname, n + 1u);
    sc->fd = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
    if (sc->fd < 0) {
        sc->fd = -1;
        return fail(sc, errno);
    }
    memset(&ifr, 0, sizeof ifr);
    memcpy(ifr.ifr_name, ifname, n + 1u);
    if (ioctl(sc->fd, SIOCGIFINDEX, &ifr) < 0) {
        goto fail_close;
    }
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (setsockopt(sc->fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errmask, sizeof errmask) < 0 ||
        setsockopt(sc->fd, SOL_SOCKET, SO_TIMESTAMP, &one, sizeof one) < 0 ||
        setsockopt(sc->fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one) < 0) {
        goto fail_close;
    }
    /* a deep receive queue absorbs scheduling gaps of the host process (the kernel default holds
     * ~250 CAN frames = 80 ms of a 1-sample-per-degree stream); best effort: FORCE needs CAP_NET_ADMIN */
    {
        int rcvbuf = RW_SOCKETCAN_RCVBUF;
        if (setsockopt(sc->fd, SOL_SOCKET, SO_RCVBUFFORCE, &rcvbuf, sizeof rcvbuf) < 0) {
            (void)setsockopt(sc->fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
        }
    }
    if (want_fd) {
        /* FD needs both the socket option and an FD-capable interface (MTU 72) */
        memset(&ifr, 0, sizeof ifr);
        memcpy(ifr.ifr_name, ifname, n + 1u);
        if (ioctl(sc->fd, SIOCGIFMTU, &ifr) == 0 && ifr.ifr_mtu == (int)CANFD_MTU &&
            setsockopt(sc->fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &one, sizeof one) == 0) {
            sc->fd_frames = 1;
        }
    }
    if (bind(sc->fd, (struct sockaddr *)&addr, sizeof addr) < 0) {
        goto fail_close;
    }
    sc->bus.state = (uint8_t)RW_CAN_STATE_ACTIVE;
    return 0;
fail_close:
    e = errno;
    (void)close(sc->fd);
    sc->fd = -1;
    sc->fd_frames = 0;
    return fail(sc, e);
}

void rw_socketcan_close(rw_socketcan_t *sc)
{
    if (sc != NULL && sc->fd >= 0) {
        (void)close(sc->fd);
        sc->fd = -1;
        sc->bus.state = (uint8_t)RW_CAN_STATE_DOWN;
    }
}

/* map a failed call's errno to the HAL status and keep the counters */
static int map_errno(rw_socketcan_t *sc, int e, int tx)
{
    sc->last_errno = -e;
    if (e == EAGAIN || e == EWOULDBLOCK || e == ENOBUFS) {
        if (tx) {
            rw_sat_inc_u32(&sc->bus.tx_busy);
        }
        return (int)RW_E_FULL;
    }
    if (e == ENETDOWN || e == ENODEV || e == ENXIO) {
        sc->bus.state = (uint8_t)RW_CAN_STATE_DOWN;
    }
    rw_sat_inc_u32(&sc->bus.io_errors);
    return (int)RW_E_IO;
}

static int sc_send(void *ctx, const rw_can_frame_t *f)
{
    rw_socketcan_t *sc = (rw_socketcan_t *)ctx;
    struct canfd_frame cf;
    size_t size;
    ssize_t w;
    int fd_frame;
    if (sc == NULL || f == NULL || sc->fd < 0) {
        return (int)RW_E_ARG;
    }
    fd_frame = (f->flags & RW_CAN_F_FD) != 0u;
    if ((f->flags & RW_CAN_F_ERR) != 0u || !rw_can_len_valid(f->len, fd_frame) || (fd_frame && !sc->fd_frames) ||
        f->id > (((f->flags & RW_CAN_F_EXT) != 0u) ? CAN_EFF_MASK : CAN_SFF_MASK)) {
        return (int)RW_E_ARG;
    }
    memset(&cf, 0, sizeof cf);
    cf.can_id = f->id | (((f->flags & RW_CAN_F_EXT) != 0u) ? CAN_EFF_FLAG : 0u) |
                (((f->flags & RW_CAN_F_RTR) != 0u && !fd_frame) ? CAN_RTR_FLAG : 0u);
    cf.len = f->len;
    if (fd_frame && (f->flags & RW_CAN_F_BRS) != 0u) {
        cf.flags = CANFD_BRS;
    }
    memcpy(cf.data, f->data, f->len);
    size = fd_frame ? CANFD_MTU : CAN_MTU;
    w = write(sc->fd, &cf, size);
    if (w == (ssize_t)size) {
        if (sc->bus.state == (uint8_t)RW_CAN_STATE_DOWN) {
            sc->bus.state = (uint8_t)RW_CAN_STATE_ACTIVE;
        }
        return (int)RW_OK;
    }
    if (w >= 0) { /* a short write of a CAN frame cannot happen; count it as I/O failure */
        return map_errno(sc, EIO, 1);
    }
    return map_errno(sc, errno, 1);
}

static uint64_t mono_us(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0) {
        return 0u;
    }
    return (uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u;
}

/* a kernel receive time (CLOCK_REALTIME) expressed in the CLOCK_MONOTONIC base */
static uint64_t rt_to_mono_us(const struct timeval *tv)
{
    struct timespec rt;
    uint64_t t_rt = (uint64_t)tv->tv_sec * 1000000u + (uint64_t)tv->tv_usec;
    uint64_t now_m = mono_us();
    uint64_t now_rt;
    if (clock_gettime(CLOCK_REALTIME, &rt) != 0) {
        return now_m;
    }
    now_rt = (uint64_t)rt.tv_sec * 1000000u + (uint64_t)rt.tv_nsec / 1000u;
    if (t_rt > now_rt || now_rt - t_rt > now_m) {
        return now_m;
    }
    return now_m - (now_rt - t_rt);
}

static void track_error_state(rw_socketcan_t *sc, const struct canfd_frame *cf)
{
    canid_t cls = cf->can_id & CAN_ERR_MASK;
    if ((cls & CAN_ERR_BUSOFF) != 0u) {
        sc->bus.state = (uint8_t)RW_CAN_STATE_BUSOFF;
    } else if ((cls & CAN_ERR_RESTARTED) != 0u) {
        sc->bus.state = (uint8_t)RW_CAN_STATE_ACTIVE;
    } else if ((cls & CAN_ERR_CRTL) != 0u) {
        uint8_t d = cf->data[1];
        if ((d & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0u) {
            sc->bus.state = (uint8_t)RW_CAN_STATE_PASSIVE;
        } else if ((d & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0u) {
            sc->bus.state = (uint8_t)RW_CAN_STATE_WARNING;
        } else if ((d & CAN_ERR_CRTL_ACTIVE) != 0u) {
            sc->bus.state = (uint8_t)RW_CAN_STATE_ACTIVE;
        }
    }
}

static int sc_recv(void *ctx, rw_can_frame_t *f)
{
    rw_socketcan_t *sc = (rw_socketcan_t *)ctx;
    struct canfd_frame cf;
    struct iovec iov;
    struct msghdr msg;
    struct cmsghdr *cm;
    union {
        char buf[CMSG_SPACE(sizeof(struct timeval)) + CMSG_SPACE(sizeof(uint32_t))];
        struct cmsghdr align;
    } ctl;
    ssize_t n;
    if (sc == NULL || f == NULL || sc->fd < 0) {
        return (int)RW_E_ARG;
    }
    memset(&msg, 0, sizeof msg);
    iov.iov_base = &cf;
    iov.iov_len = sizeof cf;
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = ctl.buf;
    msg.msg_controllen = sizeof ctl.buf;
    n = recvmsg(sc->fd, &msg, MSG_DONTWAIT);
    if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK) {
            return 0;
        }
        if (errno == EINTR) {
            return 0;
        }
        return map_errno(sc, errno, 0);
    }
    if ((n != (ssize_t)CAN_MTU && n != (ssize_t)CANFD_MTU) || (msg.msg_flags & MSG_TRUNC) != 0) {
        return map_errno(sc, EPROTO, 0);
    }
    memset(f, 0, sizeof *f);
    for (cm = CMSG_FIRSTHDR(&msg); cm != NULL; cm = CMSG_NXTHDR(&msg, cm)) {
        if (cm->cmsg_level == SOL_SOCKET && cm->cmsg_type == SCM_TIMESTAMP &&
            cm->cmsg_len >= CMSG_LEN(sizeof(struct timeval))) {
            struct timeval tv;
            memcpy(&tv, CMSG_DATA(cm), sizeof tv);
            f->t_us = rt_to_mono_us(&tv);
        } else if (cm->cmsg_level == SOL_SOCKET && cm->cmsg_type == SO_RXQ_OVFL &&
                   cm->cmsg_len >= CMSG_LEN(sizeof(uint32_t))) {
            uint32_t drops;
            memcpy(&drops, CMSG_DATA(cm), sizeof drops);
            sc->bus.rx_dropped = drops; /* the kernel's cumulative count for this socket */
        }
    }
    if (f->t_us == 0u) {
        f->t_us = mono_us();
    }
    f->len = cf.len > (n == (ssize_t)CAN_MTU ? CAN_MAX_DLEN : CANFD_MAX_DLEN)
                 ? (uint8_t)(n == (ssize_t)CAN_MTU ? CAN_MAX_DLEN : CANFD_MAX_DLEN)
                 : cf.len;
    memcpy(f->data, cf.data, f->len);
    if ((cf.can_id & CAN_ERR_FLAG) != 0u) {
        f->flags = RW_CAN_F_ERR;
        f->id = cf.can_id & CAN_ERR_MASK;
        track_error_state(sc, &cf);
        return 1;
    }
    if ((cf.can_id & CAN_EFF_FLAG) != 0u) {
        f->flags |= RW_CAN_F_EXT;
        f->id = cf.can_id & CAN_EFF_MASK;
    } else {
        f->id = cf.can_id & CAN_SFF_MASK;
    }
    if (n == (ssize_t)CANFD_MTU) {
        f->flags |= RW_CAN_F_FD;
        if ((cf.flags & CANFD_BRS) != 0u) {
            f->flags |= RW_CAN_F_BRS;
        }
    } else if ((cf.can_id & CAN_RTR_FLAG) != 0u) {
        f->flags |= RW_CAN_F_RTR;
    }
    if (sc->bus.state == (uint8_t)RW_CAN_STATE_DOWN) {
        sc->bus.state = (uint8_t)RW_CAN_STATE_ACTIVE;
    }
    return 1;
}

static int sc_set_filters(void *ctx, const rw_can_filter_t *filt, uint32_t n)
{
    rw_socketcan_t *sc = (rw_socketcan_t *)ctx;
    struct can_filter cfl[RW_CAN_MAX_FILTERS];
    uint32_t i;
    if (sc == NULL || sc->fd < 0 || n > RW_CAN_MAX_FILTERS || (n > 0u && filt == NULL)) {
        return (int)RW_E_ARG;
    }
    for (i = 0u; i < n; ++i) {
        if (filt[i].ext) {
            cfl[i].can_id = (filt[i].id & CAN_EFF_MASK) | CAN_EFF_FLAG;
            cfl[i].can_mask = (filt[i].mask & CAN_EFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG;
        } else {
            cfl[i].can_id = filt[i].id & CAN_SFF_MASK;
            cfl[i].can_mask = (filt[i].mask & CAN_SFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG;
        }
    }
    if (n == 0u) { /* accept everything */
        cfl[0].can_id = 0u;
        cfl[0].can_mask = 0u;
        n = 1u;
    }
    if (setsockopt(sc->fd, SOL_CAN_RAW, CAN_RAW_FILTER, cfl, (socklen_t)(n * sizeof cfl[0])) < 0) {
        return map_errno(sc, errno, 0);
    }
    return (int)RW_OK;
}

static int sc_get_bus(void *ctx, rw_can_bus_t *bus)
{
    const rw_socketcan_t *sc = (const rw_socketcan_t *)ctx;
    if (sc == NULL || bus == NULL) {
        return (int)RW_E_ARG;
    }
    *bus = sc->bus;
    if (sc->fd < 0) {
        bus->state = (uint8_t)RW_CAN_STATE_DOWN;
    }
    return (int)RW_OK;
}

static int sc_wait(void *ctx, uint32_t timeout_us)
{
    rw_socketcan_t *sc = (rw_socketcan_t *)ctx;
    struct pollfd p;
    int r;
    if (sc == NULL || sc->fd < 0) {
        return (int)RW_E_ARG;
    }
    p.fd = sc->fd;
    p.events = POLLIN;
    p.revents = 0;
    r = poll(&p, 1, (int)((timeout_us + 999u) / 1000u));
    if (r < 0 && errno != EINTR) {
        return map_errno(sc, errno, 0);
    }
    return r > 0 ? 1 : 0;
}

void rw_socketcan_hal(rw_socketcan_t *sc, rw_hal_can_t *can)
{
    if (can == NULL) {
        return;
    }
    can->ctx = sc;
    can->send = sc_send;
    can->recv = sc_recv;
    can->set_filters = sc_set_filters;
    can->get_bus = sc_get_bus;
    can->wait = sc_wait;
}

static uint64_t sc_now_us(void *ctx)
{
    (void)ctx;
    return mono_us();
}

void rw_socketcan_time(rw_hal_time_t *t)
{
    if (t != NULL) {
        t->ctx = NULL;
        t->now_us = sc_now_us;
    }
}
