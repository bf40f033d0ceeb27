/* Unit tests of model/engine/rw_gas (isentropic orifice flow).  Freestanding: only
 * rw_test.h and model headers.  Expected values are analytic identities or
 * hand-computed in the comments. */
#include "rw_test.h"
#include "rw_gas.h"

void rw_tests_gas(void);

#define R_AIR 287.0

/* k = 1.4: 2/(k+1) = 5/6, so psi* = sqrt(1.4) (5/6)^3 = 1.18321596 * 0.578703704
 * = 0.684731456 and r_c = (5/6)^3.5 = 0.528281788.  k = 1.3: r_c = 0.545727734
 * (the study's 0.546), psi* = 0.667262351. */
static void test_gas_constants(void)
{
    RW_CHECK_NEAR(rw_gas_psi_choked_f64(1.4), 0.6847314563772704, 0.0, 1e-13);
    RW_CHECK_NEAR(rw_gas_crit_ratio_f64(1.4), 0.5282817877171742, 0.0, 1e-13);
    RW_CHECK_NEAR(rw_gas_crit_ratio_f64(1.3), 0.545727733814065, 0.0, 1e-13);
    RW_CHECK_NEAR(rw_gas_crit_ratio_f64(1.3), 0.546, 5e-4, 0.0);
    RW_CHECK_NEAR(rw_gas_psi_choked_f64(1.3), 0.667262351240862, 0.0, 1e-13);
    RW_CHECK_NEAR(rw_gas_psi_choked_f32(1.4f), 0.6847314563772704, 0.0, 2e-6);
    /* invalid k */
    RW_CHECK(rw_gas_crit_ratio_f64(1.0) != rw_gas_crit_ratio_f64(1.0));
    RW_CHECK(rw_gas_psi_choked_f64(0.5) != rw_gas_psi_choked_f64(0.5));
}

/* Choked: Cd A = 1e-6 m^2, p_u = 1 MPa, T_u = 300 K, p_d = 0.1 MPa (r = 0.1 < r_c):
 * mdot = 1e-6 * 1e6 * 0.684731456 / sqrt(287 * 300 = 86100 -> 293.428015)
 *      = 2.33355856e-3 kg/s, independent of p_d while choked. */
static void test_gas_choked(void)
{
    double m = rw_gas_orifice_mdot_kgps_f64(1e-6, 1e6, 300.0, 1e5, 500.0, 1.4, R_AIR);
    RW_CHECK_NEAR(m, 0.0023335585606062267, 0.0, 1e-12);
    RW_CHECK_NEAR(rw_gas_orifice_mdot_kgps_f64(1e-6, 1e6, 300.0, 0.0, 500.0, 1.4, R_AIR), m, 0.0,
                  1e-14);
    RW_CHECK_NEAR(rw_gas_orifice_mdot_kgps_f64(1e-6, 1e6, 300.0, 5.2e5, 500.0, 1.4, R_AIR), m,
                  0.0, 1e-14);
    /* reverse direction: b upstream, the b temperature is used, sign flips */
    RW_CHECK_NEAR(rw_gas_orifice_mdot_kgps_f64(1e-6, 1e5, 500.0, 1e6, 300.0, 1.4, R_AIR), -m, 0.0,
                  1e-12);
    /* float32 variant */
    RW_CHECK_NEAR(rw_gas_orifice_mdot_kgps_f32(1e-6f, 1e6f, 300.0f, 1e5f, 500.0f, 1.4f, 287.0f), m,
                  0.0, 1e-5);
}

/* Subcritical, k = 2 (an identity, not a gas): psi^2 = 4 (r - r^1.5); r = 0.64
 * gives 4 (0.64 - 0.512) = 0.512, psi = 0.715541753 (r_c = (2/3)^2 = 0.444).
 * Cd A = 1e-6, p_u = 1e6, T = 348.4320557 K so that R T = 1e5 and
 * sqrt(R T) = 316.227766: mdot = 0.715541753 / 316.227766 = 2.26274170e-3. */
