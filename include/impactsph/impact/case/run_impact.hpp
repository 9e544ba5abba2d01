// SPDX-License-Identifier: BSD-2-Clause
// The impact package's case (-case impact): a viscous droplet (molten sand) impacting a no-slip
// plate in a gas, Sections 2.2-2.3 and 4 (src/impact/case/).
#pragma once
#include "impactsph/cases/registry.hpp"

namespace impactsph {

PetscErrorCode RunImpact(MPI_Comm comm, RunOutcome *outcome);

}  // namespace impactsph
