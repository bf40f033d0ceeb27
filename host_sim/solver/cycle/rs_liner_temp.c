/* Reference liner temperature model; see rs_liner_temp.h and docs/THERMAL.md. */
#include "rs_liner_temp.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_trace.h"
#include "rs_util.h"
#include "rw_lt.h"
#include "rw_kin.h"

#define LT_NTH 1440 /* 720 / RS_LT_STEP_DEG */

void rs_lt_opt_default(rs_lt_opt_t *opt)
{
    opt->axial = 1;
}

double rs_lt_woschni_wpm2k(double bore_m, double p_pa, double t_k, double w_mps)
{
    /* Heywood 1988, Eq. 12.19: h = 3.26 B^-0.2 p^0.8 T^-0.55 w^0.8 (B m, p kPa, T K, w m/s) */
    if (!(bore_m > 0.0) || !(p_pa > 0.0) || !(t_k > 0.0) || !(w_mps > 0.0)) {
        return 0.0;
    }
    return 3.26 * pow(bore_m, -0.2) * pow(1e-3 * p_pa, 0.8) * pow(t_k, -0.55) * pow(w_mps, 0.8);
}

static rs_status_t check_state(double load, double speed_rpm, rs_err_t *err)
{
    if (!(load > 0.0 && load <= 2.0)) { /* overloads to the accepted peak pressure (the tables' last node 1.5) */
        return rs_fail(err, RS_E_VALUE, "liner temperature: load: expected a number in (0, 2], got %.6g", load);
    }
    if (!(speed_rpm > 0.0 && speed_rpm <= 20000.0)) {
        return rs_fail(err, RS_E_VALUE, "liner temperature: speed: expected a number in (0, 20000] rpm, got %.6g",
                       speed_rpm);
    }
    return RS_OK;
}

/* cylinder volume at crank angle th [deg] and the piston travel x [m] */
static double cyl_volume_m3(const rs_config_t *cfg, double th, double *x_m)
{
    const double ap = 0.25 * RS_PI * cfg->bore_m * cfg->bore_m;
    const double vc = ap * cfg->stroke_m / (cfg->compression_ratio - 1.0);
    rw_kin_f64_t kin;
    (void)rw_kin_eval_f64(cfg->stroke_m, cfg->rod_m, cfg->speed_rpm, th, &kin);
    if (x_m != NULL) {
        *x_m = kin.x_m;
    }
    return vc + ap * kin.x_m;
}

/* the gas side at (load, speed) with the full-load heat release q_full_j of rs_trace_calibrate
 * (calibrated once by the callers that evaluate many states) */
static rs_status_t lt_gas_q(const rs_config_t *cfg, double q_full_j, double load, double speed_rpm, rs_lt_gas_t *gas,
                            rs_err_t *err)
{
    rs_trace_t tr;
    rs_synth_info_t info;
    rs_status_t st;
    if ((st = check_state(load, speed_rpm, err)) != RS_OK) {
        return st;
    }
    if ((st = rs_trace_synth_q(cfg, q_full_j, load, load, speed_rpm, RS_LT_STEP_DEG, &tr, &info, err)) != RS_OK) {
        return st;
    }
    st = rs_lt_gas_trace(cfg, &tr, speed_rpm, gas, err);
    rs_trace_free(&tr);
    if (st == RS_OK) {
        gas->imep_pa = info.imep_pa;
        gas->p_max_pa = info.p_max_pa;
        gas->load = load;
    }
    return st;
}

rs_status_t rs_lt_gas(const rs_config_t *cfg, double load, double speed_rpm, rs_lt_gas_t *gas, rs_err_t *err)
{
    double q_full_j;
    rs_status_t st;
    if (cfg == NULL || gas == NULL || err == NULL) {
        return RS_E_ARG;
    }
    if ((st = check_state(load, speed_rpm, err)) != RS_OK || (st = rs_trace_calibrate(cfg, &q_full_j, err)) != RS_OK) {
        return st;
    }
    return lt_gas_q(cfg, q_full_j, load, speed_rpm, gas, err);
}

