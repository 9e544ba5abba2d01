/* SPDX-License-Identifier: BSD-2-Clause */
/* The check macro of the C tests of the impact model (one translation unit each): CHECK counts a
 * failure and prints where and why; close_to is a relative comparison; REPORT ends main. */
#ifndef IMPACTSPH_TESTS_MODEL_CHECK_H
#define IMPACTSPH_TESTS_MODEL_CHECK_H
#include <math.h>
#include <stdio.h>

static int failures = 0;
#define CHECK(cond, ...)                          \
  do {                                            \
    if (!(cond)) {                                \
      printf("FAIL %s:%d: ", __FILE__, __LINE__); \
      printf(__VA_ARGS__);                        \
      printf("\n");                               \
      ++failures;                                 \
    }                                             \
  } while (0)

static inline int close_to(double a, double b, double tol) { return fabs(a - b) <= tol * fabs(b); }
#endif
