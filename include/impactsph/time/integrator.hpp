// Time integration of eq. (4) with PETSc TS. The TS solution vector packs, per owned
// particle, [position (dim), velocity (dim)]; the right-hand side is Scheme::Evaluate.
// Default: explicit midpoint (-ts_type rk -ts_rk_type 2b), the paper's predictor-corrector,
// with the step of eq. (10) from the TSAdapt type "sph" (registered here, the default).
// Between steps the state goes back to the swarm, particles migrate, the halo is rebuilt
// and the TS gets a vector of the new local size (TSReset + TSSetSolution).
#pragma once
#include <petscts.h>

#include <functional>
#include <string>
#include <vector>

#include "impactsph/parallel/migrate.hpp"
#include "impactsph/physics/scheme.hpp"

namespace impactsph {

// State of a module that a checkpoint carries besides the particles (the impact case's
// inlet, the diagnostics' sampled history): small arrays, the same on every rank.
struct StateSection {
  std::vector<Real> reals;
  std::vector<long long> ints;
};

class Integrator {
 public:
  using Hook = std::function<PetscErrorCode(Integrator &)>;
  Integrator() = default;
  Integrator(const Integrator &) = delete;
  Integrator &operator=(const Integrator &) = delete;
  ~Integrator();

  // Creates and configures the TS (TSSetFromOptions: -ts_max_time, -ts_monitor, ...).
  // default_max_time [s] is used unless -ts_max_time is given. Collective.
  PetscErrorCode Setup(Particles &particles, const Domain &domain, Scheme &scheme, Real default_max_time);
  PetscErrorCode Solve();

  TS GetTS() const { return ts_; }
  Particles &GetParticles() { return *particles_; }
  Scheme &GetScheme() { return *scheme_; }
  const Domain &GetDomain() const { return *domain_; }
  MassBookkeeping &Book() { return book_; }
  PetscInt StepNumber() const;
  Real Time() const;
  const TimeStepLimit &LastLimit() const { return last_limit_; }
  TimeStepConstants &Constants() { return constants_; }
  // Called after each step, once the swarm holds the new state (after migration).
  void AddPostStepHook(Hook hook) { hooks_.push_back(std::move(hook)); }
  // Called after each step on the swarm state before migration: may change zones and
  // velocities, append particles (they migrate to their owners right after).
  void AddPreMigrationHook(Hook hook) { pre_hooks_.push_back(std::move(hook)); }
  // A module's state for the checkpoints (io/checkpoint.hpp writes every registered one
  // under /state/<name>; the module reads it back with ReadCheckpointState on restart).
  using StateSaver = std::function<PetscErrorCode(StateSection *)>;
  void AddCheckpointState(const std::string &name, StateSaver save) { states_.emplace_back(name, std::move(save)); }
  const std::vector<std::pair<std::string, StateSaver>> &CheckpointStates() const { return states_; }
  // Particles inside this region are removed (and counted) at each migration.
  void SetRemovalRegion(RemovalRegion region) { removal_ = std::move(region); }
  // Recomputes V, rho, p of the swarm state (used at start and by diagnostics).
  PetscErrorCode EvaluateSwarmState();

  // TS callbacks (public for the C trampolines).
  PetscErrorCode RHS(Vec X, Vec F);
  PetscErrorCode PostStep();
  PetscErrorCode ChooseStep(Real h, Real *next_h);
  PetscErrorCode Monitor(PetscInt step, Real t);

 private:
  PetscErrorCode NewSolution();
  PetscErrorCode VecToSwarm(Vec X);
  PetscErrorCode CheckBlowUp();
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
  std::vector<Hook> hooks_, pre_hooks_;
  std::vector<std::pair<std::string, StateSaver>> states_;
  RemovalRegion removal_;
  std::vector<Real> x_, u_, dudt_;
};

// Registers the TSAdapt type "sph" (eq. 10); idempotent.
PetscErrorCode RegisterTSAdaptSPH();

}  // namespace impactsph
