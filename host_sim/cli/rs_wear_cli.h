/**
 * @file rs_wear_cli.h
 * @brief `ringsim wear`: adhesive wear of rings and liner after H hours at an
 *        operating point, with a warm or a cold start (rs_wear.h).
 *
 * Cold start (rs_wear_cold_t): a quasi-steady sequence of periodic cycles,
 * one per stage of equal duration, each at the stage mean of
 *   liner temperature  T(z, t) = T_amb + (T_warm(z) - T_cool) a(t) + (T_cool - T_amb) c(t),
 *                      a = 1 - exp(-t / tau_wall), c = 1 - exp(-t / tau_coolant)
 *   (two first-order lags, lumped capacitance: Incropera & DeWitt, Fundamentals of
 *   Heat and Mass Transfer, ch. 5; the liner wall over the coolant, then the coolant
 *   circuit; T_warm the configured profile, the film at the wall temperature as in
 *   rs_ringdyn.h), and
 *   oil supply          fill(t) = 1 - (1 - fill_0) exp(-t / tau_oil)
 *   (the ring pack's oil inventory is renewed with a residence time of ~60 s,
 *   Stark et al. 2005, Tribol. Lett. 19, 163, a reference of the study), the JFO
 *   inlet fill fraction of every ring (rs_film.h: starved inlet).
 * Wear is summed over the stages weighted by their cycles.
 */
#ifndef RS_WEAR_CLI_H
#define RS_WEAR_CLI_H

#include "rs_cycle.h"
#include "rs_wear.h"

typedef struct {
    double duration_s;   /**< length of the start (study: 150 s) */
    int stages;          /**< quasi-steady stages */
    double t_ambient_k;  /**< engine and oil at standstill */
    double t_coolant_k;  /**< jacket water when warm */
    double tau_wall_s;   /**< liner wall over the coolant */
    double tau_coolant_s; /**< coolant circuit */
    double fill_0;       /**< inlet fill fraction at the start (starved) */
    double tau_oil_s;    /**< oil supply build-up */
} rs_wear_cold_t;

/** The defaults stated in rs_wear_cli.c (and `ringsim wear --help`). */
void rs_wear_cold_default(rs_wear_cold_t *c);

/**
 * Stage s (0-based) of the cold start: mean over the stage of a(t), c(t) and
 * fill(t) turned into the cycle options (fill_in, t_liner_scale,
 * t_liner_offset_k); *t0_s, *t1_s its bounds.
 */
void rs_wear_cold_stage(const rs_wear_cold_t *c, int s, rs_cycle_opt_t *opt, double *t0_s, double *t1_s);

/** Entry of the verb: argv[0] = "wear".  Exit codes of rs_cli.h. */
int rs_wear_main(int argc, char **argv);

#endif
