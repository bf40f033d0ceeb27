/**
 * @file rs_profile.h
 * @brief Rigid film geometry of one ring face (study Eq. 7: h = h0 + h_x + h_y + v):
 *        the axial face profile h_x (barrel, flat with edge relief, measured
 *        CSV) and the circumferential term h_y (bore out-of-roundness as
 *        Fourier orders, ring-tip lift at the gap), combined into one
 *        rs_film_geo_fn callback.
 *
 * Coordinates are those of rs_film.h: x axial across the face, x in
 * [-B/2, B/2], 0 at the face centre; y circumferential along the face
 * unrolled at its gap, y in [0, L].  Convention used by the config helpers
 * (rs_profile_from_ring, rs_bore_from_config): +x points down the bore, i.e.
 * x = -B/2 is the top (combustion-side) edge and x = +B/2 the bottom
 * (crankcase-side) edge of the face.
 *
 * Every profile is shifted so that its minimum over the face is exactly 0
 * (h_x >= 0 on [-B/2, B/2], h_y >= 0 on [0, L]): then rs_film's h0 is the
 * minimum nominal film of the rigid face, as rs_film.h defines it.
 *
 * Axial profile h_x (rs_profile_t):
 *  - barrel (analytic): h_x = C (2 (x - x_c) / B)^2, C the crown height
 *    [m] (the drop at B/2 from the crown), x_c the crown position [m]
 *    (0: symmetric; |x_c| <= B/2).  The crown radius is R = B^2 / (8 C).
 *    With x_c != 0 the curvature is kept and the minimum stays at x_c.
 *  - flat with edge relief: C = 0 plus, at each edge independently, a
 *    parabolic drop d (s/l)^2 over a zone of length l ending at the edge
 *    (s = distance from the start of the zone towards the edge; tangent to
 *    the flat land, C1), or a circular edge radius r: r - sqrt(r^2 - s^2)
 *    over a zone of length l <= r (l = r: a quarter round).  Edges may be
 *    combined with a barrel.  A perfectly flat face (C = 0, no edge relief)
 *    has no converging wedge: it carries load only by squeeze (dh0/dt < 0),
 *    by the gas-pressure difference across it, and by its own elastic
 *    deformation.
 *  - measured: a CSV table `x_m,dh_m` (rs_profile_table_parse): x [m]
 *    strictly increasing, in the face frame after subtracting x0_m (the
 *    position of the face centre in the file's coordinates, e.g. B/2 for a
 *    trace that starts at the top edge); dh [m] the local film increase
 *    (material removed: positive).  Interpolation: monotone piecewise-cubic
 *    Hermite (Fritsch & Carlson, SIAM J. Numer. Anal. 17 (1980) 238; the
 *    PCHIP slopes of Fritsch & Butland 1984): C1, reproduces linear data
 *    exactly and never overshoots the data between two points.  Outside the
 *    measured range: REJECTED.  The table must cover the whole face
 *    [-B/2, B/2] (tolerance 1e-9 B); otherwise setup fails with an error.
 *    (Evaluation outside the table, which only rounding at x = +-B/2 can
 *    reach, is clamped to the end value.)
 *
 * Circumferential term h_y (rs_bore_t): the ring is taken as rigid in its
 * circumferential shape (no conformability: the amplitudes are the
 * unconformed radial clearances the ring face sees).  Bore radius
 * deviation  dr(theta) = sum_k a_k cos(k (theta - phi_k)),  theta the bore
 * angle [deg], phi_k the bore angle of a maximum of order k; the gap opens
 * where the bore is larger.  The face point at y lies at
 * theta(y) = theta_gap + (g/2 + y) / (D/2) [rad -> deg], theta_gap the bore
 * angle of the gap centre, g the gap width, so the face length is
 * L = pi D - g and y = 0, y = L are the two gap ends.  The gap region:
 * optional tip lift  t (1 - d/l_t)^2  for d = min(y, L - y) < l_t (the
 * ring ends lose contact with the bore; t < 0: the tips press harder).
 * Default (n_orders = 0, t = 0): round bore, h_y = 0.
 *
 * Ownership: rs_profile_t owns the table arrays of a measured profile
 * (malloc; rs_profile_free releases them, NULL-safe and idempotent);
 * analytic profiles and rs_bore_t own nothing.  After setup all objects
 * are read only: the evaluation functions are pure and may be called from
 * any number of threads.  Costs: analytic and bore evaluation O(1) (bore:
 * O(n_orders)); table evaluation O(log n); setup O(n) (bore: O(1e4)).
 * Errors: rs_status_t with one line in rs_err_t; on error the object is
 * left empty (safe to free).
 */
