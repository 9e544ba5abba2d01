// SPDX-License-Identifier: BSD-2-Clause
// The cost of a window of a run, for the benchmark of the impact (bench/impact-bench):
// particles, steps and evaluations per t*, core-seconds per t*, the binding term of eq. (10),
// the split per log event, the halo's ghosts and traffic, and the projection of the cost to
// another resolution. Printed as "name value unit" lines. Enabled by -cost_report.
#pragma once
#include <petscsys.h>

#include <string>
#include <vector>

#include "impactsph/cases/setup.hpp"

namespace impactsph {

class CostMeter {
 public:
  // Reads -cost_report, -cost_from_t_star, -cost_project_resolution, -cost_kick_weight; turns
  // PETSc's event logging on when enabled (before any event of the run is open).
  // default_from_t_star [-].
  PetscErrorCode SetFromOptions(MPI_Comm comm, Real default_from_t_star);
  bool Enabled() const { return enabled_; }
  // Adds the per-step sampling to the integrator (after migration).
  PetscErrorCode Attach(Simulation &sim, Real t_unit);
  // Ends the window (right after the solve).
  PetscErrorCode Stop(Simulation &sim);
  // Prints the lines; resolution: D0/dx of the run. Collective.
  PetscErrorCode Print(Simulation &sim, Real resolution);

 private:
  struct Snapshot {
    double wall = 0, cpu = 0;
    Real t = 0;
    PetscInt step = 0;
    long long broadcasts = 0;
    double bytes = 0;
    std::vector<double> event_time;
    std::vector<int> event_count;
  };
  class Table;    // the report's lines, printed at once (cost_meter.cpp)
  struct Totals;  // the window's sums and maxima over ranks (cost_meter.cpp)
  PetscErrorCode Take(Simulation &sim, Snapshot *s);
  PetscErrorCode Sample(Simulation &sim);
  // The sections of Print, in its order; each adds its rows to the table.
  PetscErrorCode SumOverRanks(Simulation &sim, Totals *w) const;
  PetscErrorCode AddWindow(Simulation &sim, Real r, const Totals &w, Table *tab) const;
  PetscErrorCode AddBindingTerms(const Totals &w, Table *tab) const;
  PetscErrorCode AddEventShares(const Totals &w, Table *tab) const;
  PetscErrorCode AddHalo(const Totals &w, Table *tab) const;
  PetscErrorCode AddImplicitKicks(Simulation &sim, const Totals &w, Table *tab) const;
  PetscErrorCode AddProjection(Simulation &sim, Real r, const Totals &w, Table *tab) const;
  bool enabled_ = false, started_ = false;
  Real from_t_star_ = 0, project_to_ = 41.7, t_unit_ = 1;  // t_unit_: D0/U0 [s]
  Real kick_weight_ = 7;                                   // -cost_kick_weight [-]
  std::vector<std::string> event_names_;
  std::vector<PetscLogEvent> events_;
  Snapshot start_, end_;
  double steps_ = 0, owned_sum_ = 0, ghost_sum_ = 0, remote_sum_ = 0, ghost_max_ = 0,
         remote_max_ = 0;
  int sources_max_ = 0;
  double binding_[4] = {0, 0, 0, 0};
  // the implicit kicks of the window: this rank's rows summed, the Krylov iterations, and per
  // kick this rank's box of its rows (lo then hi per axis; reduced over ranks at the end)
  long long kicks_seen_ = 0;
  double kicks_ = 0, kick_rows_sum_ = 0, kick_iterations_ = 0;
  std::vector<double> kick_lo_, kick_hi_;
};

}  // namespace impactsph
