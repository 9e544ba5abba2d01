// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/time/integrator.hpp"

#include <petsc/private/tsimpl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "impactsph/core/csv_table.hpp"
#include "impactsph/core/log.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/physics/viscous_operator.hpp"
#include "impactsph/time/solver_options.hpp"

namespace impactsph {

namespace {

const char *const kTermNames[] = {"convection", "viscosity", "surface_tension", "acceleration"};
// The inputs behind each bound of eq. (10), named when the first step cannot advance.
const char *const kTermInputs[] = {
    "C1 h / (|u| + c): the speeds of sound -<phase>_c and the velocities (-impact_U0)",
    "C2 h^2 / nu: nu = -<phase>_mu / -<phase>_rho0",
    "C3 sqrt(rho h^3 / (2 pi sigma)): -sigma_<phase>_<phase> and -<phase>_rho0",
    "C4 sqrt(h / |a|): the forces (-gravity, the pressures from -<phase>_c, -p_back)"};

PetscErrorCode RHSTrampoline(TS ts, PetscReal t, Vec X, Vec F, void *ctx) {
  return static_cast<Integrator *>(ctx)->RHS(X, F);
}

PetscErrorCode IFunctionTrampoline(TS ts, PetscReal t, Vec X, Vec Xdot, Vec F, void *ctx) {
  return static_cast<Integrator *>(ctx)->IFunction(X, Xdot, F);
}

PetscErrorCode IJacobianTrampoline(TS ts, PetscReal t, Vec X, Vec Xdot, PetscReal shift, Mat J,
                                   Mat P, void *ctx) {
  return static_cast<Integrator *>(ctx)->IJacobian(X, shift, J, P);
}

PetscErrorCode PreStageTrampoline(TS ts, PetscReal t) {
  void *ctx;
  PetscCall(TSGetApplicationContext(ts, &ctx));
  return static_cast<Integrator *>(ctx)->PreStage();
}

PetscErrorCode PostStageTrampoline(TS ts, PetscReal t, PetscInt i, Vec *Y) {
  void *ctx;
  PetscCall(TSGetApplicationContext(ts, &ctx));
  return static_cast<Integrator *>(ctx)->PostStage();
}

PetscErrorCode PostStepTrampoline(TS ts) {
  void *ctx;
  PetscCall(TSGetApplicationContext(ts, &ctx));
  return static_cast<Integrator *>(ctx)->PostStep();
}

PetscErrorCode MonitorTrampoline(TS ts, PetscInt step, PetscReal t, Vec X, void *ctx) {
  return static_cast<Integrator *>(ctx)->Monitor(step, t);
}

PetscErrorCode TSAdaptChoose_SPH(TSAdapt adapt, TS ts, PetscReal h, PetscInt *next_sc,
                                 PetscReal *next_h, PetscBool *accept, PetscReal *wlte,
                                 PetscReal *wltea, PetscReal *wlter) {
  PetscFunctionBeginUser;
  void *ctx;
  PetscCall(TSGetApplicationContext(ts, &ctx));
  PetscCheck(ctx, PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_WRONGSTATE,
             "TSAdapt sph needs an impactsph Integrator");
  Real dt;
  PetscCall(static_cast<Integrator *>(ctx)->ChooseStep(h, &dt));
  dt *= adapt->safety;
  dt = std::min(std::max(dt, h * adapt->clip[0]), h * adapt->clip[1]);
  dt = std::min(std::max(dt, adapt->dt_min), adapt->dt_max);
  *next_sc = 0;
  *next_h = dt;
  *accept = PETSC_TRUE;  // explicit scheme: eq. (10) is a stability bound, evaluated every step
  *wlte = -1;
  *wltea = -1;
  *wlter = -1;
  PetscFunctionReturn(0);
}

PetscErrorCode TSAdaptCreate_SPH(TSAdapt adapt) {
  PetscFunctionBeginUser;
  adapt->ops->choose = TSAdaptChoose_SPH;
  adapt->safety = 1.0;  // eq. (10) already holds its constants C1..C4
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RegisterTSAdaptSPH() {
  static bool done = false;
  PetscFunctionBeginUser;
  if (!done) PetscCall(TSAdaptRegister("sph", TSAdaptCreate_SPH));
  done = true;
  PetscFunctionReturn(0);
}

Integrator::~Integrator() {
  if (ksp_) KSPDestroy(&ksp_);
  if (X_) VecDestroy(&X_);
  if (J_) MatDestroy(&J_);
  if (ts_) TSDestroy(&ts_);
}

PetscInt Integrator::StepNumber() const {
  PetscInt s = 0;
  if (ts_) TSGetStepNumber(ts_, &s);
  return s;
}

Real Integrator::Time() const {
  PetscReal t = 0;
  if (ts_) TSGetTime(ts_, &t);
  return t;
}

PetscErrorCode Integrator::Setup(Particles &particles, const Domain &domain, Scheme &scheme,
                                 const TimeScheme &time, Real default_max_time) {
  PetscFunctionBeginUser;
  particles_ = &particles;
  domain_ = &domain;
  scheme_ = &scheme;
  MPI_Comm comm = particles.Comm();
  PetscCheck(scheme.Imex() == time.implicit_viscosity, comm, PETSC_ERR_ARG_WRONGSTATE,
             "Integrator::Setup: the scheme was set up for another time integration (Scheme::Setup "
             "with TimeScheme::Needs())");
  PetscCall(CheckSolverOptions(comm));
  PetscCall(RegisterTSAdaptSPH());
  PetscCall(RegisterTSKDK());
  PetscCall(ReadOptions(comm));
  const size_t nphase = scheme.GetMaterials().Phases().size();  // per-phase counts, never empty
  if (book_.removed_per_phase.size() < nphase) book_.removed_per_phase.resize(nphase, 0);
  if (book_.added_per_phase.size() < nphase) book_.added_per_phase.resize(nphase, 0);
  PetscCall(Migrate(particles, domain, &book_, removal_));
  PetscCall(scheme.Rebuild(particles));
  PetscCall(TSCreate(comm, &ts_));
  PetscCall(TSSetApplicationContext(ts_, this));
  PetscCall(TSSetType(ts_, TSRK));
  PetscCall(TSRKSetType(ts_, TSRK3));  // rk 2b amplifies undamped particle-scale acoustic modes
                                       // (tests/time/test_acoustic_stability.cpp)
  PetscCall(TSSetProblemType(ts_, TS_NONLINEAR));
  PetscCall(TSSetRHSFunction(ts_, nullptr, RHSTrampoline, this));
  if (scheme.Imex()) PetscCall(time.kdk ? SetupImplicitKick(comm) : SetupImexStages());
  PetscCall(TSSetPostStep(ts_, PostStepTrampoline));
  PetscCall(TSSetMaxTime(ts_, default_max_time));
  PetscCall(TSSetMaxSteps(ts_, PETSC_MAX_INT));
  PetscCall(TSSetExactFinalTime(ts_, TS_EXACTFINALTIME_MATCHSTEP));
  TSAdapt adapt;
  PetscCall(TSGetAdapt(ts_, &adapt));
  PetscCall(TSAdaptSetType(adapt, "sph"));
  PetscCall(NewSolution());
  // Initial step from eq. (10) at the initial state.
  PetscCall(EvaluateSwarmState());
  PetscCall(TSSetTimeStep(ts_, last_limit_.dt));
  PetscCall(TSSetFromOptions(ts_));
  PetscCall(TSKDKSetHost(ts_, this));
  PetscCall(CheckTSType(comm, time.kdk));
  if (monitor_every_ > 0) PetscCall(TSMonitorSet(ts_, MonitorTrampoline, this, nullptr));
  PetscFunctionReturn(0);
}

// The options of Setup: eq. (10)'s constants, the blow-up check, the monitor, the stop requests.
PetscErrorCode Integrator::ReadOptions(MPI_Comm comm) {
  PetscFunctionBeginUser;
  Real cmax = 0;
  for (const auto &ph : scheme_->GetMaterials().Phases()) cmax = std::max(cmax, ph.c);
  Real blowup_factor = 10;
  char prefix[PETSC_MAX_PATH_LEN] = "blowup";
  PetscOptionsBegin(comm, nullptr, "Time integration", "impactsph");
  PetscCall(OptionsReal("-ts_sph_C1", "C1 of eq. (10), convection [-]", "Integrator",
                        constants_.C[0], &constants_.C[0], nullptr));
  PetscCall(OptionsReal("-ts_sph_C2", "C2 of eq. (10), viscosity [-]", "Integrator",
                        constants_.C[1], &constants_.C[1], nullptr));
  PetscCall(OptionsReal("-ts_sph_C3", "C3 of eq. (10), surface tension [-]", "Integrator",
                        constants_.C[2], &constants_.C[2], nullptr));
  PetscCall(OptionsReal("-ts_sph_C4", "C4 of eq. (10), acceleration [-]", "Integrator",
                        constants_.C[3], &constants_.C[3], nullptr));
  PetscCall(OptionsReal("-blowup_speed_over_c",
                        "Stop when any |u| exceeds this times the largest speed of sound [-]",
                        "Integrator", blowup_factor, &blowup_factor, nullptr));
  PetscCall(OptionsInt("-sph_monitor", "Print a monitor line every N steps [-] (0: never)",
                       "Integrator", monitor_every_, &monitor_every_, nullptr));
  PetscCall(OptionsString("-blowup_dump", "Path prefix of the per-rank CSV dump written on blow-up",
                          "Integrator", prefix, prefix, sizeof prefix, nullptr));
  if (scheme_->Imex()) {
    PetscCall(OptionsBool("-imex_check_jacobian",
                          "IMEX: check the assembled viscous Jacobian against differences at start "
                          "(error above 1e-9)",
                          "Integrator", check_jacobian_, &check_jacobian_, nullptr));
    PetscCall(OptionsBool("-imex_jacobian_per_step",
                          "IMEX: assemble the viscous Jacobian once per step (at the first stage's "
                          "state) and only shift it "
                          "for the later stages and Newton iterations",
                          "Integrator", jacobian_per_step_, &jacobian_per_step_, nullptr));
  }
  PetscOptionsEnd();
  for (int k = 0; k < 4; ++k)
    PetscCheck(std::isfinite(constants_.C[k]) && constants_.C[k] > 0 && constants_.C[k] <= 2, comm,
               PETSC_ERR_ARG_OUTOFRANGE, "-ts_sph_C%d must be in (0, 2], got %g", k + 1,
               (double)constants_.C[k]);
  PetscCheck(IsFinitePositive(blowup_factor) && blowup_factor <= 1000, comm,
             PETSC_ERR_ARG_OUTOFRANGE,
             "-blowup_speed_over_c must be in (0, 1000] (above it the check never fires in a "
             "weakly compressible flow), got %g",
             (double)blowup_factor);
  PetscCheck(monitor_every_ >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-sph_monitor must be >= 0, got %d", (int)monitor_every_);
  PetscCall(stops_.SetFromOptions(comm));
  blowup_speed_ = blowup_factor * cmax;
  dump_prefix_ = prefix;
  PetscFunctionReturn(0);
}

// -ts_kdk_implicit_viscosity: (I/dt - A) du = a_I, one Krylov solve per step; the same
// defaults as the IMEX path's (-ksp_*, -pc_* override).
PetscErrorCode Integrator::SetupImplicitKick(MPI_Comm comm) {
  PetscFunctionBeginUser;
  PetscCall(KSPCreate(comm, &ksp_));
  PetscCall(KSPSetType(ksp_, KSPGMRES));
  PC pc;
  PetscCall(KSPGetPC(ksp_, &pc));
  PetscCall(PCSetType(pc, PCJACOBI));
  PetscCall(KSPSetTolerances(ksp_, 1e-10, PETSC_DEFAULT, PETSC_DEFAULT, 200));
  PetscCall(KSPSetFromOptions(ksp_));
  PetscCall(NamedEvent("implicit_viscous_kick", &solve_event_));
  PetscFunctionReturn(0);
}

// ARKIMEX: f_I is linear in u at fixed x but not in x: Newton (basic line search) converges
// in two iterations (the first makes x exact, the x rows being shift I; the second removes
// the residual of the moved positions) with the Jacobian of the first (lag 2: one assembly
// per stage). Defaults; -snes_*, -ksp_*, -pc_* override.
PetscErrorCode Integrator::SetupImexStages() {
  PetscFunctionBeginUser;
  PetscCall(TSSetIFunction(ts_, nullptr, IFunctionTrampoline, this));
  SNES snes;
  KSP ksp;
  SNESLineSearch ls;
  PetscCall(TSGetSNES(ts_, &snes));
  PetscCall(SNESSetType(snes, SNESNEWTONLS));
  PetscCall(SNESGetLineSearch(snes, &ls));
  PetscCall(SNESLineSearchSetType(ls, SNESLINESEARCHBASIC));
  PetscCall(SNESSetTolerances(snes, PETSC_DEFAULT, 1e-8, PETSC_DEFAULT, 10, PETSC_DEFAULT));
  PetscCall(SNESSetLagJacobian(snes, 2));
  PetscCall(SNESGetKSP(snes, &ksp));
  PetscCall(KSPSetType(ksp, KSPGMRES));
  PC pc;
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PCSetType(pc, PCJACOBI));  // ILU costs more than its saved iterations (impact: 6 vs 8)
  PetscCall(KSPSetTolerances(ksp, 1e-10, PETSC_DEFAULT, PETSC_DEFAULT, 200));
  PetscCall(TSSetPreStage(ts_, PreStageTrampoline));
  PetscCall(TSSetPostStage(ts_, PostStageTrampoline));
  PetscCall(NamedEvent("implicit_stage", &solve_event_));
  PetscFunctionReturn(0);
}

// After TSSetFromOptions: the TS type must suit the scheme (explicit types, or the implicit
// split's own); the implicit units are named, and -imex_check_jacobian runs.
PetscErrorCode Integrator::CheckTSType(MPI_Comm comm, bool kdk) {
  PetscFunctionBeginUser;
  {  // what PETSc accepts but this right-hand side cannot serve
    TSType type;
    PetscCall(TSGetType(ts_, &type));
    const std::string t = type;
    const bool explicit_type =
        t == TSEULER || t == TSRK || t == TSSSP || t == TSGLEE || t == kTSKickDriftKick;
    PetscCheck(explicit_type || scheme_->Imex(), comm, PETSC_ERR_ARG_WRONG,
               "-ts_type %s is not supported: the scheme gives PETSc an explicit right-hand side "
               "only (an implicit TS type would "
               "difference a dense Jacobian); use rk (the default, -ts_rk_type), euler, ssp, glee, "
               "kdk, or arkimex (implicit viscosity)",
               type);
  }
  if (!scheme_->Imex()) PetscFunctionReturn(0);
  TSType type;
  PetscCall(TSGetType(ts_, &type));
  PetscCheck(
      std::string(type) == (kdk ? kTSKickDriftKick : TSARKIMEX), comm, PETSC_ERR_ARG_WRONG,
      "IMEX scheme but TS type %s (-ts_type arkimex, or kdk with -ts_kdk_implicit_viscosity)",
      type);
  PetscCall(PetscPrintf(comm, kdk ? "kick-drift-kick, backward Euler for the implicit units:"
                                  : "IMEX (TS arkimex): implicit units:"));
  for (const auto &u : scheme_->Units())
    if (u->Implicit()) PetscCall(PetscPrintf(comm, " %s", u->Name()));
  PetscCall(PetscPrintf(comm, "; their bound (C2 h^2/nu) is not part of eq. (10)\n"));
  if (check_jacobian_) {
    Real err;
    PetscCall(CheckImplicitJacobian(&err));
    const Real tol = 1e-9;
    PetscCall(PetscPrintf(comm,
                          "IMEX Jacobian check: max|J v - (a_I(u + v) - a_I(u))| / max|a_I(u + v) "
                          "- a_I(u)| = %.3e tolerance=%.1e %s\n",
                          (double)err, (double)tol, err <= tol ? "PASS" : "FAIL"));
    PetscCheck(err <= tol, comm, PETSC_ERR_PLIB,
               "-imex_check_jacobian: the assembled Jacobian differs from the differences by %g",
               (double)err);
    PetscBool same;
    PetscCall(CheckImplicitSystem(&same));
    PetscCall(PetscPrintf(comm,
                          "IMEX kick system check: the implicit rows' system (kdk's implicit kick) "
                          "equal to the submatrix of J, entry for entry: %s\n",
                          same ? "PASS" : "FAIL"));
    PetscCheck(same, comm, PETSC_ERR_PLIB,
               "-imex_check_jacobian: the implicit rows' system differs from the submatrix of the "
               "Jacobian");
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::SwarmToVec(Vec X) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscInt n;
  PetscCall(particles_->LocalSize(&n));
  Real *xs, *us, *a;
  PetscCall(particles_->GetField(field::kPosition, &xs));
  PetscCall(particles_->GetField(field::kVelocity, &us));
  PetscCall(VecGetArray(X, &a));
  for (PetscInt i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) {
      a[2 * dim * i + d] = xs[dim * i + d];
      a[2 * dim * i + dim + d] = us[dim * i + d];
    }
  PetscCall(VecRestoreArray(X, &a));
  PetscCall(particles_->RestoreField(field::kVelocity, &us));
  PetscCall(particles_->RestoreField(field::kPosition, &xs));
  PetscFunctionReturn(0);
}

// Collective: true when any rank's particles differ from X_'s, in number or order (a migration
// that moved or removed one, an inlet layer, a removal in a wall, a new load balance).
PetscErrorCode Integrator::LayoutChanged(bool *changed) {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscCall(particles_->LocalSize(&n));
  int local = X_ == nullptr || (size_t)n != layout_ids_.size();
  if (!local && n > 0) {
    GlobalId *id;
    PetscCall(particles_->GetField(field::kId, &id));
    local = !std::equal(layout_ids_.begin(), layout_ids_.end(), id);
    PetscCall(particles_->RestoreField(field::kId, &id));
  }
  int global = 0;
  PetscCallMPI(MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_MAX, particles_->Comm()));
  *changed = global != 0;
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::UpdateSolution() {
  PetscFunctionBeginUser;
  PetscCall(SwarmToVec(X_));
  // What TSReset did for the stepper's history: FSAL tableaus (-ts_rk_type 3bs, 5dp) evaluate
  // their first stage again, since PostStep may have moved particles (periodic wrap, openings).
  PetscCall(TSRestartStep(ts_));
  x_implicit_.clear();
  ++solutions_kept_;
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::NewSolution() {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscInt n;
  PetscCall(particles_->LocalSize(&n));
  Vec X;
  PetscCall(VecCreate(particles_->Comm(), &X));
  PetscCall(VecSetSizes(X, n * 2 * dim, PETSC_DETERMINE));
  PetscCall(VecSetBlockSize(X, 2 * dim));
  PetscCall(VecSetType(X, VECMPI));
  PetscCall(SwarmToVec(X));
  if (X_) {
    PetscCall(TSReset(ts_));  // keeps time, step number and dt; drops vectors of the old size
    PetscCall(VecDestroy(&X_));
  }
  X_ = X;
  PetscCall(TSSetSolution(ts_, X_));
  if (scheme_->Imex()) {  // a matrix of the new size (preallocated at each assembly)
    if (J_) PetscCall(MatDestroy(&J_));
    PetscCall(MatCreate(particles_->Comm(), &J_));
    PetscCall(MatSetSizes(J_, n * 2 * dim, n * 2 * dim, PETSC_DETERMINE, PETSC_DETERMINE));
    PetscCall(MatSetBlockSize(J_, dim));
    PetscCall(MatSetType(J_, MATAIJ));
    PetscCall(MatSetFromOptions(J_));  // -mat_type baij: the dim x dim blocks as blocks
    PetscCall(CheckJacobianType(J_));
    PetscCall(MatXAIJSetPreallocation(J_, dim, nullptr, nullptr, nullptr, nullptr));
    PetscCall(TSSetIJacobian(ts_, J_, J_, IJacobianTrampoline, this));
    x_implicit_.clear();
  }
  GlobalId *id;
  PetscCall(particles_->GetField(field::kId, &id));
  layout_ids_.assign(id, id + n);
  PetscCall(particles_->RestoreField(field::kId, &id));
  ++solutions_new_;
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::EvaluateSwarmState() {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscInt n;
  PetscCall(particles_->LocalSize(&n));
  Real *xs, *us;
  dudt_.resize((size_t)n * dim);
  PetscCall(particles_->GetField(field::kPosition, &xs));
  PetscCall(particles_->GetField(field::kVelocity, &us));
  x_.assign(xs, xs + (size_t)n * dim);
  u_.assign(us, us + (size_t)n * dim);
  PetscCall(particles_->RestoreField(field::kVelocity, &us));
  PetscCall(particles_->RestoreField(field::kPosition, &xs));
  PetscCall(scheme_->Evaluate(x_.data(), u_.data(), dudt_.data()));
  PetscCall(scheme_->StoreFields(*particles_));
  PetscCall(scheme_->StableTimeStep(u_.data(), constants_, &last_limit_));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::Unpack(Vec X) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscInt nl;
  PetscCall(VecGetLocalSize(X, &nl));
  const PetscInt n = nl / (2 * dim);
  const Real *a;
  x_.resize((size_t)n * dim);
  u_.resize((size_t)n * dim);
  dudt_.resize((size_t)n * dim);
  PetscCall(VecGetArrayRead(X, &a));
  for (PetscInt i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) {
      x_[dim * i + d] = a[2 * dim * i + d];
      u_[dim * i + d] = a[2 * dim * i + dim + d];
    }
  PetscCall(VecRestoreArrayRead(X, &a));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::RHS(Vec X, Vec F) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  Real *f;
  PetscCall(Unpack(X));
  const PetscInt n = (PetscInt)(u_.size() / dim);
  PetscCall(scheme_->Evaluate(x_.data(), u_.data(), dudt_.data(),
                              scheme_->Imex() ? EvalPart::kExplicit : EvalPart::kAll));
  PetscCall(VecGetArray(F, &f));
  for (PetscInt i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) {
      f[2 * dim * i + d] = u_[dim * i + d];  // dx/dt = u
      f[2 * dim * i + dim + d] = dudt_[dim * i + d];
    }
  const std::vector<Real> &drift =
      scheme_->LastEvaluation().drift;  // particle shifting: dx/dt = u + du_s
  if (!drift.empty())
    for (PetscInt i = 0; i < n; ++i)
      for (int d = 0; d < dim; ++d) f[2 * dim * i + d] += drift[dim * i + d];
  PetscCall(VecRestoreArray(F, &f));
  PetscFunctionReturn(0);
}

// F = Xdot - [0 ; a_I(X)]: the x rows are Xdot_x (dx/dt = u is explicit).
PetscErrorCode Integrator::IFunction(Vec X, Vec Xdot, Vec F) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscCall(EvaluateImplicit(X));
  const PetscInt n = (PetscInt)(u_.size() / dim);
  const Real *xd;
  Real *f;
  PetscCall(VecGetArrayRead(Xdot, &xd));
  PetscCall(VecGetArray(F, &f));
  for (PetscInt i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) {
      f[2 * dim * i + d] = xd[2 * dim * i + d];
      f[2 * dim * i + dim + d] = xd[2 * dim * i + dim + d] - dudt_[dim * i + d];
    }
  PetscCall(VecRestoreArray(F, &f));
  PetscCall(VecRestoreArrayRead(Xdot, &xd));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::EvaluateImplicit(Vec X) {
  PetscFunctionBeginUser;
  PetscCall(Unpack(X));
  PetscCall(scheme_->Evaluate(x_.data(), u_.data(), dudt_.data(), EvalPart::kImplicit));
  const Real *a;
  PetscInt nl;
  PetscCall(VecGetLocalSize(X, &nl));
  PetscCall(VecGetArrayRead(X, &a));
  x_implicit_.assign(a, a + nl);
  PetscCall(VecRestoreArrayRead(X, &a));
  PetscFunctionReturn(0);
}

// Backward Euler for the implicit units at the positions of X: u <- u + du with
// (I/dt - A) du = A u = a_I(X), A = d a_I/du (a_I is linear in u at fixed x). Solving for
// the increment keeps the Krylov tolerance relative to the viscous force, not to u/dt. Rows
// without implicit terms are (1/dt) I with a zero right-hand side, so their increment is
// zero and their columns drop out: the solve is on the u rows of the implicit particles only
// (a few percent of the system in the impact).
PetscErrorCode Integrator::ImplicitKick(Vec X, Real dt) {
  PetscFunctionBeginUser;
  PetscCheck(ksp_, particles_->Comm(), PETSC_ERR_ORDER,
             "ImplicitKick: no implicit units (-ts_kdk_implicit_viscosity)");
  PetscCall(PetscLogEventBegin(solve_event_, 0, 0, 0, 0));
  const int dim = domain_->Dim();
  PetscCall(EvaluateImplicit(X));  // the scheme's state at X; dudt_ = a_I(X)
  Mat Jr;  // the u rows and columns of the implicit particles, in id order within each rank
  PetscCall(scheme_->AssembleImplicitSystem(1.0 / dt, &Jr));
  const std::vector<PetscInt> &rows =
      scheme_->ImplicitSystemRows();  // the system's rows, in its order
  Vec B, D;
  PetscCall(MatCreateVecs(Jr, &D, &B));
  Real *b;
  PetscCall(VecGetArray(B, &b));
  for (size_t r = 0; r < rows.size(); ++r)
    for (int d = 0; d < dim; ++d) b[dim * r + d] = dudt_[dim * rows[r] + d];
  PetscCall(VecRestoreArray(B, &b));
  PetscCall(KSPReset(ksp_));  // the system changes size every step
  PetscCall(KSPSetOperators(ksp_, Jr, Jr));
  PetscCall(KSPSolve(ksp_, B, D));
  KSPConvergedReason reason;
  PetscCall(KSPGetConvergedReason(ksp_, &reason));
  PetscCheck(reason > 0, particles_->Comm(), PETSC_ERR_NOT_CONVERGED,
             "implicit viscous kick at step %d, t = %g s: the linear solve did not converge (KSP "
             "reason %s; -ksp_type, -pc_type, -ksp_max_it)",
             (int)StepNumber(), (double)Time(), KSPConvergedReasons[reason]);
  const Real *du;
  Real *x;
  PetscCall(VecGetArrayRead(D, &du));
  PetscCall(VecGetArray(X, &x));
  KickStats &ks = last_kick_;
  ks.kicks += 1;
  ks.rows = (PetscInt)rows.size();
  PetscCall(KSPGetIterationNumber(ksp_, &ks.iterations));
  for (int d = 0; d < 3; ++d) ks.lo[d] = 0, ks.hi[d] = -1;
  for (size_t r = 0; r < rows.size(); ++r)
    for (int d = 0; d < dim; ++d) {
      const Real xd = x[2 * dim * rows[r] + d];
      if (r == 0 || xd < ks.lo[d]) ks.lo[d] = xd;
      if (r == 0 || xd > ks.hi[d]) ks.hi[d] = xd;
    }
  for (size_t r = 0; r < rows.size(); ++r)
    for (int d = 0; d < dim; ++d) x[2 * dim * rows[r] + dim + d] += du[dim * r + d];
  PetscCall(VecRestoreArray(X, &x));
  PetscCall(VecRestoreArrayRead(D, &du));
  PetscCall(VecDestroy(&D));
  PetscCall(VecDestroy(&B));
  PetscCall(MatDestroy(&Jr));
  PetscCall(PetscLogEventEnd(solve_event_, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

// J = shift I - d[0 ; a_I]/dX at fixed positions (the x derivative is left out; Newton's
// second iteration takes up the move of the positions).
PetscErrorCode Integrator::IJacobian(Vec X, Real shift, Mat J, Mat P) {
  PetscFunctionBeginUser;
  PetscInt step;
  PetscCall(TSGetStepNumber(ts_, &step));
  if (jacobian_per_step_ && P == jacobian_mat_ && step == jacobian_step_) {
    // J = shift I - d[0 ; a_I]/dX: a new shift moves the diagonal only (a Newton matrix at
    // the positions of the step's first assembly; the residual stays exact)
    if (shift != jacobian_shift_) PetscCall(MatShift(P, shift - jacobian_shift_));
    jacobian_shift_ = shift;
    if (J != P) {
      PetscCall(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
      PetscCall(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
    }
    PetscFunctionReturn(0);
  }
  PetscInt nl;
  const Real *a;
  PetscCall(VecGetLocalSize(X, &nl));
  PetscCall(VecGetArrayRead(X, &a));
  int same = (PetscInt)x_implicit_.size() == nl && std::equal(a, a + nl, x_implicit_.begin()),
      all = 0;
  PetscCall(VecRestoreArrayRead(X, &a));
  PetscCallMPI(MPI_Allreduce(&same, &all, 1, MPI_INT, MPI_MIN, particles_->Comm()));
  if (!all) PetscCall(EvaluateImplicit(X));  // the scheme's state must be that of X
  PetscCall(scheme_->AssembleImplicitJacobian(shift, P));
  jacobian_mat_ = P;
  jacobian_step_ = step;
  jacobian_shift_ = shift;
  if (J != P) {
    PetscCall(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::PreStage() {
  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(solve_event_, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::PostStage() {
  PetscFunctionBeginUser;
  PetscCall(PetscLogEventEnd(solve_event_, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::CheckImplicitJacobian(Real *rel_error) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  Vec X, Y, V, JV;
  PetscCall(TSGetSolution(ts_, &X));
  PetscCall(VecDuplicate(X, &Y));
  PetscCall(VecDuplicate(X, &V));
  PetscCall(VecDuplicate(X, &JV));
  PetscInt nl, lo;
  PetscCall(VecGetLocalSize(X, &nl));
  PetscCall(VecGetOwnershipRange(X, &lo, nullptr));
  const PetscInt n = nl / (2 * dim);
  // v: a fixed pattern of the global particle index (the same on any number of ranks), of
  // the size of the largest speed of sound
  Real cmax = 0;
  for (const auto &ph : scheme_->GetMaterials().Phases()) cmax = std::max(cmax, ph.c);
  Real *v;
  PetscCall(VecGetArray(V, &v));
  for (PetscInt i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) {
      const PetscInt g = lo / (2 * dim) + i;
      v[2 * dim * i + d] = 0;
      v[2 * dim * i + dim + d] = 1e-2 * cmax * std::sin(1.0 + 0.7 * (Real)g + 2.1 * d);
    }
  PetscCall(VecRestoreArray(V, &v));
  PetscCall(VecWAXPY(Y, 1.0, V, X));
  PetscCall(EvaluateImplicit(Y));
  std::vector<Real> a1 = dudt_;
  PetscCall(EvaluateImplicit(X));
  std::vector<Real> a0 = dudt_;
  std::vector<unsigned char> rows(n);
  for (PetscInt i = 0; i < n; ++i) rows[i] = !scheme_->LastEvaluation().prescribed[i];
  PetscCall(scheme_->AssembleImplicitJacobian(0.0, J_));
  PetscCall(MatMult(J_, V, JV));  // -A v
  const Real *jv;
  PetscCall(VecGetArrayRead(JV, &jv));
  Real loc[2] = {0, 0}, glob[2];
  for (PetscInt i = 0; i < n; ++i) {
    if (!rows[i]) continue;
    for (int d = 0; d < dim; ++d) {
      const Real fd = a1[dim * i + d] - a0[dim * i + d];
      loc[0] = std::max(loc[0], std::fabs(-jv[2 * dim * i + dim + d] - fd));
      loc[1] = std::max(loc[1], std::fabs(fd));
    }
  }
  PetscCall(VecRestoreArrayRead(JV, &jv));
  PetscCallMPI(MPI_Allreduce(loc, glob, 2, MPIU_REAL, MPI_MAX, particles_->Comm()));
  *rel_error = glob[1] > 0 ? glob[0] / glob[1] : 0;
  PetscCall(VecDestroy(&JV));
  PetscCall(VecDestroy(&V));
  PetscCall(VecDestroy(&Y));
  PetscFunctionReturn(0);
}

// The system kdk's implicit kick solves, assembled on its own (Scheme::AssembleImplicitSystem),
// against MatCreateSubMatrix of the full Jacobian on the u blocks of the implicit rows: same
// structure and the same bits (MatEqual), so the kick is the solve on those rows of J.
PetscErrorCode Integrator::CheckImplicitSystem(PetscBool *same) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  const Real shift = 1.0 / 3.0;  // any shift: it enters the diagonal blocks
  Vec X;
  PetscCall(TSGetSolution(ts_, &X));
  PetscCall(EvaluateImplicit(X));
  Mat Jr, sub;
  PetscCall(scheme_->AssembleImplicitSystem(shift, &Jr));
  const std::vector<PetscInt> rows = scheme_->ImplicitSystemRows();  // the system's order (by id)
  PetscCall(scheme_->AssembleImplicitJacobian(shift, J_));
  PetscInt lo;
  PetscCall(VecGetOwnershipRange(X, &lo, nullptr));
  std::vector<PetscInt> blocks;
  for (PetscInt i : rows)
    blocks.push_back(2 * (lo / (2 * dim) + i) + 1);  // the u block of particle i
  IS is;
  PetscCall(ISCreateBlock(particles_->Comm(), dim, (PetscInt)blocks.size(), blocks.data(),
                          PETSC_COPY_VALUES, &is));
  PetscCall(MatCreateSubMatrix(J_, is, is, MAT_INITIAL_MATRIX, &sub));
  PetscCall(MatEqual(sub, Jr, same));
  PetscCall(ISDestroy(&is));
  PetscCall(MatDestroy(&sub));
  PetscCall(MatDestroy(&Jr));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::ChooseStep(Real h, Real *next_h) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  Vec X;
  PetscCall(TSGetSolution(ts_, &X));
  PetscInt nl;
  PetscCall(VecGetLocalSize(X, &nl));
  const PetscInt n = nl / (2 * dim);
  const Real *a;
  u_.resize((size_t)n * dim);
  PetscCall(VecGetArrayRead(X, &a));
  for (PetscInt i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) u_[dim * i + d] = a[2 * dim * i + dim + d];
  PetscCall(VecRestoreArrayRead(X, &a));
  // |a| and rho of the last stage evaluation, velocities of the new state.
  PetscCall(scheme_->StableTimeStep(u_.data(), constants_, &last_limit_));
  *next_h = last_limit_.dt;
  // A step that cannot advance the time (0, nan, or below the time's last bit) would repeat
  // the same instant for ever. +inf (no unit limits the step) is clipped by the TS adaptor.
  const Real t = Time(), dt = last_limit_.dt;
  const int bound = last_limit_.binding;
  const std::string inputs =
      StepNumber() == 0 && bound >= 0
          ? std::string("; at the first step it comes from the inputs: ") + kTermInputs[bound]
          : "";
  PetscCheck(dt > 0 && (std::isinf(dt) || t + dt > t), domain_->Comm(), PETSC_ERR_FP,
             "numerical blow-up at step %d, t = %.9e s: the time step of eq. (10) is %g s (bound "
             "by %s), which cannot advance the time%s",
             (int)StepNumber(), (double)t, (double)dt, bound >= 0 ? kTermNames[bound] : "no term",
             inputs.c_str());
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::VecToSwarm(Vec X) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscInt n;
  PetscCall(particles_->LocalSize(&n));
  const Real *a;
  Real *xs, *us;
  PetscCall(VecGetArrayRead(X, &a));
  PetscCall(particles_->GetField(field::kPosition, &xs));
  PetscCall(particles_->GetField(field::kVelocity, &us));
  for (PetscInt i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) {
      xs[dim * i + d] = a[2 * dim * i + d];
      us[dim * i + d] = a[2 * dim * i + dim + d];
    }
  PetscCall(particles_->RestoreField(field::kVelocity, &us));
  PetscCall(particles_->RestoreField(field::kPosition, &xs));
  PetscCall(VecRestoreArrayRead(X, &a));
  PetscFunctionReturn(0);
}

// Every particle of this rank (id, x, u) to PATH.csv with its units sidecar; the note says
// where it went or why it could not be written.
static std::string DumpRankState(const std::string &prefix, int rank, int dim, PetscInt n,
                                 const GlobalId *id, const Real *xs, const Real *us) {
  char path[PETSC_MAX_PATH_LEN];
  std::snprintf(path, sizeof path, "%s-rank%d.csv", prefix.c_str(), rank);
  // the header of names, the units in the sidecar PATH-metadata.json (core/csv_table.hpp)
  static const std::vector<CsvColumn> columns = {
      {"id", "-", "integer", "particle id"},
      {"x", "m", "double", "position, x"},
      {"y", "m", "double", "position, y (0 in 1D)"},
      {"z", "m", "double", "position, z (0 in 1D and 2D)"},
      {"ux", "m/s", "double", "velocity, x"},
      {"uy", "m/s", "double", "velocity, y (0 in 1D)"},
      {"uz", "m/s", "double", "velocity, z (0 in 1D and 2D)"}};
  FILE *fp = std::fopen(path, "w");
  bool dumped = fp != nullptr;
  if (fp) {
    std::fputs(CsvHeader(columns).c_str(), fp);
    for (PetscInt i = 0; i < n; ++i) {
      std::fprintf(fp, "%lld", (long long)id[i]);
      for (int d = 0; d < 3; ++d)
        std::fprintf(fp, ",%.17g", d < dim ? (double)xs[dim * i + d] : 0.0);
      for (int d = 0; d < 3; ++d)
        std::fprintf(fp, ",%.17g", d < dim ? (double)us[dim * i + d] : 0.0);
      std::fprintf(fp, "\n");
    }
    dumped = !std::ferror(fp);
    dumped = std::fclose(fp) == 0 && dumped;
  }
  std::string why;
  if (dumped)
    dumped =
        WriteCsvMetadata(path, columns, "impactsph blow-up dump: every particle of one rank", &why);
  if (dumped) return std::string("state dumped to ") + path;
  return why.empty()
             ? std::string("no state dump: cannot write ") + path + " (-blowup_dump, -run_dir)"
             : "no state dump: " + why + " (-blowup_dump, -run_dir)";
}

PetscErrorCode Integrator::CheckBlowUp() {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscInt n;
  PetscCall(particles_->LocalSize(&n));
  Real *xs, *us;
  GlobalId *id;
  PetscCall(particles_->GetField(field::kPosition, &xs));
  PetscCall(particles_->GetField(field::kVelocity, &us));
  PetscCall(particles_->GetField(field::kId, &id));
  PetscInt bad = -1;
  Real worst = 0;
  for (PetscInt i = 0; i < n; ++i) {
    Real s2 = 0;
    bool finite = true;
    for (int d = 0; d < dim; ++d) {
      s2 += us[dim * i + d] * us[dim * i + d];
      finite = finite && std::isfinite(xs[dim * i + d]);
    }
    const Real s = std::sqrt(s2);
    if (!finite || !std::isfinite(s)) {
      bad = i;
      worst = INFINITY;
      break;
    }
    if (s > blowup_speed_ && s > worst) {
      bad = i;
      worst = s;
    }
  }
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(particles_->Comm(), &rank));
  int lbad = bad >= 0 ? 1 : 0, gbad = 0;
  PetscCallMPI(MPI_Allreduce(&lbad, &gbad, 1, MPI_INT, MPI_MAX, particles_->Comm()));
  if (gbad) {
    const std::string dump_note = DumpRankState(dump_prefix_, (int)rank, dim, n, id, xs, us);
    if (bad >= 0)
      PetscCall(PetscPrintf(PETSC_COMM_SELF,
                            "[%d] impactsph: blow-up at step %d, t = %.9e s: particle id %lld at "
                            "(%g, %g, %g) m has |u| = %g m/s "
                            "(limit %g m/s = -blowup_speed_over_c x max c); %s\n",
                            (int)rank, (int)StepNumber(), (double)Time(), (long long)id[bad],
                            (double)xs[dim * bad], (double)xs[dim * bad + 1],
                            dim == 3 ? (double)xs[dim * bad + 2] : 0.0, (double)worst,
                            (double)blowup_speed_, dump_note.c_str()));
    // The error below may abort all ranks: every rank's message and dump must be out first.
    std::fflush(stdout);
    PetscCallMPI(MPI_Barrier(particles_->Comm()));
  }
  PetscCall(particles_->RestoreField(field::kId, &id));
  PetscCall(particles_->RestoreField(field::kVelocity, &us));
  PetscCall(particles_->RestoreField(field::kPosition, &xs));
  if (gbad) {
    char what[128];
    PetscCall(PetscSNPrintf(what, sizeof what, "numerical blow-up at step %d, t = %.9e s",
                            (int)StepNumber(), (double)Time()));
    NoteCollectiveFailure(what);
  }
  PetscCheck(!gbad, particles_->Comm(), PETSC_ERR_FP,
             "numerical blow-up at step %d, t = %g s (see the message above)", (int)StepNumber(),
             (double)Time());
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::KdkImplicitKick(Vec X, Real dt) {
  PetscFunctionBeginUser;
  if (scheme_->Imex()) PetscCall(ImplicitKick(X, dt));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::PostStep() {
  PetscFunctionBeginUser;
  Vec X;
  PetscCall(TSGetSolution(ts_, &X));
  PetscCall(VecToSwarm(X));
  PetscCall(
      scheme_->StoreFields(*particles_));  // V, rho, p of the last stage travel with the particles
  PetscCall(CheckBlowUp());
  PetscCall(RunStage(StepStage::kBeforeMigration));
  bool out = false;
  PetscErrorCode ierr = Migrate(*particles_, *domain_, &book_, removal_, &out);
  if (ierr && out) {
    char what[160];
    PetscCall(PetscSNPrintf(
        what, sizeof what,
        "a particle position not finite or beyond a closed boundary at step %d, t = %.9e s",
        (int)StepNumber(), (double)Time()));
    NoteCollectiveFailure(what);
  }
  PetscCall(ierr);
  PetscCall(scheme_->Rebuild(*particles_));
  bool changed = true;
  PetscCall(LayoutChanged(&changed));
  PetscCall(changed ? NewSolution() : UpdateSolution());
  PetscCall(RunStage(StepStage::kAfterMigration));
  const double now = MPI_Wtime();
  PetscCall(stops_.Check(domain_->Comm(), last_step_wall_ < 0 ? 0 : now - last_step_wall_,
                         StepNumber(), Time(), &stop_reason_));
  last_step_wall_ = now;
  if (StopRequested()) {  // every rank: the same decision; TSSolve ends after this step
    PetscCall(PetscPrintf(domain_->Comm(), "# stop: %s\n", stop_reason_.c_str()));
    PetscCall(TSSetConvergedReason(ts_, TS_CONVERGED_USER));
  }
  PetscCall(RunStage(StepStage::kOutput));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::AddProcess(StepStage stage, const std::string &name, Hook hook) {
  PetscFunctionBeginUser;
  PetscLogEvent ev = 0;
  if (!name.empty()) PetscCall(NamedEvent(name.c_str(), &ev));
  processes_[(int)stage].push_back({name, ev, std::move(hook)});
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::RunCheckpointListeners() {
  PetscFunctionBeginUser;
  for (auto &h : checkpoint_listeners_) PetscCall(h(*this));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::RunStage(StepStage stage) {
  PetscFunctionBeginUser;
  for (auto &p : processes_[(int)stage]) {
    if (p.event) PetscCall(PetscLogEventBegin(p.event, 0, 0, 0, 0));
    PetscCall(p.hook(*this));
    if (p.event) PetscCall(PetscLogEventEnd(p.event, 0, 0, 0, 0));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::Monitor(PetscInt step, Real t) {
  PetscFunctionBeginUser;
  if (monitor_every_ <= 0 || step % monitor_every_) PetscFunctionReturn(0);
  PetscReal dt;
  PetscCall(TSGetTimeStep(ts_, &dt));
  PetscInt N;
  PetscCall(particles_->GlobalSize(&N));
  // Maximum density deviation per phase, from the last evaluation.
  const Materials &mat = scheme_->GetMaterials();
  std::vector<Real> dev(mat.NumPhases(), 0.0), gdev(mat.NumPhases());
  PetscInt n;
  Real *rho;
  PetscInt *ph;
  PetscCall(particles_->LocalSize(&n));
  PetscCall(particles_->GetField(field::kDensity, &rho));
  PetscCall(particles_->GetField(field::kPhase, &ph));
  for (PetscInt i = 0; i < n; ++i) {
    const Phase &p = mat.Get((int)ph[i]);
    if (!p.IsWall()) dev[ph[i]] = std::max(dev[ph[i]], std::fabs(rho[i] / p.rho0 - 1.0));
  }
  PetscCall(particles_->RestoreField(field::kPhase, &ph));
  PetscCall(particles_->RestoreField(field::kDensity, &rho));
  PetscCallMPI(MPI_Allreduce(dev.data(), gdev.data(), (int)dev.size(), MPIU_REAL, MPI_MAX,
                             particles_->Comm()));
  PetscCall(PetscPrintf(particles_->Comm(), "%6d SPH t=%.6e s dt=%.4e s (%s%s) N=%d", (int)step,
                        (double)t, (double)dt,
                        last_limit_.binding >= 0 ? kTermNames[last_limit_.binding] : "-",
                        scheme_->Imex() ? "; viscosity implicit, not in eq. 10" : "", (int)N));
  for (int k = 0; k < mat.NumPhases(); ++k)
    if (!mat.Get(k).IsWall())
      PetscCall(PetscPrintf(particles_->Comm(), " max|rho/rho0-1|_%s=%.2e", mat.Get(k).name.c_str(),
                            (double)gdev[k]));
  PetscCall(PetscPrintf(particles_->Comm(), "\n"));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::Solve() {
  PetscFunctionBeginUser;
  {  // a run that cannot end: its end time is more steps away than any machine takes (an end
     // time or a speed far off its range); bounded by -ts_max_steps it is not refused
    PetscReal t_max, dt;
    PetscInt max_steps;
    PetscCall(TSGetMaxTime(ts_, &t_max));
    PetscCall(TSGetMaxSteps(ts_, &max_steps));
    PetscCall(TSGetTimeStep(ts_, &dt));
    const double steps = (double)(t_max - Time()) / (double)dt, kMaxRunSteps = 1e9;
    PetscCheck((double)(max_steps - StepNumber()) <= kMaxRunSteps || !(steps > kMaxRunSteps),
               domain_->Comm(), PETSC_ERR_ARG_OUTOFRANGE,
               "the end time t = %g s (-ts_max_time, or the case's end such as -impact_t_star_end "
               "with -impact_D0 / -impact_U0) is "
               "%.3g steps away at this step's dt = %g s of eq. (10): at most %g are allowed; give "
               "a nearer end or bound the run with -ts_max_steps",
               (double)t_max, steps, (double)dt, kMaxRunSteps);
  }
  PetscCall(TSSolve(ts_, nullptr));
  PetscCall(
      PetscInfo(ts_,
                "TS vector: made %lld times (a new particle order on some rank), kept on %lld "
                "steps\n",
                solutions_new_, solutions_kept_));
  Vec X;
  PetscCall(TSGetSolution(ts_, &X));
  PetscCall(VecToSwarm(X));
  PetscCall(EvaluateSwarmState());
  PetscFunctionReturn(0);
}

}  // namespace impactsph
