/*
 * fit_gt: derive the Chebyshev coefficients of model/tribo/rw_gt.c (run once; the
 * output is pasted into rw_gt_coef.h).  Hosted C, long double.
 *
 * F_n(H) = (2 pi)^-1/2 int_H^inf (s-H)^n exp(-s^2/2) ds     (Greenwood-Tripp 1970)
 *        = (2 pi)^-1/2 exp(-H^2/2) int_0^inf t^n exp(-H t - t^2/2) dt.
 * We interpolate g(H) = ln F_n(H) + H^2/2, which is smooth and slowly
 * varying, at Chebyshev nodes on [a, b] (near-minimax), and print the
 * coefficients and the measured maximum relative error of F_n.
 *
 * The integral is computed with t = u^2 (smooth integrand 2 u^(2n+1) ...) by
 * composite Simpson on u in [0, 8] with 20000 panels.
 *
 * usage: fit_gt N_TIMES_2 DEGREE A B     e.g. fit_gt 5 10 -1 7
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static long double integ(long double n, long double H)
{
    const int m = 20000;
    const long double umax = 8.0L;
    long double hu = umax / m, sum = 0.0L;
    int i;
    for (i = 0; i <= m; ++i) {
        long double u = hu * i, t = u * u;
        long double f = 2.0L * powl(u, 2.0L * n + 1.0L) * expl(-H * t - 0.5L * t * t);
        long double w = (i == 0 || i == m) ? 1.0L : ((i % 2) ? 4.0L : 2.0L);
        sum += w * f;
    }
    return sum * hu / 3.0L;
}

static long double gfun(long double n, long double H)
{
    return logl(integ(n, H)) - 0.5L * logl(2.0L * 3.14159265358979323846264338L);
}

int main(int argc, char **argv)
{
    if (argc != 5) {
        fprintf(stderr, "usage: fit_gt TWO_N DEGREE A B\n");
        return 2;
    }
    long double n = atof(argv[1]) / 2.0L;
    int deg = atoi(argv[2]);
    long double a = atof(argv[3]), b = atof(argv[4]);
    long double c[64] = {0.0L}, gv[64] = {0.0L};
    int k, j, N = deg + 1;
    if (deg < 0 || deg > 63) {
        fprintf(stderr, "fit_gt: DEGREE %d out of range 0..63\n", deg);
        return 2;
    }
    const long double pi = 3.14159265358979323846264338L;
    for (k = 0; k < N; ++k) {
        long double x = cosl(pi * (k + 0.5L) / N);
        gv[k] = gfun(n, 0.5L * (a + b) + 0.5L * (b - a) * x);
    }
    for (j = 0; j < N; ++j) {
        long double s = 0.0L;
        for (k = 0; k < N; ++k) s += gv[k] * cosl(pi * j * (k + 0.5L) / N);
        c[j] = 2.0L * s / N;
    }
    c[0] *= 0.5L;
    printf("/* n = %.1Lf, degree %d on [%.2Lf, %.2Lf] */\n", n, deg, a, b);
    for (j = 0; j < N; ++j) printf("    %.17Le,\n", c[j]);
    long double maxrel = 0.0L, at = 0.0L;
    for (long double H = a; H <= b + 1e-9L; H += 0.01L) {
        long double x = (2.0L * H - a - b) / (b - a), b1 = 0, b2 = 0;
        for (j = N - 1; j >= 1; --j) {
            long double t = 2.0L * x * b1 - b2 + c[j];
            b2 = b1;
            b1 = t;
        }
        long double g = x * b1 - b2 + c[0];
        long double rel = fabsl(expl(g - gfun(n, H)) - 1.0L);
        if (rel > maxrel) { maxrel = rel; at = H; }
    }
    printf("/* max rel err of F %.3Le at H = %.2Lf; F(0)=%.6Le F(4)=%.6Le */\n", maxrel, at,
           expl(gfun(n, 0)), expl(gfun(n, 4) - 8.0L));
    return 0;
}
