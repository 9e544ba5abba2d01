// SPDX-License-Identifier: BSD-2-Clause
// Time integration of eq. (4) with PETSc TS. The TS solution vector packs, per owned
// particle, [position (dim), velocity (dim)]; the right-hand side is Scheme::Evaluate.
// Default: three-stage third-order Runge-Kutta (-ts_type rk -ts_rk_type 3; the midpoint rule
// 2b amplifies the gas's undamped acoustic modes), with the step of eq. (10) from the
// TSAdapt type "sph" (registered here, the default). After each step (PostStep): the state
// goes back to the swarm, blow-up check, the processes of the stage before migration (the
// openings), migration, halo and units rebuilt, the TS vector refilled (a new one, TSReset,
// when some rank's particles changed), then the processes after migration (the case, diagnostics)
// and the output processes (snapshots, checkpoints). See docs/architecture.md.
// IMEX (-ts_type arkimex, any -ts_arkimex_type): the implicit-capable units (the viscous
// force, eqs. 5b-6) in the IFunction F = Xdot - [0 ; a_I(X)] with the Jacobian assembled by
// Scheme::AssembleImplicitJacobian (a new matrix after each migration), everything else in
// the RHSFunction; their bound C2 h^2/nu leaves eq. (10).
// Kick-drift-kick (-ts_type kdk, registered here; src/time/kick_drift_kick.cpp): one
// evaluation per step instead of rk 3's three; the last evaluation's rates travel with the
// particles (field step_rate, registered by TimeScheme::RegisterFields) to the next step.
#pragma once
#include <petscts.h>

#include <functional>
#include <string>
#include <vector>

#include "impactsph/parallel/migrate.hpp"
#include "impactsph/scheme/scheme.hpp"
#include "impactsph/time/kick_drift_kick.hpp"
#include "impactsph/time/stop_request.hpp"
#include "impactsph/time/time_scheme.hpp"

namespace impactsph {

// When a process runs after a step, in this order; within a stage, in the order added.
enum class StepStage {
  kBeforeMigration =
      0,  // on the swarm state of the step: may change zones and velocities, add particles
  kAfterMigration = 1,  // once the swarm holds the migrated state: the case's logic, diagnostics
  kOutput = 2           // last: snapshots and checkpoints see the step's final state
};

class Integrator : private KickDriftKickHost {
 public:
  using Hook = std::function<PetscErrorCode(Integrator &)>;
  Integrator() = default;
  Integrator(const Integrator &) = delete;
  Integrator &operator=(const Integrator &) = delete;
  ~Integrator();

  // Creates and configures the TS of time (TimeScheme::SetFromOptions; TSSetFromOptions:
  // -ts_max_time, -ts_monitor, ...) over the scheme set up with time.Needs().
  // default_max_time [s] is used unless -ts_max_time is given. Collective.
  PetscErrorCode Setup(Particles &particles, const Domain &domain, Scheme &scheme,
                       const TimeScheme &time, Real default_max_time);
  PetscErrorCode Solve();

  TS GetTS() const { return ts_; }
  Particles &GetParticles() { return *particles_; }
  Scheme &GetScheme() { return *scheme_; }
  const Domain &GetDomain() const { return *domain_; }
  MassBookkeeping &Book() { return book_; }
  // A failure every rank stopped on together (blow-up, a particle out of the domain, a case's
  // own stop): noted before the collective error, so that the case can still write what it has.
  void NoteCollectiveFailure(const std::string &what) { failure_ = what; }
  const std::string &CollectiveFailure() const { return failure_; }
  // A stop before the end time asked for by a signal or -max_wall_time (time/stop_request.hpp):
  // decided collectively after a step, before its output processes, so that the checkpoint
  // process writes this step; TSSolve then returns. Empty while the run goes on.
  const std::string &StopReason() const { return stop_reason_; }
  bool StopRequested() const { return !stop_reason_.empty(); }
  // The wall time of an output (a checkpoint write), for the margin of -max_wall_time [s].
  void NoteOutputWall(double seconds) { stops_.NoteOutputWall(seconds); }
  PetscInt StepNumber() const;
  Real Time() const;
  const TimeStepLimit &LastLimit() const { return last_limit_; }
  // This rank's part of the last implicit kick (-ts_kdk_implicit_viscosity): its rows (owned
  // particles with implicit terms), their bounding box [m] (lo > hi: none) and the Krylov
  // iterations of the solve; kicks counts the kicks so far (the cost report's sampling).
  struct KickStats {
    long long kicks = 0;
    PetscInt rows = 0, iterations = 0;
    Real lo[3] = {0, 0, 0}, hi[3] = {-1, -1, -1};
  };
  const KickStats &LastKick() const { return last_kick_; }
  TimeStepConstants &Constants() { return constants_; }
  // A process run after each step at its stage, with its own -log_view event "SPH_<name>".
  PetscErrorCode AddProcess(StepStage stage, const std::string &name, Hook hook);
  // Shorthands: an unnamed process after migration / before migration.
  void AddPostStepHook(Hook hook) {
    processes_[(int)StepStage::kAfterMigration].push_back({"", 0, std::move(hook)});
  }
  void AddPreMigrationHook(Hook hook) {
    processes_[(int)StepStage::kBeforeMigration].push_back({"", 0, std::move(hook)});
  }
  // A module's state for the checkpoints (io/checkpoint.hpp writes every registered one
  // under /state/<name>; the module reads it back with ReadCheckpointState on restart).
  using StateSaver = std::function<PetscErrorCode(StateSection *)>;
  void AddCheckpointState(const std::string &name, StateSaver save) {
    states_.emplace_back(name, std::move(save));
  }
  const std::vector<std::pair<std::string, StateSaver>> &CheckpointStates() const {
    return states_;
  }
  // Called after each checkpoint written by the checkpoint process (the case's outputs that
  // must match the checkpoint's step, e.g. impact.csv so far). Collective.
  void AddCheckpointListener(Hook hook) { checkpoint_listeners_.push_back(std::move(hook)); }
  PetscErrorCode RunCheckpointListeners();
  // Particles inside this region are removed (and counted) at each migration.
  void SetRemovalRegion(RemovalRegion region) { removal_ = std::move(region); }
  // Recomputes V, rho, p of the swarm state (used at start and by diagnostics).
  PetscErrorCode EvaluateSwarmState();

