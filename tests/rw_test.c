/* Minimal test harness; see rw_test.h.  Freestanding C99. */
#include "rw_test.h"

static rw_test_write_fn g_write;
static unsigned long g_passed;
static unsigned long g_cyl_run, g_cyl_skipped; /* RW_RUN_CYL */
static unsigned long g_failed;
static int g_case_failed;
static unsigned long g_case_checks; /* checks evaluated in the running case */
static const char *g_case;

void rw_test_puts(const char *s)
{
    if (g_write != NULL) {
        g_write(s);
    }
}

char *rw_test_fmt_i(char *buf, long v)
{
    char tmp[24];
    int n = 0;
    int i = 0;
    unsigned long u = (v < 0) ? (unsigned long)(-(v + 1)) + 1ul : (unsigned long)v;
    do {
        tmp[n++] = (char)('0' + (int)(u % 10ul));
        u /= 10ul;
    } while (u != 0ul && n < 23);
    if (v < 0) {
        buf[i++] = '-';
    }
    while (n > 0) {
        buf[i++] = tmp[--n];
    }
    buf[i] = '\0';
    return buf;
}

char *rw_test_fmt_e(char *buf, double v)
{
    int i = 0;
    int e = 0;
    int k;
    long m;
    char eb[24];
    if (v != v) {
        buf[0] = 'n'; buf[1] = 'a'; buf[2] = 'n'; buf[3] = '\0';
        return buf;
    }
    if (v < 0.0) {
        buf[i++] = '-';
        v = -v;
    }
    if (v > 1.7e308) {
        buf[i++] = 'i'; buf[i++] = 'n'; buf[i++] = 'f'; buf[i] = '\0';
        return buf;
    }
    if (v != 0.0) {
        for (k = 0; k < 400 && v >= 10.0; ++k) { v /= 10.0; ++e; }
        for (k = 0; k < 400 && v < 1.0; ++k) { v *= 10.0; --e; }
    }
    m = (long)(v * 1e6 + 0.5); /* 7 significant digits */
    if (m >= 10000000l) { m /= 10l; ++e; }
    buf[i++] = (char)('0' + (int)(m / 1000000l));
    buf[i++] = '.';
    for (k = 5; k >= 0; --k) {
        long p = 1;
        int j;
        for (j = 0; j < k; ++j) { p *= 10l; }
        buf[i++] = (char)('0' + (int)((m / p) % 10l));
    }
    buf[i++] = 'e';
    rw_test_fmt_i(eb, e);
    for (k = 0; eb[k] != '\0'; ++k) { buf[i++] = eb[k]; }
    buf[i] = '\0';
    return buf;
}

void rw_test_begin(rw_test_write_fn write, const char *suite)
{
    g_write = write;
    g_passed = 0;
    g_failed = 0;
    rw_test_puts("# suite ");
    rw_test_puts(suite);
    rw_test_puts("\n");
}

void rw_test_run(const char *name, void (*fn)(void))
{
    g_case = name;
    g_case_failed = 0;
    g_case_checks = 0;
    fn();
    if (g_case_checks == 0ul) { /* a case that checked nothing proves nothing */
        g_case_failed = 1;
        rw_test_puts("  no check ran in ");
        rw_test_puts(name);
        rw_test_puts("\n");
    }
    if (g_case_failed) {
        ++g_failed;
        rw_test_puts("FAIL ");
    } else {
        ++g_passed;
        rw_test_puts("ok   ");
    }
    rw_test_puts(name);
    rw_test_puts("\n");
}

void rw_test_fail(const char *name, const char *why)
{
    ++g_failed;
    rw_test_puts("FAIL ");
    rw_test_puts(name);
    rw_test_puts(": ");
    rw_test_puts(why);
    rw_test_puts("\n");
}

static void rw_test_fail_head(const char *file, int line, const char *expr)
{
    char b[32];
    g_case_failed = 1;
    rw_test_puts("  check failed in ");
    rw_test_puts(g_case != NULL ? g_case : "?");
    rw_test_puts(" at ");
    rw_test_puts(file);
    rw_test_puts(":");
    rw_test_puts(rw_test_fmt_i(b, line));
    rw_test_puts(": ");
    rw_test_puts(expr);
}

void rw_test_check(int ok, const char *file, int line, const char *expr)
{
    ++g_case_checks;
    if (!ok) {
        rw_test_fail_head(file, line, expr);
        rw_test_puts("\n");
    }
}

void rw_test_check_near(double got, double want, double abs_tol, double rel_tol, const char *file,
                        int line, const char *expr)
{
    char b[32];
    double d = got - want;
    double aw = want < 0.0 ? -want : want;
    ++g_case_checks;
    if (d < 0.0) {
        d = -d;
    }
    if (d <= abs_tol + rel_tol * aw) { /* false for NaN */
        return;
    }
    rw_test_fail_head(file, line, expr);
    rw_test_puts(" = ");
    rw_test_puts(rw_test_fmt_e(b, got));
    rw_test_puts(", want ");
    rw_test_puts(rw_test_fmt_e(b, want));
    rw_test_puts(" +- ");
    rw_test_puts(rw_test_fmt_e(b, abs_tol + rel_tol * aw));
    rw_test_puts("\n");
}

void rw_test_note(const char *key, double value)
{
    char b[32];
    rw_test_puts("  note ");
    rw_test_puts(key);
    rw_test_puts(" = ");
    rw_test_puts(rw_test_fmt_e(b, value));
    rw_test_puts("\n");
}

void rw_test_cyl_count(int ran)
{
    g_cyl_run += ran ? 1ul : 0ul;
}

void rw_test_cyl_skip(const char *name)
{
    ++g_cyl_skipped;
    rw_test_puts("cyl  ");
    rw_test_puts(name);
    rw_test_puts(": not in this build (its application carries fewer cylinders)\n");
}

int rw_test_end(void)
{
    char b[32];
    rw_test_puts(rw_test_fmt_i(b, (long)g_passed));
    rw_test_puts(" passed, ");
    rw_test_puts(rw_test_fmt_i(b, (long)g_failed));
    rw_test_puts(" failed\n");
    if (g_cyl_run + g_cyl_skipped > 0ul) {
        rw_test_puts("multi-cylinder ");
        rw_test_puts(rw_test_fmt_i(b, (long)g_cyl_run));
        rw_test_puts(" run, ");
        rw_test_puts(rw_test_fmt_i(b, (long)g_cyl_skipped));
        rw_test_puts(" not in this build\n");
    }
    return g_failed != 0ul ? 1 : 0;
}
