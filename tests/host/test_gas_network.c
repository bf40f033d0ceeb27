/* Tests of host_sim/solver/cycle/rs_gas (ring-pack gas network) against independent numbers:
 * analytic blowdown, a separately solved steady series network, exact mass
 * balance, flow reversal, and the study's qualitative results.
 * Run: build/tests/test_gas_network (from the repository root; RW_SRCDIR
 * overrides the location of host_sim/engines). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rw_test.h"
#include "rs_config.h"
#include "rs_gas.h"
#include "rs_trace.h"

static void out(const char *s)
{
    fputs(s, stdout);
}

static double const_p(void *ctx, double th)
{
    (void)th;
    return *(const double *)ctx;
}

static double trace_p(void *ctx, double th)
{
    return rs_trace_p_pa((const rs_trace_t *)ctx, th);
}

/* One chamber, closed above, emptying into vacuum through a choked orifice. */
static void blowdown_net(rs_gas_net_t *net, int model, double *p_zero)
{
    memset(net, 0, sizeof *net);
    net->n_ch = 1;
    net->cd_area_m2[0] = 0.0;   /* closed to the cylinder */
    net->cd_area_m2[1] = 1e-6;  /* Cd*A */
    net->v_m3[0] = 1e-5;
    net->t_k[0] = 500.0;
    net->model = model;
    net->k = 1.3;
    net->r_jpkgk = 287.0;
    net->t_up_k = 500.0;
    net->p_down_pa = 0.0;       /* vacuum: choked throughout */
    net->t_down_k = 300.0;
    net->speed_rpm = 1000.0;    /* 6000 deg/s */
    net->rtol = 1e-8;
    net->atol_pa = 1e-3;
    net->h_max_deg = 5.0;
    net->p_up = const_p;
    net->p_up_ctx = p_zero;
}

/* adiabatic choked blowdown of one chamber: tau = V / (Cd A sqrt(k R T0)) ((k+1)/2)^((k+1)/(2(k-1))),
 * p/p0 = (1 + (k-1)/2 t/tau)^(-2k/(k-1)) (the choked orifice flow of Heywood, Internal Combustion
 * Engine Fundamentals, App. C, in a closed volume);
 * k = 1.3: ((2.3/2)^(2.3/0.6)) computed with libm here, independent of rw_gas. */
static double blowdown_tau_s(const rs_gas_net_t *net)
{
    double k = net->k;
    return net->v_m3[0] / (net->cd_area_m2[1] * sqrt(k * net->r_jpkgk * net->t_k[0])) *
           pow((k + 1.0) / 2.0, (k + 1.0) / (2.0 * (k - 1.0)));
}

static void test_blowdown_adiabatic(void)
{
    rs_gas_net_t net;
    rs_gas_state_t st;
    rs_err_t err;
    double zero = 0.0;
    double p0 = 2e6;
    double tau;
    double k = 1.3;
    int i;
    blowdown_net(&net, RS_CHAMBER_ADIABATIC, &zero);
    tau = blowdown_tau_s(&net);
    rs_gas_state_init(&net, &p0, 0.0, &st);
    for (i = 1; i <= 8; ++i) {
        double th = 90.0 * (double)i; /* up to 720 deg = 0.12 s ~ 3 tau */
        double t = th / (6.0 * net.speed_rpm);
        double want = p0 * pow(1.0 + 0.5 * (k - 1.0) * t / tau, -2.0 * k / (k - 1.0));
        double p;
        double tk;
        RW_CHECK(rs_gas_advance(&net, &st, th, &err) == RS_OK);
        rs_gas_state_pt(&net, &st, &p, &tk);
        RW_CHECK_NEAR(p, want, 0.0, 2e-5);
        /* isentropic: T/T0 = (p/p0)^((k-1)/k) */
        RW_CHECK_NEAR(tk, 500.0 * pow(p / p0, (k - 1.0) / k), 0.0, 2e-5);
    }
    rw_test_note("blowdown tau [s]", tau);
}

