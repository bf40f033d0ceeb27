/* INI-style engine configuration parser; see rs_config.h. */
#include "rs_config.h"
#include "rs_util.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rw_ep.h"
#include "rw_gt.h"
#include "rw_nvm.h"

typedef enum { K_NUM, K_INT, K_ENUM, K_STR } kind_t;
typedef enum { S_GLOBAL, S_RING, S_CHAMBER } scope_t;

/* Range: lo_open / hi_open make the bound exclusive. */
typedef struct {
    const char *section; /* "engine", ... or "ring" / "chamber" (indexed) */
    const char *key;
    kind_t kind;
    size_t off; /* into rs_config_t (global) or rs_ring_t / rs_chamber_t */
    double lo, hi;
    int lo_open, hi_open;
    const char *const *names; /* K_ENUM: NULL-terminated */
} key_t_;

static const char *const face_names[] = {"flat", "barrel", "measured", NULL};
static const char *const chamber_names[] = {"isothermal", "adiabatic", NULL};
static const char *const asperity_names[] = {"gt", "zmc", "ke", NULL};
static const char *const liner_t_names[] = {"linear", "heat", NULL};

#define G(sec, name, lo, hi, lo_open, hi_open) \
    {sec, #name, K_NUM, offsetof(rs_config_t, name), lo, hi, lo_open, hi_open, NULL}
#define GK(sec, key, field, lo, hi, lo_open, hi_open) \
    {sec, key, K_NUM, offsetof(rs_config_t, field), lo, hi, lo_open, hi_open, NULL}
#define R(name, lo, hi, lo_open, hi_open) \
    {"ring", #name, K_NUM, offsetof(rs_ring_t, name), lo, hi, lo_open, hi_open, NULL}
#define C(name, lo, hi, lo_open, hi_open) \
    {"chamber", #name, K_NUM, offsetof(rs_chamber_t, name), lo, hi, lo_open, hi_open, NULL}

static const key_t_ g_keys[] = {
    /* [engine] */
    G("engine", bore_m, 0.0, 2.0, 1, 0),
    G("engine", stroke_m, 0.0, 5.0, 1, 0),
    G("engine", rod_m, 0.0, 10.0, 1, 0),
    G("engine", speed_rpm, 0.0, 20000.0, 1, 0),
    G("engine", compression_ratio, 1.0, 40.0, 1, 0),
    G("engine", p_ambient_pa, 1e4, 2e5, 0, 0),
    G("engine", total_cycles, 0.0, 1e12, 0, 0),
    {"engine", "rings", K_INT, offsetof(rs_config_t, rings), 1.0, (double)RS_MAX_RINGS, 0, 0, NULL},
    {"engine", "cylinders", K_INT, offsetof(rs_config_t, cylinders), 1.0, 255.0, 0, 0, NULL},
    /* [combustion] */
    G("combustion", p_intake_pa, 1e4, 2e6, 0, 0),
    G("combustion", p_exhaust_pa, 1e4, 2e6, 0, 0),
    G("combustion", ivo_deg, 540.0, 720.0, 0, 0),
    G("combustion", evc_deg, 0.0, 180.0, 0, 0),
    G("combustion", ivc_deg, 180.0, 300.0, 0, 0),
    G("combustion", evo_deg, 420.0, 540.0, 0, 0),
    G("combustion", soc_deg, 300.0, 420.0, 0, 0),
    /* The heat-release model (rs_trace.h) in the ranges of real engines, so that a degenerate value
     * cannot calibrate to a wrong peak or an absurd heat release.  Burn duration: whole burns last
     * ~30..120 deg crank (SI, Heywood 1988, Internal Combustion Engine Fundamentals, ch. 9; DI diesel
     * at full load 50..80 deg, Ghojel 2010, Int. J. Engine Res. 11); 10 deg keeps 500 integration
     * steps (0.02 deg) across the burn, 180 deg is the whole expansion stroke.  Wiebe a fixes the
     * fraction burnt at the end of the duration, 1 - exp(-a): 2.3 is 90 %, the loosest end-of-burn
     * limit in use (90, 99 or 99.9 %, Ghojel 2010; a = 5 in Heywood 1988, Eq. 9.22).  Form factor m:
     * fitted values 0.5..1.5 (DI diesel) and 2 (SI) (same sources), 5 with a margin.  Polytropic
     * exponent of compression and expansion 1.3 +- 0.05 (Heywood 1988, 9.2); 1.2..1.4 with a
     * margin.  Blowdown e-folding angle: the blowdown lasts ~EVO..BDC, tens of degrees (Heywood
     * 1988, ch. 6); below 1 deg it would be a step. */
    G("combustion", burn_duration_deg, 10.0, 180.0, 0, 0),
    G("combustion", wiebe_a, 2.3, 20.0, 0, 0),
    G("combustion", wiebe_m, 0.0, 5.0, 0, 0),
    G("combustion", poly_n, 1.2, 1.4, 0, 0),
    G("combustion", blowdown_deg, 1.0, 180.0, 0, 0),
    G("combustion", p_peak_pa, 1e5, 5e7, 1, 0),
    /* [oil] */
    GK("oil", "rho0_kgpm3", oil_rho0_kgpm3, 500.0, 1500.0, 0, 0),
    GK("oil", "mu0_pas", oil_mu0_pas, 0.0, 100.0, 1, 0),
    GK("oil", "t0_k", oil_t0_k, 200.0, 600.0, 0, 0),
    GK("oil", "mu_r_pas", oil_mu_r_pas, 0.0, 1.0, 1, 0),
    GK("oil", "p_r_pa", oil_p_r_pa, 0.0, 1e10, 1, 0),
    GK("oil", "t_r_k", oil_t_r_k, 0.0, 300.0, 0, 0),
    GK("oil", "z", oil_z, 0.0, 2.0, 1, 0),
    GK("oil", "s0", oil_s0, 0.0, 5.0, 0, 0),
    GK("oil", "c_a_ppa", oil_c_a_ppa, 0.0, 1e-6, 0, 0),
    GK("oil", "c_b_ppa", oil_c_b_ppa, 0.0, 1e-6, 0, 0),
    GK("oil", "d_t_pk", oil_d_t_pk, -1e-2, 0.0, 0, 0),
    /* [liner] */
    GK("liner", "e_pa", liner_e_pa, 1e9, 1e12, 0, 0),
    GK("liner", "nu", liner_nu, 0.0, 0.5, 0, 1),
    GK("liner", "rho_kgpm3", liner_rho_kgpm3, 1000.0, 25000.0, 0, 0),
    GK("liner", "sigma_m", liner_sigma_m, 0.0, 1e-4, 1, 0),
    GK("liner", "sigma_runin_m", liner_sigma_runin_m, 0.0, 1e-4, 1, 0),
    GK("liner", "length_m", liner_length_m, 0.0, 10.0, 1, 0),
    GK("liner", "t_top_k", liner_t_top_k, 200.0, 1000.0, 0, 0),
    GK("liner", "t_bottom_k", liner_t_bottom_k, 200.0, 1000.0, 0, 0),
    {"liner", "temperature", K_ENUM, offsetof(rs_config_t, liner_t_model), 0, 0, 0, 0, liner_t_names},
    GK("liner", "yield_pa", liner_yield_pa, 1e6, 1e10, 0, 0),
    GK("liner", "hardness_pa", liner_hardness_pa, 1e6, 1e11, 0, 0),
    GK("liner", "bore_order2_amp_m", bore_amp_m[0], 0.0, 1e-3, 0, 0),
    GK("liner", "bore_order2_phase_deg", bore_phase_deg[0], -360.0, 360.0, 0, 0),
    GK("liner", "bore_order3_amp_m", bore_amp_m[1], 0.0, 1e-3, 0, 0),
    GK("liner", "bore_order3_phase_deg", bore_phase_deg[1], -360.0, 360.0, 0, 0),
    GK("liner", "bore_order4_amp_m", bore_amp_m[2], 0.0, 1e-3, 0, 0),
    GK("liner", "bore_order4_phase_deg", bore_phase_deg[2], -360.0, 360.0, 0, 0),
    /* [liner_heat] (rs_liner_temp.h; values and sources in the engine file).  Ranges: walls of real
     * liners (a few mm .. a tenth of a metre); conductivities of liner materials (cast irons
     * 30..60 W/(m K), steels 15..55, aluminium alloys to ~200); convection coefficients of liquids,
     * 10..1e5 W/(m^2 K) from free convection to boiling (Incropera and DeWitt, Fundamentals of Heat
     * and Mass Transfer, Table 1.1); Woschni's constants within a factor ~3 of his values (Heywood
     * 1988, 12.4); temperatures of liquid coolant and oil. */
    GK("liner_heat", "wall_thickness_m", lh_wall_thickness_m, 1e-3, 0.2, 0, 0),
    GK("liner_heat", "conductivity_wpmk", lh_conductivity_wpmk, 5.0, 250.0, 0, 0),
    GK("liner_heat", "h_coolant_wpm2k", lh_h_coolant_wpm2k, 10.0, 1e5, 0, 0),
    GK("liner_heat", "jacket_bottom_m", lh_jacket_bottom_m, 0.0, 10.0, 0, 0),
    GK("liner_heat", "h_oil_wpm2k", lh_h_oil_wpm2k, 10.0, 1e5, 0, 0),
    GK("liner_heat", "woschni_c1_exchange", lh_woschni_c1_exchange, 2.0, 20.0, 0, 0),
    GK("liner_heat", "woschni_c1_closed", lh_woschni_c1_closed, 0.5, 7.0, 0, 0),
    GK("liner_heat", "woschni_c2_mpsk", lh_woschni_c2_mpsk, 0.0, 1e-2, 0, 0),
    GK("liner_heat", "woschni_scale", lh_woschni_scale, 0.01, 10.0, 0, 0),
    GK("liner_heat", "t_charge_k", lh_t_charge_k, 230.0, 500.0, 0, 0),
    GK("liner_heat", "t_coolant_rated_k", lh_t_coolant_rated_k, 230.0, 450.0, 0, 1),
    GK("liner_heat", "t_oil_rated_k", lh_t_oil_rated_k, 230.0, 450.0, 0, 1),
    GK("liner_heat", "t_ambient_k", lh_t_ambient_k, 230.0, 330.0, 0, 0),
    GK("liner_heat", "ring_excess_k", lh_ring_excess_k, -50.0, 200.0, 0, 0),
    /* the wall's lumped time constant: from seconds (a thin steel wall on boiling) to an hour */
    GK("liner_heat", "wall_tau_s", lh_wall_tau_s, 1.0, 3600.0, 0, 0),
    /* [contact] */
    G("contact", eta_beta_sigma, 0.0, 1.0, 1, 0),
    G("contact", sigma_over_beta, 0.0, 1.0, 1, 0),
    G("contact", pc_gamma, 1.0 / 9.0, 9.0, 0, 0),
    G("contact", boundary_friction, 0.0, 1.0, 0, 0),
    G("contact", tau0_pa, 0.0, 1e9, 0, 0),
    {"contact", "asperity_model", K_ENUM, offsetof(rs_config_t, asperity_model), 0, 0, 0, 0, asperity_names},
    /* [gas] */
    {"gas", "chamber_model", K_ENUM, offsetof(rs_config_t, chamber_model), 0, 0, 0, 0,
     chamber_names},
    G("gas", cd, 0.0, 1.0, 1, 0),
    G("gas", k, 1.0, 1.67, 1, 0),
    G("gas", r_jpkgk, 0.0, 1e4, 1, 0),
    G("gas", p_crankcase_pa, 1e3, 1e6, 0, 0),
    G("gas", t_crankcase_k, 200.0, 1000.0, 0, 0),
    G("gas", t_cyl_k, 200.0, 3000.0, 0, 0),
    /* [wear] */
    GK("wear", "kappa", wear_kappa, 0.0, 1.0, 0, 0),
    /* [solver] */
    G("solver", rtol, 1e-12, 0.1, 0, 0),
    G("solver", atol_pa, 0.0, 1e5, 1, 0),
    G("solver", periodic_tol, 1e-14, 0.1, 0, 0),
    G("solver", out_step_deg, 0.01, 10.0, 0, 0),
    G("solver", h_max_deg, 1e-3, 90.0, 0, 0),
    {"solver", "max_cycles", K_INT, offsetof(rs_config_t, max_cycles), 1.0, 100000.0, 0, 0, NULL},
    /* [limits] (values and sources in the engine file; cross-checks in check_invariants): speeds as
     * [engine] speed_rpm, pressures as [combustion] p_peak_pa; the wear factor of an
     * out-of-calibration cycle at least 1 (conservative) and at most 10 */
    GK("limits", "accept_rpm_min", lim_accept_rpm_min, 0.0, 20000.0, 1, 0),
    GK("limits", "accept_rpm_max", lim_accept_rpm_max, 0.0, 20000.0, 1, 0),
    GK("limits", "accept_p_max_pa", lim_accept_p_max_pa, 1e5, 5e7, 1, 0),
    GK("limits", "valid_rpm_min", lim_valid_rpm_min, 0.0, 20000.0, 1, 0),
    GK("limits", "valid_rpm_max", lim_valid_rpm_max, 0.0, 20000.0, 1, 0),
    GK("limits", "valid_p_max_pa", lim_valid_p_max_pa, 1e5, 5e7, 1, 0),
    GK("limits", "ooc_wear_factor", lim_ooc_wear_factor, 1.0, 10.0, 0, 0),
    /* [ring.N] */
    {"ring", "face", K_ENUM, offsetof(rs_ring_t, face), 0, 0, 0, 0, face_names},
    R(crown_height_m, 0.0, 1e-3, 0, 0),
    R(crown_offset_m, -0.05, 0.05, 0, 0),
    R(edge_drop_m, 0.0, 1e-3, 0, 0),
    R(edge_length_m, 0.0, 0.05, 0, 0),
    {"ring", "profile_file", K_STR, offsetof(rs_ring_t, profile_file), 0, 0, 0, 0, NULL},
    R(axial_height_m, 0.0, 0.1, 1, 0),
    R(radial_width_m, 0.0, 0.1, 1, 0),
    R(back_height_m, 0.0, 0.1, 0, 0),
    R(back_diameter_m, 0.0, 10.0, 1, 0),
    R(gap_width_m, 0.0, 0.1, 0, 0),
    R(gap_angle_deg, -360.0, 360.0, 0, 0),
    R(tip_lift_m, -1e-3, 1e-3, 0, 0),
    R(tip_length_m, 0.0, 1.0, 0, 0),
    R(blowby_area_m2, 0.0, 1e-3, 0, 0),
    R(position_m, 0.0, 1.0, 0, 0),
    R(elastic_pressure_pa, 0.0, 1e8, 0, 0),
    R(e_pa, 1e9, 1e12, 0, 0),
    R(nu, 0.0, 0.5, 0, 1),
    R(rho_kgpm3, 1000.0, 25000.0, 0, 0),
    R(sigma_m, 0.0, 1e-4, 1, 0),
    R(sigma_runin_m, 0.0, 1e-4, 1, 0),
    R(yield_pa, 1e6, 1e10, 0, 0),
    R(hardness_pa, 1e6, 1e11, 0, 0),
    /* [chamber.N] */
    C(volume_m3, 0.0, 1.0, 1, 0),
    C(temperature_k, 200.0, 3000.0, 0, 0),
};
#define N_KEYS (sizeof g_keys / sizeof g_keys[0])

typedef struct {
    const char *name;
    rs_config_t *cfg;
    rs_err_t *err;
    int seen_g[N_KEYS]; /* line where the key was set, 0 if not */
    int seen_r[RS_MAX_RINGS][N_KEYS];
    int seen_c[RS_MAX_CHAMBERS][N_KEYS];
    const char *sec_name[16]; /* global sections seen and their header lines */
    int sec_line[16];
    int n_sec;
    int ring_line[RS_MAX_RINGS];    /* header line of [ring.N], 0 if absent */
    int chamber_line[RS_MAX_CHAMBERS];
    int last_line;
} ctx_t;

static rs_status_t fail(rs_err_t *err, rs_status_t st, const char *fmt, ...)
{
    va_list ap;
    if (err != NULL) {
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
    }
    return st;
}

static scope_t scope_of(const char *sec)
{
    if (strcmp(sec, "ring") == 0) {
        return S_RING;
    }
    if (strcmp(sec, "chamber") == 0) {
        return S_CHAMBER;
    }
    return S_GLOBAL;
}

static void range_text(const key_t_ *k, char *buf, size_t n)
{
    if (k->kind == K_ENUM) {
        size_t used = 0;
        int i;
        buf[0] = '\0';
        for (i = 0; k->names[i] != NULL; ++i) {
            int w = snprintf(buf + used, n - used, "%s'%s'", i ? " or " : "one of ", k->names[i]);
            if (w < 0 || (size_t)w >= n - used) {
                break;
            }
            used += (size_t)w;
        }
        return;
    }
    if (k->kind == K_STR) {
        snprintf(buf, n, "a file path shorter than %d characters or 'none'", RS_PATH_LEN);
        return;
    }
    snprintf(buf, n, "%s in %c%.6g, %.6g%c", k->kind == K_INT ? "an integer" : "a number",
             k->lo_open ? '(' : '[', k->lo, k->hi, k->hi_open ? ')' : ']');
}

/* Set one value; sec_name is the full section name for messages. */
static rs_status_t set_value(ctx_t *c, int line, const char *sec_name, const key_t_ *k,
                             void *base, const char *val)
{
    char rng[160];
    range_text(k, rng, sizeof rng);
    if (k->kind == K_ENUM) {
        int i;
        for (i = 0; k->names[i] != NULL; ++i) {
            if (strcmp(val, k->names[i]) == 0) {
                *(int *)(void *)((char *)base + k->off) = i;
                return RS_OK;
            }
        }
        return fail(c->err, RS_E_VALUE, "%s:%d: [%s] key '%s': expected %s, got '%s'", c->name,
                    line, sec_name, k->key, rng, val);
    }
    if (k->kind == K_STR) {
        char *dst = (char *)base + k->off;
        if (val[0] == '\0' || strlen(val) >= RS_PATH_LEN) {
            return fail(c->err, RS_E_VALUE, "%s:%d: [%s] key '%s': expected %s, got '%.80s'",
                        c->name, line, sec_name, k->key, rng, val);
        }
        if (strcmp(val, "none") == 0) {
            dst[0] = '\0';
        } else {
            memcpy(dst, val, strlen(val) + 1);
        }
        return RS_OK;
    }
    {
        char *end = NULL;
        double v;
        errno = 0;
        v = strtod(val, &end);
        if (val[0] == '\0' || end == val || *end != '\0' || errno == ERANGE || !isfinite(v)) {
            return fail(c->err, RS_E_VALUE, "%s:%d: [%s] key '%s': expected %s, got '%s'",
                        c->name, line, sec_name, k->key, rng, val);
        }
        if ((k->kind == K_INT && v != floor(v)) || (k->lo_open ? !(v > k->lo) : !(v >= k->lo)) ||
            (k->hi_open ? !(v < k->hi) : !(v <= k->hi))) {
            return fail(c->err, RS_E_VALUE, "%s:%d: [%s] key '%s': expected %s, got '%s'",
                        c->name, line, sec_name, k->key, rng, val);
        }
        if (k->kind == K_INT) {
            *(int *)(void *)((char *)base + k->off) = (int)v;
        } else {
            *(double *)(void *)((char *)base + k->off) = v;
        }
    }
    return RS_OK;
}

/* Line where global key `key` was set. */
static int key_line(const ctx_t *c, const char *key)
{
    size_t i;
    for (i = 0; i < N_KEYS; ++i) {
        if (scope_of(g_keys[i].section) == S_GLOBAL && strcmp(g_keys[i].key, key) == 0) {
            return c->seen_g[i];
        }
    }
    return 0;
}

/* Line where ring key `key` of ring r was set. */
static int ring_key_line(const ctx_t *c, int r, const char *key)
{
    size_t i;
    for (i = 0; i < N_KEYS; ++i) {
        if (strcmp(g_keys[i].section, "ring") == 0 && strcmp(g_keys[i].key, key) == 0) {
            return c->seen_r[r][i];
        }
    }
    return 0;
}

/* [limits]: accepted contains validated contains the rated point ([engine] speed_rpm, [combustion] p_peak_pa) */
static rs_status_t check_limits(ctx_t *c)
{
    const rs_config_t *g = c->cfg;
    if (!(g->lim_accept_rpm_min < g->lim_accept_rpm_max)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [limits] key 'accept_rpm_max': expected > accept_rpm_min = %.6g, got %.6g", c->name,
                    key_line(c, "accept_rpm_max"), g->lim_accept_rpm_min, g->lim_accept_rpm_max);
    }
    if (!(g->lim_valid_rpm_min < g->lim_valid_rpm_max)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [limits] key 'valid_rpm_max': expected > valid_rpm_min = %.6g, got %.6g", c->name,
                    key_line(c, "valid_rpm_max"), g->lim_valid_rpm_min, g->lim_valid_rpm_max);
    }
    if (!(g->lim_valid_rpm_min >= g->lim_accept_rpm_min)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [limits] key 'valid_rpm_min': expected >= accept_rpm_min = %.6g (the accepted range "
                    "contains the validated one), got %.6g",
                    c->name, key_line(c, "valid_rpm_min"), g->lim_accept_rpm_min, g->lim_valid_rpm_min);
    }
    if (!(g->lim_valid_rpm_max <= g->lim_accept_rpm_max)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [limits] key 'valid_rpm_max': expected <= accept_rpm_max = %.6g (the accepted range "
                    "contains the validated one), got %.6g",
                    c->name, key_line(c, "valid_rpm_max"), g->lim_accept_rpm_max, g->lim_valid_rpm_max);
    }
    if (!(g->lim_valid_p_max_pa <= g->lim_accept_p_max_pa)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [limits] key 'valid_p_max_pa': expected <= accept_p_max_pa = %.6g (the accepted range "
                    "contains the validated one), got %.6g",
                    c->name, key_line(c, "valid_p_max_pa"), g->lim_accept_p_max_pa, g->lim_valid_p_max_pa);
    }
    if (!(g->speed_rpm >= g->lim_valid_rpm_min && g->speed_rpm <= g->lim_valid_rpm_max)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [limits] key 'valid_rpm_min': expected the validated speeds to contain [engine] "
                    "speed_rpm = %.6g (the rated point), got %.6g .. %.6g",
                    c->name, key_line(c, "valid_rpm_min"), g->speed_rpm, g->lim_valid_rpm_min, g->lim_valid_rpm_max);
    }
    if (!(g->p_peak_pa <= g->lim_valid_p_max_pa)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [limits] key 'valid_p_max_pa': expected >= [combustion] p_peak_pa = %.6g (the rated "
                    "point), got %.6g",
                    c->name, key_line(c, "valid_p_max_pa"), g->p_peak_pa, g->lim_valid_p_max_pa);
    }
    return RS_OK;
}

