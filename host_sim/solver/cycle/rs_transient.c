/* Reference solver through a multi-cycle log.  See rs_transient.h. */
#include "rs_transient.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rs_util.h"
#include "rs_wear.h"
#include "rw_kin.h"
#include "rw_lt.h"

/* a cycle of the log that can stand for a periodic one: every sample finite, crank increasing */
static int cycle_usable(const rs_log_t *log, size_t c)
{
    size_t k;
    for (k = log->cycle_start[c]; k < log->cycle_start[c + 1]; ++k) {
        if (!isfinite(log->p_pa[k]) || (k > log->cycle_start[c] && !(log->crank_deg[k] > log->crank_deg[k - 1]))) {
            return 0;
        }
    }
    return log->cycle_start[c + 1] - log->cycle_start[c] >= 2;
}

rs_status_t rs_trans_start_cycle(const rs_log_t *log, const char *name, size_t *cycle, rs_trace_t *tr,
                                 rs_err_t *err)
{
    size_t c;
    memset(tr, 0, sizeof *tr);
    for (c = 0; c < log->n_cycles; ++c) {
        const size_t k0 = log->cycle_start[c], n = log->cycle_start[c + 1] - k0;
        rs_err_t e2;
        size_t k;
        double rpm = 0.0;
        if (!cycle_usable(log, c)) {
            continue;
        }
        tr->n = n;
        tr->crank_deg = malloc(n * sizeof(double));
        tr->p_pa = malloc(n * sizeof(double));
        if (tr->crank_deg == NULL || tr->p_pa == NULL) {
            rs_trace_free(tr);
            return rs_fail(err, RS_E_MEM, "%s: out of memory", name);
        }
        for (k = 0; k < n; ++k) {
            tr->crank_deg[k] = log->crank_deg[k0 + k];
            tr->p_pa[k] = log->p_pa[k0 + k];
            rpm += log->speed_rpm[k0 + k];
        }
        tr->has_speed = 1;
        tr->speed_rpm = rpm / (double)n;
        if (rs_trace_check_cycle(tr, name, &e2) == RS_OK) {
            *cycle = c;
            return RS_OK;
        }
        rs_trace_free(tr);
    }
    return rs_fail(err, RS_E_VALUE,
                   "%s: no complete cycle to start from (every sample finite, crank increasing, no gap above %g deg)",
                   name, RS_TRACE_CYCLE_MAX_GAP_DEG);
}

/* cylinder pressure of the reference between two used samples: linear in theta */
typedef struct {
    double th0, th1, p0, p1;
} seg_t;

static double seg_p(void *ctx, double th)
{
    const seg_t *s = (const seg_t *)ctx;
    const double w = (s->th1 > s->th0) ? (th - s->th0) / (s->th1 - s->th0) : 1.0;
    return s->p0 + fmin(fmax(w, 0.0), 1.0) * (s->p1 - s->p0);
}

/* periodic interpolation of the spin-up gas solution at crank th (as rs_cycle) */
static void gas_periodic_at(const rs_gas_result_t *g, double th, double *p)
{
    const double span = g->crank_deg[g->n_rows - 1] - g->crank_deg[0];
    const double step = span / (double)(g->n_rows - 1);
    double t = fmod(th - g->crank_deg[0], span), w;
    size_t k;
    int c;
    if (t < 0.0) {
        t += span;
    }
    k = (size_t)floor(t / step);
    if (k >= g->n_rows - 1) {
        k = g->n_rows - 2;
    }
    w = (t - step * (double)k) / step;
    for (c = 0; c < g->n_ch; ++c) {
        p[c] = (1.0 - w) * g->p_pa[k * (size_t)g->n_ch + (size_t)c] + w * g->p_pa[(k + 1) * (size_t)g->n_ch + (size_t)c];
    }
}

/* The reference's view of the log: which samples it steps on, at what unwrapped angle and
 * pressure (NaN interpolated).  use[k] = 0: skipped. */
typedef struct {
    double *th, *p;
    unsigned char *use;
} ref_view_t;

