/**
 * @file rw_proto.h
 * @brief ringwear CAN protocol: J1939 identifiers, E2E protection (rolling
 *        counter + CRC-8/SAE-J1850 over a data ID, AUTOSAR E2E profile 1/11
 *        style) and the encoder / decoder of every frame.  docs/PROTOCOL.md
 *        and ringwear.dbc describe the same frames for people and tools.
 *
 * Freestanding, no state except the caller-owned rw_e2e_rx_t; every function
 * is O(len) with len <= 64, reentrant, never blocks.  Decoders check the
 * identifier, the flags (extended, FD), the length and the E2E CRC before
 * they write anything but zeros to the output, and return:
 *   RW_OK, RW_E_ARG (NULL), RW_E_RANGE (wrong id / flags / length: a DLC
 *   error), RW_E_CORRUPT (CRC mismatch, counter value 15, or a field code
 *   outside its table).  The rolling counter is checked separately by
 *   rw_e2e_check() (it needs the receiver's state).
 *
 * Byte order: every multi-byte field is little-endian (J1939, DBC @1).
 * Physical values use SI units in the names; raw encodings are in PROTOCOL.md.
 */
#ifndef RW_PROTO_H
#define RW_PROTO_H

#include <stdint.h>

#include "rw_hal_can.h"
#include "rw_port.h"

/* ------------------------------------------------------------ identifiers */

/** 29-bit J1939 identifier: priority (0..7), PGN (18 bits incl. DP), source address. */
#define RW_J1939_ID(prio, pgn, sa) \
    ((((uint32_t)(prio) & 7u) << 26) | (((uint32_t)(pgn) & 0x3FFFFu) << 8) | ((uint32_t)(sa) & 0xFFu))
#define RW_J1939_SA(id) ((uint8_t)((id) & 0xFFu))
#define RW_J1939_PF(id) ((uint8_t)(((id) >> 16) & 0xFFu))
#define RW_J1939_PS(id) ((uint8_t)(((id) >> 8) & 0xFFu))
/** PGN of an identifier (PDU1, PF < 240: the PS byte is a destination and not part of the PGN). */
#define RW_J1939_PGN(id) \
    ((RW_J1939_PF(id) < 240u) ? (((id) >> 8) & 0x3FF00u) : (((id) >> 8) & 0x3FFFFu))

#define RW_SA_ENGINE 0x00u   /**< engine controller #1: EEC1, ET1, cylinder pressure */
#define RW_SA_RINGWEAR 0xA0u /**< this monitor (configurable in rw_app_cfg_t) */

#define RW_PGN_REQUEST 59904u /**< 0xEA00, PDU1, 3-byte payload = requested PGN */
#define RW_PGN_ADDR_CLAIMED 60928u /**< 0xEE00, PDU1 to global: the sender's NAME (J1939-81 4.2) */
#define RW_SA_NULL 0xFEu      /**< the null address: "cannot claim an address" (J1939-81 4.2.2) */
#define RW_SA_GLOBAL 0xFFu    /**< the global destination */
#define RW_PGN_ACKM 59392u    /**< 0xE800, PDU1, acknowledgment (J1939-21 5.4.4), sent to global */
#define RW_PGN_EEC1 61444u    /**< 0xF004 electronic engine controller 1 */
#define RW_PGN_ET1 65262u     /**< 0xFEEE engine temperature 1 */
#define RW_PGN_IC1 65270u     /**< 0xFEF6 inlet / exhaust conditions 1 (SPN 102 boost pressure) */
#define RW_PGN_DM1 65226u     /**< 0xFECA active diagnostic trouble codes */
/* Per-cylinder frames: a block of 32 PropB PGNs each, the cylinder index (0 = cylinder 1) in the
 * group extension's low 5 bits (PROTOCOL.md "Cylinders"): each cylinder's stream has its own PGN,
 * E2E data ID and counter, so a frame of one cylinder presented as another's fails the CRC. */