/* Cross-field invariants after all keys are present. */
static rs_status_t check_invariants(ctx_t *c)
{
    const rs_config_t *g = c->cfg;
    int i;
    if (!(g->rod_m > 0.5 * g->stroke_m)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [engine] key 'rod_m': expected > stroke_m/2 = %.6g, got %.6g", c->name,
                    key_line(c, "rod_m"), 0.5 * g->stroke_m, g->rod_m);
    }
    if (!(g->liner_length_m > g->stroke_m)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [liner] key 'length_m': expected > stroke_m = %.6g, got %.6g", c->name,
                    key_line(c, "length_m"), g->stroke_m, g->liner_length_m);
    }
    if (!(g->lh_jacket_bottom_m <= g->liner_length_m)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [liner_heat] key 'jacket_bottom_m': expected <= [liner] length_m = %.6g, got %.6g",
                    c->name, key_line(c, "jacket_bottom_m"), g->liner_length_m, g->lh_jacket_bottom_m);
    }
    if (!(g->lh_wall_thickness_m < 0.5 * g->bore_m)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [liner_heat] key 'wall_thickness_m': expected < bore_m/2 = %.6g, got %.6g", c->name,
                    key_line(c, "wall_thickness_m"), 0.5 * g->bore_m, g->lh_wall_thickness_m);
    }
    if (!(g->lh_t_ambient_k <= g->lh_t_coolant_rated_k) || !(g->lh_t_ambient_k <= g->lh_t_oil_rated_k)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [liner_heat] key 't_ambient_k': expected <= t_coolant_rated_k and t_oil_rated_k "
                    "(%.6g, %.6g), got %.6g",
                    c->name, key_line(c, "t_ambient_k"), g->lh_t_coolant_rated_k, g->lh_t_oil_rated_k,
                    g->lh_t_ambient_k);
    }
    if (!(g->evo_deg > g->soc_deg) || !(g->soc_deg > g->ivc_deg)) {
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [combustion] key 'soc_deg': expected ivc_deg < soc_deg < evo_deg, "
                    "got %.6g, %.6g, %.6g",
                    c->name, key_line(c, "soc_deg"), g->ivc_deg, g->soc_deg, g->evo_deg);
    }
    if (!(g->soc_deg + g->burn_duration_deg <= g->evo_deg)) { /* the closed cycle releases the heat */
        return fail(c->err, RS_E_VALUE,
                    "%s:%d: [combustion] key 'burn_duration_deg': expected soc_deg + burn_duration_deg <= "
                    "evo_deg (the burn ends before the exhaust valve opens), got %.6g (soc_deg %.6g, evo_deg %.6g)",
                    c->name, key_line(c, "burn_duration_deg"), g->burn_duration_deg, g->soc_deg, g->evo_deg);
    }
    {
        const rs_status_t st = check_limits(c);
        if (st != RS_OK) {
            return st;
        }
    }
    for (i = 0; i < g->rings; ++i) {
        const rs_ring_t *r = &g->ring[i];
        if (g->asperity_model != RS_ASP_GT) {
            double hard, nu;
            rs_config_softer(g, i, &hard, &nu);
            if (rw_ep_check_f64(g->asperity_model == RS_ASP_KE ? RW_EP_KE : RW_EP_ZMC, g->eta_beta_sigma,
                                g->sigma_over_beta, rw_e_star_pa_f64(r->e_pa, r->nu, g->liner_e_pa, g->liner_nu),
                                hard, nu) != RW_OK) {
                return fail(c->err, RS_E_VALUE,
                            "%s:%d: [contact] key 'asperity_model': the elastic-plastic model refuses ring %d's "
                            "parameters (docs/CONTACT.md)",
                            c->name, key_line(c, "asperity_model"), i + 1);
            }
        }
        /* the groove gas acts on the ring's inner face, which is no taller than the ring and lies
         * inside the bore (docs/GAS.md, "Gas load behind the ring") */
        if (r->back_height_m > r->axial_height_m) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'back_height_m': expected at most axial_height_m %.6g (the gas "
                        "acts on the ring's inner face), got %.6g",
                        c->name, ring_key_line(c, i, "back_height_m"), i + 1, r->axial_height_m, r->back_height_m);
        }
        if (r->back_diameter_m > g->bore_m) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'back_diameter_m': expected at most bore_m %.6g, got %.6g",
                        c->name, ring_key_line(c, i, "back_diameter_m"), i + 1, g->bore_m, r->back_diameter_m);
        }
        if (r->face == RS_FACE_FLAT && r->crown_height_m != 0.0) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'crown_height_m': expected 0 for face = flat, got %.6g",
                        c->name, ring_key_line(c, i, "crown_height_m"), i + 1, r->crown_height_m);
        }
        if ((r->face == RS_FACE_MEASURED) != (r->profile_file[0] != '\0')) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'profile_file': expected %s for face = %s",
                        c->name, ring_key_line(c, i, "profile_file"), i + 1,
                        r->face == RS_FACE_MEASURED ? "a file" : "'none'",
                        r->face == RS_FACE_MEASURED ? "measured" : (r->face == RS_FACE_BARREL ? "barrel" : "flat"));
        }
        if (r->face == RS_FACE_MEASURED &&
            (r->crown_height_m != 0.0 || r->crown_offset_m != 0.0 || r->edge_drop_m != 0.0)) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'face': expected crown_height_m, crown_offset_m and "
                        "edge_drop_m = 0 for face = measured (the file gives the whole profile)",
                        c->name, ring_key_line(c, i, "face"), i + 1);
        }
        if (r->face == RS_FACE_FLAT && r->crown_offset_m != 0.0) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'crown_offset_m': expected 0 for face = flat, got %.6g",
                        c->name, ring_key_line(c, i, "crown_offset_m"), i + 1, r->crown_offset_m);
        }
        if (!(fabs(r->crown_offset_m) <= 0.5 * r->axial_height_m)) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'crown_offset_m': expected |offset| <= axial_height_m/2 "
                        "= %.6g, got %.6g",
                        c->name, ring_key_line(c, i, "crown_offset_m"), i + 1,
                        0.5 * r->axial_height_m, r->crown_offset_m);
        }
        if ((r->edge_drop_m > 0.0) != (r->edge_length_m > 0.0)) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'edge_length_m': expected > 0 exactly when edge_drop_m "
                        "> 0 (edge_drop_m = %.6g), got %.6g",
                        c->name, ring_key_line(c, i, "edge_length_m"), i + 1, r->edge_drop_m,
                        r->edge_length_m);
        }
        if (!(2.0 * r->edge_length_m <= r->axial_height_m)) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'edge_length_m': expected <= axial_height_m/2 = %.6g "
                        "(two edges), got %.6g",
                        c->name, ring_key_line(c, i, "edge_length_m"), i + 1,
                        0.5 * r->axial_height_m, r->edge_length_m);
        }
        if (!(r->gap_width_m < RS_PI * g->bore_m)) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'gap_width_m': expected < pi bore_m = %.6g, got %.6g",
                        c->name, ring_key_line(c, i, "gap_width_m"), i + 1,
                        RS_PI * g->bore_m, r->gap_width_m);
        }
        if ((r->tip_lift_m != 0.0 && !(r->tip_length_m > 0.0)) ||
            !(r->tip_length_m <= 0.5 * (RS_PI * g->bore_m - r->gap_width_m))) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'tip_length_m': expected in %s0, (pi bore_m - "
                        "gap_width_m)/2 = %.6g], got %.6g",
                        c->name, ring_key_line(c, i, "tip_length_m"), i + 1,
                        r->tip_lift_m != 0.0 ? "(" : "[",
                        0.5 * (RS_PI * g->bore_m - r->gap_width_m), r->tip_length_m);
        }
        if (i > 0 && !(r->position_m >= g->ring[i - 1].position_m + g->ring[i - 1].axial_height_m)) {
            return fail(c->err, RS_E_VALUE,
                        "%s:%d: [ring.%d] key 'position_m': expected >= ring.%d position_m + "
                        "axial_height_m = %.6g, got %.6g",
                        c->name, ring_key_line(c, i, "position_m"), i + 1, i,
                        g->ring[i - 1].position_m + g->ring[i - 1].axial_height_m, r->position_m);
        }
    }
    return RS_OK;
}

