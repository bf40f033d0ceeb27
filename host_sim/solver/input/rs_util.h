/**
 * @file rs_util.h
 * @brief Small hosted helpers shared by host_sim modules: whole-file read,
 *        error formatting, atomic file replacement, the text-field and number
 *        parsers of the line readers, a seeded random-number generator.
 */
#ifndef RS_UTIL_H
#define RS_UTIL_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "rs_config.h"

/** Format err (printf-style) and return st. */
rs_status_t rs_fail(rs_err_t *err, rs_status_t st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/**
 * Read a whole text file (<= max_bytes) into a malloc'd NUL-terminated
 * buffer *text (caller frees).  Rejects files containing NUL bytes.
 */
rs_status_t rs_read_text(const char *path, size_t max_bytes, char **text, rs_err_t *err);

/**
 * Atomic output: rs_atomic_open() creates `final_path.tmp.PID` for writing;
 * rs_atomic_commit() flushes, closes and renames it onto final_path;
 * rs_atomic_abort() closes and removes it.  Nothing appears at final_path
 * unless commit succeeds.
 */
typedef struct {
    FILE *f;
    char tmp_path[4096];
    char final_path[4096];
} rs_atomic_t;

rs_status_t rs_atomic_open(rs_atomic_t *a, const char *final_path, rs_err_t *err);
rs_status_t rs_atomic_commit(rs_atomic_t *a, rs_err_t *err);
void rs_atomic_abort(rs_atomic_t *a);

/** Create directory dir (one level) unless it is one already: 0, or -1. */
int rs_mkdir1(const char *dir);

/* ---- line readers --------------------------------------------------------- */

/** s without leading blanks / tabs and trailing blanks, tabs, CR, LF (in place: writes a NUL). */
char *rs_trim(char *s);

/** Split s at commas (in place) into at most max trimmed fields in f[max]: the field count, or
 *  max + 1 when there are more (f then holds the first max). */
int rs_split_csv(char *s, char **f, int max);

/** The whole of s a finite number (strtod, no trailing characters, not empty, no overflow): 1 with *v,
 *  else 0. */
int rs_num(const char *s, double *v);

/* ---- seeded random numbers ------------------------------------------------ */

/** splitmix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014;
 *  the reference constants of Vigna's splitmix64.c): the next 64 bits; *state advances.  Any seed. */
uint64_t rs_rand_u64(uint64_t *state);
/** Uniform in the open interval (0, 1) from the top 53 bits of rs_rand_u64: never 0 or 1. */
double rs_rand_open01(uint64_t *state);
/** One standard normal deviate, Box-Muller (Box & Muller 1958, Ann. Math. Stat. 29(2) 610):
 *  sqrt(-2 ln u1) cos(2 pi u2), two uniforms a deviate (the sine partner is not kept: no state). */
double rs_rand_normal(uint64_t *state);

#endif /* RS_UTIL_H */