static void test_gas_subcritical_identity(void)
{
    double t = 1e5 / R_AIR;
    double m = rw_gas_orifice_mdot_kgps_f64(1e-6, 1e6, t, 0.64e6, t, 2.0, R_AIR);
    RW_CHECK_NEAR(rw_gas_psi_f64(0.36, 2.0), 0.7155417527999327, 0.0, 1e-13);
    RW_CHECK_NEAR(m, 0.7155417527999327 / 316.22776601683796, 0.0, 1e-12);
    RW_CHECK_NEAR(rw_gas_psi_f32(0.36f, 2.0f), 0.7155417527999327, 0.0, 2e-6);
}

/* Subcritical, k = 1.4: choose r = 0.8^1.4 = 0.731688083 so r^(1/k) = 0.8 and
 * r^((k+1)/k) = 0.8 r: psi^2 = 7 (0.64 - 0.8 r) = 7 * 0.054649534 -> psi = 0.618503625.
 * Cd A = 2e-6, p_u = 5e5, T_u = 400: mdot = 1.0 * 0.618503625 / sqrt(114800)
 * = 0.618503625 / 338.821487 = 1.82545573e-3. */
static void test_gas_subcritical_air(void)
{
    const double r = 0.7316880830837222;
    double m = rw_gas_orifice_mdot_kgps_f64(2e-6, 5e5, 400.0, 5e5 * r, 250.0, 1.4, R_AIR);
    RW_CHECK_NEAR(m, 0.001825455732156311, 0.0, 1e-12);
    RW_CHECK_NEAR(rw_gas_psi_f64(1.0 - r, 1.4), 0.6185036254793952, 0.0, 1e-13);
    RW_CHECK_NEAR(rw_gas_orifice_mdot_kgps_f32(2e-6f, 5e5f, 400.0f, (float)(5e5 * r), 250.0f,
                                               1.4f, 287.0f),
                  m, 0.0, 2e-5);
}

/* psi is continuous at the critical ratio (it is the maximum of the subcritical
 * formula there) and mdot is odd under swapping a and b. */
static void test_gas_continuity_and_symmetry(void)
{
    double rc = rw_gas_crit_ratio_f64(1.3);
    double lo = rw_gas_psi_f64(1.0 - rc * (1.0 + 1e-9), 1.3);
    double hi = rw_gas_psi_f64(1.0 - rc * (1.0 - 1e-9), 1.3);
    int i;
    RW_CHECK_NEAR(lo, hi, 0.0, 1e-9);
    RW_CHECK_NEAR(hi, 0.667262351240862, 0.0, 1e-9);
    for (i = 0; i <= 40; ++i) {
        double pb = 1e5 + 2.5e4 * (double)i; /* 1e5 .. 1.1e6 Pa, through p_a */
        double ab = rw_gas_orifice_mdot_kgps_f64(8e-7, 6e5, 450.0, pb, 380.0, 1.3, R_AIR);
        double ba = rw_gas_orifice_mdot_kgps_f64(8e-7, pb, 380.0, 6e5, 450.0, 1.3, R_AIR);
        RW_CHECK_NEAR(ab, -ba, 1e-20, 1e-14);
    }
    RW_CHECK(rw_gas_orifice_mdot_kgps_f64(8e-7, 6e5, 450.0, 6e5, 380.0, 1.3, R_AIR) == 0.0);
}

/* The linearised region: mdot is monotone decreasing in p_b over a sweep across
 * p_a (including both region boundaries), C0 and C1 at |s| = 1 and at s = 0 with
 * T_a != T_b, and its slope at equal pressures is finite. */
