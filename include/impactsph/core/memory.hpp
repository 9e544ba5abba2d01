// SPDX-License-Identifier: BSD-2-Clause
// Whether a case fits the memory of the nodes it runs on, checked before anything is
// allocated: a case too large otherwise ends in an allocation error deep inside PETSc or the
// C++ library that names no option.
#pragma once
#include <petscsys.h>

namespace impactsph {

// Memory the operating system reports as available on this rank's node (Linux: MemAvailable
// of /proc/meminfo) [bytes]; 0 where it cannot be read.
double NodeMemoryAvailable();

// particles (the whole case, spread evenly over the ranks) at bytes_per_particle must fit the
// available memory of every node (its ranks' share); else an error naming options, the
// estimate and what is available. Collective.
PetscErrorCode CheckMemoryFits(MPI_Comm comm, double particles, double bytes_per_particle,
                               const char *options);

}  // namespace impactsph
