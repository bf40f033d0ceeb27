/* Roelands and Dowson-Higginson against independent forms. */
#include "rw_lube.h"
#include "rw_math.h"
#include "rw_model_tests.h"
#include "rw_refs.h"

static void test_roelands_vs_log10_form(void)
{
    rw_roelands_f64_t o64;
    rw_roelands_f32_t o32;
    rw_maxerr_t e64 = {0, 0}, e32 = {0, 0};
    int i;
    o64.mu0_pas = RW_REF_ROE_MU0;
    o64.t0_k = RW_REF_ROE_T0;
    o64.mu_r_pas = RW_REF_ROE_MUR;
    o64.p_r_pa = 1.96e8;
    o64.t_r_k = 138.15;
    o64.z = RW_REF_ROE_Z;
    o64.s0 = RW_REF_ROE_S0;
    o32.mu0_pas = (float)o64.mu0_pas;
    o32.t0_k = (float)o64.t0_k;
    o32.mu_r_pas = (float)o64.mu_r_pas;
    o32.p_r_pa = 1.96e8f;
    o32.t_r_k = 138.15f;
    o32.z = (float)o64.z;
    o32.s0 = (float)o64.s0;
    for (i = 0; i < RW_REF_ROE_N; ++i) {
        rw_maxerr_add(&e64, rw_relerr(rw_roelands_mu_pas_f64(&o64, rw_ref_roe_p[i], rw_ref_roe_t[i]), rw_ref_roe_mu[i]),
                      rw_ref_roe_p[i]);
        rw_maxerr_add(&e32,
                      rw_relerr((double)rw_roelands_mu_pas_f32(&o32, (float)rw_ref_roe_p[i], (float)rw_ref_roe_t[i]),
                                rw_ref_roe_mu[i]),
                      rw_ref_roe_p[i]);
    }
    rw_test_note("Roelands f64 max rel err (0..330 MPa, 20..200 C)", e64.max_err);
    rw_test_note("Roelands f32 max rel err (0..330 MPa, 20..200 C)", e32.max_err);
    RW_CHECK(e64.max_err <= 1e-12);
    RW_CHECK(e32.max_err <= 2e-5);
    /* at p = 0, T = T0 it is mu0 exactly; viscosity falls with T, rises with p */
    RW_CHECK_NEAR(rw_roelands_mu_pas_f64(&o64, 0.0, o64.t0_k), o64.mu0_pas, 0.0, 1e-14);
    RW_CHECK(rw_roelands_mu_pas_f64(&o64, 0.0, 373.15) < o64.mu0_pas);
    RW_CHECK(rw_roelands_mu_pas_f64(&o64, 1e8, o64.t0_k) > o64.mu0_pas);
    /* alpha = Z ln(mu0/mu_r)/p_r at T0; compare with a central difference of ln mu */
    {
        const double dp = 1e3;
        const double fd = (rw_log_f64(rw_roelands_mu_pas_f64(&o64, dp, 350.0)) -
                           rw_log_f64(rw_roelands_mu_pas_f64(&o64, -dp, 350.0))) / (2.0 * dp);
        RW_CHECK_NEAR(rw_roelands_alpha_ppa_f64(&o64, 350.0), fd, 0.0, 1e-6);
        rw_test_note("Roelands alpha at 40 C [1/Pa]", rw_roelands_alpha_ppa_f64(&o64, o64.t0_k));
    }
    /* out-of-range inputs are clamped, never NaN */
    RW_CHECK(rw_isfinite_f32(rw_roelands_mu_pas_f32(&o32, -1e9f, 100.0f)));
}

static void test_dowson_higginson(void)
{
    rw_dh_f64_t d;
    rw_dh_f32_t f;
    d.rho0_kgpm3 = 925.0;
    d.t0_k = 313.15;
    d.c_a_ppa = 0.6e-9;
    d.c_b_ppa = 1.7e-9;
    d.d_t_pk = -7e-4;
    f.rho0_kgpm3 = 925.0f;
    f.t0_k = 313.15f;
    f.c_a_ppa = 0.6e-9f;
    f.c_b_ppa = 1.7e-9f;
    f.d_t_pk = -7e-4f;
    RW_CHECK(rw_dh_rho_kgpm3_f64(&d, 0.0, 313.15) == 925.0);
    /* 1 GPa: 1 + 0.6/2.7 */
    RW_CHECK_NEAR(rw_dh_rho_kgpm3_f64(&d, 1e9, 313.15), 925.0 * (1.0 + 0.6 / 2.7), 0.0, 1e-14);
    RW_CHECK_NEAR(rw_dh_rho_kgpm3_f32(&f, 1e9f, 313.15f), 925.0 * (1.0 + 0.6 / 2.7), 0.0, 1e-6);
    /* the compressibility limit 1 + C_A/C_B = 1.3529 of Dowson-Higginson rho/rho0 = 1 + C_A p/(1 + C_B p),
     * C_A = 0.6e-9, C_B = 1.7e-9 1/Pa (Dowson and Higginson 1966; the study's Eq. 4) */
    RW_CHECK_NEAR(rw_dh_rho_kgpm3_f64(&d, 1e15, 313.15) / 925.0, 1.0 + 0.6 / 1.7, 1e-6, 0.0);
    /* thermal term: 100 K hotter is 7 % lighter */
    RW_CHECK_NEAR(rw_dh_rho_kgpm3_f64(&d, 0.0, 413.15), 925.0 * 0.93, 0.0, 1e-14);
    /* d ln rho / dT: D_t / (1 + D_t (T - T0)) at p = 0 (-7e-4 / 0.93 at 100 K above T0), and against a
     * central difference of the density at 20 MPa */
    RW_CHECK_NEAR(rw_dh_dlnrho_dt_pk_f64(&d, 0.0, 413.15), -7e-4 / 0.93, 0.0, 1e-14);
    RW_CHECK_NEAR((double)rw_dh_dlnrho_dt_pk_f32(&f, 0.0f, 413.15f), -7e-4 / 0.93, 0.0, 1e-6);
    RW_CHECK_NEAR(rw_dh_dlnrho_dt_pk_f64(&d, 20e6, 380.0),
                  (rw_dh_rho_kgpm3_f64(&d, 20e6, 380.5) - rw_dh_rho_kgpm3_f64(&d, 20e6, 379.5)) /
                      rw_dh_rho_kgpm3_f64(&d, 20e6, 380.0),
                  0.0, 1e-9);
}

void rw_tests_lube(void)
{
    RW_RUN(test_roelands_vs_log10_form);
    RW_RUN(test_dowson_higginson);
}
