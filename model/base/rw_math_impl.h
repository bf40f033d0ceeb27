/* Template: elementary functions.  Instantiated by rw_math.c (see rw_real.h).
 * No include guard on purpose. */

#if RW_IS_F32
/* Cody-Waite split of ln 2 so that k*LN2_HI is exact for |k| < 2^9. */
#define RW_LN2_HI 0.693145751953125
#define RW_LN2_LO 1.428606765330187e-06
#define RW_EXP_NTERMS 8   /* Taylor terms r^0..r^7, |r| <= ln2/2: trunc 1.5e-9 */
#define RW_LOG_NTERMS 5   /* s^1..s^9, |s| <= 0.1716: trunc 7e-10 */
#define RW_SIN_NTERMS 6   /* sin r^1..r^11, cos r^0..r^10, |r| <= pi/4: trunc 1e-10 */
#define RW_MANT_BITS 23
#define RW_EXP_BIAS 127
#define RW_EXP_MAXK 127
#define RW_EXP_HI 88.72283
#define RW_EXP_LO (-87.33654)
#define rw_ubits_t uint32_t
#define rw_bits_t rw_bits32_t
#define RW_EXP_MASK 0x7f800000u
#define RW_MANT_MASK 0x007fffffu
#else
/* fdlibm's split of ln 2. */
#define RW_LN2_HI 6.93147180369123816490e-01
#define RW_LN2_LO 1.90821492927058770002e-10
#define RW_EXP_NTERMS 14  /* r^0..r^13: trunc 4e-18 */
#define RW_LOG_NTERMS 11  /* s^1..s^21: trunc 2e-19 */
#define RW_SIN_NTERMS 9   /* r^1..r^17: trunc 5e-19 */
#define RW_MANT_BITS 52
#define RW_EXP_BIAS 1023
#define RW_EXP_MAXK 1023
#define RW_EXP_HI 709.782712893384
#define RW_EXP_LO (-708.3964185322641)
#define rw_ubits_t uint64_t
#define rw_bits_t rw_bits64_t
#define RW_EXP_MASK 0x7ff0000000000000ull
#define RW_MANT_MASK 0x000fffffffffffffull
#endif

/* Series coefficients (no divisions in the kernels): 1/n!, 1/(2i+1),
 * (-1)^k/(2k+1)!, (-1)^k/(2k)!. */
#if RW_IS_F32
static const RW_REAL RW_FN(rw_exp_c_)[8] = {
    RW_C(1.00000000000000000e+00),
    RW_C(1.00000000000000000e+00),
    RW_C(5.00000000000000000e-01),
    RW_C(1.66666666666666657e-01),
    RW_C(4.16666666666666644e-02),
    RW_C(8.33333333333333322e-03),
    RW_C(1.38888888888888894e-03),
    RW_C(1.98412698412698413e-04),
};
static const RW_REAL RW_FN(rw_log_c_)[5] = {
    RW_C(1.00000000000000000e+00),
    RW_C(3.33333333333333315e-01),
    RW_C(2.00000000000000011e-01),
    RW_C(1.42857142857142849e-01),
    RW_C(1.11111111111111105e-01),
};
static const RW_REAL RW_FN(rw_sin_c_)[6] = {
    RW_C(1.00000000000000000e+00),
    RW_C(-1.66666666666666657e-01),
    RW_C(8.33333333333333322e-03),
    RW_C(-1.98412698412698413e-04),
    RW_C(2.75573192239858925e-06),
    RW_C(-2.50521083854417202e-08),
};
static const RW_REAL RW_FN(rw_cos_c_)[6] = {
    RW_C(1.00000000000000000e+00),
    RW_C(-5.00000000000000000e-01),
    RW_C(4.16666666666666644e-02),
    RW_C(-1.38888888888888894e-03),
    RW_C(2.48015873015873016e-05),
    RW_C(-2.75573192239858883e-07),
};
#else
static const RW_REAL RW_FN(rw_exp_c_)[14] = {
    RW_C(1.00000000000000000e+00),
    RW_C(1.00000000000000000e+00),
    RW_C(5.00000000000000000e-01),
    RW_C(1.66666666666666657e-01),
    RW_C(4.16666666666666644e-02),
    RW_C(8.33333333333333322e-03),
    RW_C(1.38888888888888894e-03),
    RW_C(1.98412698412698413e-04),
    RW_C(2.48015873015873016e-05),
    RW_C(2.75573192239858925e-06),
    RW_C(2.75573192239858883e-07),
    RW_C(2.50521083854417202e-08),
    RW_C(2.08767569878681002e-09),
    RW_C(1.60590438368216133e-10),
};
static const RW_REAL RW_FN(rw_log_c_)[11] = {
    RW_C(1.00000000000000000e+00),
    RW_C(3.33333333333333315e-01),
    RW_C(2.00000000000000011e-01),
    RW_C(1.42857142857142849e-01),
    RW_C(1.11111111111111105e-01),
    RW_C(9.09090909090909116e-02),
    RW_C(7.69230769230769273e-02),
    RW_C(6.66666666666666657e-02),
    RW_C(5.88235294117647051e-02),
    RW_C(5.26315789473684181e-02),
    RW_C(4.76190476190476164e-02),
};
static const RW_REAL RW_FN(rw_sin_c_)[9] = {
    RW_C(1.00000000000000000e+00),
    RW_C(-1.66666666666666657e-01),
    RW_C(8.33333333333333322e-03),
    RW_C(-1.98412698412698413e-04),
    RW_C(2.75573192239858925e-06),
    RW_C(-2.50521083854417202e-08),
    RW_C(1.60590438368216133e-10),
    RW_C(-7.64716373181981641e-13),
    RW_C(2.81145725434552060e-15),
};
static const RW_REAL RW_FN(rw_cos_c_)[9] = {
    RW_C(1.00000000000000000e+00),
    RW_C(-5.00000000000000000e-01),
    RW_C(4.16666666666666644e-02),
    RW_C(-1.38888888888888894e-03),
    RW_C(2.48015873015873016e-05),
    RW_C(-2.75573192239858883e-07),
    RW_C(2.08767569878681002e-09),
    RW_C(-1.14707455977297245e-11),
    RW_C(4.77947733238738525e-14),
};
#endif

