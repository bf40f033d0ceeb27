/* ringsim film: one ring face at one instant.  See rs_verbs.h, rs_film.h and rs_profile.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_cli.h"
#include "rs_config.h"
#include "rs_elastic.h"
#include "rs_film.h"
#include "rs_json.h"
#include "rs_profile.h"
#include "rs_verbs.h"
#include "rw_gt.h"
#include "rw_lube.h"

#define PROG "ringsim film"

static const char *const g_help =
    "usage: ringsim film --h0-m H0 (--width-m B [--crown-m C] | --profile-file F | --engine FILE\n"
    "                    --ring N) [options]\n"
    "\n"
    "Solve the average Reynolds film of one ring face at one instant with a prescribed\n"
    "minimum film h0 (rs_film.h, rs_profile.h) and print one JSON object on stdout.\n"
    "\n"
    "Face (x across the face, -B/2..B/2, + down the bore; h_geo shifted to min 0):\n"
    "  --width-m B          face width [m] (default: the ring's axial_height_m)\n"
    "  --crown-m C          barrel h = C (2 (x - xc)/B)^2 [m] (default 0: flat)\n"
    "  --crown-offset-m XC  crown position xc [m] (default 0)\n"
    "  --edge-drop-m D --edge-length-m L   parabolic relief D (s/L)^2 at both edges [m]\n"
    "  --edge-radius-m R [--edge-length-m L]  circular edge radius at both edges [m]\n"
    "                       (a perfectly flat face carries load only by squeeze)\n"
    "  --profile-file F     measured CSV 'x_m,dh_m' (PCHIP; must cover the face, no\n"
    "                       extrapolation); without --width-m the face is its range\n"
    "  --profile-x0-m X0    position of the face centre in the file's x [m] (default 0)\n"
    "  --engine FILE --ring N   take face (barrel, flat + edge relief or measured),\n"
    "                       materials, roughness and oil from ring N of the engine\n"
    "                       file; explicit options override\n"
    "Operating point (absolute pressures):\n"
    "  --speed-mps U        liner velocity relative to the ring, +x [m/s] (default 0)\n"
    "  --h0-m H0            minimum nominal film of the rigid face [m] (required)\n"
    "  --dh0dt-mps V        squeeze velocity dh0/dt [m/s] (default 0; < 0 approaching)\n"
    "  --p-in-pa P          gas pressure at the upstream edge (x = -B/2 for U >= 0,\n"
    "                       +B/2 for U < 0) [Pa] (default 0)\n"
    "  --p-out-pa P         gas pressure at the downstream edge [Pa] (default 0)\n"
    "  --p-cav-pa P         cavitation pressure [Pa] (default 0, <= p-in, p-out)\n"
    "  --cavitation M       reynolds (default) or jfo (mass-conserving)\n"
    "  --fill-in F          jfo: oil fill fraction entering upstream, (0, 1] (default 1)\n"
    "Physics:\n"
    "  --isoviscous         constant viscosity (else Roelands / Dowson-Higginson)\n"
    "  --viscosity-pas MU   viscosity at ambient pressure and the film temperature\n"
    "                       [Pa s] (default: the oil's Roelands value at --temp-k)\n"
    "  --temp-k T           film temperature [K] (default: the oil's t0_k)\n"
    "  --smooth             flow and shear factors off (smooth surfaces)\n"
    "  --sigma-ring-m S, --sigma-liner-m S   rms roughness [m] (study: 0.4e-6, 1.8e-6)\n"
    "  --gamma G            Patir-Cheng Peklenik number (default [contact] pc_gamma or 1)\n"
    "  --rigid              no elastic deformation (default: elastic, rs_elastic DC-FFT)\n"
    "  --e-star-pa E        composite modulus E* [Pa]; else from\n"
    "  --e-ring-pa E --nu-ring NU --e-liner-pa E --nu-liner NU   (study ring 1 and liner)\n"
    "  --relax R            EHL pressure under-relaxation (0, 1] (default 0.5)\n"
    "  --max-iter N         outer iteration cap (default 200)\n"
    "Mesh:\n"
    "  --nx N               cells across the face (default 200)\n"
    "  --ny N               cells around the ring (default 1: infinitely long; uniform)\n"
    "  --length-m L         circumferential length [m] (ny = 1: results per L, default\n"
    "                       1; elastic: the strip length); ny > 1: --length-m, or the\n"
    "                       bore: L = pi D - g with\n"
    "  --bore-m D --gap-m G --gap-angle-deg A   bore diameter, ring gap, gap angle\n"
    "  --bore-orders K:AMP:PHASE[,...]   bore radius a cos(K (theta - phase)) [-, m, deg]\n"
    "  --tip-lift-m T --tip-length-m LT  film change at the ring tips [m]\n"
    "Output:\n"
    "  --fields             add the fields x_m, y_m, p_pa, h_m, v_m, theta (x fastest)\n"
    "JSON keys: load_n_per_m, force_n, p_max_pa, x_p_max_m, friction_n_per_m (shear\n"
    "force on the liner against its motion), h_min_m, x_rupture_m (null if none),\n"
    "x_reform_m, flow_in_m2ps, n_cav, v_max_m, v_at_p_max_m, iterations, converged,\n"
    "run_time_s and 'inputs' (every resolved input).  Exit status 1 when the solve did\n"
    "not converge (the JSON is still printed).\n"
    "\n" RS_CLI_HELP_EXIT;

/* Study defaults when no --engine is given: host_sim/engines/study_5ring.ini
 * [oil], [liner], [contact] and [ring.1] (tests/sh/test_ringsim_film.sh checks
 * that both give the same result). */
