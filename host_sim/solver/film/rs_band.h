/**
 * @file rs_band.h
 * @brief Banded LU factorisation with partial pivoting (LINPACK dgbfa/dgbsl
 *        scheme) for the reference solver's linear systems.
 *
 * Matrix A (n x n) with ml sub- and mu super-diagonals, stored column-wise
 * in abd[(2*ml + mu + 1) * n]: A(i, j) lives at abd[(ml + mu + i - j) + j * ld]
 * with ld = 2*ml + mu + 1 (the top ml rows are fill-in space for pivoting).
 * Cost O(n ml (ml + mu)).  Owned by the caller; not thread-safe per object.
 */
#ifndef RS_BAND_H
#define RS_BAND_H

#include <stddef.h>

typedef struct {
    int n, ml, mu, ld;
    double *abd; /**< ld * n */
    int *ipvt;   /**< n */
} rs_band_t;

/** Allocate; returns 0 on success, -1 on allocation failure. */
int rs_band_init(rs_band_t *b, int n, int ml, int mu);
void rs_band_free(rs_band_t *b);
/** Zero the matrix. */
void rs_band_zero(rs_band_t *b);
/** A(i, j) += v; |i - j| must be inside the band (checked: returns -1 if not). */
int rs_band_add(rs_band_t *b, int i, int j, double v);
/** Factorise in place; returns 0, or k+1 if U(k,k) == 0 (singular). */
int rs_band_factor(rs_band_t *b);
/** Solve A x = rhs in place after rs_band_factor. */
void rs_band_solve(const rs_band_t *b, double *rhs);

#endif