#ifndef RS_PROFILE_H
#define RS_PROFILE_H

#include <stddef.h>

#include "rs_config.h"

/** Largest number of points of a measured profile. */
#define RS_PROFILE_MAX_POINTS 100000
/** Largest |dh| of a measured profile [m] (a ring face, not a groove). */
#define RS_PROFILE_MAX_DH_M 1e-3
/** Largest number of Fourier orders of the bore. */
#define RS_BORE_MAX_ORDERS 16
/** Highest Fourier order accepted. */
#define RS_BORE_MAX_ORDER 64

/* ------------------------------------------------------------ axial profile */

typedef enum { RS_EDGE_NONE = 0, RS_EDGE_PARABOLIC = 1, RS_EDGE_CIRCULAR = 2 } rs_edge_kind_t;

/** Relief of one edge of the face. */
typedef struct {
    rs_edge_kind_t kind;
    double drop_m;   /**< PARABOLIC: film increase at the edge [m], >= 0 */
    double length_m; /**< zone length from the edge [m]: PARABOLIC > 0; CIRCULAR 0 (= radius) or (0, radius] */
    double radius_m; /**< CIRCULAR: edge radius [m], > 0 */
} rs_edge_t;

typedef enum { RS_PROFILE_ANALYTIC = 0, RS_PROFILE_TABLE = 1 } rs_profile_kind_t;

/** Axial face profile (fill with rs_profile_analytic or rs_profile_table_*). */
typedef struct {
    rs_profile_kind_t kind;
    double width_m;        /**< face width B [m] */
    /* analytic */
    double crown_m;        /**< crown height C [m] (0: flat) */
    double crown_x_m;      /**< crown position x_c [m] */
    rs_edge_t edge_top;    /**< edge at x = -B/2 */
    rs_edge_t edge_bottom; /**< edge at x = +B/2 */
    /* table (owned) */
    size_t n;              /**< points */
    double *x_m;           /**< [n] face-frame positions, strictly increasing */
    double *dh_m;          /**< [n] film increase */
    double *slope;         /**< [n] PCHIP slopes d(dh)/dx [-] */
    /* derived */
    double shift_m;        /**< subtracted so that min over the face = 0 */
} rs_profile_t;

/**
 * Analytic profile: barrel of crown crown_m at crown_x_m plus optional edge
 * relief (NULL = none).  Checks: width > 0; 0 <= crown <= width;
 * |crown_x| <= width/2; edge zones inside the face and not overlapping.
 */
rs_status_t rs_profile_analytic(rs_profile_t *p, double width_m, double crown_m, double crown_x_m,
                                const rs_edge_t *top, const rs_edge_t *bottom, rs_err_t *err);

/**
 * Measured profile from CSV text (name for messages).  Format: optional
 * `#` comment and blank lines, then the header `x_m,dh_m`, then one
 * `x,dh` pair per line (CR-LF accepted).  Errors name `name:LINE:` and the
 * field.  width_m > 0: the face width, the table (after - x0_m) must cover
 * [-width/2, width/2]; width_m == 0: the face is the measured range, centred
 * (x0_m ignored).  At least 2 points, at most RS_PROFILE_MAX_POINTS.
 */
rs_status_t rs_profile_table_parse(rs_profile_t *p, const char *name, const char *text,
                                   double width_m, double x0_m, rs_err_t *err);

