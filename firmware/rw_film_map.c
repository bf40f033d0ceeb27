/* Film maps of the estimator.  See rw_film_map.h and firmware/rw_cal.h. */
#include "rw_film_map.h"

#include "rw_math.h"

#define FM_HALF ((float)(RW_FM_NS - 1u) * 0.5f)

/* Linear interpolation on the triangle of cell (ix, iy) that contains (s, t),
 * the cell split along the fold line of its quadrant of the octahedral
 * square (x + y = +-1 in quadrants 1 and 3, x - y = +-1 in 2 and 4), so the
 * kinks of the map along the equator lie on triangle edges. */
static float fm_tri(const int16_t (*g)[RW_FM_NS], unsigned ix, unsigned iy, float s, float t, int anti)
{
    const float f00 = (float)g[iy][ix], f10 = (float)g[iy][ix + 1u];
    const float f01 = (float)g[iy + 1u][ix], f11 = (float)g[iy + 1u][ix + 1u];
    if (anti) {
        if (s + t <= 1.0f) {
            return f00 + s * (f10 - f00) + t * (f01 - f00);
        }
        return f11 + (1.0f - s) * (f01 - f11) + (1.0f - t) * (f10 - f11);
    }
    if (s >= t) {
        return f00 + s * (f10 - f00) + t * (f11 - f10);
    }
    return f00 + t * (f01 - f00) + s * (f11 - f01);
}

/* the same on an int8 correction map */
static float fm_tri8(const int8_t (*g)[RW_FM_NS], unsigned ix, unsigned iy, float s, float t, int anti)
{
    const float f00 = (float)g[iy][ix], f10 = (float)g[iy][ix + 1u];
    const float f01 = (float)g[iy + 1u][ix], f11 = (float)g[iy + 1u][ix + 1u];
    if (anti) {
        if (s + t <= 1.0f) {
            return f00 + s * (f10 - f00) + t * (f01 - f00);
        }
        return f11 + (1.0f - s) * (f01 - f11) + (1.0f - t) * (f10 - f11);
    }
    if (s >= t) {
        return f00 + s * (f10 - f00) + t * (f11 - f10);
    }
    return f00 + t * (f01 - f00) + s * (f11 - f01);
}

/* deformation correction map value at film interval iq, weight wq (rw_cal.h): n slices from film
 * node q0, the first slice's value below, tapered to zero over the interval above the last */
static float fm_defl(const int8_t (*m)[RW_FM_NS][RW_FM_NS], const float *scale, unsigned q0, unsigned n, unsigned iq,
                     float wq, unsigned ix, unsigned iy, float s, float u, int anti)
{
    float g0, g1;
    if (iq < q0) {
        return fm_tri8(m[0], ix, iy, s, u, anti) * scale[0];
    }
    if (iq >= q0 + n) {
        return 0.0f;
    }
    g0 = fm_tri8(m[iq - q0], ix, iy, s, u, anti) * scale[iq - q0];
    g1 = (iq + 1u < q0 + n) ? fm_tri8(m[iq + 1u - q0], ix, iy, s, u, anti) * scale[iq + 1u - q0] : 0.0f;
    return g0 + wq * (g1 - g0);
}

/* geometric interpolation k[i] (k[i+1]/k[i])^w between q nodes, the power
 * e^(w d), d = l[i+1] - l[i] (l = ln k), by its Taylor polynomial of degree
 * 5 (|w d| <= ~1 between nodes: relative error < 2e-4); no exp call */
static float fm_geo(const float *k, const float *l, unsigned i, float w)
{
    /* the axis weights change by up to e^2 between film nodes near the flow-factor clamp:
     * degree 6 (relative error < 3e-3 at |z| = 2, < 2e-5 at 1) */
    const float z = w * (l[i + 1u] - l[i]);
    return k[i] * (1.0f + z * (1.0f + z * (0.5f + z * (1.0f / 6.0f + z * (1.0f / 24.0f + z * (1.0f / 120.0f + z * (1.0f / 720.0f)))))));
}

/* e^z for |z| <~ 0.7 by its Taylor polynomial of degree 4 (relative error < 1.5e-3 at |z| = 0.7,
 * < 3e-4 at 0.5): the geometric interpolation between neighbouring table nodes, whose log
 * ratios stay below these */
static float fm_expm(float z)
{
    return 1.0f + z * (1.0f + z * (0.5f + z * (1.0f / 6.0f + z * (1.0f / 24.0f))));
}

/* ln t for a positive normal float: exponent from the bits, ln of the mantissa
 * m in [1, 2) by the atanh series in z = (m - 1)/(m + 1) <= 1/3 to z^9 (abs.
 * error < 2e-6, far below what the table axis needs) */