#define RW_PROTO_MAX_CYL 20u          /**< cylinders the protocol addresses (J1939's per-cylinder SPNs go to 20) */
#define RW_PGN_CYL_MASK 0x1Fu         /**< the cylinder index bits of a per-cylinder PGN */
#define RW_PGN_PCYL_BASE 0xFF40u      /**< PropB 0xFF40 + cylinder: cylinder pressure, classic 8-byte layout */
#define RW_PGN_PCYL_FD_BASE 0xFF60u   /**< 0xFF60 + cylinder: cylinder pressure, CAN FD 64-byte layout */
#define RW_PGN_RING_BASE 0xFF80u      /**< 0xFF80 + cylinder: per-ring outputs of one cycle */
#define RW_PGN_WEAR_BASE 0xFFA0u      /**< 0xFFA0 + cylinder: wear table, multiplexed */
#define RW_PGN_CYCLE_BASE 0xFFC0u     /**< 0xFFC0 + cylinder: per-cycle summary */
/** PGN of cylinder cyl (0-based, < RW_PROTO_MAX_CYL) in the block of base. */
#define RW_PGN_CYL(base, cyl) ((uint32_t)(base) + ((uint32_t)(cyl) & RW_PGN_CYL_MASK))
/** Cylinder 1's (the single-cylinder case) */
#define RW_PGN_PCYL RW_PGN_PCYL_BASE
#define RW_PGN_PCYL_FD RW_PGN_PCYL_FD_BASE
#define RW_PGN_RING RW_PGN_RING_BASE
#define RW_PGN_WEAR RW_PGN_WEAR_BASE
#define RW_PGN_CYCLE RW_PGN_CYCLE_BASE
#define RW_PGN_STATUS 65315u  /**< 0xFF23 PropB: status */
#define RW_PGN_DIAG 65316u    /**< 0xFF24 PropB: diagnostic counters, multiplexed */

/* default priorities */
#define RW_PRIO_PCYL 2u
#define RW_PRIO_EEC1 3u
#define RW_PRIO_STATUS 4u
#define RW_PRIO_ET1 6u
#define RW_PRIO_OUT 6u  /**< RING, WEAR, CYCLE, DM1, REQUEST */
#define RW_PRIO_DIAG 7u

/* ------------------------------------------------------------ scalings */
#define RW_PROTO_CRANK_DEG_PER_BIT 0.02f /**< crank angle u16, 0..35999 = 0..719.98 deg */
#define RW_PROTO_CRANK_RAW_CYCLE 36000u
#define RW_PROTO_STEP_RAW 25u            /**< step code unit: 0.5 deg = 25 crank bits */
#define RW_PROTO_P_PA_PER_BIT 500.0f     /**< pressure u16, absolute, 0..0xFAFF valid */
#define RW_PROTO_U16_MAX_VALID 0xFAFFu   /**< J1939: 0xFB00..0xFDFF reserved, 0xFExx error, 0xFFxx n/a */
#define RW_PROTO_U16_NA 0xFFFFu
#define RW_PROTO_RPM_PER_BIT 0.125f      /**< SPN 190 */
#define RW_PROTO_OIL_C_PER_BIT 0.03125f  /**< SPN 175, offset -273 C */
#define RW_PROTO_HMIN_M_PER_BIT 1e-8f    /**< 0.01 um */
#define RW_PROTO_HMIN_OFFSET_M (-100e-6f) /**< raw 0 = -100 um: the nominal film (between mean planes) is
                                             negative in heavy mixed lubrication */
#define RW_PROTO_WASP_N_PER_BIT 2.0f
#define RW_PROTO_PFRIC_W_PER_BIT 1.0f
#define RW_PROTO_WEAR_M_PER_BIT 1e-12f   /**< u32, 1 pm */

#define RW_PROTO_PCYL_SLOTS 2u     /**< samples in a classic pressure frame */
#define RW_PROTO_PCYL_FD_SLOTS 30u /**< samples in a CAN FD pressure frame */