static rs_status_t view_build(const rs_log_t *log, size_t k0, rs_trans_res_t *res, ref_view_t *v, rs_err_t *err)
{
    size_t k, last = (size_t)-1, c;
    v->th = calloc(log->n, sizeof(double));
    v->p = calloc(log->n, sizeof(double));
    v->use = calloc(log->n, 1);
    if (v->th == NULL || v->p == NULL || v->use == NULL) {
        return rs_fail(err, RS_E_MEM, "transient: out of memory");
    }
    c = 0;
    for (k = k0; k < log->n; ++k) {
        while (k >= log->cycle_start[c + 1]) {
            ++c;
        }
        v->th[k] = log->theta_deg[k];
        if (last != (size_t)-1 && !(v->th[k] > v->th[last])) {
            res->cyc[c].skipped++;
            continue;
        }
        if (last != (size_t)-1 && v->th[k] - v->th[last] > RS_TRANS_MAX_STEP_DEG) {
            res->cyc[c].bridged++;
        }
        v->use[k] = 1;
        last = k;
    }
    /* NaN pressures: linear in theta between the nearest finite used samples (ends held) */
    {
        size_t prev = (size_t)-1;
        for (k = k0; k < log->n; ++k) {
            size_t nx;
            if (!v->use[k]) {
                continue;
            }
            if (isfinite(log->p_pa[k])) {
                v->p[k] = log->p_pa[k];
                prev = k;
                continue;
            }
            for (c = 0; c < log->n_cycles && k >= log->cycle_start[c + 1]; ++c) {
            }
            res->cyc[c].bridged++;
            for (nx = k + 1; nx < log->n && !(v->use[nx] && isfinite(log->p_pa[nx])); ++nx) {
            }
            if (prev == (size_t)-1 && nx >= log->n) {
                return rs_fail(err, RS_E_VALUE, "transient: no finite pressure in the log");
            }
            if (prev == (size_t)-1) {
                v->p[k] = log->p_pa[nx];
            } else if (nx >= log->n) {
                v->p[k] = v->p[prev];
            } else {
                v->p[k] = v->p[prev] + (v->th[k] - v->th[prev]) / (v->th[nx] - v->th[prev]) * (log->p_pa[nx] - v->p[prev]);
            }
        }
    }
    return RS_OK;
}

static void view_free(ref_view_t *v)
{
    free(v->th);
    free(v->p);
    free(v->use);
}

/* the gas network through the log: chamber pressures after every used sample */
static rs_status_t gas_through(const rs_config_t *cfg, const rs_log_t *log, size_t k0, const rs_gas_result_t *gas,
                               const ref_view_t *v, rs_trans_res_t *res, rs_err_t *err)
{
    const int nch = cfg->rings - 1;
    rs_gas_net_t net;
    rs_gas_state_t st;
    seg_t seg;
    double p0[RS_MAX_CHAMBERS];
    size_t k, last = k0;
    rs_status_t s;
    if ((s = rs_gas_net_from_config(cfg, &net, err)) != RS_OK) {
        return s;
    }
    net.p_up = seg_p;
    net.p_up_ctx = &seg;
    gas_periodic_at(gas, log->crank_deg[k0], p0);
    rs_gas_state_init(&net, p0, v->th[k0], &st);
    memcpy(&res->p_ch_pa[k0 * (size_t)nch], p0, (size_t)nch * sizeof(double));
    for (k = k0 + 1; k < log->n; ++k) {
        if (!v->use[k]) {
            memcpy(&res->p_ch_pa[k * (size_t)nch], &res->p_ch_pa[(k - 1) * (size_t)nch], (size_t)nch * sizeof(double));
            continue;
        }
        seg.th0 = v->th[last];
        seg.th1 = v->th[k];
        seg.p0 = v->p[last];
        seg.p1 = v->p[k];
        net.speed_rpm = (v->th[k] - v->th[last]) / (6.0 * (log->time_s[k] - log->time_s[last]));
        st.h_deg = fmin(st.h_deg, v->th[k] - v->th[last]);
        if ((s = rs_gas_advance(&net, &st, v->th[k], err)) != RS_OK) {
            return s;
        }
        rs_gas_state_pt(&net, &st, &res->p_ch_pa[k * (size_t)nch], NULL);
        last = k;
    }
    return RS_OK;
}

