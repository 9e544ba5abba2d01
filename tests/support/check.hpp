// SPDX-License-Identifier: BSD-2-Clause
// Minimal assertion support for impactsph's MPI tests: every CHECK prints what it
// compared; the test exits non-zero when any check failed on any rank.
#pragma once
#include <petscsys.h>

#include <cmath>
#include <cstdio>

namespace impactsph_test {

inline int &Failures() {
  static int failures = 0;
  return failures;
}
inline int &Checks() {
  static int checks = 0;
  return checks;
}

// |measured - expected| <= tol; prints on rank 0 (values are expected to be global).
inline void CheckClose(const char *what, double measured, double expected, double tol) {
  PetscMPIInt rank;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  const double err = std::fabs(measured - expected);
  const bool ok = std::isfinite(measured) && err <= tol;
  ++Checks();
  if (!ok) ++Failures();
  if (rank == 0 || !ok)
    std::printf("[%d] %s %s: measured=%.17g expected=%.17g |error|=%.3e tolerance=%.3e\n", rank,
                ok ? "PASS" : "FAIL", what, measured, expected, err, tol);
}

inline void CheckTrue(const char *what, bool cond) {
  PetscMPIInt rank;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  ++Checks();
  if (!cond) ++Failures();
  if (rank == 0 || !cond) std::printf("[%d] %s %s\n", rank, cond ? "PASS" : "FAIL", what);
}

// Global verdict: returns 0 when every rank passed every check. Call before PetscFinalize.
inline int Verdict() {
  int local = Failures(), global = 0, checks = Checks(), gchecks = 0;
  MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_SUM, PETSC_COMM_WORLD);
  MPI_Allreduce(&checks, &gchecks, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD);
  PetscMPIInt rank;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (gchecks == 0) {
    if (rank == 0) std::printf("FAIL: the test made no check\n");
    return 1;
  }
  if (rank == 0)
    std::printf("%s: %d check(s), %d failure(s)\n", global ? "FAIL" : "OK", gchecks, global);
  return global ? 1 : 0;
}

}  // namespace impactsph_test
