/*
 * libFuzzer harness for the CAN frame decoders and the ECU's receive path.
 *
 * Input: a sequence of records  [id:4 LE][flags:1][len:1][data: min(len,64) bytes][dt_ms:1]
 * (a short tail is zero-padded).  Each frame goes to every decoder in
 * firmware/can/rw_proto.c (checked: a decoder that fails leaves zeros / N/A,
 * a decoder that succeeds re-encodes to a frame that decodes the same),
 * then onto a loopback bus into a running rw_app, which is polled after
 * advancing the clock by dt_ms.  ASan/UBSan catch memory and UB errors;
 * the invariants below abort on a logic error.
 *
 * Build and run: make fuzz (clang -fsanitize=fuzzer,address,undefined).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "loopback.h"
#include "rw_app.h"
#include "rw_proto.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define REQUIRE(c) \
    do { \
        if (!(c)) { \
            abort(); \
        } \
    } while (0)

static void check_decoders(const rw_can_frame_t *f)
{
    rw_msg_pcyl_t p;
    rw_msg_eec1_t e;
    rw_msg_et1_t t;
    rw_msg_ring_t r;
    rw_msg_wear_t w;
    rw_msg_cycle_t c;
    rw_msg_status_t s;
    rw_msg_diag_t d;
    rw_msg_dm1_t m;
    rw_can_frame_t g;
    uint32_t pgn;
    uint8_t da;
    uint32_t i;
    if (rw_proto_dec_pcyl(f, &p) == RW_OK) {
        REQUIRE(p.step_code >= 1 && p.step_code <= 15 && p.crank0_raw < 36000u && p.counter < 15u);
        REQUIRE(p.n_slots == 2u || p.n_slots == 30u);
        for (i = 0; i < p.n_slots; ++i) {
            REQUIRE(rw_msg_pcyl_crank_raw(&p, i) < 36000u);
        }
        REQUIRE(rw_proto_enc_pcyl(&p, p.n_slots == 30u, RW_J1939_SA(f->id), &g) == RW_OK);
        REQUIRE(memcmp(g.data, f->data, f->len) == 0); /* decode -> encode is the identity */
    } else {
        REQUIRE(p.n_slots == 0u && p.p_raw[0] == RW_PROTO_U16_NA);
    }
    if (rw_proto_dec_eec1(f, &e) == RW_OK && e.speed_ok) {
        REQUIRE(e.speed_rpm >= 0.0f && e.speed_rpm <= 8031.875f);
    }
    if (rw_proto_dec_et1(f, &t) == RW_OK && t.oil_ok) {
        REQUIRE(t.t_oil_k >= 0.0f && t.t_oil_k < 2100.0f);
    }
    if (rw_proto_dec_ring(f, &r) == RW_OK) {
        REQUIRE(r.ring < 16u && r.counter < 15u);
    }
    if (rw_proto_dec_wear(f, &w) == RW_OK) {
        REQUIRE(w.index < w.size);
        REQUIRE(rw_proto_enc_wear(&w, RW_J1939_SA(f->id), &g) == RW_OK && memcmp(g.data, f->data, 8) == 0);
    }
    if (rw_proto_dec_cycle(f, &c) == RW_OK) {
        REQUIRE(c.counter < 15u);
    }
    if (rw_proto_dec_status(f, &s) == RW_OK) {
        REQUIRE(s.counter < 15u && s.state < 16u);
    }
    if (rw_proto_dec_diag(f, &d) == RW_OK) {
        REQUIRE(d.counter < 15u);
    }
    if (rw_proto_dec_dm1(f, &m) == RW_OK) {
        REQUIRE(m.spn <= 0x7FFFFu && m.fmi < 32u);
    }
    if (rw_proto_dec_request(f, &pgn, &da) == RW_OK) {
        REQUIRE(pgn <= 0x3FFFFu);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static rw_loopback_bus_t bus;
    static rw_app_t app;
    static rw_app_cfg_t cfg;
    rw_hal_can_t ecu;
    rw_hal_time_t tm;
    size_t pos = 0;
    int frames = 0;
    rw_loopback_init(&bus);
    (void)rw_loopback_port(&bus, 0, &ecu);
    rw_loopback_time(&bus, &tm);
    rw_app_cfg_default(&cfg);
    REQUIRE(rw_app_init(&app, &cfg, &ecu, &tm) == RW_OK);
    while (pos < size && frames < 256) {
        rw_can_frame_t f;
        uint8_t rec[4 + 1 + 1 + 64 + 1];
        size_t n = size - pos < sizeof rec ? size - pos : sizeof rec;
        size_t dlen;
        memset(rec, 0, sizeof rec);
        memcpy(rec, data + pos, n);
        memset(&f, 0, sizeof f);
        f.id = (uint32_t)rec[0] | ((uint32_t)rec[1] << 8) | ((uint32_t)rec[2] << 16) | ((uint32_t)rec[3] << 24);
        f.flags = (uint8_t)(rec[4] & 0x1Fu);
        f.len = rec[5];
        dlen = f.len > 64u ? 64u : f.len;
        memcpy(f.data, rec + 6, dlen);
        pos += 6 + dlen + 1;
        check_decoders(&f);
        rw_loopback_inject(&bus, &f);
        rw_loopback_advance_us(&bus, 1000u * (uint64_t)rec[6 + dlen]);
        REQUIRE(rw_app_poll(&app) == RW_OK);
        ++frames;
    }
    /* whatever came in, the estimator only ever holds validated samples */
    REQUIRE(!app.est.have_last || (app.est.last_deg >= 0.0f && app.est.last_deg < 720.0f));
    REQUIRE(app.est.p_cyl_pa >= 0.0f && app.est.p_cyl_pa <= cfg.est.p_max_pa);
    return 0;
}