/* the inputs of ring `ring` at log sample k (chamber pressures pch, dt; lt: the cycle's liner
 * temperature profile, NULL: opt's) */
static void ring_in(const rs_config_t *cfg, const rs_cycle_opt_t *opt, const rs_lt_res_t *lt, int ring,
                    double crank_deg, double rpm, double pcyl, const double *pch, double dt, rs_ringdyn_in_t *in)
{
    const int nr = cfg->rings;
    rw_kin_f64_t kin;
    double z;
    (void)rw_kin_eval_f64(cfg->stroke_m, cfg->rod_m, rpm, crank_deg, &kin);
    z = cfg->ring[ring].position_m + kin.x_m;
    in->v_piston_mps = kin.v_mps;
    in->a_piston_mps2 = kin.a_mps2;
    in->p_above_pa = (ring == 0) ? pcyl : pch[ring - 1];
    in->p_below_pa = (ring == nr - 1) ? cfg->p_crankcase_pa : pch[ring];
    /* the cycle's own profile (opt->liner_model) with the options' scale and offset, as rs_cycle's */
    in->t_liner_k = lt != NULL ? opt->t_liner_offset_k + opt->t_liner_scale * rs_lt_at(lt, z)
                               : rs_cycle_liner_t_k(cfg, opt, z);
    in->dt_s = dt;
}

/* mean of the finite values of v[a..b) (NAN when none) */
static double mean_finite(const double *v, size_t a, size_t b)
{
    double s = 0.0;
    size_t k, n = 0;
    for (k = a; k < b; ++k) {
        if (isfinite(v[k])) {
            s += v[k];
            ++n;
        }
    }
    return n > 0 ? s / (double)n : NAN;
}

/* the mean of v[a .. b) over the known temperatures (rw_lt_temp_known_f64), NaN when none */
static double mean_known(const double *v, size_t a, size_t b)
{
    double s = 0.0;
    size_t k, n = 0;
    for (k = a; k < b; ++k) {
        if (rw_lt_temp_known_f64(v[k])) {
            s += v[k];
            ++n;
        }
    }
    return n > 0 ? s / (double)n : NAN;
}

/* the lag of the wall (model/engine/rw_lt) on every array of the profile */
static void lt_lag(rs_lt_res_t *t, const rs_lt_res_t *qs, double alpha)
{
    int i;
    for (i = 0; i < RS_LT_NZ; ++i) {
        t->t_wall_k[i] = rw_lt_lag_step_f64(t->t_wall_k[i], qs->t_wall_k[i], alpha);
        t->q_wpm2[i] = rw_lt_lag_step_f64(t->q_wpm2[i], qs->q_wpm2[i], alpha);
    }
    for (i = 0; i < RS_MAX_RINGS; ++i) {
        t->t_ring_k[i] = rw_lt_lag_step_f64(t->t_ring_k[i], qs->t_ring_k[i], alpha);
    }
}

/* opt->liner_model: each cycle's quasi-steady liner temperature from the model at its logged
 * pressure (the reference's view: NaN interpolated), mean speed and mean coolant / oil
 * temperatures (the rated ones when the log has no temperature columns), then lagged by the wall:
 * T_c = T_{c-1} + alpha (T_qs,c - T_{c-1}), alpha = rw_lt_lag_alpha_f64(dt, [liner_heat]
 * wall_tau_s), dt from cycle c-1's first sample to cycle c's; the start cycle at its quasi-steady
 * profile (the engine in equilibrium before the log).  A cycle that is not whole (the log's last,
 * or one without a finite temperature) keeps the previous cycle's quasi-steady profile as target */
