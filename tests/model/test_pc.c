/* Patir-Cheng factors: spot values of the published fits (Patir and Cheng 1978, 1979, coefficients
 * as tabulated in foam-extend's flowFactorsPatirCheng and R. Boman's EHD code), the
 * phi_f definition integrated numerically (gen_refs.c), hand-evaluated
 * table formulas and structural properties. */
#include "rw_math.h"
#include "rw_model_tests.h"
#include "rw_pc.h"
#include "rw_refs.h"

static void test_pc_spot_values_gamma1(void)
{
    /* gamma = 1, one rough surface (Vr = 1), H = 1 */
    RW_CHECK_NEAR(rw_pc_phi_x_f64(1.0, 1.0), 0.4859, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_s_f64(1.0, 1.0), 0.7956, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_f_f64(1.0), 1.6366, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_fs_f64(1.0, 1.0), 1.1468, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_fp_f64(1.0, 1.0), 0.2764, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_x_f64(3.0, 1.0), 0.8323, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_s_f64(3.0, 1.0), 0.5532, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_f_f64(3.0), 1.1667, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_fs_f64(3.0, 1.0), 0.2996, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_fp_f64(3.0, 1.0), 0.8067, 1e-4, 0.0);
    /* float32 variants agree with float64 */
    RW_CHECK_NEAR(rw_pc_phi_x_f32(1.0f, 1.0f), 0.4859, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_s_f32(3.0f, 1.0f), 0.5532, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_f_f32(1.0f), 1.6366, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_fs_f32(1.0f, 1.0f), 1.1468, 1e-4, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_fp_f32(3.0f, 1.0f), 0.8067, 1e-4, 0.0);
}

static void test_pc_other_gammas(void)
{
    /* table formulas evaluated by hand (python, double) */
    RW_CHECK_NEAR(rw_pc_phi_x_f64(2.0, 3.0), 1.0795495128834867, 0.0, 1e-13);
    RW_CHECK_NEAR(rw_pc_phi_y_f64(2.0, 1.0 / 3.0), 1.0795495128834867, 0.0, 1e-13);
    RW_CHECK_NEAR(rw_pc_phi_s_f64(6.0, 1.0), 0.25124456032713194, 0.0, 1e-13);
    RW_CHECK_NEAR(rw_pc_phi_fs_f64(2.0, 1.0 / 9.0), 1.1553292748054464, 0.0, 1e-13);
    RW_CHECK_NEAR(rw_pc_phi_fp_f64(2.0, 9.0), 0.8817212018182671, 0.0, 1e-13);
    /* halfway in ln(gamma) between 1 and 3 is the mean of the two */
    RW_CHECK_NEAR(rw_pc_phi_x_f64(2.0, 1.7320508075688772), 0.8929488488613756, 0.0, 1e-12);
    /* clamped outside [1/9, 9] */
    RW_CHECK(rw_pc_phi_x_f64(2.0, 100.0) == rw_pc_phi_x_f64(2.0, 9.0));
    RW_CHECK(rw_pc_phi_x_f64(2.0, 0.001) == rw_pc_phi_x_f64(2.0, 1.0 / 9.0));
}

static void test_pc_properties(void)
{
    int i;
    double prev = 0.0;
    /* phi_x -> 1 for thick films; isotropic phi_x == phi_y */
    RW_CHECK_NEAR(rw_pc_phi_x_f64(40.0, 1.0), 1.0, 1e-8, 0.0);
    RW_CHECK_NEAR(rw_pc_phi_x_f64(1000.0, 9.0), 1.0, 1e-3, 0.0);
    for (i = 0; i < 40; ++i) {
        const double h = 0.5 + 0.25 * i;
        RW_CHECK(rw_pc_phi_x_f64(h, 1.0) == rw_pc_phi_y_f64(h, 1.0));
        RW_CHECK(rw_pc_phi_x_f64(h, 1.0) > prev); /* increasing in H */
        prev = rw_pc_phi_x_f64(h, 1.0);
        /* transverse roughness (gamma < 1) blocks pressure flow more */
        RW_CHECK(rw_pc_phi_x_f64(h + 0.5, 1.0 / 6.0) < rw_pc_phi_x_f64(h + 0.5, 6.0));
    }
    /* Phi_s branches meet at H = 5 within 1 % (published fit) */
    RW_CHECK_NEAR(rw_pc_phi_s_f64(5.0, 1.0), rw_pc_phi_s_f64(5.0 + 1e-9, 1.0), 0.0, 1e-2);
    /* validity clamp */
    RW_CHECK(rw_pc_phi_x_f64(0.1, 1.0) == rw_pc_phi_x_f64(0.5, 1.0));
    RW_CHECK(rw_pc_phi_x_f64(0.7, 1.0 / 3.0) == rw_pc_phi_x_f64(1.0, 1.0 / 3.0));
    RW_CHECK(rw_pc_phi_fs_f64(7.5, 1.0) == 0.0);
    /* NaN input does not produce NaN */
    RW_CHECK(rw_isfinite_f32(rw_pc_phi_x_f32(rw_nan_f32(), 1.0f)));
}

static void test_pc_phi_f_definition(void)
{
    rw_maxerr_t e64 = {0, 0}, e32 = {0, 0};
    int i;
    for (i = 0; i < RW_REF_PHIF_N; ++i) {
        rw_maxerr_add(&e64, rw_relerr(rw_pc_phi_f_f64(rw_ref_phif_h[i]), rw_ref_phif_v[i]), rw_ref_phif_h[i]);
        rw_maxerr_add(&e32, rw_relerr((double)rw_pc_phi_f_f32((float)rw_ref_phif_h[i]), rw_ref_phif_v[i]),
                      rw_ref_phif_h[i]);
    }
    rw_test_note("phi_f f64 max rel err vs definition, H>3", e64.max_err);
    rw_test_note("phi_f f32 max rel err vs definition, H>3", e32.max_err);
    RW_CHECK(e64.max_err <= 1e-9);
    RW_CHECK(e32.max_err <= 2e-4); /* cancellation near z -> 1 in float */
    /* the two branches meet at H = 3 */
    RW_CHECK_NEAR(rw_pc_phi_f_f64(3.0 - 1e-9), rw_pc_phi_f_f64(3.0 + 1e-9), 0.0, 1e-6);
}

static void test_pc_contact_factor(void)
{
    RW_CHECK_NEAR(rw_pc_phi_c_f64(0.0), 0.5009745387735354, 0.0, 1e-14); /* exp(-0.6912) */
    RW_CHECK_NEAR(rw_pc_phi_c_f64(1.0), 0.8410535052886866, 0.0, 1e-13);
    RW_CHECK_NEAR(rw_pc_phi_c_f32(1.0f), 0.8410535052886866, 0.0, 1e-6);
    RW_CHECK(rw_pc_phi_c_f64(3.0) == 1.0);
    RW_CHECK(rw_pc_phi_c_f64(-1.0) == rw_pc_phi_c_f64(0.0));
    /* Eq. 2 is continuous with 1 at H = 3 within its printed digits */
    RW_CHECK_NEAR(rw_pc_phi_c_f64(3.0 - 1e-9), 1.0, 2e-3, 0.0);
}

void rw_tests_pc(void)
{
    RW_RUN(test_pc_spot_values_gamma1);
    RW_RUN(test_pc_other_gammas);
    RW_RUN(test_pc_properties);
    RW_RUN(test_pc_phi_f_definition);
    RW_RUN(test_pc_contact_factor);
}
