/* The command-line layer of the host programs.  See rs_cli.h. */
#include "rs_cli.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

int rs_cli_exit(rs_status_t st)
{
    if (st == RS_OK) {
        return RS_EXIT_OK;
    }
    return st == RS_E_IO ? RS_EXIT_IO : RS_EXIT_FAIL;
}

int rs_cli_error(const char *prog, rs_status_t st, const rs_err_t *err)
{
    fprintf(stderr, "%s: %s\n", prog, err->msg);
    return rs_cli_exit(st);
}

double rs_cli_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int rs_cli_usage(const char *prog, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s: ", prog);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, " (see '%s --help')\n", prog);
    return RS_EXIT_USAGE;
}

int rs_cli_num(const char *prog, const char *opt, const char *s, double lo, double hi, unsigned bounds, double *v)
{
    char *end = NULL;
    double x;
    errno = 0;
    x = strtod(s, &end);
    if (s[0] == '\0' || end == s || *end != '\0' || errno == ERANGE || !isfinite(x) ||
        ((bounds & RS_CLI_LO_OPEN) ? !(x > lo) : !(x >= lo)) || ((bounds & RS_CLI_HI_OPEN) ? !(x < hi) : !(x <= hi))) {
        fprintf(stderr, "%s: %s: expected a number in %c%g, %g%c, got '%s'\n", prog, opt,
                (bounds & RS_CLI_LO_OPEN) ? '(' : '[', lo, hi, (bounds & RS_CLI_HI_OPEN) ? ')' : ']', s);
        return -1;
    }
    *v = x;
    return 0;
}

/* the whole of s an integer (decimal, or hex after 0x); 0 or -1 */
static int parse_long(const char *s, long *v)
{
    const char *p = s;
    char *end = NULL;
    int base = 10;
    long x;
    if (*p == '+' || *p == '-') {
        ++p;
    }
    if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
        base = 16;
    }
    if (*p < '0' || *p > '9') { /* no leading blanks, no empty string */
        return -1;
    }
    errno = 0;
    x = strtol(s, &end, base);
    if (errno == ERANGE || end == s || *end != '\0') {
        return -1;
    }
    *v = x;
    return 0;
}

int rs_cli_long(const char *prog, const char *opt, const char *s, long lo, long hi, long *v)
{
    long x;
    if (parse_long(s, &x) != 0 || x < lo || x > hi) {
        fprintf(stderr, "%s: %s: expected an integer in [%ld, %ld], got '%s'\n", prog, opt, lo, hi, s);
        return -1;
    }
    *v = x;
    return 0;
}

int rs_cli_num_list(const char *prog, const char *opt, const char *s, double lo, double hi, double *v, int max,
                    int *n)
{
    char buf[256];
    const char *p = s;
    *n = 0;
    for (;;) {
        const char *comma = strchr(p, ',');
        size_t len = comma != NULL ? (size_t)(comma - p) : strlen(p);
        if (*n >= max) {
            fprintf(stderr, "%s: %s: at most %d values, got '%s'\n", prog, opt, max, s);
            return -1;
        }
        if (len >= sizeof buf) {
            len = sizeof buf - 1;
        }
        memcpy(buf, p, len);
        buf[len] = '\0';
        if (rs_cli_num(prog, opt, buf, lo, hi, 0u, &v[*n]) != 0) {
            return -1;
        }
        ++*n;
        if (comma == NULL) {
            return 0;
        }
        p = comma + 1;
    }
}

int rs_cli_ulong_tuple(const char *prog, const char *opt, const char *names, const char *s, int n,
                       const unsigned long *lo, const unsigned long *hi, unsigned long *v)
{
    const char *p = s;
    int i;
    for (i = 0; i < n; ++i) {
        char buf[32];
        const char *sep = strchr(p, ',');
        size_t len = sep != NULL ? (size_t)(sep - p) : strlen(p);
        long x;
        if (len == 0 || len >= sizeof buf || (i < n - 1) != (sep != NULL)) {
            break;
        }
        memcpy(buf, p, len);
        buf[len] = '\0';
        if (parse_long(buf, &x) != 0 || x < 0 || (unsigned long)x < lo[i] || (unsigned long)x > hi[i]) {
            break;
        }
        v[i] = (unsigned long)x;
        p = sep != NULL ? sep + 1 : p + len;
    }
    if (i < n) {
        int k;
        fprintf(stderr, "%s: %s: expected %s: integers in", prog, opt, names);
        for (k = 0; k < n; ++k) {
            fprintf(stderr, "%s [%lu, %lu]", k ? "," : "", lo[k], hi[k]);
        }
        fprintf(stderr, ", got '%s'\n", s);
        return -1;
    }
    return 0;
}