/* ------------------------------------------------------------ E2E */

/** CRC-8/SAE-J1850: poly 0x1D, init 0xFF, no reflection, xorout 0xFF (check "123456789" = 0x4B). */
uint8_t rw_crc8_j1850(const uint8_t *data, uint32_t len);
/** Continue a CRC-8/SAE-J1850 register (no final xor): reg starts at 0xFF; result = reg ^ 0xFF. */
uint8_t rw_crc8_j1850_update(uint8_t reg, const uint8_t *data, uint32_t len);

/** The E2E CRC of a protected frame: CRC-8/SAE-J1850 over data_id (low, high byte), then bytes
 *  1..len-1 of the payload (byte 0 holds the CRC).  len >= 2. */
uint8_t rw_e2e_crc(uint16_t data_id, const uint8_t *payload, uint32_t len);

/** Result of the receiver-side E2E check. */
typedef enum {
    RW_E2E_OK = 0,             /**< CRC good, counter advanced by 1..max_delta (lost = delta - 1) */
    RW_E2E_REPEATED = 1,       /**< CRC good, same counter as the last accepted frame */
    RW_E2E_WRONG_SEQUENCE = 2, /**< CRC good, counter jumped by more than max_delta */
    RW_E2E_ERROR = 3           /**< CRC wrong, counter 15 (invalid), or length < 2 */
} rw_e2e_result_t;

/** Receiver state of one protected data ID (caller-owned, zero-initialise with rw_e2e_rx_init). */
typedef struct {
    uint16_t data_id;
    uint8_t last_counter; /**< 0..14 */
    uint8_t synced;       /**< 0 until the first good frame (and after WRONG_SEQUENCE) */
    uint8_t max_delta;    /**< largest accepted counter advance, 1..14 */
    uint8_t lost;         /**< frames lost before the last OK frame (delta - 1) */
    uint8_t pad_[2];
} rw_e2e_rx_t;
RW_STATIC_ASSERT(sizeof(rw_e2e_rx_t) == 8, rw_e2e_rx_t_size);

#define RW_E2E_COUNTER_MOD 15u /**< counter runs 0..14; 15 is invalid */

void rw_e2e_rx_init(rw_e2e_rx_t *rx, uint16_t data_id, uint8_t max_delta);

/**
 * Check one received protected payload.  The first good frame after init or
 * after WRONG_SEQUENCE is OK (it re-synchronises).  After WRONG_SEQUENCE the
 * checker takes the received counter as the new reference, so one jump costs
 * one frame.  ERROR and REPEATED leave the state unchanged.
 */
rw_e2e_result_t rw_e2e_check(rw_e2e_rx_t *rx, const uint8_t *payload, uint32_t len);

/** Write counter (0..14, taken mod 15) into byte 1's low nibble and the CRC into byte 0. */
void rw_e2e_protect(uint16_t data_id, uint8_t counter, uint8_t *payload, uint32_t len);

/** Data IDs: the low 16 bits of the PGN (per-cylinder frames: of that cylinder's PGN). */
#define RW_DATAID_PCYL ((uint16_t)(RW_PGN_PCYL & 0xFFFFu))
#define RW_DATAID_PCYL_FD ((uint16_t)(RW_PGN_PCYL_FD & 0xFFFFu))
#define RW_DATAID_RING ((uint16_t)(RW_PGN_RING & 0xFFFFu))
#define RW_DATAID_WEAR ((uint16_t)(RW_PGN_WEAR & 0xFFFFu))
#define RW_DATAID_CYCLE ((uint16_t)(RW_PGN_CYCLE & 0xFFFFu))
#define RW_DATAID_CYL(base, cyl) ((uint16_t)(RW_PGN_CYL(base, cyl) & 0xFFFFu))

/** Split a PGN of a per-cylinder block: 1 and *base, *cyl when pgn is one with a cylinder index
 *  below RW_PROTO_MAX_CYL; 0 (outputs untouched) else.  Either pointer may be NULL. */
