// SPDX-License-Identifier: BSD-2-Clause
// The start of the impact case: options and phases, the domain of Figure 2, the particles
// (a lattice, a packed state of Section 2.3 or a checkpoint) and the droplet in them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "impact_case.hpp"
#include "impactsph/core/csv_table.hpp"
#include "impactsph/core/memory.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/impact/setup/run_checks.hpp"
#include "impactsph/io/checkpoint.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/io/run_dir.hpp"

namespace impactsph {

// The run's directory and the results a new run there would replace (io/run_dir.hpp), claimed
// before anything is read or written.
PetscErrorCode ImpactCase::ClaimDirectory() {
  PetscFunctionBeginUser;
  auto get = [](const char *name, const char *fallback) {
    char buf[PETSC_MAX_PATH_LEN] = "";
    PetscBool set = PETSC_FALSE;
    PetscOptionsGetString(nullptr, nullptr, name, buf, sizeof buf, &set);
    return std::string(set && buf[0] ? buf : fallback);
  };
  const std::string dir = get("-diag_output_dir", "."), out = get("-output_dir", "."),
                    base = get("-output_basename", "particles");
  const std::string ck = get("-checkpoint_file", "checkpoint.h5");
  const std::string csv = dir + "/" + get("-diag_csv", "impact.csv");
  std::vector<std::string> results = {csv, CsvMetadataPath(csv),     dir + "/summary.json",
                                      ck,  out + "/" + base + ".h5", out + "/" + base + ".xmf"};
  PetscInt keep = 1;
  PetscCall(PetscOptionsGetInt(nullptr, nullptr, "-checkpoint_keep", &keep, nullptr));
  for (PetscInt k = 1; k < std::max<PetscInt>(keep, 4); ++k)
    results.push_back(ck + "." + std::to_string((long long)k));
  PetscBool restart = PETSC_FALSE;
  PetscCall(PetscOptionsHasName(nullptr, nullptr, "-restart", &restart));
  PetscCall(ClaimRunDirectory(comm_, dir, restart, results));
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactCase::ReadOptions() {
  PetscFunctionBeginUser;
  PetscCall(ClaimDirectory());
  PetscCall(ReadImpactParams(comm_, &P_));
  sim_.cfg.dim = 3;
  sim_.cfg.dx = P_.D0 / P_.resolution;
  PetscCall(sim_.Begin(comm_, [](Particles &p) -> PetscErrorCode {
    PetscFunctionBeginUser;
    PetscCall(RegisterImpactFields(p));
    PetscCall(Openings::RegisterFields(p));
    PetscFunctionReturn(0);
  }));
  PetscCheck(sim_.cfg.dim == 3, comm_, PETSC_ERR_ARG_WRONG,
             "the impact case is three-dimensional: -dim 3");
  dx_ = P_.D0 / P_.resolution;
  PetscCheck(std::fabs(sim_.cfg.dx - dx_) <= 1e-12 * dx_, comm_, PETSC_ERR_ARG_WRONG,
             "set the resolution with -impact_resolution (D0/dx), not -dx");
  PetscCall(RequirePhase(comm_, sim_.materials, "gas", &gas_));
  drop_ = sim_.materials.Find(P_.droplet_phase);
  PetscCheck(drop_ >= 0, comm_, PETSC_ERR_ARG_WRONG,
             "-impact_droplet_phase %s is not one of -phases", P_.droplet_phase);
  PetscCheck(drop_ != gas_, comm_, PETSC_ERR_ARG_WRONG,
             "-impact_droplet_phase %s must name a fluid phase other than the gas",
             P_.droplet_phase);
  PetscCheck(!sim_.materials.Get((int)drop_).IsWall(), comm_, PETSC_ERR_ARG_WRONG,
             "-impact_droplet_phase %s names a wall phase (-%s_wall %s): the droplet must be a "
             "fluid (-%s_wall none)",
             P_.droplet_phase, P_.droplet_phase,
             sim_.materials.Get((int)drop_).wall == WallKind::NoSlip ? "noslip" : "slip",
             P_.droplet_phase);
  {  // a droplet lighter than its gas (a bubble) is not the case of the paper: a typo such as
     // -sand_rho0 5 is refused
    PetscBool light = PETSC_FALSE;
    PetscOptionsBegin(comm_, nullptr, "Impact case", "impactsph");
    PetscCall(OptionsBool("-impact_allow_light_droplet",
                          "Accept a droplet whose density is not above the gas's (a bubble)",
                          "impact", light, &light, nullptr));
    PetscOptionsEnd();
    const Real rd = sim_.materials.Get((int)drop_).rho0, rg = sim_.materials.Get((int)gas_).rho0;
    char values[2][32];  // as given (PETSc's %g would print 5 as "5.")
    std::snprintf(values[0], sizeof values[0], "%g", (double)rd);
    std::snprintf(values[1], sizeof values[1], "%g", (double)rg);
    PetscCheck(light || rd > rg, comm_, PETSC_ERR_ARG_OUTOFRANGE,
               "-%s_rho0 %s kg/m^3 is not above the gas's -%s_rho0 %s kg/m^3: the droplet would be "
               "lighter than the gas around it "
               "(give -impact_allow_light_droplet if that is meant)",
               P_.droplet_phase, values[0], sim_.materials.Get((int)gas_).name.c_str(), values[1]);
  }
  PetscCall(RequirePhase(comm_, sim_.materials, "plate", &plate_));
  PetscCall(RequirePhase(comm_, sim_.materials, "top", &top_));
  PetscCheck(sim_.materials.Get((int)plate_).wall == WallKind::NoSlip, comm_, PETSC_ERR_ARG_WRONG,
             "-plate_wall must be noslip");
  PetscCheck(sim_.materials.Get((int)top_).wall == WallKind::Slip, comm_, PETSC_ERR_ARG_WRONG,
             "-top_wall must be slip");
  // the packed state is written once, at the end: its path is checked before the first step
  if (P_.Packing()) PetscCall(PrepareOutputFile(comm_, "-impact_pack_output", P_.pack_out));
  PetscFunctionReturn(0);
}

// Figure 2 / Table 1: wall layers >= R thick, buffers of R + dx; the droplet's shape and
// start position; the inlet speeds of Section 2.2; the domain box.
PetscErrorCode ImpactCase::BuildGeometry() {
  PetscFunctionBeginUser;
  ImpactGeometry &g = P_.g;
  g.dx = dx_;
  g.wall = std::ceil(sim_.cfg.Radius() / dx_) * dx_;
  g.outflow = g.wall + dx_;
  g.inlet = g.wall + dx_;
  const bool packing = P_.Packing();
  if (packing) P_.shape = kNoDroplet;  // Section 2.3: the domain holds gas only while packing
  const bool has_droplet = P_.shape != kNoDroplet;
  shape_.Set(has_droplet ? (ShapeKind)P_.shape : ShapeKind::Sphere, P_.D0, P_.angles[0],
             P_.angles[1]);
  zc_ = P_.gap_over_dx * dx_ - shape_.LowestOffset();
  const Real centre[3] = {0, 0, zc_};
  shape_.SetCentre(centre);
  Real top_of_drop = 0;
  if (shape_.Kind() == ShapeKind::Sphere)
    top_of_drop = zc_ + 0.5 * P_.D0;
  else
    for (const auto &v : shape_.Vertices()) top_of_drop = std::max(top_of_drop, v[2]);
  PetscCheck(top_of_drop + dx_ <= g.H_out + g.H_in, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "the droplet (top at %g m, from -impact_D0 and -impact_gap) does not fit below the "
             "inlet plane: allowed -impact_H_out + -impact_H_in >= %g m",
             (double)top_of_drop, (double)(top_of_drop + dx_));
  if (has_droplet) PetscCall(CheckDropletFits(comm_, g, shape_, P_.D0));
  RecordImpactIdentity(P_, sim_.materials);  // for checkpoints and packed states
  Real lo[3], hi[3];
  g.Box(lo, hi);
  {  // lattice sites of the box: beyond the index range the set-up would never end or overflow
    double sites = 1;
    for (int d = 0; d < 3; ++d) sites *= (hi[d] - lo[d]) / dx_;
    const bool idx32 = sizeof(PetscInt) == 4;
    PetscCheck(std::isfinite(sites) && sites < (idx32 ? 2147483647.0 : 9007199254740992.0), comm_,
               PETSC_ERR_ARG_OUTOFRANGE,
               "the domain (%g x %g x %g m from -impact_D_w, -impact_H_out, -impact_H_in) holds "
               "%.3g lattice sites at dx = %g m "
               "(-impact_D0 / -impact_resolution): at most %s are allowed",
               (double)(hi[0] - lo[0]), (double)(hi[1] - lo[1]), (double)(hi[2] - lo[2]), sites,
               (double)dx_, idx32 ? "2^31 (this PETSc has 32-bit indices)" : "2^53");
    // 0.41-0.43 particles per lattice site of the box (the cylinder of D_w in its square box;
    // 51,516 of 126,852 at D0/dx 10, 296,360 of 689,700 at 20), 2.4 kB each measured (fields,
    // cell list, kept lists; 171 MB at D0/dx 10, 332 MB at 14 on 1 rank): 0.4 and 2 kB counted,
    // so that only a case that surely cannot fit is refused.
    PetscCall(CheckMemoryFits(
        comm_, 0.4 * sites, 2000.0,
        "-impact_resolution with -impact_D0, -impact_D_w, -impact_H_out, -impact_H_in"));
  }
  const BoundaryKind bc[3] = {BoundaryKind::Closed, BoundaryKind::Closed, BoundaryKind::Closed};
  int cells_per_radius = 2;
  PetscCall(Domain::CellsPerRadiusFromOptions(comm_, &cells_per_radius));
  PetscCall(sim_.domain.Setup(comm_, 3, lo, hi, bc, sim_.cfg.Radius(), sim_.cfg.Skin(),
                              cells_per_radius));
  roles_.gas = gas_;
  roles_.plate = plate_;
  roles_.top = top_;
  roles_.rho_gas = sim_.materials.Get((int)gas_).rho0;
  roles_.rho_plate = sim_.materials.Get((int)plate_).rho0;
  roles_.rho_top = sim_.materials.Get((int)top_).rho0;
  // Section 2.2: the inlet air moves at inlet_ratio U0 along the droplet's direction
  // (sin th_i, 0, -cos th_i): the plug slides down the tube at the normal part w, and the
  // tangential part w_t is given to the air as it enters through the inlet plane.
  const Real th_i = P_.theta_deg * M_PI / 180;
  w_ = P_.inlet_ratio * P_.U0 * std::cos(th_i);
  w_t_ = packing ? 0 : P_.inlet_ratio * P_.U0 * std::sin(th_i);
  w_start_ = packing ? P_.pack_flush_ratio * P_.U0 : w_;
  // eq. (3) volume of a lattice particle: masses rho0 V start every phase at rho0 exactly
  vp_ = (LatticeKind)P_.lattice == LatticeKind::Cartesian
            ? LatticeParticleVolume(3, sim_.cfg.h_over_dx, dx_)
            : dx_ * dx_ * dx_;
  t_flush_ = P_.pack_flush_t * P_.D0 / P_.U0;
  t_end_ =
      packing ? (P_.pack_flush_t + P_.pack_relax_t) * P_.D0 / P_.U0 : P_.t_star_end * P_.D0 / P_.U0;
  PetscFunctionReturn(0);
}

// -restart <checkpoint>: particles, time and the modules' state from the file (the domain,
// materials and options must be those of the interrupted run); else a packed state or the
// lattice of the chosen arrangement.
PetscErrorCode ImpactCase::PlaceParticles() {
  PetscFunctionBeginUser;
  PetscCall(RestartIfRequested(sim_, &restarted_));
  if (restarted_) {
    SetLayerPatterns((LatticeKind)P_.lattice, P_.g, &pl_);
    if (P_.packed[0])  // a resumed run keeps its command line: said, not refused
      PetscCall(PetscPrintf(
          comm_, "# -impact_packed_state %s is not read: -restart continues from its checkpoint\n",
          P_.packed));
  } else if (P_.packed[0])
    PetscCall(LoadPackedState());
  else
    PetscCall(FillImpactDomain(sim_.particles, sim_.domain, P_.g, (LatticeKind)P_.lattice, roles_,
                               w_start_, vp_, &pl_));
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactCase::PlaceTheDroplet() {
  PetscFunctionBeginUser;
  if (restarted_ || P_.shape == kNoDroplet) PetscFunctionReturn(0);
  const Real th = P_.theta_deg * M_PI / 180;
  const Real u0[3] = {P_.U0 * std::sin(th), 0, -P_.U0 * std::cos(th)};
  Real err, shift[3];
  PetscCall(PlaceDroplet(sim_.particles, shape_, gas_, drop_, sim_.materials.Get((int)drop_).rho0,
                         u0, dx_, P_.centre_shift_given ? P_.centre_shift : nullptr,
                         P_.centre_search == (PetscEnum)1, shift, &err));
  const Real *c = shape_.Centre();
  char given[96];  // PETSc's %g prints 0 as "0."
  std::snprintf(given, sizeof given, "%g, %g, %g", (double)c[0], (double)c[1], (double)c[2]);
  PetscCall(PetscPrintf(comm_, "# droplet centre (%s) m; lattice volume / nominal - 1 = %.3e\n",
                        given, (double)err));
  std::snprintf(given, sizeof given, "%g, %g, %g", (double)shift[0], (double)shift[1],
                (double)shift[2]);
  PetscCall(PetscPrintf(comm_, "# droplet centre shifted by (%s) dx on the lattice (%s)\n", given,
                        P_.centre_shift_given ? "-impact_centre_shift"
                        : P_.centre_search    ? "-impact_centre_search xyz"
                                              : "-impact_centre_search xy"));
  PetscFunctionReturn(0);
}

// The gas of a packed state (from -impact_stage pack) instead of a lattice: particles
// from the file, gas at rest, the inlet buffer moving at the inlet speed.
PetscErrorCode ImpactCase::LoadPackedState() {
  PetscFunctionBeginUser;
  const char *path = P_.packed;
  RestartState state;
  PetscCall(LoadCheckpoint(path, sim_.particles, sim_.domain, &state, StateKind::PackedState,
                           "-impact_packed_state"));
  PetscInt n;
  PetscCall(sim_.particles.LocalSize(&n));
  FieldView<Real> x, u;
  FieldView<PetscInt> phase, zone;
  FieldView<GlobalId> id;
  PetscCall(x.Get(sim_.particles, field::kPosition));
  PetscCall(u.Get(sim_.particles, field::kVelocity));
  PetscCall(phase.Get(sim_.particles, field::kPhase));
  PetscCall(zone.Get(sim_.particles, field::kZone));
  PetscCall(id.Get(sim_.particles, field::kId));
  Real ztop = -INFINITY, umax = 0;
  long long maxid = -1;
  for (PetscInt i = 0; i < n; ++i) {
    maxid = std::max<long long>(maxid, (long long)id[i]);
    if (phase[i] != gas_) continue;
    umax = std::max(umax, std::sqrt(u[3 * i] * u[3 * i] + u[3 * i + 1] * u[3 * i + 1] +
                                    u[3 * i + 2] * u[3 * i + 2]));
    u[3 * i] = u[3 * i + 1] = u[3 * i + 2] = 0;
    if (zone[i] == kInletBuffer) {
      ztop = std::max(ztop, x[3 * i + 2]);
      u[3 * i + 2] = -w_start_;
    }
  }
  long long gmax;
  Real gtop, gumax;
  PetscCallMPI(MPI_Allreduce(&maxid, &gmax, 1, MPI_LONG_LONG, MPI_MAX, comm_));
  PetscCallMPI(MPI_Allreduce(&ztop, &gtop, 1, MPIU_REAL, MPI_MAX, comm_));
  PetscCallMPI(MPI_Allreduce(&umax, &gumax, 1, MPIU_REAL, MPI_MAX, comm_));
  PetscCheck(std::isfinite(gtop), comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-impact_packed_state %s holds no inlet buffer", path);
  PetscCall(PetscPrintf(comm_, "# packed state %s: residual gas speed %.3e m/s set to rest\n", path,
                        (double)gumax));
  SetLayerPatterns((LatticeKind)P_.lattice, P_.g, &pl_);
  pl_.top_inlet_z = gtop;
  pl_.next_id = (GlobalId)(gmax + 1);
  sim_.particles.SetNextId(pl_.next_id);
  PetscFunctionReturn(0);
}

// The modules' sections of a checkpoint (openings, initial counts, diagnostics, fluxes).
PetscErrorCode ImpactCase::ReadRestartSections() {
  PetscFunctionBeginUser;
  const char *file = sim_.restart.file.c_str();
  PetscBool f1, f2, f3, f4;
  StateSection half;
  PetscCall(ReadCheckpointState(comm_, file, "openings", &saved_openings_, &f1));
  PetscCall(ReadCheckpointState(comm_, file, "impact", &saved_counts_, &f2));
  PetscCall(ReadCheckpointState(comm_, file, "impact_diagnostics", &saved_diag_, &f3));
  PetscCheck(f1 && f2 && f3, comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart %s: not a checkpoint of the impact case (no /state/%s)", file,
             !f1   ? "openings"
             : !f2 ? "impact"
                   : "impact_diagnostics");
  PetscCall(ReadCheckpointState(comm_, file, "impact_half", &half, &f4));
  PetscCheck(f4 && half.reals.size() == 1 && half.ints.size() == 2, comm_,
             PETSC_ERR_FILE_UNEXPECTED, "-restart %s: no valid /state/impact_half", file);
  t_half_ = half.reals[0];
  entered_half_ = half.ints[0];
  outflow_half_ = half.ints[1];
  StateSection watch;  // absent in checkpoints written before the wall watch: nothing removed
  PetscBool f5;
  PetscCall(ReadCheckpointState(comm_, file, "wall_watch", &watch, &f5));
  if (f5) {
    PetscCheck(watch.ints.size() == 2 && watch.reals.size() == 1, comm_, PETSC_ERR_FILE_UNEXPECTED,
               "-restart %s: no valid /state/wall_watch", file);
    removed_in_walls_ = watch.ints[0];
    penetrations_ = watch.ints[1];
    deepest_in_walls_ = watch.reals[0];
  }
  // The definitions of the run's columns and values: a restart keeps them (absent in
  // checkpoints of older builds: not checked, said so).
  StateSection settings;
  PetscBool f6, f7;
  PetscCall(ReadCheckpointState(comm_, file, "impact_settings", &settings, &f6));
  PetscCall(
      ReadCheckpointState(comm_, file, "impact_diagnostics_settings", &saved_diag_settings_, &f7));
  has_diag_settings_ = f7;
  if (f6) {
    PetscCheck(settings.ints.size() == 1 && settings.reals.size() == 1, comm_,
               PETSC_ERR_FILE_UNEXPECTED, "-restart %s: no valid /state/impact_settings", file);
    PetscCheck(settings.ints[0] == (long long)P_.wall_penetration, comm_, PETSC_ERR_ARG_WRONG,
               "-restart %s was written with -impact_wall_penetration %s; this run has %s (start a "
               "new run to change it)",
               file, GeometryValueText((Real)settings.ints[0], kWallPenetrationNames).c_str(),
               GeometryValueText((Real)P_.wall_penetration, kWallPenetrationNames).c_str());
    PetscCheck(settings.reals[0] == P_.wall_penetration_depth, comm_, PETSC_ERR_ARG_WRONG,
               "-restart %s was written with -impact_wall_penetration_depth %.17g dx; this run has "
               "%.17g dx (start a new run to change it)",
               file, (double)settings.reals[0], (double)P_.wall_penetration_depth);
  }
  if (!f6 || !f7)
    PetscCall(PetscPrintf(comm_,
                          "# WARNING: -restart %s was written by an older impactsph: its "
                          "-impact_wall_penetration and -diag_* "
                          "settings are not recorded and cannot be checked against this run's\n",
                          file));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
