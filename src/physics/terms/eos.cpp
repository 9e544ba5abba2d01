// SPDX-License-Identifier: BSD-2-Clause
// eq. (7): pressure from density; nu = mu / rho for eq. (6); the acoustic bound of eq. (10).
#include <cmath>

#include "impactsph/physics/eos.hpp"
#include "impactsph/physics/terms.hpp"

namespace impactsph {

PetscErrorCode EquationOfStateTerm::Apply(const TermEnv &env, Evaluation &e) {
  PetscFunctionBeginUser;
  const Materials &mat = *env.materials;
  for (PetscInt i = 0; i < e.n; ++i) {
    const Phase &ph = mat.Get((int)e.phase[i]);
    e.p[i] = ph.IsWall() ? mat.BackgroundPressure()
                         : EquationOfState(ph, mat.BackgroundPressure(), e.rho[i]);
    e.nu[i] = ph.IsWall() ? 0.0 : ph.mu / e.rho[i];
  }
  PetscFunctionReturn(0);
}

void EquationOfStateTerm::StepLimit(const TermEnv &env, const Evaluation &e, const Real *u,
                                    const TimeStepConstants &k, TimeStepLimit *lim) const {
  const Materials &mat = *env.materials;
  const Real h = env.kernel->H();
  for (PetscInt i = 0; i < e.n; ++i) {
    const Phase &ph = mat.Get((int)e.phase[i]);
    if (ph.IsWall())
      continue;  // buffers move at a prescribed velocity but still bound dt (convection)
    Real s2 = 0;
    for (int d = 0; d < e.dim; ++d) s2 += u[e.dim * i + d] * u[e.dim * i + d];
    lim->Min(ConvectionStep(k, h, std::sqrt(s2), ph.c), kConvection);
  }
}

}  // namespace impactsph