/* index of s in "a|b|c", or -1 */
static int choice_index(const char *choices, const char *s)
{
    const char *p = choices;
    int i = 0;
    size_t n = strlen(s);
    for (;;) {
        const char *bar = strchr(p, '|');
        size_t len = bar != NULL ? (size_t)(bar - p) : strlen(p);
        if (len == n && strncmp(p, s, n) == 0) {
            return i;
        }
        if (bar == NULL) {
            return -1;
        }
        p = bar + 1;
        ++i;
    }
}

/* "expected a, b or c, got 's'" */
static void choice_error(const char *prog, const char *opt, const char *choices, const char *s)
{
    const char *p = choices;
    fprintf(stderr, "%s: %s: expected ", prog, opt);
    for (;;) {
        const char *bar = strchr(p, '|');
        if (bar == NULL) {
            fprintf(stderr, "%s", p);
            break;
        }
        fprintf(stderr, "%.*s%s", (int)(bar - p), p, strchr(bar + 1, '|') != NULL ? ", " : " or ");
        p = bar + 1;
    }
    fprintf(stderr, ", got '%s'\n", s);
}

static int set_value(const char *prog, rs_cli_opt_t *o, const char *v)
{
    switch (o->kind) {
    case RS_CLI_STR:
        *(const char **)o->dst = v;
        return 0;
    case RS_CLI_DBL:
        return rs_cli_num(prog, o->name, v, o->lo, o->hi, o->bounds, (double *)o->dst);
    case RS_CLI_INT: {
        long x;
        if (rs_cli_long(prog, o->name, v, (long)o->lo, (long)o->hi, &x) != 0) {
            return -1;
        }
        *(int *)o->dst = (int)x; /* the range is within int (rs_cli.h) */
        return 0;
    }
    case RS_CLI_CHOICE: {
        int k = choice_index(o->choices, v);
        if (k < 0) {
            choice_error(prog, o->name, o->choices, v);
            return -1;
        }
        *(int *)o->dst = k;
        return 0;
    }
    case RS_CLI_FLAG:
    default:
        *(int *)o->dst = 1;
        return 0;
    }
}

int rs_cli_parse(rs_cli_t *cli, rs_cli_opt_t *opts, int argc, char **argv)
{
    int i;
    int only_pos = 0;
    cli->n_pos = 0;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *eq;
        const char *val = NULL;
        size_t len;
        rs_cli_opt_t *o;
        if (!only_pos && strcmp(a, "--") == 0) {
            only_pos = 1;
            continue;
        }
        if (only_pos || a[0] != '-' || a[1] == '\0') {
            if (cli->pos == NULL || cli->n_pos >= cli->max_pos) {
                return rs_cli_usage(cli->prog, "unexpected argument '%s'", a);
            }
            cli->pos[cli->n_pos++] = a;
            continue;
        }
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            fputs(cli->help, stdout);
            return fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
        }
        if (strcmp(a, "--version") == 0) {
            printf("%s %s\n", cli->prog, RS_CLI_VERSION);
            return fflush(stdout) == 0 ? RS_EXIT_OK : RS_EXIT_IO;
        }
        eq = strchr(a, '=');
        len = eq != NULL ? (size_t)(eq - a) : strlen(a);
        for (o = opts; o->name != NULL; ++o) {
            if (strlen(o->name) == len && strncmp(o->name, a, len) == 0) {
                break;
            }
        }
        if (o->name == NULL) {
            return rs_cli_usage(cli->prog, "unknown option '%.*s'", (int)len, a);
        }
        if (o->kind == RS_CLI_FLAG) {
            if (eq != NULL) {
                return rs_cli_usage(cli->prog, "%s takes no value", o->name);
            }
        } else if (eq != NULL) {
            val = eq + 1;
        } else if (i + 1 < argc) {
            val = argv[++i];
        } else {
            return rs_cli_usage(cli->prog, "%s needs a value", o->name);
        }
        if (set_value(cli->prog, o, val) != 0) {
            return RS_EXIT_USAGE;
        }
        o->given++;
    }
    return RS_CLI_GO;
}

int rs_cli_given(const rs_cli_opt_t *opts, const char *name)
{
    const rs_cli_opt_t *o;
    for (o = opts; o->name != NULL; ++o) {
        if (strcmp(o->name, name) == 0) {
            return o->given;
        }
    }
    fprintf(stderr, "rs_cli_given: '%s' is not in the option table\n", name);
    abort();
}