rs_status_t rs_lt_gas_trace(const rs_config_t *cfg, const rs_trace_t *tr, double speed_rpm, rs_lt_gas_t *gas,
                            rs_err_t *err)
{
    static const double step = RS_LT_STEP_DEG;
    double x[LT_NTH], h[LT_NTH], ht[LT_NTH];
    double p_ivc, v_ivc, mr, p_evo, v_evo, t_evo, sp, vd, kx, h_sum = 0.0;
    size_t k;
    int i, j;
    if (gas == NULL) {
        return RS_E_ARG;
    }
    memset(gas, 0, sizeof *gas); /* n_z 0 marks it not computed on every error path */
    if (cfg == NULL || tr == NULL || err == NULL || tr->n < 2) {
        return RS_E_ARG;
    }
    if (!(speed_rpm > 0.0 && speed_rpm <= 20000.0)) {
        return rs_fail(err, RS_E_VALUE, "liner temperature: speed %.6g rpm outside (0, 20000]", speed_rpm);
    }
    kx = (cfg->k - 1.0) / cfg->k;
    gas->n_z = RS_LT_NZ;
    gas->dz_m = cfg->liner_length_m / (RS_LT_NZ - 1);
    gas->imep_pa = rs_trace_imep_pa(cfg, tr);
    for (k = 0; k < tr->n; ++k) {
        gas->p_max_pa = fmax(gas->p_max_pa, tr->p_pa[k]);
    }
    gas->load = NAN;
    gas->speed_rpm = speed_rpm;
    vd = 0.25 * RS_PI * cfg->bore_m * cfg->bore_m * cfg->stroke_m;
    sp = 2.0 * cfg->stroke_m * speed_rpm / 60.0; /* mean piston speed */
    /* trapped mass from the state at IVC: m R = p V / T (ideal gas) at the charge temperature */
    p_ivc = rs_trace_p_pa(tr, cfg->ivc_deg);
    v_ivc = cyl_volume_m3(cfg, cfg->ivc_deg, NULL);
    mr = p_ivc * v_ivc / cfg->lh_t_charge_k;
    p_evo = rs_trace_p_pa(tr, cfg->evo_deg);
    v_evo = cyl_volume_m3(cfg, cfg->evo_deg, NULL);
    t_evo = p_evo * v_evo / mr;
    for (i = 0; i < LT_NTH; ++i) {
        const double th = step * i;
        const double p = rs_trace_p_pa(tr, th);
        const double v = cyl_volume_m3(cfg, th, &x[i]);
        double t, w;
        if (th >= cfg->ivc_deg && th < cfg->evo_deg) {
            /* closed cycle: ideal gas with the trapped mass; Woschni's combustion term after SOC
             * with the motored pressure p_m = p_ivc (V_ivc / V)^n (Heywood 1988, 12.4) */
            t = p * v / mr;
            w = cfg->lh_woschni_c1_closed * sp;
            if (th >= cfg->soc_deg) {
                const double p_m = p_ivc * pow(v_ivc / v, cfg->poly_n);
                w += cfg->lh_woschni_c2_mpsk * vd * cfg->lh_t_charge_k / (p_ivc * v_ivc) * fmax(p - p_m, 0.0);
            }
        } else if (th >= cfg->evo_deg && th < cfg->ivo_deg) {
            /* blowdown and exhaust: the gas left in the cylinder expands isentropically (Heywood 1988, ch. 6) */
            t = t_evo * pow(p / p_evo, kx);
            w = cfg->lh_woschni_c1_exchange * sp;
        } else {
            /* IVO .. IVC: scavenged, fresh charge */
            t = cfg->lh_t_charge_k;
            w = cfg->lh_woschni_c1_exchange * sp;
        }
        h[i] = cfg->lh_woschni_scale * rs_lt_woschni_wpm2k(cfg->bore_m, p, t, w);
        ht[i] = h[i] * t;
        h_sum += h[i];
        if (h[i] > gas->h_peak_wpm2k) {
            gas->h_peak_wpm2k = h[i];
        }
        if (t > gas->t_gas_peak_k) {
            gas->t_gas_peak_k = t;
        }
    }
    gas->h_cycle_wpm2k = h_sum / LT_NTH;
    for (j = 0; j < RS_LT_NZ; ++j) {
        const double z = gas->dz_m * j;
        double sh = 0.0, sht = 0.0;
        for (i = 0; i < LT_NTH; ++i) {
            if (x[i] > z) { /* the crown is below the point: exposed to the gas */
                sh += h[i];
                sht += ht[i];
            }
        }
        gas->h_mean_wpm2k[j] = sh / LT_NTH;
        gas->t_gas_eff_k[j] = sh > 0.0 ? sht / sh : 0.0;
    }
    return RS_OK;
}

