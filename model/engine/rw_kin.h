/**
 * @file rw_kin.h
 * @brief Crank-slider kinematics of the piston (no pin offset).
 *
 * Crank angle theta [deg]; the project convention puts firing TDC at
 * 360 deg, so 0, 360 and 720 deg are all top dead centres.
 * r = stroke/2, l = rod length, lambda = r/l < 1, s = sqrt(1 - lambda^2 sin^2):
 *   x = r (1 - cos) + l (1 - s)                          distance below TDC [m]
 *   v = omega r sin (1 + lambda cos / s)                  positive toward BDC [m/s]
 *   a = omega^2 r [cos + lambda (cos 2theta / s + lambda^2 sin^2 cos^2 / s^3)]  [m/s^2]
 * (Heywood, Internal Combustion Engine Fundamentals, Eq. 2.5 and its
 * derivatives).  Pure, reentrant, O(1).
 */
#ifndef RW_KIN_H
#define RW_KIN_H

#include "rw_real.h"

#define RW_KIN_FIELDS(R)                                                    \
    R x_m;     /**< piston distance below TDC [m], 0..stroke */              \
    R v_mps;   /**< piston velocity, + toward BDC [m/s] */                   \
    R a_mps2;  /**< piston acceleration, + toward BDC [m/s^2] */

/** Piston kinematic state at one crank angle. */
typedef struct { RW_KIN_FIELDS(float) } rw_kin_f32_t;
typedef struct { RW_KIN_FIELDS(double) } rw_kin_f64_t;

/**
 * Evaluate the kinematics.
 * @param stroke_m  > 0
 * @param rod_m     > stroke_m / 2
 * @param speed_rpm crankshaft speed [rev/min]
 * @param crank_deg crank angle [deg], any value (|deg| <= 1e4 for full accuracy)
 * @param out       written on RW_OK only
 * @return RW_OK, RW_E_ARG on NULL out or a geometry outside the bounds above
 */
rw_status_t rw_kin_eval_f32(float stroke_m, float rod_m, float speed_rpm, float crank_deg,
                            rw_kin_f32_t *out);
rw_status_t rw_kin_eval_f64(double stroke_m, double rod_m, double speed_rpm, double crank_deg,
                            rw_kin_f64_t *out);

#endif /* RW_KIN_H */
