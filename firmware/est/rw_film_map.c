/* Film maps of the estimator.  See rw_film_map.h and firmware/est/rw_cal.h. */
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

/* e^z for the geometric interpolation of the axis weights: degree 4 while |z| <= 0.5
 * (relative error < 3e-4), degree 6 beyond (the weights change by up to e^2 between film
 * nodes near the flow-factor clamp: < 3e-3 at |z| = 2) */
static float fm_expw(float z)
{
    if (rw_fabs_f32(z) <= 0.5f) {
        return fm_expm(z);
    }
    return fm_expm6(z);
}

/* The triangle of cell (ix, iy) holding the point (s, t) in cell units: the
 * cell is split along the fold line of its quadrant of the octahedral
 * square (x + y = +-1 in quadrants 1 and 3, x - y = +-1 in 2 and 4), so the
 * kinks of the map along the equator lie on triangle edges.  With vertices
 * P, Q, R (offsets from vertex (ix, iy)) the value is
 *   f = f(P) + sl (f(Q) - f(P)) + tl (f(R) - f(P or Q)),
 * the gradient read off the same two differences (mode). */
typedef struct {
    unsigned p, q, r; /* vertex offsets */
    float sl, tl;     /* local coordinates */
    int d2q;          /* second difference from Q (1) or P (0) */
    int mode;         /* (gs, gt) = 0: (d1, d2), 1: -(d1, d2), 2: (d2, d1) */
} fm_tri_t;

static void fm_tri_pick(float s, float t, int anti, fm_tri_t *k)
{
    if (anti) {
        if (s + t <= 1.0f) { /* f00 + s (f10 - f00) + t (f01 - f00) */
            k->p = 0u; k->q = 1u; k->r = RW_FM_NS; k->sl = s; k->tl = t; k->d2q = 0; k->mode = 0;
        } else { /* f11 + (1 - s) (f01 - f11) + (1 - t) (f10 - f11) */
            k->p = RW_FM_NS + 1u; k->q = RW_FM_NS; k->r = 1u; k->sl = 1.0f - s; k->tl = 1.0f - t; k->d2q = 0; k->mode = 1;
        }
    } else if (s >= t) { /* f00 + s (f10 - f00) + t (f11 - f10) */
        k->p = 0u; k->q = 1u; k->r = RW_FM_NS + 1u; k->sl = s; k->tl = t; k->d2q = 1; k->mode = 0;
    } else { /* f00 + t (f01 - f00) + s (f11 - f01) */
        k->p = 0u; k->q = RW_FM_NS; k->r = RW_FM_NS + 1u; k->sl = t; k->tl = s; k->d2q = 1; k->mode = 2;
    }
}

/* a deformation correction map (int8, n slices from film node q0) on the triangle k at film interval
 * iq, weight wq: the first slice's value below, tapered to zero over the interval above the last */
static float fm_defl(const int8_t (*m)[RW_FM_NS][RW_FM_NS], const float *scale, unsigned q0, unsigned n, unsigned iq,
                     float wq, unsigned base, const fm_tri_t *k)
{
    float g0, g1 = 0.0f;
    unsigned i;
    if (iq >= q0 + n) {
        return 0.0f;
    }
    i = (iq < q0) ? 0u : iq - q0;
    {
        const int8_t *m0 = &m[i][0][0] + base;
        const float p0 = (float)m0[k->p], q0v = (float)m0[k->q];
        g0 = (p0 + k->sl * (q0v - p0) + k->tl * ((float)m0[k->r] - (k->d2q ? q0v : p0))) * scale[i];
    }
    if (iq < q0) {
        return g0;
    }
    if (i + 1u < n) {
        const int8_t *m1 = &m[i + 1u][0][0] + base;
        const float p1 = (float)m1[k->p], q1v = (float)m1[k->q];
        g1 = (p1 + k->sl * (q1v - p1) + k->tl * ((float)m1[k->r] - (k->d2q ? q1v : p1))) * scale[i + 1u];
    }
    return g0 + wq * (g1 - g0);
}

/* the same with its slice difference (d value / d wq) and gradient (gs, gt) in cell coordinates */
typedef struct {
    float g, gq, gs, gt;
} fm_dval_t;

