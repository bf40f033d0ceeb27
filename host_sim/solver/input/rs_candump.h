/**
 * @file rs_candump.h
 * @brief One line of a `candump -L` log (can-utils' log file format), read and written in one
 *        place for the bus player (`ringsim play --log / --replay`), the engine-log reader
 *        (rs_log.h) and the scenario generator (`ringsim log --format candump`).
 *
 * Line: `(SEC.FRAC) IFACE FRAME`, as can-utils writes it: candump.c sprint_timestamp()
 * "(%010llu.%06llu) " (9 fraction digits with -N nanoseconds), then the interface name, a
 * blank and the compact frame of lib.c snprintf_canframe(), documented at lib.h
 * parse_canframe() (linux-can/can-utils, commit 95aae6bf, 2026-05-12):
 *  - `ID#DATA`    classic frame: ID 3 hex digits (11-bit) or 8 (29-bit), DATA 0..8 bytes as hex
 *                 pairs, optionally separated by '.', optionally `_D` (a raw DLC 9..F after 8 bytes);
 *  - `ID#R[len]`  remote request (lower case 'r' too);
 *  - `ID##FDATA`  CAN FD frame: F one hex digit of canfd_frame.flags (bit 0 CANFD_BRS, 1 CANFD_ESI,
 *                 2 CANFD_FDF in newer kernels), DATA 0..64 bytes;
 *  - an 8-digit ID with bit 0x20000000 (CAN_ERR_FLAG) is an error frame.
 * One more blank-separated field after the frame is allowed and ignored (log2asc.c reads it as
 * extra info; asc2log writes the direction, R or T).  CAN XL frames are not read (an error).  Hex digits are read in either case and written in upper
 * case (put_hex_byte).
 *
 * Reentrant, no allocation, O(line length).
 */
#ifndef RS_CANDUMP_H
#define RS_CANDUMP_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "rs_config.h"
#include "rw_hal_can.h"

/** Longest line rs_candump_format writes (64-byte FD frame, a 16-character interface) and reads. */
#define RS_CANDUMP_LINE_MAX 256
/** Longest interface name kept by rs_candump_parse (IFNAMSIZ is 16 incl. the NUL). */
#define RS_CANDUMP_IFACE_MAX 32

/**
 * Parse one line (leading blanks allowed, a trailing newline too) into *f (t_us set to the
 * timestamp [us]: seconds * 1e6 + the first 6 fraction digits) and iface (NUL-terminated, at most
 * RS_CANDUMP_IFACE_MAX - 1 characters; iface may be NULL).  RS_OK; RS_E_VALUE when the line does
 * not start with a timestamp of decimal digits (SEC up to 12, FRAC 1..9: "(nan)", "(1e300)"),
 * RS_E_SYNTAX when the rest is malformed, each with a short reason in why[why_len] (no file or
 * line: the caller adds them; why may be NULL).
 * An error frame is returned with RW_CAN_F_ERR and the class bits in f->id.
 */
rs_status_t rs_candump_parse(const char *line, rw_can_frame_t *f, char *iface, char *why, size_t why_len);

/** The line of f at t_us on iface, without newline, into buf[n] (n >= RS_CANDUMP_LINE_MAX):
 *  its length, or -1 when it does not fit. */
int rs_candump_format(char *buf, size_t n, uint64_t t_us, const char *iface, const rw_can_frame_t *f);

/** rs_candump_format and a newline to out: RS_OK or RS_E_IO. */
rs_status_t rs_candump_write(FILE *out, uint64_t t_us, const char *iface, const rw_can_frame_t *f);

#endif /* RS_CANDUMP_H */
