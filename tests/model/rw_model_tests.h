/* Model unit test suites: each is a freestanding function calling RW_RUN.
 * The same list runs on the host (ASan+UBSan) and on the Cortex-M4F under
 * QEMU; see rw_model_tests.c. */
#ifndef RW_MODEL_TESTS_H
#define RW_MODEL_TESTS_H

#include "rw_test.h"

/* X-macro list of suites; suite s is void rw_tests_s(void) in test_s.c */
#define RW_MODEL_SUITES(X) X(port) X(math) X(gt) X(ep) X(pc) X(lube) X(kin) X(lt) X(gas) X(est_input) X(est_model) X(est_lt) X(selftest) X(proto) X(app) X(nvm) X(sha) X(svc) X(plaus) X(cal_img)

#define RW_DECLARE_SUITE(s) void rw_tests_##s(void);
RW_MODEL_SUITES(RW_DECLARE_SUITE)
#undef RW_DECLARE_SUITE

/** Run every model suite; returns the number of failed cases (0 = all passed). */
int rw_model_tests_run(rw_test_write_fn write, const char *platform);

/* max-error trackers used by the suites */
typedef struct {
    double max_err;
    double at;
} rw_maxerr_t;

static inline void rw_maxerr_add(rw_maxerr_t *m, double err, double at)
{
    if (err < 0.0) {
        err = -err;
    }
    if (!(err <= m->max_err)) { /* NaN propagates as a failure */
        m->max_err = err;
        m->at = at;
    }
}

static inline double rw_relerr(double got, double want)
{
    double d = got - want;
    double a = want < 0.0 ? -want : want;
    return (a > 0.0) ? d / a : d;
}

#endif
