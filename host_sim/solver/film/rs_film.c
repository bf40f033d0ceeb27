/* Average-Reynolds film solver of one ring face.  See rs_film.h. */
#include "rs_film.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_config.h" /* RS_PI */
#include "rw_pc.h"


enum { FULL = 0, CAV = 1 };

struct rs_film {
    int nx, ny, n, xfast;
    double B, L, dx;
    double *yf, *yc, *dy;
    double *hg_c, *hg_fx, *hg_fy;     /* geometry at centres, x-faces, y-faces */
    double *p, *theta, *h, *v, *vnew; /* cell fields */
    double *rho, *rmu;                /* density, rho/mu at cells */
    double *content, *content_prev, *content_prev2; /* rho hT theta: now, n-1, n-2 */
    double *x, *pg;                   /* unknowns / rhs, gauge pressure */
    double *gx_k, *gx_a, *gy_k;       /* cached film-shape parts of the face coefficients */
    double *ht_c, *phic_c;            /* cached mean gap and contact factor at cells */
    unsigned char *state;
    int have_prev;
    rw_roelands_prep_f64_t prep; /* Roelands temperature factor of the current solve */
    double h0_last; /* h0 of the last solve */
    int ref_cell; /* cell whose deflection is the rigid-body reference (crown, middle row) */
    rs_band_t band;
};

#define IDX(f, i, j) ((j) * (f)->nx + (i))
#define FX(f, i, j) ((j) * ((f)->nx + 1) + (i))
#define FY(f, i, j) ((j) * (f)->nx + (i))

double rs_film_ht_m(double h_m, double sigma_m, double *dht_dh)
{
    /* Gaussian heights: hT = sigma [H Phi(H) + phi(H)] (Wu & Zheng 1989); dhT/dh = Phi(H) */
    const double H = h_m / sigma_m;
    const double Phi = 0.5 * erfc(-H / sqrt(2.0));
    const double phi = exp(-0.5 * H * H) / sqrt(2.0 * RS_PI);
    if (dht_dh != NULL) {
        *dht_dh = Phi;
    }
    return sigma_m * (H * Phi + phi);
}

static int unk(const rs_film_t *f, int i, int j)
{
    return f->xfast ? j * f->nx + i : i * f->ny + j;
}

rs_film_t *rs_film_create(int nx, int ny, double width_m, double length_m, double y_grading)
{
    rs_film_t *f;
    size_t n;
    int j, bw;
    if (nx < 2 || ny < 1 || !(width_m > 0.0) || !(length_m > 0.0) || !(y_grading >= 1.0)) {
        return NULL;
    }
    f = calloc(1, sizeof *f);
    if (f == NULL) {
        return NULL;
    }
    f->nx = nx;
    f->ny = ny;
    f->n = nx * ny;
    n = (size_t)f->n;
    f->B = width_m;
    f->L = length_m;
    f->dx = width_m / nx;
    f->xfast = (ny == 1 || nx <= ny);
    f->yf = calloc((size_t)ny + 1, sizeof(double));
    f->yc = calloc((size_t)ny, sizeof(double));
    f->dy = calloc((size_t)ny, sizeof(double));
    f->hg_c = calloc(n, sizeof(double));
    f->hg_fx = calloc((size_t)(nx + 1) * (size_t)ny, sizeof(double));
    f->hg_fy = calloc((size_t)nx * (size_t)(ny + 1), sizeof(double));
    f->p = calloc(n, sizeof(double));
    f->theta = calloc(n, sizeof(double));
    f->h = calloc(n, sizeof(double));
    f->v = calloc(n, sizeof(double));
    f->vnew = calloc(n, sizeof(double));
    f->rho = calloc(n, sizeof(double));
    f->rmu = calloc(n, sizeof(double));
    f->content = calloc(n, sizeof(double));
    f->content_prev = calloc(n, sizeof(double));
    f->content_prev2 = calloc(n, sizeof(double));
    f->x = calloc(n, sizeof(double));
    f->pg = calloc(n, sizeof(double));
    f->state = calloc(n, 1);
    f->gx_k = calloc((size_t)(nx + 1) * (size_t)ny, sizeof(double));
    f->gx_a = calloc((size_t)(nx + 1) * (size_t)ny, sizeof(double));
    f->gy_k = calloc((size_t)nx * (size_t)(ny + 1), sizeof(double));
    f->ht_c = calloc(n, sizeof(double));
    f->phic_c = calloc(n, sizeof(double));
    bw = (ny == 1) ? 1 : (f->xfast ? nx : ny);
    if (f->yf == NULL || f->yc == NULL || f->dy == NULL || f->hg_c == NULL || f->hg_fx == NULL ||
        f->hg_fy == NULL || f->p == NULL || f->theta == NULL || f->h == NULL || f->v == NULL ||
        f->vnew == NULL || f->rho == NULL || f->rmu == NULL || f->content == NULL ||
        f->content_prev == NULL || f->content_prev2 == NULL || f->x == NULL || f->pg == NULL || f->state == NULL ||
        f->gx_k == NULL || f->gx_a == NULL || f->gy_k == NULL || f->ht_c == NULL || f->phic_c == NULL ||
        rs_band_init(&f->band, f->n, bw, bw) != 0) {
        rs_film_free(f);
        return NULL;
    }
    /* y cells: geometric growth from both gap ends to the middle, the
     * middle cells y_grading times the end cells (the film's gap boundary
     * layer is ~B/pi wide, much narrower than the face length) */
    {
        const int nh = (ny + 1) / 2;
        const double q = (nh > 1) ? pow(y_grading, 1.0 / (double)(nh - 1)) : 1.0;
        double tot = 0.0;
        for (j = 0; j < ny; ++j) {
            const int k = (j < ny - 1 - j) ? j : ny - 1 - j; /* distance from the nearer end */
            f->dy[j] = pow(q, (double)k);
            tot += f->dy[j];
        }
        f->yf[0] = 0.0;
        for (j = 0; j < ny; ++j) {
            f->dy[j] *= length_m / tot;
            f->yf[j + 1] = f->yf[j] + f->dy[j];
            f->yc[j] = f->yf[j] + 0.5 * f->dy[j];
        }
    }
    rs_film_reset(f);
    return f;
}

