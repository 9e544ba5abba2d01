// SPDX-License-Identifier: BSD-2-Clause
// What the impact case measures besides the diagnostics: particle counts per phase (the exact
// mass balance), the disorder of the gas (Section 2.3) and the state at the end of the run.
#include <cmath>

#include "impact_case.hpp"
#include "impactsph/io/checkpoint.hpp"
#include "impactsph/operators/pair_loop.hpp"

namespace impactsph {

PetscErrorCode ImpactCase::CountPhases(std::vector<long long> *count) const {
  PetscFunctionBeginUser;
  const int nphase = sim_.materials.NumPhases();
  PetscInt n;
  std::vector<long long> loc(nphase, 0);
  PetscCall(sim_.particles.LocalSize(&n));
  FieldView<PetscInt> phase;
  PetscCall(phase.Get(sim_.particles, field::kPhase));
  for (PetscInt i = 0; i < n; ++i) loc[phase[i]]++;
  PetscCall(phase.Restore());
  count->assign(nphase, 0);
  PetscCallMPI(MPI_Allreduce(loc.data(), count->data(), nphase, MPI_LONG_LONG, MPI_SUM, comm_));
  PetscFunctionReturn(0);
}

// Disorder of the interior gas at the swarm's last evaluation (Integrator::Setup, or
// MeasureEndState after the run): relative spread of the volume (3) and of the pressure (7),
// and the lattice artefact itself, the cubic order of the nearest-neighbour directions n
// (pairs closer than 1.25 dx): S = (<n_x^4 + n_y^4 + n_z^4> - 3/5) / (2/5), 1 on the
// Cartesian lattice, 0 for directions without a preferred axis. Collective.
PetscErrorCode ImpactCase::ReportDisorder(const char *label) {
  PetscFunctionBeginUser;
  const PetscInt gas = gas_;
  PetscInt n;
  PetscCall(sim_.particles.LocalSize(&n));
  FieldView<PetscInt> phase, zone;
  FieldView<Real> V, p;
  PetscCall(phase.Get(sim_.particles, field::kPhase));
  PetscCall(zone.Get(sim_.particles, field::kZone));
  Real order_loc[2] = {0, 0}, order_glob[2];  // sum of n_x^4 + n_y^4 + n_z^4, pairs
  const Real rmax = 1.25 * sim_.cfg.dx;
  PairWork work;
  ForEachOwnedNeighbourhood<PairValues::kNone, true>(
      sim_.scheme.GetNeighbourhood().Cells(), sim_.scheme.Kernel(), rmax, work,
      [&](PetscInt, PetscInt i) { return phase[i] != gas || zone[i] != kInterior; },
      [&](PetscInt, PetscInt, const NeighbourList &nl, const Real *) {
        for (PetscInt j = 0; j < nl.n; ++j) {
          if (nl.r2[j] <= 0 || nl.r2[j] >= rmax * rmax) continue;
          const Real inv2 = 1 / nl.r2[j], x2 = nl.dx[j] * nl.dx[j] * inv2,
                     y2 = nl.dy[j] * nl.dy[j] * inv2, z2 = nl.dz[j] * nl.dz[j] * inv2;
          order_loc[0] += x2 * x2 + y2 * y2 + z2 * z2;
          order_loc[1] += 1;
        }
      });
  PetscCallMPI(MPI_Allreduce(order_loc, order_glob, 2, MPIU_REAL, MPI_SUM, comm_));
  PetscCall(V.Get(sim_.particles, field::kVolume));
  PetscCall(p.Get(sim_.particles, field::kPressure));
  const Phase &pg = sim_.materials.Get((int)gas);
  const Real K = pg.rho0 * pg.c * pg.c, pb = sim_.materials.BackgroundPressure();
  Real loc[5] = {0, 0, 0, 0, 0};  // n, sum V, sum V^2, sum dp, sum dp^2
  for (PetscInt i = 0; i < n; ++i) {
    if (phase[i] != gas || zone[i] != kInterior) continue;
    const Real dp = (p[i] - pb) / K;
    loc[0] += 1;
    loc[1] += V[i];
    loc[2] += V[i] * V[i];
    loc[3] += dp;
    loc[4] += dp * dp;
  }
  Real g[5];
  PetscCallMPI(MPI_Allreduce(loc, g, 5, MPIU_REAL, MPI_SUM, comm_));
  const Real meanV = g[1] / g[0], sdV = std::sqrt(std::max<Real>(g[2] / g[0] - meanV * meanV, 0));
  const Real meanp = g[3] / g[0], sdp = std::sqrt(std::max<Real>(g[4] / g[0] - meanp * meanp, 0));
  PetscCall(PetscPrintf(comm_, "%s_volume_spread %.4e -\n", label, (double)(sdV / meanV)));
  PetscCall(PetscPrintf(comm_, "%s_pressure_spread %.4e (std of (p - p_back) / (rho0 c^2))\n",
                        label, (double)sdp));
  PetscCall(PetscPrintf(comm_, "%s_pressure_mean %.4e (mean of (p - p_back) / (rho0 c^2))\n", label,
                        (double)meanp));
  const Real S = order_glob[1] > 0 ? (order_glob[0] / order_glob[1] - 0.6) / 0.4 : NAN;
  PetscCall(PetscPrintf(
      comm_,
      "%s_cubic_order %.4e (1: Cartesian lattice, 0: no preferred axis; %.0f pairs < 1.25 dx)\n",
      label, (double)S, (double)order_glob[1]));
  PetscFunctionReturn(0);
}

// In one pass after one evaluation at the final positions: fluid particles past a wall's
// discrete surface (the plate z = 0; the top wall's first particle layer minus dx/2,
// ImpactGeometry::TopSurface, or the tube wall r = D_in/2, whichever is nearer), the deepest,
// those past the first wall-particle layer (dx/2), and the interior gas density (an outflow
// that drains or dams shows as a drift). Against the nominal H_out instead, the gas of a
// validation case (H_out = 7.58 dx) sat "in the top wall" by up to 0.06 dx while 0.42 dx
// below the wall's discrete surface.
PetscErrorCode ImpactCase::MeasureEndState(EndState *e) {
  PetscFunctionBeginUser;
  const ImpactGeometry &g = P_.g;
  PetscCall(
      sim_.integrator.EvaluateSwarmState());  // V, rho, p and the cell list at the final positions
  PetscInt n;
  PetscCall(sim_.particles.LocalSize(&n));
  FieldView<Real> x, rho;
  FieldView<PetscInt> phase, zone;
  PetscCall(x.Get(sim_.particles, field::kPosition));
  PetscCall(rho.Get(sim_.particles, field::kDensity));
  PetscCall(phase.Get(sim_.particles, field::kPhase));
  PetscCall(zone.Get(sim_.particles, field::kZone));
  const Real rho_g = sim_.materials.Get((int)gas_).rho0, top = g.TopSurface();
  long long cnt[2] = {0, 0};             // in walls, past the first layer
  Real sum[2] = {0, 0}, mx[2] = {0, 0};  // sum of rho/rho0 - 1, gas count; depth, max deviation
  for (PetscInt i = 0; i < n; ++i) {
    if (sim_.materials.Get((int)phase[i]).IsWall()) continue;
    const Real *xi = x.Data() + 3 * i;
    const Role role = g.Classify(xi);
    const bool in_top =
        role == Role::TopWall && xi[2] >= top;  // between H_out and the discrete surface: air layer
    if (role == Role::Plate || in_top) {
      const Real d =
          role == Role::Plate ? -xi[2] : std::min(xi[2] - top, std::hypot(xi[0], xi[1]) - g.Rin());
      ++cnt[0];
      cnt[1] += d > 0.5 * g.dx;
      mx[0] = std::max(mx[0], d);
    }
    if (phase[i] == gas_ && zone[i] == kInterior) {
      const Real dev = rho[i] / rho_g - 1;
      sum[0] += dev;
      sum[1] += 1;
      mx[1] = std::max(mx[1], std::fabs(dev));
    }
  }
  long long gcnt[2];
  Real gsum[2], gmx[2];
  PetscCallMPI(MPI_Allreduce(cnt, gcnt, 2, MPI_LONG_LONG, MPI_SUM, comm_));
  PetscCallMPI(MPI_Allreduce(sum, gsum, 2, MPIU_REAL, MPI_SUM, comm_));
  PetscCallMPI(MPI_Allreduce(mx, gmx, 2, MPIU_REAL, MPI_MAX, comm_));
  e->in_walls = gcnt[0];
  e->past_layer = gcnt[1];
  e->depth = gmx[0];
  e->rho_mean_dev = gsum[1] > 0 ? gsum[0] / gsum[1] : NAN;
  e->rho_max_dev = gmx[1];
  PetscFunctionReturn(0);
}

namespace {
// The entry k of a per-phase count, 0 past its end.
long long CountOf(const std::vector<long long> &v, PetscInt k) {
  return (size_t)k < v.size() ? v[k] : 0LL;
}
}  // namespace

// Section 2.2: the inlet delivers rho_gas w pi (D_in/2)^2 (measured between layer crossings);
// the gas in and out over the second half of the run.
PetscErrorCode ImpactCase::ReportInletFluxes(std::vector<RunResult> *results) {
  PetscFunctionBeginUser;
  const ImpactGeometry &g = P_.g;
  const Real w = P_.Packing() ? w_start_ : w_,
             prescribed = roles_.rho_gas * w * M_PI * g.Rin() * g.Rin();
  const Real measured = openings_.MeasuredInletMassFlux();  // NaN before two layer crossings
  char why_in[160];
  PetscCall(
      PetscSNPrintf(why_in, sizeof why_in,
                    "fewer than two inlet layer crossings in the run, one every dx / w = %.3e s",
                    (double)(w > 0 ? g.dx / w : INFINITY)));
  PetscCall(diag_->Report(results, "inlet_mass_flux_prescribed", "%.6e", (double)prescribed, "kg/s",
                          "kg/s"));
  PetscCall(diag_->Report(results, "inlet_mass_flux_measured", "%.6e", (double)measured, "kg/s",
                          "kg/s", why_in));
  PetscCall(diag_->Report(results, "inlet_mass_flux_rel_error", "%.4e",
                          (double)(std::fabs(measured - prescribed) / prescribed), "-", "-",
                          prescribed > 0 ? why_in : "no prescribed inflow (inlet speed 0)"));
  const Real span = sim_.integrator.Time() - t_half_, m = openings_.GasMass();
  const bool half = span > 0;  // false also when the run stopped before t_end / 2 (t_half_ nan)
  const Real in2 = half ? (openings_.Entered() - entered_half_) * m / span : (Real)NAN;
  const Real out2 = half ? (openings_.OutflowCrossings() - outflow_half_) * m / span : (Real)NAN;
  const char *why_half = "the run has no second half: it ended at or before t_end / 2";
  PetscCall(diag_->Report(results, "inlet_mass_flux_second_half", "%.6e", (double)in2, "kg/s",
                          "kg/s", why_half));
  PetscCall(diag_->Report(results, "outflow_mass_flux_second_half", "%.6e", (double)out2, "kg/s",
                          "kg/s", why_half));
  PetscCall(diag_->Report(
      results, "outflow_over_inflow_second_half", "%.4f",
      (double)(half && in2 > 0 ? out2 / in2 : NAN), "-", "-",
      half ? "no net gas inflow through the inlet plane in the second half" : why_half));
  PetscFunctionReturn(0);
}

// The gas density at the end, and the exact mass balance by counts (each phase has one
// particle mass): count1 the particles per phase now.
PetscErrorCode ImpactCase::ReportMassBalance(const std::vector<long long> &count1,
                                             const EndState &end, std::vector<RunResult> *results) {
  PetscFunctionBeginUser;
  const PetscInt gas = gas_, drop = drop_;
  const MassBookkeeping &book = sim_.integrator.Book();
  const long long balance = count1[gas] - count0_[gas] - CountOf(book.added_per_phase, gas) +
                            CountOf(book.removed_per_phase, gas);
  const long long balance_drop =
      count1[drop] - count0_[drop] + CountOf(book.removed_per_phase, drop);
  PetscCall(diag_->Report(results, "gas_density_mean_deviation", "%.4e", (double)end.rho_mean_dev,
                          "- (interior gas, mean of rho/rho0 - 1)", "-"));
  PetscCall(diag_->Report(results, "gas_density_max_deviation", "%.4e", (double)end.rho_max_dev,
                          "- (max |rho/rho0 - 1|)", "-"));
  PetscCall(diag_->Report(results, "gas_mass_balance", "%.0f", (double)balance, "particles",
                          "particles"));
  PetscCall(diag_->Report(results, "droplet_mass_balance", "%.0f", (double)balance_drop,
                          "particles", "particles"));
  PetscFunctionReturn(0);
}

// Fluid in the walls at the end and over the run (-impact_wall_penetration, wall_watch.cpp).
PetscErrorCode ImpactCase::ReportWallPenetration(const EndState &end,
                                                 std::vector<RunResult> *results) {
  PetscFunctionBeginUser;
  PetscCall(diag_->Report(results, "fluid_particles_in_walls", "%.0f", (double)end.in_walls, "-",
                          "particles"));
  PetscCall(diag_->Report(results, "deepest_wall_penetration", "%.3e", (double)end.depth,
                          "m (past the nominal wall surface)", "m"));
  PetscCall(diag_->Report(results, "fluid_particles_past_first_wall_layer", "%.0f",
                          (double)end.past_layer, "- (deeper than dx/2)", "particles"));
  PetscCall(diag_->Report(results, "deepest_wall_penetration_run", "%.3e",
                          (double)deepest_in_walls_,
                          "m (the deepest fluid excursion into a wall at any step)", "m"));
  PetscCall(diag_->Report(results, "wall_penetration_events", "%.0f", (double)penetrations_,
                          "- (particle-steps deeper than -impact_wall_penetration_depth)",
                          "particles"));
  PetscCall(diag_->Report(results, "fluid_particles_removed_in_walls", "%.0f",
                          (double)removed_in_walls_, "- (-impact_wall_penetration remove)",
                          "particles"));
  PetscFunctionReturn(0);
}

// The run block of the output: steps, inlet and outflow fluxes, gas density, the exact mass
// balance by counts, wall penetration, the packed state, the wall time.
PetscErrorCode ImpactCase::Report(double wall, Real t_start) {
  PetscFunctionBeginUser;
  std::vector<long long> count1;
  PetscCall(CountPhases(&count1));
  const MassBookkeeping &book = sim_.integrator.Book();
  EndState end;
  PetscCall(MeasureEndState(&end));
  PetscCall(PetscPrintf(comm_, "# run\n"));
  std::vector<RunResult> results;  // printed and recorded in summary.json
  {
    PetscMPIInt size;
    PetscCallMPI(MPI_Comm_size(comm_, &size));
    results.push_back({"ranks", (Real)size, "-", ""});
  }
  PetscCall(
      diag_->Report(&results, "steps", "%.0f", (double)sim_.integrator.StepNumber(), "-", "-"));
  PetscCall(diag_->Report(&results, "t_end", "%.6e", (double)sim_.integrator.Time(), "s", "s"));
  PetscCall(diag_->Report(&results, "gas_created_at_inlet", "%.0f", (double)openings_.Created(),
                          "-", "particles"));
  PetscCall(diag_->Report(&results, "gas_entered_through_inlet", "%.0f",
                          (double)openings_.Entered(), "-", "particles"));
  PetscCall(diag_->Report(&results, "gas_removed_at_outflow", "%.0f",
                          (double)CountOf(book.removed_per_phase, gas_), "-", "particles"));
  PetscCall(ReportInletFluxes(&results));
  PetscCall(ReportMassBalance(count1, end, &results));
  PetscCall(ReportWallPenetration(end, &results));
  if (P_.Packing()) {
    PetscCall(ReportDisorder("packed"));
    PetscCall(WriteCheckpoint(P_.pack_out, sim_.integrator, StateKind::PackedState));
    PetscCall(PetscPrintf(comm_, "packed_state %s -\n", P_.pack_out));
  }
  PetscCall(diag_->Report(&results, "wall_time", "%.2f", wall, "s", "s"));
  const Real run_t_star = P_.U0 * (sim_.integrator.Time() - t_start) / P_.D0;
  PetscCall(diag_->Report(&results, "wall_time_per_t_star", "%.2f",
                          run_t_star > 0 ? wall / run_t_star : (double)NAN, "s", "s",
                          "the run advanced no simulated time"));
  PetscCall(diag_->WriteRunResults(results));  // summary.json with the results above
  PetscFunctionReturn(0);
}

}  // namespace impactsph