static float fm_ln(float t)
{
    rw_bits32_t b;
    float m, z, z2;
    int e;
    b.f = t;
    e = (int)((b.u >> 23) & 0xFFu) - 127;
    b.u = (b.u & 0x007FFFFFu) | 0x3F800000u;
    m = b.f;
    z = (m - 1.0f) / (m + 1.0f);
    z2 = z * z;
    return (float)e * 0.693147181f + 2.0f * z * (1.0f + z2 * (1.0f / 3.0f + z2 * (0.2f + z2 * (1.0f / 7.0f + z2 * (1.0f / 9.0f)))));
}

static unsigned fm_cell(float x, float *frac)
{
    float gx = (x + 1.0f) * FM_HALF;
    unsigned i;
    if (gx < 0.0f) {
        gx = 0.0f;
    }
    if (gx > (float)(RW_FM_NS - 1u)) {
        gx = (float)(RW_FM_NS - 1u);
    }
    i = (unsigned)gx;
    if (i > RW_FM_NS - 2u) {
        i = RW_FM_NS - 2u;
    }
    *frac = gx - (float)i;
    return i;
}

unsigned rw_fm_film(const rw_cal_ring_t *r, float h0_m, float mu_u, float mu_sq, float dp_pa, int want_fric,
                    rw_fm_out_t *out)
{
    const float t_lo = r->t_lo, t_hi = r->t_hi;
    unsigned flags = 0u, iq, ix, iy;
    float t = h0_m / r->sigma_m + RW_FM_H_SHIFT;
    float hs, pu, ps, pg, r1, a, b, x, y, s, u, gq, wq, g0, g1;
    int anti;
    if (!(t >= t_lo)) {
        t = t_lo;
        flags |= RW_FM_CLAMP_LO;
    }
    if (t > t_hi) {
        t = t_hi;
        flags |= RW_FM_CLAMP_HI;
    }
    hs = r->sigma_m * t;
    gq = (fm_ln(t) - r->q0) / r->dq;
    if (gq < 0.0f) {
        gq = 0.0f;
    }
    iq = (unsigned)gq;
    if (iq > RW_FM_NQ - 2u) {
        iq = RW_FM_NQ - 2u;
    }
    wq = gq - (float)iq;
    if (wq > 1.0f) {
        wq = 1.0f;
    }
    /* weighted forcing (rw_cal.h) */
    pu = 6.0f * mu_u * r->width_m / (hs * hs) * fm_geo(r->k_u, r->lk_u, iq, wq);
    ps = 12.0f * mu_sq * r->width_m * r->width_m / (hs * hs * hs) * fm_geo(r->k_s, r->lk_s, iq, wq);
    pg = dp_pa * fm_geo(r->k_g, r->lk_g, iq, wq);
    r1 = rw_fabs_f32(pu) + rw_fabs_f32(ps) + rw_fabs_f32(pg);
    out->load_n = 0.0f;
    out->fric_n = 0.0f;
    out->dwasp_n = 0.0f;
    if (!(r1 > 0.0f)) {
        return flags;
    }
    a = pu / r1;
    b = ps / r1;
    if (pg >= 0.0f) {
        x = a;
        y = b;
    } else {
        x = (1.0f - rw_fabs_f32(b)) * (a >= 0.0f ? 1.0f : -1.0f);
        y = (1.0f - rw_fabs_f32(a)) * (b >= 0.0f ? 1.0f : -1.0f);
    }
    ix = fm_cell(x, &s);
    iy = fm_cell(y, &u);
    /* quadrant of the cell: same signs -> anti-diagonal fold */
    anti = ((float)ix + 0.5f < FM_HALF) == ((float)iy + 0.5f < FM_HALF);
    g0 = fm_tri(r->load[iq], ix, iy, s, u, anti) * r->load_scale[iq];
    g1 = fm_tri(r->load[iq + 1u], ix, iy, s, u, anti) * r->load_scale[iq + 1u];
    out->load_n = r1 * r->width_m * r->circ_m * (g0 + wq * (g1 - g0));
    {
        /* face deformation, first order in the compliance (rw_cal.h): dF = R1^2 B L G_dload,
         * dW_A = R1 B L G_dwasp; the load correction bounded by half the rigid load (safeguard
         * of the linearisation, outside what the cycle visits) */
        const float bl = r->width_m * r->circ_m;
        float dl = r1 * r1 * bl * fm_defl(r->dload, r->dload_scale, RW_FM_DQ0, RW_FM_NQD, iq, wq, ix, iy, s, u, anti);
        const float lim = 0.5f * rw_fabs_f32(out->load_n);
        if (dl > lim) {
            dl = lim;
        }
        if (dl < -lim) {
            dl = -lim;
        }
        out->load_n += dl;
        out->dwasp_n = r1 * bl * fm_defl(r->dwasp, r->dwasp_scale, RW_FM_WQ0, RW_FM_NQW, iq, wq, ix, iy, s, u, anti);
    }
    if (want_fric) {
        g0 = fm_tri(r->fric[iq], ix, iy, s, u, anti) * r->fric_scale[iq];
        g1 = fm_tri(r->fric[iq + 1u], ix, iy, s, u, anti) * r->fric_scale[iq + 1u];
        out->fric_n = r1 * hs * r->circ_m * (g0 + wq * (g1 - g0));
    }
    return flags;
}