#define FILM_OIL_RHO0 925.0
#define FILM_OIL_MU0 0.13829
#define FILM_OIL_T0 313.15
#define FILM_OIL_MU_R 6.315e-5
#define FILM_OIL_P_R 1.96e8
#define FILM_OIL_T_R 138.0
#define FILM_OIL_Z 0.6
#define FILM_OIL_S0 1.26
#define FILM_OIL_CA 0.6e-9
#define FILM_OIL_CB 1.7e-9
#define FILM_OIL_DT (-0.0007)
#define FILM_E_RING 206e9
#define FILM_NU_RING 0.3
#define FILM_E_LINER 175e9
#define FILM_NU_LINER 0.27
#define FILM_SIGMA_RING 0.4e-6
#define FILM_SIGMA_LINER 1.8e-6
#define FILM_GAMMA 1.0

/* a number option not given (the parser never stores NaN) */
#define GIVEN(x) (!isnan(x))

/* The command line as given: numbers NAN, strings NULL when absent. */
typedef struct {
    const char *engine, *pfile, *orders;
    int ring, nx, ny, max_iter, cav_jfo, rigid, smooth, iso, fields;
    double width, crown, coff, edrop, elen, erad, px0, u, h0, v, mu, t, pin, pout, pcav, fill;
    double estar, ering, nuring, eliner, nuliner, sring, sliner, gamma, relax, len;
    double bore, gap, gapang, tip, tiplen;
} film_args_t;

/* All values of one film run, resolved from options, engine and defaults. */
typedef struct {
    const char *engine, *profile_file;
    int ring; /* 1-based, 0: none */
    rs_profile_t prof;
    rs_bore_t bore;
    int have_bore;
    rs_film_op_t op;
    rw_roelands_f64_t roel;
    rw_dh_f64_t dh;
    double p_in, p_out, u, mu_report, e_star, e_ring, nu_ring, e_liner, nu_liner;
    double sigma_ring, sigma_liner, length_m;
    int rigid, nx, ny, fields;
} film_run_t;

/* elastic callback: rs_film is x-fastest [j nx + i], rs_elastic y-contiguous [i ny + j] */
typedef struct {
    rs_elastic_plan_t plan;
    rs_elastic_work_t work;
    double *pt;
    double *vt;
    int nx, ny;
    rs_status_t status;
} film_elastic_t;

/* ---- parse ------------------------------------------------------------- */

static int usage_combinations(const film_args_t *a)
{
    const int bore_opts = GIVEN(a->bore) || GIVEN(a->gap) || GIVEN(a->gapang) || a->orders != NULL ||
                          GIVEN(a->tip) || GIVEN(a->tiplen);
    if (!GIVEN(a->h0)) {
        return rs_cli_usage(PROG, "missing --h0-m H0");
    }
    if (a->ring > 0 && a->engine == NULL) {
        return rs_cli_usage(PROG, "--ring needs --engine FILE");
    }
    if (a->pfile != NULL && (GIVEN(a->crown) || GIVEN(a->coff) || GIVEN(a->edrop) || GIVEN(a->elen) || GIVEN(a->erad))) {
        return rs_cli_usage(PROG, "--profile-file excludes --crown-m, --crown-offset-m and the --edge-* options");
    }
    if (a->pfile == NULL && GIVEN(a->px0)) {
        return rs_cli_usage(PROG, "--profile-x0-m needs --profile-file");
    }
    if (a->pfile == NULL && !GIVEN(a->width) && a->ring == 0) {
        return rs_cli_usage(PROG, "missing the face: --width-m B, --profile-file F or --engine FILE --ring N");
    }
    if (GIVEN(a->edrop) && GIVEN(a->erad)) {
        return rs_cli_usage(PROG, "--edge-drop-m and --edge-radius-m exclude each other");
    }
    if (GIVEN(a->edrop) != GIVEN(a->elen) && !GIVEN(a->erad)) {
        return rs_cli_usage(PROG, "--edge-drop-m and --edge-length-m go together");
    }
    if (GIVEN(a->estar) && (GIVEN(a->ering) || GIVEN(a->nuring) || GIVEN(a->eliner) || GIVEN(a->nuliner))) {
        return rs_cli_usage(PROG, "--e-star-pa excludes --e-ring-pa, --nu-ring, --e-liner-pa, --nu-liner");
    }
    if (GIVEN(a->fill) && !a->cav_jfo) {
        return rs_cli_usage(PROG, "--fill-in needs --cavitation jfo");
    }
    if ((double)a->nx * (double)a->ny > 4e6) {
        return rs_cli_usage(PROG, "--nx * --ny = %.0f cells: expected at most 4e6", (double)a->nx * (double)a->ny);
    }
    if (a->ny == 1 && bore_opts) {
        return rs_cli_usage(PROG, "the bore options (--bore-m, --gap-m, --gap-angle-deg, --bore-orders, --tip-*) "
                                  "need --ny > 1");
    }
    if (a->ny > 1 && GIVEN(a->len) && bore_opts) {
        return rs_cli_usage(PROG, "--length-m excludes the bore options (the bore gives L = pi D - g)");
    }
    return RS_CLI_GO;
}

