/* Offline analysis of the estimator's film bias (rings with a flat face): re-solves every step of the rigid
 * reference cycle (nx 80, as ringsim compare --rigid) at its state (h0, u, pa, pb, film temperature, instant
 * squeeze from the BDF2 of the reference's h0) with
 *   A  Roelands + Dowson-Higginson at the local pressure (the reference's rheology, instant squeeze)
 *   B  isoviscous at the estimator's effective pressure p_cav + F'_A / (B L) (Roelands, double)
 *   C  the estimator's map (rw_fm_film, float calibration) with the estimator's table viscosity at that pressure
 *      (plus the estimator's thermal-expansion term h0 d ln rho/dt; VP_NOTH=1: without it)
 *   T  a transient replay of the reference's own film (storage term) along its h0 history, Roelands
 *      (VP_NODT=1: without the oil's thermal expansion, VP_NOCA=1: incompressible), and Ti the same
 *      isoviscous at B's viscosity
 * and converts each load error into a film error dh = dF / |d(F' + W_A)/dh0| (the map's slope), per
 * 60-degree bin and weighted by the reference's asperity load.  VP_DUMP=file: every step as CSV;
 * VP_DIAG=ring: the map's error at that ring's steps near TDC split into the linear interpolation in
 * q and in the direction triangles (direct solves, rs_calgen_direct).
 * usage: visc_probe ENGINE [TRACE [RPM]]  (docs/ESTIMATOR.md "Squeeze") */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_calgen.h"
#include "rs_cycle.h"
#include "rs_cycle_cli.h"
#include "rs_film.h"
#include "rs_pipeline.h"
#include "rs_ringdyn.h"
#include "rw_film_map.h"
#include "rw_lube.h"
#include "rw_ring_est.h"

#define NX 80

