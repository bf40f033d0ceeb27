/**
 * @file rs_config.h
 * @brief Engine configuration of the reference solver (INI-style text file).
 *
 * Format: `[section]` headers, `key = value` lines, comments start with `#`
 * or `;` (full line, or after whitespace following a value).  Every key
 * carries its unit in its name (SI: m, Pa, K, kg, s; `_deg` crank degrees,
 * `_rpm` rev/min; no suffix = dimensionless; `_file` a path or `none`).  Sections:
 *
 *   [engine]      geometry, speed, compression ratio, number of rings
 *   [combustion]  synthetic cylinder-pressure generator (rs_trace.h)
 *   [oil]         Roelands and Dowson-Higginson constants (model/tribo/rw_lube.h)
 *   [liner]       material, roughness, length, temperature profile, bore out-of-roundness
 *   [liner_heat]  liner wall heat transfer: wall, coolant and oil sides, Woschni constants,
 *                 the study case's operating temperatures (rs_liner_temp.h, docs/THERMAL.md)
 *   [contact]     Greenwood-Tripp / Patir-Cheng / boundary-friction constants
 *   [ring.N]      N = 1..rings, top ring first
 *   [chamber.N]   N = 1..rings-1, inter-ring volume below ring N
 *   [gas]         orifice flow and boundary gas states (rs_gas.h)
 *   [wear]        wear law constants (study Eq. 19)
 *   [solver]      gas integrator tolerances and output step
 *   [limits]      the ECU estimator's input range: accepted (samples outside are refused) and
 *                 validated (a cycle outside it, inside the accepted range, is out of calibration:
 *                 reported, its wear credited times ooc_wear_factor; docs/ESTIMATOR.md "Limits")
 *
 * Every key listed in rs_config.c is required exactly once; unknown sections
 * or keys, duplicates, bad numbers and out-of-range values are errors.  The
 * first error stops parsing; it is reported as one line
 * `FILE:LINE: [section] key 'x': expected ..., got '...'` in rs_err_t.
 *
 * Ownership: the caller owns rs_config_t (plain values, no pointers).
 * Not thread-safe only in the sense that it uses no shared state: reentrant.
 */
#ifndef RS_CONFIG_H
#define RS_CONFIG_H

#include <stddef.h>

#include "rw_lube.h"
#include "rw_port.h"

/** pi, for every host_sim module (one definition) */
#define RS_PI 3.14159265358979323846
#define RS_MAX_RINGS 8
#define RS_MAX_CHAMBERS (RS_MAX_RINGS - 1)
#define RS_ERR_LEN 512
/** Bore out-of-roundness orders in the configuration: K = RS_CFG_BORE_ORDER0 .. + RS_CFG_BORE_ORDERS - 1. */
#define RS_CFG_BORE_ORDERS 3
#define RS_CFG_BORE_ORDER0 2

/**
 * Status codes of host_sim modules (0 = OK).  The errors lie in
 * RS_E_BASE - 99 .. RS_E_BASE, disjoint from the firmware's rw_status_t
 * (model/base/rw_port.h, RW_E_* -1..-9), so a code never means two things
 * when host and firmware calls meet (the bus tools, the compare verb).
 * rs_cli_exit (rs_cli.h) maps them to exit codes.
 */
#define RS_E_BASE (-100)
typedef enum {
    RS_OK = 0,
    RS_E_IO = RS_E_BASE,         /**< file cannot be opened / read / written */
    RS_E_SYNTAX = RS_E_BASE - 1, /**< malformed line */
    RS_E_KEY = RS_E_BASE - 2,    /**< unknown, duplicate or missing key / section */
    RS_E_VALUE = RS_E_BASE - 3,  /**< bad number or out-of-range value */
    RS_E_MEM = RS_E_BASE - 4,    /**< allocation failed */
    RS_E_SOLVER = RS_E_BASE - 5, /**< integrator failure (step size underflow, no convergence) */
    RS_E_ARG = RS_E_BASE - 6     /**< bad argument to a function */
} rs_status_t;
RW_STATIC_ASSERT((int)RS_E_IO < (int)RW_E_EMPTY && (int)RS_E_ARG > RS_E_BASE - 100, /* RW_E_EMPTY: the lowest rw code */
                 rs_status_disjoint_from_rw_status);

/** [liner] temperature (rs_config_t.liner_t_model). */
enum { RS_LINER_T_LINEAR = 0, RS_LINER_T_HEAT = 1 };

/** One error message (one line, no trailing newline). */
typedef struct {
    char msg[RS_ERR_LEN];
} rs_err_t;

/** Ring running-face profile. */
typedef enum { RS_FACE_FLAT = 0, RS_FACE_BARREL = 1, RS_FACE_MEASURED = 2 } rs_face_t;