int rw_pgn_cyl_split(uint32_t pgn, uint32_t *base, uint8_t *cyl);
#define RW_DATAID_STATUS ((uint16_t)(RW_PGN_STATUS & 0xFFFFu))
#define RW_DATAID_DIAG ((uint16_t)(RW_PGN_DIAG & 0xFFFFu))

/* ------------------------------------------------------------ frames */

/** Cylinder pressure, either layout: n_slots samples at crank0 + i*step (mod 720 deg). */
typedef struct {
    uint16_t crank0_raw;  /**< crank angle of slot 0, 0.02 deg/bit, < 36000 */
    uint8_t step_code;    /**< slot spacing, 0.5 deg/bit, 1..15 */
    uint8_t n_slots;      /**< 2 (classic) or 30 (FD) */
    uint8_t counter;      /**< E2E counter 0..14 */
    uint8_t cyl;          /**< cylinder index, 0 (cylinder 1) .. RW_PROTO_MAX_CYL - 1 (the PGN) */
    uint16_t p_raw[RW_PROTO_PCYL_FD_SLOTS]; /**< 500 Pa/bit absolute; > 0xFAFF = sample not available */
} rw_msg_pcyl_t;
RW_STATIC_ASSERT(sizeof(rw_msg_pcyl_t) == 6 + 2 * RW_PROTO_PCYL_FD_SLOTS, rw_msg_pcyl_t_size);

/** Crank angle [deg] of slot i (0 <= i < n_slots), in [0, 720). */
float rw_msg_pcyl_crank_deg(const rw_msg_pcyl_t *m, uint32_t i);
/** Crank angle raw value of slot i (0.02 deg/bit, < 36000). */
uint16_t rw_msg_pcyl_crank_raw(const rw_msg_pcyl_t *m, uint32_t i);

/** Encode: fd = 0 -> classic PCYL (8 bytes, 2 slots), fd = 1 -> PCYL_FD (64 bytes, 30 slots,
 *  FD + BRS).  Slots beyond m->n_slots are sent as not available.  RW_E_RANGE when a field is
 *  out of range. */
rw_status_t rw_proto_enc_pcyl(const rw_msg_pcyl_t *m, int fd, uint8_t sa, rw_can_frame_t *f);
/** Decode either layout (chosen by the PGN); the counter is returned in m->counter. */
rw_status_t rw_proto_dec_pcyl(const rw_can_frame_t *f, rw_msg_pcyl_t *m);

/** EEC1 (standard): only SPN 190 is used. */
typedef struct {
    float speed_rpm;    /**< SPN 190, 0.125 rpm/bit */
    uint8_t speed_ok;   /**< 0 when the raw value is error / not available */
    uint8_t pad_[3];
} rw_msg_eec1_t;
RW_STATIC_ASSERT(sizeof(rw_msg_eec1_t) == 8, rw_msg_eec1_t_size);
rw_status_t rw_proto_enc_eec1(const rw_msg_eec1_t *m, uint8_t sa, rw_can_frame_t *f);
rw_status_t rw_proto_dec_eec1(const rw_can_frame_t *f, rw_msg_eec1_t *m);

/** ET1 (standard): SPN 110 coolant, SPN 175 oil temperature. */
typedef struct {
    float t_coolant_k; /**< SPN 110: 1 C/bit, -40 C offset */
    float t_oil_k;     /**< SPN 175: 0.03125 C/bit, -273 C offset */
    uint8_t coolant_ok;
    uint8_t oil_ok;
    uint8_t pad_[2];
} rw_msg_et1_t;
RW_STATIC_ASSERT(sizeof(rw_msg_et1_t) == 12, rw_msg_et1_t_size);
rw_status_t rw_proto_enc_et1(const rw_msg_et1_t *m, uint8_t sa, rw_can_frame_t *f);
rw_status_t rw_proto_dec_et1(const rw_can_frame_t *f, rw_msg_et1_t *m);