unsigned rw_fm_asp(const rw_cal_ring_t *r, float h0_m, float *w_asp_n, float *a_c_m2, rw_fm_dist_t *dist)
{
    const float gh = (h0_m / r->sigma_m - RW_ASP_H0_MIN) / RW_ASP_DH;
    unsigned k, flags = 0u;
    float w, lw, la;
    if (!(gh < (float)(RW_ASP_N - 1u))) {
        *w_asp_n = 0.0f;
        if (a_c_m2 != NULL) {
            *a_c_m2 = 0.0f;
        }
        if (dist != NULL) {
            dist->cum0 = r->sub_cum[RW_ASP_N - 1u];
            dist->cum1 = r->sub_cum[RW_ASP_N - 1u];
            dist->w = 0.0f;
        }
        return RW_FM_CLAMP_HI;
    }
    if (gh < 0.0f) {
        /* below the table: ln W_A continued with its end slope (monotone) */
        k = 0u;
        w = gh;
        flags = RW_FM_CLAMP_LO;
    } else {
        k = (unsigned)gh;
        w = gh - (float)k;
    }
    if (flags != 0u) {
        /* below the table (rare): exact exponential of the continued logarithm */
        lw = r->ln_wasp[0] + w * (r->ln_wasp[1] - r->ln_wasp[0]);
        *w_asp_n = rw_exp_f32(lw) * r->circ_m;
        if (a_c_m2 != NULL) {
            la = r->ln_ac[0] + w * (r->ln_ac[1] - r->ln_ac[0]);
            *a_c_m2 = rw_exp_f32(la) * r->circ_m;
        }
    } else {
        *w_asp_n = r->wasp[k] * fm_expm(w * (r->ln_wasp[k + 1u] - r->ln_wasp[k])) * r->circ_m;
        if (a_c_m2 != NULL) {
            *a_c_m2 = r->ac[k] * fm_expm(w * (r->ln_ac[k + 1u] - r->ln_ac[k])) * r->circ_m;
        }
    }
    if (dist != NULL) {
        dist->cum0 = r->sub_cum[k];
        dist->cum1 = r->sub_cum[k + 1u];
        dist->w = (w < 0.0f) ? 0.0f : w;
    }
    return flags;
}

float rw_fm_mu_pas(const rw_cal_t *c, float t_k, float p_gauge_pa)
{
    float mu0;
    return rw_fm_mu2_pas(c, t_k, p_gauge_pa, &mu0);
}

float rw_fm_mu2_pas(const rw_cal_t *c, float t_k, float p_gauge_pa, float *mu0_pas)
{
    float gt = (t_k - c->mu_t0_k) / c->mu_dt_k, gp = p_gauge_pa / c->mu_dp_pa, wt, wp, d;
    unsigned it, ip;
    if (!(gt > 0.0f)) {
        gt = 0.0f;
    }
    if (gt > (float)(RW_MU_NT - 1u)) {
        gt = (float)(RW_MU_NT - 1u);
    }
    if (!(gp > 0.0f)) {
        gp = 0.0f;
    }
    if (gp > (float)(RW_MU_NP - 1u)) {
        gp = (float)(RW_MU_NP - 1u);
    }
    it = (unsigned)gt;
    ip = (unsigned)gp;
    if (it > RW_MU_NT - 2u) {
        it = RW_MU_NT - 2u;
    }
    if (ip > RW_MU_NP - 2u) {
        ip = RW_MU_NP - 2u;
    }
    wt = gt - (float)it;
    wp = gp - (float)ip;
    /* bilinear ln mu, as an increment over node (it, ip) */
    {
        const float l00 = c->lnmu_tab[it][ip], l10 = c->lnmu_tab[it + 1u][ip];
        const float l01 = c->lnmu_tab[it][ip + 1u], l11 = c->lnmu_tab[it + 1u][ip + 1u];
        d = wt * (l10 - l00) + wp * (l01 - l00) + wt * wp * (l11 - l10 - l01 + l00);
    }
    {
        /* the same temperature at p = 0 (node column 0) */
        const float l0 = c->lnmu_tab[it][0];
        *mu0_pas = c->mu_tab[it][0] * fm_expm(wt * (c->lnmu_tab[it + 1u][0] - l0));
    }
    return c->mu_tab[it][ip] * fm_expm(d);
}
