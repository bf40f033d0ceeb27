/**
 * @file rw_pc.h
 * @brief Average-flow-model factors (Patir & Cheng 1978, 1979) and the
 *        contact factor phi_c of the study's Eq. 2.
 *
 * H = h / sigma (nominal film over composite rms roughness).  gamma is the
 * Peklenik surface pattern parameter (ratio of x to y correlation lengths;
 * 1 = isotropic, > 1 longitudinal, < 1 transverse).  Coefficients: Patir &
 * Cheng (1978) Tables 1-2 and (1979) Tables 2-3, as also tabulated in
 * foam-extend's flowFactorsPatirCheng and R. Boman's EHD code.  The phi_fp coefficients D, s for gamma != 1 are Patir & Cheng
 * (1979) Table 3; only gamma = 1 is cross-checked by published spot values.
 *
 * Between the tabulated gammas {1/9, 1/6, 1/3, 1, 3, 6, 9} each factor is
 * interpolated linearly in ln(gamma) (continuous in gamma); outside it
 * gamma is clamped to [1/9, 9].
 *
 * Validity: the fits hold for H >= 0.5 (gamma >= 1) and H >= 1 (gamma < 1)
 * (Patir & Cheng 1978).  Below, H is clamped to that bound by the pressure
 * and shear flow factors and the shear-stress factors phi_fs, phi_fp; phi_f
 * is the closed form valid for all H > 0.
 *
 * Pure, reentrant, O(1).
 */
#ifndef RW_PC_H
#define RW_PC_H

#include "rw_real.h"

/** Smallest H at which the Patir-Cheng fits are valid for this gamma. */
float rw_pc_h_min_f32(float gamma);
double rw_pc_h_min_f64(double gamma);

/** Pressure flow factor in x, phi_x(H, gamma) [-]. */
float rw_pc_phi_x_f32(float h_ratio, float gamma);
double rw_pc_phi_x_f64(double h_ratio, double gamma);

/** Pressure flow factor in y, phi_y(H, gamma) = phi_x(H, 1/gamma) [-]. */
float rw_pc_phi_y_f32(float h_ratio, float gamma);
double rw_pc_phi_y_f64(double h_ratio, double gamma);

/**
 * Shear flow function Phi_s(H, gamma) of one rough surface [-].  The shear
 * flow factor is phi_s = (Vr1 - Vr2) Phi_s with Vri = (sigma_i/sigma)^2.
 */
float rw_pc_phi_s_f32(float h_ratio, float gamma);
double rw_pc_phi_s_f64(double h_ratio, double gamma);

/** Shear stress factor phi_f(H) for Gaussian heights (Patir & Cheng 1979, closed form). */
float rw_pc_phi_f_f32(float h_ratio);
double rw_pc_phi_f_f64(double h_ratio);

/** Shear stress factor function of one rough surface; phi_fs = (Vr1 - Vr2) * this. 0 for H >= 7. */
float rw_pc_phi_fs_f32(float h_ratio, float gamma);
double rw_pc_phi_fs_f64(double h_ratio, double gamma);

/** Shear stress factor phi_fp(H, gamma) = 1 - D exp(-s H) [-]. */
float rw_pc_phi_fp_f32(float h_ratio, float gamma);
double rw_pc_phi_fp_f64(double h_ratio, double gamma);

/**
 * Contact factor phi_c(H) of the study's Eq. 2 (Wu & Zheng 1989):
 * exp(-0.6912 + 0.782 H - 0.304 H^2 + 0.0401 H^3) for 0 <= H < 3, 1 beyond;
 * H < 0 is evaluated at 0.
 */
float rw_pc_phi_c_f32(float h_ratio);
double rw_pc_phi_c_f64(double h_ratio);

#endif /* RW_PC_H */