/* ---- map error decomposition at one state (VP_DIAG=ring) ---- */
static const rs_config_t *g_cfg;
static double g_exact(int ring, double h0, double sig, double B, double ku, double ks, double kg, double x, double y)
{
    const double R = 1.0e6, hs = sig * (h0 / sig + 2.5);
    double a, b, c, l, f;
    rs_err_t e;
    const double z = 1.0 - fabs(x) - fabs(y);
    if (z >= 0.0) {
        a = x;
        b = y;
    } else {
        a = (1.0 - fabs(y)) * (x >= 0.0 ? 1.0 : -1.0);
        b = (1.0 - fabs(x)) * (y >= 0.0 ? 1.0 : -1.0);
    }
    c = z;
    if (rs_calgen_direct(g_cfg, ring, h0, a / ku * R * hs * hs / (6.0 * B), b / ks * R * hs * hs * hs / (12.0 * B * B),
                         c / kg * R, &l, &f, &e) != RS_OK) {
        return NAN;
    }
    return l / (R * B);
}
static void tri_vert(unsigned off, unsigned *dx, unsigned *dy)
{
    *dx = off % RW_FM_NS;
    *dy = off / RW_FM_NS;
}
/* barycentric interpolation of fn over the triangle holding (x, y) (as rw_film_map) */
static double tri_interp(double x, double y, double (*fn)(double, double, void *), void *ctx)
{
    const double half = (RW_FM_NS - 1) * 0.5, gx = (x + 1.0) * half, gy = (y + 1.0) * half;
    unsigned ix = gx > 0 ? (unsigned)gx : 0u, iy = gy > 0 ? (unsigned)gy : 0u, p, q, r, dx, dy;
    double s, t, sl, tl, fp, fq, fr;
    int d2q, anti;
    if (ix > RW_FM_NS - 2u) ix = RW_FM_NS - 2u;
    if (iy > RW_FM_NS - 2u) iy = RW_FM_NS - 2u;
    s = gx - ix;
    t = gy - iy;
    anti = (ix < (RW_FM_NS - 1u) / 2u) == (iy < (RW_FM_NS - 1u) / 2u);
    if (anti) {
        if (s + t <= 1.0) { p = 0; q = 1; r = RW_FM_NS; sl = s; tl = t; d2q = 0; }
        else { p = RW_FM_NS + 1; q = RW_FM_NS; r = 1; sl = 1 - s; tl = 1 - t; d2q = 0; }
    } else if (s >= t) { p = 0; q = 1; r = RW_FM_NS + 1; sl = s; tl = t; d2q = 1; }
    else { p = 0; q = RW_FM_NS; r = RW_FM_NS + 1; sl = t; tl = s; d2q = 1; }
#define VX(o) (tri_vert((o), &dx, &dy), fn(-1.0 + 2.0 * (ix + dx) / (RW_FM_NS - 1.0), -1.0 + 2.0 * (iy + dy) / (RW_FM_NS - 1.0), ctx))
    fp = VX(p);
    fq = VX(q);
    fr = VX(r);
    return fp + sl * (fq - fp) + tl * (fr - (d2q ? fq : fp));
}
typedef struct { int ring; double h0, sig, B, ku, ks, kg; } gctx_t;
static double g_fn(double x, double y, void *c)
{
    const gctx_t *g = c;
    return g_exact(g->ring, g->h0, g->sig, g->B, g->ku, g->ks, g->kg, x, y);
}
static void diag_state(int ring, const rw_cal_ring_t *cr, double h0, double mu_u, double mu_sq, double dp, double fmap)
{
    const rw_cal_face_t *fc = rw_cal_face(cr);
    const double sig = cr->sigma_m, B = cr->width_m, t = h0 / sig + 2.5, hs = sig * t;
    double gq = (log(t) - cr->q0) / cr->dq, wq, ku, ks, kg, pu, ps, pg, r1, x, y, gt, gd, gqi[2], gb[2];
    unsigned iq = (unsigned)gq, j;
    gctx_t c;
    if (iq > RW_FM_NQ - 2u) iq = RW_FM_NQ - 2u;
    wq = gq - iq;
    ku = fc->k_u[iq] * exp(wq * (fc->lk_u[iq + 1] - fc->lk_u[iq]));
    ks = fc->k_s[iq] * exp(wq * (fc->lk_s[iq + 1] - fc->lk_s[iq]));
    kg = fc->k_g[iq] * exp(wq * (fc->lk_g[iq + 1] - fc->lk_g[iq]));
    pu = mu_u * 6 * B / (hs * hs) * ku;
    ps = mu_sq * 12 * B * B / (hs * hs * hs) * ks;
    pg = dp * kg;
    r1 = fabs(pu) + fabs(ps) + fabs(pg);
    x = pu / r1;
    y = ps / r1;
    if (pg < 0) {
        const double xa = x;
        x = (1 - fabs(y)) * (pu >= 0 ? 1 : -1);
        y = (1 - fabs(xa)) * (ps >= 0 ? 1 : -1);
    }
    c.ring = ring; c.h0 = h0; c.sig = sig; c.B = B; c.ku = ku; c.ks = ks; c.kg = kg;
    gt = g_fn(x, y, &c);
    gd = tri_interp(x, y, g_fn, &c);
    for (j = 0; j < 2; ++j) {
        const double hsn = sig * exp(cr->q0 + cr->dq * (iq + j));
        c.h0 = hsn - 2.5 * sig;
        c.ku = fc->k_u[iq + j];
        c.ks = fc->k_s[iq + j];
        c.kg = fc->k_g[iq + j];
        gqi[j] = g_fn(x, y, &c);
        gb[j] = tri_interp(x, y, g_fn, &c);
    }
    printf("   H0 %.3f q-node %u+%.2f  (a,b,c)=(%+.3f %+.3f %+.3f) xy (%+.3f %+.3f) | G_true %.5g  dir-only %+.4f  q-only %+.4f  both %+.4f  map %+.4f\n",
           h0 / sig, iq, wq, pu / r1, ps / r1, pg / r1, x, y, gt, gd / gt - 1, (gqi[0] + wq * (gqi[1] - gqi[0])) / gt - 1,
           (gb[0] + wq * (gb[1] - gb[0])) / gt - 1, fmap / (r1 * B * cr->circ_m) / gt - 1);
}

