// SPDX-License-Identifier: BSD-2-Clause
// A case package outside the engine (issue 36): a 2D viscous droplet released a few particle
// spacings above an inclined no-slip plate, falling onto it and sliding down. It is built on
// libimpactsph (impactsph::core) alone, with no edit of the engine and nothing of the impact or
// verification packages: the set-up of cases/setup.hpp, the engine's wall unit, its integrator
// processes and its exact sums. Its options carry the prefix -incline_ (-help lists them).
#pragma once
#include "impactsph/cases/registry.hpp"

namespace incline {

// The run function, in the form of impactsph::CaseEntry::run: an application could list it in
// its table of cases; this package runs it from its own main (inclined_droplet_main.cpp).
// Prints the checked values on lines starting with "INCLINE" (%.17g, the same bits on any
// number of ranks) and returns an error when a check fails. Collective.
PetscErrorCode RunInclinedDroplet(MPI_Comm comm, impactsph::RunOutcome *outcome);

}  // namespace incline