static void fm_defl_d(const int8_t (*m)[RW_FM_NS][RW_FM_NS], const float *scale, unsigned q0, unsigned n, unsigned iq,
                      float wq, unsigned base, const fm_tri_t *k, fm_dval_t *v)
{
    float a0, b0, g0, a1 = 0.0f, b1 = 0.0f, g1 = 0.0f, d1, d2;
    unsigned i;
    v->g = 0.0f;
    v->gq = 0.0f;
    v->gs = 0.0f;
    v->gt = 0.0f;
    if (iq >= q0 + n) {
        return;
    }
    i = (iq < q0) ? 0u : iq - q0;
    {
        const int8_t *m0 = &m[i][0][0] + base;
        const float p0 = (float)m0[k->p], q0v = (float)m0[k->q];
        a0 = (q0v - p0) * scale[i];
        b0 = ((float)m0[k->r] - (k->d2q ? q0v : p0)) * scale[i];
        g0 = p0 * scale[i] + k->sl * a0 + k->tl * b0;
    }
    if (iq < q0) {
        a1 = a0;
        b1 = b0;
        g1 = g0;
    } else if (i + 1u < n) {
        const int8_t *m1 = &m[i + 1u][0][0] + base;
        const float p1 = (float)m1[k->p], q1v = (float)m1[k->q];
        a1 = (q1v - p1) * scale[i + 1u];
        b1 = ((float)m1[k->r] - (k->d2q ? q1v : p1)) * scale[i + 1u];
        g1 = p1 * scale[i + 1u] + k->sl * a1 + k->tl * b1;
    }
    v->g = g0 + wq * (g1 - g0);
    v->gq = g1 - g0;
    d1 = a0 + wq * (a1 - a0);
    d2 = b0 + wq * (b1 - b0);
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
    const rw_cal_face_t *const fc = rw_cal_face(r);
    unsigned flags = 0u, iq, ix, iy;
    float t = h0_m * r->inv_sigma_pm + RW_FM_H_SHIFT;
    float hs, ih, ih2, dlh, gq, wq, du, ds, dg, ks, cs, pu, ps, pg, r1, r10, r11, ir1, x, y, s, u;
    float su, ss, gl, gql, gs, gt, al, dl, gf;
    int upper;
    fm_tri_t k;
    if (!(t >= r->t_lo)) {
        t = r->t_lo;
        flags |= RW_FM_CLAMP_LO;
    }
    if (t > r->t_hi) {
        t = r->t_hi;
        flags |= RW_FM_CLAMP_HI;
    }
    hs = r->sigma_m * t;
    ih = 1.0f / hs;
    ih2 = ih * ih;
    dlh = (flags != 0u) ? 0.0f : ih; /* d ln hs / d h0 = d q / d h0 */
    gq = fm_ln(t) * r->inv_dq - r->q0_dq;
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
    /* axis weights, geometric in q: k = k_i e^(wq d), d ln k / dq = d / dq; weighted forcing (rw_cal.h) */
    du = fc->lk_u[iq + 1u] - fc->lk_u[iq];
    ds = fc->lk_s[iq + 1u] - fc->lk_s[iq];
    dg = fc->lk_g[iq + 1u] - fc->lk_g[iq];
    {
        const float ku0 = fc->k_u[iq], ks0 = fc->k_s[iq], kg0 = fc->k_g[iq];
        const float bu = mu_u * r->c_u_m * ih2, cs3 = r->c_s_m2 * ih2 * ih, bs = mu_sq * cs3; /* P_U, P_S */
        const float au = rw_fabs_f32(bu), as = rw_fabs_f32(bs), ag = rw_fabs_f32(dp_pa);
        ks = ks0 * fm_expw(wq * ds);
        pu = bu * (ku0 * fm_expw(wq * du));
        cs = cs3 * ks;
        ps = mu_sq * cs;
        pg = dp_pa * (kg0 * fm_expw(wq * dg));
        r1 = rw_fabs_f32(pu) + rw_fabs_f32(ps) + rw_fabs_f32(pg);
        /* R1 with the weights of nodes iq and iq + 1, for the friction (below) */
        r10 = au * ku0 + as * ks0 + ag * kg0;
        r11 = au * fc->k_u[iq + 1u] + as * fc->k_s[iq + 1u] + ag * fc->k_g[iq + 1u];
    }
    if (!(r1 > 0.0f)) {
        out->load_n = 0.0f;
        out->fric_n = 0.0f;
        out->dload_npm = 0.0f;
        out->dwasp_n = 0.0f;
        out->ddwasp_npm = 0.0f;
        return flags;
    }
    ir1 = 1.0f / r1;
    su = (pu >= 0.0f) ? 1.0f : -1.0f;
    ss = (ps >= 0.0f) ? 1.0f : -1.0f;
    upper = (pg >= 0.0f);
    x = pu * ir1;
    y = ps * ir1;
    if (!upper) {
        const float xa = x;
        x = (1.0f - rw_fabs_f32(y)) * su;
        y = (1.0f - rw_fabs_f32(xa)) * ss;
    }
    {
        /* cell and local coordinates; x, y lie in [-1, 1] */
        const float gx = (x + 1.0f) * FM_HALF, gy = (y + 1.0f) * FM_HALF;
        ix = (gx > 0.0f) ? (unsigned)gx : 0u;
        iy = (gy > 0.0f) ? (unsigned)gy : 0u;
        if (ix > RW_FM_NS - 2u) {
            ix = RW_FM_NS - 2u;
        }
        if (iy > RW_FM_NS - 2u) {
            iy = RW_FM_NS - 2u;
        }
        s = gx - (float)ix;
        u = gy - (float)iy;
    }
    /* quadrant of the cell: same signs -> anti-diagonal fold */
    fm_tri_pick(s, u, (ix < (RW_FM_NS - 1u) / 2u) == (iy < (RW_FM_NS - 1u) / 2u), &k);
    {
        /* the load map in slices iq, iq + 1: value, slice difference, gradient */
        const unsigned base = iy * RW_FM_NS + ix;
        const int16_t *m0 = &fc->load[iq][0][0] + base, *m1 = &fc->load[iq + 1u][0][0] + base;
        const float sc0 = fc->load_scale[iq], sc1 = fc->load_scale[iq + 1u];
        const float p0 = (float)m0[k.p], q0 = (float)m0[k.q], r0 = (float)m0[k.r];
        const float p1 = (float)m1[k.p], q1 = (float)m1[k.q], r1_ = (float)m1[k.r];
        const float a0 = (q0 - p0) * sc0, a1 = (q1 - p1) * sc1;                         /* first differences */
        const float b0 = (r0 - (k.d2q ? q0 : p0)) * sc0, b1 = (r1_ - (k.d2q ? q1 : p1)) * sc1; /* second */
        const float g0 = p0 * sc0 + k.sl * a0 + k.tl * b0, g1 = p1 * sc1 + k.sl * a1 + k.tl * b1;
        const float d1 = a0 + wq * (a1 - a0), d2 = b0 + wq * (b1 - b0);
        gl = g0 + wq * (g1 - g0);
        gql = g1 - g0;
        if (k.mode == 0) {
            gs = d1;
            gt = d2;
        } else if (k.mode == 1) {
            gs = -d1;
            gt = -d2;
        } else {
            gs = d2;
            gt = d1;
        }
    }
    {
        /* the friction map: value only, each slice scaled by its own node's R1 (rw_cal.h): the
         * friction is interpolated in q as the friction, not as the friction over the load weights,
         * which change by up to 10x between film nodes where the sliding load collapses */
        const unsigned base = iy * RW_FM_NS + ix;
        const int16_t *m0 = &fc->fric[iq][0][0] + base, *m1 = &fc->fric[iq + 1u][0][0] + base;
        const float p0 = (float)m0[k.p], q0 = (float)m0[k.q], r0 = (float)m0[k.r];
        const float p1 = (float)m1[k.p], q1 = (float)m1[k.q], r1_ = (float)m1[k.r];
        const float g0 = (p0 + k.sl * (q0 - p0) + k.tl * (r0 - (k.d2q ? q0 : p0))) * fc->fric_scale[iq];
        const float g1 = (p1 + k.sl * (q1 - p1) + k.tl * (r1_ - (k.d2q ? q1 : p1))) * fc->fric_scale[iq + 1u];
        gf = r10 * g0 + wq * (r11 * g1 - r10 * g0);
    }
    out->load_n = r1 * r->bl_m2 * gl;
    out->fric_n = hs * r->circ_m * gf;
    /* d(R1 G)/d(component), G = al + gx x + gy y on the triangle (docs/ESTIMATOR.md):
     * upper hemisphere R1 G = al R1 + gx pu + gy ps, lower R1 G = al R1 + gx (|pu| + |pg|) su
     * + gy (|ps| + |pg|) ss; with the components' slopes along h0 */
    {
        const float gx = gs * FM_HALF, gy = gt * FM_HALF;
        const float dpu = pu * dlh * (du * r->inv_dq - 2.0f);
        const float dps = ps * dlh * (ds * r->inv_dq - 3.0f) + cs * dmu_sq;
        const float dpg = pg * dlh * (dg * r->inv_dq);
        al = gl - gx * x - gy * y;
        dl = (al * su + gx) * dpu + (al * ss + gy) * dps + (upper ? al : -(al + gx * su + gy * ss)) * dpg +
             r1 * gql * r->inv_dq * dlh;
        out->dload_npm = r->bl_m2 * dl;
        {
            /* face deformation, first order in the compliance: dF = R1^2 B L G_dload (bounded by half
             * the rigid load, a safeguard of the linearisation outside what the cycle visits),
             * dW_A = R1 B L G_dwasp; slopes from the scaling in R1 */
            const unsigned base = iy * RW_FM_NS + ix;
            const float dlr1 = (su * dpu + ss * dps + (upper ? dpg : -dpg)) * (1.0f / r1); /* d ln R1 / d h0 */
            const float lim = 0.5f * rw_fabs_f32(out->load_n);
            fm_dval_t dv;
            float df;
            fm_defl_d(fc->dload, fc->dload_scale, RW_FM_DQ0, RW_FM_NQD, iq, wq, base, &k, &dv);
            df = r1 * r1 * r->bl_m2 * dv.g;
            if (df > lim || df < -lim) {
                df = df > lim ? lim : -lim; /* bounded: its slope that of the bound */
                out->load_n += df;
                out->dload_npm *= 1.0f + (df / (out->load_n - df));
            } else {
                /* dF = R1 K with K = R1 G_dload homogeneous of degree 1: dK as the rigid map's */
                const float dgx = dv.gs * FM_HALF, dgy = dv.gt * FM_HALF, dal = dv.g - dgx * x - dgy * y;
                const float dk = (dal * su + dgx) * dpu + (dal * ss + dgy) * dps +
                                 (upper ? dal : -(dal + dgx * su + dgy * ss)) * dpg + r1 * dv.gq * r->inv_dq * dlh;
                out->load_n += df;
                out->dload_npm += df * dlr1 + r1 * r->bl_m2 * dk;
            }
            out->dwasp_n = r1 * r->bl_m2 * fm_defl(fc->dwasp, fc->dwasp_scale, RW_FM_WQ0, RW_FM_NQW, iq, wq, base, &k);
            out->ddwasp_npm = out->dwasp_n * dlr1;
        }
    }
    return flags;
}

