/* In-memory CAN bus with fault injection.  See loopback.h. */
#include "loopback.h"

static int filter_pass(const rw_loopback_port_t *p, const rw_can_frame_t *f)
{
    uint32_t i;
    uint8_t ext = (f->flags & RW_CAN_F_EXT) ? 1u : 0u;
    if ((f->flags & RW_CAN_F_ERR) != 0u || p->n_filt == 0u) {
        return 1;
    }
    for (i = 0u; i < p->n_filt && i < RW_CAN_MAX_FILTERS; ++i) {
        if (p->filt[i].ext == ext && (f->id & p->filt[i].mask) == (p->filt[i].id & p->filt[i].mask)) {
            return 1;
        }
    }
    return 0;
}

static void port_push(rw_loopback_port_t *p, const rw_can_frame_t *f, uint64_t t_us)
{
    uint32_t tail;
    if (!filter_pass(p, f)) {
        return;
    }
    if (p->count >= RW_LOOPBACK_QLEN) {
        rw_sat_inc_u32(&p->bus.rx_dropped);
        return;
    }
    tail = ((uint32_t)p->head + (uint32_t)p->count) % RW_LOOPBACK_QLEN;
    rw_can_frame_copy(&p->q[tail], f);
    p->q[tail].t_us = t_us;
    p->count = (uint16_t)(p->count + 1u);
}

/* put f on the bus from port `from` (RW_LOOPBACK_PORTS = an outside node) */
static void bus_deliver(rw_loopback_bus_t *b, const rw_can_frame_t *f, uint32_t from)
{
    rw_can_frame_t g;
    uint32_t i;
    rw_can_frame_copy(&g, f);
    rw_sat_inc_u32(&b->frames_sent);
    if (b->faults.drop_every != 0u && (b->frames_sent % b->faults.drop_every) == 0u) {
        return;
    }
    if (b->faults.corrupt_next != 0u && (g.flags & RW_CAN_F_ERR) == 0u) {
        b->faults.corrupt_next--;
        if (g.len > 2u) {
            g.data[2] ^= 0x01u;
        }
    }
    for (i = 0u; i < RW_LOOPBACK_PORTS; ++i) {
        if (i != from) {
            port_push(&b->port[i], &g, b->now_us);
        }
    }
}

static int lb_send(void *ctx, const rw_can_frame_t *f)
{
    rw_loopback_port_t *p = (rw_loopback_port_t *)ctx;
    rw_loopback_bus_t *b;
    if (p == NULL || f == NULL || p->owner == NULL) {
        return RW_E_ARG;
    }
    b = p->owner;
    if (!rw_can_len_valid(f->len, (f->flags & RW_CAN_F_FD) != 0u) || (f->flags & RW_CAN_F_ERR) != 0u ||
        f->id > ((f->flags & RW_CAN_F_EXT) ? 0x1FFFFFFFu : 0x7FFu)) {
        return RW_E_ARG;
    }
    if (b->faults.tx_down != 0u || b->state >= (uint8_t)RW_CAN_STATE_BUSOFF) {
        rw_sat_inc_u32(&p->bus.io_errors);
        return RW_E_IO;
    }
    if (b->faults.tx_busy_next != 0u) {
        b->faults.tx_busy_next--;
        rw_sat_inc_u32(&p->bus.tx_busy);
        return RW_E_FULL;
    }
    bus_deliver(b, f, (uint32_t)(p - b->port));
    return RW_OK;
}

static int lb_recv(void *ctx, rw_can_frame_t *f)
{
    rw_loopback_port_t *p = (rw_loopback_port_t *)ctx;
    if (p == NULL || f == NULL) {
        return RW_E_ARG;
    }
    if (p->count == 0u) {
        return 0;
    }
    rw_can_frame_copy(f, &p->q[p->head]);
    p->head = (uint16_t)(((uint32_t)p->head + 1u) % RW_LOOPBACK_QLEN);
    p->count = (uint16_t)(p->count - 1u);
    return 1;
}