void rs_film_free(rs_film_t *f)
{
    if (f == NULL) {
        return;
    }
    free(f->yf);
    free(f->yc);
    free(f->dy);
    free(f->hg_c);
    free(f->hg_fx);
    free(f->hg_fy);
    free(f->p);
    free(f->theta);
    free(f->h);
    free(f->v);
    free(f->vnew);
    free(f->rho);
    free(f->rmu);
    free(f->content);
    free(f->content_prev);
    free(f->content_prev2);
    free(f->x);
    free(f->pg);
    free(f->state);
    free(f->gx_k);
    free(f->gx_a);
    free(f->gy_k);
    free(f->ht_c);
    free(f->phic_c);
    rs_band_free(&f->band);
    free(f);
}

void rs_film_restart(rs_film_t *f)
{
    int c;
    for (c = 0; c < f->n; ++c) {
        f->p[c] = 0.0;
        f->theta[c] = 1.0;
        f->state[c] = FULL;
        f->v[c] = 0.0;
    }
}

void rs_film_reset(rs_film_t *f)
{
    rs_film_restart(f);
    f->have_prev = 0;
}

int rs_film_nx(const rs_film_t *f) { return f->nx; }
int rs_film_ny(const rs_film_t *f) { return f->ny; }
double rs_film_xc(const rs_film_t *f, int i) { return -0.5 * f->B + (i + 0.5) * f->dx; }
double rs_film_yc(const rs_film_t *f, int j) { return f->yc[j]; }
const double *rs_film_p(const rs_film_t *f) { return f->p; }
const double *rs_film_theta(const rs_film_t *f) { return f->theta; }
const double *rs_film_h(const rs_film_t *f) { return f->h; }
const double *rs_film_v(const rs_film_t *f) { return f->v; }

static double face_h_x(const rs_film_t *f, const rs_film_op_t *op, int i, int j);
double rs_film_h_xface(const rs_film_t *f, int i, int j)
{
    /* h at x-face i of row j with the h0 of the last solve */
    rs_film_op_t op;
    memset(&op, 0, sizeof op);
    op.h0_m = f->h0_last;
    return face_h_x(f, &op, i, j);
}

void rs_film_set_geometry(rs_film_t *f, rs_film_geo_fn fn, void *ctx)
{
    int i, j;
    for (j = 0; j < f->ny; ++j) {
        for (i = 0; i < f->nx; ++i) {
            f->hg_c[IDX(f, i, j)] = fn(rs_film_xc(f, i), f->yc[j], ctx);
        }
        for (i = 0; i <= f->nx; ++i) {
            f->hg_fx[FX(f, i, j)] = fn(-0.5 * f->B + i * f->dx, f->yc[j], ctx);
        }
    }
    for (j = 0; j <= f->ny; ++j) {
        for (i = 0; i < f->nx; ++i) {
            f->hg_fy[FY(f, i, j)] = fn(rs_film_xc(f, i), f->yf[j], ctx);
        }
    }
    f->ref_cell = IDX(f, 0, f->ny / 2);
    for (i = 0; i < f->nx; ++i) {
        if (f->hg_c[IDX(f, i, f->ny / 2)] < f->hg_c[f->ref_cell]) {
            f->ref_cell = IDX(f, i, f->ny / 2);
        }
    }
}

/* ---------------------------------------------------------------- physics at a point */

typedef struct {
    double k;    /* pressure-flow conductance phi rho h^3 / (12 mu) (times 1/mu via rmu) */
    double a;    /* Couette coefficient U/2 (rho hT - sigma (Vr1 - Vr2) rho Phi_s), Patir & Cheng (1978) */
} face_t;

