// SPDX-License-Identifier: BSD-2-Clause
// PetscLogEvents of impactsph, so that -log_view shows where time goes.
#pragma once
#include <petscsys.h>

namespace impactsph {

struct LogEvents {
  PetscLogEvent neighbour_search = 0;
  PetscLogEvent ghost_build = 0;
  PetscLogEvent ghost_update = 0;
  PetscLogEvent migrate = 0;
  PetscLogEvent kernel_sums = 0;
  PetscClassId classid = 0;
};

// Registers the events once (idempotent); safe to call from every entry point.
PetscErrorCode RegisterLogEvents();
const LogEvents &Events();
// The event "SPH_<name>" of a scheme unit or a step process, registered once per name.
PetscErrorCode NamedEvent(const char *name, PetscLogEvent *event);

}  // namespace impactsph
