/* Offline analysis of the face deformation's effect on the asperity load (for a deflection correction of the estimator).
 *
 * usage: defl_probe ENGINE [LOAD [RPM]]
 *
 * Runs the reference cycle (nx 80, as ringsim compare) elastic and rigid, then at every step of the
 * elastic cycle re-solves the film at the same state (h0, forcing; instant squeeze from the BDF2 of
 * the reference's h0, Roelands at the reference's film temperature) rigid and elastic, and evaluates
 * the first-order correction dW_A = sum dGT/dh(h_rigid) v, v = A p_h (crown relative), p_h the rigid
 * hydrodynamic gauge pressure; prints per ring the cycle sums. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_cycle.h"
#include "rs_cycle_cli.h"
#include "rs_film.h"
#include "rs_pipeline.h"
#include "rs_ringdyn.h"
#include "rw_gt.h"
#include "rw_lube.h"

#define NX 80
#define NSUB 16

typedef struct {
    const double *a;
    int nx;
} el_ctx_t;

static void el_fn(const double *p, double *v, void *ctx)
{
    const el_ctx_t *e = ctx;
    int i, k;
    for (i = 0; i < e->nx; ++i) {
        double s = 0.0;
        for (k = 0; k < e->nx; ++k) {
            s += e->a[i * e->nx + k] * p[k];
        }
        v[i] = s;
    }
}

static const double *g_vfix;
static double g_lam;
static void fix_fn(const double *p, double *v, void *ctx)
{
    int i;
    (void)p;
    (void)ctx;
    for (i = 0; i < NX; ++i) {
        v[i] = g_lam * g_vfix[i];
    }
}

typedef struct {
    double sigma, ebs, sob, estar;
} gt_t;

static double gt(const gt_t *g, double h) { return rw_gt_p_asp_pa_f64(RW_GT_FIT, h / g->sigma, g->ebs, g->sob, g->estar); }
static double dgt(const gt_t *g, double h)
{
    const double d = 1e-4 * g->sigma;
    return (gt(g, h + d) - gt(g, h - d)) / (2.0 * d);
}

/* Simpson per cell (as rs_ringdyn) of GT on h (faces: hf[0..nx], centres hc[0..nx-1]); per strip into sub */
static double w_simpson(const gt_t *g, const double *hf, const double *hc, double dx, double *sub)
{
    double w = 0.0;
    int i;
    for (i = 0; i < NSUB; ++i) {
        sub[i] = 0.0;
    }
    for (i = 0; i < NX; ++i) {
        const double pa = (gt(g, hf[i]) + 4.0 * gt(g, hc[i]) + gt(g, hf[i + 1])) / 6.0 * dx;
        w += pa;
        sub[i * NSUB / NX] += pa;
    }
    return w;
}

static double w_lin(const gt_t *g, const double *hf, const double *hc, const double *vf, const double *vc, double dx,
                    double *sub)
{
    double w = 0.0;
    int i;
    for (i = 0; i < NSUB; ++i) {
        sub[i] = 0.0;
    }
    for (i = 0; i < NX; ++i) {
        const double pa = (dgt(g, hf[i]) * vf[i] + 4.0 * dgt(g, hc[i]) * vc[i] + dgt(g, hf[i + 1]) * vf[i + 1]) / 6.0 * dx;
        w += pa;
        sub[i * NSUB / NX] += pa;
    }
    return w;
}

static void faces(const double *vc, double *vf)
{
    int i;
    vf[0] = vc[0];
    vf[NX] = vc[NX - 1];
    for (i = 1; i < NX; ++i) {
        vf[i] = 0.5 * (vc[i - 1] + vc[i]);
    }
}

