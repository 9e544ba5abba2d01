// SPDX-License-Identifier: BSD-2-Clause
// The impact case (Sections 2.2-2.3, 4) as an object whose steps run in order (Run):
// options -> geometry -> particles (lattice, packed state or restart) -> droplet ->
// processes (openings, packing, diagnostics, flux bookkeeping) -> solve -> report.
// One file per step group: options.cpp, start.cpp, report.cpp, impact_case.cpp.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "impactsph/boundary/openings.hpp"
#include "impactsph/cases/registry.hpp"
#include "impactsph/cases/setup.hpp"
#include "impactsph/impact/diagnostics/cost_meter.hpp"
#include "impactsph/impact/diagnostics/impact_diagnostics.hpp"
#include "impactsph/impact/setup/placement.hpp"
#include "impactsph/impact/setup/shape.hpp"

namespace impactsph {

extern const char *const kImpactShapeNames[];
extern const char *const kStageNames[];
extern const char *const kCentreSearchNames[];
extern const char *const kWallPenetrationNames[];
constexpr PetscEnum kNoDroplet = (PetscEnum)2;

// Every option of the case (-impact_*), SI units.
struct ImpactParams {
  Real D0 = 25e-6, U0 = 250, theta_deg = 0, resolution = 10, gap_over_dx = 1.0, t_star_end = 2.0;
  Real inlet_ratio = 0.1;  // inlet air speed / U0 (Section 2.2)
  PetscEnum shape = (PetscEnum)ShapeKind::Sphere;
  Real angles[2] = {0, 0};           // cube rotation about x then y [deg]
  Real centre_shift[3] = {0, 0, 0};  // [dx]: the droplet centre's offset on the lattice when given
  bool centre_shift_given =
      false;  // else the offset of best lattice volume (DropletShape::BestCentreShift)
  PetscEnum centre_search = (PetscEnum)0;  // its axes (kCentreSearchNames): xy, xyz
  PetscEnum lattice = (PetscEnum)LatticeKind::Cartesian;
  ImpactGeometry g;
  // Packing procedure of Section 2.3
  PetscEnum stage = (PetscEnum)0;
  PetscEnum wall_penetration = (PetscEnum)2;  // stop, remove, warn (kWallPenetrationNames)
  Real wall_penetration_depth = 1.0;          // [dx] below a wall surface
  Real pack_flush_ratio = 1.0, pack_flush_t = 2.0,
       pack_relax_t = 1.0;  // U_flush / U0, durations in D0/U0
  char packed[PETSC_MAX_PATH_LEN] = "";
  char pack_out[PETSC_MAX_PATH_LEN] = "packed.h5";
  char droplet_phase[64] = "sand";
  bool Packing() const { return stage == (PetscEnum)1; }
};
PetscErrorCode ReadImpactParams(MPI_Comm comm, ImpactParams *P);

// The state of the gas at the end of a run (MeasureEndState in report.cpp).
struct EndState {
  long long in_walls = 0, past_layer = 0;
  Real depth = 0;                          // [m]
  Real rho_mean_dev = 0, rho_max_dev = 0;  // mean of rho/rho0 - 1, max |rho/rho0 - 1| [-]
};

class ImpactCase {
 public:
  explicit ImpactCase(MPI_Comm comm) : comm_(comm) {}
  PetscErrorCode Run(RunOutcome *outcome);

 private:
  // options.cpp / start.cpp
  PetscErrorCode ClaimDirectory();
  PetscErrorCode ReadOptions();
  PetscErrorCode BuildGeometry();
  PetscErrorCode PlaceParticles();
  PetscErrorCode PlaceTheDroplet();
  PetscErrorCode LoadPackedState();
  PetscErrorCode ReadRestartSections();
  // impact_case.cpp
  PetscErrorCode AttachProcesses();
  PetscErrorCode AttachDiagnostics();
  PetscErrorCode PrintInputs() const;
  PetscErrorCode StoppedEarly(std::string *why);
  // report.cpp
  PetscErrorCode CountPhases(std::vector<long long> *count) const;
  PetscErrorCode ReportDisorder(const char *label);
  PetscErrorCode MeasureEndState(EndState *e);
  PetscErrorCode WatchWalls(Integrator &in);
  PetscErrorCode FindWallPenetrations(Particles &particles, std::vector<PetscInt> *deep,
                                      std::vector<Real> *depth, Real *deepest) const;
  PetscErrorCode PrintWallPenetrations(Integrator &in, const std::vector<PetscInt> &deep,
                                       const std::vector<Real> &depth) const;
  PetscErrorCode RemoveFromWalls(Integrator &in, const std::vector<PetscInt> &deep,
                                 long long global);
  PetscErrorCode Report(double wall, Real t_start);
  PetscErrorCode ReportInletFluxes(std::vector<RunResult> *results);
  PetscErrorCode ReportMassBalance(const std::vector<long long> &count1, const EndState &end,
                                   std::vector<RunResult> *results);
  PetscErrorCode ReportWallPenetration(const EndState &end, std::vector<RunResult> *results);

  MPI_Comm comm_;
  ImpactParams P_;
  Simulation sim_;
  PetscInt gas_ = -1, drop_ = -1, plate_ = -1, top_ = -1;
  PhaseRoles roles_;
  DropletShape shape_;
  Real dx_ = 0, zc_ = 0;
  Real w_ = 0, w_t_ = 0, w_start_ = 0;  // inlet speeds [m/s]: normal, tangential, at the start
  Real vp_ = 0;                         // lattice particle volume, eq. (3) [m^3]
  Real t_flush_ = 0, t_end_ = 0;        // [s]
  PetscBool restarted_ = PETSC_FALSE;
  Placement pl_;
  Openings openings_;
  StateSection saved_openings_, saved_counts_, saved_diag_, saved_diag_settings_;
  PetscBool has_diag_settings_ = PETSC_FALSE;
  std::vector<long long> count0_;  // the initial particles per phase, for the mass balance
  std::unique_ptr<ImpactDiagnostics> diag_;
  CostMeter cost_;  // -cost_report: the benchmark of the impact (bench/impact-bench)
  // Fluxes over the second half of the run: net gas counts through z_in and r = D_w/2.
  Real t_half_ = NAN;
  long long entered_half_ = 0, outflow_half_ = 0;
  long long removed_in_walls_ = 0,
            penetrations_ = 0;  // fluid particles deeper than the watch's depth (wall_watch.cpp)
  Real deepest_in_walls_ = 0;   // [m] the deepest fluid excursion into a wall so far
};

// Records for checkpoints and packed states (identity.cpp) the options of the domain
// (-impact_D_in, _D_w, _H_in, _H_out, _lattice), of the droplet (-impact_stage, _D0,
// _resolution, _shape, _cube_angles, _theta, _gap) and of the physics (-impact_U0,
// _inlet_ratio, -p_back, -gravity, -sigma_*).
void RecordImpactIdentity(const ImpactParams &P, const Materials &mat);

}  // namespace impactsph