rs_status_t rs_lt_wall(const rs_config_t *cfg, const rs_lt_gas_t *gas, double t_coolant_k, double t_oil_k,
                       const rs_lt_opt_t *opt, rs_lt_res_t *res, rs_err_t *err)
{
    double gg[RS_LT_NZ], rhs[RS_LT_NZ], diag[RS_LT_NZ], tm[RS_LT_NZ], cp[RS_LT_NZ];
    double r_half, kk;
    rs_lt_opt_t o;
    int i, r;
    if (cfg == NULL || gas == NULL || res == NULL || err == NULL) {
        return RS_E_ARG;
    }
    memset(res, 0, sizeof *res);
    if (gas->n_z != RS_LT_NZ || !(gas->dz_m > 0.0)) {
        return rs_fail(err, RS_E_ARG, "liner temperature: gas side not computed");
    }
    if (!(t_coolant_k > 200.0 && t_coolant_k < 450.0) || !(t_oil_k > 200.0 && t_oil_k < 450.0)) {
        return rs_fail(err, RS_E_VALUE,
                       "liner temperature: coolant and oil temperatures: expected in (200, 450) K, got %.6g, %.6g",
                       t_coolant_k, t_oil_k);
    }
    if (opt != NULL) {
        o = *opt;
    } else {
        rs_lt_opt_default(&o);
    }
    r_half = 0.5 * cfg->lh_wall_thickness_m / cfg->lh_conductivity_wpmk; /* half-wall resistance */
    kk = cfg->lh_conductivity_wpmk * cfg->lh_wall_thickness_m / (gas->dz_m * gas->dz_m);
    res->n_z = RS_LT_NZ;
    res->dz_m = gas->dz_m;
    for (i = 0; i < RS_LT_NZ; ++i) {
        const double z = gas->dz_m * i;
        const int jacket = z <= cfg->lh_jacket_bottom_m;
        const double gc = 1.0 / (r_half + 1.0 / (jacket ? cfg->lh_h_coolant_wpm2k : cfg->lh_h_oil_wpm2k));
        const double tref = jacket ? t_coolant_k : t_oil_k;
        const double hm = gas->h_mean_wpm2k[i];
        gg[i] = hm > 0.0 ? 1.0 / (1.0 / hm + r_half) : 0.0; /* gas -> mid-wall */
        rhs[i] = gg[i] * gas->t_gas_eff_k[i] + gc * tref;
        diag[i] = gg[i] + gc;
    }
    if (!o.axial) {
        for (i = 0; i < RS_LT_NZ; ++i) {
            tm[i] = rhs[i] / diag[i];
        }
    } else {
        /* k t T'' + G_g (T_ge - T) + G_c (T_ref - T) = 0, vertex-centred finite volumes, adiabatic ends
         * (mirror node): -kk T[i-1] + (2 kk + G) T[i] - kk T[i+1] = rhs; Thomas algorithm */
        double lo[RS_LT_NZ], up[RS_LT_NZ];
        for (i = 0; i < RS_LT_NZ; ++i) {
            lo[i] = i == 0 ? 0.0 : (i == RS_LT_NZ - 1 ? -2.0 * kk : -kk);
            up[i] = i == RS_LT_NZ - 1 ? 0.0 : (i == 0 ? -2.0 * kk : -kk);
            diag[i] += 2.0 * kk;
        }
        cp[0] = up[0] / diag[0];
        tm[0] = rhs[0] / diag[0];
        for (i = 1; i < RS_LT_NZ; ++i) {
            const double den = diag[i] - lo[i] * cp[i - 1];
            cp[i] = up[i] / den;
            tm[i] = (rhs[i] - lo[i] * tm[i - 1]) / den;
        }
        for (i = RS_LT_NZ - 2; i >= 0; --i) {
            tm[i] -= cp[i] * tm[i + 1];
        }
    }
    for (i = 0; i < RS_LT_NZ; ++i) {
        res->q_wpm2[i] = gg[i] * (gas->t_gas_eff_k[i] - tm[i]);
        res->t_wall_k[i] = tm[i] + res->q_wpm2[i] * r_half;
        if (!isfinite(res->t_wall_k[i])) {
            return rs_fail(err, RS_E_SOLVER, "liner temperature: non-finite wall temperature at z = %.6g m",
                           gas->dz_m * i);
        }
    }
    /* rings: cycle-time mean of T_w under the face centre over the travel, plus the stated excess */
    for (r = 0; r < cfg->rings; ++r) {
        double s = 0.0;
        for (i = 0; i < LT_NTH; ++i) {
            double xp;
            (void)cyl_volume_m3(cfg, RS_LT_STEP_DEG * i, &xp);
            s += rs_lt_at(res, cfg->ring[r].position_m + 0.5 * cfg->ring[r].axial_height_m + xp);
        }
        res->t_ring_k[r] = s / LT_NTH + cfg->lh_ring_excess_k;
    }
    return RS_OK;
}

