// SPDX-License-Identifier: BSD-2-Clause
// The closing lines of a verification case:
// VERIFY <case> <quantity> measured=<x> expected=<y> rel_error=<e> tolerance=<t> PASS|FAIL
#pragma once
#include <string>

#include "impactsph/core/types.hpp"

namespace impactsph {

// Every tolerance option of a case finite and > 0 (an infinite one would pass anything),
// checked before the run. Collective.
PetscErrorCode CheckTolerance(MPI_Comm comm, const char *option, Real tolerance);

class VerifyReport {
 public:
  VerifyReport(MPI_Comm comm, std::string case_name) : comm_(comm), case_(std::move(case_name)) {}
  // rel_error = |measured - expected| / scale (scale = |expected| unless given).
  PetscErrorCode Check(const char *quantity, Real measured, Real expected, Real tolerance,
                       Real scale = 0);
  // A quantity reported without a pass/fail verdict (e.g. a target that is informative only).
  PetscErrorCode Report(const char *quantity, Real measured, Real expected, Real target,
                        Real scale = 0);
  bool AllPassed() const { return failures_ == 0; }
  // Error (non-zero exit) when any check failed.
  PetscErrorCode Finish() const;

 private:
  MPI_Comm comm_;
  std::string case_;
  int failures_ = 0;
};

}  // namespace impactsph
