// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/time/stop_request.hpp"

#include <petscsys.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "impactsph/core/options.hpp"

namespace impactsph {

namespace {

volatile sig_atomic_t g_stop_signal = 0;  // a signal handler can only reach process state
double g_start_wtime = -1;                // MPI_Wtime() when the handlers were installed
const int kStopSignals[] = {SIGTERM, SIGINT, SIGUSR1, SIGXCPU};

extern "C" void OnStopSignal(int signo) {
  if (g_stop_signal) {  // the second: no clean stop wanted any more
    signal(signo, SIG_DFL);
    raise(signo);
    return;
  }
  g_stop_signal = signo;
}

}  // namespace

void InstallStopSignals() {
  if (g_start_wtime < 0) g_start_wtime = MPI_Wtime();
  struct sigaction sa = {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // MPI and file calls in progress continue
  for (int s : kStopSignals) sigaction(s, &sa, nullptr);
}

int PendingStopSignal() { return (int)g_stop_signal; }
double ProcessStartWtime() { return g_start_wtime < 0 ? MPI_Wtime() : g_start_wtime; }
void ClearStopSignal() { g_stop_signal = 0; }

const char *SignalName(int signo) {
  switch (signo) {
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    case SIGUSR1:
      return "SIGUSR1";
    case SIGXCPU:
      return "SIGXCPU";
    default:
      return "a signal";
  }
}

PetscErrorCode StopRequests::SetFromOptions(MPI_Comm comm) {
  PetscFunctionBeginUser;
  start_ = ProcessStartWtime();
  PetscReal limit = max_wall_;
  PetscOptionsBegin(comm, nullptr, "Stopping early", "impactsph");
  PetscCall(
      OptionsReal("-max_wall_time",
                  "Wall-clock budget of the run [s] (0: none): the run stops in time to write a "
                  "checkpoint and its partial "
                  "outputs (status stopped, exit code 3), to be continued with -restart latest",
                  "StopRequests", limit, &limit, nullptr));
  PetscOptionsEnd();
  PetscCheck(std::isfinite((double)limit) && limit >= 0 && limit <= 1e8, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-max_wall_time must be in [0, 1e8] s (0: no limit), got %g",
             (double)limit);
  max_wall_ = (double)limit;
  PetscFunctionReturn(0);
}

PetscErrorCode StopRequests::Check(MPI_Comm comm, double step_wall, PetscInt step, Real t,
                                   std::string *reason) {
  PetscFunctionBeginUser;
  longest_step_ = std::max(longest_step_, step_wall);
  // [0] the signal (the largest number if ranks differ), [1] the wall clock past the margin
  int local[2] = {PendingStopSignal(), 0}, any[2];
  if (max_wall_ > 0)
    local[1] = MPI_Wtime() - start_ + 2 * longest_step_ + output_wall_ >= max_wall_;
  PetscCallMPI(MPI_Allreduce(local, any, 2, MPI_INT, MPI_MAX, comm));
  reason->clear();
  char text[256];
  if (any[0]) {
    PetscCall(PetscSNPrintf(text, sizeof text,
                            "signal %s received; stopped after step %d, t = %.9e s",
                            SignalName(any[0]), (int)step, (double)t));
    *reason = text;
  } else if (any[1]) {
    std::snprintf(text, sizeof text,  // not PetscSNPrintf: its %g writes 2 as "2."
                  "wall-clock limit -max_wall_time %g s: stopped after step %d, t = %.9e s, with "
                  "%.1f s left for the checkpoint",
                  max_wall_, (int)step, (double)t, max_wall_ - (MPI_Wtime() - start_));
    *reason = text;
  }
  PetscFunctionReturn(0);
}

}  // namespace impactsph