static int parse(int argc, char **argv, film_args_t *a)
{
    rs_cli_opt_t opts[] = {
        RS_OPT_STR("--engine", &a->engine),
        RS_OPT_INT("--ring", &a->ring, 1, RS_MAX_RINGS),
        RS_OPT_DBLB("--width-m", &a->width, 0.0, 1.0, RS_CLI_LO_OPEN),
        RS_OPT_DBL("--crown-m", &a->crown, 0.0, 1.0),
        RS_OPT_DBL("--crown-offset-m", &a->coff, -1.0, 1.0),
        RS_OPT_DBL("--edge-drop-m", &a->edrop, 0.0, 1e-3),
        RS_OPT_DBLB("--edge-length-m", &a->elen, 0.0, 1.0, RS_CLI_LO_OPEN),
        RS_OPT_DBLB("--edge-radius-m", &a->erad, 0.0, 1.0, RS_CLI_LO_OPEN),
        RS_OPT_STR("--profile-file", &a->pfile),
        RS_OPT_DBL("--profile-x0-m", &a->px0, -1.0, 1.0),
        RS_OPT_DBL("--speed-mps", &a->u, -100.0, 100.0),
        RS_OPT_DBL("--h0-m", &a->h0, -1e-4, 1e-3),
        RS_OPT_DBL("--dh0dt-mps", &a->v, -10.0, 10.0),
        RS_OPT_DBLB("--viscosity-pas", &a->mu, 0.0, 100.0, RS_CLI_LO_OPEN),
        RS_OPT_DBL("--temp-k", &a->t, RW_LUBE_T_MIN_K, 600.0),
        RS_OPT_DBL("--p-in-pa", &a->pin, 0.0, 1e9),
        RS_OPT_DBL("--p-out-pa", &a->pout, 0.0, 1e9),
        RS_OPT_DBL("--p-cav-pa", &a->pcav, 0.0, 1e9),
        RS_OPT_CHOICE("--cavitation", &a->cav_jfo, "reynolds|jfo"),
        RS_OPT_DBLB("--fill-in", &a->fill, 0.0, 1.0, RS_CLI_LO_OPEN),
        RS_OPT_FLAG("--rigid", &a->rigid),
        RS_OPT_DBL("--e-star-pa", &a->estar, 1e8, 1e12),
        RS_OPT_DBL("--e-ring-pa", &a->ering, 1e9, 1e12),
        RS_OPT_DBLB("--nu-ring", &a->nuring, 0.0, 0.5, RS_CLI_HI_OPEN),
        RS_OPT_DBL("--e-liner-pa", &a->eliner, 1e9, 1e12),
        RS_OPT_DBLB("--nu-liner", &a->nuliner, 0.0, 0.5, RS_CLI_HI_OPEN),
        RS_OPT_FLAG("--smooth", &a->smooth),
        RS_OPT_DBLB("--sigma-ring-m", &a->sring, 0.0, 1e-4, RS_CLI_LO_OPEN),
        RS_OPT_DBLB("--sigma-liner-m", &a->sliner, 0.0, 1e-4, RS_CLI_LO_OPEN),
        RS_OPT_DBL("--gamma", &a->gamma, 1.0 / 9.0, 9.0),
        RS_OPT_FLAG("--isoviscous", &a->iso),
        RS_OPT_DBLB("--relax", &a->relax, 0.0, 1.0, RS_CLI_LO_OPEN),
        RS_OPT_INT("--max-iter", &a->max_iter, 1, 1000000),
        RS_OPT_INT("--nx", &a->nx, 2, 100000),
        RS_OPT_INT("--ny", &a->ny, 1, 100000),
        RS_OPT_DBLB("--length-m", &a->len, 0.0, 100.0, RS_CLI_LO_OPEN),
        RS_OPT_DBLB("--bore-m", &a->bore, 0.0, 10.0, RS_CLI_LO_OPEN),
        RS_OPT_DBL("--gap-m", &a->gap, 0.0, 1.0),
        RS_OPT_DBL("--gap-angle-deg", &a->gapang, -360.0, 360.0),
        RS_OPT_STR("--bore-orders", &a->orders),
        RS_OPT_DBL("--tip-lift-m", &a->tip, -1e-3, 1e-3),
        RS_OPT_DBL("--tip-length-m", &a->tiplen, 0.0, 10.0),
        RS_OPT_FLAG("--fields", &a->fields),
        RS_OPT_END};
    rs_cli_t cli = {PROG, g_help, NULL, 0, 0};
    double *const nums[] = {&a->width, &a->crown, &a->coff, &a->edrop, &a->elen, &a->erad, &a->px0, &a->u, &a->h0,
                            &a->v, &a->mu, &a->t, &a->pin, &a->pout, &a->pcav, &a->fill, &a->estar, &a->ering,
                            &a->nuring, &a->eliner, &a->nuliner, &a->sring, &a->sliner, &a->gamma, &a->relax,
                            &a->len, &a->bore, &a->gap, &a->gapang, &a->tip, &a->tiplen};
    size_t k;
    int r;
    memset(a, 0, sizeof *a);
    for (k = 0; k < sizeof nums / sizeof nums[0]; ++k) {
        *nums[k] = NAN;
    }
    a->nx = 200;
    a->ny = 1;
    if ((r = rs_cli_parse(&cli, opts, argc, argv)) != RS_CLI_GO) {
        return r;
    }
    return usage_combinations(a);
}

