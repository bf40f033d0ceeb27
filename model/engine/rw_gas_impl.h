/* Template: isentropic orifice flow (see rw_gas.h).  No include guard. */

/* ln(1 - x) for 0 <= x <= 0.25 by its series (bounded loop): avoids the
 * cancellation of log(1 - x) for small x.  40 terms: 0.25^40 / 40 < 1e-25. */
static RW_REAL RW_FN(rw_gas_log1m_)(RW_REAL x)
{
    RW_REAL term = x;
    RW_REAL sum = RW_C(0.0);
    int n;
    for (n = 1; n <= 40; ++n) {
        sum += term / (RW_REAL)n;
        term *= x;
    }
    return -sum;
}

/* e^y - 1 for |y| <= 0.5 by its series (bounded loop, 24 terms:
 * 0.5^24 / 24! ~ 1e-31). */
static RW_REAL RW_FN(rw_gas_expm1_)(RW_REAL y)
{
    RW_REAL term = y;
    RW_REAL sum = RW_C(0.0);
    int n;
    for (n = 1; n <= 24; ++n) {
        sum += term;
        term *= y / (RW_REAL)(n + 1);
    }
    return sum;
}

/* ln(1 - x) and 1 - (1 - x)^e (e = (k-1)/k) without cancellation, 0 < x < 1. */
static void RW_FN(rw_gas_terms_)(RW_REAL x, RW_REAL k, RW_REAL *ln_r, RW_REAL *one_m_re)
{
    RW_REAL e = (k - RW_C(1.0)) / k;
    RW_REAL y;
    if (x <= RW_C(0.25)) {
        *ln_r = RW_FN(rw_gas_log1m_)(x);
    } else {
        *ln_r = RW_FN(rw_log)(RW_C(1.0) - x);
    }
    y = e * *ln_r;
    if (y >= RW_C(-0.5)) {
        *one_m_re = -RW_FN(rw_gas_expm1_)(y);
    } else {
        *one_m_re = RW_C(1.0) - RW_FN(rw_exp)(y);
    }
}

RW_REAL RW_FN(rw_gas_crit_ratio)(RW_REAL k)
{
    if (!RW_ISFINITE(k) || !(k > RW_C(1.0))) {
        return RW_FN(rw_nan)();
    }
    return RW_FN(rw_pow)(RW_C(2.0) / (k + RW_C(1.0)), k / (k - RW_C(1.0)));
}

RW_REAL RW_FN(rw_gas_psi_choked)(RW_REAL k)
{
    if (!RW_ISFINITE(k) || !(k > RW_C(1.0))) {
        return RW_FN(rw_nan)();
    }
    return RW_FN(rw_sqrt)(k) * RW_FN(rw_pow)(RW_C(2.0) / (k + RW_C(1.0)),
                                             (k + RW_C(1.0)) / (RW_C(2.0) * (k - RW_C(1.0))));
}

/* Subcritical psi for 0 < x < 1 (caller checks the choke limit):
 * psi^2 = 2k/(k-1) r^(2/k) (1 - r^((k-1)/k)), r = 1 - x. */
static RW_REAL RW_FN(rw_gas_psi_sub_)(RW_REAL x, RW_REAL k)
{
    RW_REAL ln_r;
    RW_REAL om;
    RW_FN(rw_gas_terms_)(x, k, &ln_r, &om);
    if (om < RW_C(0.0)) {
        om = RW_C(0.0);
    }
    return RW_FN(rw_sqrt)(RW_C(2.0) * k / (k - RW_C(1.0)) * om) *
           RW_FN(rw_exp)(ln_r / k);
}

RW_REAL RW_FN(rw_gas_psi)(RW_REAL x, RW_REAL k)
{
    RW_REAL rc = RW_FN(rw_gas_crit_ratio)(k);
    if (!(rc == rc) || !RW_ISFINITE(x) || x < RW_C(0.0) || x > RW_C(1.0)) {
        return RW_FN(rw_nan)();
    }
    if (x <= RW_C(0.0)) {
        return RW_C(0.0);
    }
    if (x >= RW_C(1.0) - rc) {
        return RW_FN(rw_gas_psi_choked)(k);
    }
    return RW_FN(rw_gas_psi_sub_)(x, k);
}