/** Same, reading the file at path. */
rs_status_t rs_profile_table_load(rs_profile_t *p, const char *path, double width_m, double x0_m,
                                  rs_err_t *err);

/** Release a measured profile's arrays; p becomes empty.  NULL-safe. */
void rs_profile_free(rs_profile_t *p);

/** h_x [m] at x_m (face frame), >= 0 on the face.  p read only. */
double rs_profile_hx_m(const rs_profile_t *p, double x_m);

/**
 * Profile of ring r of the engine configuration: face = barrel or flat,
 * axial_height_m = B, crown_height_m, crown_offset_m (+ = below the face
 * centre, i.e. +x), symmetric parabolic edge relief edge_drop_m over
 * edge_length_m (none when either is 0); face = measured: the table in
 * profile_file, x from the face centre (x0 = 0), covering [-B/2, B/2].
 * A measured face owns arrays: release with rs_profile_free.
 */
rs_status_t rs_profile_from_ring(rs_profile_t *p, const rs_ring_t *r, rs_err_t *err);

/* ------------------------------------------------------------ bore */

/** One Fourier order of the bore radius deviation. */
typedef struct {
    int order;        /**< k, 1..RS_BORE_MAX_ORDER (1 is a bore offset) */
    double amp_m;     /**< a_k [m], >= 0 */
    double phase_deg; /**< phi_k: bore angle of a maximum [deg] */
} rs_bore_order_t;

/** Circumferential film term of one ring (fill with rs_bore_init). */
typedef struct {
    double bore_m;        /**< bore diameter D [m] */
    double gap_m;         /**< ring end gap g [m] */
    double gap_angle_deg; /**< bore angle of the gap centre [deg] */
    int n_orders;
    rs_bore_order_t orders[RS_BORE_MAX_ORDERS];
    double tip_lift_m;    /**< t [m] (any sign) */
    double tip_length_m;  /**< l_t [m], >= 0, <= L/2 */
    /* derived */
    double length_m;      /**< face length L = pi D - g [m] */
    double shift_m;       /**< subtracted so that min over [0, L] = 0 */
} rs_bore_t;

/**
 * Set up b.  orders may be NULL when n_orders = 0.  Checks: D > 0,
 * 0 <= g < pi D, orders in range with amp >= 0 and finite phase,
 * |t| <= 1e-3 m, 0 <= l_t <= L/2 (l_t > 0 when t != 0).  The minimum of
 * h_y is found by sampling (>= 4096 points) and golden-section refinement
 * (to ~1e-12 of the amplitudes).
 */
rs_status_t rs_bore_init(rs_bore_t *b, double bore_m, double gap_m, double gap_angle_deg,
                         int n_orders, const rs_bore_order_t *orders, double tip_lift_m,
                         double tip_length_m, rs_err_t *err);

/** h_y [m] at y_m in [0, L], >= 0.  b read only. */
double rs_bore_hy_m(const rs_bore_t *b, double y_m);

/**
 * Bore term of ring `ring` (0-based) of cfg: [engine] bore_m, the ring's
 * gap_width_m, gap_angle_deg, tip_lift_m, tip_length_m and the [liner]
 * bore_orderK_amp_m / bore_orderK_phase_deg (K = 2, 3, 4; zero
 * amplitudes are skipped).
 */
rs_status_t rs_bore_from_config(rs_bore_t *b, const rs_config_t *cfg, int ring, rs_err_t *err);

/* ------------------------------------------------------------ callback */

/** Context of rs_geo_h_m: face profile (required) and bore (NULL: round, h_y = 0). */
typedef struct {
    const rs_profile_t *face;
    const rs_bore_t *bore;
} rs_geo_t;

/**
 * h_geo = h_x(x) + h_y(y) [m], >= 0: an rs_film_geo_fn (rs_film.h) with
 * ctx = const rs_geo_t *.  Create the film with width face->width_m and,
 * with a bore, length bore->length_m; with ny = 1 pass bore = NULL.
 */
double rs_geo_h_m(double x_m, double y_m, void *ctx);

#endif /* RS_PROFILE_H */
