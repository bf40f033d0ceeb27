/* CAN protocol codecs and E2E: known vectors computed independently
 * (AUTOSAR SWS CRC Library check values for CRC-8/SAE-J1850; frame bytes
 * from a bitwise Python model of PROTOCOL.md, reproduced in the comments). */
#include "rw_model_tests.h"
#include "rw_proto.h"

/* bitwise CRC-8/SAE-J1850, the definition (independent of the table in rw_proto.c) */
static uint8_t crc8_bitwise(const uint8_t *d, uint32_t n)
{
    uint8_t c = 0xFFu;
    uint32_t i;
    int b;
    for (i = 0u; i < n; ++i) {
        c = (uint8_t)(c ^ d[i]);
        for (b = 0; b < 8; ++b) {
            c = (uint8_t)(((c & 0x80u) != 0u) ? ((uint32_t)c << 1) ^ 0x1Du : ((uint32_t)c << 1));
        }
    }
    return (uint8_t)(c ^ 0xFFu);
}

static int bytes_eq(const uint8_t *a, const uint8_t *b, uint32_t n)
{
    uint32_t i;
    for (i = 0u; i < n; ++i) {
        if (a[i] != b[i]) {
            return 0;
        }
    }
    return 1;
}

static void test_crc8_known_vectors(void)
{
    static const uint8_t s123[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    static const uint8_t v1[] = {0x00, 0x00, 0x00, 0x00};
    static const uint8_t v2[] = {0xF2, 0x01, 0x83};
    static const uint8_t v3[] = {0x0F, 0xAA, 0x00, 0x55};
    static const uint8_t v4[] = {0x00, 0xFF, 0x55, 0x11};
    static const uint8_t v5[] = {0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF};
    static const uint8_t v6[] = {0x92, 0x6B, 0x55};
    static const uint8_t v7[] = {0xFF, 0xFF, 0xFF, 0xFF};
    RW_CHECK(rw_crc8_j1850(s123, 9u) == 0x4Bu);
    RW_CHECK(rw_crc8_j1850(v1, 4u) == 0x59u);
    RW_CHECK(rw_crc8_j1850(v2, 3u) == 0x37u);
    RW_CHECK(rw_crc8_j1850(v3, 4u) == 0x79u);
    RW_CHECK(rw_crc8_j1850(v4, 4u) == 0xB8u);
    RW_CHECK(rw_crc8_j1850(v5, 9u) == 0xCBu);
    RW_CHECK(rw_crc8_j1850(v6, 3u) == 0x8Cu);
    RW_CHECK(rw_crc8_j1850(v7, 4u) == 0x74u);
    RW_CHECK(rw_crc8_j1850(s123, 0u) == 0x00u);
}

static void test_crc8_table_matches_bitwise(void)
{
    uint8_t buf[64];
    uint32_t x = 12345u;
    uint32_t n;
    uint32_t i;
    int ok = 1;
    for (i = 0u; i < 64u; ++i) {
        buf[i] = (uint8_t)(i * 7u);
    }
    for (n = 0u; n <= 64u; ++n) {
        for (i = 0u; i < n; ++i) {
            x = x * 1103515245u + 12345u;
            buf[i] = (uint8_t)(x >> 16);
        }
        ok = ok && rw_crc8_j1850(buf, n) == crc8_bitwise(buf, n);
    }
    for (i = 0u; i < 256u; ++i) { /* every single byte: covers every table entry */
        buf[0] = (uint8_t)i;
        ok = ok && rw_crc8_j1850(buf, 1u) == crc8_bitwise(buf, 1u);
    }
    RW_CHECK(ok);
}

static void test_j1939_ids(void)
{
    RW_CHECK(RW_J1939_ID(RW_PRIO_PCYL, RW_PGN_PCYL, RW_SA_ENGINE) == 0x08FF4000u);
    RW_CHECK(RW_J1939_ID(RW_PRIO_EEC1, RW_PGN_EEC1, 0u) == 0x0CF00400u);
    RW_CHECK(RW_J1939_ID(RW_PRIO_ET1, RW_PGN_ET1, 0u) == 0x18FEEE00u);
    RW_CHECK(RW_J1939_ID(RW_PRIO_OUT, RW_PGN_DM1, RW_SA_RINGWEAR) == 0x18FECAA0u);
    RW_CHECK(RW_J1939_ID(RW_PRIO_STATUS, RW_PGN_STATUS, RW_SA_RINGWEAR) == 0x10FF23A0u);
    RW_CHECK(RW_J1939_PGN(0x18EAA0F9u) == RW_PGN_REQUEST); /* PDU1: DA A0 is not part of the PGN */
    RW_CHECK(RW_J1939_PGN(0x18FEEE00u) == RW_PGN_ET1);
    RW_CHECK(RW_J1939_SA(0x18EAA0F9u) == 0xF9u && RW_J1939_PS(0x18EAA0F9u) == 0xA0u);
}

static void test_pcyl_classic_vector(void)
{
    /* crank 359.00 deg (17950), step 1 deg (code 2), counter 5, 13.30 / 13.25 MPa; the CRC over data ID
     * 0xFF40 (cylinder 1) computed independently (a bitwise CRC-8/SAE-J1850 in Python) */
    static const uint8_t want[8] = {0xAE, 0x25, 0x1E, 0x46, 0xE8, 0x67, 0x84, 0x67};
    rw_msg_pcyl_t m;
    rw_msg_pcyl_t d;
    rw_can_frame_t f;
    uint32_t i;
    for (i = 0u; i < RW_PROTO_PCYL_FD_SLOTS; ++i) {
        m.p_raw[i] = 0u;
    }
    m.crank0_raw = 17950u;
    m.step_code = 2u;
    m.n_slots = 2u;
    m.counter = 5u;
    m.cyl = 0u;
    m.p_raw[0] = rw_proto_p_to_raw(13.3e6f);
    m.p_raw[1] = rw_proto_p_to_raw(13.25e6f);
    RW_CHECK(rw_proto_enc_pcyl(&m, 0, RW_SA_ENGINE, &f) == RW_OK);
    RW_CHECK(f.id == 0x08FF4000u && f.flags == RW_CAN_F_EXT && f.len == 8u);
    RW_CHECK(bytes_eq(f.data, want, 8u));
    RW_CHECK(rw_proto_dec_pcyl(&f, &d) == RW_OK && d.cyl == 0u);
    {
        /* cylinder 8: PGN 0xFF47, its own data ID (cylinder 1's frame under it fails the CRC) */
        rw_can_frame_t g;
        rw_msg_pcyl_t d8;
        rw_can_frame_copy(&g, &f);
        g.id = 0x08FF4700u;
        RW_CHECK(rw_proto_dec_pcyl(&g, &d8) == RW_E_CORRUPT);
        m.cyl = 7u;
        RW_CHECK(rw_proto_enc_pcyl(&m, 0, RW_SA_ENGINE, &g) == RW_OK && g.id == 0x08FF4700u);
        RW_CHECK(rw_proto_dec_pcyl(&g, &d8) == RW_OK && d8.cyl == 7u && d8.p_raw[0] == d.p_raw[0]);
        m.cyl = (uint8_t)RW_PROTO_MAX_CYL;
        RW_CHECK(rw_proto_enc_pcyl(&m, 0, RW_SA_ENGINE, &g) == RW_E_RANGE);
        m.cyl = 0u;
    }
    RW_CHECK(d.crank0_raw == 17950u && d.step_code == 2u && d.n_slots == 2u && d.counter == 5u);
    RW_CHECK_NEAR(rw_proto_p_from_raw(d.p_raw[0]), 13.3e6, 0.0, 1e-7);
    RW_CHECK_NEAR(rw_msg_pcyl_crank_deg(&d, 0u), 359.0, 1e-3, 0.0);
    RW_CHECK_NEAR(rw_msg_pcyl_crank_deg(&d, 1u), 360.0, 1e-3, 0.0);
}

static void test_pcyl_fd_vector_and_wrap(void)
{
    /* crank 719.80 deg (35990), step 1 deg, counter 14, samples raw 200..229 */
    static const uint8_t want_head[6] = {0xEA, 0x2E, 0x96, 0x8C, 0xC8, 0x00};
    static const uint8_t want_tail[2] = {0xE5, 0x00};
    rw_msg_pcyl_t m;
    rw_msg_pcyl_t d;
    rw_can_frame_t f;
    uint32_t i;
    m.crank0_raw = 35990u;
    m.step_code = 2u;
    m.n_slots = 30u;
    m.counter = 14u;
    m.cyl = 0u;
    for (i = 0u; i < RW_PROTO_PCYL_FD_SLOTS; ++i) {
        m.p_raw[i] = (uint16_t)(200u + i);
    }
    RW_CHECK(rw_proto_enc_pcyl(&m, 1, RW_SA_ENGINE, &f) == RW_OK);
    RW_CHECK(f.id == 0x08FF6000u && f.len == 64u && f.flags == (RW_CAN_F_EXT | RW_CAN_F_FD | RW_CAN_F_BRS));
    RW_CHECK(bytes_eq(f.data, want_head, 6u) && bytes_eq(&f.data[62], want_tail, 2u));
    RW_CHECK(rw_proto_dec_pcyl(&f, &d) == RW_OK);
    RW_CHECK(d.n_slots == 30u && d.p_raw[29] == 229u);
    RW_CHECK_NEAR(rw_msg_pcyl_crank_deg(&d, 1u), 0.8, 1e-3, 0.0); /* wraps past 720 */
    RW_CHECK(rw_msg_pcyl_crank_raw(&d, 29u) == (35990u + 29u * 50u) % 36000u);
}

static void test_pcyl_rejects_bad_frames(void)
{
    rw_msg_pcyl_t m;
    rw_msg_pcyl_t d;
    rw_can_frame_t f;
    rw_can_frame_t g;
    uint32_t i;
    m.crank0_raw = 100u;
    m.step_code = 2u;
    m.n_slots = 1u;
    m.counter = 0u;
    m.cyl = 0u;
    for (i = 0u; i < RW_PROTO_PCYL_FD_SLOTS; ++i) {
        m.p_raw[i] = 1000u;
    }
    RW_CHECK(rw_proto_enc_pcyl(&m, 0, 0u, &f) == RW_OK);
    RW_CHECK(f.data[6] == 0xFFu && f.data[7] == 0xFFu); /* slot 1 not available */
    rw_can_frame_copy(&g, &f);
    g.len = 7u; /* wrong DLC */
    RW_CHECK(rw_proto_dec_pcyl(&g, &d) == RW_E_RANGE);
    rw_can_frame_copy(&g, &f);
    g.flags = (uint8_t)(g.flags | RW_CAN_F_FD); /* classic PGN sent as FD */
    RW_CHECK(rw_proto_dec_pcyl(&g, &d) == RW_E_RANGE);
    rw_can_frame_copy(&g, &f);
    g.flags = 0u; /* 11-bit */
    RW_CHECK(rw_proto_dec_pcyl(&g, &d) == RW_E_RANGE);
    rw_can_frame_copy(&g, &f);
    g.data[5] ^= 0x10u; /* one bit */
    RW_CHECK(rw_proto_dec_pcyl(&g, &d) == RW_E_CORRUPT);
    RW_CHECK(d.n_slots == 0u && d.p_raw[0] == RW_PROTO_U16_NA); /* nothing leaked */
    rw_can_frame_copy(&g, &f);
    g.data[1] = (uint8_t)((g.data[1] & 0xF0u) | 0x0Fu); /* counter 15 with a matching CRC */
    g.data[0] = rw_e2e_crc(RW_DATAID_PCYL, g.data, 8u);
    RW_CHECK(rw_proto_dec_pcyl(&g, &d) == RW_E_CORRUPT);
    rw_can_frame_copy(&g, &f);
    g.data[1] = 0x00u; /* step 0 with a matching CRC */
    g.data[0] = rw_e2e_crc(RW_DATAID_PCYL, g.data, 8u);
    RW_CHECK(rw_proto_dec_pcyl(&g, &d) == RW_E_CORRUPT);
    rw_can_frame_copy(&g, &f); /* the classic payload under the FD data ID must fail: IDs separate the layouts */
    g.data[0] = rw_e2e_crc(RW_DATAID_PCYL_FD, g.data, 8u);
    RW_CHECK(rw_proto_dec_pcyl(&g, &d) == RW_E_CORRUPT);
    m.step_code = 0u;
    RW_CHECK(rw_proto_enc_pcyl(&m, 0, 0u, &f) == RW_E_RANGE);
    m.step_code = 2u;
    m.crank0_raw = 36000u;
    RW_CHECK(rw_proto_enc_pcyl(&m, 0, 0u, &f) == RW_E_RANGE);
    RW_CHECK(rw_proto_dec_pcyl(NULL, &d) == RW_E_ARG);
}

static void test_e2e_check_states(void)
{
    rw_e2e_rx_t rx;
    uint8_t p[8] = {0, 0, 1, 2, 3, 4, 5, 6};
    rw_e2e_rx_init(&rx, 0x1234u, 2u);
    rw_e2e_protect(0x1234u, 7u, p, 8u);
    RW_CHECK(rw_e2e_check(&rx, p, 8u) == RW_E2E_OK); /* first frame syncs */
    RW_CHECK(rw_e2e_check(&rx, p, 8u) == RW_E2E_REPEATED);
    rw_e2e_protect(0x1234u, 8u, p, 8u);
    RW_CHECK(rw_e2e_check(&rx, p, 8u) == RW_E2E_OK && rx.lost == 0u);
    rw_e2e_protect(0x1234u, 10u, p, 8u); /* one lost: within max_delta 2 */
    RW_CHECK(rw_e2e_check(&rx, p, 8u) == RW_E2E_OK && rx.lost == 1u);
    rw_e2e_protect(0x1234u, 14u, p, 8u); /* jump of 4 */
    RW_CHECK(rw_e2e_check(&rx, p, 8u) == RW_E2E_WRONG_SEQUENCE);
    rw_e2e_protect(0x1234u, 0u, p, 8u); /* 14 -> 0 is +1 (mod 15), after the resync */
    RW_CHECK(rw_e2e_check(&rx, p, 8u) == RW_E2E_OK && rx.lost == 0u);
    p[4] ^= 0x80u;
    RW_CHECK(rw_e2e_check(&rx, p, 8u) == RW_E2E_ERROR);
    p[4] ^= 0x80u;
    RW_CHECK(rw_e2e_check(&rx, p, 8u) == RW_E2E_REPEATED); /* ERROR left the state alone */
    rw_e2e_protect(0x4321u, 1u, p, 8u); /* other data ID: masquerading frame */
    RW_CHECK(rw_e2e_check(&rx, p, 8u) == RW_E2E_ERROR);
    RW_CHECK(rw_e2e_check(&rx, p, 1u) == RW_E2E_ERROR);
    RW_CHECK(rw_e2e_check(NULL, p, 8u) == RW_E2E_ERROR);
}

static void test_eec1_et1(void)
{
    rw_msg_eec1_t e;
    rw_msg_eec1_t de;
    rw_msg_et1_t t;
    rw_msg_et1_t dt;
    rw_can_frame_t f;
    e.speed_rpm = 1050.0f;
    e.speed_ok = 1u;
    RW_CHECK(rw_proto_enc_eec1(&e, 0u, &f) == RW_OK);
    RW_CHECK(f.id == 0x0CF00400u && f.data[3] == 0xD0u && f.data[4] == 0x20u); /* 8400 = 0x20D0 */
    RW_CHECK(rw_proto_dec_eec1(&f, &de) == RW_OK && de.speed_ok && de.speed_rpm == 1050.0f);
    f.data[3] = 0xFFu;
    f.data[4] = 0xFEu; /* error indicator */
    RW_CHECK(rw_proto_dec_eec1(&f, &de) == RW_OK && !de.speed_ok);
    f.len = 4u;
    RW_CHECK(rw_proto_dec_eec1(&f, &de) == RW_E_RANGE);
    t.t_coolant_k = 273.15f + 85.0f;
    t.t_oil_k = 273.15f + 95.5f;
    t.coolant_ok = 1u;
    t.oil_ok = 1u;
    RW_CHECK(rw_proto_enc_et1(&t, 0u, &f) == RW_OK);
    /* coolant 85 C -> 125; oil 95.5 C -> (95.5 + 273) / 0.03125 = 11792 = 0x2E10 */
    RW_CHECK(f.id == 0x18FEEE00u && f.data[0] == 125u && f.data[2] == 0x10u && f.data[3] == 0x2Eu);
    RW_CHECK(f.data[1] == 0xFFu && f.data[4] == 0xFFu && f.data[7] == 0xFFu);
    RW_CHECK(rw_proto_dec_et1(&f, &dt) == RW_OK && dt.coolant_ok && dt.oil_ok);
    RW_CHECK_NEAR(dt.t_oil_k, 273.15 + 95.5, 1e-3, 0.0);
    RW_CHECK_NEAR(dt.t_coolant_k, 273.15 + 85.0, 1e-3, 0.0);
    {
        /* IC1 (PGN 65270): SPN 102 boost pressure in byte 2, gauge, 2 kPa/bit */
        rw_msg_ic1_t b = {230e3f, 1u, {0u, 0u, 0u}}, db;
        RW_CHECK(rw_proto_enc_ic1(&b, 0u, &f) == RW_OK);
        RW_CHECK(f.id == 0x18FEF600u && f.data[1] == 115u && f.data[0] == 0xFFu && f.data[2] == 0xFFu);
        RW_CHECK(rw_proto_dec_ic1(&f, &db) == RW_OK && db.boost_ok && db.boost_pa == 230e3f);
        f.data[1] = 0xFEu; /* error indicator */
        RW_CHECK(rw_proto_dec_ic1(&f, &db) == RW_OK && !db.boost_ok);
        f.len = 7u;
        RW_CHECK(rw_proto_dec_ic1(&f, &db) == RW_E_RANGE);
    }
}

static void test_outputs_round_trip(void)
{
    rw_can_frame_t f;
    rw_msg_status_t s = {5000u, 8400u, 2u, 0x07u, 0u, 3u};
    rw_msg_status_t ds;
    rw_msg_ring_t r = {1.25e-6f, 3000.0f, 1500.0f, 2u, 9u, 0u, 0u};
    rw_msg_ring_t dr;
    rw_msg_wear_t w = {123456789u, RW_WEAR_TABLE_LINER, 3u, 40u, 1u, 5u, {0u, 0u, 0u}};
    rw_msg_wear_t dw;
    rw_msg_cycle_t c = {77u, 26600u, 18100u, RW_CYCLE_F_INCOMPLETE, 4u, 19u, 0u};
    rw_msg_cycle_t dc;
    rw_msg_diag_t g = {0xDEADBEEFu, 37u, 12u, 3u, 0u};
    rw_msg_diag_t dg;
    rw_msg_dm1_t m = {520193u, 19u, 3u, RW_DM1_AWL_ON, 0u};
    rw_msg_dm1_t dm;
    static const uint8_t want_status[8] = {0xB8, 0x23, 0x07, 0x88, 0x13, 0xD0, 0x20, 0x00};
    uint32_t pgn;
    uint8_t da;

    RW_CHECK(rw_proto_enc_status(&s, RW_SA_RINGWEAR, &f) == RW_OK);
    RW_CHECK(f.id == 0x10FF23A0u && bytes_eq(f.data, want_status, 8u));
    RW_CHECK(rw_proto_dec_status(&f, &ds) == RW_OK && ds.crank_raw == 5000u && ds.speed_raw == 8400u &&
             ds.state == 2u && ds.flags == 7u && ds.counter == 3u);
    RW_CHECK(rw_proto_enc_ring(&r, RW_SA_RINGWEAR, &f) == RW_OK);
    RW_CHECK(f.id == 0x18FF80A0u); /* cylinder 1: the block's first PGN */
    /* (1.25 um + 100 um offset) / 0.01 um = 10125 = 0x278D, little endian */
    RW_CHECK(f.data[2] == 0x8Du && f.data[3] == 0x27u);
    RW_CHECK(rw_proto_dec_ring(&f, &dr) == RW_OK && dr.ring == 2u && dr.counter == 9u && dr.cyl == 0u);
    RW_CHECK_NEAR(dr.h_min_m, 1.25e-6, 1e-9, 0.0);
    {
        /* a negative nominal film (heavy mixed lubrication) survives the frame */
        rw_msg_ring_t rn = r;
        rn.h_min_m = -0.98e-6f;
        RW_CHECK(rw_proto_enc_ring(&rn, RW_SA_RINGWEAR, &f) == RW_OK);
        RW_CHECK(rw_proto_dec_ring(&f, &dr) == RW_OK);
        RW_CHECK_NEAR(dr.h_min_m, -0.98e-6, 1e-8, 0.0);
    }
    RW_CHECK_NEAR(dr.w_asp_max_n, 3000.0, 1.0, 0.0);
    RW_CHECK_NEAR(dr.p_fric_mean_w, 1500.0, 0.5, 0.0);
    RW_CHECK(rw_proto_enc_wear(&w, RW_SA_RINGWEAR, &f) == RW_OK);
    RW_CHECK(f.id == 0x18FFA5A0u); /* cylinder 6's WEAR */
    RW_CHECK(rw_proto_dec_wear(&f, &dw) == RW_OK && dw.wear_raw == 123456789u && dw.index == 3u &&
             dw.size == 40u && dw.table == 0u && dw.cyl == 5u);
    {
        /* cylinder 6's frame under cylinder 7's PGN fails the CRC (each cylinder its own data ID) */
        rw_can_frame_t g7;
        rw_can_frame_copy(&g7, &f);
        g7.id = 0x18FFA6A0u;
        RW_CHECK(rw_proto_dec_wear(&g7, &dw) == RW_E_CORRUPT);
        g7.id = 0x18FFB4A0u; /* cylinder 21: beyond the protocol's 20 */
        RW_CHECK(rw_proto_dec_wear(&g7, &dw) == RW_E_RANGE);
        w.cyl = (uint8_t)RW_PROTO_MAX_CYL;
        RW_CHECK(rw_proto_enc_wear(&w, RW_SA_RINGWEAR, &g7) == RW_E_RANGE);
        w.cyl = 5u;
    }
    w.index = 40u;
    RW_CHECK(rw_proto_enc_wear(&w, RW_SA_RINGWEAR, &f) == RW_E_RANGE);
    RW_CHECK(rw_proto_enc_cycle(&c, RW_SA_RINGWEAR, &f) == RW_OK);
    RW_CHECK(f.id == 0x18FFD3A0u); /* cylinder 20's CYCLE */
    RW_CHECK(rw_proto_dec_cycle(&f, &dc) == RW_OK && dc.cycle == 77u && dc.p_max_raw == 26600u &&
             dc.p_max_crank_raw == 18100u && dc.flags == 1u && dc.counter == 4u && dc.cyl == 19u);
    RW_CHECK(rw_proto_enc_diag(&g, RW_SA_RINGWEAR, &f) == RW_OK);
    RW_CHECK(rw_proto_dec_diag(&f, &dg) == RW_OK && dg.value == 0xDEADBEEFu && dg.index == 37u && dg.cyl == 3u);
    f.data[6] ^= 1u;
    RW_CHECK(rw_proto_dec_diag(&f, &dg) == RW_E_CORRUPT);
    RW_CHECK(rw_proto_enc_dm1(&m, RW_SA_RINGWEAR, &f) == RW_OK);
    /* SPN 520193 = 0x7F001: bytes 01 F0, then (0x7 << 5) | 19 = 0xF3, OC 3 */
    RW_CHECK(f.data[0] == 0x04u && f.data[2] == 0x01u && f.data[3] == 0xF0u && f.data[4] == 0xF3u &&
             f.data[5] == 0x03u && f.data[6] == 0xFFu);
    RW_CHECK(rw_proto_dec_dm1(&f, &dm) == RW_OK && dm.spn == 520193u && dm.fmi == 19u && dm.oc == 3u);
    RW_CHECK(rw_proto_enc_request(RW_PGN_DIAG, RW_SA_RINGWEAR, 0xF9u, &f) == RW_OK);
    RW_CHECK(f.id == 0x18EAA0F9u && f.len == 3u && f.data[0] == 0x24u && f.data[1] == 0xFFu && f.data[2] == 0u);
    RW_CHECK(rw_proto_dec_request(&f, &pgn, &da) == RW_OK && pgn == RW_PGN_DIAG && da == RW_SA_RINGWEAR);
    /* acknowledgment, J1939-21 5.4.4: 18E8FFA0, NACK of PGN 65253 (0x00FEE5) for address 0xF9:
     * 01 FF FF FF F9 E5 FE 00 */
    {
        uint8_t ctl, addr;
        RW_CHECK(rw_proto_enc_ack(RW_ACK_NEGATIVE, 65253u, 0xF9u, RW_SA_RINGWEAR, &f) == RW_OK);
        RW_CHECK(f.id == 0x18E8FFA0u && f.len == 8u && f.data[0] == 0x01u && f.data[1] == 0xFFu &&
                 f.data[2] == 0xFFu && f.data[3] == 0xFFu && f.data[4] == 0xF9u && f.data[5] == 0xE5u &&
                 f.data[6] == 0xFEu && f.data[7] == 0x00u);
        RW_CHECK(rw_proto_dec_ack(&f, &ctl, &pgn, &addr) == RW_OK && ctl == 1u && pgn == 65253u && addr == 0xF9u);
        f.data[7] = 0x04u;
        RW_CHECK(rw_proto_dec_ack(&f, &ctl, &pgn, &addr) == RW_E_CORRUPT);
        RW_CHECK(rw_proto_enc_ack(4u, 65253u, 0xF9u, RW_SA_RINGWEAR, &f) == RW_E_ARG);
        f.len = 7u;
        RW_CHECK(rw_proto_dec_ack(&f, &ctl, &pgn, &addr) == RW_E_RANGE);
    }
}

static void test_scalings(void)
{
    RW_CHECK(rw_proto_crank_to_raw(-0.02f) == 35999u);
    RW_CHECK(rw_proto_crank_to_raw(720.0f) == 0u);
    RW_CHECK(rw_proto_crank_to_raw(359.995f) == 18000u); /* rounds to nearest 0.02 */
    RW_CHECK(rw_proto_p_to_raw(-1.0f) == 0u);
    RW_CHECK(rw_proto_p_to_raw(1e9f) == RW_PROTO_U16_MAX_VALID);
    RW_CHECK(rw_proto_p_to_raw(rw_proto_p_from_raw(0xFFFFu)) == RW_PROTO_U16_NA);
    RW_CHECK(rw_proto_rpm_to_raw(1050.0f) == 8400u);
    RW_CHECK(rw_can_dlc_to_len(9u) == 12u && rw_can_dlc_to_len(15u) == 64u);
    RW_CHECK(rw_can_len_valid(64u, 1) && !rw_can_len_valid(64u, 0) && !rw_can_len_valid(13u, 1));
}

void rw_tests_proto(void)
{
    RW_RUN(test_crc8_known_vectors);
    RW_RUN(test_crc8_table_matches_bitwise);
    RW_RUN(test_j1939_ids);
    RW_RUN(test_pcyl_classic_vector);
    RW_RUN(test_pcyl_fd_vector_and_wrap);
    RW_RUN(test_pcyl_rejects_bad_frames);
    RW_RUN(test_e2e_check_states);
    RW_RUN(test_eec1_et1);
    RW_RUN(test_outputs_round_trip);
    RW_RUN(test_scalings);
}