static double film_floor(double h, const rs_film_op_t *op)
{
    /* the averaged equations need h > 0 for the smooth model; rough: hT > 0 anyway */
    const double hmin = op->smooth ? 1e-9 : -3.0 * op->sigma_m;
    return h > hmin ? h : hmin;
}

static face_t face_coef(double h, double rho, double rmu, int ydir, const rs_film_op_t *op)
{
    face_t fc;
    double ht, phip, phis = 0.0, hh;
    hh = film_floor(h, op);
    if (op->smooth) {
        ht = hh;
        phip = 1.0;
    } else {
        const double H = hh / op->sigma_m;
        ht = rs_film_ht_m(hh, op->sigma_m, NULL);
        phip = ydir ? rw_pc_phi_y_f64(H, op->gamma) : rw_pc_phi_x_f64(H, op->gamma);
        phis = rw_pc_phi_s_f64(H, op->gamma);
        if (hh < 0.5 * op->sigma_m) {
            hh = 0.5 * op->sigma_m; /* conductance of the clamped flow-factor range */
        }
    }
    fc.k = phip * rmu * hh * hh * hh / 12.0;
    fc.a = ydir ? 0.0 : 0.5 * op->u_mps * rho * (ht - (op->smooth ? 0.0 : op->sigma_m * op->vr_diff * phis));
    return fc;
}

/* Roelands temperature factor of the current solve (one film temperature) */
static void rheology_p(const rs_film_op_t *op, const rw_roelands_prep_f64_t *prep, double p, double *rho,
                       double *rmu)
{
    if (op->isoviscous) {
        *rho = op->rho_kgpm3 > 0.0 ? op->rho_kgpm3 : 1.0;
        *rmu = *rho / op->mu_pas;
    } else {
        /* gauge pressure relative to 1 atm for the lubricant laws */
        const double pg = p - 101325.0;
        *rho = rw_dh_rho_kgpm3_f64(op->dh, pg, op->t_k);
        *rmu = *rho / rw_roelands_mu_prep_pas_f64(op->roelands, prep, pg);
    }
}

#define rheology(op, p, rho, rmu) rheology_p((op), &f->prep, (p), (rho), (rmu))

/* affine value of p and theta of cell c in terms of its unknown x_c */
typedef struct {
    double pc, p0; /* p = pc * x + p0 */
    double tc, t0; /* theta = tc * x + t0 */
} aff_t;

static aff_t cell_aff(const rs_film_t *f, const rs_film_op_t *op, int c)
{
    aff_t a;
    if (f->state[c] == FULL) {
        a.pc = 1.0;
        a.p0 = 0.0;
        a.tc = 0.0;
        a.t0 = 1.0;
    } else {
        a.pc = 0.0;
        a.p0 = op->p_cav_pa;
        if (op->cav == RS_CAV_JFO) {
            a.tc = 1.0;
            a.t0 = 0.0;
        } else {
            a.tc = 0.0;
            a.t0 = 1.0;
        }
    }
    return a;
}

/* accumulate coef * x_col into row (or into rhs when col < 0) */
static void acc(rs_film_t *f, int row, int col, double coef, double cst, double *rhs)
{
    if (rhs == NULL) {
        return;
    }
    if (col >= 0 && coef != 0.0) {
        (void)rs_band_add(&f->band, row, col, coef);
    }
    rhs[row] -= cst;
}

static double gap_p(const rs_film_t *f, const rs_film_op_t *op, int i)
{
    const double s = (i + 0.5) / f->nx;
    return op->p_left_pa + (op->p_right_pa - op->p_left_pa) * s;
}

/* Compute h, rho, rho/mu at cells from the current p and v. */
static void update_cells(rs_film_t *f, const rs_film_op_t *op)
{
    double rho_cav, rmu_cav;
    int c;
    rheology(op, op->p_cav_pa, &rho_cav, &rmu_cav);
    for (c = 0; c < f->n; ++c) {
        f->h[c] = op->h0_m + f->hg_c[c] + f->v[c];
        if (f->state[c] == CAV) {
            f->rho[c] = rho_cav;
            f->rmu[c] = rmu_cav;
        } else {
            rheology(op, f->p[c], &f->rho[c], &f->rmu[c]);
        }
    }
}

static double face_h_x(const rs_film_t *f, const rs_film_op_t *op, int i, int j)
{
    /* i = face index 0..nx */
    double v;
    if (i == 0) {
        v = f->v[IDX(f, 0, j)];
    } else if (i == f->nx) {
        v = f->v[IDX(f, f->nx - 1, j)];
    } else {
        v = 0.5 * (f->v[IDX(f, i - 1, j)] + f->v[IDX(f, i, j)]);
    }
    return op->h0_m + f->hg_fx[FX(f, i, j)] + v;
}

