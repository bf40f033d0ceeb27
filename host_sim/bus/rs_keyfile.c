/* The service key file.  See rs_keyfile.h. */
#include "rs_keyfile.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "rs_util.h"
#include "rw_svc.h"

rs_status_t rs_keyfile_read(const char *path, uint8_t *key, size_t cap, size_t *len, rs_err_t *err)
{
    FILE *f = fopen(path, "r");
    const size_t max = cap < RW_SVC_KEY_MAX ? cap : RW_SVC_KEY_MAX;
    rs_status_t st = RS_OK;
    int c;
    int half = -1;
    size_t n = 0;
    *len = 0;
    struct stat stt;
    if (f == NULL) {
        return rs_fail(err, RS_E_IO, "key file '%s': cannot open: %s", path, strerror(errno));
    }
    /* a secret others may change is no secret: refuse group- or world-writable files */
    if (fstat(fileno(f), &stt) != 0 || (stt.st_mode & (S_IWGRP | S_IWOTH)) != 0u) {
        fclose(f);
        return rs_fail(err, RS_E_VALUE, "key file '%s': writable by group or others (chmod 600)", path);
    }
    while (st == RS_OK && (c = fgetc(f)) != EOF) {
        int v;
        if (isspace(c)) {
            continue;
        }
        if (!isxdigit(c) || n >= max) {
            st = rs_fail(err, RS_E_VALUE, "key file '%s': hex digits only, at most %lu bytes", path,
                         (unsigned long)max);
            break;
        }
        v = isdigit(c) ? c - '0' : tolower(c) - 'a' + 10;
        if (half < 0) {
            half = v;
        } else {
            key[n++] = (uint8_t)(half * 16 + v);
            half = -1;
        }
    }
    if (st == RS_OK && ferror(f)) {
        st = rs_fail(err, RS_E_IO, "key file '%s': read error", path);
    }
    fclose(f);
    if (st == RS_OK && (half >= 0 || n < RW_SVC_KEY_MIN)) {
        st = rs_fail(err, RS_E_VALUE, "key file '%s': %lu bytes, need %u..%lu (an even number of hex digits)", path,
                     (unsigned long)n, (unsigned)RW_SVC_KEY_MIN, (unsigned long)max);
    }
    if (st == RS_OK) {
        size_t i;
        uint8_t any = 0u;
        for (i = 0; i < n; ++i) {
            any |= key[i];
        }
        if (any == 0u) { /* an unprovisioned placeholder, not a key */
            st = rs_fail(err, RS_E_VALUE, "key file '%s': all bytes zero (not a key)", path);
        }
    }
    if (st != RS_OK) {
        memset(key, 0, n);
        return st;
    }
    *len = n;
    return RS_OK;
}