/** Longest file path held in the configuration (incl. the NUL). */
#define RS_PATH_LEN 512

/** Thermodynamic model of the inter-ring chambers (rs_gas.h). */
typedef enum { RS_CHAMBER_ISOTHERMAL = 0, RS_CHAMBER_ADIABATIC = 1 } rs_chamber_model_t;

/** Asperity contact model ([contact] asperity_model; rs_asp.h). */
typedef enum { RS_ASP_GT = 0, RS_ASP_ZMC = 1, RS_ASP_KE = 2 } rs_asp_model_t;

typedef struct {
    int face;                   /**< rs_face_t */
    double crown_height_m;      /**< barrel crown height (0 for flat) */
    double crown_offset_m;      /**< barrel crown position below the face centre (0 for flat; |.| <= axial_height_m/2) */
    double edge_drop_m;         /**< running-in edge relief: parabolic film increase at each edge (0: none) */
    double edge_length_m;       /**< length of that relief zone from each edge (0 with edge_drop_m = 0; 2x <= axial_height_m) */
    char profile_file[RS_PATH_LEN]; /**< face = measured: CSV x_m,dh_m (rs_profile.h; x from the face
                                    centre, + down the bore); relative paths are taken from the
                                    engine file's directory by rs_config_load; "" for 'none' */
    double axial_height_m;      /**< ring axial height b */
    double radial_width_m;      /**< ring radial width */
    double back_height_m;       /**< height of the ring's inner face loaded by the groove gas, <= axial_height_m */
    double back_diameter_m;     /**< diameter of that inner face, bore - 2 radial width, <= bore_m */
    double gap_width_m;         /**< end gap (hot) */
    double gap_angle_deg;       /**< bore angle of the gap centre (only matters with bore out-of-roundness) */
    double tip_lift_m;          /**< film increase at the ring tips (gap ends), any sign (rs_profile.h) */
    double tip_length_m;        /**< circumferential length of the tip zone from each gap end (> 0 if tip_lift_m != 0) */
    double blowby_area_m2;      /**< geometric gap flow area A_i (study Table 1) */
    double position_m;          /**< top face below the piston crown */
    double elastic_pressure_pa; /**< ring elastic (tension) pressure on the liner */
    double e_pa;                /**< Young's modulus */
    double nu;                  /**< Poisson's ratio */
    double rho_kgpm3;           /**< density */
    double sigma_m;             /**< rms roughness of the running face (new) */
    double sigma_runin_m;       /**< equilibrium rms roughness after running-in (rs_runin.h) */
    double yield_pa;            /**< yield strength (wear law) */
    double hardness_pa;         /**< hardness (wear law) */
} rs_ring_t;

typedef struct {
    double volume_m3;     /**< gas volume of the chamber */
    double temperature_k; /**< gas temperature (isothermal) or initial temperature (adiabatic) */
} rs_chamber_t;

