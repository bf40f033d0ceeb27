/* Estimator input stage: sample validation rules of rw_est.h. */
#include "rw_est.h"
#include "rw_math.h"
#include "rw_model_tests.h"

/* Study engine geometry (Table 1) for the tests. */
static const rw_est_cal_t cal = {0.29f, 0.57f, 0.0f, 25e6f, 100.0f, 2000.0f, 5.0f};

static void test_est_init_checks_calibration(void)
{
    rw_est_t e;
    rw_est_cal_t bad = cal;
    RW_CHECK(rw_est_init(NULL, &cal) == RW_E_ARG);
    RW_CHECK(rw_est_init(&e, NULL) == RW_E_ARG);
    bad.rod_m = 0.1f; /* shorter than the crank radius */
    RW_CHECK(rw_est_init(&e, &bad) == RW_E_CONFIG);
    RW_CHECK(rw_est_push_sample(&e, 10.0f, 1e5f, 1050.0f) == RW_E_CONFIG);
    bad = cal;
    bad.max_step_deg = rw_nan_f32();
    RW_CHECK(rw_est_init(&e, &bad) == RW_E_CONFIG);
    bad = cal;
    bad.p_max_pa = -1.0f;
    RW_CHECK(rw_est_init(&e, &bad) == RW_E_CONFIG);
    RW_CHECK(rw_est_init(&e, &cal) == RW_OK);
}

static void test_est_accepts_a_clean_cycle(void)
{
    rw_est_t e;
    int i;
    RW_CHECK(rw_est_init(&e, &cal) == RW_OK);
    for (i = 0; i < 3 * 720; ++i) {
        RW_CHECK(rw_est_push_sample(&e, (float)(i % 720), 2e5f, 1050.0f) == RW_OK);
    }
    RW_CHECK(e.diag.samples_ok == 3u * 720u);
    RW_CHECK(e.diag.cycles == 2u && e.diag.cycles_incomplete == 0u && e.diag.gaps == 0u);
    /* kinematics follow the last sample: 719 deg is 1 deg before TDC, moving up */
    RW_CHECK(e.kin.v_mps < 0.0f && e.kin.x_m < 1e-4f);
}

static void test_est_rejects_bad_samples(void)
{
    rw_est_t e;
    RW_CHECK(rw_est_init(&e, &cal) == RW_OK);
    RW_CHECK(rw_est_push_sample(&e, 100.0f, 2e5f, 1050.0f) == RW_OK);
    RW_CHECK(rw_est_push_sample(&e, 100.0f, 2e5f, 1050.0f) == RW_E_ORDER);  /* repeated */
    RW_CHECK(rw_est_push_sample(&e, 99.0f, 2e5f, 1050.0f) == RW_E_ORDER);   /* backwards */
    RW_CHECK(rw_est_push_sample(&e, 101.0f, rw_nan_f32(), 1050.0f) == RW_E_NAN);
    RW_CHECK(rw_est_push_sample(&e, rw_inf_f32(), 2e5f, 1050.0f) == RW_E_NAN);
    RW_CHECK(rw_est_push_sample(&e, 101.0f, -5.0f, 1050.0f) == RW_E_RANGE);
    RW_CHECK(rw_est_push_sample(&e, 101.0f, 1e9f, 1050.0f) == RW_E_RANGE);
    RW_CHECK(rw_est_push_sample(&e, 720.0f, 2e5f, 1050.0f) == RW_E_RANGE);
    RW_CHECK(rw_est_push_sample(&e, 101.0f, 2e5f, 5000.0f) == RW_E_RANGE);
    RW_CHECK(e.diag.rej_order == 2u && e.diag.rej_nan == 2u && e.diag.rej_range == 4u);
    /* none of them touched the state */
    RW_CHECK(e.last_deg == 100.0f && e.p_cyl_pa == 2e5f && e.diag.samples_ok == 1u);
    /* a gap is accepted, counted, and marks the cycle incomplete */
    RW_CHECK(rw_est_push_sample(&e, 130.0f, 2e5f, 1050.0f) == RW_OK);
    RW_CHECK(e.diag.gaps == 1u);
    RW_CHECK(rw_est_push_sample(&e, 400.0f, 2e5f, 1050.0f) == RW_OK); /* 270 deg ahead: a long gap */
    RW_CHECK(e.diag.gaps == 2u);
    RW_CHECK(rw_est_push_sample(&e, 390.0f, 2e5f, 1050.0f) == RW_E_ORDER); /* 10 deg behind, not 710 ahead */
}

static void test_est_gap_and_wrap(void)
{
    rw_est_t e;
    int i;
    RW_CHECK(rw_est_init(&e, &cal) == RW_OK);
    for (i = 0; i < 720; i += 4) {
        RW_CHECK(rw_est_push_sample(&e, (float)i, 2e5f, 1050.0f) == RW_OK);
    }
    RW_CHECK(rw_est_push_sample(&e, 20.0f, 2e5f, 1050.0f) == RW_OK); /* wrap with a 24-deg gap */
    RW_CHECK(e.diag.cycles == 1u && e.diag.cycles_incomplete == 1u && e.diag.gaps == 1u);
    rw_est_resync(&e);
    RW_CHECK(rw_est_push_sample(&e, 5.0f, 2e5f, 1050.0f) == RW_OK); /* any angle after resync */
}

static void test_est_counters_saturate(void)
{
    rw_est_t e;
    long i;
    RW_CHECK(rw_est_init(&e, &cal) == RW_OK);
    for (i = 0; i < 70000l; ++i) {
        (void)rw_est_push_sample(&e, rw_nan_f32(), 0.0f, 0.0f);
    }
    RW_CHECK(e.diag.rej_nan == 65535u);
}

void rw_tests_est_input(void)
{
    RW_RUN(test_est_init_checks_calibration);
    RW_RUN(test_est_accepts_a_clean_cycle);
    RW_RUN(test_est_rejects_bad_samples);
    RW_RUN(test_est_gap_and_wrap);
    RW_RUN(test_est_counters_saturate);
}
