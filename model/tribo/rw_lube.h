/**
 * @file rw_lube.h
 * @brief Lubricant viscosity and density in pressure and temperature.
 *
 * Roelands viscosity with its temperature factor (study Eq. 3, after
 * Roelands 1966 as used by Ye et al. 2003):
 *   mu = mu0 exp{ ln(mu0/mu_r) [ (1 + p/p_r)^Z ((T - T_r)/(T0 - T_r))^-S0 - 1 ] }
 * With the classic constants mu_r = 6.315e-5 Pa s, p_r = 1.96e8 Pa,
 * T_r = 138 K this is mu0 exp{(ln mu0 + 9.67)[(1+p/p0)^Z - 1]} at T = T0.
 *
 * Dowson-Higginson density with a thermal term (study Eq. 4):
 *   rho = rho0 [1 + C_A p / (1 + C_B p) + D_t (T - T0)]
 * the study's C_A = 0.6e-9 1/Pa, C_B = 1.7e-9 1/Pa, D_t = -7e-4 1/K.
 *
 * Pressures are gauge pressures [Pa] (film pressure above ambient);
 * temperatures absolute [K].  Roelands is evaluated for
 * -0.5 p_r <= p <= 10 p_r (about -98 MPa .. 1.96 GPa; the law itself is not
 * trusted above ~1 GPa) and T >= RW_LUBE_T_MIN_K; inputs outside (or NaN)
 * are clamped to those bounds, so the result stays finite in float32.
 * Pure, reentrant, O(1).
 */
#ifndef RW_LUBE_H
#define RW_LUBE_H

#include "rw_real.h"

/** Lowest oil temperature the viscosity law is evaluated at [K] (-40 C). */
#define RW_LUBE_T_MIN_K 233.15

#define RW_ROELANDS_FIELDS(R)                                                  \
    R mu0_pas; /**< viscosity at ambient pressure and t0_k [Pa s], > 0 */      \
    R t0_k;    /**< reference temperature of mu0 and rho0 [K] */               \
    R mu_r_pas; /**< Roelands reference viscosity [Pa s] (6.315e-5) */         \
    R p_r_pa;  /**< Roelands reference pressure [Pa] (1.96e8) */               \
    R t_r_k;   /**< Roelands reference temperature [K] (138) */                \
    R z;       /**< pressure-viscosity index Z [-], typ. 0.5..0.7 */           \
    R s0;      /**< temperature-viscosity index S0 [-], typ. 1.0..1.5 */

#define RW_DH_FIELDS(R)                                                        \
    R rho0_kgpm3; /**< density at ambient pressure and t0_k [kg/m^3] */        \
    R t0_k;       /**< reference temperature [K] */                            \
    R c_a_ppa;    /**< C_A [1/Pa] */                                           \
    R c_b_ppa;    /**< C_B [1/Pa] */                                           \
    R d_t_pk;     /**< D_t [1/K] */

/** Roelands parameters, caller-owned. */
typedef struct { RW_ROELANDS_FIELDS(float) } rw_roelands_f32_t;
typedef struct { RW_ROELANDS_FIELDS(double) } rw_roelands_f64_t;
/** Dowson-Higginson parameters, caller-owned. */
typedef struct { RW_DH_FIELDS(float) } rw_dh_f32_t;
typedef struct { RW_DH_FIELDS(double) } rw_dh_f64_t;

#define RW_ROELANDS_PREP_FIELDS(R)                                             \
    R ln_ratio; /**< ln(mu0 / mu_r) */                                         \
    R t_factor; /**< ((T - T_r)/(T0 - T_r))^-S0 at the prepared temperature */

/** Temperature-dependent part of Roelands, for many pressures at one temperature. */
typedef struct { RW_ROELANDS_PREP_FIELDS(float) } rw_roelands_prep_f32_t;
typedef struct { RW_ROELANDS_PREP_FIELDS(double) } rw_roelands_prep_f64_t;

/** Prepare the temperature factor at t_k (clamped like rw_roelands_mu_pas). */
void rw_roelands_prep_f32(const rw_roelands_f32_t *oil, float t_k, rw_roelands_prep_f32_t *prep);
void rw_roelands_prep_f64(const rw_roelands_f64_t *oil, double t_k, rw_roelands_prep_f64_t *prep);

/** Viscosity [Pa s] at gauge pressure p_pa with a prepared temperature: equal to rw_roelands_mu_pas. */
float rw_roelands_mu_prep_pas_f32(const rw_roelands_f32_t *oil, const rw_roelands_prep_f32_t *prep, float p_pa);
double rw_roelands_mu_prep_pas_f64(const rw_roelands_f64_t *oil, const rw_roelands_prep_f64_t *prep, double p_pa);

/** Dynamic viscosity [Pa s] at gauge pressure p_pa [Pa] and temperature t_k [K]. */
float rw_roelands_mu_pas_f32(const rw_roelands_f32_t *oil, float p_pa, float t_k);
double rw_roelands_mu_pas_f64(const rw_roelands_f64_t *oil, double p_pa, double t_k);

/** Pressure-viscosity coefficient alpha = d ln mu / dp at p = 0 [1/Pa]. */
float rw_roelands_alpha_ppa_f32(const rw_roelands_f32_t *oil, float t_k);
double rw_roelands_alpha_ppa_f64(const rw_roelands_f64_t *oil, double t_k);

/** Density [kg/m^3] at gauge pressure p_pa [Pa] and temperature t_k [K]. */
float rw_dh_rho_kgpm3_f32(const rw_dh_f32_t *oil, float p_pa, float t_k);
double rw_dh_rho_kgpm3_f64(const rw_dh_f64_t *oil, double p_pa, double t_k);

/** d ln rho / dT [1/K] at gauge pressure p_pa [Pa] and temperature t_k [K] (the thermal expansion:
 *  D_t / (1 + C_A p / (1 + C_B p) + D_t (T - T0)), p clamped as rw_dh_rho_kgpm3). */
float rw_dh_dlnrho_dt_pk_f32(const rw_dh_f32_t *oil, float p_pa, float t_k);
double rw_dh_dlnrho_dt_pk_f64(const rw_dh_f64_t *oil, double p_pa, double t_k);

#endif /* RW_LUBE_H */
