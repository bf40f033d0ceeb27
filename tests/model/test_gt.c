/* Greenwood-Tripp F2, F5/2 against the exact integral (quadrature tables
 * from gen_refs.c) and exact values of the closed forms. */
#include "rw_gt.h"
#include "rw_math.h"
#include "rw_model_tests.h"
#include "rw_refs.h"

/* Exact values of F_n(H) = (2 pi)^-1/2 int_H^inf (s - H)^n exp(-s^2/2) ds (Greenwood and Tripp 1970),
 * H = 0, 0.5, ..., 4, from the closed forms: F2 = 0.5 (1 + H^2) erfc(H/sqrt 2) - H exp(-H^2/2)/sqrt(2 pi),
 * F5/2 through the modified Bessel functions K_1/4, K_3/4 of H^2/4. */
static const double pub_f2[9] = {5.00000e-1, 2.09639e-1, 7.53398e-2, 2.28470e-2, 5.76873e-3,
                                 1.19932e-3, 2.03435e-4, 2.79459e-5, 3.09021e-6};
static const double pub_f52[9] = {6.16634e-1, 2.40402e-1, 8.05623e-2, 2.28631e-2, 5.42371e-3,
                                  1.06369e-3, 1.70873e-4, 2.23124e-5, 2.35338e-6};

static void test_gt_fit_vs_quadrature(void)
{
    rw_maxerr_t a32 = {0, 0}, a64 = {0, 0}, b32 = {0, 0}, b64 = {0, 0};
    rw_maxerr_t c32 = {0, 0}, c64 = {0, 0}, d32 = {0, 0}, d64 = {0, 0};
    int i;
    for (i = 0; i < RW_REF_GT_N; ++i) {
        const double h = rw_ref_gt_h[i];
        if (h > 7.0) {
            continue;
        }
        {
            const double e2_32 = rw_relerr((double)rw_gt_f2_f32(RW_GT_FIT, (float)h), rw_ref_gt_f2[i]);
            const double e2_64 = rw_relerr(rw_gt_f2_f64(RW_GT_FIT, h), rw_ref_gt_f2[i]);
            const double e5_32 = rw_relerr((double)rw_gt_f52_f32(RW_GT_FIT, (float)h), rw_ref_gt_f52[i]);
            const double e5_64 = rw_relerr(rw_gt_f52_f64(RW_GT_FIT, h), rw_ref_gt_f52[i]);
            if (h >= 0.0 && h <= 4.0) {
                rw_maxerr_add(&a32, e2_32, h);
                rw_maxerr_add(&a64, e2_64, h);
                rw_maxerr_add(&b32, e5_32, h);
                rw_maxerr_add(&b64, e5_64, h);
            }
            rw_maxerr_add(&c32, e2_32, h);
            rw_maxerr_add(&c64, e2_64, h);
            rw_maxerr_add(&d32, e5_32, h);
            rw_maxerr_add(&d64, e5_64, h);
        }
    }
    rw_test_note("F2  f32 max rel err, 0<=H<=4", a32.max_err);
    rw_test_note("F2  f64 max rel err, 0<=H<=4", a64.max_err);
    rw_test_note("F52 f32 max rel err, 0<=H<=4", b32.max_err);
    rw_test_note("F52 f64 max rel err, 0<=H<=4", b64.max_err);
    rw_test_note("F2  f32 max rel err, -1<=H<=7", c32.max_err);
    rw_test_note("F2  f64 max rel err, -1<=H<=7", c64.max_err);
    rw_test_note("F52 f32 max rel err, -1<=H<=7", d32.max_err);
    rw_test_note("F52 f64 max rel err, -1<=H<=7", d64.max_err);
    /* the accuracy the model needs: <= 0.5 % on 0..4 */
    RW_CHECK(a32.max_err <= 5e-3 && b32.max_err <= 5e-3);
    RW_CHECK(a64.max_err <= 5e-3 && b64.max_err <= 5e-3);
    /* what the fit is documented to reach (rw_gt.h) on the whole fitted range */
    RW_CHECK(c64.max_err <= 2e-5 && d64.max_err <= 2e-5);
    RW_CHECK(c32.max_err <= 5e-5 && d32.max_err <= 5e-5);
}

