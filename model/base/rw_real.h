/**
 * @file rw_real.h
 * @brief One source, two precisions (the CMSIS-DSP `_f32`/`_f64` idea).
 *
 * Every numeric kernel of model/ is written once in a `*_impl.h` file in
 * terms of `RW_REAL`, `RW_C()` and `RW_FN()`, and instantiated twice by its
 * `.c` file:
 *
 *     #include "rw_real_f32.h"      // RW_REAL = float,  RW_FN(x) = x##_f32
 *     #include "rw_gt_impl.h"
 *     #include "rw_real_end.h"
 *     #include "rw_real_f64.h"      // RW_REAL = double, RW_FN(x) = x##_f64
 *     #include "rw_gt_impl.h"
 *     #include "rw_real_end.h"
 *
 * The firmware calls the `_f32` variants (single-precision FPU of a
 * Cortex-M4F), the host reference solver the `_f64` ones.  Both are compiled
 * into both builds so the same unit tests run in both precisions on the host
 * and on the target.
 *
 * A header declares both variants of a kernel explicitly (float and double
 * prototypes side by side, e.g. rw_gt.h); only the definitions come from the
 * template.
 */
#ifndef RW_REAL_H
#define RW_REAL_H

#include "rw_port.h"

/** Name of the variant of `name` for the current RW_SFX (f32 or f64). */
#define RW_FN(name) RW_CAT(RW_CAT(name, _), RW_SFX)

/** Name of the struct type `name` for the current precision: name_f32_t / name_f64_t. */
#define RW_T(name) RW_CAT(RW_CAT(name, _), RW_CAT(RW_SFX, _t))

/** Machine epsilon per precision, for tolerance arithmetic in tests. */
#define RW_EPS_F32 1.1920929e-7f
#define RW_EPS_F64 2.220446049250313e-16

/** Bit-exact IEEE-754 views (freestanding type punning through a union). */
typedef union {
    float f;
    uint32_t u;
} rw_bits32_t;
typedef union {
    double f;
    uint64_t u;
} rw_bits64_t;

/** true when x is NaN or +-Inf (works without libm and with -ffast-math off). */
static inline int rw_isfinite_f32(float x)
{
    rw_bits32_t b;
    b.f = x;
    return (b.u & 0x7f800000u) != 0x7f800000u;
}
static inline int rw_isfinite_f64(double x)
{
    rw_bits64_t b;
    b.f = x;
    return (b.u & 0x7ff0000000000000ull) != 0x7ff0000000000000ull;
}

#endif /* RW_REAL_H */
