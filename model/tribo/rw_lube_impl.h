/* Template: Roelands and Dowson-Higginson (see rw_lube.h).  No include guard. */

static void RW_FN(rw_lube_clamp_)(const RW_T(rw_roelands) *oil, RW_REAL *p, RW_REAL *t)
{
    const RW_REAL pmin = RW_C(-0.5) * oil->p_r_pa;
    const RW_REAL pmax = RW_C(10.0) * oil->p_r_pa;
    const RW_REAL tmin = RW_C(RW_LUBE_T_MIN_K);
    if (!(*p > pmin)) {
        *p = pmin;
    }
    if (*p > pmax) {
        *p = pmax;
    }
    if (!(*t > tmin)) {
        *t = tmin;
    }
}

/* Temperature factor ((T - T_r)/(T0 - T_r))^-S0. */
static RW_REAL RW_FN(rw_roelands_tf_)(const RW_T(rw_roelands) *oil, RW_REAL t_k)
{
    return RW_FN(rw_pow)((t_k - oil->t_r_k) / (oil->t0_k - oil->t_r_k), -oil->s0);
}

void RW_FN(rw_roelands_prep)(const RW_T(rw_roelands) *oil, RW_REAL t_k, RW_T(rw_roelands_prep) *prep)
{
    RW_REAL p0 = RW_C(0.0);
    RW_FN(rw_lube_clamp_)(oil, &p0, &t_k);
    prep->ln_ratio = RW_FN(rw_log)(oil->mu0_pas / oil->mu_r_pas);
    prep->t_factor = RW_FN(rw_roelands_tf_)(oil, t_k);
}

RW_REAL RW_FN(rw_roelands_mu_prep_pas)(const RW_T(rw_roelands) *oil, const RW_T(rw_roelands_prep) *prep,
                                       RW_REAL p_pa)
{
    RW_REAL t_unused = oil->t0_k;
    RW_REAL pf;
    RW_FN(rw_lube_clamp_)(oil, &p_pa, &t_unused);
    pf = RW_FN(rw_pow)(RW_C(1.0) + p_pa / oil->p_r_pa, oil->z);
    return oil->mu0_pas * RW_FN(rw_exp)(prep->ln_ratio * (pf * prep->t_factor - RW_C(1.0)));
}

RW_REAL RW_FN(rw_roelands_mu_pas)(const RW_T(rw_roelands) *oil, RW_REAL p_pa, RW_REAL t_k)
{
    RW_T(rw_roelands_prep) prep;
    RW_FN(rw_roelands_prep)(oil, t_k, &prep);
    return RW_FN(rw_roelands_mu_prep_pas)(oil, &prep, p_pa);
}

RW_REAL RW_FN(rw_roelands_alpha_ppa)(const RW_T(rw_roelands) *oil, RW_REAL t_k)
{
    RW_REAL p0 = RW_C(0.0);
    RW_FN(rw_lube_clamp_)(oil, &p0, &t_k);
    /* d/dp of ln mu at p = 0: ln(mu0/mu_r) Z / p_r * tf */
    return RW_FN(rw_log)(oil->mu0_pas / oil->mu_r_pas) * oil->z / oil->p_r_pa *
           RW_FN(rw_roelands_tf_)(oil, t_k);
}

RW_REAL RW_FN(rw_dh_rho_kgpm3)(const RW_T(rw_dh) *oil, RW_REAL p_pa, RW_REAL t_k)
{
    /* clamp p so that 1 + C_B p stays positive */
    const RW_REAL pmin = RW_C(-0.5) / oil->c_b_ppa;
    if (!(p_pa > pmin)) {
        p_pa = pmin;
    }
    return oil->rho0_kgpm3 * (RW_C(1.0) + oil->c_a_ppa * p_pa / (RW_C(1.0) + oil->c_b_ppa * p_pa) +
                              oil->d_t_pk * (t_k - oil->t0_k));
}

RW_REAL RW_FN(rw_dh_dlnrho_dt_pk)(const RW_T(rw_dh) *oil, RW_REAL p_pa, RW_REAL t_k)
{
    return oil->rho0_kgpm3 * oil->d_t_pk / RW_FN(rw_dh_rho_kgpm3)(oil, p_pa, t_k);
}