rs_status_t rs_liner_temp(const rs_config_t *cfg, const rs_lt_state_t *st, const rs_lt_opt_t *opt,
                          rs_lt_res_t *res, rs_err_t *err)
{
    rs_lt_gas_t gas;
    rs_status_t s;
    if (cfg == NULL || st == NULL || res == NULL || err == NULL) {
        return RS_E_ARG;
    }
    if ((s = rs_lt_gas(cfg, st->load, st->speed_rpm, &gas, err)) != RS_OK) {
        return s;
    }
    return rs_lt_wall(cfg, &gas, st->t_coolant_k, st->t_oil_k, opt, res, err);
}

double rs_lt_at(const rs_lt_res_t *res, double z_m)
{
    double f = z_m / res->dz_m;
    int i;
    if (!(f > 0.0)) {
        return res->t_wall_k[0];
    }
    if (f >= res->n_z - 1) {
        return res->t_wall_k[res->n_z - 1];
    }
    i = (int)f;
    f -= i;
    return res->t_wall_k[i] + f * (res->t_wall_k[i + 1] - res->t_wall_k[i]);
}

double rs_lt_calib_depth_m(const rs_config_t *cfg)
{
    return cfg->ring[0].position_m; /* the top ring's top face at TDC (depth = position + travel, rs_cycle) */
}