typedef struct {
    /* [engine] */
    double bore_m, stroke_m, rod_m, speed_rpm, compression_ratio, p_ambient_pa, total_cycles;
    int rings;
    int cylinders; /**< cylinders of the engine, 1..255 (the ECU estimates each; one calibration) */
    /* [combustion] */
    double p_intake_pa, p_exhaust_pa, ivc_deg, evo_deg, evc_deg, ivo_deg, soc_deg,
        burn_duration_deg, wiebe_a, wiebe_m, poly_n, blowdown_deg, p_peak_pa;
    /* [oil] */
    double oil_rho0_kgpm3, oil_mu0_pas, oil_t0_k, oil_mu_r_pas, oil_p_r_pa, oil_t_r_k, oil_z,
        oil_s0, oil_c_a_ppa, oil_c_b_ppa, oil_d_t_pk;
    /* [liner] */
    double liner_e_pa, liner_nu, liner_rho_kgpm3, liner_sigma_m, liner_sigma_runin_m, liner_length_m, liner_t_top_k,
        liner_t_bottom_k, liner_yield_pa, liner_hardness_pa;
    int liner_t_model; /**< [liner] temperature: RS_LINER_T_LINEAR (t_top_k .. t_bottom_k) or RS_LINER_T_HEAT ([liner_heat] model) */
    /** bore radius deviation sum a_K cos(K (theta - phi_K)), K = 2, 3, 4 ([liner] bore_orderK_amp_m, bore_orderK_phase_deg; rs_profile.h) */
    double bore_amp_m[RS_CFG_BORE_ORDERS], bore_phase_deg[RS_CFG_BORE_ORDERS];
    /* [liner_heat] (rs_liner_temp.h) */
    double lh_wall_thickness_m;     /**< liner wall thickness (radial) */
    double lh_conductivity_wpmk;    /**< wall thermal conductivity [W/(m K)] */
    double lh_h_coolant_wpm2k;      /**< coolant-side heat transfer coefficient, jacket 0..lh_jacket_bottom_m */
    double lh_jacket_bottom_m;      /**< depth of the jacket's lower end below the liner top */
    double lh_h_oil_wpm2k;          /**< crankcase (oil splash / mist) side coefficient below the jacket */
    double lh_woschni_c1_exchange;  /**< Woschni C1 during gas exchange */
    double lh_woschni_c1_closed;    /**< Woschni C1 during compression, combustion and expansion */
    double lh_woschni_c2_mpsk;      /**< Woschni C2 of the combustion term [m/(s K)] */
    double lh_woschni_scale;        /**< multiplier on Woschni's h for the liner (the one fitted constant, docs/THERMAL.md) */
    double lh_t_charge_k;           /**< charge temperature at IVC (trapped mass) */
    double lh_t_coolant_rated_k;    /**< coolant temperature of the study case (rated load) */
    double lh_t_oil_rated_k;        /**< oil temperature of the study case (rated load) */
    double lh_t_ambient_k;          /**< coldest start the reduced tables cover */
    double lh_ring_excess_k;        /**< ring temperature above its cycle-mean liner temperature */
    double lh_wall_tau_s;           /**< lumped time constant of the liner wall: the profile lags the quasi-steady one [s] */
    /* [contact] */
    double eta_beta_sigma, sigma_over_beta, pc_gamma, boundary_friction, tau0_pa;
    int asperity_model; /**< rs_asp_model_t */
    /* [gas] */
    int chamber_model; /**< rs_chamber_model_t */
    double cd, k, r_jpkgk, p_crankcase_pa, t_crankcase_k, t_cyl_k;
    /* [wear] */
    double wear_kappa;
    /* [solver] */
    double rtol, atol_pa, periodic_tol, out_step_deg, h_max_deg;
    int max_cycles;
    /* [limits] (docs/ESTIMATOR.md "Limits"): the accepted range contains the validated one, which contains the rated point */
    double lim_accept_rpm_min;   /**< lowest speed the estimator takes a sample at [rpm] */
    double lim_accept_rpm_max;   /**< highest: the overspeed trip [rpm] */
    double lim_accept_p_max_pa;  /**< highest cylinder pressure taken (the sensor's range) [Pa abs] */
    double lim_valid_rpm_min;    /**< validated speed range of the estimator [rpm] */
    double lim_valid_rpm_max;
    double lim_valid_p_max_pa;   /**< highest validated peak cylinder pressure of a cycle [Pa abs] */
    double lim_ooc_wear_factor;  /**< wear credit of an out-of-calibration cycle: its estimate times this, >= 1 */
    /* [ring.N], [chamber.N] */
    rs_ring_t ring[RS_MAX_RINGS];
    rs_chamber_t chamber[RS_MAX_CHAMBERS];
} rs_config_t;

/**
 * Parse the file at path into cfg.  On failure cfg is unspecified and err
 * holds one line.  Returns RS_OK or a negative rs_status_t.
 */
rs_status_t rs_config_load(const char *path, rs_config_t *cfg, rs_err_t *err);

/** Same, from a NUL-terminated text; name is used in error messages. */
rs_status_t rs_config_parse(const char *name, const char *text, rs_config_t *cfg, rs_err_t *err);

/**
 * The engine id: CRC-32 of the configuration's values, each key as "section[.n].key=value" in the
 * parser's key order (numbers as %.17g, so formatting, comments and key order in the file do not
 * matter), every section but [solver] (the reference's numerical settings).  A calibration image
 * records it; `play`, `compare` and the ECU refuse an engine file whose id differs from their
 * calibration's (docs/CALIBRATION.md).  A measured face is identified by its profile_file path, not
 * its contents.
 */
uint32_t rs_config_id(const rs_config_t *cfg);

/** Roelands and Dowson-Higginson parameters of the [oil] section (model/tribo/rw_lube.h). */
/** Hardness [Pa] and Poisson ratio of the softer of ring `ring` and the liner: the surface whose
 * asperities yield (the elastic-plastic contact, rs_asp.h). */
void rs_config_softer(const rs_config_t *cfg, int ring, double *hardness_pa, double *nu);

void rs_config_oil(const rs_config_t *cfg, rw_roelands_f64_t *roelands, rw_dh_f64_t *dh);

/** Liner temperature [K] at depth x_m below the liner top (linear profile, clamped). */
double rs_config_liner_t_k(const rs_config_t *cfg, double x_m);

#endif /* RS_CONFIG_H */
