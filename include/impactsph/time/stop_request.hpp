// SPDX-License-Identifier: BSD-2-Clause
// Stopping a run early and cleanly (batch systems, Ctrl-C, wall-clock limits): SIGTERM,
// SIGINT, SIGUSR1 and SIGXCPU only set a flag (async-signal-safe); the integrator checks the
// flag and the wall clock collectively at each step boundary (StopRequests::Check), so every
// rank stops after the same step. The step then ends normally: checkpoint, impact.csv and
// summary.json (status "stopped: ...") are written, and the application exits with
// kExitStopped. A second signal while the first is pending ends the process at once.
#pragma once
#include <string>

#include "impactsph/core/types.hpp"

namespace impactsph {

// Exit status of a run that stopped before its end time with its outputs written (step
// limit, signal, wall-clock limit): resumable with -restart latest. 0 is a complete run;
// any other non-zero value an error.
constexpr int kExitStopped = 3;

// Installs the handlers (idempotent; after PetscInitialize, which installs its own) and
// notes the start of the process's clock for -max_wall_time.
void InstallStopSignals();
// MPI_Wtime() at the first InstallStopSignals (now, if none yet).
double ProcessStartWtime();
// The signal received since the handlers were installed (0: none).
int PendingStopSignal();
const char *SignalName(int signo);
// Testing: forget a received signal (a unit test that raises one).
void ClearStopSignal();

// The wall-clock budget of the process (-max_wall_time) and the collective decision.
class StopRequests {
 public:
  // Reads -max_wall_time [s] (0: none), counted from ProcessStartWtime().
  PetscErrorCode SetFromOptions(MPI_Comm comm);
  // At a step boundary (collective): a pending signal on any rank, or the wall clock within
  // the margin of the limit (twice the longest step so far plus the longest checkpoint
  // write), gives the reason to stop; empty otherwise. step_wall: this step's wall time [s].
  PetscErrorCode Check(MPI_Comm comm, double step_wall, PetscInt step, Real t, std::string *reason);
  void NoteOutputWall(double seconds) {
    output_wall_ = seconds > output_wall_ ? seconds : output_wall_;
  }
  double MaxWallTime() const { return max_wall_; }

 private:
  double start_ = 0, max_wall_ = 0, longest_step_ = 0, output_wall_ = 0;
};

}  // namespace impactsph
