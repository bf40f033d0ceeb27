/* Template: Greenwood-Tripp functions (see rw_gt.h).  No include guard. */

#define RW_GT_NCOEF 9

/* Chebyshev coefficients of g(H) = ln F_n(H) + H^2/2 on [-1, 7], degree 8,
 * printed by `fit_gt 4 8 -1 7` and `fit_gt 5 8 -1 7`. */
static const RW_REAL RW_FN(rw_gt_c2_)[RW_GT_NCOEF] = {
    RW_C(-3.28565451707059546e+00), RW_C(-3.49865257345923953e+00),
    RW_C(7.44854275419973975e-01),  RW_C(-1.63453672386010445e-01),
    RW_C(3.02586942379726829e-02),  RW_C(-3.64407587692717610e-03),
    RW_C(-1.55675304197564659e-04), RW_C(2.34256348926871473e-04),
    RW_C(-6.91958355447813139e-05),
};
static const RW_REAL RW_FN(rw_gt_c52_)[RW_GT_NCOEF] = {
    RW_C(-3.40582358475149540e+00), RW_C(-3.92699988256210959e+00),
    RW_C(7.97112412694253960e-01),  RW_C(-1.64859595270959807e-01),
    RW_C(2.81257893925790020e-02),  RW_C(-2.85956545214365029e-03),
    RW_C(-2.72381366620597244e-04), RW_C(2.13833731332421657e-04),
    RW_C(-5.21629187579413914e-05),
};

/* Clenshaw evaluation of g and dg/dH at H in [-1, 7]. */
static void RW_FN(rw_gt_cheb_)(const RW_REAL *c, RW_REAL h, RW_REAL *g, RW_REAL *dg)
{
    const RW_REAL x = (h - RW_C(3.0)) * RW_C(0.25); /* map [-1,7] -> [-1,1] */
    RW_REAL b1 = RW_C(0.0);
    RW_REAL b2 = RW_C(0.0);
    RW_REAL d1 = RW_C(0.0);
    RW_REAL d2 = RW_C(0.0);
    RW_REAL t;
    int j;
    for (j = RW_GT_NCOEF - 1; j >= 1; --j) {
        /* derivative recurrence: d/dx of the Clenshaw sum */
        t = RW_C(2.0) * x * d1 - d2 + RW_C(2.0) * b1;
        d2 = d1;
        d1 = t;
        t = RW_C(2.0) * x * b1 - b2 + c[j];
        b2 = b1;
        b1 = t;
    }
    *g = x * b1 - b2 + c[0];
    *dg = (x * d1 - d2 + b1) * RW_C(0.25);
}

static RW_REAL RW_FN(rw_gt_fit_)(const RW_REAL *c, RW_REAL h)
{
    RW_REAL g;
    RW_REAL dg;
    if (h > RW_C(RW_GT_FIT_H_MAX)) {
        /* continue g like its asymptote c - (n+1) ln H, matched in value
         * and slope at H = 7 */
        RW_FN(rw_gt_cheb_)(c, RW_C(RW_GT_FIT_H_MAX), &g, &dg);
        g += dg * RW_C(RW_GT_FIT_H_MAX) * RW_FN(rw_log)(h * RW_C(1.0 / RW_GT_FIT_H_MAX));
        return RW_FN(rw_exp)(g - RW_C(0.5) * h * h);
    }
    if (h < RW_C(RW_GT_FIT_H_MIN)) {
        RW_REAL f;
        RW_FN(rw_gt_cheb_)(c, RW_C(RW_GT_FIT_H_MIN), &g, &dg);
        f = RW_FN(rw_exp)(g - RW_C(0.5));
        /* dF/dH = F (g' - H) at H = -1 */
        return f + f * (dg + RW_C(1.0)) * (h - RW_C(RW_GT_FIT_H_MIN));
    }
    RW_FN(rw_gt_cheb_)(c, h, &g, &dg);
    return RW_FN(rw_exp)(g - RW_C(0.5) * h * h);
}

/* Study Eqs. 11-12, read as F(H) = A exp(a ln(4-H) + b (ln(4-H))^2) for H <= 3.5 (the
 * printed form has typos; this reading is continuous with the second branch at 3.5). */
static RW_REAL RW_FN(rw_gt_study_)(RW_REAL h, RW_REAL a0, RW_REAL a1, RW_REAL a2, RW_REAL b0,
                                   RW_REAL b1)
{
    RW_REAL l;
    if (h > RW_C(4.0)) {
        return RW_C(0.0);
    }
    if (h > RW_C(3.5)) {
        return b0 * RW_FN(rw_pow)(RW_C(4.0) - h, b1);
    }
    l = RW_FN(rw_log)(RW_C(4.0) - h);
    return a0 * RW_FN(rw_exp)(a1 * l + a2 * l * l);
}

RW_REAL RW_FN(rw_gt_f2)(rw_gt_model_t model, RW_REAL h_ratio)
{
    if (model == RW_GT_STUDY) {
        return RW_FN(rw_gt_study_)(h_ratio, RW_C(1.705e-4), RW_C(4.05419), RW_C(1.37025),
                                   RW_C(8.8123e-5), RW_C(2.1523));
    }
    return RW_FN(rw_gt_fit_)(RW_FN(rw_gt_c2_), h_ratio);
}

RW_REAL RW_FN(rw_gt_f52)(rw_gt_model_t model, RW_REAL h_ratio)
{
    if (model == RW_GT_STUDY) {
        return RW_FN(rw_gt_study_)(h_ratio, RW_C(2.1339e-4), RW_C(3.804467), RW_C(1.341516),
                                   RW_C(1.1201e-4), RW_C(1.9447));
    }
    return RW_FN(rw_gt_fit_)(RW_FN(rw_gt_c52_), h_ratio);
}

RW_REAL RW_FN(rw_gt_p_asp_pa)(rw_gt_model_t model, RW_REAL h_ratio, RW_REAL ebs, RW_REAL sob,
                              RW_REAL e_star_pa)
{
    /* (16 sqrt2 / 15) pi = 4.7390751... */
    return RW_C(4.739075134035591) * ebs * ebs * RW_FN(rw_sqrt)(sob) * e_star_pa *
           RW_FN(rw_gt_f52)(model, h_ratio);
}

RW_REAL RW_FN(rw_gt_area_frac)(rw_gt_model_t model, RW_REAL h_ratio, RW_REAL ebs)
{
    return RW_C(9.869604401089358) * ebs * ebs * RW_FN(rw_gt_f2)(model, h_ratio);
}

RW_REAL RW_FN(rw_e_star_pa)(RW_REAL e1_pa, RW_REAL nu1, RW_REAL e2_pa, RW_REAL nu2)
{
    return RW_C(1.0) / ((RW_C(1.0) - nu1 * nu1) / e1_pa + (RW_C(1.0) - nu2 * nu2) / e2_pa);
}

#undef RW_GT_NCOEF
