// SPDX-License-Identifier: BSD-2-Clause
// The verification package's cases (-case NAME, src/verification/): flows with known answers
// that check the scheme, each printing VERIFY lines against its tolerances (verify.hpp).
#pragma once
#include "impactsph/cases/registry.hpp"

namespace impactsph {

PetscErrorCode RunOperatorDemoCase(MPI_Comm comm, RunOutcome *outcome);
PetscErrorCode RunPoiseuille2D(MPI_Comm comm, RunOutcome *outcome);
PetscErrorCode RunSquareDroplet2D(MPI_Comm comm, RunOutcome *outcome);
PetscErrorCode RunSquareDroplet3D(MPI_Comm comm, RunOutcome *outcome);
PetscErrorCode RunOscillatingDroplet2D(MPI_Comm comm, RunOutcome *outcome);
PetscErrorCode RunOscillatingDroplet3D(MPI_Comm comm, RunOutcome *outcome);
PetscErrorCode RunCapillaryWave2D(MPI_Comm comm, RunOutcome *outcome);
PetscErrorCode RunCouette2D(MPI_Comm comm, RunOutcome *outcome);
PetscErrorCode RunTaylorGreen2D(MPI_Comm comm, RunOutcome *outcome);
PetscErrorCode RunTwoPhasePoiseuille2D(MPI_Comm comm, RunOutcome *outcome);
PetscErrorCode RunHydrostatic2D(MPI_Comm comm, RunOutcome *outcome);

}  // namespace impactsph