int main(int argc, char **argv)
{
    const char *engine = argc > 1 ? argv[1] : "host_sim/engines/study_5ring.ini";
    const char *trace = argc > 2 ? argv[2] : NULL;
    const double rpm = argc > 3 ? atof(argv[3]) : 0.0;
    const char *dump = getenv("VP_DUMP");
    rs_pipeline_t pl;
    rs_err_t err;
    rs_cycle_opt_t opt;
    rs_cycle_shapes_t sh;
    rs_cycle_res_t rr;
    rs_config_t ecfg;
    static rs_cal_t calb;
    int ring;
    FILE *fd = NULL;
    if (rs_pipeline_run(engine, trace, 1.0, rpm, NULL, &pl, &err) != RS_OK) {
        fprintf(stderr, "%s\n", err.msg);
        return 1;
    }
    if (rs_cycle_cli_liner("visc_probe", &pl, NAN, NAN) != 0) {
        return 1;
    }
    rs_pipeline_engine_cfg(&pl, &ecfg);
    g_cfg = &ecfg;
    if (rs_calgen_build_face(&ecfg, 0, &calb, &err) != RS_OK) {
        fprintf(stderr, "%s\n", err.msg);
        return 1;
    }
    rs_cycle_opt_default(&opt);
    opt.nx = NX;
    opt.ny = 1;
    opt.cycles = 6;
    opt.ny_elastic = 0;
    opt.keep_p_asp = 0;
    opt.n_snap = 0;
    rs_pipeline_cycle_opt(&pl, &opt);
    if (rs_cycle_shapes_init(&sh, &pl.cfg, 0, &err) != RS_OK || rs_cycle_run(&pl.cfg, &pl.gas, &opt, &sh.cg, &rr, &err) != RS_OK) {
        fprintf(stderr, "%s\n", err.msg);
        return 1;
    }
    if (dump != NULL) {
        if ((fd = fopen(dump, "w")) == NULL) {
            fprintf(stderr, "visc_probe: cannot write '%s'\n", dump);
            return 3;
        }
        fprintf(fd, "ring,s,FT,FTi,u,pa,pb,pcav,h0,dh0dt,tfilm,mu_cav,mu_eff_ref,mu_eff_tab,Fref,FA,FB,FC,FBcav,jac,dhA,dhB,dhC\n");
    }
    printf("# per 60 deg bin: mean film error [%% of h_min] predicted from load errors: squeeze(ref-A) visc(B-A) map(C-B) total(C-ref)\n");
    for (ring = 0; ring < pl.cfg.rings; ++ring) {
        rs_ringdyn_model_t m;
        rs_film_t *fa, *fb, *ft, *fti;
        double trT[720], trTi[720];
        const rw_cal_ring_t *cr = &calb.cal.ring[ring];
        const int n = (int)rr.n;
        const double dt = 1.0 / (6.0 * pl.rpm);
        double bin[12][8], ww[8] = {0};
        int s, k;
        memset(bin, 0, sizeof bin);
        rs_cycle_ring_model(&pl.cfg, ring, &opt, &m);
        m.geo = sh.cg.fn[ring];
        m.geo_ctx = sh.cg.ctx[ring];
        fa = rs_film_create(NX, 1, m.width_m, m.circ_m, 1.0);
        fb = rs_film_create(NX, 1, m.width_m, m.circ_m, 1.0);
        rs_film_set_geometry(fa, m.geo, m.geo_ctx);
        rs_film_set_geometry(fb, m.geo, m.geo_ctx);
        ft = rs_film_create(NX, 1, m.width_m, m.circ_m, 1.0);
        fti = rs_film_create(NX, 1, m.width_m, m.circ_m, 1.0);
        rs_film_set_geometry(ft, m.geo, m.geo_ctx);
        rs_film_set_geometry(fti, m.geo, m.geo_ctx);
        /* transient replay along the reference's h0 history (periodic: 4 steps of run-in) */
        for (s = -4; s < n; ++s) {
            const rs_ringdyn_out_t *o = &rr.out[ring][(s + n) % n];
            const double bl = m.width_m * m.circ_m;
            rs_film_op_t op;
            rs_film_res_t rt;
            double fA;
            rs_ringdyn_film_op(&m, o->u_mps, o->p_above_pa, o->p_below_pa, o->t_film_k, dt, &op);
            op.h0_m = o->h0_m;
            op.relax = 1.0;
            op.max_iter = 400;
            {
                static rw_dh_f64_t dh0;
                dh0 = m.dh;
                if (getenv("VP_NODT") != NULL) {
                    dh0.d_t_pk = 0.0; /* no thermal expansion in the replay */
                }
                if (getenv("VP_NOCA") != NULL) {
                    dh0.c_a_ppa = 0.0; /* incompressible in the replay */
                }
                op.dh = &dh0;
            }
            (void)rs_film_solve(ft, &op, &rt);
            op.dh = &m.dh;
            rs_film_store_step(ft);
            fA = rt.force_n - o->p_cav_pa * bl;
            if (s >= 0) {
                trT[s] = fA;
            }
            op.isoviscous = 1;
            op.rho_kgpm3 = 1.0;
            op.mu_pas = rw_roelands_mu_pas_f64(&m.roelands, o->p_cav_pa - 101325.0 + (fA > 0 ? fA / bl : 0.0), o->t_film_k);
            (void)rs_film_solve(fti, &op, &rt);
            rs_film_store_step(fti);
            if (s >= 0) {
                trTi[s] = rt.force_n - o->p_cav_pa * bl;
            }
        }
        for (s = 0; s < n; ++s) {
            const rs_ringdyn_out_t *o = &rr.out[ring][s];
            const double h0 = o->h0_m, h1 = rr.out[ring][(s + n - 1) % n].h0_m, h2 = rr.out[ring][(s + n - 2) % n].h0_m;
            const double bl = m.width_m * m.circ_m;
            rs_film_op_t op;
            rs_film_res_t ra, rb;
            double fref, fA, fB, fBc, fC, pe, mu_e, mu_c, jac, muf, sqth;
            float mu0f;
            rw_fm_out_t fo;
            rw_fm_asp_t as;
            rs_ringdyn_film_op(&m, o->u_mps, o->p_above_pa, o->p_below_pa, o->t_film_k, 0.0, &op);
            op.h0_m = h0;
            op.dh0dt_mps = (3.0 * h0 - 4.0 * h1 + h2) / (2.0 * dt);
            op.relax = 1.0;
            op.max_iter = 400;
            (void)rs_film_solve(fa, &op, &ra);
            fA = ra.force_n - o->p_cav_pa * bl;
            fref = o->w_hydro_n - o->p_cav_pa * bl;
            pe = o->p_cav_pa - 101325.0 + (fA > 0 ? fA / bl : 0.0);
            mu_e = rw_roelands_mu_pas_f64(&m.roelands, pe, o->t_film_k);
            mu_c = rw_roelands_mu_pas_f64(&m.roelands, o->p_cav_pa - 101325.0, o->t_film_k);
            op.isoviscous = 1;
            op.rho_kgpm3 = 1.0;
            op.mu_pas = mu_e;
            (void)rs_film_solve(fb, &op, &rb);
            fB = rb.force_n - o->p_cav_pa * bl;
            op.mu_pas = mu_c;
            (void)rs_film_solve(fb, &op, &rb);
            fBc = rb.force_n - o->p_cav_pa * bl;
            muf = rw_fm_mu2_pas(&calb.cal, (float)o->t_film_k, (float)pe, &mu0f);
            {
                const double t1 = rr.out[ring][(s + n - 1) % n].t_film_k, t2 = rr.out[ring][(s + n - 2) % n].t_film_k;
                const double dlr = 1.5 * (double)cr->th_sq_pk * (3.0 * o->t_film_k - 4.0 * t1 + t2) / (2.0 * dt);
                sqth = getenv("VP_NOTH") ? op.dh0dt_mps : op.dh0dt_mps + dlr * h0;
            }
            (void)rw_fm_film(cr, (float)h0, (float)(muf * o->u_mps), (float)(muf * sqth), 0.0f,
                             (float)(o->p_above_pa - o->p_below_pa), &fo);
            (void)rw_fm_asp(cr, (float)h0, &as);
            fC = fo.load_n;
            if (getenv("VP_DIAG") != NULL && atoi(getenv("VP_DIAG")) == ring + 1 && (s % 4 == 0) && (s < 48 || s > 700)) {
                printf("s %d:", s);
                diag_state(ring, cr, h0, muf * o->u_mps, muf * sqth, o->p_above_pa - o->p_below_pa, fC);
            }
            /* the balance's slope without the squeeze's implicit part (the estimator's c0 adds to it) */
            jac = -(double)(fo.dload_npm + as.dw_npm);
            if (!(jac > 0)) {
                jac = 1e30;
            }
            k = s * 12 / n;
            {
                const double hm = o->h_min_m;
                bin[k][0] += (fref - fA) / jac / hm;
                bin[k][1] += (fB - fA) / jac / hm;
                bin[k][2] += (fC - fB) / jac / hm;
                bin[k][3] += (fC - fref) / jac / hm;
                bin[k][4] += 1;
                bin[k][5] += (fref - trT[s]) / jac / hm;
                bin[k][6] += (trTi[s] - fB) / jac / hm;
                bin[k][7] += (trT[s] - trTi[s]) / jac / hm;
                ww[0] += o->w_asp_n * (fref - fA) / jac / hm;
                ww[1] += o->w_asp_n * (fB - fA) / jac / hm;
                ww[2] += o->w_asp_n * (fC - fB) / jac / hm;
                ww[3] += o->w_asp_n * (fC - fref) / jac / hm;
                ww[4] += o->w_asp_n;
            }
            if (fd != NULL) {
                fprintf(fd, "%d,%d,%.6g,%.6g,%.5g,%.6g,%.6g,%.6g,%.6e,%.5e,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.5g,%.4e,%.4e,%.4e\n",
                        ring + 1, s, trT[s], trTi[s], o->u_mps, o->p_above_pa, o->p_below_pa, o->p_cav_pa, h0, op.dh0dt_mps, o->t_film_k, mu_c,
                        mu_e, (double)muf, fref, fA, fB, fC, fBc, jac, (fref - fA) / jac, (fB - fA) / jac, (fC - fB) / jac);
            }
        }
        for (k = 0; k < 8; ++k) {
            int b;
            if (k == 4) {
                continue;
            }
            printf("%d %-7s", ring + 1, k == 0 ? "squeeze" : k == 1 ? "visc" : k == 2 ? "map" : k == 3 ? "total" : k == 5 ? "ref-T" : k == 6 ? "Ti-B" : "T-Ti");
            for (b = 0; b < 12; ++b) {
                printf(" %+6.2f", 100 * bin[b][k] / bin[b][4]);
            }
            printf("\n");
        }
        printf("%d W_A-weighted film error %%: squeeze(ref-A) %+.3f visc(B-A) %+.3f map(C-B) %+.3f total(C-ref) %+.3f\n", ring + 1,
               100 * ww[0] / ww[4], 100 * ww[1] / ww[4], 100 * ww[2] / ww[4], 100 * ww[3] / ww[4]);
        fflush(stdout);
        rs_film_free(ft);
        rs_film_free(fti);
        rs_film_free(fa);
        rs_film_free(fb);
    }
    if (fd != NULL) {
        fclose(fd);
    }
    rs_cycle_res_free(&rr);
    rs_cycle_shapes_free(&sh);
    rs_pipeline_free(&pl);
    return 0;
}
