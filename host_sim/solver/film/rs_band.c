/* Banded LU with partial pivoting.  See rs_band.h. */
#include "rs_band.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int rs_band_init(rs_band_t *b, int n, int ml, int mu)
{
    b->n = n;
    b->ml = ml;
    b->mu = mu;
    b->ld = 2 * ml + mu + 1;
    b->abd = calloc((size_t)b->ld * (size_t)n, sizeof(double));
    b->ipvt = calloc((size_t)n, sizeof(int));
    if (b->abd == NULL || b->ipvt == NULL) {
        rs_band_free(b);
        return -1;
    }
    return 0;
}

void rs_band_free(rs_band_t *b)
{
    free(b->abd);
    free(b->ipvt);
    b->abd = NULL;
    b->ipvt = NULL;
}

void rs_band_zero(rs_band_t *b)
{
    memset(b->abd, 0, sizeof(double) * (size_t)b->ld * (size_t)b->n);
}

int rs_band_add(rs_band_t *b, int i, int j, double v)
{
    if (i - j > b->ml || j - i > b->mu || i < 0 || j < 0 || i >= b->n || j >= b->n) {
        return -1;
    }
    b->abd[(size_t)(b->ml + b->mu + i - j) + (size_t)j * (size_t)b->ld] += v;
    return 0;
}

#define AB(r, c) b->abd[(size_t)(r) + (size_t)(c) * (size_t)b->ld]

int rs_band_factor(rs_band_t *b)
{
    const int n = b->n, ml = b->ml, mu = b->mu;
    const int m = ml + mu; /* row of the diagonal in abd */
    int info = 0, j, k, ju = 0;
    /* The ml fill-in rows start zeroed (rs_band_zero; rs_band_add writes
     * only inside the band), so no fill-in zeroing is needed here. */
    for (k = 0; k < n - 1; ++k) {
        int lm = (ml < n - 1 - k) ? ml : n - 1 - k;
        int l = m, i;
        double big = fabs(AB(m, k)), t;
        /* pivot: largest |A(k..k+lm, k)| */
        for (i = 1; i <= lm; ++i) {
            if (fabs(AB(m + i, k)) > big) {
                big = fabs(AB(m + i, k));
                l = m + i;
            }
        }
        b->ipvt[k] = l + k - m;
        if (big == 0.0) {
            info = k + 1;
            continue;
        }
        if (l != m) {
            t = AB(l, k);
            AB(l, k) = AB(m, k);
            AB(m, k) = t;
        }
        t = -1.0 / AB(m, k);
        for (i = 1; i <= lm; ++i) {
            AB(m + i, k) *= t;
        }
        {
            int jmax = b->ipvt[k] + mu;
            if (jmax > ju) {
                ju = jmax;
            }
            if (ju > n - 1) {
                ju = n - 1;
            }
        }
        {
            int mm = m, ll = l;
            for (j = k + 1; j <= ju; ++j) {
                --ll;
                --mm;
                t = AB(ll, j);
                if (ll != mm) {
                    AB(ll, j) = AB(mm, j);
                    AB(mm, j) = t;
                }
                for (i = 1; i <= lm; ++i) {
                    AB(mm + i, j) += t * AB(m + i, k);
                }
            }
        }
    }
    b->ipvt[n - 1] = n - 1;
    if (AB(m, n - 1) == 0.0) {
        info = n;
    }
    return info;
}

void rs_band_solve(const rs_band_t *b, double *x)
{
    const int n = b->n, ml = b->ml, mu = b->mu, m = ml + mu;
    int k, i;
    /* L y = P b */
    if (ml > 0) {
        for (k = 0; k < n - 1; ++k) {
            int lm = (ml < n - 1 - k) ? ml : n - 1 - k;
            int l = b->ipvt[k];
            double t = x[l];
            if (l != k) {
                x[l] = x[k];
                x[k] = t;
            }
            for (i = 1; i <= lm; ++i) {
                x[k + i] += t * AB(m + i, k);
            }
        }
    }
    /* U x = y */
    for (k = n - 1; k >= 0; --k) {
        int lm, la, lb;
        double t;
        x[k] /= AB(m, k);
        lm = (k < m) ? k : m;
        la = m - lm;
        lb = k - lm;
        t = -x[k];
        for (i = 0; i < lm; ++i) {
            x[lb + i] += t * AB(la + i, k);
        }
    }
}