static rs_status_t liner_profiles(const rs_config_t *cfg, const rs_log_t *log, size_t c0, const ref_view_t *v,
                                  rs_trans_res_t *res, rs_err_t *err)
{
    rs_lt_opt_t lo;
    rs_lt_res_t qs; /* the quasi-steady profile of the latest whole cycle */
    size_t c;
    const int rated = log->t_oil_k == NULL || log->t_coolant_k == NULL;
    rs_lt_opt_default(&lo);
    memset(&qs, 0, sizeof qs);
    res->liner_temps_rated = rated;
    res->liner_t = calloc(log->n_cycles, sizeof(rs_lt_res_t));
    if (res->liner_t == NULL) {
        return rs_fail(err, RS_E_MEM, "transient: out of memory");
    }
    for (c = c0; c < log->n_cycles; ++c) {
        const size_t a = log->cycle_start[c], b = log->cycle_start[c + 1];
        /* the cycle's means of the known temperatures; the fallback of an unknown one is the
         * estimator's (model/engine/rw_lt rw_lt_temps_f64) */
        double tc = rated ? cfg->lh_t_coolant_rated_k : mean_known(log->t_coolant_k, a, b);
        double to = rated ? cfg->lh_t_oil_rated_k : mean_known(log->t_oil_k, a, b);
        double dtc, dto;
        rs_trace_t tr;
        rs_lt_gas_t gas;
        rs_lt_res_t own;
        rs_err_t e2;
        size_t k, n = 0;
        int whole = res->cyc[c].complete || res->cyc[c].bridged > 0;
        memset(&tr, 0, sizeof tr);
        tr.crank_deg = malloc((b - a) * sizeof(double));
        tr.p_pa = malloc((b - a) * sizeof(double));
        if (tr.crank_deg == NULL || tr.p_pa == NULL) {
            rs_trace_free(&tr);
            return rs_fail(err, RS_E_MEM, "transient: out of memory");
        }
        for (k = a; k < b; ++k) {
            if (v->use[k]) {
                tr.crank_deg[n] = log->crank_deg[k];
                tr.p_pa[n] = v->p[k];
                ++n;
            }
        }
        tr.n = n;
        res->cyc[c].liner_temps = (int)rw_lt_temps_f64(tc, to, cfg->lh_t_coolant_rated_k, cfg->lh_t_oil_rated_k, &dtc,
                                                       &dto);
        tc = cfg->lh_t_coolant_rated_k + dtc;
        to = cfg->lh_t_oil_rated_k + dto;
        whole = whole && rs_trace_check_cycle(&tr, "cycle", &e2) == RS_OK;
        if (whole && rs_lt_gas_trace(cfg, &tr, mean_finite(log->speed_rpm, a, b), &gas, err) == RS_OK &&
            rs_lt_wall(cfg, &gas, tc, to, &lo, &own, err) == RS_OK) {
            res->cyc[c].liner_model = 1;
            qs = own;
        } else if (c == c0) {
            rs_trace_free(&tr);
            return rs_fail(err, RS_E_VALUE, "transient: no liner temperature for the start cycle (its pressure "
                                            "must be a whole cycle)");
        }
        rs_trace_free(&tr);
        if (c == c0) {
            res->liner_t[c] = qs;
        } else {
            res->liner_t[c] = res->liner_t[c - 1];
            lt_lag(&res->liner_t[c], &qs, rw_lt_lag_alpha_f64(log->time_s[a] - log->time_s[log->cycle_start[c - 1]],
                                                              cfg->lh_wall_tau_s));
        }
        res->cyc[c].t_liner_qs_tdc1_k = rs_lt_at(&qs, rs_lt_calib_depth_m(cfg));
        res->cyc[c].t_liner_tdc1_k = rs_lt_at(&res->liner_t[c], rs_lt_calib_depth_m(cfg));
    }
    return RS_OK;
}

static void rec_of(const rs_ringdyn_out_t *o, int failed, rs_trans_rec_t *r)
{
    r->h_min_m = o->h_min_m;
    r->h0_m = o->h0_m;
    r->w_asp_n = o->w_asp_n;
    r->f_n = o->f_hydro_n + o->f_asp_n;
    r->power_w = o->power_w;
    r->t_film_k = o->t_film_k;
    r->failed = failed;
    r->used = 1;
}