static void test_blowdown_isothermal(void)
{
    rs_gas_net_t net;
    rs_gas_state_t st;
    rs_err_t err;
    double zero = 0.0;
    double p0 = 2e6;
    double tau;
    int i;
    blowdown_net(&net, RS_CHAMBER_ISOTHERMAL, &zero);
    /* isothermal: dp/dt = -p / tau with the same tau (p = m R T / V) */
    tau = blowdown_tau_s(&net);
    rs_gas_state_init(&net, &p0, 0.0, &st);
    for (i = 1; i <= 8; ++i) {
        double th = 90.0 * (double)i;
        double t = th / (6.0 * net.speed_rpm);
        double p;
        RW_CHECK(rs_gas_advance(&net, &st, th, &err) == RS_OK);
        rs_gas_state_pt(&net, &st, &p, NULL);
        RW_CHECK_NEAR(p, p0 * exp(-t / tau), 0.0, 2e-5);
    }
}

/* Independent isentropic orifice law (libm), no linearised region. */
static double orifice(double cda, double pu, double tu, double pd, double k, double r)
{
    double rc = pow(2.0 / (k + 1.0), k / (k - 1.0));
    double x = pd / pu;
    double psi;
    if (x <= rc) {
        psi = sqrt(k) * pow(2.0 / (k + 1.0), (k + 1.0) / (2.0 * (k - 1.0)));
    } else {
        psi = sqrt(2.0 * k / (k - 1.0) * (pow(x, 2.0 / k) - pow(x, (k + 1.0) / k)));
    }
    return cda * pu * psi / sqrt(r * tu);
}

/* For a flow m, march up the series from the crankcase: solve each gap for its
 * upstream pressure by bisection (the flow rises strictly with the upstream
 * pressure, choked or not, so the answer is unique).  Returns the supply
 * pressure that drives m; p_out[0..ngap-2] receives the chamber pressures. */