/* one key's value as text (rs_config_id) */
static void id_value(const key_t_ *k, const void *base, char *buf, size_t n)
{
    const char *p = (const char *)base + k->off;
    switch (k->kind) {
    case K_NUM:
        (void)snprintf(buf, n, "%.17g", *(const double *)(const void *)p);
        break;
    case K_STR:
        (void)snprintf(buf, n, "%s", p);
        break;
    default:
        (void)snprintf(buf, n, "%d", *(const int *)(const void *)p);
        break;
    }
}

uint32_t rs_config_id(const rs_config_t *cfg)
{
    uint32_t reg = 0xFFFFFFFFu;
    size_t i;
    char line[RS_PATH_LEN + 96];
    char val[RS_PATH_LEN + 8];
    for (i = 0; i < N_KEYS; ++i) {
        const key_t_ *k = &g_keys[i];
        int n, j, len;
        if (strcmp(k->section, "solver") == 0) {
            continue;
        }
        n = strcmp(k->section, "ring") == 0 ? cfg->rings : (strcmp(k->section, "chamber") == 0 ? cfg->rings - 1 : 1);
        for (j = 0; j < n; ++j) {
            const void *base = strcmp(k->section, "ring") == 0      ? (const void *)&cfg->ring[j]
                               : strcmp(k->section, "chamber") == 0 ? (const void *)&cfg->chamber[j]
                                                                : (const void *)cfg;
            id_value(k, base, val, sizeof val);
            len = strcmp(k->section, "ring") == 0 || strcmp(k->section, "chamber") == 0
                      ? snprintf(line, sizeof line, "%s.%d.%s=%s\n", k->section, j + 1, k->key, val)
                      : snprintf(line, sizeof line, "%s.%s=%s\n", k->section, k->key, val);
            if (len > 0) {
                reg = rw_crc32_update(reg, (const uint8_t *)line, (uint32_t)strlen(line));
            }
        }
    }
    return reg ^ 0xFFFFFFFFu;
}