/* "K:AMP:PHASE[,K:AMP:PHASE...]" */
static int parse_orders(const char *s, rs_bore_order_t *o, int *n)
{
    const char *p = s;
    *n = 0;
    while (*p != '\0') {
        char *end = NULL;
        long k;
        double amp;
        double ph;
        k = strtol(p, &end, 10);
        if (end == p || *end != ':' || k < 1 || k > RS_BORE_MAX_ORDER) {
            break;
        }
        p = end + 1;
        amp = strtod(p, &end);
        if (end == p || *end != ':' || !(amp >= 0.0) || !(amp <= RS_PROFILE_MAX_DH_M)) {
            break;
        }
        p = end + 1;
        ph = strtod(p, &end);
        if (end == p || (*end != ',' && *end != '\0') || !isfinite(ph)) {
            break;
        }
        if (*n >= RS_BORE_MAX_ORDERS) {
            fprintf(stderr, PROG ": --bore-orders: at most %d orders, got '%s'\n", RS_BORE_MAX_ORDERS, s);
            return -1;
        }
        o[*n].order = (int)k;
        o[*n].amp_m = amp;
        o[*n].phase_deg = ph;
        ++*n;
        p = *end == ',' ? end + 1 : end;
        if (*end == '\0') {
            return 0;
        }
    }
    fprintf(stderr,
            PROG ": --bore-orders: expected K:AMP_M:PHASE_DEG[,...] with K in 1..%d and 0 <= AMP_M <= %g, got '%s'\n",
            RS_BORE_MAX_ORDER, RS_PROFILE_MAX_DH_M, s);
    return -1;
}

/* ---- resolve: options over engine over study defaults ------------------- */

static void resolve_oil(const film_args_t *a, const rs_config_t *eng, film_run_t *R)
{
    if (eng != NULL) {
        rs_config_oil(eng, &R->roel, &R->dh);
    } else {
        R->roel.mu0_pas = FILM_OIL_MU0;
        R->roel.t0_k = FILM_OIL_T0;
        R->roel.mu_r_pas = FILM_OIL_MU_R;
        R->roel.p_r_pa = FILM_OIL_P_R;
        R->roel.t_r_k = FILM_OIL_T_R;
        R->roel.z = FILM_OIL_Z;
        R->roel.s0 = FILM_OIL_S0;
        R->dh.rho0_kgpm3 = FILM_OIL_RHO0;
        R->dh.t0_k = FILM_OIL_T0;
        R->dh.c_a_ppa = FILM_OIL_CA;
        R->dh.c_b_ppa = FILM_OIL_CB;
        R->dh.d_t_pk = FILM_OIL_DT;
    }
    R->op.t_k = GIVEN(a->t) ? a->t : R->roel.t0_k;
    if (GIVEN(a->mu)) {
        /* the given viscosity at ambient pressure and this temperature */
        R->mu_report = a->mu;
        R->roel.mu0_pas = R->mu_report;
        R->roel.t0_k = R->op.t_k;
    } else {
        R->mu_report = rw_roelands_mu_pas_f64(&R->roel, 0.0, R->op.t_k);
    }
    R->op.isoviscous = a->iso;
    R->op.mu_pas = R->mu_report;
    R->op.rho_kgpm3 = rw_dh_rho_kgpm3_f64(&R->dh, 0.0, R->op.t_k);
    R->op.roelands = &R->roel;
    R->op.dh = &R->dh;
}

static void resolve_surfaces(const film_args_t *a, const rs_config_t *eng, const rs_ring_t *rg, film_run_t *R)
{
    R->sigma_ring = GIVEN(a->sring) ? a->sring : (rg != NULL ? rg->sigma_m : FILM_SIGMA_RING);
    R->sigma_liner = GIVEN(a->sliner) ? a->sliner : (eng != NULL ? eng->liner_sigma_m : FILM_SIGMA_LINER);
    R->op.gamma = GIVEN(a->gamma) ? a->gamma : (eng != NULL ? eng->pc_gamma : FILM_GAMMA);
    R->op.smooth = a->smooth;
    R->op.sigma_m = sqrt(R->sigma_ring * R->sigma_ring + R->sigma_liner * R->sigma_liner);
    R->op.vr_diff = (R->sigma_ring * R->sigma_ring - R->sigma_liner * R->sigma_liner) / (R->op.sigma_m * R->op.sigma_m);
    R->rigid = a->rigid;
    R->e_ring = GIVEN(a->ering) ? a->ering : (rg != NULL ? rg->e_pa : FILM_E_RING);
    R->nu_ring = GIVEN(a->nuring) ? a->nuring : (rg != NULL ? rg->nu : FILM_NU_RING);
    R->e_liner = GIVEN(a->eliner) ? a->eliner : (eng != NULL ? eng->liner_e_pa : FILM_E_LINER);
    R->nu_liner = GIVEN(a->nuliner) ? a->nuliner : (eng != NULL ? eng->liner_nu : FILM_NU_LINER);
    R->e_star = GIVEN(a->estar) ? a->estar : rw_e_star_pa_f64(R->e_ring, R->nu_ring, R->e_liner, R->nu_liner);
}

