/**
 * @file rs_util.h
 * @brief Small hosted helpers shared by host_sim modules: whole-file read,
 *        error formatting, atomic file replacement.
 */
#ifndef RS_UTIL_H
#define RS_UTIL_H

#include <stddef.h>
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

#endif /* RS_UTIL_H */