rs_status_t rs_config_parse(const char *name, const char *text, rs_config_t *cfg, rs_err_t *err)
{
    ctx_t *c;
    char line[1024];
    const char *p = text;
    int ln = 0;
    char sec[64] = "";
    scope_t scope = S_GLOBAL;
    int idx = -1;
    int have_sec = 0;
    rs_status_t st = RS_OK;
    size_t i;
    int r;
    if (name == NULL || text == NULL || cfg == NULL || err == NULL) {
        return RS_E_ARG;
    }
    err->msg[0] = '\0';
    c = (ctx_t *)calloc(1, sizeof *c);
    if (c == NULL) {
        return fail(err, RS_E_MEM, "%s: out of memory", name);
    }
    memset(cfg, 0, sizeof *cfg);
    c->name = name;
    c->cfg = cfg;
    c->err = err;
    while (*p != '\0' && st == RS_OK) {
        const char *nl = strchr(p, '\n');
        size_t len = nl != NULL ? (size_t)(nl - p) : strlen(p);
        char *s;
        char *hash;
        ++ln;
        if (len >= sizeof line) {
            st = fail(err, RS_E_SYNTAX, "%s:%d: line longer than %d characters", name, ln,
                      (int)sizeof line - 1);
            break;
        }
        memcpy(line, p, len);
        line[len] = '\0';
        p = nl != NULL ? nl + 1 : p + len;
        s = rs_trim(line);
        if (*s == '\0' || *s == '#' || *s == ';') {
            continue;
        }
        if (*s == '[') {
            char *e = strchr(s, ']');
            char *dot;
            const char *rest = e != NULL ? rs_trim(e + 1) : NULL;
            if (e == NULL || (*rest != '\0' && *rest != '#' && *rest != ';') || e == s + 1 ||
                (size_t)(e - s) >= sizeof sec) {
                st = fail(err, RS_E_SYNTAX, "%s:%d: expected a section header '[name]', got '%s'",
                          name, ln, s);
                break;
            }
            *e = '\0';
            snprintf(sec, sizeof sec, "%s", s + 1);
            dot = strchr(sec, '.');
            idx = -1;
            if (dot != NULL) {
                char *end = NULL;
                long n;
                *dot = '\0';
                n = strtol(dot + 1, &end, 10);
                scope = scope_of(sec);
                if (scope == S_GLOBAL || end == dot + 1 || *end != '\0' || n < 1 ||
                    n > (scope == S_RING ? RS_MAX_RINGS : RS_MAX_CHAMBERS)) {
                    *dot = '.';
                    st = fail(err, RS_E_KEY,
                              "%s:%d: unknown section '[%s]' (expected [ring.1]..[ring.%d] or "
                              "[chamber.1]..[chamber.%d])",
                              name, ln, sec, RS_MAX_RINGS, RS_MAX_CHAMBERS);
                    break;
                }
                idx = (int)n - 1;
                {
                    int *hl = scope == S_RING ? &c->ring_line[idx] : &c->chamber_line[idx];
                    if (*hl != 0) {
                        st = fail(err, RS_E_KEY, "%s:%d: section '[%s.%ld]' repeated (first at line %d)",
                                  name, ln, sec, n, *hl);
                        break;
                    }
                    *hl = ln;
                }
            } else {
                int known = 0;
                scope = S_GLOBAL;
                if (scope_of(sec) != S_GLOBAL) {
                    st = fail(err, RS_E_KEY, "%s:%d: section '[%s]' needs an index, e.g. [%s.1]",
                              name, ln, sec, sec);
                    break;
                }
                for (i = 0; i < N_KEYS; ++i) {
                    if (strcmp(g_keys[i].section, sec) == 0) {
                        known = 1;
                    }
                }
                if (!known) {
                    st = fail(err, RS_E_KEY,
                              "%s:%d: unknown section '[%s]' (expected engine, combustion, oil, "
                              "liner, liner_heat, contact, ring.N, chamber.N, gas, wear, solver, limits)",
                              name, ln, sec);
                    break;
                }
                for (i = 0; i < (size_t)c->n_sec; ++i) {
                    if (strcmp(c->sec_name[i], sec) == 0) {
                        break;
                    }
                }
                if (i < (size_t)c->n_sec) {
                    st = fail(err, RS_E_KEY, "%s:%d: section '[%s]' repeated (first at line %d)",
                              name, ln, sec, c->sec_line[i]);
                    break;
                }
                if (c->n_sec < 16) {
                    for (i = 0; i < N_KEYS; ++i) {
                        if (strcmp(g_keys[i].section, sec) == 0) {
                            c->sec_name[c->n_sec] = g_keys[i].section; /* static storage */
                            break;
                        }
                    }
                    c->sec_line[c->n_sec++] = ln;
                }
            }
            have_sec = 1;
            continue;
        }
        /* key = value */
        {
            char *eq = strchr(s, '=');
            char *key;
            char *val;
            char full[80];
            const key_t_ *k = NULL;
            void *base;
            int *seen;
            if (eq == NULL) {
                st = fail(err, RS_E_SYNTAX, "%s:%d: expected 'key = value', got '%s'", name, ln, s);
                break;
            }
            *eq = '\0';
            key = rs_trim(s);
            val = eq + 1;
            hash = val;
            /* inline comment: '#' or ';' preceded by whitespace */
            while ((hash = strpbrk(hash, "#;")) != NULL) {
                if (hash > val && (hash[-1] == ' ' || hash[-1] == '\t')) {
                    *hash = '\0';
                    break;
                }
                ++hash;
            }
            val = rs_trim(val);
            if (idx >= 0) {
                snprintf(full, sizeof full, "%s.%d", sec, idx + 1);
            } else {
                snprintf(full, sizeof full, "%s", sec);
            }
            if (!have_sec) {
                st = fail(err, RS_E_SYNTAX, "%s:%d: key '%s' before any [section]", name, ln, key);
                break;
            }
            for (i = 0; i < N_KEYS; ++i) {
                if (strcmp(g_keys[i].section, sec) == 0 && strcmp(g_keys[i].key, key) == 0) {
                    k = &g_keys[i];
                    break;
                }
            }
            if (k == NULL) {
                st = fail(err, RS_E_KEY, "%s:%d: [%s] key '%s': unknown key", name, ln, full, key);
                break;
            }
            if (scope == S_RING) {
                base = &cfg->ring[idx];
                seen = &c->seen_r[idx][i];
            } else if (scope == S_CHAMBER) {
                base = &cfg->chamber[idx];
                seen = &c->seen_c[idx][i];
            } else {
                base = cfg;
                seen = &c->seen_g[i];
            }
            if (*seen) {
                st = fail(err, RS_E_KEY, "%s:%d: [%s] key '%s': given twice", name, ln, full, key);
                break;
            }
            *seen = ln;
            st = set_value(c, ln, full, k, base, val);
        }
    }
    c->last_line = ln;
    /* missing keys and section counts */
    for (i = 0; st == RS_OK && i < N_KEYS; ++i) {
        if (scope_of(g_keys[i].section) == S_GLOBAL && !c->seen_g[i]) {
            char rng[160];
            range_text(&g_keys[i], rng, sizeof rng);
            int at = ln;
            int j;
            for (j = 0; j < c->n_sec; ++j) {
                if (strcmp(c->sec_name[j], g_keys[i].section) == 0) {
                    at = c->sec_line[j];
                }
            }
            st = fail(err, RS_E_KEY, "%s:%d: [%s] key '%s': missing (expected %s)", name, at,
                      g_keys[i].section, g_keys[i].key, rng);
        }
    }
    for (r = 0; st == RS_OK && r < RS_MAX_RINGS; ++r) {
        if (r >= cfg->rings) {
            if (c->ring_line[r] != 0) {
                st = fail(err, RS_E_KEY, "%s:%d: section '[ring.%d]': [engine] rings = %d", name,
                          c->ring_line[r], r + 1, cfg->rings);
            }
            continue;
        }
        for (i = 0; st == RS_OK && i < N_KEYS; ++i) {
            if (strcmp(g_keys[i].section, "ring") == 0 && !c->seen_r[r][i]) {
                char rng[160];
                range_text(&g_keys[i], rng, sizeof rng);
                st = fail(err, RS_E_KEY, "%s:%d: [ring.%d] key '%s': missing (expected %s)", name,
                          c->ring_line[r] != 0 ? c->ring_line[r] : ln, r + 1, g_keys[i].key, rng);
            }
        }
    }
    for (r = 0; st == RS_OK && r < RS_MAX_CHAMBERS; ++r) {
        if (r >= cfg->rings - 1) {
            if (c->chamber_line[r] != 0) {
                st = fail(err, RS_E_KEY,
                          "%s:%d: section '[chamber.%d]': [engine] rings = %d gives %d chambers",
                          name, c->chamber_line[r], r + 1, cfg->rings, cfg->rings - 1);
            }
            continue;
        }
        for (i = 0; st == RS_OK && i < N_KEYS; ++i) {
            if (strcmp(g_keys[i].section, "chamber") == 0 && !c->seen_c[r][i]) {
                char rng[160];
                range_text(&g_keys[i], rng, sizeof rng);
                st = fail(err, RS_E_KEY, "%s:%d: [chamber.%d] key '%s': missing (expected %s)",
                          name, c->chamber_line[r] != 0 ? c->chamber_line[r] : ln, r + 1,
                          g_keys[i].key, rng);
            }
        }
    }
    if (st == RS_OK) {
        st = check_invariants(c);
    }
    free(c);
    return st;
}