static double face_h_y(const rs_film_t *f, const rs_film_op_t *op, int i, int j)
{
    double v;
    if (j == 0) {
        v = f->v[IDX(f, i, 0)];
    } else if (j == f->ny) {
        v = f->v[IDX(f, i, f->ny - 1)];
    } else {
        v = 0.5 * (f->v[IDX(f, i, j - 1)] + f->v[IDX(f, i, j)]);
    }
    return op->h0_m + f->hg_fy[FY(f, i, j)] + v;
}

/* Film-shape parts of the coefficients (flow factors, mean gap): constant
 * while h is; recomputed at the start of a solve and after each update of
 * the deformation.  face_coef(h, rho, rmu) = {k_geo * rmu, a_geo * rho}. */
static void geom_update(rs_film_t *f, const rs_film_op_t *op)
{
    int i, j;
    for (j = 0; j < f->ny; ++j) {
        for (i = 0; i <= f->nx; ++i) {
            const face_t fc = face_coef(face_h_x(f, op, i, j), 1.0, 1.0, 0, op);
            f->gx_k[FX(f, i, j)] = fc.k;
            f->gx_a[FX(f, i, j)] = fc.a;
        }
    }
    if (f->ny > 1) {
        for (j = 0; j <= f->ny; ++j) {
            for (i = 0; i < f->nx; ++i) {
                f->gy_k[FY(f, i, j)] = face_coef(face_h_y(f, op, i, j), 1.0, 1.0, 1, op).k;
            }
        }
    }
    for (i = 0; i < f->n; ++i) {
        const double hh = film_floor(op->h0_m + f->hg_c[i] + f->v[i], op);
        if (op->smooth) {
            f->ht_c[i] = hh;
            f->phic_c[i] = 1.0;
        } else {
            f->ht_c[i] = rs_film_ht_m(hh, op->sigma_m, &f->phic_c[i]);
        }
    }
}

/*
 * Assemble the mass balance of every cell (outflow - inflow + storage = 0)
 * for the current partition into the band matrix and rhs.  When resid is
 * non-NULL, instead evaluate the residual of each cell at the current p,
 * theta (no matrix).
 */