/** IC1 (standard, PGN 65270): only SPN 102 is used, the intake manifold (boost) pressure, byte 2
 *  (J1939-71 numbering, data[1]), gauge, 2 kPa/bit, 0..500 kPa; 0xFB..0xFF error / not available. */
typedef struct {
    float boost_pa;     /**< SPN 102, gauge [Pa] */
    uint8_t boost_ok;   /**< 0 when the raw value is error / not available */
    uint8_t pad_[3];
} rw_msg_ic1_t;
RW_STATIC_ASSERT(sizeof(rw_msg_ic1_t) == 8, rw_msg_ic1_t_size);
#define RW_PROTO_BOOST_PA_PER_BIT 2000.0f
rw_status_t rw_proto_enc_ic1(const rw_msg_ic1_t *m, uint8_t sa, rw_can_frame_t *f);
rw_status_t rw_proto_dec_ic1(const rw_can_frame_t *f, rw_msg_ic1_t *m);

/** J1939 request (PGN 59904) addressed to da. */
rw_status_t rw_proto_enc_request(uint32_t pgn, uint8_t da, uint8_t sa, rw_can_frame_t *f);
/** Decode a request; *da_out is its destination (0xFF = global). */
rw_status_t rw_proto_dec_request(const rw_can_frame_t *f, uint32_t *pgn, uint8_t *da_out);

/** Acknowledgment control byte (J1939-21 5.4.4, byte 0). */
#define RW_ACK_POSITIVE 0u
#define RW_ACK_NEGATIVE 1u
#define RW_ACK_ACCESS_DENIED 2u
#define RW_ACK_CANNOT_RESPOND 3u
/** An acknowledgment (PGN 59392, to global) of pgn for the requester at address addr: byte 0
 *  control, 1 group function 0xFF (not applicable), 2-3 0xFF, 4 addr, 5-7 the PGN (LSB first). */
rw_status_t rw_proto_enc_ack(uint8_t control, uint32_t pgn, uint8_t addr, uint8_t sa, rw_can_frame_t *f);
/** Decode one: RW_OK, RW_E_RANGE (length / format), RW_E_CORRUPT (a PGN above 18 bits). */
rw_status_t rw_proto_dec_ack(const rw_can_frame_t *f, uint8_t *control, uint32_t *pgn, uint8_t *addr);

/**
 * J1939 NAME (J1939-81 4.1.1; bit layout as linux/can/j1939.h): bits 0-20 identity number,
 * 21-31 manufacturer code, 32-34 ECU instance, 35-39 function instance, 40-47 function, 48
 * reserved, 49-55 vehicle system, 56-59 vehicle system instance, 60-62 industry group, 63
 * arbitrary address capable.  The NAME with the lower value has the higher priority.
 */
typedef struct {
    uint32_t identity;    /**< 0 .. 2^21 - 1: unique per unit (serial number) */
    uint16_t manufacturer; /**< 0 .. 2047, assigned by SAE */
    uint8_t ecu_instance;  /**< 0 .. 7 */
    uint8_t function_instance; /**< 0 .. 31 */
    uint8_t function;      /**< 0 .. 255 */
    uint8_t vehicle_system; /**< 0 .. 127 */
    uint8_t vehicle_system_instance; /**< 0 .. 15 */
    uint8_t industry_group; /**< 0 .. 7 (4: marine) */
    uint8_t arbitrary_address; /**< 1: may claim another address when it loses its preferred one */
} rw_j1939_name_t;
/** Pack (fields masked to their widths) / unpack a NAME. */
uint64_t rw_j1939_name_pack(const rw_j1939_name_t *n);
void rw_j1939_name_unpack(uint64_t v, rw_j1939_name_t *n);
/** Address Claimed (PGN 60928 to global, priority 6) of name from sa (RW_SA_NULL: cannot claim). */
rw_status_t rw_proto_enc_addr_claim(uint64_t name, uint8_t sa, rw_can_frame_t *f);
/** Decode one: RW_OK (*name, *sa the sender's address), RW_E_RANGE (length / format). */
rw_status_t rw_proto_dec_addr_claim(const rw_can_frame_t *f, uint64_t *name, uint8_t *sa);