rs_status_t rs_config_load(const char *path, rs_config_t *cfg, rs_err_t *err)
{
    char *buf = NULL;
    rs_status_t st;
    if (path == NULL || cfg == NULL || err == NULL) {
        return RS_E_ARG;
    }
    st = rs_read_text(path, (size_t)4 * 1024 * 1024, &buf, err);
    if (st != RS_OK) {
        return st;
    }
    st = rs_config_parse(path, buf, cfg, err);
    free(buf);
    if (st == RS_OK) {
        /* relative profile paths: from the engine file's directory */
        const char *slash = strrchr(path, '/');
        const size_t dl = slash != NULL ? (size_t)(slash - path) + 1 : 0;
        int r;
        for (r = 0; r < cfg->rings && dl > 0; ++r) {
            char *f = cfg->ring[r].profile_file;
            const size_t fl = strlen(f);
            if (fl == 0 || f[0] == '/') {
                continue;
            }
            if (dl + fl >= RS_PATH_LEN) {
                return fail(err, RS_E_VALUE,
                            "%s: [ring.%d] key 'profile_file': '%.*s%s' longer than %d characters",
                            path, r + 1, (int)dl, path, f, RS_PATH_LEN - 1);
            }
            memmove(f + dl, f, fl + 1);
            memcpy(f, path, dl);
        }
    }
    return st;
}

