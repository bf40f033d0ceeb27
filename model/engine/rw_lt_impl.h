/* Template: liner wall temperature (see rw_lt.h).  No include guard. */

RW_REAL RW_FN(rw_lt_lag_alpha)(RW_REAL dt_s, RW_REAL tau_s)
{
    if (!(tau_s > RW_C(0.0)) || !RW_ISFINITE(tau_s) || !RW_ISFINITE(dt_s)) {
        return RW_C(1.0);
    }
    if (!(dt_s > RW_C(0.0))) {
        return RW_C(0.0);
    }
    return dt_s / (tau_s + dt_s);
}

int RW_FN(rw_lt_temp_known)(RW_REAL t_k)
{
    return RW_ISFINITE(t_k) && t_k > (RW_REAL)RW_LT_T_MIN_K && t_k < (RW_REAL)RW_LT_T_MAX_K;
}

rw_lt_temps_t RW_FN(rw_lt_temps)(RW_REAL t_coolant_k, RW_REAL t_oil_k, RW_REAL t_coolant0_k, RW_REAL t_oil0_k,
                                 RW_REAL *dtc_k, RW_REAL *dto_k)
{
    const int kc = RW_FN(rw_lt_temp_known)(t_coolant_k);
    const int ko = RW_FN(rw_lt_temp_known)(t_oil_k);
    if (kc && ko) {
        *dtc_k = t_coolant_k - t_coolant0_k;
        *dto_k = t_oil_k - t_oil0_k;
        return RW_LT_TEMPS_OK;
    }
    if (ko) {
        *dtc_k = t_oil_k - t_oil0_k;
        *dto_k = *dtc_k;
        return RW_LT_TEMPS_COOLANT_SUB;
    }
    if (kc) {
        *dtc_k = t_coolant_k - t_coolant0_k;
        *dto_k = *dtc_k;
        return RW_LT_TEMPS_OIL_SUB;
    }
    *dtc_k = RW_C(0.0);
    *dto_k = RW_C(0.0);
    return RW_LT_TEMPS_RATED;
}

void RW_FN(rw_lt_bracket)(unsigned n, const RW_REAL *a, RW_REAL v, unsigned *i, RW_REAL *f)
{
    unsigned k;
    if (n < 2u || !(v > a[0])) {
        *i = 0u;
        *f = RW_C(0.0);
        return;
    }
    if (v >= a[n - 1u]) {
        *i = n - 2u;
        *f = RW_C(1.0);
        return;
    }
    for (k = 0u; k < n - 2u && v >= a[k + 1u]; ++k) {
    }
    *i = k;
    *f = (v - a[k]) / (a[k + 1u] - a[k]);
}

void RW_FN(rw_lt_mix)(const RW_T(rw_lt_tab) *t, RW_REAL speed_rpm, RW_REAL imep_pa, RW_T(rw_lt_mix) *mx)
{
    unsigned is, m;
    RW_REAL fs;
    RW_FN(rw_lt_bracket)(t->n_speed, t->speed_rpm, speed_rpm, &is, &fs);
    for (m = 0u; m < 2u; ++m) {
        const unsigned i = is + m < t->n_speed ? is + m : t->n_speed - 1u;
        const RW_REAL ws = m == 0u ? RW_C(1.0) - fs : fs;
        const size_t c = (size_t)m * 2u; /* the corners (i, jl) and (i, jh) */
        unsigned jl, jh;
        RW_REAL fl;
        RW_FN(rw_lt_bracket)(t->n_load, t->imep_pa + (size_t)i * t->st_imep, imep_pa, &jl, &fl);
        jh = jl + 1u < t->n_load ? jl + 1u : jl;
        mx->off[c] = i * t->st_speed + jl * t->st_load;
        mx->off[c + 1u] = i * t->st_speed + jh * t->st_load;
        mx->w[c] = ws * (RW_C(1.0) - fl);
        mx->w[c + 1u] = ws * fl;
    }
}

RW_REAL RW_FN(rw_lt_mix_node)(const RW_T(rw_lt_tab) *t, const RW_T(rw_lt_mix) *mx, unsigned k, RW_REAL dtc_k,
                              RW_REAL dto_k)
{
    RW_REAL v = RW_C(0.0);
    unsigned c;
    for (c = 0u; c < 4u; ++c) {
        const unsigned o = mx->off[c] + k;
        v += mx->w[c] * (t->dt0_k[o] + t->s_cool[o] * dtc_k + t->s_oil[o] * dto_k);
    }
    return v;
}

RW_REAL RW_FN(rw_lt_tab_eval)(const RW_T(rw_lt_tab) *t, RW_REAL speed_rpm, RW_REAL imep_pa, RW_REAL t_coolant_k,
                              RW_REAL t_oil_k, RW_REAL z_m)
{
    const RW_REAL dtc = t_coolant_k - t->t_coolant0_k, dto = t_oil_k - t->t_oil0_k;
    RW_T(rw_lt_mix) mx;
    unsigned k;
    RW_REAL f, v0, v1;
    RW_FN(rw_lt_mix)(t, speed_rpm, imep_pa, &mx);
    if (t->z_m != NULL) {
        RW_FN(rw_lt_bracket)(t->n_z, t->z_m, z_m, &k, &f);
    } else {
        RW_REAL g = z_m / t->dz_m;
        if (!(g > RW_C(0.0))) {
            g = RW_C(0.0);
        }
        if (g >= (RW_REAL)(t->n_z - 1u)) {
            k = t->n_z - 2u;
            f = RW_C(1.0);
        } else {
            k = (unsigned)g;
            f = g - (RW_REAL)k;
        }
    }
    v0 = RW_FN(rw_lt_mix_node)(t, &mx, k, dtc, dto);
    v1 = RW_FN(rw_lt_mix_node)(t, &mx, k + 1u, dtc, dto);
    return t->t_coolant0_k + (v0 + f * (v1 - v0));
}
