/* Seeded pressure-sensor noise.  See rs_noise.h. */
#include "rs_noise.h"

#include <math.h>

#define RS_NOISE_P_FLOOR_PA 1.0e4 /* RS_TRACE_CYCLE_P_MIN_PA: the lowest a cycle trace may hold */

void rs_noise_init(rs_noise_t *n, double rel_sd, double abs_sd_pa, double offset_pa, double drift_pa_per_cycle,
                   uint64_t seed)
{
    n->rel_sd = rel_sd;
    n->abs_sd_pa = abs_sd_pa;
    n->offset_pa = offset_pa;
    n->drift_pa_per_cycle = drift_pa_per_cycle;
    n->s = seed != 0u ? seed : 0x9E3779B97F4A7C15ull;
    n->spare = 0.0;
    n->have_spare = 0;
}

/* xorshift64* (Vigna 2016, "An experimental exploration of Marsaglia's xorshift generators"),
 * the top 53 bits as a double in (0, 1) */
static double noise_u01(rs_noise_t *n)
{
    uint64_t x = n->s;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    n->s = x;
    return ((double)((x * 0x2545F4914F6CDD1Dull) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double rs_noise_normal(rs_noise_t *n)
{
    double u1, u2, r;
    if (n->have_spare) {
        n->have_spare = 0;
        return n->spare;
    }
    /* Box-Muller (1958) */
    u1 = noise_u01(n);
    u2 = noise_u01(n);
    r = sqrt(-2.0 * log(u1));
    n->spare = r * sin(2.0 * 3.14159265358979323846 * u2);
    n->have_spare = 1;
    return r * cos(2.0 * 3.14159265358979323846 * u2);
}

double rs_noise_p_pa(rs_noise_t *n, double p_pa, double cycle)
{
    double p = p_pa;
    if (n->rel_sd > 0.0) {
        p += p_pa * n->rel_sd * rs_noise_normal(n);
    }
    if (n->abs_sd_pa > 0.0) {
        p += n->abs_sd_pa * rs_noise_normal(n);
    }
    p += n->offset_pa + n->drift_pa_per_cycle * cycle;
    return p > RS_NOISE_P_FLOOR_PA ? p : RS_NOISE_P_FLOOR_PA;
}

int rs_noise_off(const rs_noise_t *n)
{
    return n->rel_sd == 0.0 && n->abs_sd_pa == 0.0 && n->offset_pa == 0.0 && n->drift_pa_per_cycle == 0.0;
}