unsigned rw_fm_asp(const rw_cal_ring_t *r, float h0_m, rw_fm_asp_t *o)
{
    const rw_cal_face_t *const fc = rw_cal_face(r);
    const float isig = r->inv_sigma_pm;
    const float gh = (h0_m * isig - RW_ASP_H0_MIN) * (1.0f / RW_ASP_DH);
    unsigned k, flags = 0u;
    float w, d, gr;
    if (!(gh < (float)(RW_ASP_N - 1u))) {
        o->w_n = 0.0f;
        o->dw_npm = 0.0f;
        o->dlnw_pm = 0.0f;
        o->a_c_m2 = 0.0f;
        o->dlnac_pm = 0.0f;
        o->row = (uint8_t)(RW_DIST_N - 1u);
        return RW_FM_CLAMP_HI;
    }
    if (gh < 0.0f) {
        /* below the table (rare): exact exponential of the continued logarithm */
        d = fc->ln_wasp[1] - fc->ln_wasp[0];
        o->w_n = rw_exp_f32(fc->ln_wasp[0] + gh * d) * r->circ_m;
        o->dlnw_pm = d * (isig * (1.0f / RW_ASP_DH));
        o->dw_npm = o->w_n * o->dlnw_pm;
        o->a_c_m2 = rw_exp_f32(fc->ln_ac[0] + gh * (fc->ln_ac[1] - fc->ln_ac[0])) * r->circ_m;
        o->dlnac_pm = (fc->ln_ac[1] - fc->ln_ac[0]) * (isig * (1.0f / RW_ASP_DH));
        o->row = 0u;
        return RW_FM_CLAMP_LO;
    }
    k = (unsigned)gh;
    w = gh - (float)k;
    d = fc->ln_wasp[k + 1u] - fc->ln_wasp[k];
    o->w_n = fc->wasp[k] * fm_expm(w * d) * r->circ_m;
    o->dlnw_pm = d * (isig * (1.0f / RW_ASP_DH));
    o->dw_npm = o->w_n * o->dlnw_pm;
    d = fc->ln_ac[k + 1u] - fc->ln_ac[k];
    o->a_c_m2 = fc->ac[k] * fm_expm(w * d) * r->circ_m;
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
    const float pmax = (float)(RW_MU_NP - 1u) * c->mu_dp_pa;
    float gt = (t_k - c->mu_t0_k) * (1.0f / c->mu_dt_k), wt, p, d, c1, c2;
    unsigned it;
    if (!(gt > 0.0f)) {
        gt = 0.0f;
    }
    it = (unsigned)gt;
    if (it > RW_MU_NT - 2u) {
        it = RW_MU_NT - 2u;
    }
    wt = gt - (float)it;
    if (wt > 1.0f) {
        wt = 1.0f;
    }
    p = p_gauge_pa > 0.0f ? (p_gauge_pa < pmax ? p_gauge_pa : pmax) : 0.0f;
    d = wt * (c->lnmu0_tab[it + 1u] - c->lnmu0_tab[it]); /* ln mu0 linear in T */
    c1 = c->mu_c1[it] + wt * (c->mu_c1[it + 1u] - c->mu_c1[it]);
    c2 = c->mu_c2[it] + wt * (c->mu_c2[it + 1u] - c->mu_c2[it]);
    *mu0_pas = c->mu0_tab[it] * fm_expm(d);
    return c->mu0_tab[it] * fm_expm6(d + p * (c1 + p * c2));
}
