// SPDX-License-Identifier: BSD-2-Clause
// Which time integration runs, read once from the options before anything is set up, and
// what it asks of the scheme and of the particle fields. The one reader of -ts_type outside
// PETSc's TS (whose TSSetFromOptions reads it again to make the TS).
#pragma once
#include <string>

#include "impactsph/particles/particles.hpp"
#include "impactsph/scheme/scheme.hpp"

namespace impactsph {

// The TS type of kick-drift-kick leapfrog (-ts_type kdk); registered by RegisterTSKDK.
constexpr const char *kTSKickDriftKick = "kdk";

struct TimeScheme {
  std::string ts_type;              // -ts_type as given ("" : rk, PETSc's default here)
  bool kdk = false;                 // -ts_type kdk
  bool implicit_viscosity = false;  // -ts_type arkimex, or kdk with -ts_kdk_implicit_viscosity
  // Reads -ts_type and -ts_kdk_implicit_viscosity (an error if the latter is set without kdk).
  // Collective.
  PetscErrorCode SetFromOptions(MPI_Comm comm);
  // What the integration needs of the scheme: the implicit split of the viscous term (eqs.
  // 5b-6) and whether an evaluation's positions ever come again (not under kdk: one
  // evaluation per step), which sets the Verlet skin's default.
  SchemeNeeds Needs() const;
  // The particle fields it keeps between steps (kdk: step_rate), before
  // Particles::FinalizeFields. Collective.
  PetscErrorCode RegisterFields(Particles &particles) const;
};

}  // namespace impactsph