/** Per-ring outputs of one completed cycle (estimator). */
typedef struct {
    float h_min_m;       /**< minimum nominal film over the cycle [m], -100e-6..542e-6 (negative: mixed lubrication) */
    float w_asp_max_n;   /**< peak asperity contact load [N], 0..128e3 */
    float p_fric_mean_w; /**< cycle-mean friction power [W], 0..64e3 */
    uint8_t ring;        /**< 0 = top ring .. 14 */
    uint8_t counter;
    uint8_t cyl;         /**< cylinder index, 0 .. RW_PROTO_MAX_CYL - 1 (the PGN) */
    uint8_t pad_;
} rw_msg_ring_t;
RW_STATIC_ASSERT(sizeof(rw_msg_ring_t) == 16, rw_msg_ring_t_size);
rw_status_t rw_proto_enc_ring(const rw_msg_ring_t *m, uint8_t sa, rw_can_frame_t *f);
rw_status_t rw_proto_dec_ring(const rw_can_frame_t *f, rw_msg_ring_t *m);

#define RW_WEAR_TABLE_LINER 0u /**< liner wear depth per axial bin (index = bin from TDC) */
#define RW_WEAR_TABLE_RING 1u  /**< ring radial wear (index = ring) */
/** One wear table entry. */
typedef struct {
    uint32_t wear_raw;   /**< wear depth, 1 pm/bit */
    uint8_t table;       /**< RW_WEAR_TABLE_* */
    uint8_t index;       /**< entry index < size */
    uint8_t size;        /**< entries in this table, 1..255 */
    uint8_t counter;
    uint8_t cyl;         /**< cylinder index, 0 .. RW_PROTO_MAX_CYL - 1 (the PGN) */
    uint8_t pad_[3];
} rw_msg_wear_t;
RW_STATIC_ASSERT(sizeof(rw_msg_wear_t) == 12, rw_msg_wear_t_size);
rw_status_t rw_proto_enc_wear(const rw_msg_wear_t *m, uint8_t sa, rw_can_frame_t *f);
rw_status_t rw_proto_dec_wear(const rw_can_frame_t *f, rw_msg_wear_t *m);

#define RW_CYCLE_F_INCOMPLETE 0x1u /**< the cycle contained a gap */
#define RW_CYCLE_F_IMPLAUSIBLE 0x2u /**< the cycle failed the pressure plausibility: no wear, RING not available */
#define RW_CYCLE_F_OOC 0x4u /**< the cycle lay outside the estimator's validated range: wear credited by its rule */
/** Per-cycle summary, sent when a 720-deg cycle completes (input stage results). */
typedef struct {
    uint16_t cycle;       /**< completed cycles (wraps at 65536) */
    uint16_t p_max_raw;   /**< peak accepted pressure, 500 Pa/bit */
    uint16_t p_max_crank_raw; /**< its crank angle, 0.02 deg/bit */
    uint8_t flags;        /**< RW_CYCLE_F_* (4 bits) */
    uint8_t counter;
    uint8_t cyl;          /**< cylinder index, 0 .. RW_PROTO_MAX_CYL - 1 (the PGN) */
    uint8_t pad_;
} rw_msg_cycle_t;
RW_STATIC_ASSERT(sizeof(rw_msg_cycle_t) == 10, rw_msg_cycle_t_size);
rw_status_t rw_proto_enc_cycle(const rw_msg_cycle_t *m, uint8_t sa, rw_can_frame_t *f);
rw_status_t rw_proto_dec_cycle(const rw_can_frame_t *f, rw_msg_cycle_t *m);

