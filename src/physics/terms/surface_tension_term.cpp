// SPDX-License-Identifier: BSD-2-Clause
// eq. (5c) as a scheme unit; the capillary bound of eq. (10).
#include <cmath>

#include "impactsph/core/options.hpp"
#include "impactsph/physics/terms.hpp"

namespace impactsph {

PetscErrorCode SurfaceTensionTerm::SetFromOptions(const TermEnv &env) {
  PetscFunctionBeginUser;
  const char *const curvatures[] = {"corrected", "adami", "CurvatureMode", "", nullptr};
  PetscEnum curvature = (PetscEnum)CurvatureMode::Corrected;
  Real threshold = 0.01;
  PetscOptionsBegin(env.comm, nullptr, "Surface tension (5c)", "impactsph");
  PetscCall(OptionsEnum("-surface_tension_curvature",
                        "Curvature div n: corrected (full renormalisation matrix) or adami (Adami "
                        "et al. 2010, scalar)",
                        "SurfaceTensionTerm", curvatures, curvature, &curvature, nullptr));
  PetscCall(
      OptionsReal("-surface_tension_normal_threshold",
                  "A particle is on the interface where |grad C| > threshold / h (C_ab = 1/2) [-]",
                  "SurfaceTensionTerm", threshold, &threshold, nullptr));
  PetscOptionsEnd();
  PetscCheck(std::isfinite(threshold) && threshold > 0 && threshold < 1, env.comm,
             PETSC_ERR_ARG_OUTOFRANGE,
             "-surface_tension_normal_threshold must be in (0, 1), got %g", (double)threshold);
  st_.Setup(*env.materials, *env.kernel, threshold, (CurvatureMode)curvature);
  RecordChoice("-surface_tension_curvature", curvatures[curvature]);
  RecordChoice("-surface_tension_normal_threshold", threshold);
  PetscFunctionReturn(0);
}

PetscErrorCode SurfaceTensionTerm::Apply(const TermEnv &env, Evaluation &e) {
  PetscFunctionBeginUser;
  PetscCall(st_.AddForce(*env.nb, e.s, e.force.data()));
  PetscFunctionReturn(0);
}

void SurfaceTensionTerm::StepLimit(const TermEnv &env, const Evaluation &e, const Real *u,
                                   const TimeStepConstants &k, TimeStepLimit *lim) const {
  const Materials &mat = *env.materials;
  const Real h = env.kernel->H();
  for (PetscInt i = 0; i < e.n; ++i) {
    const int ph = (int)e.phase[i];
    if (mat.Get(ph).IsWall()) continue;
    const Real sigma = mat.SigmaMax(ph);
    if (sigma > 0) lim->Min(SurfaceTensionStep(k, h, e.rho[i], sigma), kSurfaceTension);
  }
}

}  // namespace impactsph
