// SPDX-License-Identifier: BSD-2-Clause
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
//   -checkpoint_file <path>  checkpoint file [checkpoint.h5; <-run_dir>/checkpoint.h5]
//   -checkpoint_keep <N>     checkpoints kept [1]: the newest is <file>, the older ones
//                            <file>.1 ... <file>.N-1, rotated by renames (each atomic)
//   -checkpoint_final <bool> also write one after the last step [false]
//   -restart <path>|latest   continue from this checkpoint, or from the newest valid one of
//                            the -checkpoint_file set (see RestartIfRequested in cases/setup.hpp)
//   -checkpoint_kill_at_step <N>  testing: rank 0 kills itself in the middle of that write
// Each file records what it is and which run wrote it (io/run_identity.hpp: kind checkpoint or
// packed state, case, dim, dx, h/dx, phases with materials and counts, the geometry options,
// the code version, in /run); LoadCheckpoint stops with a message naming any mismatch with
// the current run. Files of the older format impactsph-checkpoint-1 load with a warning.
// The case must rebuild the same domain and materials (from the same options) before the
// restart; only the particles and the run state come from the file.
#pragma once
#include <string>
#include <vector>

#include "impactsph/io/run_identity.hpp"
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
  // the file's record of the scheme (RunIdentity::physics as "option=text;..."), compared by
  // FinishRestart once the scheme is set up; has_physics false: a file written before it
  bool has_physics = false;
  std::string physics;
  // Owned particles after the restart migration, sorted by id, and every field's bytes in
  // that order (Particles::Fields() order).
  std::vector<GlobalId> ids;
  std::vector<std::vector<char>> values;
};

// Writes the current state of the integrator's swarm and TS. Call between steps (a
// post-step hook) or before Solve. Collective.
// kind is recorded in the file (a packed state is written by the packing stage); keep > 1
// rotates the older files as described above. Writes nothing when ListingOnly() (-help).
PetscErrorCode WriteCheckpoint(const char *path, Integrator &integrator,
                               StateKind kind = StateKind::Checkpoint, PetscInt keep = 1);

// Replaces the swarm's particles (any present are discarded) by those of the checkpoint,
// split evenly over the ranks and migrated on domain (which must be set up); fills *state
// (pending = true). The file must be of kind expect and match the current run's record
// (CurrentRun); errors name the option (e.g. -restart), the file and the mismatch. Collective.
PetscErrorCode LoadCheckpoint(const char *path, Particles &particles, const Domain &domain,
                              RestartState *state, StateKind expect = StateKind::Checkpoint,
                              const char *option = "-restart");

// The newest valid checkpoint (largest step) among <file> and its rotated copies <file>.N:
// one that opens, has a step and whose datasets match their checksums (a newest one
// damaged in place is skipped, with a line saying so, for the one before); empty when there
// is none. Collective.
PetscErrorCode FindLatestCheckpoint(MPI_Comm comm, const std::string &file, std::string *latest,
                                    PetscInt *step);
// The value of -checkpoint_file (default checkpoint.h5).
PetscErrorCode CheckpointFileOption(std::string *file);

// After Integrator::Setup: restores time, step number, dt (TSSetTime, TSSetStepNumber,
// TSSetTimeStep), the MassBookkeeping and the checkpointed field values. Collective.
PetscErrorCode FinishRestart(RestartState *state, Integrator &integrator);

// Reads the section `name` written from Integrator::AddCheckpointState; *found = false when
// the checkpoint has none (e.g. written by a case without that module). Collective.
PetscErrorCode ReadCheckpointState(MPI_Comm comm, const char *path, const char *name,
                                   StateSection *section, PetscBool *found);

// Reads -checkpoint_every, -checkpoint_file, -checkpoint_keep, -checkpoint_final and, when
// checkpoints are enabled, checks the path, creates its directory and adds a post-step hook.
// Collective.
PetscErrorCode AttachCheckpoints(Integrator &integrator);

}  // namespace impactsph