/* the face: measured table or analytic (barrel / flat + edges) */
static int resolve_face(const film_args_t *a, const rs_ring_t *rg, film_run_t *R)
{
    const char *pfile = a->pfile;
    rs_err_t err;
    rs_status_t st;
    if (pfile == NULL && rg != NULL && rg->face == RS_FACE_MEASURED && !GIVEN(a->crown) && !GIVEN(a->coff) &&
        !GIVEN(a->edrop) && !GIVEN(a->erad)) {
        pfile = rg->profile_file; /* the ring's measured face */
        R->profile_file = pfile;
    }
    if (pfile != NULL) {
        const double w = GIVEN(a->width) ? a->width : (rg != NULL ? rg->axial_height_m : 0.0);
        if ((st = rs_profile_table_load(&R->prof, pfile, w, GIVEN(a->px0) ? a->px0 : 0.0, &err)) != RS_OK) {
            return rs_cli_error("ringsim", st, &err);
        }
    } else {
        const int barrel = rg != NULL && rg->face == RS_FACE_BARREL;
        const double w = GIVEN(a->width) ? a->width : (rg != NULL ? rg->axial_height_m : 0.0);
        const double c = GIVEN(a->crown) ? a->crown : (barrel ? rg->crown_height_m : 0.0);
        const double xc = GIVEN(a->coff) ? a->coff : (barrel ? rg->crown_offset_m : 0.0);
        rs_edge_t e = {RS_EDGE_NONE, 0.0, 0.0, 0.0};
        if (rg != NULL && rg->edge_drop_m > 0.0 && rg->edge_length_m > 0.0) {
            e.kind = RS_EDGE_PARABOLIC;
            e.drop_m = rg->edge_drop_m;
            e.length_m = rg->edge_length_m;
        }
        if (GIVEN(a->edrop)) {
            e.kind = RS_EDGE_PARABOLIC;
            e.radius_m = 0.0;
            e.drop_m = a->edrop;
            e.length_m = a->elen;
        } else if (GIVEN(a->erad)) {
            e.kind = RS_EDGE_CIRCULAR;
            e.drop_m = 0.0;
            e.length_m = GIVEN(a->elen) ? a->elen : 0.0;
            e.radius_m = a->erad;
        }
        if (rs_profile_analytic(&R->prof, w, c, xc, &e, &e, &err) != RS_OK) {
            fprintf(stderr, PROG ": face: %s\n", err.msg);
            return RS_EXIT_USAGE;
        }
    }
    return RS_CLI_GO;
}

/* circumferential extent: per metre (ny 1), --length-m, or the bore (pi D - g) */
static int resolve_bore(const film_args_t *a, const rs_config_t *eng, const rs_ring_t *rg, film_run_t *R)
{
    rs_bore_order_t o[RS_BORE_MAX_ORDERS];
    rs_err_t err;
    int no = 0;
    int k;
    double D;
    if (R->ny == 1 || GIVEN(a->len)) {
        R->length_m = GIVEN(a->len) ? a->len : 1.0;
        return RS_CLI_GO;
    }
    if (eng != NULL) {
        for (k = 0; k < RS_CFG_BORE_ORDERS; ++k) {
            if (eng->bore_amp_m[k] > 0.0) {
                o[no].order = k + RS_CFG_BORE_ORDER0;
                o[no].amp_m = eng->bore_amp_m[k];
                o[no].phase_deg = eng->bore_phase_deg[k];
                ++no;
            }
        }
    }
    if (a->orders != NULL && parse_orders(a->orders, o, &no) != 0) {
        return RS_EXIT_USAGE;
    }
    D = GIVEN(a->bore) ? a->bore : (eng != NULL ? eng->bore_m : 0.0);
    if (!(D > 0.0)) {
        return rs_cli_usage(PROG, "--ny > 1 needs --length-m L or a bore (--bore-m D or --engine FILE)");
    }
    if (rs_bore_init(&R->bore, D, GIVEN(a->gap) ? a->gap : (rg != NULL ? rg->gap_width_m : 0.0),
                     GIVEN(a->gapang) ? a->gapang : (rg != NULL ? rg->gap_angle_deg : 0.0), no, o,
                     GIVEN(a->tip) ? a->tip : (rg != NULL ? rg->tip_lift_m : 0.0),
                     GIVEN(a->tiplen) ? a->tiplen : (rg != NULL ? rg->tip_length_m : 0.0), &err) != RS_OK) {
        fprintf(stderr, PROG ": bore: %s\n", err.msg);
        return RS_EXIT_USAGE;
    }
    R->have_bore = 1;
    R->length_m = R->bore.length_m;
    return RS_CLI_GO;
}

