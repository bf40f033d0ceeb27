/*
 * ECU firmware entry on the Cortex-M4F target: power-on self-test, the
 * calibration image from its own flash section (linker/: sector 11, flashed
 * apart from the code; checked by rw_cal_img_check), then the estimator
 * (input stage + model, all state static) fed from a sample mailbox.  The
 * target's CAN driver (bxCAN) is not written yet: its receive interrupt will
 * fill rw_sample_mailbox; until then nothing writes it and the loop sleeps,
 * but the whole estimator is linked, so the image shows its real flash, RAM
 * and stack within the budgets.  A refused calibration or self-test leaves
 * the reason in rw_boot_status and the estimator off (no wear is ever
 * estimated on a calibration that is not the one its CRC says).
 */
#include "rw_cal_img.h"
#include "rw_est.h"
#include "rw_selftest.h"

int main(void);

/** Why the ECU did not start its estimator (0: it did): RW_BOOT_E_* | the rw_cal_img_status_t. */
#define RW_BOOT_E_SELFTEST 0x100u
#define RW_BOOT_E_CAL 0x200u
#define RW_BOOT_E_INIT 0x400u
volatile uint32_t rw_boot_status;

extern const uint32_t rw_ld_cal_start[]; /* linker/: the calibration flash section */
extern const uint8_t rw_ld_cal_size[];   /* its size, as the symbol's address */

/** One crank-angle sample handed over by the receive interrupt (seq odd = being written). */
typedef struct {
    volatile uint32_t seq;
    volatile float crank_deg, p_cyl_pa, speed_rpm;
} rw_sample_mailbox_t;

rw_sample_mailbox_t rw_sample_mailbox;

static rw_est_cal_t rw_cal_in;     /* input-stage limits, from the generated calibration */
static rw_est_t rw_est;            /* input stage */
static rw_est_model_t rw_est_model; /* gas network, rings, wear table */

static void halt(uint32_t why)
{
    rw_boot_status = why;
    for (;;) {
        __asm volatile("wfi");
    }
}

int main(void)
{
    uint32_t seen = 0u;
    const rw_cal_t *cal = NULL;
    rw_cal_img_status_t cs;
    if (rw_selftest_run() != 0u) {
        halt(RW_BOOT_E_SELFTEST);
    }
    cs = rw_cal_img_check(rw_ld_cal_start, (uint32_t)(uintptr_t)rw_ld_cal_size, &cal, NULL);
    if (cs != RW_CAL_IMG_OK || cal == NULL) {
        halt(RW_BOOT_E_CAL | (uint32_t)cs);
    }
    rw_est_cal_from(cal, &rw_cal_in);
    if (rw_est_init(&rw_est, &rw_cal_in) != RW_OK || rw_est_model_init(&rw_est_model, cal) != RW_OK ||
        rw_est_attach(&rw_est, &rw_est_model) != RW_OK) {
        halt(RW_BOOT_E_INIT);
    }
    for (;;) {
        const uint32_t s = rw_sample_mailbox.seq;
        if (s != seen && (s & 1u) == 0u) {
            const float c = rw_sample_mailbox.crank_deg, p = rw_sample_mailbox.p_cyl_pa, n = rw_sample_mailbox.speed_rpm;
            if (rw_sample_mailbox.seq == s) { /* not overwritten meanwhile */
                seen = s;
                (void)rw_est_push_sample(&rw_est, c, p, n);
            }
            continue;
        }
        __asm volatile("wfi");
    }
}