static void test_gt_published_values(void)
{
    int i;
    for (i = 0; i < 9; ++i) {
        const double h = 0.5 * i;
        RW_CHECK_NEAR(rw_gt_f2_f64(RW_GT_FIT, h), pub_f2[i], 0.0, 5e-5);
        RW_CHECK_NEAR(rw_gt_f52_f64(RW_GT_FIT, h), pub_f52[i], 0.0, 5e-5);
        RW_CHECK_NEAR(rw_gt_f2_f32(RW_GT_FIT, (float)h), pub_f2[i], 0.0, 1e-4);
        RW_CHECK_NEAR(rw_gt_f52_f32(RW_GT_FIT, (float)h), pub_f52[i], 0.0, 1e-4);
        /* and the quadrature table itself agrees with the published numbers */
        RW_CHECK_NEAR(rw_ref_gt_f2[25 * i + 50], pub_f2[i], 0.0, 1e-5);
        RW_CHECK_NEAR(rw_ref_gt_f52[25 * i + 50], pub_f52[i], 0.0, 1e-5);
    }
}

static void test_gt_tail(void)
{
    int i;
    double prev2 = rw_gt_f2_f64(RW_GT_FIT, 6.9);
    float prev52 = rw_gt_f52_f32(RW_GT_FIT, 6.9f);
    /* continuous at the end of the fitted range */
    RW_CHECK_NEAR(rw_gt_f2_f64(RW_GT_FIT, 7.0 + 1e-9), rw_gt_f2_f64(RW_GT_FIT, 7.0), 0.0, 1e-6);
    RW_CHECK_NEAR(rw_gt_f52_f64(RW_GT_FIT, -1.0 - 1e-9), rw_gt_f52_f64(RW_GT_FIT, -1.0), 0.0, 1e-6);
    for (i = 1; i <= 200; ++i) {
        const double h = 6.9 + 0.05 * i;
        const double f2 = rw_gt_f2_f64(RW_GT_FIT, h);
        const float f52 = rw_gt_f52_f32(RW_GT_FIT, (float)h);
        RW_CHECK(f2 >= 0.0 && f2 <= prev2 && rw_isfinite_f64(f2));
        RW_CHECK(f52 >= 0.0f && f52 <= prev52 && rw_isfinite_f32(f52));
        prev2 = f2;
        prev52 = f52;
    }
    RW_CHECK(rw_gt_f52_f32(RW_GT_FIT, 20.0f) == 0.0f);
    /* tail beyond the fit stays within 5 % of the quadrature up to H = 10 */
    for (i = 0; i < RW_REF_GT_N; ++i) {
        if (rw_ref_gt_h[i] > 7.0) {
            RW_CHECK_NEAR(rw_gt_f2_f64(RW_GT_FIT, rw_ref_gt_h[i]), rw_ref_gt_f2[i], 0.0, 0.05);
            RW_CHECK_NEAR(rw_gt_f52_f64(RW_GT_FIT, rw_ref_gt_h[i]), rw_ref_gt_f52[i], 0.0, 0.05);
        }
    }
    /* below the fit: increasing as H decreases, finite */
    RW_CHECK(rw_gt_f52_f64(RW_GT_FIT, -2.0) > rw_gt_f52_f64(RW_GT_FIT, -1.0));
    RW_CHECK(rw_gt_f2_f32(RW_GT_FIT, -3.0f) > rw_gt_f2_f32(RW_GT_FIT, -2.0f));
}

