/**
 * @file rw_gas.h
 * @brief Isentropic compressible orifice flow (ring-gap blowby, study Eq. 15).
 *
 * Flow between two gas volumes a and b through an orifice of effective area
 * Cd*A [m^2].  The upstream side u is the one at the higher pressure, the
 * downstream side d the other; r = p_d / p_u, x = 1 - r.
 *
 *   mdot = Cd A p_u psi(r) / sqrt(R T_u)                                [kg/s]
 *   psi(r) = sqrt( 2k/(k-1) (r^(2/k) - r^((k+1)/k)) )      r > r_c (subcritical)
 *   psi*   = sqrt(k) (2/(k+1))^((k+1)/(2(k-1)))            r <= r_c (choked)
 *   r_c    = (2/(k+1))^(k/(k-1))           (0.5457 for k = 1.3: the study's 0.546)
 *
 * (Heywood, Internal Combustion Engine Fundamentals, App. C; the study's
 * Eq. 15 with its repeated indices corrected: gap i joins chamber i-1 to i, and its
 * critical ratio 0.546 is that of k = 1.3; the study's "2g" is the
 * kgf unit factor and does not appear in SI.)  The sign gives the direction:
 * the result is positive when gas flows from a to b.
 *
 * Near equal pressures psi ~ sqrt(2x): the flow is continuous but its
 * derivative with respect to the pressures is infinite at x = 0, which an
 * implicit integrator's Newton iteration cannot handle.  Inside the small
 * region |p_a - p_b| < RW_GAS_LIN_DX * max(p_a, p_b) the function is replaced by
 * an odd cubic in s = (p_a - p_b) / (RW_GAS_LIN_DX max(p_a, p_b)):
 *
 *   mdot = Cd A p_u psi(1 - delta) (a s + b s^3) / sqrt(R T_eff(s))
 *
 * with a = (3 - c)/2, b = (c - 1)/2 and c = d ln psi / d ln x at x = delta, so
 * value and first derivative match the exact formula at |s| = 1 (c ~ 1/2, so the
 * cubic is monotone).  1/sqrt(T_eff) blends 1/sqrt(T_a) and 1/sqrt(T_b) with the
 * smoothstep weight w = 1/2 + s (3 - s^2)/4 (w = 1 at s = 1, 0 at s = -1, w' = 0
 * at both), so the function is C1 everywhere, including at s = 0 when T_a != T_b,
 * with the finite slope d mdot / d(p_a - p_b) ~ 1.25 sqrt(2/delta) Cd A / sqrt(R T)
 * at equal pressures (a "laminar" linear region).  Inside the region the flow is
 * at most ~20 % below the exact one; delta = 1e-3 confines this to pressure
 * differences below 0.1 %, where the flow itself is < 5 % of the choked flow.
 *
 * Arguments: cd_area_m2 >= 0; pressures [Pa] (negative values are treated as
 * 0); temperatures [K] > 0; k > 1; r_jpkgk > 0 (specific gas constant).
 * Returns 0 for cd_area_m2 <= 0 or both pressures <= 0, NaN for a non-finite
 * argument, k <= 1, r_jpkgk <= 0 or a non-positive temperature.
 * Pure, reentrant, O(1) (at most 4 exp/log/sqrt of rw_math plus fixed-length
 * series); no libm, no state.
 */
#ifndef RW_GAS_H
#define RW_GAS_H

#include "rw_real.h"

/** Half-width of the linearised region in relative pressure difference. */
#define RW_GAS_LIN_DX 1.0e-3

/** Signed orifice mass flow [kg/s], + from a to b (see the file comment). */
float rw_gas_orifice_mdot_kgps_f32(float cd_area_m2, float p_a_pa, float t_a_k, float p_b_pa,
                                   float t_b_k, float k, float r_jpkgk);
double rw_gas_orifice_mdot_kgps_f64(double cd_area_m2, double p_a_pa, double t_a_k, double p_b_pa,
                                    double t_b_k, double k, double r_jpkgk);

/** Critical pressure ratio r_c = (2/(k+1))^(k/(k-1)) for k > 1 (NaN otherwise). */
float rw_gas_crit_ratio_f32(float k);
double rw_gas_crit_ratio_f64(double k);

/** Choked flow function psi* = sqrt(k) (2/(k+1))^((k+1)/(2(k-1))) for k > 1 (NaN otherwise). */
float rw_gas_psi_choked_f32(float k);
double rw_gas_psi_choked_f64(double k);

/**
 * Exact (not linearised) flow function psi at x = 1 - p_d/p_u, 0 <= x <= 1:
 * the subcritical formula for x < 1 - r_c, psi* beyond.  NaN for k <= 1 or
 * x outside [0, 1].  Exposed for tests and for the estimator's bounds.
 */
float rw_gas_psi_f32(float x, float k);
double rw_gas_psi_f64(double x, double k);

#endif /* RW_GAS_H */