/* status states and flags */
#define RW_STATE_INIT 0u
#define RW_STATE_WAIT_INPUT 1u /**< no fresh pressure + speed */
#define RW_STATE_RUNNING 2u
#define RW_STATE_DEGRADED 3u   /**< running with an active fault */
#define RW_STATE_FAULT 4u      /**< configuration / self-test failure: no estimation */
#define RW_STATUS_F_PCYL_FRESH 0x01u
#define RW_STATUS_F_SPEED_FRESH 0x02u
#define RW_STATUS_F_ET1_FRESH 0x04u
#define RW_STATUS_F_OUTPUTS_VALID 0x08u
#define RW_STATUS_F_BUS_WARNING 0x10u
#define RW_STATUS_F_BUS_PASSIVE 0x20u
#define RW_STATUS_F_BUS_OFF_SEEN 0x40u
#define RW_STATUS_F_RX_OVERFLOW_SEEN 0x80u
/** Status (10 Hz). */
typedef struct {
    uint16_t crank_raw;   /**< last accepted crank angle, 0.02 deg/bit */
    uint16_t speed_raw;   /**< last accepted speed, 0.125 rpm/bit */
    uint8_t state;        /**< RW_STATE_* (4 bits) */
    uint8_t flags;        /**< RW_STATUS_F_* */
    uint8_t n_faults;     /**< active DM1 faults */
    uint8_t counter;
} rw_msg_status_t;
RW_STATIC_ASSERT(sizeof(rw_msg_status_t) == 8, rw_msg_status_t_size);
rw_status_t rw_proto_enc_status(const rw_msg_status_t *m, uint8_t sa, rw_can_frame_t *f);
rw_status_t rw_proto_dec_status(const rw_can_frame_t *f, rw_msg_status_t *m);

/** One diagnostic counter (multiplexed by index; the table is in rw_app.h / PROTOCOL.md). */
typedef struct {
    uint32_t value;
    uint8_t index;
    uint8_t counter;
    uint8_t cyl;     /**< byte 3: the cylinder (0-based) of a per-cylinder counter, RW_DIAG_CYL_ECU for the ECU's */
    uint8_t pad_;
} rw_msg_diag_t;
#define RW_DIAG_CYL_ECU 0xFFu /**< rw_msg_diag_t.cyl of a counter of the whole ECU */
RW_STATIC_ASSERT(sizeof(rw_msg_diag_t) == 8, rw_msg_diag_t_size);
rw_status_t rw_proto_enc_diag(const rw_msg_diag_t *m, uint8_t sa, rw_can_frame_t *f);
rw_status_t rw_proto_dec_diag(const rw_can_frame_t *f, rw_msg_diag_t *m);

/** DM1 with one DTC (J1939-73 single-frame layout); spn = 0 and fmi = 0: no active fault. */
typedef struct {
    uint32_t spn;   /**< 19 bits */
    uint8_t fmi;    /**< 5 bits */
    uint8_t oc;     /**< occurrence count, 7 bits (saturates at 126) */
    uint8_t lamps;  /**< byte 1: MIL(8-7) RSL(6-5) AWL(4-3) PL(2-1), 2 bits each, 01 = on */
    uint8_t pad_;
} rw_msg_dm1_t;
RW_STATIC_ASSERT(sizeof(rw_msg_dm1_t) == 8, rw_msg_dm1_t_size);
#define RW_DM1_AWL_ON 0x04u
rw_status_t rw_proto_enc_dm1(const rw_msg_dm1_t *m, uint8_t sa, rw_can_frame_t *f);
rw_status_t rw_proto_dec_dm1(const rw_can_frame_t *f, rw_msg_dm1_t *m);

/* physical <-> raw helpers (round to nearest, saturate to the valid range; NaN -> not available) */
uint16_t rw_proto_p_to_raw(float p_pa);
uint16_t rw_proto_crank_to_raw(float crank_deg); /**< reduced into [0, 720) */
uint16_t rw_proto_rpm_to_raw(float speed_rpm);
float rw_proto_p_from_raw(uint16_t raw);          /**< NaN when raw > 0xFAFF */
float rw_proto_crank_from_raw(uint16_t raw);

#endif /* RW_PROTO_H */