void rs_config_softer(const rs_config_t *cfg, int ring, double *hardness_pa, double *nu)
{
    const rs_ring_t *rc = &cfg->ring[ring];
    const int ring_softer = rc->hardness_pa < cfg->liner_hardness_pa;
    *hardness_pa = ring_softer ? rc->hardness_pa : cfg->liner_hardness_pa;
    *nu = ring_softer ? rc->nu : cfg->liner_nu;
}

void rs_config_oil(const rs_config_t *cfg, rw_roelands_f64_t *roelands, rw_dh_f64_t *dh)
{
    roelands->mu0_pas = cfg->oil_mu0_pas;
    roelands->t0_k = cfg->oil_t0_k;
    roelands->mu_r_pas = cfg->oil_mu_r_pas;
    roelands->p_r_pa = cfg->oil_p_r_pa;
    roelands->t_r_k = cfg->oil_t_r_k;
    roelands->z = cfg->oil_z;
    roelands->s0 = cfg->oil_s0;
    dh->rho0_kgpm3 = cfg->oil_rho0_kgpm3;
    dh->t0_k = cfg->oil_t0_k;
    dh->c_a_ppa = cfg->oil_c_a_ppa;
    dh->c_b_ppa = cfg->oil_c_b_ppa;
    dh->d_t_pk = cfg->oil_d_t_pk;
}

double rs_config_liner_t_k(const rs_config_t *cfg, double x_m)
{
    double f = x_m / cfg->liner_length_m;
    if (f < 0.0) {
        f = 0.0;
    }
    if (f > 1.0) {
        f = 1.0;
    }
    return cfg->liner_t_top_k + f * (cfg->liner_t_bottom_k - cfg->liner_t_top_k);
}
