// SPDX-License-Identifier: BSD-2-Clause
// Particle snapshots for ParaView. At the chosen steps every particle field of the swarm
// (position [m], velocity [m/s], mass [kg], volume [m^3], density [kg/m^3], pressure [Pa],
// phase [-], id [-], and any field registered with Particles::RegisterField) is written in
// parallel into ONE HDF5 file <dir>/<basename>.h5, one group per output:
//   /step_00000042/<field>   [N] or [N, bs], rows in rank order (the order is arbitrary:
//                            match particles across snapshots by id)
//   group attributes         time [s], step [-], dt [s] (the next step), particles [-],
//                            phase_names: the phases' names in the order of their phase values
//                            ("gas,sand,plate,top": phase 1 is sand), as given to -phases
// Real fields are doubles (PETSc VecView); phase is int32 and id int64 (exact; PetscInt is
// 32-bit in this build, so PETSc's IS I/O cannot hold 64-bit ids).
// Rank 0 then rewrites <dir>/<basename>.xmf from the groups present in the file: an XDMF
// temporal collection of Polyvertex grids whose DataItems point at <basename>.h5:/group/field;
// ParaView opens it as a time series (position is the geometry, the rest point data).
// Options (prefix -output_):
//   -output_interval <s>    simulated time between snapshots [s] (0: off), written at the
//                           first step at or after each multiple of the interval
//   -output_every <N>       steps between snapshots (0: off); give one of the two
//   -output_dir <path>      directory (created) [.]; -output_basename <name> [particles]
//   -output_fields <a,b>    subset of the fields (position and id are always written) [all]
//   -output_final <bool>    also write the state of the last step [true]
// The initial state (step 0) is written when a run starts; a restarted run appends to the
// existing file after removing any group later than the restart step.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "impactsph/time/integrator.hpp"

namespace impactsph {

struct SnapshotOptions {
  std::string dir = ".";
  std::string basename = "particles";
  Real interval = 0;   // [s]
  PetscInt every = 0;  // [steps]
  bool final = true;
  std::vector<std::string> fields;  // empty: every field
  bool Enabled() const { return interval > 0 || every > 0; }
  // Reads the -output_* options; errors name the option and its allowed range. Collective.
  PetscErrorCode SetFromOptions(MPI_Comm comm, const Particles &particles);
};

class SnapshotWriter {
 public:
  // Prepares the directory and file. first_step > 0 (a restart) appends to an existing file
  // and removes its groups later than first_step. Collective.
  PetscErrorCode Setup(const SnapshotOptions &opt, const Particles &particles, PetscInt first_step,
                       Real first_time);
  // Writes group /step_<step> and refreshes the XDMF file. Collective.
  PetscErrorCode Write(PetscInt step, Real t, Real dt);
  // Comma-separated phase names written with every later step (empty: none written).
  void SetPhaseNames(const std::string &names) { phase_names_ = names; }
  // The post-step decision: writes when the step or time is due, or at the last step.
  PetscErrorCode MaybeWrite(Integrator &integrator);
  const std::string &H5Path() const { return h5_; }
  const std::string &XdmfPath() const { return xmf_; }
  PetscInt Written() const { return written_; }
  double Seconds() const { return seconds_; }  // wall time spent writing [s]

 private:
  SnapshotOptions opt_;
  const Particles *particles_ = nullptr;
  std::string h5_, xmf_, h5_name_, phase_names_;
  bool file_exists_ = false;
  Real next_time_ = 0;
  PetscInt last_step_ = -1, written_ = 0;
  double seconds_ = 0;
};

// Reads the -output_* options and, when snapshots are enabled, writes the current state
// (at step 0) and adds a post-step hook. Call after Integrator::Setup (and after a restart
// has been applied). *writer (may be null) gives access to the writer. Collective.
PetscErrorCode AttachSnapshots(Integrator &integrator,
                               std::shared_ptr<SnapshotWriter> *writer = nullptr);

// True in a post-step hook after the last step of the TS (max steps or max time reached).
PetscErrorCode IsLastStep(Integrator &integrator, bool *last);

// Rank 0 only (serial HDF5): rewrites the XDMF file xmf_path listing every /step_* group of
// h5_path (referenced by h5_name, relative to the XDMF file's directory).
PetscErrorCode WriteXdmf(const std::string &h5_path, const std::string &h5_name,
                         const std::string &xmf_path);

}  // namespace impactsph
