/* Hosted helpers; see rs_util.h. */
#include "rs_util.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

rs_status_t rs_fail(rs_err_t *err, rs_status_t st, const char *fmt, ...)
{
    va_list ap;
    if (err != NULL) {
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
    }
    return st;
}

rs_status_t rs_read_text(const char *path, size_t max_bytes, char **text, rs_err_t *err)
{
    FILE *f;
    char *buf;
    size_t cap = 65536;
    size_t n = 0;
    *text = NULL;
    f = fopen(path, "rb");
    if (f == NULL) {
        return rs_fail(err, RS_E_IO, "%s: cannot open: %s", path, strerror(errno));
    }
    buf = (char *)malloc(cap);
    if (buf == NULL) {
        fclose(f);
        return rs_fail(err, RS_E_MEM, "%s: out of memory", path);
    }
    for (;;) {
        size_t got;
        if (n + 1 >= cap) {
            char *nb;
            if (cap > max_bytes) {
                free(buf);
                fclose(f);
                return rs_fail(err, RS_E_IO, "%s: larger than %lu bytes", path,
                               (unsigned long)max_bytes);
            }
            nb = (char *)realloc(buf, cap * 2);
            if (nb == NULL) {
                free(buf);
                fclose(f);
                return rs_fail(err, RS_E_MEM, "%s: out of memory", path);
            }
            buf = nb;
            cap *= 2;
        }
        got = fread(buf + n, 1, cap - 1 - n, f);
        n += got;
        if (got == 0) {
            break;
        }
    }
    if (ferror(f)) {
        free(buf);
        fclose(f);
        return rs_fail(err, RS_E_IO, "%s: read error", path);
    }
    fclose(f);
    buf[n] = '\0';
    if (n > max_bytes) {
        free(buf);
        return rs_fail(err, RS_E_IO, "%s: larger than %lu bytes", path, (unsigned long)max_bytes);
    }
    if (strlen(buf) != n) {
        free(buf);
        return rs_fail(err, RS_E_SYNTAX, "%s: contains a NUL byte (not a text file)", path);
    }
    *text = buf;
    return RS_OK;
}

rs_status_t rs_atomic_open(rs_atomic_t *a, const char *final_path, rs_err_t *err)
{
    int w;
    a->f = NULL;
    w = snprintf(a->final_path, sizeof a->final_path, "%s", final_path);
    if (w < 0 || (size_t)w >= sizeof a->final_path) {
        return rs_fail(err, RS_E_ARG, "%s: path too long", final_path);
    }
    w = snprintf(a->tmp_path, sizeof a->tmp_path, "%s.tmp.%ld", final_path, (long)getpid());
    if (w < 0 || (size_t)w >= sizeof a->tmp_path) {
        return rs_fail(err, RS_E_ARG, "%s: path too long", final_path);
    }
    a->f = fopen(a->tmp_path, "wb");
    if (a->f == NULL) {
        return rs_fail(err, RS_E_IO, "%s: cannot create: %s", a->tmp_path, strerror(errno));
    }
    return RS_OK;
}

rs_status_t rs_atomic_commit(rs_atomic_t *a, rs_err_t *err)
{
    int bad;
    if (a->f == NULL) {
        return rs_fail(err, RS_E_ARG, "%s: not open", a->final_path);
    }
    bad = fflush(a->f) != 0 || ferror(a->f);
    bad = (fclose(a->f) != 0) || bad;
    a->f = NULL;
    if (bad) {
        remove(a->tmp_path);
        return rs_fail(err, RS_E_IO, "%s: write error", a->tmp_path);
    }
    if (rename(a->tmp_path, a->final_path) != 0) {
        int e = errno;
        remove(a->tmp_path);
        return rs_fail(err, RS_E_IO, "%s: cannot rename to %s: %s", a->tmp_path, a->final_path,
                       strerror(e));
    }
    return RS_OK;
}

void rs_atomic_abort(rs_atomic_t *a)
{
    if (a->f != NULL) {
        fclose(a->f);
        a->f = NULL;
        remove(a->tmp_path);
    }
}

int rs_mkdir1(const char *dir)
{
    struct stat st;
    if (stat(dir, &st) == 0) {
        return S_ISDIR(st.st_mode) ? 0 : -1;
    }
    return mkdir(dir, 0777) == 0 ? 0 : -1;
}

char *rs_trim(char *s)
{
    char *e;
    while (*s == ' ' || *s == '\t') {
        ++s;
    }
    e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r' || e[-1] == '\n')) {
        *--e = '\0';
    }
    return s;
}

int rs_split_csv(char *s, char **f, int max)
{
    int n = 0;
    for (;;) {
        char *c = strchr(s, ',');
        if (n == max) {
            return max + 1;
        }
        if (c != NULL) {
            *c = '\0'; /* before the trim: blanks before a comma go too */
        }
        f[n++] = rs_trim(s);
        if (c == NULL) {
            return n;
        }
        s = c + 1;
    }
}

int rs_num(const char *s, double *v)
{
    char *end = NULL;
    errno = 0;
    *v = strtod(s, &end);
    return s[0] != '\0' && end != s && *end == '\0' && errno != ERANGE && isfinite(*v);
}

uint64_t rs_rand_u64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double rs_rand_open01(uint64_t *state)
{
    return ((double)(rs_rand_u64(state) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double rs_rand_normal(uint64_t *state)
{
    const double r = sqrt(-2.0 * log(rs_rand_open01(state)));
    return r * cos(2.0 * RS_PI * rs_rand_open01(state));
}
