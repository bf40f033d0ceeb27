/* Liner wall lag (model/engine/rw_lt): the backward-Euler weight against the exact first-order
 * response, its limits and its guards. */
#include "rw_lt.h"
#include "rw_math.h"
#include "rw_model_tests.h"

static void test_lt_lag_exact_response(void)
{
    /* a step of T_qs from 0 to 1 K: after n steps of dt the lagged T is 1 - (1 - alpha)^n, the
     * exact lumped wall 1 - exp(-n dt / tau); at 1050 rpm (dt 0.114 s) and tau 52 s the two differ
     * by less than dt / (2 tau) relative of the exact one at every step */
    const double dt = 120.0 / 1050.0, tau = 52.0;
    const double a = rw_lt_lag_alpha_f64(dt, tau);
    double t = 0.0, worst = 0.0;
    int n;
    for (n = 1; n <= 2000; ++n) {
        double exact, d;
        t = rw_lt_lag_step_f64(t, 1.0, a);
        exact = 1.0 - rw_exp_f64(-(double)n * dt / tau);
        d = t - exact;
        d = d < 0.0 ? -d : d;
        if (d > worst) {
            worst = d;
        }
    }
    rw_test_note("lag: max |backward Euler - exact| over 2000 cycles of a 1 K step [K]", worst);
    RW_CHECK(worst > 0.0 && worst < dt / (2.0 * tau));
    RW_CHECK_NEAR(a, dt / (tau + dt), 0.0, 1e-15);
    RW_CHECK_NEAR((double)rw_lt_lag_alpha_f32((float)dt, (float)tau), a, 0.0, 1e-6);
    /* the step itself: the weighted mean of the old value and the target, both precisions */
    RW_CHECK_NEAR(rw_lt_lag_step_f64(300.0, 400.0, 0.25), 325.0, 0.0, 1e-12);
    RW_CHECK(rw_lt_lag_step_f32(300.0f, 400.0f, 0.25f) == 325.0f);
    RW_CHECK(rw_lt_lag_step_f64(300.0, 400.0, 0.0) == 300.0 && rw_lt_lag_step_f64(300.0, 400.0, 1.0) == 400.0);
}

static void test_lt_lag_limits(void)
{
    RW_CHECK(rw_lt_lag_alpha_f64(0.0, 52.0) == 0.0);    /* no time: no change */
    RW_CHECK(rw_lt_lag_alpha_f64(-1.0, 52.0) == 0.0);
    RW_CHECK(rw_lt_lag_alpha_f64(0.1, 0.0) == 1.0);     /* no capacitance: quasi-steady */
    RW_CHECK(rw_lt_lag_alpha_f64(0.1, -5.0) == 1.0);
    RW_CHECK(rw_lt_lag_alpha_f32(rw_nan_f32(), 52.0f) == 1.0f);
    RW_CHECK(rw_lt_lag_alpha_f32(0.1f, rw_nan_f32()) == 1.0f);
    RW_CHECK(rw_lt_lag_alpha_f64(1e9, 52.0) > 0.999999); /* a long pause: the new profile */
}

/* the one fallback rule of both sides: known = finite and within (200, 450) K */
static void test_lt_temps_fallback(void)
{
    double dc, dd;
    float fc, fd;
    RW_CHECK(rw_lt_temps_f64(350.0, 340.0, 358.15, 353.15, &dc, &dd) == RW_LT_TEMPS_OK);
    RW_CHECK_NEAR(dc, 350.0 - 358.15, 1e-12, 0.0);
    RW_CHECK_NEAR(dd, 340.0 - 353.15, 1e-12, 0.0);
    RW_CHECK(rw_lt_temps_f64(rw_nan_f64(), 340.0, 358.15, 353.15, &dc, &dd) == RW_LT_TEMPS_COOLANT_SUB);
    RW_CHECK_NEAR(dc, 340.0 - 353.15, 1e-12, 0.0);
    RW_CHECK(dd == dc);
    RW_CHECK(rw_lt_temps_f64(350.0, 0.15, 358.15, 353.15, &dc, &dd) == RW_LT_TEMPS_OIL_SUB); /* ET1 oil raw 0 */
    RW_CHECK_NEAR(dd, 350.0 - 358.15, 1e-12, 0.0);
    RW_CHECK(rw_lt_temps_f64(500.0, rw_inf_f64(), 358.15, 353.15, &dc, &dd) == RW_LT_TEMPS_RATED);
    RW_CHECK(dc == 0.0 && dd == 0.0);
    RW_CHECK(rw_lt_temps_f32(rw_nan_f32(), rw_nan_f32(), 358.15f, 353.15f, &fc, &fd) == RW_LT_TEMPS_RATED);
    RW_CHECK(fc == 0.0f && fd == 0.0f);
    RW_CHECK(rw_lt_temps_f32(300.0f, 310.0f, 358.15f, 353.15f, &fc, &fd) == RW_LT_TEMPS_OK);
    RW_CHECK(rw_lt_temp_known_f32(200.5f) && !rw_lt_temp_known_f32(199.5f) && !rw_lt_temp_known_f32(450.0f));
    RW_CHECK(rw_lt_temp_known_f64(449.9) && !rw_lt_temp_known_f64(-rw_nan_f64()));
}

void rw_tests_lt(void)
{
    RW_RUN(test_lt_lag_exact_response);
    RW_RUN(test_lt_temps_fallback);
    RW_RUN(test_lt_lag_limits);
}
