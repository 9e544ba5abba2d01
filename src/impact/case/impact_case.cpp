// SPDX-License-Identifier: BSD-2-Clause
// Impact of a viscous droplet (molten sand, Table 3; liquids of Table 2) on a no-slip
// plate with the surrounding gas as a second SPH phase: the set-up of Sections 2.2-2.3
// and 4 — the domain of Figure 2 with its inlet tube and side outflow, a sphere or a
// rotated cube (Section 4.3), normal or oblique impact (Section 4.4).
#include "impact_case.hpp"

#include <cmath>

#include "impactsph/cases/registry.hpp"
#include "impactsph/impact/case/run_impact.hpp"
#include "impactsph/impact/setup/openings_layout.hpp"
#include "impactsph/io/checkpoint.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/io/run_dir.hpp"

namespace impactsph {

PetscErrorCode RunImpact(MPI_Comm comm, RunOutcome *outcome) {
  PetscFunctionBeginUser;
  ImpactCase c(comm);
  PetscCall(c.Run(outcome));
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactCase::Run(RunOutcome *outcome) {
  PetscFunctionBeginUser;
  PetscCall(ReadOptions());
  // first contact: the lowest point starts gap dx above the plate, approaching at U0 cos(theta)
  PetscCall(cost_.SetFromOptions(
      comm_, P_.gap_over_dx / (P_.resolution * std::cos(P_.theta_deg * M_PI / 180))));
  PetscCall(BuildGeometry());
  PetscCall(PlaceParticles());
  PetscCall(PlaceTheDroplet());
  PetscCall(AttachProcesses());
  PetscCall(PrintInputs());
  PetscCall(sim_.Prepare(t_end_, P_.U0));  // scheme and integrator (cases/setup.hpp)
  PetscCall(AttachOutput(sim_));           // snapshots (-output_*) and checkpoints (-checkpoint_*)
  if (restarted_) {
    count0_ = saved_counts_.ints;
    PetscCheck((PetscInt)count0_.size() == sim_.materials.NumPhases(), comm_,
               PETSC_ERR_FILE_UNEXPECTED, "-restart %s: %d phases in the checkpoint, %d in -phases",
               sim_.restart.file.c_str(), (int)count0_.size(), (int)sim_.materials.NumPhases());
  } else {
    PetscCall(CountPhases(&count0_));
    PetscCall(ReportDisorder(P_.packed[0] ? "initial_packed" : "initial_lattice"));
  }
  PetscCall(PetscPrintf(
      comm_, "# particles: droplet %lld, gas %lld, plate %lld, top and tube walls %lld\n",
      count0_[drop_], count0_[gas_], count0_[plate_], count0_[top_]));
  PetscCall(AttachDiagnostics());
  PetscCall(cost_.Attach(sim_, P_.D0 / P_.U0));
  PetscCall(CheckUnusedOptions(
      comm_));  // every option of the run has been read: report the others before the first step
  const double wall0 = MPI_Wtime();
  const Real t_start = sim_.integrator.Time();
  const PetscErrorCode failed = sim_.integrator.Solve();
  if (failed && !sim_.integrator.CollectiveFailure().empty()) {
    // every rank stopped together: the time series so far is still written (no lost result)
    diag_->SetStatus("stopped: " + sim_.integrator.CollectiveFailure() +
                     "; impact.csv and the values cover the steps before");
    diag_->SetFinal(false);
    PetscCall(PetscPrintf(
        comm_, "# impact: the run stopped (%s); writing the time series up to the stop\n",
        sim_.integrator.CollectiveFailure().c_str()));
    PetscCall(diag_->Finish());
  }
  PetscCall(failed);
  std::string stop;
  PetscCall(StoppedEarly(&stop));
  if (!stop.empty()) {  // the outputs say so, and the exit code (kExitStopped)
    diag_->SetStatus("stopped: " + stop);
    diag_->SetFinal(false);
    if (outcome) outcome->stopped = true;
    PetscCall(PetscPrintf(comm_,
                          "# impact: the run stopped before its end (%s); the values below are not "
                          "final; continue it with "
                          "-restart latest\n",
                          stop.c_str()));
  }
  const double wall = MPI_Wtime() - wall0;
  PetscCall(cost_.Stop(sim_));
  PetscCall(diag_->Finish());
  PetscCall(Report(wall, t_start));
  PetscCall(cost_.Print(sim_, P_.resolution));
  PetscFunctionReturn(0);
}

// Why the run ended before t_end (empty: it reached its end): a stop request (signal,
// -max_wall_time), -ts_max_steps, or a -ts_max_time before the case's end.
PetscErrorCode ImpactCase::StoppedEarly(std::string *why) {
  PetscFunctionBeginUser;
  Integrator &I = sim_.integrator;
  why->clear();
  const Real t = I.Time();
  if (ListingOnly() || t >= t_end_ * (1 - 1e-12))
    PetscFunctionReturn(0);  // -help takes no step on purpose
  char text[256];
  if (I.StopRequested()) {
    *why = I.StopReason();
  } else {
    PetscInt max_steps;
    PetscReal max_time;
    PetscCall(TSGetMaxSteps(I.GetTS(), &max_steps));
    PetscCall(TSGetMaxTime(I.GetTS(), &max_time));
    if (I.StepNumber() >= max_steps)
      PetscCall(PetscSNPrintf(text, sizeof text,
                              "step limit -ts_max_steps %d reached at t = %.9e s of t_end = %.9e s",
                              (int)max_steps, (double)t, (double)t_end_));
    else
      PetscCall(PetscSNPrintf(
          text, sizeof text,
          "-ts_max_time %.9e s is before the case's end t_end = %.9e s (-impact_t_star_end)",
          (double)max_time, (double)t_end_));
    *why = text;
  }
  PetscFunctionReturn(0);
}

// The processes of a step besides the scheme: the openings (before migration), closing the
// inlet after the packing flush, the flux bookkeeping of the second half, and the modules'
// checkpoint sections.
PetscErrorCode ImpactCase::AttachProcesses() {
  PetscFunctionBeginUser;
  Integrator &I = sim_.integrator;
  openings_.Setup(ImpactOpeningsLayout(P_.g), gas_, roles_.rho_gas * vp_, roles_.rho_gas, pl_.inlet,
                  pl_.top_inlet_z, pl_.next_id);
  openings_.SetInletSpeed(w_start_, 0);
  openings_.SetInletTangentialSpeed(w_t_);
  // The openings: removal beyond the outflow buffer, their units in the scheme, their
  // process before migration (zones, new inlet layers) and their checkpoint section.
  I.SetRemovalRegion([this](const Real *x) { return openings_.Removed(x); });
  std::unique_ptr<Term> buffers, outflow;
  openings_.MakeUnits(&buffers, &outflow);
  PetscCall(sim_.scheme.AddUnit(std::move(buffers)));
  PetscCall(sim_.scheme.AddUnit(std::move(outflow)));
  PetscCall(I.AddProcess(StepStage::kBeforeMigration, "openings", [this](Integrator &in) {
    return openings_.PreMigration(in.GetParticles(), sim_.materials, in.Time(), &in.Book());
  }));
  PetscCall(I.AddProcess(StepStage::kBeforeMigration, "wall_watch",
                         [this](Integrator &in) { return WatchWalls(in); }));
  I.AddCheckpointState("openings", [this](StateSection *s) { return openings_.Save(s); });
  I.AddCheckpointState("impact_settings", [this](StateSection *st) {
    st->reals = {P_.wall_penetration_depth};
    st->ints = {(long long)P_.wall_penetration};
    return PetscErrorCode(0);
  });
  I.AddCheckpointState("wall_watch", [this](StateSection *st) {
    st->reals = {deepest_in_walls_};
    st->ints = {removed_in_walls_, penetrations_};
    return PetscErrorCode(0);
  });
  if (restarted_) {
    PetscCall(ReadRestartSections());
    PetscCall(openings_.Load(comm_, saved_openings_));
  }
  if (P_.Packing()) {  // close the inlet after the flush (Section 2.3, second step)
    PetscCall(I.AddProcess(StepStage::kAfterMigration, "packing",
                           [this](Integrator &in) -> PetscErrorCode {
                             if (openings_.InletSpeed() > 0 && in.Time() >= t_flush_)
                               openings_.SetInletSpeed(0, in.Time());
                             return 0;
                           }));
  }
  // Fluxes over the second half of the run (steady once the start-up transient has passed):
  // net counts of gas through the inlet plane z_in and through the outflow radius D_w/2
  // (into the buffer: removal lags it by the buffer's transit time).
  PetscCall(I.AddProcess(StepStage::kAfterMigration, "flux_second_half",
                         [this](Integrator &in) -> PetscErrorCode {
                           if (std::isnan(t_half_) && in.Time() >= 0.5 * t_end_) {
                             t_half_ = in.Time();
                             entered_half_ = openings_.Entered();
                             outflow_half_ = openings_.OutflowCrossings();
                           }
                           return PetscErrorCode(0);
                         }));
  I.AddCheckpointState("impact", [this](StateSection *st) {
    st->reals.clear();
    st->ints = count0_;
    return PetscErrorCode(0);
  });
  I.AddCheckpointState("impact_half", [this](StateSection *st) {
    st->reals = {t_half_};
    st->ints = {entered_half_, outflow_half_};
    return PetscErrorCode(0);
  });
  PetscFunctionReturn(0);
}

// The impact diagnostics of Sections 3.2 and 4 with the run's reference values.
PetscErrorCode ImpactCase::AttachDiagnostics() {
  PetscFunctionBeginUser;
  const Phase &pd = sim_.materials.Get((int)drop_);
  ImpactReference ref;
  ref.D0 = P_.D0;
  ref.U0 = P_.U0;
  ref.theta_deg = P_.theta_deg;
  ref.tangent[0] = 1;  // u_T along +x, as the droplet's velocity
  ref.tangent[1] = 0;
  ref.dx = dx_;
  ref.z_wall = 0;
  ref.droplet_phase = drop_;
  ref.rho = pd.rho0;
  ref.mu = pd.mu;
  ref.sigma = sim_.materials.Sigma((int)gas_, (int)drop_);
  ref.rho_gas = sim_.materials.Get((int)gas_).rho0;
  ref.mu_gas = sim_.materials.Get((int)gas_).mu;
  ref.t_end = t_end_;
  ref.pressure_phases = {drop_, gas_};
  ref.label = std::string(kImpactShapeNames[P_.shape]) +
              (P_.shape == (PetscEnum)ShapeKind::Cube
                   ? " (" + std::to_string(P_.angles[0]) + "," + std::to_string(P_.angles[1]) + ")"
                   : std::string());
  diag_ = std::make_unique<ImpactDiagnostics>(ref);
  PetscCall(diag_->SetFromOptions(comm_));
  if (restarted_ && has_diag_settings_)
    PetscCall(diag_->CheckSettings(saved_diag_settings_, sim_.restart.file.c_str()));
  PetscCall(diag_->Attach(sim_.integrator, restarted_ ? &saved_diag_ : nullptr));
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactCase::PrintInputs() const {
  PetscFunctionBeginUser;
  const ImpactGeometry &g = P_.g;
  PetscCall(PetscPrintf(comm_,
                        "# impact: %s D0 = %g m, U0 = %g m/s, theta_i = %g deg, D0/dx = %g; D_in "
                        "%g, D_w %g, H_in %g, H_out %g m;"
                        " t_end = %g s (t* = %g)\n",
                        kImpactShapeNames[P_.shape], (double)P_.D0, (double)P_.U0,
                        (double)P_.theta_deg, (double)P_.resolution, (double)g.D_in, (double)g.D_w,
                        (double)g.H_in, (double)g.H_out, (double)t_end_, (double)P_.t_star_end));
  if (std::fabs(g.TopSurface() - g.H_out) >
      1e-6 * g.dx)  // the wall layers sit on the lattice of the plate
    PetscCall(PetscPrintf(comm_,
                          "# impact: the top wall's discrete surface is at z = %g m = H_out + %.3f "
                          "dx (-impact_H_out is not a whole number of dx)\n",
                          (double)g.TopSurface(), (double)((g.TopSurface() - g.H_out) / g.dx)));
  const Phase &pd = sim_.materials.Get((int)drop_);
  const Real Re = pd.rho0 * P_.U0 * P_.D0 / pd.mu;
  const Real sigma = sim_.materials.Sigma((int)gas_, (int)drop_);
  const Real We = sigma > 0 ? pd.rho0 * P_.U0 * P_.U0 * P_.D0 / sigma : INFINITY;
  PetscCall(PetscPrintf(comm_, "# Re = %.4g, We = %.4g, Oh = %.4g\n", (double)Re, (double)We,
                        (double)(std::sqrt(We) / Re)));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
