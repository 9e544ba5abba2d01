// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/impact/diagnostics/cost_meter.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>

#include "impactsph/core/options.hpp"
#include "impactsph/physics/terms.hpp"
#include "impactsph/physics/timestep.hpp"

namespace impactsph {

namespace {

double ThreadCpu() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

const char *const kBindingNames[] = {"convection", "viscosity", "surface_tension", "acceleration"};

}  // namespace

PetscErrorCode CostMeter::SetFromOptions(MPI_Comm comm, Real default_from_t_star) {
  PetscFunctionBeginUser;
  PetscBool on = PETSC_FALSE, from_set = PETSC_FALSE;
  from_t_star_ = default_from_t_star;
  PetscOptionsBegin(comm, nullptr, "Cost of the run (benchmark of the impact)", "impactsph");
  PetscCall(OptionsBool(
      "-cost_report",
      "Print the cost of the window (cost_* lines): steps, evaluations, core-seconds per t*, "
      "event split, ghosts, projection",
      "CostMeter", on, &on, nullptr));
  PetscCall(
      OptionsReal("-cost_from_t_star",
                  "Start of the measured window in t* = U0 t / D0 [-] (default: first contact)",
                  "CostMeter", from_t_star_, &from_t_star_, &from_set));
  PetscCall(OptionsReal("-cost_project_resolution", "Resolution D0/dx of the projected cost [-]",
                        "CostMeter", project_to_, &project_to_, nullptr));
  PetscCall(OptionsReal(
      "-cost_kick_weight",
      "Cost of an implicit kick's row in explicit particle evaluations, for the ranks' loads "
      "(cost_implicit_weighted_load_imbalance) [-] (measured 7.0 at D0/dx 10, 1 rank)",
      "CostMeter", kick_weight_, &kick_weight_, nullptr));
  PetscOptionsEnd();
  PetscCheck(std::isfinite(kick_weight_) && kick_weight_ >= 0 && kick_weight_ <= 1000, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-cost_kick_weight must be in [0, 1000], got %g",
             (double)kick_weight_);
  PetscCheck(!from_set || IsFiniteNonNegative(from_t_star_), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-cost_from_t_star must be finite and >= 0, got %g", (double)from_t_star_);
  PetscCheck(IsFinitePositive(project_to_) && project_to_ <= 1000, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-cost_project_resolution must be in (0, 1000] (D0/dx), got %g", (double)project_to_);
  enabled_ = on;
  if (enabled_) PetscCall(PetscLogDefaultBegin());  // the event split needs logging (as -log_view)
  PetscFunctionReturn(0);
}

PetscErrorCode CostMeter::Take(Simulation &sim, Snapshot *s) {
  PetscFunctionBeginUser;
  s->wall = MPI_Wtime();
  s->cpu = ThreadCpu();
  s->t = sim.integrator.Time();
  s->step = sim.integrator.StepNumber();
  Halo &halo = sim.scheme.GetNeighbourhood().GetHalo();
  s->broadcasts = halo.Broadcasts();
  s->bytes = halo.BytesReceived();
  s->event_time.resize(events_.size());
  s->event_count.resize(events_.size());
  for (size_t k = 0; k < events_.size(); ++k) {
    PetscEventPerfInfo info;
    PetscCall(PetscLogEventGetPerfInfo(0, events_[k], &info));
    s->event_time[k] = info.time;
    s->event_count[k] = info.count;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CostMeter::Sample(Simulation &sim) {
  PetscFunctionBeginUser;
  if (!started_) {
    if (sim.integrator.Time() < from_t_star_ * t_unit_) PetscFunctionReturn(0);
    // Events: PETSc's step and right-hand side, the engine's, the scheme's units, the step
    // processes.
    event_names_ = {"TSStep",         "TSFunctionEval", "SPHNeighbours",
                    "SPHGhostUpdate", "SPHGhostBuild",  "SPHMigrate"};
    for (const auto &u : sim.scheme.Units())
      event_names_.push_back(std::string("SPH_") + u->Name());
    for (const char *p :
         {"SPH_openings", "SPH_impact_diagnostics", "SPH_snapshots", "SPH_checkpoint"})
      event_names_.push_back(p);
    // the implicit paths: kdk's kick (its Jacobian and Krylov solve inside), IMEX's stages
    for (const char *p : {"SPH_implicit_viscous_kick", "SPH_implicit_stage",
                          "SPH_implicit_jacobian", "SPH_implicit_matrix", "KSPSolve"})
      event_names_.push_back(p);
    events_.clear();
    std::vector<std::string> found;
    for (const auto &name : event_names_) {
      PetscLogEvent ev = -1;
      PetscCall(PetscLogEventGetId(name.c_str(), &ev));
      if (ev < 0) continue;
      events_.push_back(ev);
      found.push_back(name);
    }
    event_names_ = found;
    PetscCall(Take(sim, &start_));
    kicks_seen_ = sim.integrator.LastKick().kicks;
    started_ = true;
    PetscFunctionReturn(0);
  }
  const Integrator::KickStats &kick = sim.integrator.LastKick();
  if (kick.kicks != kicks_seen_) {  // a kick in this step (kdk: one per step)
    kicks_seen_ = kick.kicks;
    kicks_ += 1;
    kick_rows_sum_ += kick.rows;
    kick_iterations_ += kick.iterations;
    for (int d = 0; d < 3; ++d) {
      const bool any = kick.rows > 0 && d < sim.domain.Dim();
      kick_lo_.push_back(any ? kick.lo[d] : INFINITY);
      kick_hi_.push_back(any ? kick.hi[d] : -INFINITY);
    }
  }
  Neighbourhood &nb = sim.scheme.GetNeighbourhood();
  const double ghosts = nb.NumGhosts(), remote = nb.GetHalo().NumRemoteGhosts();
  steps_ += 1;
  owned_sum_ += nb.NumOwned();
  ghost_sum_ += ghosts;
  remote_sum_ += remote;
  ghost_max_ = std::max(ghost_max_, ghosts);
  remote_max_ = std::max(remote_max_, remote);
  sources_max_ = std::max(sources_max_, nb.GetHalo().NumSourceRanks());
  const int b = sim.integrator.LastLimit().binding;
  if (b >= 0 && b < 4) binding_[b] += 1;
  PetscFunctionReturn(0);
}

PetscErrorCode CostMeter::Attach(Simulation &sim, Real t_unit) {
  PetscFunctionBeginUser;
  t_unit_ = t_unit;
  if (!enabled_) PetscFunctionReturn(0);
  PetscCall(sim.integrator.AddProcess(StepStage::kAfterMigration, "",
                                      [this, &sim](Integrator &) { return Sample(sim); }));
  PetscFunctionReturn(0);
}

PetscErrorCode CostMeter::Stop(Simulation &sim) {
  PetscFunctionBeginUser;
  if (enabled_ && started_) PetscCall(Take(sim, &end_));
  PetscFunctionReturn(0);
}

// The report's lines in order: rows "cost_<name> <value> <unit>" and comment lines, collected
// by the sections of Print and printed at once (rank 0).
class CostMeter::Table {
 public:
  // A row with a number, printed %.6e.
  PetscErrorCode Row(const std::string &name, double value, const char *unit) {
    char v[32];
    PetscFunctionBeginUser;
    PetscCall(PetscSNPrintf(v, sizeof v, "%.6e", value));
    Word(name, v, unit);
    PetscFunctionReturn(0);
  }
  // A row whose value is a word (the name of a term).
  void Word(const std::string &name, const char *value, const char *unit) {
    lines_.push_back("cost_" + name + " " + value + " " + unit + "\n");
  }
  void Comment(const char *line) { lines_.push_back(line); }  // with its "# " and newline
  PetscErrorCode Print(MPI_Comm comm) const {
    PetscFunctionBeginUser;
    for (const std::string &line : lines_) PetscCall(PetscPrintf(comm, "%s", line.c_str()));
    PetscFunctionReturn(0);
  }

 private:
  std::vector<std::string> lines_;
};

// The window's sums and maxima over ranks and the rates of the report.
struct CostMeter::Totals {
  MPI_Comm comm;
  PetscMPIInt ranks;
  double steps, span, N, evals;  // steps, window in t*, mean particles, right-hand sides
  double wall, cpu, core_s;      // wall (max over ranks) [s], CPU summed, wall x ranks [core-s]
  double rate, rate_cpu;         // particle evaluations per core-second, of wall and of CPU
  double owned_max, ghosts_sum, ghosts_max, remote_sum, remote_max, sources_max, bytes_sum,
      bytes_max;  // over the window's steps (owned, ghosts, remote) or its evaluations (bytes)
};

PetscErrorCode CostMeter::SumOverRanks(Simulation &sim, Totals *w) const {
  PetscFunctionBeginUser;
  MPI_Comm comm = sim.domain.Comm();
  w->comm = comm;
  PetscCallMPI(MPI_Comm_size(comm, &w->ranks));
  const Snapshot &end = end_;
  double loc[6] = {owned_sum_,
                   ghost_sum_,
                   remote_sum_,
                   end.cpu - start_.cpu,
                   end.bytes - start_.bytes,
                   end.wall - start_.wall};
  double sum[6], mx[6];
  PetscCallMPI(MPI_Allreduce(loc, sum, 6, MPI_DOUBLE, MPI_SUM, comm));
  double lmx[5] = {ghost_max_, remote_max_, (double)sources_max_, end.bytes - start_.bytes,
                   owned_sum_},
         gmx[5];
  PetscCallMPI(MPI_Allreduce(lmx, gmx, 5, MPI_DOUBLE, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(loc, mx, 6, MPI_DOUBLE, MPI_MAX, comm));
  w->wall = mx[5];
  w->cpu = sum[3];
  w->steps = steps_;
  w->span = (end.t - start_.t) / t_unit_;
  w->N = w->steps > 0 ? sum[0] / w->steps : 0;
  int fe = -1;
  for (size_t k = 0; k < event_names_.size(); ++k)
    if (event_names_[k] == "TSFunctionEval") fe = (int)k;
  w->evals = fe >= 0 ? end.event_count[fe] - start_.event_count[fe] : 3 * w->steps;
  w->core_s = w->wall * w->ranks;
  w->rate = w->N * w->evals / w->core_s;
  w->rate_cpu = w->N * w->evals / w->cpu;
  w->ghosts_sum = sum[1];
  w->remote_sum = sum[2];
  w->bytes_sum = sum[4];
  w->ghosts_max = gmx[0];
  w->remote_max = gmx[1];
  w->sources_max = gmx[2];
  w->bytes_max = gmx[3];
  w->owned_max = gmx[4];
  PetscFunctionReturn(0);
}

// The window, the run's size, and its rates per t* and per core-second.
PetscErrorCode CostMeter::AddWindow(Simulation &sim, Real r, const Totals &w, Table *tab) const {
  PetscFunctionBeginUser;
  char head[256];
  PetscCall(PetscSNPrintf(
      head, sizeof head,
      "# cost: window t* %.4f .. %.4f (%d steps) on %d ranks; core-seconds = wall x ranks\n",
      (double)(start_.t / t_unit_), (double)(end_.t / t_unit_), (int)w.steps, (int)w.ranks));
  tab->Comment(head);
  PetscCall(tab->Row("resolution", r, "D0/dx"));
  PetscCall(tab->Row("ranks", w.ranks, "-"));
  const char *grid[3] = {"process_grid_x", "process_grid_y", "process_grid_z"};
  for (int d = 0; d < 3; ++d) PetscCall(tab->Row(grid[d], sim.domain.ProcGrid(d), "ranks"));
  PetscCall(tab->Row("window_t_star", w.span, "-"));
  PetscCall(tab->Row("particles", w.N, "-"));
  PetscCall(tab->Row("dx", sim.cfg.dx, "m"));
  const char *extent[3] = {"domain_extent_x", "domain_extent_y", "domain_extent_z"};
  for (int d = 0; d < sim.domain.Dim(); ++d)
    PetscCall(tab->Row(extent[d], sim.domain.Upper()[d] - sim.domain.Lower()[d], "m"));
  const double steps = w.steps, span = w.span, evals = w.evals;
  PetscCall(tab->Row("steps_per_t_star", steps / span, "1/t*"));
  PetscCall(tab->Row("evaluations_per_t_star", evals / span, "1/t*"));
  PetscCall(tab->Row("evaluations_per_step", evals / std::max(steps, 1.0), "-"));
  PetscCall(tab->Row("dt_mean", (end_.t - start_.t) / std::max(steps, 1.0), "s"));
  PetscCall(tab->Row("core_seconds_per_t_star", w.core_s / span, "core-s/t*"));
  PetscCall(tab->Row("cpu_seconds_per_t_star", w.cpu / span, "core-s/t*"));
  PetscCall(tab->Row("job_rhs_rate", w.rate, "particles/s/core"));
  PetscCall(tab->Row("job_rhs_rate_cpu", w.rate_cpu, "particles/s/core"));
  PetscFunctionReturn(0);
}

// The term of eq. (10) that bound the step most often, and each term's share of the steps.
PetscErrorCode CostMeter::AddBindingTerms(const Totals &w, Table *tab) const {
  PetscFunctionBeginUser;
  int bind = 0;
  for (int k = 1; k < 4; ++k)
    if (binding_[k] > binding_[bind]) bind = k;
  tab->Word("binding_term", kBindingNames[bind],
            "(eq. 10, most steps; rank 0's view of the global minimum)");
  for (int k = 0; k < 4; ++k)
    PetscCall(tab->Row(std::string("binding_share_") + kBindingNames[k],
                       binding_[k] / std::max(w.steps, 1.0), "-"));
  PetscFunctionReturn(0);
}

// Per event: inclusive time (nested events overlap), maximum over ranks, as a share of the wall
// time. Collective.
PetscErrorCode CostMeter::AddEventShares(const Totals &w, Table *tab) const {
  PetscFunctionBeginUser;
  for (size_t k = 0; k < event_names_.size(); ++k) {
    double t = end_.event_time[k] - start_.event_time[k], tmax;
    PetscCallMPI(MPI_Allreduce(&t, &tmax, 1, MPI_DOUBLE, MPI_MAX, w.comm));
    PetscCall(tab->Row("event_" + event_names_[k] + "_share", tmax / w.wall, "-"));
  }
  PetscFunctionReturn(0);
}

// Halo: ghosts per rank, messages, bytes received from other ranks per evaluation.
PetscErrorCode CostMeter::AddHalo(const Totals &w, Table *tab) const {
  PetscFunctionBeginUser;
  const double steps = w.steps, evals = w.evals, N = w.N, P = w.ranks;
  const double bcasts = (double)(end_.broadcasts - start_.broadcasts);
  PetscCall(tab->Row("owned_per_rank_max", w.owned_max / std::max(steps, 1.0), "-"));
  PetscCall(tab->Row("load_imbalance", N > 0 ? w.owned_max / std::max(steps, 1.0) / (N / P) : 1.0,
                     "max/mean"));
  PetscCall(tab->Row("ghosts_per_rank_mean", w.ghosts_sum / std::max(steps, 1.0) / P, "-"));
  PetscCall(tab->Row("ghosts_per_rank_max", w.ghosts_max, "-"));
  PetscCall(tab->Row("remote_ghosts_per_rank_mean", w.remote_sum / std::max(steps, 1.0) / P, "-"));
  PetscCall(tab->Row("remote_ghosts_per_rank_max", w.remote_max, "-"));
  PetscCall(tab->Row("source_ranks_max", w.sources_max, "-"));
  PetscCall(tab->Row("halo_broadcasts_per_evaluation", bcasts / std::max(evals, 1.0), "-"));
  PetscCall(tab->Row("halo_bytes_per_evaluation_per_rank_mean",
                     w.bytes_sum / std::max(evals, 1.0) / P, "B"));
  PetscCall(
      tab->Row("halo_bytes_per_evaluation_per_rank_max", w.bytes_max / std::max(evals, 1.0), "B"));
  PetscFunctionReturn(0);
}

// Implicit kicks: rows per kick (all ranks, the most loaded rank), the rows' bounding box
// (extent and centre, means over the kicks), Krylov iterations per kick. The kick's rows sit
// where the droplet is, so on many ranks a few do its work (bench/scaling-model). Collective.
PetscErrorCode CostMeter::AddImplicitKicks(Simulation &sim, const Totals &w, Table *tab) const {
  PetscFunctionBeginUser;
  MPI_Comm comm = w.comm;
  const double steps = w.steps, P = w.ranks;
  double rows_tot = 0, rows_max = 0;
  PetscCallMPI(MPI_Allreduce(&kick_rows_sum_, &rows_tot, 1, MPI_DOUBLE, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(&kick_rows_sum_, &rows_max, 1, MPI_DOUBLE, MPI_MAX, comm));
  const size_t nk = kick_lo_.size();
  std::vector<double> lo(nk), hi(nk);
  PetscCallMPI(MPI_Allreduce(kick_lo_.data(), lo.data(), (int)nk, MPI_DOUBLE, MPI_MIN, comm));
  PetscCallMPI(MPI_Allreduce(kick_hi_.data(), hi.data(), (int)nk, MPI_DOUBLE, MPI_MAX, comm));
  double ext[3] = {0, 0, 0}, mid[3] = {0, 0, 0}, with_rows = 0;
  for (size_t k = 0; k + 2 < nk; k += 3) {
    if (!(hi[k] >= lo[k])) continue;  // no rows on any rank at this kick
    with_rows += 1;
    for (int d = 0; d < 3; ++d) {
      if (!(hi[k + d] >= lo[k + d])) continue;
      ext[d] += hi[k + d] - lo[k + d];
      mid[d] += 0.5 * (hi[k + d] + lo[k + d]) - sim.domain.Lower()[d];
    }
  }
  PetscCall(tab->Row("implicit_kicks_per_step", kicks_ / std::max(steps, 1.0), "-"));
  PetscCall(tab->Row("implicit_rows_mean", rows_tot / kicks_, "-"));
  PetscCall(tab->Row("implicit_rows_per_rank_max", rows_max / kicks_, "-"));
  PetscCall(tab->Row("implicit_rows_imbalance", rows_tot > 0 ? rows_max / (rows_tot / P) : 1.0,
                     "max/mean"));
  // the load of a rank in explicit particle evaluations, owned + w rows (w: -cost_kick_weight),
  // most loaded over the mean
  double load = owned_sum_ / std::max(steps, 1.0) + kick_weight_ * kick_rows_sum_ / kicks_,
         load_max = 0, load_sum = 0;
  PetscCallMPI(MPI_Allreduce(&load, &load_max, 1, MPI_DOUBLE, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(&load, &load_sum, 1, MPI_DOUBLE, MPI_SUM, comm));
  PetscCall(tab->Row("implicit_weighted_load_imbalance",
                     load_sum > 0 ? load_max / (load_sum / P) : 1.0, "max/mean"));
  const char *names[3] = {"implicit_extent_x", "implicit_extent_y", "implicit_extent_z"};
  const char *centres[3] = {"implicit_centre_x", "implicit_centre_y",
                            "implicit_centre_z"};  // from the domain's lower corner
  for (int d = 0; d < 3; ++d)
    PetscCall(tab->Row(names[d], with_rows > 0 ? ext[d] / with_rows : 0.0, "m"));
  for (int d = 0; d < 3; ++d)
    PetscCall(tab->Row(centres[d], with_rows > 0 ? mid[d] / with_rows : 0.0, "m"));
  PetscCall(tab->Row("implicit_ksp_iterations_per_kick", kick_iterations_ / kicks_, "-"));
  PetscFunctionReturn(0);
}

// Projection. Step bounds of eq. (10) at rest: acoustic C1 h/(c + U0) ~ dx, viscous
// C2 h^2/nu ~ dx^2, surface tension C3 (rho h^3/(2 pi sigma))^1/2 ~ dx^1.5.
PetscErrorCode CostMeter::AddProjection(Simulation &sim, Real r, const Totals &w,
                                        Table *tab) const {
  PetscFunctionBeginUser;
  const TimeStepConstants &k = sim.integrator.Constants();
  const Real h = sim.scheme.Kernel().H(), U0 = sim.cfg.dx * r / t_unit_;
  Real dta = INFINITY, dtv = INFINITY, dts = INFINITY;
  const auto &phases = sim.materials.Phases();
  std::vector<char> implicit(phases.size(),
                             0);  // IMEX: the implicit phases' viscosity leaves eq. (10)
  if (sim.scheme.Imex()) {
    bool some_explicit = false;
    PetscCall(ReadImplicitPhases(w.comm, sim.materials, &implicit, &some_explicit));
  }
  for (size_t i = 0; i < phases.size(); ++i) {
    const Phase &ph = phases[i];
    if (ph.IsWall()) continue;
    dta = std::min(dta, ConvectionStep(k, h, U0, ph.c));
    if (ph.mu > 0 && !implicit[i]) dtv = std::min(dtv, ViscousStep(k, h, ph.mu / ph.rho0));
    const Real sigma = sim.materials.SigmaMax((int)i);
    if (sigma > 0) dts = std::min(dts, SurfaceTensionStep(k, h, ph.rho0, sigma));
  }
  const Real s = r / project_to_;
  const Real dt_r = std::min({dta, dtv, dts}),
             dt_p = std::min({dta * s, dtv * s * s, dts * s * std::sqrt(s)});
  PetscCall(tab->Row("dt_bound_acoustic", dta, "s"));
  PetscCall(tab->Row("dt_bound_viscous", dtv, "s"));
  PetscCall(tab->Row("dt_bound_surface_tension", dts, "s"));
  const double q = project_to_ / r, steps = w.steps;
  const double N_p = w.N * q * q * q, steps_p = steps / w.span * dt_r / dt_p,
               evals_p = steps_p * w.evals / std::max(steps, 1.0);
  char rule[512];
  PetscCall(PetscSNPrintf(
      rule, sizeof rule,
      "# projection to D0/dx = %g: N = N_r (%g/r)^3; dt = min(dt_ac s, dt_visc s^2, dt_st s^1.5) "
      "(implicit viscosity, IMEX or kdk: dt_visc of the explicit phases only), s = r/%g; "
      "steps/t* = steps_r/t* x dt_r/dt; core-h/t* = N x evaluations/t* / job_rhs_rate / 3600\n",
      (double)project_to_, (double)project_to_, (double)project_to_));
  tab->Comment(rule);
  PetscCall(tab->Row("projected_resolution", project_to_, "D0/dx"));
  PetscCall(tab->Row("projected_particles", N_p, "-"));
  PetscCall(tab->Row("projected_steps_per_t_star", steps_p, "1/t*"));
  PetscCall(tab->Row("projected_evaluations_per_t_star", evals_p, "1/t*"));
  tab->Word("projected_binding_term",
            dt_p == dta * s       ? "convection"
            : dt_p == dtv * s * s ? "viscosity"
                                  : "surface_tension",
            "-");
  PetscCall(
      tab->Row("projected_core_hours_per_t_star", N_p * evals_p / w.rate / 3600, "core-h/t*"));
  PetscCall(tab->Row("projected_core_hours_per_t_star_cpu", N_p * evals_p / w.rate_cpu / 3600,
                     "core-h/t*"));
  PetscFunctionReturn(0);
}

PetscErrorCode CostMeter::Print(Simulation &sim, Real r) {
  PetscFunctionBeginUser;
  if (!enabled_) PetscFunctionReturn(0);
  if (!started_) {
    PetscCall(PetscPrintf(sim.domain.Comm(), "# cost: the run ended before the window (t* >= %g)\n",
                          (double)from_t_star_));
    PetscFunctionReturn(0);
  }
  Totals w;
  PetscCall(SumOverRanks(sim, &w));
  Table tab;
  PetscCall(AddWindow(sim, r, w, &tab));
  PetscCall(AddBindingTerms(w, &tab));
  PetscCall(AddEventShares(w, &tab));
  PetscCall(AddHalo(w, &tab));
  if (kicks_ > 0) PetscCall(AddImplicitKicks(sim, w, &tab));
  PetscCall(AddProjection(sim, r, w, &tab));
  PetscCall(tab.Print(w.comm));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