static int resolve(const film_args_t *a, film_run_t *R)
{
    static rs_config_t cfg; /* large; one instance per process */
    const rs_config_t *eng = NULL;
    const rs_ring_t *rg = NULL;
    rs_err_t err;
    rs_status_t st;
    int r;
    memset(R, 0, sizeof *R);
    R->nx = a->nx;
    R->ny = a->ny;
    R->ring = a->ring;
    R->fields = a->fields;
    R->op.cav = a->cav_jfo ? RS_CAV_JFO : RS_CAV_REYNOLDS;
    R->op.fill_in = GIVEN(a->fill) ? a->fill : 1.0;
    R->op.max_iter = a->max_iter;
    R->op.h0_m = a->h0;
    R->u = GIVEN(a->u) ? a->u : 0.0;
    R->op.dh0dt_mps = GIVEN(a->v) ? a->v : 0.0;
    R->p_in = GIVEN(a->pin) ? a->pin : 0.0;
    R->p_out = GIVEN(a->pout) ? a->pout : 0.0;
    R->op.p_cav_pa = GIVEN(a->pcav) ? a->pcav : 0.0;
    R->op.relax = GIVEN(a->relax) ? a->relax : 0.0;
    if (!(R->op.p_cav_pa <= R->p_in) || !(R->op.p_cav_pa <= R->p_out)) {
        return rs_cli_usage(PROG, "--p-cav-pa %g: expected <= --p-in-pa %g and --p-out-pa %g", R->op.p_cav_pa,
                            R->p_in, R->p_out);
    }
    if (a->engine != NULL) {
        if ((st = rs_config_load(a->engine, &cfg, &err)) != RS_OK) {
            return rs_cli_error("ringsim", st, &err);
        }
        eng = &cfg;
        if (R->ring > 0) {
            if (R->ring > cfg.rings) {
                return rs_cli_usage(PROG, "--ring: expected 1..%d ([engine] rings), got %d", cfg.rings, R->ring);
            }
            rg = &cfg.ring[R->ring - 1];
        }
    }
    R->engine = a->engine;
    R->profile_file = a->pfile;
    resolve_oil(a, eng, R);
    resolve_surfaces(a, eng, rg, R);
    if (R->op.smooth && !(R->op.h0_m > 0.0)) {
        return rs_cli_usage(PROG, "--smooth needs --h0-m > 0 (got %g)", R->op.h0_m);
    }
    if ((r = resolve_face(a, rg, R)) != RS_CLI_GO) {
        return r;
    }
    if ((r = resolve_bore(a, eng, rg, R)) != RS_CLI_GO) {
        rs_profile_free(&R->prof);
        return r;
    }
    /* edges and motion: p-in is upstream for the sign of U */
    R->op.u_mps = R->u;
    R->op.p_left_pa = R->u >= 0.0 ? R->p_in : R->p_out;
    R->op.p_right_pa = R->u >= 0.0 ? R->p_out : R->p_in;
    return RS_CLI_GO;
}

/* ---- run ----------------------------------------------------------------- */

static void film_elastic_cb(const double *p_pa, double *v_m, void *ctx)
{
    film_elastic_t *e = (film_elastic_t *)ctx;
    const int nx = e->nx;
    const int ny = e->ny;
    int i;
    int j;
    rs_status_t st;
    for (j = 0; j < ny; ++j) {
        for (i = 0; i < nx; ++i) {
            e->pt[(size_t)i * (size_t)ny + (size_t)j] = p_pa[(size_t)j * (size_t)nx + (size_t)i];
        }
    }
    st = rs_elastic_deform(&e->plan, &e->work, e->pt, e->vt);
    if (st != RS_OK) {
        if (e->status == RS_OK) {
            e->status = st;
        }
        memset(v_m, 0, sizeof(double) * (size_t)nx * (size_t)ny);
        return;
    }
    for (j = 0; j < ny; ++j) {
        for (i = 0; i < nx; ++i) {
            v_m[(size_t)j * (size_t)nx + (size_t)i] = e->vt[(size_t)i * (size_t)ny + (size_t)j];
        }
    }
}

static void film_elastic_free(film_elastic_t *e)
{
    rs_elastic_work_free(&e->work);
    rs_elastic_plan_free(&e->plan);
    free(e->pt);
    free(e->vt);
    e->pt = NULL;
    e->vt = NULL;
}

/* one solve on R: RS_EXIT_OK, or RS_EXIT_FAIL after one line on stderr */
static int solve(film_run_t *R, rs_film_t *film, film_elastic_t *el, rs_film_res_t *res)
{
    rs_geo_t geo;
    geo.face = &R->prof;
    geo.bore = R->have_bore ? &R->bore : NULL;
    rs_film_set_geometry(film, rs_geo_h_m, &geo);
    if (!R->rigid) {
        const size_t n = (size_t)R->nx * (size_t)R->ny;
        el->nx = R->nx;
        el->ny = R->ny;
        el->status = RS_OK;
        el->pt = (double *)malloc(n * sizeof(double));
        el->vt = (double *)malloc(n * sizeof(double));
        if (el->pt == NULL || el->vt == NULL ||
            rs_elastic_plan_init(&el->plan, (size_t)R->nx, (size_t)R->ny, R->prof.width_m / R->nx, R->length_m / R->ny,
                                 R->e_star) != RS_OK ||
            rs_elastic_work_init(&el->work, &el->plan) != RS_OK) {
            fprintf(stderr, "ringsim: film: cannot set up the elastic deformation (out of memory)\n");
            return RS_EXIT_FAIL;
        }
        R->op.elastic = film_elastic_cb;
        R->op.elastic_ctx = el;
    }
    if (rs_film_solve(film, &R->op, res) != 0) {
        fprintf(stderr, "ringsim: film: singular film matrix (check h0 and the profile)\n");
        return RS_EXIT_FAIL;
    }
    if (!R->rigid && el->status != RS_OK) {
        fprintf(stderr, "ringsim: film: elastic deformation failed (non-finite pressure)\n");
        return RS_EXIT_FAIL;
    }
    return RS_EXIT_OK;
}

/* ---- emit ---------------------------------------------------------------- */

