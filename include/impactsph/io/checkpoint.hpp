// Checkpoint / restart. A checkpoint is one HDF5 file holding every particle field of the
// swarm (group /particles, as in particle_h5.hpp) and the run state in group /run:
// attributes format, time [s], step, dt [s] (the step the TS takes next), next_id, dim,
// particles, ranks (writer count), the MassBookkeeping's removed_count and removed_mass
// [kg], and its per-phase counts as int64 datasets /run/removed_per_phase, added_per_phase.
// The state of other modules registered with Integrator::AddCheckpointState (the impact
// case's inlet and initial counts, the impact diagnostics' samples) goes under /state as
// datasets <name>.reals (double) and <name>.ints (int64); ReadCheckpointState reads one back.
// It is written to <file>.tmp and renamed, so an interrupted write never destroys the last
// good checkpoint.
// Restart reads it on any number of ranks: the rows are split evenly, read, and migrated to
// their owners. Nothing in the scheme depends on the order of particles in the swarm (cell
// lists are sorted by cell then id, reductions are order-free), so a restarted run ends
// bitwise equal to the uninterrupted one (tests/io/test_restart.cpp checks it, also on
// another rank count). The fields recomputed by Integrator::Setup (volume, density,
// pressure, ...) are put back to their checkpointed values, so post-step hooks and
// monitors see exactly what the uninterrupted run saw.
// Options:
//   -checkpoint_every <N>    steps between checkpoints (0: never) [0]
//   -checkpoint_file <path>  checkpoint file, overwritten each time [checkpoint.h5]
//   -checkpoint_final <bool> also write one after the last step [false]
//   -restart <path>          continue from this checkpoint (see RestartIfRequested in
//                            cases/setup.hpp)
// The case must rebuild the same domain and materials (from the same options) before the
// restart; only the particles and the run state come from the file.
#pragma once
#include <string>
#include <vector>

#include "impactsph/time/integrator.hpp"

namespace impactsph {

// Run state read from a checkpoint, applied by FinishRestart once the TS exists.
struct RestartState {
  bool pending = false;
  std::string file;
  Real time = 0, dt = 0;  // [s]
  PetscInt step = 0;
  MassBookkeeping book;
  int written_ranks = 0;
  // Owned particles after the restart migration, sorted by id, and every field's bytes in
  // that order (Particles::Fields() order).
  std::vector<GlobalId> ids;
  std::vector<std::vector<char>> values;
};

// Writes the current state of the integrator's swarm and TS. Call between steps (a
// post-step hook) or before Solve. Collective.
PetscErrorCode WriteCheckpoint(const char *path, Integrator &integrator);

// Replaces the swarm's particles (any present are discarded) by those of the checkpoint,
// split evenly over the ranks and migrated on domain (which must be set up); fills *state
// (pending = true). Errors name a dimension, field or size mismatch. Collective.
PetscErrorCode LoadCheckpoint(const char *path, Particles &particles, const Domain &domain, RestartState *state);

// After Integrator::Setup: restores time, step number, dt (TSSetTime, TSSetStepNumber,
// TSSetTimeStep), the MassBookkeeping and the checkpointed field values. Collective.
PetscErrorCode FinishRestart(RestartState *state, Integrator &integrator);

// Reads the section `name` written from Integrator::AddCheckpointState; *found = false when
// the checkpoint has none (e.g. written by a case without that module). Collective.
PetscErrorCode ReadCheckpointState(MPI_Comm comm, const char *path, const char *name, StateSection *section, PetscBool *found);

// Reads -checkpoint_every, -checkpoint_file, -checkpoint_final and adds a post-step hook
// when checkpoints are enabled. Collective.
PetscErrorCode AttachCheckpoints(Integrator &integrator);

}  // namespace impactsph