static void assemble(rs_film_t *f, const rs_film_op_t *op, double *rhs, double *resid)
{
    const int nx = f->nx, ny = f->ny;
    const double dx = f->dx;
    const int up_pos = op->u_mps >= 0.0;
    int i, j, c;
    if (resid != NULL) {
        memset(resid, 0, sizeof(double) * (size_t)f->n);
    } else if (rhs != NULL) {
        rs_band_zero(&f->band);
        memset(rhs, 0, sizeof(double) * (size_t)f->n);
    } else {
        return;
    }
    /* x faces */
    for (j = 0; j < ny; ++j) {
        const double dyj = f->dy[j];
        for (i = 0; i <= nx; ++i) {
            const int cw = (i > 0) ? IDX(f, i - 1, j) : -1;
            const int ce = (i < nx) ? IDX(f, i, j) : -1;
            double rho, rmu, dist;
            face_t fc;
            /* q = -k (p_e - p_w)/dist + a theta_up ; flux in +x, times dyj */
            double qp_w = 0, qp_e = 0, q0 = 0; /* q = qp_w*x_w + qp_e*x_e + q0 */
            aff_t aw, ae;
            if (cw >= 0 && ce >= 0) {
                rho = 0.5 * (f->rho[cw] + f->rho[ce]);
                rmu = 0.5 * (f->rmu[cw] + f->rmu[ce]);
                dist = dx;
            } else {
                double pb = (cw < 0) ? op->p_left_pa : op->p_right_pa;
                rheology(op, pb, &rho, &rmu);
                dist = 0.5 * dx;
            }
            fc.k = f->gx_k[FX(f, i, j)] * rmu;
            fc.a = f->gx_a[FX(f, i, j)] * rho;
            /* pressure part */
            if (cw >= 0) {
                aw = cell_aff(f, op, cw);
                qp_w += fc.k / dist * aw.pc;
                q0 += fc.k / dist * aw.p0;
            } else {
                q0 += fc.k / dist * op->p_left_pa;
            }
            if (ce >= 0) {
                ae = cell_aff(f, op, ce);
                qp_e += -fc.k / dist * ae.pc;
                q0 += -fc.k / dist * ae.p0;
            } else {
                q0 += -fc.k / dist * op->p_right_pa;
            }
            /* Couette part with the upwind fill fraction */
            if (up_pos) {
                if (cw >= 0) {
                    aw = cell_aff(f, op, cw);
                    qp_w += fc.a * aw.tc;
                    q0 += fc.a * aw.t0;
                } else {
                    q0 += fc.a * op->fill_in;
                }
            } else {
                if (ce >= 0) {
                    ae = cell_aff(f, op, ce);
                    qp_e += fc.a * ae.tc;
                    q0 += fc.a * ae.t0;
                } else {
                    q0 += fc.a * op->fill_in;
                }
            }
            if (resid != NULL) {
                double q = q0;
                if (cw >= 0) {
                    q += qp_w * ((f->state[cw] == FULL) ? f->p[cw] : f->theta[cw]);
                }
                if (ce >= 0) {
                    q += qp_e * ((f->state[ce] == FULL) ? f->p[ce] : f->theta[ce]);
                }
                if (cw >= 0) {
                    resid[cw] += q * dyj;
                }
                if (ce >= 0) {
                    resid[ce] -= q * dyj;
                }
                continue;
            }
            /* outflow of cw is +q dy; outflow of ce is -q dy */
            if (cw >= 0) {
                acc(f, unk(f, i - 1, j), unk(f, i - 1, j), qp_w * dyj, 0.0, rhs);
                if (ce >= 0) {
                    acc(f, unk(f, i - 1, j), unk(f, i, j), qp_e * dyj, 0.0, rhs);
                }
                acc(f, unk(f, i - 1, j), -1, 0.0, q0 * dyj, rhs);
            }
            if (ce >= 0) {
                acc(f, unk(f, i, j), unk(f, i, j), -qp_e * dyj, 0.0, rhs);
                if (cw >= 0) {
                    acc(f, unk(f, i, j), unk(f, i - 1, j), -qp_w * dyj, 0.0, rhs);
                }
                acc(f, unk(f, i, j), -1, 0.0, -q0 * dyj, rhs);
            }
        }
    }
    /* y faces (Poiseuille only) */
    if (ny > 1) {
        for (j = 0; j <= ny; ++j) {
            for (i = 0; i < nx; ++i) {
                const int cs = (j > 0) ? IDX(f, i, j - 1) : -1;
                const int cn = (j < ny) ? IDX(f, i, j) : -1;
                double rho, rmu, dist, qs = 0, qn = 0, q0 = 0;
                face_t fc;
                aff_t as, an;
                if (cs >= 0 && cn >= 0) {
                    rho = 0.5 * (f->rho[cs] + f->rho[cn]);
                    rmu = 0.5 * (f->rmu[cs] + f->rmu[cn]);
                    dist = f->yc[j] - f->yc[j - 1];
                } else {
                    rheology(op, gap_p(f, op, i), &rho, &rmu);
                    dist = 0.5 * f->dy[(cs < 0) ? 0 : ny - 1];
                }
                fc.k = f->gy_k[FY(f, i, j)] * rmu;
                fc.a = 0.0;
                if (cs >= 0) {
                    as = cell_aff(f, op, cs);
                    qs += fc.k / dist * as.pc;
                    q0 += fc.k / dist * as.p0;
                } else {
                    q0 += fc.k / dist * gap_p(f, op, i);
                }
                if (cn >= 0) {
                    an = cell_aff(f, op, cn);
                    qn += -fc.k / dist * an.pc;
                    q0 += -fc.k / dist * an.p0;
                } else {
                    q0 += -fc.k / dist * gap_p(f, op, i);
                }
                if (resid != NULL) {
                    double q = q0;
                    if (cs >= 0 && f->state[cs] == FULL) {
                        q += qs * f->p[cs];
                    }
                    if (cn >= 0 && f->state[cn] == FULL) {
                        q += qn * f->p[cn];
                    }
                    if (cs >= 0) {
                        resid[cs] += q * dx;
                    }
                    if (cn >= 0) {
                        resid[cn] -= q * dx;
                    }
                    continue;
                }
                if (cs >= 0) {
                    acc(f, unk(f, i, j - 1), unk(f, i, j - 1), qs * dx, 0.0, rhs);
                    if (cn >= 0) {
                        acc(f, unk(f, i, j - 1), unk(f, i, j), qn * dx, 0.0, rhs);
                    }
                    acc(f, unk(f, i, j - 1), -1, 0.0, q0 * dx, rhs);
                }
                if (cn >= 0) {
                    acc(f, unk(f, i, j), unk(f, i, j), -qn * dx, 0.0, rhs);
                    if (cs >= 0) {
                        acc(f, unk(f, i, j), unk(f, i, j - 1), -qs * dx, 0.0, rhs);
                    }
                    acc(f, unk(f, i, j), -1, 0.0, -q0 * dx, rhs);
                }
            }
        }
    }
    /* storage */
    for (j = 0; j < ny; ++j) {
        for (i = 0; i < nx; ++i) {
            const double area = dx * f->dy[j];
            const aff_t a = cell_aff(f, op, c = IDX(f, i, j));
            const double ht = f->ht_c[c], phic = f->phic_c[c];
            if (op->dt_s > 0.0) {
                /* BDF2: (3 c - 4 c_{n-1} + c_{n-2}) / (2 dt) once two levels are stored,
                 * backward Euler (c - c_{n-1}) / dt before and when op->bdf1 */
                const int bdf2 = f->have_prev >= 2 && !op->bdf1;
                const double k0 = bdf2 ? 1.5 : 1.0;
                const double s = k0 * f->rho[c] * ht / op->dt_s * area;
                const double old = f->have_prev == 0 ? f->rho[c] * ht
                                   : (bdf2 ? 2.0 * f->content_prev[c] - 0.5 * f->content_prev2[c] : f->content_prev[c]);
                if (resid != NULL) {
                    resid[c] += s * f->theta[c] - old / op->dt_s * area;
                } else {
                    acc(f, unk(f, i, j), unk(f, i, j), s * a.tc, s * a.t0 - old / op->dt_s * area, rhs);
                }
            } else {
                /* rho theta phi_c dh/dt with the rigid squeeze dh0/dt */
                const double s = f->rho[c] * phic * op->dh0dt_mps * area;
                if (resid != NULL) {
                    resid[c] += s * f->theta[c];
                } else {
                    acc(f, unk(f, i, j), unk(f, i, j), s * a.tc, s * a.t0, rhs);
                }
            }
        }
    }
}