rs_status_t rs_lt_fit_scale(const rs_config_t *cfg, double *scale, rs_err_t *err)
{
    rs_config_t c;
    rs_lt_gas_t g1, g;
    rs_lt_res_t res;
    rs_status_t st;
    double lo = 0.01, hi = 10.0;
    int it, i;
    if (cfg == NULL || scale == NULL || err == NULL) {
        return RS_E_ARG;
    }
    c = *cfg;
    c.lh_woschni_scale = 1.0;
    if ((st = rs_lt_gas(&c, 1.0, c.speed_rpm, &g1, err)) != RS_OK) {
        return st;
    }
    /* h is proportional to the scale and T_ge does not depend on it: scale h_mean only */
    for (it = 0; it < 100 && hi - lo > 1e-6 * hi; ++it) {
        const double m = 0.5 * (lo + hi);
        g = g1;
        for (i = 0; i < RS_LT_NZ; ++i) {
            g.h_mean_wpm2k[i] *= m;
        }
        if ((st = rs_lt_wall(&c, &g, c.lh_t_coolant_rated_k, c.lh_t_oil_rated_k, NULL, &res, err)) != RS_OK) {
            return st;
        }
        if (rs_lt_at(&res, rs_lt_calib_depth_m(&c)) > c.liner_t_top_k) {
            hi = m;
        } else {
            lo = m;
        }
    }
    if (hi >= 10.0 * (1.0 - 1e-6) || lo <= 0.01 * (1.0 + 1e-6)) {
        return rs_fail(err, RS_E_SOLVER,
                       "liner temperature: [liner] t_top_k = %.6g K not reached with woschni_scale in [0.01, 10]",
                       c.liner_t_top_k);
    }
    *scale = 0.5 * (lo + hi);
    return RS_OK;
}

/* ---- reduced form ------------------------------------------------------------------------- */

static int increasing(int n, const double *v)
{
    int i;
    for (i = 1; i < n; ++i) {
        if (!(v[i] > v[i - 1])) {
            return 0;
        }
    }
    return 1;
}

rs_status_t rs_liner_temp_table(const rs_config_t *cfg, int n_speed, const double *speed_rpm, int n_load,
                                const double *load, int n_z, const double *z_m, rs_lt_table_t *tab,
                                rs_err_t *err)
{
    int i, j, k;
    double q_full_j; /* the heat-release calibration once for every node */
    const double dt = 10.0; /* the step of the sensitivities: exact, the model is linear in T_c, T_o */
    if (cfg == NULL || speed_rpm == NULL || load == NULL || z_m == NULL || tab == NULL || err == NULL) {
        return RS_E_ARG;
    }
    if (n_speed < 1 || n_speed > RS_LT_TAB_MAX_SPEED || n_load < 2 || n_load > RS_LT_TAB_MAX_LOAD || n_z < 2 ||
        n_z > RS_LT_TAB_MAX_Z || !increasing(n_speed, speed_rpm) || !increasing(n_load, load) ||
        !increasing(n_z, z_m) || !(z_m[0] >= 0.0) || !(z_m[n_z - 1] <= cfg->liner_length_m)) {
        return rs_fail(err, RS_E_VALUE,
                       "liner temperature table: expected 1..%d speeds, 2..%d loads, 2..%d depths in [0, length], "
                       "each increasing",
                       RS_LT_TAB_MAX_SPEED, RS_LT_TAB_MAX_LOAD, RS_LT_TAB_MAX_Z);
    }
    memset(tab, 0, sizeof *tab);
    tab->n_speed = n_speed;
    tab->n_load = n_load;
    tab->n_z = n_z;
    memcpy(tab->speed_rpm, speed_rpm, sizeof(double) * (size_t)n_speed);
    memcpy(tab->load, load, sizeof(double) * (size_t)n_load);
    memcpy(tab->z_m, z_m, sizeof(double) * (size_t)n_z);
    tab->t_coolant0_k = cfg->lh_t_coolant_rated_k;
    tab->t_oil0_k = cfg->lh_t_oil_rated_k;
    {
        const rs_status_t st = rs_trace_calibrate(cfg, &q_full_j, err);
        if (st != RS_OK) {
            return st;
        }
    }
    for (i = 0; i < n_speed; ++i) {
        for (j = 0; j < n_load; ++j) {
            rs_lt_gas_t gas;
            rs_lt_res_t r0, rc, ro;
            rs_status_t st;
            if ((st = lt_gas_q(cfg, q_full_j, load[j], speed_rpm[i], &gas, err)) != RS_OK ||
                (st = rs_lt_wall(cfg, &gas, tab->t_coolant0_k, tab->t_oil0_k, NULL, &r0, err)) != RS_OK ||
                (st = rs_lt_wall(cfg, &gas, tab->t_coolant0_k - dt, tab->t_oil0_k, NULL, &rc, err)) != RS_OK ||
                (st = rs_lt_wall(cfg, &gas, tab->t_coolant0_k, tab->t_oil0_k - dt, NULL, &ro, err)) != RS_OK) {
                return st;
            }
            tab->imep_pa[i][j] = gas.imep_pa;
            tab->p_max_pa[i][j] = gas.p_max_pa;
            if (j > 0 && !(tab->imep_pa[i][j] > tab->imep_pa[i][j - 1])) {
                return rs_fail(err, RS_E_VALUE,
                               "liner temperature table: IMEP not increasing with load at %.6g rpm (loads %.6g, %.6g)",
                               speed_rpm[i], load[j - 1], load[j]);
            }
            for (k = 0; k < n_z; ++k) {
                const double t0 = rs_lt_at(&r0, z_m[k]);
                tab->dt0_k[i][j][k] = t0 - tab->t_coolant0_k;
                tab->s_cool[i][j][k] = (t0 - rs_lt_at(&rc, z_m[k])) / dt;
                tab->s_oil[i][j][k] = (t0 - rs_lt_at(&ro, z_m[k])) / dt;
            }
        }
    }
    return RS_OK;
}