static void emit_edge(rs_json_t *j, const char *key, const rs_edge_t *e)
{
    static const char *const kinds[] = {"none", "parabolic", "circular"};
    rs_json_obj(j, key);
    rs_json_str(j, "kind", kinds[e->kind]);
    rs_json_num(j, "drop_m", RS_JSON_EXACT, e->drop_m);
    rs_json_num(j, "length_m", RS_JSON_EXACT, e->length_m);
    rs_json_num(j, "radius_m", RS_JSON_EXACT, e->radius_m);
    rs_json_obj_end(j);
}

static void emit_bore(rs_json_t *j, const film_run_t *R)
{
    int k;
    if (!R->have_bore) {
        rs_json_null(j, "bore");
        return;
    }
    rs_json_obj(j, "bore");
    rs_json_num(j, "bore_m", RS_JSON_EXACT, R->bore.bore_m);
    rs_json_num(j, "gap_m", RS_JSON_EXACT, R->bore.gap_m);
    rs_json_num(j, "gap_angle_deg", RS_JSON_EXACT, R->bore.gap_angle_deg);
    rs_json_num(j, "tip_lift_m", RS_JSON_EXACT, R->bore.tip_lift_m);
    rs_json_num(j, "tip_length_m", RS_JSON_EXACT, R->bore.tip_length_m);
    rs_json_arr(j, "orders");
    for (k = 0; k < R->bore.n_orders; ++k) {
        rs_json_obj(j, NULL);
        rs_json_int(j, "order", R->bore.orders[k].order);
        rs_json_num(j, "amp_m", RS_JSON_EXACT, R->bore.orders[k].amp_m);
        rs_json_num(j, "phase_deg", RS_JSON_EXACT, R->bore.orders[k].phase_deg);
        rs_json_obj_end(j);
    }
    rs_json_arr_end(j);
    rs_json_obj_end(j);
}

/* every resolved input */
static void emit_inputs(rs_json_t *j, const film_run_t *R)
{
    rs_json_obj(j, "inputs");
    rs_json_str(j, "engine", R->engine);
    if (R->ring > 0) {
        rs_json_int(j, "ring", R->ring);
    } else {
        rs_json_null(j, "ring");
    }
    rs_json_str(j, "profile",
                R->prof.kind == RS_PROFILE_TABLE ? "measured" : R->prof.crown_m > 0.0 ? "barrel" : "flat");
    rs_json_str(j, "profile_file", R->profile_file);
    rs_json_num(j, "width_m", RS_JSON_EXACT, R->prof.width_m);
    if (R->prof.kind == RS_PROFILE_ANALYTIC) {
        rs_json_num(j, "crown_m", RS_JSON_EXACT, R->prof.crown_m);
        rs_json_num(j, "crown_offset_m", RS_JSON_EXACT, R->prof.crown_x_m);
        emit_edge(j, "edge_top", &R->prof.edge_top);
        emit_edge(j, "edge_bottom", &R->prof.edge_bottom);
    } else {
        rs_json_int(j, "profile_points", (long)R->prof.n);
    }
    rs_json_num(j, "speed_mps", RS_JSON_EXACT, R->u);
    rs_json_num(j, "h0_m", RS_JSON_EXACT, R->op.h0_m);
    rs_json_num(j, "dh0dt_mps", RS_JSON_EXACT, R->op.dh0dt_mps);
    rs_json_num(j, "p_in_pa", RS_JSON_EXACT, R->p_in);
    rs_json_num(j, "p_out_pa", RS_JSON_EXACT, R->p_out);
    rs_json_num(j, "p_left_pa", RS_JSON_EXACT, R->op.p_left_pa);
    rs_json_num(j, "p_right_pa", RS_JSON_EXACT, R->op.p_right_pa);
    rs_json_num(j, "p_cav_pa", RS_JSON_EXACT, R->op.p_cav_pa);
    rs_json_str(j, "cavitation", R->op.cav == RS_CAV_JFO ? "jfo" : "reynolds");
    rs_json_num(j, "fill_in", RS_JSON_EXACT, R->op.cav == RS_CAV_JFO ? R->op.fill_in : 1.0);
    rs_json_bool(j, "isoviscous", R->op.isoviscous);
    rs_json_num(j, "viscosity_pas", RS_JSON_EXACT, R->mu_report);
    rs_json_num(j, "temp_k", RS_JSON_EXACT, R->op.t_k);
    rs_json_num(j, "density_kgpm3", RS_JSON_EXACT, R->op.rho_kgpm3);
    rs_json_bool(j, "smooth", R->op.smooth);
    rs_json_num(j, "sigma_ring_m", RS_JSON_EXACT, R->sigma_ring);
    rs_json_num(j, "sigma_liner_m", RS_JSON_EXACT, R->sigma_liner);
    rs_json_num(j, "sigma_m", RS_JSON_EXACT, R->op.sigma_m);
    rs_json_num(j, "gamma", RS_JSON_EXACT, R->op.gamma);
    rs_json_num(j, "vr_diff", RS_JSON_EXACT, R->op.vr_diff);
    rs_json_bool(j, "rigid", R->rigid);
    rs_json_num(j, "e_star_pa", RS_JSON_EXACT, R->e_star);
    rs_json_num(j, "relax", RS_JSON_EXACT, R->op.relax > 0.0 ? R->op.relax : 0.5);
    rs_json_int(j, "max_iter", R->op.max_iter > 0 ? R->op.max_iter : 200);
    rs_json_int(j, "nx", R->nx);
    rs_json_int(j, "ny", R->ny);
    rs_json_num(j, "length_m", RS_JSON_EXACT, R->length_m);
    emit_bore(j, R);
    rs_json_obj_end(j);
}

