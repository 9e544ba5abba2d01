// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/time/time_scheme.hpp"

#include <petscts.h>

#include "impactsph/core/options.hpp"

namespace impactsph {

PetscErrorCode TimeScheme::SetFromOptions(MPI_Comm comm) {
  PetscFunctionBeginUser;
  char type[64] = "";
  PetscBool has_type = PETSC_FALSE;
  PetscCall(PetscOptionsGetString(nullptr, nullptr, "-ts_type", type, sizeof type, &has_type));
  ts_type = has_type ? type : "";
  kdk = ts_type == kTSKickDriftKick;
  PetscBool kdk_implicit = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Kick-drift-kick with implicit viscosity", "impactsph");
  PetscCall(OptionsBool("-ts_kdk_implicit_viscosity",
                        "Under -ts_type kdk: the viscous force of the implicit phases "
                        "(-imex_implicit_phases, default all) by backward Euler "
                        "at the end of each step (one linear solve, -ksp_*, -pc_*, -mat_type); its "
                        "bound C2 h^2/nu leaves eq. (10)",
                        "Scheme", kdk_implicit, &kdk_implicit, nullptr));
  PetscOptionsEnd();
  PetscCheck(!kdk_implicit || kdk, comm, PETSC_ERR_ARG_WRONG,
             "-ts_kdk_implicit_viscosity needs -ts_type kdk (got -ts_type %s)",
             has_type ? type : "rk, the default");
  implicit_viscosity = ts_type == TSARKIMEX || (kdk && kdk_implicit);
  PetscFunctionReturn(0);
}

SchemeNeeds TimeScheme::Needs() const {
  SchemeNeeds n;
  n.implicit_split = implicit_viscosity;
  n.positions_repeat = !kdk;
  return n;
}

PetscErrorCode TimeScheme::RegisterFields(Particles &particles) const {
  PetscFunctionBeginUser;
  if (kdk)
    PetscCall(particles.RegisterField(field::kStepRate, PETSC_REAL, 2 * particles.Dim() + 1, true));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