/* speed and load nodes of the ECU's tables: from idle to the overspeed trip (120 % of rated, the
 * accepted range of [limits]) and from idle load to 2.0 (the validated 16 MPa peak is load 1.25,
 * load 2.0 peaks at 24.3 MPa at rated speed on the study engine: the accepted 25 MPa).  An operating
 * point beyond the last node is clamped to it, so the nodes cover the accepted range: with 1.5 last,
 * a 20 MPa overload (load 1.61, IMEP 2.99 MPa) read its liner too cold and its ring 3 wear 1.29 x
 * low (issue 16); with 1.1 last, the 110 % speed and 16 MPa logs missed the liner wear target */
static const double lt_speed_frac[] = {500.0 / 1050.0, 750.0 / 1050.0, 1.0, 1.2};
static const double lt_loads[] = {0.05, 0.15, 0.3, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0};
#define LT_N_SPEED ((int)(sizeof lt_speed_frac / sizeof lt_speed_frac[0]))
#define LT_N_LOAD ((int)(sizeof lt_loads / sizeof lt_loads[0]))

void rs_liner_temp_table_nodes(const rs_config_t *cfg, int *n_speed, double *speed_rpm, int *n_load, double *load)
{
    int i;
    *n_speed = LT_N_SPEED;
    *n_load = LT_N_LOAD;
    for (i = 0; i < LT_N_SPEED; ++i) {
        speed_rpm[i] = lt_speed_frac[i] * cfg->speed_rpm;
    }
    for (i = 0; i < LT_N_LOAD; ++i) {
        load[i] = lt_loads[i];
    }
}

rs_status_t rs_liner_temp_table_uniform(const rs_config_t *cfg, int n_z, double z_max_m, rs_lt_table_t *tab,
                                        rs_err_t *err)
{
    double z[RS_LT_TAB_MAX_Z], sp[RS_LT_TAB_MAX_SPEED], ld[RS_LT_TAB_MAX_LOAD];
    int i, ns, nl;
    if (cfg == NULL || tab == NULL || err == NULL || n_z < 2 || n_z > RS_LT_TAB_MAX_Z || !(z_max_m > 0.0) ||
        z_max_m > cfg->liner_length_m) {
        return RS_E_ARG;
    }
    for (i = 0; i < n_z; ++i) {
        z[i] = z_max_m * i / (n_z - 1);
    }
    rs_liner_temp_table_nodes(cfg, &ns, sp, &nl, ld);
    return rs_liner_temp_table(cfg, ns, sp, nl, ld, n_z, z, tab, err);
}