static void test_gas_linear_region(void)
{
    const double pa = 1e6;
    const double ca = 1e-6;
    const double d = RW_GAS_LIN_DX;
    double prev = 1.0;
    double h = 1e-3; /* Pa, for finite differences */
    int i;
    int mono = 1;
    for (i = -3000; i <= 3000; ++i) {
        double pb = pa * (1.0 + 1e-6 * (double)i); /* +-0.3 %: three region widths */
        double m = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pb, 400.0, 1.3, R_AIR);
        if (!(m < prev)) {
            mono = 0;
        }
        prev = m;
    }
    RW_CHECK(mono);
    /* boundaries |s| = 1 on both sides: p_b = p_a (1 - d) and p_a = p_b (1 - d) */
    {
        double pb = pa * (1.0 - d);
        double m0 = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pb - 1e-7, 400.0, 1.3, R_AIR);
        double m1 = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pb + 1e-7, 400.0, 1.3, R_AIR);
        double sl = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pb - 1e-7 - h, 400.0, 1.3, R_AIR);
        double sr = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pb + 1e-7 + h, 400.0, 1.3, R_AIR);
        RW_CHECK_NEAR(m0, m1, 0.0, 1e-8);
        RW_CHECK_NEAR((m0 - sl) / h, (sr - m1) / h, 0.0, 1e-3); /* C1 */
    }
    {
        double pb = pa / (1.0 - d); /* b upstream at the boundary */
        double m0 = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pb - 1e-7, 400.0, 1.3, R_AIR);
        double m1 = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pb + 1e-7, 400.0, 1.3, R_AIR);
        double sl = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pb - 1e-7 - h, 400.0, 1.3, R_AIR);
        double sr = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pb + 1e-7 + h, 400.0, 1.3, R_AIR);
        RW_CHECK(m0 < 0.0);
        RW_CHECK_NEAR(m0, m1, 0.0, 1e-8);
        RW_CHECK_NEAR((m0 - sl) / h, (sr - m1) / h, 0.0, 1e-3);
    }
    /* slope at s = 0 from both sides equal and finite; bounded by the secant to
     * the boundary times 1.5 (the cubic a s + b s^3 with a = (3 - c)/2 ~ 1.25). */
    {
        double hz = 1e-3; /* Pa: s = 1e-6 */
        double mp = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pa - hz, 400.0, 1.3, R_AIR);
        double mm = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pa + hz, 400.0, 1.3, R_AIR);
        double mb = rw_gas_orifice_mdot_kgps_f64(ca, pa, 500.0, pa * (1.0 - d), 400.0, 1.3, R_AIR);
        double secant = mb / (pa * d);
        RW_CHECK(mp > 0.0 && mm < 0.0);
        RW_CHECK_NEAR(mp / hz, -mm / hz, 0.0, 1e-5);
        RW_CHECK(mp / hz > secant && mp / hz < 1.5 * secant);
    }
}

/* Degenerate inputs. */
static void test_gas_degenerate(void)
{
    double nan_m = rw_gas_orifice_mdot_kgps_f64(1e-6, 1e6, -1.0, 1e5, 300.0, 1.3, R_AIR);
    RW_CHECK(rw_gas_orifice_mdot_kgps_f64(0.0, 1e6, 300.0, 1e5, 300.0, 1.3, R_AIR) == 0.0);
    RW_CHECK(rw_gas_orifice_mdot_kgps_f64(1e-6, 0.0, 300.0, 0.0, 300.0, 1.3, R_AIR) == 0.0);
    RW_CHECK(rw_gas_orifice_mdot_kgps_f64(1e-6, -5.0, 300.0, -1.0, 300.0, 1.3, R_AIR) == 0.0);
    RW_CHECK(nan_m != nan_m);
    nan_m = rw_gas_orifice_mdot_kgps_f64(1e-6, 1e6, 300.0, 1e5, 300.0, 1.0, R_AIR);
    RW_CHECK(nan_m != nan_m);
    /* negative downstream pressure is treated as vacuum: choked flow */
    RW_CHECK_NEAR(rw_gas_orifice_mdot_kgps_f64(1e-6, 1e6, 300.0, -3.0, 500.0, 1.4, R_AIR),
                  0.0023335585606062267, 0.0, 1e-12);
}

void rw_tests_gas(void)
{
    RW_RUN(test_gas_constants);
    RW_RUN(test_gas_choked);
    RW_RUN(test_gas_subcritical_identity);
    RW_RUN(test_gas_subcritical_air);
    RW_RUN(test_gas_continuity_and_symmetry);
    RW_RUN(test_gas_linear_region);
    RW_RUN(test_gas_degenerate);
}
