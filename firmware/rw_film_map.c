/* Film maps of the estimator.  See rw_film_map.h and firmware/rw_cal.h. */
#include "rw_film_map.h"

#include "rw_math.h"

#define FM_HALF ((float)(RW_FM_NS - 1u) * 0.5f)

/* e^z by its Taylor polynomial of degree 6 for the axis weights, which change by up to e^2
 * between film nodes near the flow-factor clamp (relative error < 3e-3 at |z| = 2, < 2e-5 at 1) */
static float fm_expm6(float z)
{
    return 1.0f + z * (1.0f + z * (0.5f + z * (1.0f / 6.0f + z * (1.0f / 24.0f + z * (1.0f / 120.0f + z * (1.0f / 720.0f))))));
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

/* the three vertices of the triangle holding (s, t) in cell (ix, iy) as
 * offsets from vertex (ix, iy), and the value / gradient weights:
 * f = f[P] + sl (f[Q] - f[P]) + tl (f[R] - f[S]) with gs = df/ds, gt = df/dt
 * read off the same differences.  The cell is split along the fold line of
 * its quadrant of the octahedral square (x + y = +-1 in quadrants 1 and 3,
 * x - y = +-1 in 2 and 4), so the kinks of the map along the equator lie on
 * triangle edges. */
typedef struct {
    unsigned p, q, r, s; /* value f[p] + sl (f[q] - f[p]) + tl (f[r] - f[s]) */
    float sl, tl;        /* local coordinates of the point */
    int mode;            /* (d1, d2) = the two differences: 0 (gs, gt) = (d1, d2), 1 = -(d1, d2), 2 = (d2, d1) */
} fm_tri_t;

static void fm_tri_pick(float s, float t, int anti, fm_tri_t *k)
{
    const unsigned o00 = 0u, o10 = 1u, o01 = RW_FM_NS, o11 = RW_FM_NS + 1u;
    if (anti) {
        if (s + t <= 1.0f) { /* f00 + s (f10 - f00) + t (f01 - f00) */
            k->p = o00; k->q = o10; k->r = o01; k->s = o00; k->sl = s; k->tl = t; k->mode = 0;
        } else { /* f11 + (1 - s) (f01 - f11) + (1 - t) (f10 - f11) */
            k->p = o11; k->q = o01; k->r = o10; k->s = o11; k->sl = 1.0f - s; k->tl = 1.0f - t; k->mode = 1;
        }
    } else if (s >= t) { /* f00 + s (f10 - f00) + t (f11 - f10) */
        k->p = o00; k->q = o10; k->r = o11; k->s = o10; k->sl = s; k->tl = t; k->mode = 0;
    } else { /* f00 + t (f01 - f00) + s (f11 - f01) */
        k->p = o00; k->q = o01; k->r = o11; k->s = o01; k->sl = t; k->tl = s; k->mode = 2;
    }
}

/* one map in slices iq and iq + 1 at the triangle: blended value g, its slice difference gq
 * (d g / d wq) and its gradient (gs, gt) in cell coordinates */
typedef struct {
    float g, gq, gs, gt;
} fm_val_t;

static void fm_eval(const int16_t *m0, const int16_t *m1, float sc0, float sc1, float wq, const fm_tri_t *k,
                    fm_val_t *v)
{
    const float p0 = (float)m0[k->p] * sc0, p1 = (float)m1[k->p] * sc1;
    const float q0 = (float)m0[k->q] * sc0, q1 = (float)m1[k->q] * sc1;
    const float r0 = (float)m0[k->r] * sc0, r1 = (float)m1[k->r] * sc1;
    const float s0 = (float)m0[k->s] * sc0, s1 = (float)m1[k->s] * sc1;
    const float d1_0 = q0 - p0, d1_1 = q1 - p1; /* the two differences, per slice */
    const float d2_0 = r0 - s0, d2_1 = r1 - s1;
    const float d1 = d1_0 + wq * (d1_1 - d1_0), d2 = d2_0 + wq * (d2_1 - d2_0);
    v->g = p0 + wq * (p1 - p0) + k->sl * d1 + k->tl * d2;
    v->gq = (p1 - p0) + k->sl * (d1_1 - d1_0) + k->tl * (d2_1 - d2_0);
    if (k->mode == 0) {
        v->gs = d1;
        v->gt = d2;
    } else if (k->mode == 1) {
        v->gs = -d1;
        v->gt = -d2;
    } else {
        v->gs = d2;
        v->gt = d1;
    }
}

unsigned rw_fm_film(const rw_cal_ring_t *r, float h0_m, float mu_u, float mu_sq, float dmu_sq, float dp_pa,
                    rw_fm_out_t *out)
{
    const float t_lo = r->t_lo, t_hi = r->t_hi, bw = r->width_m;
    unsigned flags = 0u, iq, ix, iy, base;
    float t = h0_m / r->sigma_m + RW_FM_H_SHIFT;
    float hs, ih, dlh, inv_dq, gq, wq, du, ds, dg, ku, ks, kg, cs, pu, ps, pg, r1, a, b, x, y, s, u;
    float su, ss, al, gx, gy, dpu, dps, dpg, cu_, cs_, cg_, dl;
    int anti, upper;
    fm_tri_t k;
    fm_val_t vl, vf;
    if (!(t >= t_lo)) {
        t = t_lo;
        flags |= RW_FM_CLAMP_LO;
    }
    if (t > t_hi) {
        t = t_hi;
        flags |= RW_FM_CLAMP_HI;
    }
    hs = r->sigma_m * t;
    ih = 1.0f / hs;
    dlh = (flags != 0u) ? 0.0f : ih; /* d ln hs / d h0 = d q / d h0 */
    inv_dq = 1.0f / r->dq;
    gq = (fm_ln(t) - r->q0) * inv_dq;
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
    /* axis weights, geometric in q: k = k_i e^(wq d), d ln k / dq = d / dq */
    du = r->lk_u[iq + 1u] - r->lk_u[iq];
    ds = r->lk_s[iq + 1u] - r->lk_s[iq];
    dg = r->lk_g[iq + 1u] - r->lk_g[iq];
    ku = r->k_u[iq] * fm_expm6(wq * du);
    ks = r->k_s[iq] * fm_expm6(wq * ds);
    kg = r->k_g[iq] * fm_expm6(wq * dg);
    /* weighted forcing (rw_cal.h) */
    pu = 6.0f * mu_u * bw * (ih * ih) * ku;
    cs = 12.0f * bw * bw * (ih * ih * ih) * ks;
    ps = mu_sq * cs;
    pg = dp_pa * kg;
    r1 = rw_fabs_f32(pu) + rw_fabs_f32(ps) + rw_fabs_f32(pg);
    out->load_n = 0.0f;
    out->fric_n = 0.0f;
    out->dload_npm = 0.0f;
    if (!(r1 > 0.0f)) {
        return flags;
    }
    a = pu / r1;
    b = ps / r1;
    su = (pu >= 0.0f) ? 1.0f : -1.0f;
    ss = (ps >= 0.0f) ? 1.0f : -1.0f;
    upper = (pg >= 0.0f);
    if (upper) {
        x = a;
        y = b;
    } else {
        x = (1.0f - rw_fabs_f32(b)) * su;
        y = (1.0f - rw_fabs_f32(a)) * ss;
    }
    ix = fm_cell(x, &s);
    iy = fm_cell(y, &u);
    /* quadrant of the cell: same signs -> anti-diagonal fold */
    anti = ((float)ix + 0.5f < FM_HALF) == ((float)iy + 0.5f < FM_HALF);
    fm_tri_pick(s, u, anti, &k);
    base = iy * RW_FM_NS + ix;
    fm_eval(&r->load[iq][0][0] + base, &r->load[iq + 1u][0][0] + base, r->load_scale[iq], r->load_scale[iq + 1u],
            wq, &k, &vl);
    fm_eval(&r->fric[iq][0][0] + base, &r->fric[iq + 1u][0][0] + base, r->fric_scale[iq], r->fric_scale[iq + 1u],
            wq, &k, &vf);
    out->load_n = r1 * bw * r->circ_m * vl.g;
    out->fric_n = r1 * hs * r->circ_m * vf.g;
    /* d(R1 G)/d(component), G linear in (x, y) on the triangle (docs/ESTIMATOR.md) */
    dpu = pu * dlh * (du * inv_dq - 2.0f);
    dps = ps * dlh * (ds * inv_dq - 3.0f) + cs * dmu_sq;
    dpg = pg * dlh * (dg * inv_dq);
    /* load */
    gx = vl.gs * FM_HALF;
    gy = vl.gt * FM_HALF;
    al = vl.g - gx * x - gy * y;
    cu_ = al * su + gx;
    cs_ = al * ss + gy;
    cg_ = upper ? al : -(al + gx * su + gy * ss);
    dl = cu_ * dpu + cs_ * dps + cg_ * dpg + r1 * vl.gq * inv_dq * dlh;
    out->dload_npm = bw * r->circ_m * dl;
    return flags;
}

unsigned rw_fm_asp(const rw_cal_ring_t *r, float h0_m, rw_fm_asp_t *o)
{
    const float isig = 1.0f / r->sigma_m;
    const float gh = (h0_m * isig - RW_ASP_H0_MIN) * (1.0f / RW_ASP_DH);
    unsigned k, flags = 0u;
    float w, d, gr;
    if (!(gh < (float)(RW_ASP_N - 1u))) {
        o->w_n = 0.0f;
        o->dw_npm = 0.0f;
        o->a_c_m2 = 0.0f;
        o->dlnac_pm = 0.0f;
        o->row = (uint8_t)(RW_DIST_N - 1u);
        return RW_FM_CLAMP_HI;
    }
    if (gh < 0.0f) {
        /* below the table (rare): exact exponential of the continued logarithm */
        d = r->ln_wasp[1] - r->ln_wasp[0];
        o->w_n = rw_exp_f32(r->ln_wasp[0] + gh * d) * r->circ_m;
        o->dw_npm = o->w_n * d * (isig * (1.0f / RW_ASP_DH));
        o->a_c_m2 = rw_exp_f32(r->ln_ac[0] + gh * (r->ln_ac[1] - r->ln_ac[0])) * r->circ_m;
        o->dlnac_pm = (r->ln_ac[1] - r->ln_ac[0]) * (isig * (1.0f / RW_ASP_DH));
        o->row = 0u;
        return RW_FM_CLAMP_LO;
    }
    k = (unsigned)gh;
    w = gh - (float)k;
    d = r->ln_wasp[k + 1u] - r->ln_wasp[k];
    o->w_n = r->wasp[k] * fm_expm(w * d) * r->circ_m;
    o->dw_npm = o->w_n * d * (isig * (1.0f / RW_ASP_DH));
    d = r->ln_ac[k + 1u] - r->ln_ac[k];
    o->a_c_m2 = r->ac[k] * fm_expm(w * d) * r->circ_m;
    o->dlnac_pm = d * (isig * (1.0f / RW_ASP_DH));
    gr = gh * (RW_ASP_DH / RW_DIST_DH) + 0.5f;
    o->row = (uint8_t)((unsigned)gr < RW_DIST_N ? (unsigned)gr : RW_DIST_N - 1u);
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