rs_status_t rs_liner_temp_table_default(const rs_config_t *cfg, rs_lt_table_t *tab, rs_err_t *err)
{
    /* depths: where the profile bends.  The gas-side flux falls steeply below the top ring's TDC
     * position p1 (nodes graded as u^1.6 from p1 to the jacket bottom), the profile has kinks at the
     * jacket bottom (coolant -> oil, smoothed by axial conduction over a fin length ~3 cm above it)
     * and at the stroke (the lowest point the crown uncovers); below, it relaxes to the oil over a
     * few fin lengths (~5 cm) */
    double z[RS_LT_TAB_MAX_Z], sp[RS_LT_TAB_MAX_SPEED], ld[RS_LT_TAB_MAX_LOAD], p1, len, lo, hi;
    int n = 0, i, j, ns, nl;
    if (cfg == NULL || tab == NULL || err == NULL) {
        return RS_E_ARG;
    }
    p1 = cfg->ring[0].position_m;
    len = cfg->liner_length_m;
    lo = fmin(cfg->lh_jacket_bottom_m, cfg->stroke_m);
    hi = fmax(cfg->lh_jacket_bottom_m, cfg->stroke_m);
    z[n++] = 0.0;
    for (i = 0; i <= 10; ++i) {
        z[n++] = p1 + (lo - p1) * pow(i / 10.0, 1.6);
    }
    z[n++] = lo - 0.03; /* the fin's bend above the jacket bottom */
    z[n++] = lo - 0.012;
    z[n++] = 0.5 * (lo + hi);
    z[n++] = hi;
    z[n++] = hi + 0.02;
    z[n++] = hi + 0.05;
    z[n++] = hi + 0.09;
    z[n++] = hi + 0.15;
    z[n++] = len;
    /* sort, clip to the liner, drop nodes closer than 2 mm to the previous one */
    for (i = 1; i < n; ++i) {
        for (j = i; j > 0 && z[j] < z[j - 1]; --j) {
            const double t = z[j];
            z[j] = z[j - 1];
            z[j - 1] = t;
        }
    }
    for (i = 0, j = 0; i < n; ++i) {
        const double v = fmin(fmax(z[i], 0.0), len);
        if (j == 0 || v > z[j - 1] + 2e-3) {
            z[j++] = v;
        }
    }
    n = j;
    rs_liner_temp_table_nodes(cfg, &ns, sp, &nl, ld);
    return rs_liner_temp_table(cfg, ns, sp, nl, ld, n, z, tab, err);
}

/* the shared evaluation's view of the tables (model/engine/rw_lt) */
static void lt_view(const rs_lt_table_t *t, rw_lt_tab_f64_t *v)
{
    v->n_speed = (unsigned)t->n_speed;
    v->n_load = (unsigned)t->n_load;
    v->n_z = (unsigned)t->n_z;
    v->st_speed = RS_LT_TAB_MAX_LOAD * RS_LT_TAB_MAX_Z;
    v->st_load = RS_LT_TAB_MAX_Z;
    v->st_imep = RS_LT_TAB_MAX_LOAD;
    v->speed_rpm = t->speed_rpm;
    v->imep_pa = &t->imep_pa[0][0];
    v->z_m = t->z_m;
    v->dz_m = 0.0;
    v->dt0_k = &t->dt0_k[0][0][0];
    v->s_cool = &t->s_cool[0][0][0];
    v->s_oil = &t->s_oil[0][0][0];
    v->t_coolant0_k = t->t_coolant0_k;
    v->t_oil0_k = t->t_oil0_k;
}

double rs_lt_table_eval(const rs_lt_table_t *tab, double speed_rpm, double imep_pa, double t_coolant_k,
                        double t_oil_k, double z_m)
{
    rw_lt_tab_f64_t v;
    lt_view(tab, &v);
    return rw_lt_tab_eval_f64(&v, speed_rpm, imep_pa, t_coolant_k, t_oil_k, z_m);
}

