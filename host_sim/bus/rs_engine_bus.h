/**
 * @file rs_engine_bus.h
 * @brief The engine's side of the bus: the frames a running engine delivers
 *        to the ringwear ECU (docs/PROTOCOL.md), for `ringsim play` and
 *        `ringsim soak`.
 *
 * Cylinder pressure: PCYL (classic, 2 samples a frame) or PCYL_FD (30) on
 * the full schedule (every crank degree) or the window schedule (every
 * degree in [350, 390) deg, every 5 deg elsewhere); a frame carries a run
 * of equally spaced samples.  EEC1 (engine speed) every 20 ms and ET1 (oil
 * 80 C, coolant 85 C: the study engine's rated [liner_heat] values) every 1 s of engine time, ET1 right after the EEC1 of
 * its period.  Frames are encoded by firmware/can/rw_proto, the ECU's own
 * codec.
 *
 * Ownership: the caller owns every struct; nothing is allocated.  Reentrant.
 */
#ifndef RS_ENGINE_BUS_H
#define RS_ENGINE_BUS_H

#include <stdint.h>
#include <stdio.h>

#include "rs_log.h"
#include "rs_trace.h"
#include "rw_proto.h"

/** Most pressure frames of one cycle (one sample a frame at worst). */
#define RS_ENGINE_MAX_FRAMES 720

/** One pressure frame of a cycle: its message (counter 0: set when sent) and the crank angle of
 *  its last sample [deg], whose engine time is the frame's. */
typedef struct {
    rw_msg_pcyl_t m;
    int last_deg;
} rs_engine_pcyl_t;

/** The pressure frames of one cycle of tr (fd: PCYL_FD layout; window: the window schedule) in
 *  crank order into fr[RS_ENGINE_MAX_FRAMES]; returns their count.  Every cycle of a periodic
 *  trace is the same, so the frames are built once. */
int rs_engine_pcyl_cycle(const rs_trace_t *tr, int fd, int window, rs_engine_pcyl_t *fr);

/** The EEC1 / ET1 schedule (zero it to start at engine time 0). */
typedef struct {
    uint64_t t_eec1_us, t_et1_us; /**< engine time of the next EEC1 / ET1 */
    int et1_due;                  /**< an ET1 follows the EEC1 just returned */
    int temps_set;                /**< 1: ET1 carries t_oil_k / t_coolant_k below (NaN: not available);
                                       0: the fixed values above */
    double t_oil_k, t_coolant_k;  /**< [K] */
} rs_engine_slow_t;

/** The next EEC1 or ET1 frame due at or before engine time t_engine_us (EEC1 at rpm): 1 with *f and
 *  its engine time *t_us, 0 when none is due yet. */
int rs_engine_slow_next(rs_engine_slow_t *s, double rpm, double t_engine_us, rw_can_frame_t *f, uint64_t *t_us);

/**
 * The frames the engine would send for log (rs_log.h), as candump -L lines (rs_candump.h) on out
 * with interface iface, in time order, at the log's times + t0_s (an epoch: can-utils' log2asc
 * takes a first frame in second 0 for "no time yet"): pressure frames (fd: PCYL_FD, else
 * classic PCYL) of runs of consecutive samples at one crank spacing, a multiple of 0.5 deg up to
 * 7.5 deg (a run ends at a full frame or a change of spacing: a faulty encoder's jump; a wider
 * spacing sends a frame per sample), each at
 * the time of its last sample rounded to 1 us, the E2E counter rolling over the frames; EEC1 at
 * the speed of the frame's last sample every 20 ms and ET1 with its temperatures every 1 s of log
 * time (rs_engine_slow_next).  NaN or out-of-range pressures go out as "not available" or
 * saturated (rw_proto_p_to_raw).  RS_OK, RS_E_VALUE (a crank angle off the 0.02 deg grid:
 * "sample N: ..."), RS_E_IO.  Frames written: *n_frames
 * (may be NULL).
 */
rs_status_t rs_engine_log_candump(FILE *out, const rs_log_t *log, int fd, const char *iface, double t0_s,
                                  unsigned long *n_frames, rs_err_t *err);

#endif /* RS_ENGINE_BUS_H */