int main(int argc, char **argv)
{
    const char *engine = argc > 1 ? argv[1] : "host_sim/engines/study_5ring.ini";
    const double load = argc > 2 ? atof(argv[2]) : 1.0, rpm = argc > 3 ? atof(argv[3]) : 0.0;
    rs_pipeline_t pl;
    rs_err_t err;
    rs_cycle_opt_t opt;
    rs_cycle_shapes_t sh;
    rs_cycle_res_t re, rr;
    int ring;
    if (rs_pipeline_run(engine, NULL, load, rpm, NULL, &pl, &err) != RS_OK) {
        fprintf(stderr, "%s\n", err.msg);
        return 1;
    }
    rs_cycle_opt_default(&opt);
    opt.nx = NX;
    opt.ny = 1;
    opt.cycles = 6;
    opt.keep_p_asp = 1;
    opt.n_snap = 0;
    if (rs_cycle_shapes_init(&sh, &pl.cfg, 0, &err) != RS_OK) {
        return 1;
    }
    opt.ny_elastic = 16;
    if (rs_cycle_run(&pl.cfg, &pl.gas, &opt, &sh.cg, &re, &err) != RS_OK) {
        return 1;
    }
    opt.ny_elastic = 0;
    if (rs_cycle_run(&pl.cfg, &pl.gas, &opt, &sh.cg, &rr, &err) != RS_OK) {
        return 1;
    }
    printf("# load %g rpm %g\n", load, pl.rpm);
    printf("# ring  dW_tot%%  sameh0%%  dh0%% | proxyE-ref%%  R+lin%%  R+nl%%  R+lin(vE)%%  | abs: R  R+lin  R+nl  (sum|.|/sum W_el) | "
           "dF'/F'%%  sum|dF'|/F'%% | shareL1: R  R+lin  R+nl | hmin: ref_el  h0+off  ref_rig  pred_lin\n");
    for (ring = 0; ring < pl.cfg.rings; ++ring) {
        rs_ringdyn_model_t m;
        rs_ringdyn_t *rd;
        rs_film_t *fr, *fe;
        el_ctx_t ec;
        gt_t g;
        const double *amat;
        const int n = (int)re.n;
        const double dt = 1.0 / (6.0 * pl.rpm);
        double hgc[NX], hgf[NX + 1];
        int refc = 0, s, i;
        double sWel = 0, sWrig = 0, sWR = 0, sWE = 0, sLin = 0, sNl = 0, sLinE = 0;
        double aR = 0, aLin = 0, aNl = 0, aE = 0;
        double sF = 0, sdF = 0, adF = 0, sFlin = 0, sFfix = 0, hq[720], hqmin = 1e9, hqmax = -1e9, hqw = 0;
        rs_film_t *fx;
        double lR = 0, lLin = 0, lNl = 0;
        double hmin_el = INFINITY, hmin_off = INFINITY, hmin_rig = INFINITY, hmin_pred = INFINITY;
        opt.ny_elastic = 16;
        rs_cycle_ring_model(&pl.cfg, ring, &opt, &m);
        m.geo = sh.cg.fn[ring];
        m.geo_ctx = sh.cg.ctx[ring];
        rd = rs_ringdyn_create(&m);
        amat = rs_ringdyn_amat(rd);
        ec.a = amat;
        ec.nx = NX;
        g.sigma = m.sigma_m;
        g.ebs = m.eta_beta_sigma;
        g.sob = m.sigma_over_beta;
        g.estar = m.e_star_pa;
        fr = rs_film_create(NX, 1, m.width_m, m.circ_m, 1.0);
        fe = rs_film_create(NX, 1, m.width_m, m.circ_m, 1.0);
        rs_film_set_geometry(fr, m.geo, m.geo_ctx);
        rs_film_set_geometry(fe, m.geo, m.geo_ctx);
        fx = rs_film_create(NX, 1, m.width_m, m.circ_m, 1.0);
        rs_film_set_geometry(fx, m.geo, m.geo_ctx);
        for (i = 0; i < NX; ++i) {
            hgc[i] = m.geo(rs_film_xc(fr, i), 0.5 * m.circ_m, m.geo_ctx);
            if (hgc[i] < hgc[refc]) {
                refc = i;
            }
        }
        for (i = 0; i <= NX; ++i) {
            hgf[i] = m.geo(-0.5 * m.width_m + i * m.width_m / NX, 0.5 * m.circ_m, m.geo_ctx);
        }
        for (s = 0; s < n; ++s) {
            const rs_ringdyn_out_t *o = &re.out[ring][s], *orr = &rr.out[ring][s];
            const double h0 = o->h0_m, h1 = re.out[ring][(s + n - 1) % n].h0_m, h2 = re.out[ring][(s + n - 2) % n].h0_m;
            const double dx = m.width_m / NX, L = m.circ_m;
            rs_film_op_t op;
            rs_film_res_t resR, resE;
            double hc[NX], hf[NX + 1], vc[NX], vf[NX + 1], vhc[NX], vhf[NX + 1], sub[NSUB], subE[NSUB], subL[NSUB], subN[NSUB];
            double pg[NX], WR, WE, dlin, dnl, dlinE, pref, vref, Wel, FR, FE;
            rs_ringdyn_film_op(&m, o->u_mps, o->p_above_pa, o->p_below_pa, o->t_film_k, 0.0, &op);
            op.h0_m = h0;
            op.dh0dt_mps = (3.0 * h0 - 4.0 * h1 + h2) / (2.0 * dt);
            op.relax = 1.0;
            op.max_iter = 400;
            (void)rs_film_solve(fr, &op, &resR);
            op.elastic = el_fn;
            op.elastic_ctx = &ec;
            if (rs_film_solve(fe, &op, &resE) != 0 || !resE.converged) {
                rs_film_op_t o2 = op;
                o2.relax = 0.25;
                o2.max_iter = 800;
                rs_film_restart(fe);
                (void)rs_film_solve(fe, &o2, &resE);
            }
            pref = fmin(op.p_left_pa, op.p_right_pa);
            for (i = 0; i < NX; ++i) {
                hc[i] = h0 + hgc[i];
                pg[i] = fmax(rs_film_p(fr)[i] - pref, 0.0);
            }
            for (i = 0; i <= NX; ++i) {
                hf[i] = h0 + hgf[i];
            }
            el_fn(pg, vhc, &ec);
            vref = vhc[refc];
            for (i = 0; i < NX; ++i) {
                vhc[i] -= vref;
                vc[i] = rs_film_v(fe)[i];
            }
            faces(vhc, vhf);
            faces(vc, vf);
            WR = w_simpson(&g, hf, hc, dx, sub) * L;
            dlin = w_lin(&g, hf, hc, vhf, vhc, dx, subL) * L;
            dlinE = w_lin(&g, hf, hc, vf, vc, dx, subE) * L;
            {
                double hfn[NX + 1], hcn[NX];
                for (i = 0; i < NX; ++i) {
                    hcn[i] = hc[i] + vhc[i];
                }
                for (i = 0; i <= NX; ++i) {
                    hfn[i] = hf[i] + vhf[i];
                }
                dnl = w_simpson(&g, hfn, hcn, dx, subN) * L - WR;
                for (i = 0; i < NX; ++i) {
                    hcn[i] = hc[i] + vc[i];
                }
                for (i = 0; i <= NX; ++i) {
                    hfn[i] = hf[i] + vf[i];
                }
                WE = w_simpson(&g, hfn, hcn, dx, subE) * L;
            }
            Wel = o->w_asp_n;
            sWel += Wel;
            sWrig += orr->w_asp_n;
            sWR += WR;
            sWE += WE;
            sLin += WR + dlin;
            sNl += WR + dnl;
            sLinE += WR + dlinE;
            aR += fabs(WR - Wel);
            aLin += fabs(fmax(WR + dlin, 0.0) - Wel);
            aNl += fabs(WR + dnl - Wel);
            aE += fabs(WE - Wel);
            {
                /* first order in the compliance: the rigid film on the gap h + lam v_h, lam small */
                rs_film_op_t o3 = op;
                rs_film_res_t r3;
                g_vfix = vhc;
                g_lam = 0.05;
                o3.elastic = fix_fn;
                o3.elastic_ctx = NULL;
                rs_film_reset(fx);
                (void)rs_film_solve(fx, &o3, &r3);
                sFlin += (r3.force_n - resR.force_n) / g_lam;
                g_lam = 1.0;
                rs_film_reset(fx);
                (void)rs_film_solve(fx, &o3, &r3);
                sFfix += r3.force_n - resR.force_n;
            }
            hq[s] = h0 / m.sigma_m;
            FR = resR.force_n - o->p_cav_pa * m.width_m * L;
            FE = resE.force_n - o->p_cav_pa * m.width_m * L;
            sF += fabs(FR);
            sdF += FE - FR;
            adF += fabs(FE - FR);
            {
                /* distribution: reference strip loads (p_asp per cell, Simpson mean) vs rigid / corrected */
                double ref[NSUB] = {0}, tr = 0, t0 = 0, t1 = 0, t2 = 0;
                int k;
                for (i = 0; i < NX; ++i) {
                    ref[i * NSUB / NX] += re.p_asp_pa[ring][(size_t)s * NX + (size_t)i] * dx * L;
                }
                for (k = 0; k < NSUB; ++k) {
                    tr += ref[k];
                    subL[k] = sub[k] * L + subL[k] * L;
                    subN[k] = subN[k] * L;
                    sub[k] *= L;
                    t0 += sub[k];
                    t1 += subL[k];
                    t2 += subN[k];
                }
                if (tr > 0 && t0 > 0 && t1 > 0 && t2 > 0) {
                    for (k = 0; k < NSUB; ++k) {
                        lR += fabs(sub[k] / t0 - ref[k] / tr) * Wel;
                        lLin += fabs(subL[k] / t1 - ref[k] / tr) * Wel;
                        lNl += fabs(subN[k] / t2 - ref[k] / tr) * Wel;
                    }
                }
            }
            hmin_el = fmin(hmin_el, o->h_min_m);
            hmin_off = fmin(hmin_off, o->h0_m + hgc[refc]);
            hmin_rig = fmin(hmin_rig, orr->h_min_m);
            {
                double mn = INFINITY;
                for (i = 0; i < NX; ++i) {
                    mn = fmin(mn, hc[i] + vhc[i]);
                }
                hmin_pred = fmin(hmin_pred, mn);
            }
        }
        printf("%d  %7.2f %7.2f %7.2f | %7.2f %7.2f %7.2f %7.2f | %6.2f %6.2f %6.2f %6.2f | %7.2f %7.2f | %6.3f %6.3f %6.3f | %.4e %.4e %.4e %.4e\n",
               ring + 1, 100 * (sWel - sWrig) / sWrig, 100 * (sWel - sWR) / sWrig, 100 * (sWR - sWrig) / sWrig,
               100 * (sWE - sWel) / sWel, 100 * (sLin - sWel) / sWel, 100 * (sNl - sWel) / sWel,
               100 * (sLinE - sWel) / sWel, 100 * aR / sWel, 100 * aLin / sWel, 100 * aNl / sWel, 100 * aE / sWel,
               100 * sdF / sF, 100 * adF / sF, lR / sWel, lLin / sWel, lNl / sWel, hmin_el, hmin_off, hmin_rig,
               hmin_pred);
        for (s = 0; s < n; ++s) {
            hqmin = fmin(hqmin, hq[s]);
            hqmax = fmax(hqmax, hq[s]);
            hqw += hq[s] * re.out[ring][s].w_asp_n;
        }
        printf("   dF' (same h0): coupled %.2f%%  fixed v_h %.2f%%  linear in v_h %.2f%%  of sum|F'_R|;  H0 range %.2f .. %.2f, W_A-weighted mean %.2f\n",
               100 * sdF / sF, 100 * sFfix / sF, 100 * sFlin / sF, hqmin, hqmax, hqw / sWel);
        fflush(stdout);
        rs_film_free(fx);
        rs_film_free(fr);
        rs_film_free(fe);
        rs_ringdyn_free(rd);
    }
    rs_cycle_res_free(&re);
    rs_cycle_res_free(&rr);
    rs_cycle_shapes_free(&sh);
    rs_pipeline_free(&pl);
    return 0;
}