RW_REAL RW_FN(rw_nan)(void)
{
    rw_bits_t b;
    b.u = RW_EXP_MASK | ((rw_ubits_t)1u << (RW_MANT_BITS - 1));
    return b.f;
}

RW_REAL RW_FN(rw_inf)(void)
{
    rw_bits_t b;
    b.u = RW_EXP_MASK;
    return b.f;
}

/* 2^k for RW_EXP_BIAS-1 >= k >= 1-RW_EXP_BIAS, built from the exponent bits. */
static RW_REAL RW_FN(rw_pow2i_)(int k)
{
    rw_bits_t b;
    b.u = (rw_ubits_t)(k + RW_EXP_BIAS) << RW_MANT_BITS;
    return b.f;
}

RW_REAL RW_FN(rw_exp)(RW_REAL x)
{
    int i;
    int k;
    RW_REAL r;
    RW_REAL p;
    if (x != x) {
        return x; /* NaN */
    }
    if (x > RW_C(RW_EXP_HI)) {
        return RW_FN(rw_inf)();
    }
    if (x < RW_C(RW_EXP_LO)) {
        return RW_C(0.0); /* below the smallest normal: flush */
    }
    /* x = k ln2 + r, |r| <= ln2/2 (Cody-Waite reduction) */
    k = (int)(x * RW_C(1.4426950408889634) + (x >= RW_C(0.0) ? RW_C(0.5) : RW_C(-0.5)));
    r = (x - (RW_REAL)k * RW_C(RW_LN2_HI)) - (RW_REAL)k * RW_C(RW_LN2_LO);
    /* Horner on the Taylor series: p = sum_{n<N} r^n / n! */
    p = RW_FN(rw_exp_c_)[RW_EXP_NTERMS - 1];
    for (i = RW_EXP_NTERMS - 2; i >= 0; --i) {
        p = p * r + RW_FN(rw_exp_c_)[i];
    }
    if (k > RW_EXP_MAXK - 1) {
        return p * RW_FN(rw_pow2i_)(k - 1) * RW_C(2.0);
    }
    if (k < 2 - RW_EXP_BIAS) {
        return p * RW_FN(rw_pow2i_)(k + 1) * RW_C(0.5);
    }
    return p * RW_FN(rw_pow2i_)(k);
}

RW_REAL RW_FN(rw_log)(RW_REAL x)
{
    rw_bits_t b;
    int e;
    int i;
    RW_REAL m;
    RW_REAL s;
    RW_REAL s2;
    RW_REAL sum;
    if (x != x || x < RW_C(0.0)) {
        return RW_FN(rw_nan)();
    }
    if (x == RW_C(0.0)) {
        return -RW_FN(rw_inf)();
    }
    if (!RW_ISFINITE(x)) {
        return x; /* +inf */
    }
    e = 0;
    b.f = x;
    if ((b.u & RW_EXP_MASK) == 0u) { /* subnormal: scale into the normals */
        b.f = x * RW_FN(rw_pow2i_)(RW_MANT_BITS + 1);
        e = -(RW_MANT_BITS + 1);
    }
    e += (int)((b.u & RW_EXP_MASK) >> RW_MANT_BITS) - RW_EXP_BIAS;
    b.u = (b.u & RW_MANT_MASK) | ((rw_ubits_t)RW_EXP_BIAS << RW_MANT_BITS); /* m in [1,2) */
    m = b.f;
    if (m > RW_C(1.4142135623730951)) {
        m *= RW_C(0.5);
        e += 1;
    }
    /* log m = 2 atanh(s), s = (m-1)/(m+1), |s| <= 0.1716 */
    s = (m - RW_C(1.0)) / (m + RW_C(1.0));
    s2 = s * s;
    sum = RW_C(0.0);
    for (i = RW_LOG_NTERMS - 1; i >= 0; --i) {
        sum = RW_FN(rw_log_c_)[i] + s2 * sum;
    }
    return (RW_REAL)e * RW_C(RW_LN2_HI) + ((RW_REAL)e * RW_C(RW_LN2_LO) + RW_C(2.0) * s * sum);
}