static int lb_set_filters(void *ctx, const rw_can_filter_t *filt, uint32_t n)
{
    rw_loopback_port_t *p = (rw_loopback_port_t *)ctx;
    uint32_t i;
    if (p == NULL || n > RW_CAN_MAX_FILTERS || (n > 0u && filt == NULL)) {
        return RW_E_ARG;
    }
    for (i = 0u; i < n; ++i) {
        p->filt[i] = filt[i];
    }
    p->n_filt = n;
    return RW_OK;
}

static int lb_get_bus(void *ctx, rw_can_bus_t *bus)
{
    const rw_loopback_port_t *p = (const rw_loopback_port_t *)ctx;
    if (p == NULL || bus == NULL || p->owner == NULL) {
        return RW_E_ARG;
    }
    *bus = p->bus;
    bus->state = p->owner->state;
    return RW_OK;
}

static uint64_t lb_now_us(void *ctx)
{
    const rw_loopback_bus_t *b = (const rw_loopback_bus_t *)ctx;
    return b != NULL ? b->now_us : 0u;
}

void rw_loopback_init(rw_loopback_bus_t *bus)
{
    uint32_t i;
    uint32_t k;
    if (bus == NULL) {
        return;
    }
    for (i = 0u; i < RW_LOOPBACK_PORTS; ++i) {
        rw_loopback_port_t *p = &bus->port[i];
        p->owner = bus;
        p->n_filt = 0u;
        p->head = 0u;
        p->count = 0u;
        p->bus.rx_dropped = 0u;
        p->bus.tx_busy = 0u;
        p->bus.io_errors = 0u;
        p->bus.state = (uint8_t)RW_CAN_STATE_ACTIVE;
        for (k = 0u; k < 3u; ++k) {
            p->bus.pad_[k] = 0u;
        }
    }
    bus->faults.drop_every = 0u;
    bus->faults.corrupt_next = 0u;
    bus->faults.tx_busy_next = 0u;
    bus->faults.tx_down = 0u;
    bus->now_us = 0u;
    bus->frames_sent = 0u;
    bus->state = (uint8_t)RW_CAN_STATE_ACTIVE;
    for (k = 0u; k < 3u; ++k) {
        bus->pad_[k] = 0u;
    }
}

rw_status_t rw_loopback_port(rw_loopback_bus_t *bus, uint32_t idx, rw_hal_can_t *can)
{
    if (bus == NULL || can == NULL || idx >= RW_LOOPBACK_PORTS) {
        return RW_E_ARG;
    }
    can->ctx = &bus->port[idx];
    can->send = lb_send;
    can->recv = lb_recv;
    can->set_filters = lb_set_filters;
    can->get_bus = lb_get_bus;
    can->wait = NULL;
    return RW_OK;
}

void rw_loopback_time(rw_loopback_bus_t *bus, rw_hal_time_t *t)
{
    if (t != NULL) {
        t->ctx = bus;
        t->now_us = lb_now_us;
    }
}

void rw_loopback_advance_us(rw_loopback_bus_t *bus, uint64_t dt_us)
{
    if (bus != NULL) {
        bus->now_us += dt_us;
    }
}

void rw_loopback_inject_error(rw_loopback_bus_t *bus, uint32_t err_class, uint8_t data1)
{
    rw_can_frame_t f;
    uint32_t i;
    if (bus == NULL) {
        return;
    }
    f.t_us = 0u;
    f.id = err_class & 0x1FFFFFFFu;
    f.flags = RW_CAN_F_ERR;
    f.len = 8u;
    for (i = 0u; i < RW_CAN_MAX_DLEN; ++i) {
        f.data[i] = 0u;
    }
    for (i = 0u; i < sizeof f.pad_; ++i) {
        f.pad_[i] = 0u;
    }
    f.data[1] = data1;
    for (i = 0u; i < RW_LOOPBACK_PORTS; ++i) {
        port_push(&bus->port[i], &f, bus->now_us);
    }
}

void rw_loopback_inject(rw_loopback_bus_t *bus, const rw_can_frame_t *f)
{
    if (bus != NULL && f != NULL) {
        bus_deliver(bus, f, RW_LOOPBACK_PORTS);
    }
}
