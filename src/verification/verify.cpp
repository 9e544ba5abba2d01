// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/verification/verify.hpp"

#include <cmath>

namespace impactsph {

PetscErrorCode CheckTolerance(MPI_Comm comm, const char *option, Real tolerance) {
  PetscFunctionBeginUser;
  // a relative error: above 1 the check could not fail on any answer of the right sign and size
  PetscCheck(IsFinitePositive(tolerance) && tolerance <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "%s must be in (0, 1] (a relative error) [-], got %g", option, (double)tolerance);
  PetscFunctionReturn(0);
}

PetscErrorCode VerifyReport::Check(const char *quantity, Real measured, Real expected,
                                   Real tolerance, Real scale) {
  PetscFunctionBeginUser;
  const Real s = scale > 0 ? scale : std::fabs(expected);
  const Real e = std::fabs(measured - expected) / (s > 0 ? s : 1.0);
  const bool pass = std::isfinite(e) && e <= tolerance;
  if (!pass) ++failures_;
  PetscCall(PetscPrintf(
      comm_, "VERIFY %s %s measured=%.6e expected=%.6e rel_error=%.3e tolerance=%.3e %s\n",
      case_.c_str(), quantity, (double)measured, (double)expected, (double)e, (double)tolerance,
      pass ? "PASS" : "FAIL"));
  PetscFunctionReturn(0);
}

PetscErrorCode VerifyReport::Report(const char *quantity, Real measured, Real expected, Real target,
                                    Real scale) {
  PetscFunctionBeginUser;
  const Real s = scale > 0 ? scale : std::fabs(expected);
  const Real e = std::fabs(measured - expected) / (s > 0 ? s : 1.0);
  PetscCall(PetscPrintf(
      comm_,
      "VERIFY %s %s measured=%.6e expected=%.6e rel_error=%.3e tolerance=%.3e %s (report only)\n",
      case_.c_str(), quantity, (double)measured, (double)expected, (double)e, (double)target,
      e <= target ? "PASS" : "FAIL"));
  PetscFunctionReturn(0);
}

PetscErrorCode VerifyReport::Finish() const {
  PetscFunctionBeginUser;
  PetscCheck(failures_ == 0, comm_, PETSC_ERR_NOT_CONVERGED,
             "verification case %s: %d check(s) failed", case_.c_str(), failures_);
  PetscFunctionReturn(0);
}

}  // namespace impactsph