/* w on ring r's film mesh (the cell fractions as rs_cycle reports them) */
static rs_status_t wear_init_film(rs_wear_t *w, const rs_config_t *cfg, const rs_ringdyn_t *r,
                                  const rs_ringdyn_model_t *m, const rs_cycle_opt_t *opt, double dz_m)
{
    rs_cycle_res_t shell;
    rs_err_t e2;
    rs_status_t st;
    memset(w, 0, sizeof *w);
    memset(&shell, 0, sizeof shell);
    shell.rings = cfg->rings;
    shell.nx = opt->nx;
    shell.ny = opt->ny;
    shell.x_frac = calloc((size_t)opt->nx, sizeof(double));
    shell.dy_frac = calloc((size_t)opt->ny, sizeof(double));
    if (shell.x_frac == NULL || shell.dy_frac == NULL) {
        free(shell.x_frac);
        free(shell.dy_frac);
        return RS_E_MEM;
    }
    rs_cycle_mesh_fracs(r, m, shell.x_frac, shell.dy_frac);
    st = rs_wear_init(w, cfg, &shell, dz_m, 1, &e2);
    free(shell.x_frac);
    free(shell.dy_frac);
    return st;
}

/* one ring: spin-up over the start cycle, then every used sample; per-cycle wear */
static int ring_through(const rs_config_t *cfg, const rs_log_t *log, size_t c0, const rs_gas_result_t *gas,
                        const rs_cycle_opt_t *opt, const rs_cycle_geo_t *geo, const ref_view_t *v, int ring,
                        double wear_dz_m, rs_trans_res_t *res)
{
    const size_t k0 = log->cycle_start[c0], k1 = log->cycle_start[c0 + 1];
    const int nch = cfg->rings - 1;
    const size_t ncell = (size_t)opt->nx * (size_t)opt->ny;
    const rs_ring_t *rc = &cfg->ring[ring];
    const double face_area = rc->axial_height_m * (RS_PI * cfg->bore_m - rc->gap_width_m);
    rs_ringdyn_model_t m;
    rs_ringdyn_t *r;
    rs_wear_t wear, *w = &wear;
    double *hprev = calloc(k1 - k0, sizeof(double)), *pprev = calloc(ncell, sizeof(double));
    double vol_prev = 0.0;
    size_t k, c, last;
    int cyc, bad = 0;
    rs_cycle_ring_model(cfg, ring, opt, &m);
    m.geo = geo->fn[ring];
    m.geo_ctx = geo->ctx[ring];
    r = (hprev != NULL && pprev != NULL) ? rs_ringdyn_create(&m) : NULL;
    if (r == NULL || wear_init_film(w, cfg, r, &m, opt, wear_dz_m) != RS_OK) {
        rs_ringdyn_free(r);
        free(hprev);
        free(pprev);
        return -1;
    }
    /* spin-up: the start cycle repeated to the periodic tolerance (rs_cycle's criterion) */
    for (cyc = 0; cyc < opt->cycles; ++cyc) {
        double dmax = 0.0, hsum = 0.0;
        for (k = k0; k < k1; ++k) {
            const size_t kp = (k == k0) ? k1 - 1 : k - 1;
            const double dth = (k == k0) ? log->crank_deg[k] + 720.0 - log->crank_deg[kp] : log->crank_deg[k] - log->crank_deg[kp];
            double pch[RS_MAX_CHAMBERS] = {0.0};
            rs_ringdyn_in_t in;
            rs_ringdyn_out_t o;
            gas_periodic_at(gas, log->crank_deg[k], pch);
            ring_in(cfg, opt, res->liner_t != NULL ? &res->liner_t[c0] : NULL, ring, log->crank_deg[k],
                    log->speed_rpm[k], log->p_pa[k], pch,
                    dth / (6.0 * 0.5 * (log->speed_rpm[k] + log->speed_rpm[kp])), &in);
            (void)rs_ringdyn_step(r, &in, &o);
            rs_ringdyn_commit(r);
            if (cyc > 0) {
                dmax = fmax(dmax, fabs(o.h_min_m - hprev[k - k0]));
            }
            hsum += fabs(o.h_min_m);
            hprev[k - k0] = o.h_min_m;
        }
        if (cyc > 0) {
            res->spinup_change[ring] = dmax / fmax(hsum / (double)(k1 - k0), 1e-300);
            if (res->spinup_change[ring] < opt->periodic_tol) {
                break;
            }
        }
    }
    memcpy(pprev, rs_ringdyn_p_asp(r), ncell * sizeof(double));
    /* the log from the start cycle's first sample; the first step comes from the spin-up's end */
    c = c0;
    last = k1 - 1; /* spin-up's last sample, one cycle earlier */
    for (k = k0; k < log->n; ++k) {
        rs_ringdyn_in_t in;
        rs_ringdyn_out_t o;
        double dth, dt;
        int failed;
        while (k >= log->cycle_start[c + 1]) {
            ++c;
        }
        if (!v->use[k]) {
            res->rec[ring][k] = res->rec[ring][k > 0 ? k - 1 : 0];
            res->rec[ring][k].used = 0;
            continue;
        }
        if (k == k0) {
            dth = log->crank_deg[k] + 720.0 - log->crank_deg[last];
            dt = dth / (6.0 * 0.5 * (log->speed_rpm[k] + log->speed_rpm[last]));
        } else {
            dth = v->th[k] - v->th[last];
            dt = log->time_s[k] - log->time_s[last];
        }
        ring_in(cfg, opt, res->liner_t != NULL ? &res->liner_t[c] : NULL, ring, log->crank_deg[k], log->speed_rpm[k],
                v->p[k], &res->p_ch_pa[k * (size_t)nch], dt, &in);
        failed = rs_ringdyn_step(r, &in, &o) != 0;
        rs_ringdyn_commit(r);
        rec_of(&o, failed, &res->rec[ring][k]);
        res->cyc[c].failed[ring] += failed;
        if (dth <= 180.0) {
            rs_err_t e2;
            /* the sweep's own angles: only the piston travel between them matters */
            if (rs_wear_add_step(w, cfg, ring, pprev, rs_ringdyn_p_asp(r), log->crank_deg[k] - dth, log->crank_deg[k],
                                 cfg->wear_kappa, &e2) != RS_OK) {
                bad = 1;
            }
        }
        memcpy(pprev, rs_ringdyn_p_asp(r), ncell * sizeof(double));
        last = k;
        if (k + 1 == log->cycle_start[c + 1]) {
            /* the cycle's end: its liner wear into the result (the threads add ring by ring) */
            int iz;
            for (iz = 0; iz < res->nz && iz < w->nz; ++iz) {
                const double d = w->liner_wear_m[ring][iz];
#ifdef _OPENMP
#pragma omp atomic
#endif
                res->liner_wear_m[c * (size_t)res->nz + (size_t)iz] += d;
            }
            memset(w->liner_wear_m[ring], 0, (size_t)w->nz * (size_t)w->nt * sizeof(double));
            res->cyc[c].ring_wear_m[ring] = (w->ring_volume_m3[ring] - vol_prev) / face_area;
            vol_prev = w->ring_volume_m3[ring];
        }
        if (opt->progress.fn != NULL && ring == 0 && (k - k0) % 720 == 0) {
            rs_progress_ev_t ev;
            ev.frac = (double)(k - k0) / (double)(log->n - k0);
            ev.ring = ring;
            ev.cycle = (int)c;
            ev.change = 0.0;
#ifdef _OPENMP
#pragma omp critical(rs_trans_progress)
#endif
            opt->progress.fn(opt->progress.ctx, &ev);
        }
    }
    rs_ringdyn_free(r);
    rs_wear_free(w);
    free(hprev);
    free(pprev);
    return bad ? -2 : 0;
}

