/**
 * @file rs_ecu_sim.h
 * @brief The ECU program in this process: rw_app (firmware/app, unchanged)
 *        with the estimator attached (the model with the study calibration
 *        generated at build time, build/gen/rw_cal_study.h), on the caller's
 *        CAN port and clock.  `ringsim play --can loopback` and
 *        `ringsim soak` run it on the in-memory bus of hal/sim/loopback.h.
 *
 * A boot is what a power-up does in build/ringwear-ecu: the power-on
 * self-test, rw_app_init with the defaults of rw_app_cfg_default, the model
 * initialised and attached.  Everything in rs_ecu_sim_t is the ECU's RAM: a
 * second boot of the same struct starts from nothing, like a reset.  The
 * wear record (rw_svc) is attached by the caller when it wants one.
 *
 * Memory: rs_ecu_sim_t is about 20 KiB, caller-owned (static or heap); the
 * port and clock contexts are borrowed and must outlive it.  Not reentrant
 * on one instance.
 */
#ifndef RS_ECU_SIM_H
#define RS_ECU_SIM_H

#include "rw_app.h"
#include "rw_cal_img.h"

typedef struct {
    rw_app_cfg_t cfg;      /**< the configuration (borrowed by app) */
    rw_app_t app;
    rw_est_model_t model[RW_APP_MAX_CYL]; /**< model[i] attached to app.cyl[i].est, i < cfg.n_cyl */
} rs_ecu_sim_t;

/**
 * Boot the ECU on can and tm: reset *e, the defaults, timeouts_ms = {pressure, EEC1, ET1} [ms]
 * when not NULL, n_cyl cylinders (1..RW_APP_MAX_CYL), self-test, rw_app_init, a model attached
 * to every cylinder.  0, or -1 when the self-test, the configuration or the calibration was
 * refused.
 */
int rs_ecu_sim_boot(rs_ecu_sim_t *e, const rw_hal_can_t *can, const rw_hal_time_t *tm,
                    const unsigned long *timeouts_ms, unsigned n_cyl);

/** The header of the calibration image the in-process ECU runs on (the built-in study engine's,
 *  build/gen/rw_cal_study.h): its engine id and cylinder count for the player's checks. */
const rw_cal_img_hdr_t *rs_ecu_sim_cal_hdr(void);

#endif /* RS_ECU_SIM_H */