rs_status_t rs_lt_table_check(const rs_config_t *cfg, const rs_lt_table_t *tab, int n_speed, int n_load,
                              double load_max, double z_min_m, double z_max_m, rs_lt_table_err_t *e, rs_err_t *err)
{
    int a, b, ic, io, k;
    double tl[4], q_full_j, ld_hi;
    rw_lt_tab_f64_t vt, vc;
    rs_lt_table_t *crude;
    if (cfg == NULL || tab == NULL || e == NULL || err == NULL || n_speed < 1 || n_load < 1) {
        return RS_E_ARG;
    }
    memset(e, 0, sizeof *e);
    {
        const rs_status_t st = rs_trace_calibrate(cfg, &q_full_j, err);
        if (st != RS_OK) {
            return st;
        }
    }
    /* the cruder form: the same tables with the sensitivities 1 / 0 in the jacket, 0 / 1 below */
    crude = malloc(sizeof *crude);
    if (crude == NULL) {
        return rs_fail(err, RS_E_MEM, "liner temperature check: out of memory");
    }
    *crude = *tab;
    for (a = 0; a < tab->n_speed; ++a) {
        for (b = 0; b < tab->n_load; ++b) {
            for (k = 0; k < tab->n_z; ++k) {
                const int jacket = tab->z_m[k] <= cfg->lh_jacket_bottom_m;
                crude->s_cool[a][b][k] = jacket ? 1.0 : 0.0;
                crude->s_oil[a][b][k] = jacket ? 0.0 : 1.0;
            }
        }
    }
    lt_view(tab, &vt);
    lt_view(crude, &vc);
    ld_hi = load_max > 0.0 && load_max < tab->load[tab->n_load - 1] ? load_max : tab->load[tab->n_load - 1];
    for (a = 0; a < 4; ++a) {
        tl[a] = cfg->lh_t_ambient_k + (cfg->lh_t_coolant_rated_k - cfg->lh_t_ambient_k) * a / 3.0;
    }
    for (a = 0; a < n_speed; ++a) {
        const double sp = n_speed == 1 ? tab->speed_rpm[tab->n_speed - 1]
                                       : tab->speed_rpm[0] + (tab->speed_rpm[tab->n_speed - 1] - tab->speed_rpm[0]) *
                                                                 a / (n_speed - 1);
        for (b = 0; b < n_load; ++b) {
            const double ld = n_load == 1 ? tab->load[0] : tab->load[0] + (ld_hi - tab->load[0]) * b / (n_load - 1);
            rs_lt_gas_t gas;
            rs_status_t st;
            if ((st = lt_gas_q(cfg, q_full_j, ld, sp, &gas, err)) != RS_OK) {
                free(crude);
                return st;
            }
            ++e->states;
            for (ic = 0; ic < 4; ++ic) {
                for (io = 0; io < 4; ++io) {
                    const double tc = tl[ic];
                    const double to = cfg->lh_t_ambient_k + (cfg->lh_t_oil_rated_k - cfg->lh_t_ambient_k) * io / 3.0;
                    rs_lt_res_t r;
                    if ((st = rs_lt_wall(cfg, &gas, tc, to, NULL, &r, err)) != RS_OK) {
                        free(crude);
                        return st;
                    }
                    for (k = 0; k < RS_LT_NZ && r.dz_m * k <= z_max_m + 1e-12; ++k) {
                        const double z = r.dz_m * k;
                        if (z < z_min_m - 1e-12) {
                            continue;
                        }
                        const double d = fabs(rw_lt_tab_eval_f64(&vt, sp, gas.imep_pa, tc, to, z) - r.t_wall_k[k]);
                        const double dc = fabs(rw_lt_tab_eval_f64(&vc, sp, gas.imep_pa, tc, to, z) - r.t_wall_k[k]);
                        if (d > e->max_abs_k) {
                            e->max_abs_k = d;
                            e->at_speed_rpm = sp;
                            e->at_load = ld;
                            e->at_z_m = z;
                            e->at_t_coolant_k = tc;
                            e->at_t_oil_k = to;
                        }
                        if (dc > e->max_abs_const_k) {
                            e->max_abs_const_k = dc;
                        }
                    }
                }
            }
        }
    }
    free(crude);
    return RS_OK;
}
