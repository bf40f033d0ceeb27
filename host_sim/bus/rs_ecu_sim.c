/* The ECU program in this process.  See rs_ecu_sim.h. */
#include "rs_ecu_sim.h"

#include <string.h>

#include "rw_cal_study.h"
#include "rw_selftest.h"

int rs_ecu_sim_boot(rs_ecu_sim_t *e, const rw_hal_can_t *can, const rw_hal_time_t *tm,
                    const unsigned long *timeouts_ms, unsigned n_cyl)
{
    unsigned k;
    memset(e, 0, sizeof *e);
    rw_app_cfg_default(&e->cfg, &rw_cal_study);
    if (timeouts_ms != NULL) {
        e->cfg.pcyl_timeout_us = (uint32_t)(timeouts_ms[0] * 1000ul);
        e->cfg.speed_timeout_us = (uint32_t)(timeouts_ms[1] * 1000ul);
        e->cfg.et1_timeout_us = (uint32_t)(timeouts_ms[2] * 1000ul);
    }
    e->cfg.n_cyl = (uint8_t)n_cyl;
    if (rw_selftest_run() != 0u || rw_app_init(&e->app, &e->cfg, can, tm) != RW_OK) {
        return -1;
    }
    for (k = 0u; k < n_cyl; ++k) {
        if (rw_est_model_init(&e->model[k], &rw_cal_study) != RW_OK || rw_est_attach(&e->app.cyl[k].est, &e->model[k]) != RW_OK) {
            return -1;
        }
    }
    return 0;
}

const rw_cal_img_hdr_t *rs_ecu_sim_cal_hdr(void)
{
    return &rw_cal_study_img.hdr;
}
