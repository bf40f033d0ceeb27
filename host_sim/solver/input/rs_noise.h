/**
 * @file rs_noise.h
 * @brief Seeded sensor noise on a cylinder-pressure reading: what a piezo
 *        transducer adds (white noise proportional to the reading or of a
 *        fixed size, an offset, a slow offset drift).  Hosted, double; for
 *        the noisy traces of host_sim/tools/noisy_trace and the fresh noise
 *        per cycle of `ringsim compare --noise-*` and tests/host/test_est_noise.
 *
 * p_noisy = p (1 + rel_sd n1) + abs_sd_pa n2 + offset_pa + drift_pa_per_cycle * cycle,
 * n1, n2 independent standard normal deviates (Box-Muller on xorshift64*,
 * Marsaglia 2003 / Vigna 2016), the same sequence for the same seed on every
 * platform.  The result is floored at 10 kPa (a negative absolute pressure
 * is not a reading).
 *
 * State: caller-owned rs_noise_t; no allocation; not reentrant per instance.
 */
#ifndef RS_NOISE_H
#define RS_NOISE_H

#include <stdint.h>

typedef struct {
    double rel_sd;             /**< sd as a fraction of the reading [-], >= 0 */
    double abs_sd_pa;          /**< sd independent of the reading [Pa], >= 0 */
    double offset_pa;          /**< constant offset [Pa] */
    double drift_pa_per_cycle; /**< offset added per cycle (the cycle argument of rs_noise_p_pa) [Pa] */
    uint64_t s;                /**< generator state (never 0) */
    double spare;              /**< the second deviate of the last Box-Muller pair */
    int have_spare;
} rs_noise_t;

/** Set the noise model and seed the generator (seed 0 is mapped to a fixed non-zero state). */
void rs_noise_init(rs_noise_t *n, double rel_sd, double abs_sd_pa, double offset_pa, double drift_pa_per_cycle,
                   uint64_t seed);

/** One standard normal deviate. */
double rs_noise_normal(rs_noise_t *n);

/** The noisy reading of p_pa in cycle number cycle (0-based; scales the drift). */
double rs_noise_p_pa(rs_noise_t *n, double p_pa, double cycle);

/** 1 when the model adds nothing (every sd, offset and drift 0). */
int rs_noise_off(const rs_noise_t *n);

#endif /* RS_NOISE_H */