/* Replace the rows of Reynolds-cavitated cells by x = p_cav (scaled). */
static void pin_reynolds_rows(rs_film_t *f, const rs_film_op_t *op, double *rhs)
{
    int i, j, k;
    const int ml = f->band.ml, mu = f->band.mu;
    for (j = 0; j < f->ny; ++j) {
        for (i = 0; i < f->nx; ++i) {
            const int c = IDX(f, i, j), r = unk(f, i, j);
            double scale = 0.0;
            if (f->state[c] != CAV) {
                continue;
            }
            for (k = r - ml; k <= r + mu; ++k) {
                if (k >= 0 && k < f->n) {
                    double *e = &f->band.abd[(size_t)(ml + mu + r - k) + (size_t)k * (size_t)f->band.ld];
                    scale += fabs(*e);
                    *e = 0.0;
                }
            }
            if (!(scale > 0.0)) {
                scale = 1.0;
            }
            (void)rs_band_add(&f->band, r, r, scale);
            rhs[r] = scale * op->p_cav_pa;
        }
    }
}

int rs_film_solve(rs_film_t *f, const rs_film_op_t *op_in, rs_film_res_t *res)
{
    rs_film_op_t op = *op_in;
    const int nonlinear = !op.isoviscous || op.elastic != NULL;
    const double relax = (op.relax > 0.0 && op.relax <= 1.0) ? op.relax : 0.5;
    const int max_iter = op.max_iter > 0 ? op.max_iter : 200;
    const double pscale = fmax(fmax(fabs(op.p_left_pa), fabs(op.p_right_pa)), 1e3);
    int it, c, i, j, converged = 0, changes = 0;
    double *rhs = f->x;
    if (!(op.fill_in > 0.0) || op.fill_in > 1.0) {
        op.fill_in = 1.0;
    }
    if (op.cav == RS_CAV_REYNOLDS) {
        op.fill_in = 1.0; /* the Reynolds model has no film content */
    }
    memset(res, 0, sizeof *res);
    f->h0_last = op.h0_m;
    if (!op.isoviscous) {
        rw_roelands_prep_f64(op.roelands, op.t_k, &f->prep);
    }
    geom_update(f, &op);
    for (it = 0; it < max_iter; ++it) {
        double dpmax = 0.0;
        update_cells(f, &op);
        assemble(f, &op, rhs, NULL);
        if (op.cav == RS_CAV_REYNOLDS) {
            pin_reynolds_rows(f, &op, rhs);
        }
        if (rs_band_factor(&f->band) != 0) {
            return -1;
        }
        rs_band_solve(&f->band, rhs);
        /* update the unknowns */
        for (j = 0; j < f->ny; ++j) {
            for (i = 0; i < f->nx; ++i) {
                const double xv = rhs[unk(f, i, j)];
                c = IDX(f, i, j);
                if (f->state[c] == FULL) {
                    const double pn = (nonlinear && op.elastic == NULL) ? f->p[c] + relax * (xv - f->p[c]) : xv;
                    dpmax = fmax(dpmax, fabs(pn - f->p[c]));
                    f->p[c] = pn;
                    f->theta[c] = 1.0;
                } else {
                    f->p[c] = op.p_cav_pa;
                    f->theta[c] = (op.cav == RS_CAV_JFO) ? xv : 1.0;
                }
            }
        }
        /* partition update */
        changes = 0;
        if (op.cav == RS_CAV_REYNOLDS) {
            double *r = f->pg;
            assemble(f, &op, NULL, r);
            for (c = 0; c < f->n; ++c) {
                if (f->state[c] == FULL && f->p[c] < op.p_cav_pa) {
                    f->state[c] = CAV;
                    f->p[c] = op.p_cav_pa;
                    ++changes;
                } else if (f->state[c] == CAV && r[c] < -1e-14 * fmax(1.0, fabs(r[c]))) {
                    /* net inflow into a cavitated cell: pressure must rise */
                    f->state[c] = FULL;
                    ++changes;
                }
            }
        } else {
            for (c = 0; c < f->n; ++c) {
                if (f->state[c] == FULL && f->p[c] < op.p_cav_pa) {
                    f->state[c] = CAV;
                    f->p[c] = op.p_cav_pa;
                    f->theta[c] = 1.0;
                    ++changes;
                } else if (f->state[c] == CAV && f->theta[c] > 1.0) {
                    f->state[c] = FULL;
                    f->theta[c] = 1.0;
                    ++changes;
                } else if (f->state[c] == CAV && f->theta[c] < 0.0) {
                    f->theta[c] = 0.0;
                }
            }
        }
        /* elastic deformation from the gauge pressure */
        if (op.elastic != NULL) {
            const double pref = fmin(op.p_left_pa, op.p_right_pa);
            double dvmax = 0.0, vmax = 0.0;
            for (c = 0; c < f->n; ++c) {
                f->pg[c] = fmax(f->p[c] - pref, 0.0);
            }
            op.elastic(f->pg, f->vnew, op.elastic_ctx);
            {
                /* the rigid-body part of the deflection is absorbed into h0
                 * (Eq. 7's adjustable h0): take v relative to the crown */
                const double vref = f->vnew[f->ref_cell];
                for (c = 0; c < f->n; ++c) {
                    f->vnew[c] -= vref;
                }
            }
            for (c = 0; c < f->n; ++c) {
                /* the EHL coupling is relaxed on the deflection */
                const double vn = f->v[c] + relax * (f->vnew[c] - f->v[c]);
                dvmax = fmax(dvmax, fabs(vn - f->v[c]));
                vmax = fmax(vmax, fabs(vn));
                f->v[c] = vn;
            }
            if (dvmax > 1e-4 * vmax + 1e-11) { /* 0.01 nm: negligible against films of ~1 um */
                dpmax = fmax(dpmax, 2e-9 * pscale); /* deformation not settled yet */
            }
            geom_update(f, &op);
        }
        res->iterations = it + 1;
        if (changes == 0 && (!nonlinear || dpmax <= 1e-8 * pscale)) {
            converged = 1;
            break;
        }
    }
    update_cells(f, &op);
    res->converged = converged;
    /* Reynolds: film content of cavitated cells by marching the Couette flux
     * downstream (for friction; the model itself ignores it) */
    if (op.cav == RS_CAV_REYNOLDS && op.u_mps != 0.0) {
        for (c = 0; c < f->n; ++c) {
            f->theta[c] = 1.0;
        }
        for (j = 0; j < f->ny; ++j) {
            for (i = 0; i < f->nx; ++i) {
                const int ii = (op.u_mps > 0.0) ? i : f->nx - 1 - i;
                const int cc = IDX(f, ii, j);
                const int iu = (op.u_mps > 0.0) ? ii - 1 : ii + 1;
                double qin, rho, rmu;
                face_t fo;
                if (f->state[cc] != CAV || iu < 0 || iu >= f->nx) {
                    continue;
                }
                /* flux entering across the upstream face: |a| theta_up + k (p_up - p)/dx */
                {
                    const int cu = IDX(f, iu, j);
                    const int fi = (op.u_mps > 0.0) ? ii : ii + 1;
                    face_t fu;
                    rho = 0.5 * (f->rho[cu] + f->rho[cc]);
                    rmu = 0.5 * (f->rmu[cu] + f->rmu[cc]);
                    fu = face_coef(face_h_x(f, &op, fi, j), rho, rmu, 0, &op);
                    qin = fabs(fu.a) * f->theta[cu] + fu.k * (f->p[cu] - f->p[cc]) / f->dx;
                }
                {
                    const int fo_i = (op.u_mps > 0.0) ? ii + 1 : ii;
                    fo = face_coef(face_h_x(f, &op, fo_i, j), f->rho[cc], f->rmu[cc], 0, &op);
                }
                f->theta[cc] = (fabs(fo.a) > 0.0) ? fmin(1.0, fmax(0.0, qin / fabs(fo.a))) : 1.0;
            }
        }
    }
    /* integrals */
    {
        const int jm = f->ny / 2;
        int found_rup = 0, found_ref = 0;
        double h_min = INFINITY, p_max = -INFINITY, force = 0.0, fric = 0.0, qin = 0.0;
        res->x_rupture_m = NAN;
        res->x_reform_m = NAN;
        for (j = 0; j < f->ny; ++j) {
            for (i = 0; i < f->nx; ++i) {
                const double area = f->dx * f->dy[j];
                double dpdx, hh, tau, phif = 1.0, phifs = 0.0, phifp = 1.0, mu;
                c = IDX(f, i, j);
                hh = film_floor(f->h[c], &op);
                h_min = fmin(h_min, f->h[c]);
                p_max = fmax(p_max, f->p[c]);
                force += f->p[c] * area;
                {
                    const double pw = (i > 0) ? f->p[IDX(f, i - 1, j)] : op.p_left_pa;
                    const double pe = (i < f->nx - 1) ? f->p[IDX(f, i + 1, j)] : op.p_right_pa;
                    const double dw = (i > 0) ? f->dx : 0.5 * f->dx;
                    const double de = (i < f->nx - 1) ? f->dx : 0.5 * f->dx;
                    dpdx = (f->state[c] == CAV) ? 0.0 : (pe - pw) / (dw + de);
                }
                if (!op.smooth) {
                    /* the shear-stress factors are fitted for H >= rw_pc_h_min (0.5 for
                     * gamma >= 1): below, the film in the valleys is taken at that bound,
                     * as for the flow factors (also for a nominal h <= 0) */
                    const double H = fmax(hh / op.sigma_m, rw_pc_h_min_f64(op.gamma));
                    hh = H * op.sigma_m;
                    phif = rw_pc_phi_f_f64(H);
                    phifs = rw_pc_phi_fs_f64(H, op.gamma);
                    phifp = rw_pc_phi_fp_f64(H, op.gamma);
                }
                mu = f->rho[c] / f->rmu[c];
                /* the total force of the film on the liner per area: mu U/h (phi_f + Phi_fs) whichever
                 * surface is rough (viscous shear plus the pressure on the rough surface's asperity
                 * flanks, docs/LUBRICATION.md), plus Patir & Cheng's (1979) pressure-flow part */
                tau = f->theta[c] * mu * op.u_mps / fmax(hh, 1e-9) * (phif + phifs) + phifp * 0.5 * hh * dpdx;
                fric += tau * area;
            }
        }
        /* rupture / reformation along the flow in the middle row */
        for (i = 1; i < f->nx; ++i) {
            const int ii = (op.u_mps >= 0.0) ? i : f->nx - 1 - i;
            const int ip = (op.u_mps >= 0.0) ? ii - 1 : ii + 1;
            const int c1 = IDX(f, ii, jm), c0 = IDX(f, ip, jm);
            if (!found_rup && f->state[c0] == FULL && f->state[c1] == CAV) {
                /* Reynolds exit: p - pc ~ a (x_e - x)^2 through the last two full cells */
                const int ipp = (op.u_mps >= 0.0) ? ip - 1 : ip + 1;
                double xr = 0.5 * (rs_film_xc(f, ii) + rs_film_xc(f, ip));
                if (ipp >= 0 && ipp < f->nx && f->state[IDX(f, ipp, jm)] == FULL) {
                    const double s1 = sqrt(fmax(f->p[c0] - op.p_cav_pa, 0.0));
                    const double s2 = sqrt(fmax(f->p[IDX(f, ipp, jm)] - op.p_cav_pa, 0.0));
                    if (s2 > s1) {
                        const double x1 = rs_film_xc(f, ip), x2 = rs_film_xc(f, ipp);
                        const double xe = (x1 * s2 - x2 * s1) / (s2 - s1);
                        if (fabs(xe - x1) <= f->dx) {
                            xr = xe;
                        }
                    }
                }
                res->x_rupture_m = xr;
                found_rup = 1;
            } else if (found_rup && !found_ref && f->state[c0] == CAV && f->state[c1] == FULL) {
                res->x_reform_m = 0.5 * (rs_film_xc(f, ii) + rs_film_xc(f, ip));
                found_ref = 1;
            }
        }
        /* volumetric inflow across the upstream edge */
        for (j = 0; j < f->ny; ++j) {
            const int ib = (op.u_mps >= 0.0) ? 0 : f->nx;
            const int cb = IDX(f, (op.u_mps >= 0.0) ? 0 : f->nx - 1, j);
            const double pb = (op.u_mps >= 0.0) ? op.p_left_pa : op.p_right_pa;
            double rho, rmu, q;
            face_t fb;
            rheology(&op, pb, &rho, &rmu);
            fb = face_coef(face_h_x(f, &op, ib, j), rho, rmu, 0, &op);
            q = fb.a * op.fill_in + ((op.u_mps >= 0.0) ? 1.0 : -1.0) * fb.k * (pb - f->p[cb]) / (0.5 * f->dx);
            qin += fabs(q) / rho * f->dy[j];
        }
        res->force_n = force;
        res->load_n_per_m = force / f->L;
        res->p_max_pa = p_max;
        res->friction_n = fric;
        res->friction_n_per_m = fric / f->L;
        res->h_min_m = h_min;
        res->flow_in_m2ps = qin / f->L;
        res->n_cav = 0;
        for (c = 0; c < f->n; ++c) {
            res->n_cav += (f->state[c] == CAV);
        }
    }
    /* film content for the next time step */
    for (c = 0; c < f->n; ++c) {
        double ht;
        const double hh = film_floor(f->h[c], &op);
        ht = op.smooth ? hh : rs_film_ht_m(hh, op.sigma_m, NULL);
        f->content[c] = f->rho[c] * ht * f->theta[c];
    }
    return 0;
}

void rs_film_store_step(rs_film_t *f)
{
    memcpy(f->content_prev2, f->content_prev, sizeof(double) * (size_t)f->n);
    memcpy(f->content_prev, f->content, sizeof(double) * (size_t)f->n);
    if (f->have_prev < 2) {
        ++f->have_prev;
    }
}