RW_REAL RW_FN(rw_pow)(RW_REAL x, RW_REAL y)
{
    if (y == RW_C(0.0)) {
        return RW_C(1.0);
    }
    if (x == RW_C(0.0)) {
        return (y > RW_C(0.0)) ? RW_C(0.0) : RW_FN(rw_inf)();
    }
    if (x < RW_C(0.0) || x != x || y != y) {
        return RW_FN(rw_nan)();
    }
    return RW_FN(rw_exp)(y * RW_FN(rw_log)(x));
}

RW_REAL RW_FN(rw_sqrt)(RW_REAL x)
{
    if (x != x || x < RW_C(0.0)) {
        return RW_FN(rw_nan)();
    }
    if (x == RW_C(0.0) || !RW_ISFINITE(x)) {
        return x;
    }
#if RW_IS_F32
    /* One FPU instruction (vsqrt.f32 / sqrtss); needs -fno-math-errno. */
    return __builtin_sqrtf(x);
#else
    {
        /* x = m 2^(2j), m in [1,4): seed from the single-precision root,
         * then two Newton steps (each doubles the correct bits: 24 -> 48 -> 96). */
        rw_bits_t b;
        int e;
        int j;
        int pre = 0;
        double m;
        double y;
        b.f = x;
        if ((b.u & RW_EXP_MASK) == 0u) { /* subnormal */
            b.f = x * RW_FN(rw_pow2i_)(54);
            pre = 27;
        }
        e = (int)((b.u & RW_EXP_MASK) >> RW_MANT_BITS) - RW_EXP_BIAS;
        j = (e >= 0) ? e / 2 : -((1 - e) / 2);
        b.u = (b.u & ~RW_EXP_MASK) | ((rw_ubits_t)(e - 2 * j + RW_EXP_BIAS) << RW_MANT_BITS);
        m = b.f;
        y = (double)__builtin_sqrtf((float)m);
        y = 0.5 * (y + m / y);
        y = 0.5 * (y + m / y);
        return y * RW_FN(rw_pow2i_)(j - pre);
    }
#endif
}

void RW_FN(rw_sincos_deg)(RW_REAL deg, RW_REAL *s, RW_REAL *c)
{
    int q;
    int i;
    RW_REAL r;
    RW_REAL r2;
    RW_REAL ps;
    RW_REAL pc;
    RW_REAL t;
    /* Quadrant reduction in degrees is exact: deg - 90 q has no rounding for
     * |deg| < 2^(mantissa bits - 7). */
    q = (int)(deg * RW_C(1.0 / 90.0) + (deg >= RW_C(0.0) ? RW_C(0.5) : RW_C(-0.5)));
    r = (deg - RW_C(90.0) * (RW_REAL)q) * RW_C(0.017453292519943295);
    r2 = r * r;
    /* Taylor series with Horner: sin r = r sum (-r^2)^n/(2n+1)!,
     * cos r = sum (-r^2)^n/(2n)! */
    ps = RW_FN(rw_sin_c_)[RW_SIN_NTERMS - 1];
    pc = RW_FN(rw_cos_c_)[RW_SIN_NTERMS - 1];
    for (i = RW_SIN_NTERMS - 2; i >= 0; --i) {
        ps = ps * r2 + RW_FN(rw_sin_c_)[i];
        pc = pc * r2 + RW_FN(rw_cos_c_)[i];
    }
    ps *= r;
    switch (((q % 4) + 4) % 4) {
    case 0:
        *s = ps;
        *c = pc;
        break;
    case 1:
        *s = pc;
        *c = -ps;
        break;
    case 2:
        *s = -ps;
        *c = -pc;
        break;
    default:
        t = ps;
        *s = -pc;
        *c = t;
        break;
    }
}

#undef RW_LN2_HI
#undef RW_LN2_LO
#undef RW_EXP_NTERMS
#undef RW_LOG_NTERMS
#undef RW_SIN_NTERMS
#undef RW_MANT_BITS
#undef RW_EXP_BIAS
#undef RW_EXP_MAXK
#undef RW_EXP_HI
#undef RW_EXP_LO
#undef RW_EXP_MASK
#undef RW_MANT_MASK
#undef rw_ubits_t
#undef rw_bits_t
