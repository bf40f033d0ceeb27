/**
 * @file rw_selftest.h
 * @brief Power-on self-test of the numeric core on the running CPU/FPU.
 *
 * Run once at boot before the estimator accepts data: it evaluates the
 * shared model functions at points with published values and drives one
 * estimator instance through accepted and rejected samples.  A compiler,
 * FPU-configuration or flash-corruption fault that breaks the model shows
 * up here instead of as silently wrong wear.  O(1), no state, ~1 kB stack.
 */
#ifndef RW_SELFTEST_H
#define RW_SELFTEST_H

#include <stdint.h>

#define RW_SELFTEST_EXP (1u << 0)   /**< rw_exp_f32 / rw_log_f32 */
#define RW_SELFTEST_GT (1u << 1)    /**< Greenwood-Tripp F2, F5/2 */
#define RW_SELFTEST_PC (1u << 2)    /**< Patir-Cheng flow factor */
#define RW_SELFTEST_KIN (1u << 3)   /**< crank-slider kinematics */
#define RW_SELFTEST_EST (1u << 4)   /**< estimator sample validation */

/** @return 0 when every check passes, else the OR of the failed RW_SELFTEST_* bits. */
uint32_t rw_selftest_run(void);

#endif