static void test_gt_study_fit(void)
{
    rw_maxerr_t e2 = {0, 0}, e5 = {0, 0};
    int i;
    /* spot values of Eqs. 11-12 evaluated by hand (python, double) */
    RW_CHECK_NEAR(rw_gt_f2_f64(RW_GT_STUDY, 0.0), 0.6550055592054148, 0.0, 1e-12);
    RW_CHECK_NEAR(rw_gt_f52_f64(RW_GT_STUDY, 0.0), 0.5487368328395404, 0.0, 1e-12);
    RW_CHECK_NEAR(rw_gt_f2_f64(RW_GT_STUDY, 2.0), 0.005471053139728112, 0.0, 1e-12);
    RW_CHECK_NEAR(rw_gt_f52_f32(RW_GT_STUDY, 2.0f), 0.005680033771683096, 0.0, 2e-6);
    RW_CHECK_NEAR(rw_gt_f2_f64(RW_GT_STUDY, 3.75), 4.459391012386967e-06, 0.0, 1e-12);
    RW_CHECK_NEAR(rw_gt_f52_f64(RW_GT_STUDY, 3.75), 7.558414976024107e-06, 0.0, 1e-12);
    RW_CHECK(rw_gt_f2_f64(RW_GT_STUDY, 4.5) == 0.0);
    /* continuous at H = 3.5 within the rounding of its printed coefficients */
    RW_CHECK_NEAR(rw_gt_f2_f64(RW_GT_STUDY, 3.5 + 1e-12), rw_gt_f2_f64(RW_GT_STUDY, 3.5), 0.0, 1e-3);
    RW_CHECK_NEAR(rw_gt_f52_f64(RW_GT_STUDY, 3.5 + 1e-12), rw_gt_f52_f64(RW_GT_STUDY, 3.5), 0.0, 2e-3);
    for (i = 0; i < RW_REF_GT_N; ++i) {
        const double h = rw_ref_gt_h[i];
        if (h >= 0.0 && h <= 3.5) {
            rw_maxerr_add(&e2, rw_relerr(rw_gt_f2_f64(RW_GT_STUDY, h), rw_ref_gt_f2[i]), h);
            rw_maxerr_add(&e5, rw_relerr(rw_gt_f52_f64(RW_GT_STUDY, h), rw_ref_gt_f52[i]), h);
        }
    }
    rw_test_note("study Eq.11 F2 max |rel dev| from exact, 0..3.5", e2.max_err);
    rw_test_note("study Eq.11 F2 at H", e2.at);
    rw_test_note("study Eq.12 F52 max |rel dev| from exact, 0..3.5", e5.max_err);
    rw_test_note("study Eq.12 F52 at H", e5.at);
    /* the documented caveat (rw_gt.h): the study's fits are off by tens of % */
    RW_CHECK(e2.max_err > 0.1 && e2.max_err < 0.5);
    RW_CHECK(e5.max_err > 0.1 && e5.max_err < 0.5);
}

static void test_gt_load_area(void)
{
    /* W_A/A and A_c/A of Eq. 10 at H = 1, eta beta sigma = 0.04,
     * sigma/beta = 1e-3, E* = 1e11 Pa, with the published F values. */
    RW_CHECK_NEAR(rw_gt_p_asp_pa_f64(RW_GT_FIT, 1.0, 0.04, 1e-3, 1e11), 1931725.5912329296, 0.0, 5e-5);
    RW_CHECK_NEAR(rw_gt_p_asp_pa_f32(RW_GT_FIT, 1.0f, 0.04f, 1e-3f, 1e11f), 1931725.5912329296, 0.0, 1e-4);
    RW_CHECK_NEAR(rw_gt_area_frac_f64(RW_GT_FIT, 1.0, 0.04), 0.0011897184346515073, 0.0, 5e-5);
    /* Eq. 6 with ring E = 206 GPa, nu = 0.3 and liner E = 175 GPa, nu = 0.27 */
    RW_CHECK_NEAR(rw_e_star_pa_f64(206e9, 0.3, 175e9, 0.27), 102931594603.12947, 0.0, 1e-14);
    RW_CHECK_NEAR(rw_e_star_pa_f32(206e9f, 0.3f, 175e9f, 0.27f), 102931594603.12947, 0.0, 1e-6);
}

void rw_tests_gt(void)
{
    RW_RUN(test_gt_fit_vs_quadrature);
    RW_RUN(test_gt_published_values);
    RW_RUN(test_gt_tail);
    RW_RUN(test_gt_study_fit);
    RW_RUN(test_gt_load_area);
}