static double march_up(const double *cda, const double *tn, double pdown, double m, int ngap,
                       double k, double r, double *p_out)
{
    double pd = pdown;
    int g;
    for (g = ngap - 1; g >= 0; --g) {
        double lo = pd;
        double hi = 1e9;
        int it;
        for (it = 0; it < 300; ++it) {
            double mid = 0.5 * (lo + hi);
            if (orifice(cda[g], mid, tn[g], pd, k, r) < m) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        pd = 0.5 * (lo + hi);
        if (g > 0) {
            p_out[g - 1] = pd;
        }
    }
    return pd;
}

static void test_series_steady_state(void)
{
    /* Table 1 areas times Cd = 0.65; chamber temperatures; constant 5 MPa supply */
    const double area[5] = {0.864e-6, 0.385e-6, 0.715e-6, 0.605e-6, 1.265e-6};
    const double tch[4] = {473.0, 443.0, 423.0, 403.0};
    double ps = 5e6;
    rs_gas_net_t net;
    rs_gas_result_t res;
    rs_err_t err;
    double cda[5];
    double tn[5]; /* upstream temperature of each gap (all flows downward) */
    double p_ind[4];
    double m_lo = 0.0;
    double m_hi;
    double m;
    int i;
    size_t last;
    memset(&net, 0, sizeof net);
    net.n_ch = 4;
    for (i = 0; i < 5; ++i) {
        cda[i] = 0.65 * area[i];
        net.cd_area_m2[i] = cda[i];
    }
    for (i = 0; i < 4; ++i) {
        net.v_m3[i] = 1e-5;
        net.t_k[i] = tch[i];
    }
    net.model = RS_CHAMBER_ISOTHERMAL;
    net.k = 1.3;
    net.r_jpkgk = 287.0;
    net.t_up_k = 523.0;
    net.p_down_pa = 1e5;
    net.t_down_k = 353.0;
    net.speed_rpm = 1050.0;
    net.rtol = 1e-8;
    net.atol_pa = 1e-3;
    net.h_max_deg = 2.0;
    net.p_up = const_p;
    net.p_up_ctx = &ps;
    tn[0] = net.t_up_k;
    for (i = 0; i < 4; ++i) {
        tn[i + 1] = tch[i];
    }
    /* independent solution: bisection on the common flow m until the supply
     * pressure needed for it equals ps */
    m_hi = orifice(cda[0], ps, tn[0], 0.0, 1.3, 287.0);
    for (i = 0; i < 200; ++i) {
        double mid = 0.5 * (m_lo + m_hi);
        if (march_up(cda, tn, net.p_down_pa, mid, 5, 1.3, 287.0, p_ind) > ps) {
            m_hi = mid;
        } else {
            m_lo = mid;
        }
    }
    m = 0.5 * (m_lo + m_hi);
    (void)march_up(cda, tn, net.p_down_pa, m, 5, 1.3, 287.0, p_ind);
    RW_CHECK(rs_gas_periodic(&net, 50, 1e-11, 1.0, NULL, NULL, &res, &err) == RS_OK);
    RW_CHECK(res.converged);
    last = res.n_rows - 1;
    for (i = 0; i < 5; ++i) {
        RW_CHECK_NEAR(res.mdot_kgps[last * 5 + (size_t)i], m, 0.0, 1e-6);
    }
    for (i = 0; i < 4; ++i) {
        RW_CHECK_NEAR(res.p_pa[last * 4 + (size_t)i], p_ind[i], 0.0, 1e-6);
    }
    rw_test_note("series steady flow [kg/s]", m);
    rw_test_note("series p1 [Pa]", p_ind[0]);
    rs_gas_result_free(&res);
}

static const char *srcdir(void)
{
    const char *s = getenv("RW_SRCDIR");
    return s != NULL ? s : ".";
}

static int load_study(rs_config_t *cfg)
{
    char path[1024];
    rs_err_t err;
    snprintf(path, sizeof path, "%s/host_sim/engines/study_5ring.ini", srcdir());
    if (rs_config_load(path, cfg, &err) != RS_OK) {
        printf("  %s\n", err.msg);
        return -1;
    }
    return 0;
}

/* Per chamber and overall: m_i(end) - m_i(start) = G_i - G_{i+1} over three
 * cycles of the study engine, both chamber models. */
static void check_balance(int model)
{
    rs_config_t cfg;
    rs_trace_t tr;
    rs_gas_net_t net;
    rs_gas_state_t st;
    rs_err_t err;
    double p0[RS_GAS_MAX_CH];
    double m0[RS_GAS_MAX_CH];
    double g0[RS_GAS_MAX_GAPS];
    double worst = 0.0;
    double total;
    int i;
    if (load_study(&cfg) != 0) {
        RW_CHECK(0);
        return;
    }
    cfg.chamber_model = model;
    RW_CHECK(rs_trace_synth(&cfg, 1.0, cfg.speed_rpm, 0.5, &tr, NULL, &err) == RS_OK);
    RW_CHECK(rs_gas_net_from_config(&cfg, &net, &err) == RS_OK);
    net.p_up = trace_p;
    net.p_up_ctx = &tr;
    for (i = 0; i < net.n_ch; ++i) {
        p0[i] = 2e5;
    }
    rs_gas_state_init(&net, p0, 0.0, &st);
    /* one cycle to get away from the initial state, then measure over two */
    RW_CHECK(rs_gas_advance(&net, &st, 720.0, &err) == RS_OK);
    memcpy(m0, st.y, sizeof m0);
    memcpy(g0, st.gap_kg, sizeof g0);
    for (i = 1; i <= 4; ++i) {
        RW_CHECK(rs_gas_advance(&net, &st, 720.0 + 360.0 * (double)i, &err) == RS_OK);
    }
    total = fabs(st.gap_kg[0] - g0[0]);
    RW_CHECK(total > 0.0);
    {
        double stored = 0.0;
        for (i = 0; i < net.n_ch; ++i) {
            double dm = st.y[i] - m0[i];
            double dg = (st.gap_kg[i] - g0[i]) - (st.gap_kg[i + 1] - g0[i + 1]);
            double e = fabs(dm - dg) / total;
            stored += dm;
            if (e > worst) {
                worst = e;
            }
        }
        {
            double e = fabs((st.gap_kg[0] - g0[0]) - (st.gap_kg[net.n_ch] - g0[net.n_ch]) - stored) /
                       total;
            if (e > worst) {
                worst = e;
            }
        }
    }
    RW_CHECK(worst < 1e-9);
    rw_test_note("worst relative mass imbalance", worst);
    rs_trace_free(&tr);
}

static void test_mass_conservation_isothermal(void)
{
    check_balance(RS_CHAMBER_ISOTHERMAL);
}

static void test_mass_conservation_adiabatic(void)
{
    check_balance(RS_CHAMBER_ADIABATIC);
}

/* A trace with a sharp pressure drop below the chamber pressure:
 * 6 MPa on 0..300 deg, ramp down to 0.15 MPa by 320, back up over 700..720. */
static const char *const g_drop_trace =
    "crank_deg,p_cyl_pa\n"
    "0,6e6\n300,6e6\n320,1.5e5\n700,1.5e5\n";

static void test_flow_reversal(void)
{
    rs_config_t cfg;
    rs_trace_t tr;
    rs_gas_net_t net;
    rs_gas_result_t res;
    rs_err_t err;
    size_t r;
    int n;
    int ng;
    int sign_ok = 1;
    int bounds_ok = 1;
    int changes = 0;
    double min_m1 = 0.0;
    double pmin;
    double pmax = 6e6;
    if (load_study(&cfg) != 0) {
        RW_CHECK(0);
        return;
    }
    RW_CHECK(rs_trace_parse("drop", g_drop_trace, &tr, &err) == RS_OK);
    RW_CHECK(rs_gas_net_from_config(&cfg, &net, &err) == RS_OK);
    net.p_up = trace_p;
    net.p_up_ctx = &tr;
    RW_CHECK(rs_gas_periodic(&net, 200, 1e-8, 0.5, NULL, NULL, &res, &err) == RS_OK);
    RW_CHECK(res.converged);
    n = res.n_ch;
    ng = n + 1;
    pmin = cfg.p_crankcase_pa < 1.5e5 ? cfg.p_crankcase_pa : 1.5e5;
    for (r = 0; r < res.n_rows; ++r) {
        int g;
        double m1 = res.mdot_kgps[r * (size_t)ng];
        double dp1 = res.p_cyl_pa[r] - res.p_pa[r * (size_t)n];
        if (m1 < min_m1) {
            min_m1 = m1;
        }
        for (g = 0; g < ng; ++g) {
            double pu = g == 0 ? res.p_cyl_pa[r] : res.p_pa[r * (size_t)n + (size_t)g - 1];
            double pd = g == n ? cfg.p_crankcase_pa : res.p_pa[r * (size_t)n + (size_t)g];
            double m = res.mdot_kgps[r * (size_t)ng + (size_t)g];
            if ((pu > pd && !(m > 0.0)) || (pu < pd && !(m < 0.0))) {
                sign_ok = 0;
            }
        }
        for (g = 0; g < n; ++g) {
            double p = res.p_pa[r * (size_t)n + (size_t)g];
            if (!(p >= pmin * (1.0 - 1e-9)) || !(p <= pmax * (1.0 + 1e-9))) {
                bounds_ok = 0;
            }
        }
        if (r > 0) {
            double m0 = res.mdot_kgps[(r - 1) * (size_t)ng];
            if ((m0 > 0.0) != (m1 > 0.0)) {
                ++changes;
            }
        }
        (void)dp1;
    }
    RW_CHECK(min_m1 < 0.0);     /* upward flow through gap 1 */
    RW_CHECK(sign_ok);          /* every gap flows from high to low pressure */
    RW_CHECK(bounds_ok);        /* pressures stay within the boundary pressures */
    RW_CHECK(changes <= 2);     /* one reversal each way: no chatter */
    rw_test_note("most negative gap-1 flow [kg/s]", min_m1);
    rs_gas_result_free(&res);
    rs_trace_free(&tr);
}

static void test_study_engine_qualitative(void)
{
    rs_config_t cfg;
    rs_trace_t tr;
    rs_gas_net_t net;
    rs_gas_result_t res;
    rs_err_t err;
    size_t r;
    size_t rpk = 0;
    int i;
    int n;
    if (load_study(&cfg) != 0) {
        RW_CHECK(0);
        return;
    }
    RW_CHECK(rs_trace_synth(&cfg, 1.0, cfg.speed_rpm, 0.5, &tr, NULL, &err) == RS_OK);
    RW_CHECK(rs_gas_net_from_config(&cfg, &net, &err) == RS_OK);
    net.p_up = trace_p;
    net.p_up_ctx = &tr;
    RW_CHECK(rs_gas_periodic(&net, cfg.max_cycles, cfg.periodic_tol, cfg.out_step_deg, NULL, NULL,
                             &res, &err) == RS_OK);
    RW_CHECK(res.converged);
    n = res.n_ch;
    RW_CHECK(n == 4);
    /* inter-ring pressures fall down the pack (study Fig. 9): peaks, and at peak p_cyl */
    for (i = 0; i + 1 < n; ++i) {
        RW_CHECK(res.peak_p_pa[i] > res.peak_p_pa[i + 1]);
    }
    RW_CHECK(res.peak_p_pa[n - 1] > cfg.p_crankcase_pa);
    for (r = 0; r < res.n_rows; ++r) {
        if (res.p_cyl_pa[r] > res.p_cyl_pa[rpk]) {
            rpk = r;
        }
    }
    RW_CHECK(res.p_cyl_pa[rpk] > res.p_pa[rpk * 4]);
    for (i = 0; i + 1 < n; ++i) {
        RW_CHECK(res.p_pa[rpk * 4 + (size_t)i] > res.p_pa[rpk * 4 + (size_t)i + 1]);
    }
    /* gap 1 carries the largest blowby (study Fig. 10): peak and downward mass */
    for (i = 1; i <= n; ++i) {
        RW_CHECK(res.peak_mdot_kgps[0] > res.peak_mdot_kgps[i]);
        RW_CHECK(res.gap_down_kg_cycle[0] > res.gap_down_kg_cycle[i]);
    }
    /* periodic steady state: the same net mass passes every gap per cycle */
    for (i = 1; i <= n; ++i) {
        RW_CHECK_NEAR(res.gap_kg_cycle[i], res.gap_kg_cycle[0], 0.0, 1e-5);
    }
    RW_CHECK(fabs(res.mass_residual_rel) < 1e-9);
    for (i = 0; i < n; ++i) {
        rw_test_note("peak p_i [Pa]", res.peak_p_pa[i]);
    }
    rw_test_note("blowby [kg/cycle]", res.gap_kg_cycle[n]);
    rw_test_note("cycles", (double)res.cycles);
    rs_gas_result_free(&res);
    rs_trace_free(&tr);
}

int main(void)
{
    rw_test_begin(out, "gas_network");
    RW_RUN(test_blowdown_adiabatic);
    RW_RUN(test_blowdown_isothermal);
    RW_RUN(test_series_steady_state);
    RW_RUN(test_mass_conservation_isothermal);
    RW_RUN(test_mass_conservation_adiabatic);
    RW_RUN(test_flow_reversal);
    RW_RUN(test_study_engine_qualitative);
    return rw_test_end();
}
