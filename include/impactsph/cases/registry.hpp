// SPDX-License-Identifier: BSD-2-Clause
// What a case is to the application (-case NAME): one function that reads its options, sets up
// particles, runs and reports. The cases live in their packages (impact/, verification/); the
// application's table of them is src/app/cases.cpp.
#pragma once
#include "impactsph/core/types.hpp"

namespace impactsph {

// How a case that returned without error ended: stopped before its end time (a step limit,
// a signal, -max_wall_time) with its partial outputs and a checkpoint written. The
// application then exits with kExitStopped (time/stop_request.hpp) instead of 0.
struct RunOutcome {
  bool stopped = false;
};

struct CaseEntry {
  const char *name;
  const char *help;
  PetscErrorCode (*run)(MPI_Comm comm, RunOutcome *outcome);
};

}  // namespace impactsph