/* the fields x_m, y_m, p_pa, h_m, v_m, theta: 0, or -1 out of memory */
static int emit_fields(rs_json_t *j, const film_run_t *R, const rs_film_t *film)
{
    const size_t n = (size_t)R->nx * (size_t)R->ny;
    double *xs = (double *)malloc(sizeof(double) * (size_t)(R->nx + R->ny));
    int c;
    if (xs == NULL) {
        return -1;
    }
    for (c = 0; c < R->nx; ++c) {
        xs[c] = rs_film_xc(film, c);
    }
    for (c = 0; c < R->ny; ++c) {
        xs[R->nx + c] = rs_film_yc(film, c);
    }
    rs_json_obj(j, "fields");
    rs_json_nums(j, "x_m", RS_JSON_EXACT, xs, (size_t)R->nx);
    rs_json_nums(j, "y_m", RS_JSON_EXACT, xs + R->nx, (size_t)R->ny);
    rs_json_nums(j, "p_pa", RS_JSON_EXACT, rs_film_p(film), n);
    rs_json_nums(j, "h_m", RS_JSON_EXACT, rs_film_h(film), n);
    rs_json_nums(j, "v_m", RS_JSON_EXACT, rs_film_v(film), n);
    rs_json_nums(j, "theta", RS_JSON_EXACT, rs_film_theta(film), n);
    rs_json_obj_end(j);
    free(xs);
    return 0;
}

static int emit(const film_run_t *R, const rs_film_t *film, const rs_film_res_t *res, double run_s)
{
    const int n = R->nx * R->ny;
    const double *p = rs_film_p(film);
    const double *v = rs_film_v(film);
    rs_json_t j;
    int c;
    int imax = 0;
    double vmax = 0.0;
    for (c = 0; c < n; ++c) {
        if (p[c] > p[imax]) {
            imax = c;
        }
        vmax = fmax(vmax, fabs(v[c]));
    }
    rs_json_open(&j, stdout);
    rs_json_str(&j, "verb", "film");
    rs_json_bool(&j, "converged", res->converged);
    rs_json_int(&j, "iterations", res->iterations);
    rs_json_num(&j, "load_n_per_m", RS_JSON_EXACT, res->load_n_per_m);
    rs_json_num(&j, "force_n", RS_JSON_EXACT, res->force_n);
    rs_json_num(&j, "p_max_pa", RS_JSON_EXACT, res->p_max_pa);
    rs_json_num(&j, "x_p_max_m", RS_JSON_EXACT, rs_film_xc(film, imax % R->nx));
    rs_json_num(&j, "friction_n_per_m", RS_JSON_EXACT, res->friction_n_per_m);
    rs_json_num(&j, "friction_n", RS_JSON_EXACT, res->friction_n);
    rs_json_num(&j, "h_min_m", RS_JSON_EXACT, res->h_min_m);
    rs_json_num(&j, "x_rupture_m", RS_JSON_EXACT, res->x_rupture_m);
    rs_json_num(&j, "x_reform_m", RS_JSON_EXACT, res->x_reform_m);
    rs_json_num(&j, "flow_in_m2ps", RS_JSON_EXACT, res->flow_in_m2ps);
    rs_json_int(&j, "n_cav", res->n_cav);
    rs_json_num(&j, "v_max_m", RS_JSON_EXACT, vmax);
    rs_json_num(&j, "v_at_p_max_m", RS_JSON_EXACT, v[imax]);
    rs_json_num(&j, "run_time_s", RS_JSON_EXACT, run_s);
    emit_inputs(&j, R);
    if (R->fields && emit_fields(&j, R, film) != 0) {
        fprintf(stderr, "ringsim: film: out of memory for --fields\n");
        return RS_EXIT_FAIL;
    }
    rs_json_close(&j);
    if (fflush(stdout) != 0) {
        fprintf(stderr, "ringsim: film: write error on stdout\n");
        return RS_EXIT_IO;
    }
    if (!res->converged) {
        fprintf(stderr, "ringsim: film: not converged after %d iterations (try --relax, --max-iter)\n",
                res->iterations);
        return RS_EXIT_FAIL;
    }
    return RS_EXIT_OK;
}

int rs_film_main(int argc, char **argv)
{
    film_args_t a;
    film_run_t R;
    film_elastic_t el;
    rs_film_t *film;
    rs_film_res_t res;
    double t0 = rs_cli_now_s();
    int rc = parse(argc, argv, &a);
    if (rc != RS_CLI_GO || (rc = resolve(&a, &R)) != RS_CLI_GO) {
        return rc;
    }
    memset(&el, 0, sizeof el);
    film = rs_film_create(R.nx, R.ny, R.prof.width_m, R.length_m, 1.0);
    if (film == NULL) {
        fprintf(stderr, "ringsim: film: cannot create the solver (out of memory)\n");
        rs_profile_free(&R.prof);
        return RS_EXIT_FAIL;
    }
    rc = solve(&R, film, &el, &res);
    if (rc == RS_EXIT_OK) {
        rc = emit(&R, film, &res, rs_cli_now_s() - t0);
    }
    if (!R.rigid) {
        film_elastic_free(&el);
    }
    rs_film_free(film);
    rs_profile_free(&R.prof);
    return rc;
}
