/* Reduced gas network of the estimator.  See rw_gas_est.h. */
#include "rw_gas_est.h"

#include "rw_gas.h"
#include "rw_math.h"


#define NCH RW_CAL_CHAMBERS
#define NGAP (RW_CAL_CHAMBERS + 1u)

void rw_gas_est_init(rw_gas_est_t *g, const rw_cal_t *cal)
{
    unsigned i;
    for (i = 0u; i < NCH; ++i) {
        g->p_pa[i] = cal->p_crankcase_pa;
    }
    g->p_cyl_pa = cal->p_crankcase_pa;
    g->have_cyl = 0u;
}

/* Flow of gap g [kg/s], + downward from node pressure pa (above) to pb
 * (below), and its derivatives by pa and pb: the orifice law of model/engine/rw_gas
 * through its table in the calibration (rw_cal.h) */
static float gas_flow(const rw_cal_t *c, unsigned g, float pa, float pb, float *d_pa, float *d_pb)
{
    const float dl = (float)RW_GAS_LIN_DX;
    float pu, pd, k, r, x, psi, dpsi, m, dmu, dmd;
    int down = pa >= pb;
    if (down) {
        pu = pa;
        pd = pb;
        k = c->gas_c_down[g];
    } else {
        pu = pb;
        pd = pa;
        k = c->gas_c_up[g];
    }
    if (!(pu > 0.0f)) {
        *d_pa = 0.0f;
        *d_pb = 0.0f;
        return 0.0f;
    }
    if (pd < 0.0f) {
        pd = 0.0f;
    }
    r = pd / pu;
    x = 1.0f - r;
    if (x >= c->gas_xc) { /* choked */
        psi = c->gas_psi_star;
        dpsi = 0.0f;
    } else if (x < dl) { /* linearised region, odd cubic in the pressure difference */
        const float s = x / dl;
        psi = c->gas_lin_psi * s * (c->gas_lin_a + c->gas_lin_b * s * s);
        dpsi = c->gas_lin_psi * (c->gas_lin_a + 3.0f * c->gas_lin_b * s * s) / dl;
    } else {
        const float inv_dx = (float)(RW_GAS_NG - 1u) / c->gas_xc;
        const float gx = x * inv_dx;
        unsigned j = (unsigned)gx;
        float w, gv, gp, sx;
        if (j > RW_GAS_NG - 2u) {
            j = RW_GAS_NG - 2u;
        }
        w = gx - (float)j;
        gp = c->gas_g[j + 1u] - c->gas_g[j];
        gv = c->gas_g[j] + w * gp;
        sx = rw_sqrt_f32(x);
        psi = sx * gv;
        dpsi = 0.5f * gv / sx + sx * gp * inv_dx;
    }
    m = k * pu * psi;
    dmu = k * (psi + dpsi * r); /* d/dp_u at fixed p_d: x' = p_d / p_u^2 */
    dmd = -k * dpsi;            /* d/dp_d */
    if (down) {
        *d_pa = dmu;
        *d_pb = dmd;
        return m;
    }
    *d_pa = -dmd;
    *d_pb = -dmu;
    return -m;
}

unsigned rw_gas_est_step(rw_gas_est_t *g, const rw_cal_t *c, float p_cyl_pa, float dt_s)
{
    unsigned sub, i, clamped = 0u;
    const float h = dt_s / (float)RW_GAS_SUBSTEPS;
    if (!g->have_cyl) {
        g->p_cyl_pa = p_cyl_pa;
        g->have_cyl = 1u;
        return 0u;
    }
    for (sub = 1u; sub <= RW_GAS_SUBSTEPS; ++sub) {
        /* node pressures and temperatures: 0 cylinder, 1..4 chambers, 5 crankcase */
        float p[NGAP + 1u];
        float m[NGAP], dma[NGAP], dmb[NGAP]; /* flow of gap g (+ down) and its derivatives by p[g], p[g+1] */
        float lo[NCH], di[NCH], up[NCH], rhs[NCH];
        const float w = (float)sub / (float)RW_GAS_SUBSTEPS;
        p[0] = g->p_cyl_pa + w * (p_cyl_pa - g->p_cyl_pa);
        for (i = 0u; i < NCH; ++i) {
            p[i + 1u] = g->p_pa[i];
        }
        p[NGAP] = c->p_crankcase_pa;
        for (i = 0u; i < NGAP; ++i) {
            m[i] = gas_flow(c, i, p[i], p[i + 1u], &dma[i], &dmb[i]);
        }
        /* the cylinder and the crankcase are boundaries, not unknowns */
        dma[0] = 0.0f;
        dmb[NGAP - 1u] = 0.0f;
        /* chamber i (node i+1): dp/dt = RT/V (m[i] - m[i+1]) */
        for (i = 0u; i < NCH; ++i) {
            const float k = c->rt_over_v[i] * h;
            rhs[i] = k * (m[i] - m[i + 1u]);
            di[i] = 1.0f - k * (dmb[i] - dma[i + 1u]);
            lo[i] = -k * dma[i];       /* by p of chamber i-1 */
            up[i] = k * dmb[i + 1u];   /* by p of chamber i+1 */
        }
        /* Thomas algorithm */
        for (i = 1u; i < NCH; ++i) {
            const float f = lo[i] / di[i - 1u];
            di[i] -= f * up[i - 1u];
            rhs[i] -= f * rhs[i - 1u];
        }
        rhs[NCH - 1u] /= di[NCH - 1u];
        for (i = NCH - 1u; i > 0u; --i) {
            rhs[i - 1u] = (rhs[i - 1u] - up[i - 1u] * rhs[i]) / di[i - 1u];
        }
        for (i = 0u; i < NCH; ++i) {
            float pn = g->p_pa[i] + rhs[i];
            if (!(pn >= RW_GAS_P_MIN_PA)) {
                pn = RW_GAS_P_MIN_PA;
                ++clamped;
            }
            if (pn > RW_GAS_P_MAX_PA) {
                pn = RW_GAS_P_MAX_PA;
                ++clamped;
            }
            g->p_pa[i] = pn;
        }
    }
    g->p_cyl_pa = p_cyl_pa;
    return clamped;
}