RW_REAL RW_FN(rw_gas_orifice_mdot_kgps)(RW_REAL cd_area_m2, RW_REAL p_a_pa, RW_REAL t_a_k,
                                        RW_REAL p_b_pa, RW_REAL t_b_k, RW_REAL k,
                                        RW_REAL r_jpkgk)
{
    const RW_REAL delta = RW_C(RW_GAS_LIN_DX);
    RW_REAL pu;
    RW_REAL dp;
    RW_REAL x;
    RW_REAL rc;
    if (!RW_ISFINITE(cd_area_m2) || !RW_ISFINITE(p_a_pa) || !RW_ISFINITE(p_b_pa) ||
        !RW_ISFINITE(t_a_k) || !RW_ISFINITE(t_b_k) || !RW_ISFINITE(k) || !RW_ISFINITE(r_jpkgk) ||
        !(k > RW_C(1.0)) || !(r_jpkgk > RW_C(0.0)) || !(t_a_k > RW_C(0.0)) ||
        !(t_b_k > RW_C(0.0))) {
        return RW_FN(rw_nan)();
    }
    if (p_a_pa < RW_C(0.0)) {
        p_a_pa = RW_C(0.0);
    }
    if (p_b_pa < RW_C(0.0)) {
        p_b_pa = RW_C(0.0);
    }
    pu = p_a_pa > p_b_pa ? p_a_pa : p_b_pa;
    if (!(cd_area_m2 > RW_C(0.0)) || !(pu > RW_C(0.0))) {
        return RW_C(0.0);
    }
    dp = p_a_pa - p_b_pa;
    x = RW_FN(rw_fabs)(dp) / pu;
    if (x < delta) {
        /* Linearised region (see rw_gas.h): odd cubic matching value and
         * slope of the exact formula at |s| = 1. */
        RW_REAL s = dp / (pu * delta);
        RW_REAL ln_r;
        RW_REAL om;
        RW_REAL c;
        RW_REAL e = (k - RW_C(1.0)) / k;
        RW_REAL psi_l = RW_FN(rw_gas_psi_sub_)(delta, k);
        RW_REAL w = RW_C(0.5) + RW_C(0.25) * s * (RW_C(3.0) - s * s);
        RW_REAL inv_st = w / RW_FN(rw_sqrt)(t_a_k) + (RW_C(1.0) - w) / RW_FN(rw_sqrt)(t_b_k);
        RW_FN(rw_gas_terms_)(delta, k, &ln_r, &om);
        /* c = d ln psi / d ln x = x [ -1/(k (1-x)) + e (1-x)^(e-1) / (2 (1 - (1-x)^e)) ] */
        c = delta * (-RW_C(1.0) / (k * (RW_C(1.0) - delta)) +
                     RW_C(0.5) * e * (RW_C(1.0) - om) / ((RW_C(1.0) - delta) * om));
        return cd_area_m2 * pu * psi_l *
               (RW_C(0.5) * (RW_C(3.0) - c) * s + RW_C(0.5) * (c - RW_C(1.0)) * s * s * s) *
               inv_st / RW_FN(rw_sqrt)(r_jpkgk);
    }
    rc = RW_FN(rw_gas_crit_ratio)(k);
    {
        RW_REAL psi = (x >= RW_C(1.0) - rc) ? RW_FN(rw_gas_psi_choked)(k)
                                            : RW_FN(rw_gas_psi_sub_)(x, k);
        RW_REAL tu = dp > RW_C(0.0) ? t_a_k : t_b_k;
        RW_REAL m = cd_area_m2 * pu * psi / RW_FN(rw_sqrt)(r_jpkgk * tu);
        return dp > RW_C(0.0) ? m : -m;
    }
}
