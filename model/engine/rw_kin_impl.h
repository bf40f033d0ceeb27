/* Template: crank-slider kinematics (see rw_kin.h).  No include guard. */

rw_status_t RW_FN(rw_kin_eval)(RW_REAL stroke_m, RW_REAL rod_m, RW_REAL speed_rpm,
                               RW_REAL crank_deg, RW_T(rw_kin) *out)
{
    RW_REAL r;
    RW_REAL lam;
    RW_REAL sn;
    RW_REAL cs;
    RW_REAL s2;
    RW_REAL s;
    RW_REAL w;
    if (out == NULL || !(stroke_m > RW_C(0.0)) || !(rod_m > RW_C(0.5) * stroke_m) ||
        !RW_ISFINITE(speed_rpm) || !RW_ISFINITE(crank_deg)) {
        return RW_E_ARG;
    }
    r = RW_C(0.5) * stroke_m;
    lam = r / rod_m;
    RW_FN(rw_sincos_deg)(crank_deg, &sn, &cs);
    s2 = RW_C(1.0) - lam * lam * sn * sn;
    s = RW_FN(rw_sqrt)(s2);
    w = speed_rpm * RW_C(0.10471975511965977); /* 2 pi / 60 */
    out->x_m = r * (RW_C(1.0) - cs) + rod_m * (RW_C(1.0) - s);
    out->v_mps = w * r * sn * (RW_C(1.0) + lam * cs / s);
    out->a_mps2 = w * w * r *
                  (cs + lam * ((cs * cs - sn * sn) / s + lam * lam * sn * sn * cs * cs / (s2 * s)));
    return RW_OK;
}