rs_status_t rs_trans_run(const rs_config_t *cfg, const rs_log_t *log, size_t start_cycle,
                         const rs_gas_result_t *gas, const rs_cycle_opt_t *opt, const rs_cycle_geo_t *geo,
                         double wear_dz_m, rs_trans_res_t *res, rs_err_t *err)
{
    const int nr = cfg->rings;
    ref_view_t v;
    struct timespec t0, t1;
    size_t k0, c;
    int ring, fail = 0;
    rs_status_t st;
    memset(res, 0, sizeof *res);
    memset(&v, 0, sizeof v);
    if (start_cycle >= log->n_cycles || gas->n_ch != nr - 1 || opt->nx < 2 || opt->ny < 1 || opt->cycles < 1 ||
        !(wear_dz_m > 0.0) || !(opt->fill_in > 0.0 && opt->fill_in <= 1.0)) {
        return rs_fail(err, RS_E_ARG, "transient: bad arguments (start cycle, chambers, mesh, wear bins)");
    }
    clock_gettime(CLOCK_MONOTONIC, &t0);
    k0 = log->cycle_start[start_cycle];
    res->rings = nr;
    res->n = log->n;
    res->n_cycles = log->n_cycles;
    res->start_cycle = start_cycle;
    res->dz_m = wear_dz_m;
    res->cyc = calloc(log->n_cycles, sizeof(rs_trans_cycle_t));
    res->p_ch_pa = calloc(log->n * (size_t)(nr > 1 ? nr - 1 : 1), sizeof(double));
    for (ring = 0; ring < nr; ++ring) {
        res->rec[ring] = calloc(log->n, sizeof(rs_trans_rec_t));
        if (res->rec[ring] == NULL) {
            rs_trans_res_free(res);
            return rs_fail(err, RS_E_MEM, "transient: out of memory");
        }
    }
    if (res->cyc == NULL || res->p_ch_pa == NULL) {
        rs_trans_res_free(res);
        return rs_fail(err, RS_E_MEM, "transient: out of memory");
    }
    for (c = 0; c < log->n_cycles; ++c) {
        size_t k;
        res->cyc[c].first = log->cycle_start[c];
        res->cyc[c].end = log->cycle_start[c + 1];
        res->cyc[c].complete = c >= start_cycle && cycle_usable(log, c);
        for (k = log->cycle_start[c] + 1; k < log->cycle_start[c + 1] && res->cyc[c].complete; ++k) {
            res->cyc[c].complete = log->crank_deg[k] - log->crank_deg[k - 1] <= RS_TRANS_MAX_STEP_DEG;
        }
        if (res->cyc[c].complete) {
            const size_t a = log->cycle_start[c], b = log->cycle_start[c + 1] - 1;
            res->cyc[c].complete = log->crank_deg[a] + 720.0 - log->crank_deg[b] <= RS_TRANS_MAX_STEP_DEG + 1e-9 &&
                                   log->crank_deg[a] <= RS_TRANS_MAX_STEP_DEG;
        }
    }
    if ((st = view_build(log, k0, res, &v, err)) != RS_OK ||
        (st = gas_through(cfg, log, k0, gas, &v, res, err)) != RS_OK ||
        (opt->liner_model && (st = liner_profiles(cfg, log, start_cycle, &v, res, err)) != RS_OK)) {
        view_free(&v);
        rs_trans_res_free(res);
        return st;
    }
    {
        /* the liner bins of rs_wear_init (the mesh does not enter the bin count) */
        rs_cycle_res_t shell;
        double xf = 0.0, dyf = 1.0;
        rs_wear_t w0;
        memset(&shell, 0, sizeof shell);
        shell.rings = nr;
        shell.nx = 1;
        shell.ny = 1;
        shell.x_frac = &xf;
        shell.dy_frac = &dyf;
        if ((st = rs_wear_init(&w0, cfg, &shell, wear_dz_m, 1, err)) != RS_OK) {
            view_free(&v);
            rs_trans_res_free(res);
            return st;
        }
        res->nz = w0.nz;
        rs_wear_free(&w0);
    }
    res->liner_wear_m = calloc(log->n_cycles * (size_t)res->nz, sizeof(double));
    if (res->liner_wear_m == NULL) {
        fail = 1;
    }
    if (!fail) {
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : fail)
#endif
        for (ring = 0; ring < nr; ++ring) {
            fail += ring_through(cfg, log, start_cycle, gas, opt, geo, &v, ring, wear_dz_m, res) != 0;
        }
    }
    view_free(&v);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    res->run_time_s = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    if (fail) {
        rs_trans_res_free(res);
        return rs_fail(err, RS_E_MEM, "transient: could not set up or run %d ring solver(s)", fail);
    }
    return RS_OK;
}

void rs_trans_res_free(rs_trans_res_t *res)
{
    int r;
    for (r = 0; r < RS_MAX_RINGS; ++r) {
        free(res->rec[r]);
    }
    free(res->p_ch_pa);
    free(res->cyc);
    free(res->liner_wear_m);
    free(res->liner_t);
    memset(res, 0, sizeof *res);
}