  // TS callbacks (public for the C trampolines).
  PetscErrorCode RHS(Vec X, Vec F);
  PetscErrorCode IFunction(Vec X, Vec Xdot, Vec F);
  PetscErrorCode IJacobian(Vec X, Real shift, Mat J, Mat P);
  // -ts_kdk_implicit_viscosity: backward Euler for the implicit units at X's positions,
  // u += du with (I/dt - A) du = a_I(X) (one Krylov solve). Collective.
  PetscErrorCode ImplicitKick(Vec X, Real dt);
  PetscErrorCode PreStage();
  PetscErrorCode PostStage();
  // Checks the assembled d a_I/du against differences of a_I at fixed positions (a_I is
  // linear in u: exact up to round-off) for a velocity perturbation of every particle;
  // returns max |J v - FD| / max |FD| over the u rows of particles with implicit terms. Collective.
  PetscErrorCode CheckImplicitJacobian(Real *rel_error);
  PetscErrorCode CheckImplicitSystem(PetscBool *same);
  PetscErrorCode PostStep();
  PetscErrorCode ChooseStep(Real h, Real *next_h);
  PetscErrorCode Monitor(PetscInt step, Real t);

 private:
  // KickDriftKickHost: what the kdk TS needs (its particles, drift, implicit kick)
  Particles &KdkParticles() override { return *particles_; }
  const std::vector<Real> &KdkLastDrift() const override { return scheme_->LastEvaluation().drift; }
  PetscErrorCode KdkImplicitKick(Vec X, Real dt) override;
  PetscErrorCode ReadOptions(MPI_Comm comm);
  PetscErrorCode SetupImplicitKick(MPI_Comm comm);
  PetscErrorCode SetupImexStages();
  PetscErrorCode CheckTSType(MPI_Comm comm, bool kdk);
  // The TS vector holds the particles in the swarm's order. NewSolution makes a vector (and the
  // implicit Jacobian) for a new order; UpdateSolution copies x, u into the kept vector when no
  // rank's order changed since (LayoutChanged), which is then the only per-step copy.
  PetscErrorCode NewSolution();
  PetscErrorCode UpdateSolution();
  PetscErrorCode LayoutChanged(bool *changed);
  PetscErrorCode SwarmToVec(Vec X);
  std::vector<GlobalId> layout_ids_;  // the ids of this rank's particles in X_'s order
  long long solutions_new_ = 0, solutions_kept_ = 0;
  PetscErrorCode Unpack(Vec X);  // x_, u_ from the packed state
  PetscErrorCode EvaluateImplicit(Vec X);
  Mat J_ = nullptr;
  KSP ksp_ = nullptr;  // -ts_kdk_implicit_viscosity
  KickStats last_kick_;
  std::vector<Real> x_implicit_;  // the packed state of the last implicit evaluation
  PetscLogEvent solve_event_ = 0;
  PetscBool check_jacobian_ = PETSC_FALSE;
  PetscBool jacobian_per_step_ = PETSC_TRUE;  // -imex_jacobian_per_step
  Mat jacobian_mat_ = nullptr;                // the matrix of the last assembly, its step and shift
  PetscInt jacobian_step_ = -1;
  Real jacobian_shift_ = 0;
  PetscErrorCode VecToSwarm(Vec X);
  PetscErrorCode CheckBlowUp();
  std::string failure_, stop_reason_;
  StopRequests stops_;
  double last_step_wall_ = -1;  // MPI_Wtime() at the previous PostStep
  Particles *particles_ = nullptr;
  const Domain *domain_ = nullptr;
  Scheme *scheme_ = nullptr;
  TS ts_ = nullptr;
  Vec X_ = nullptr;
  MassBookkeeping book_;
  TimeStepConstants constants_;
  TimeStepLimit last_limit_;
  Real blowup_speed_ = 0;  // [m/s]
  PetscInt monitor_every_ = 0;
  std::string dump_prefix_ = "blowup";
  struct Process {
    std::string name;
    PetscLogEvent event;
    Hook hook;
  };
  std::vector<Process> processes_[3];
  PetscErrorCode RunStage(StepStage stage);
  std::vector<std::pair<std::string, StateSaver>> states_;
  std::vector<Hook> checkpoint_listeners_;
  RemovalRegion removal_;
  std::vector<Real> x_, u_, dudt_;
};

// Registers the TSAdapt type "sph" (eq. 10); idempotent.
PetscErrorCode RegisterTSAdaptSPH();

}  // namespace impactsph
