#include "impactsph/time/integrator.hpp"

#include <petsc/private/tsimpl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "impactsph/core/log.hpp"

namespace impactsph {

namespace {

const char *const kTermNames[] = {"convection", "viscosity", "surface_tension", "acceleration"};

PetscErrorCode RHSTrampoline(TS ts, PetscReal t, Vec X, Vec F, void *ctx) {
  return static_cast<Integrator *>(ctx)->RHS(X, F);
}

PetscErrorCode PostStepTrampoline(TS ts) {
  void *ctx;
  PetscCall(TSGetApplicationContext(ts, &ctx));
  return static_cast<Integrator *>(ctx)->PostStep();
}

PetscErrorCode MonitorTrampoline(TS ts, PetscInt step, PetscReal t, Vec X, void *ctx) {
  return static_cast<Integrator *>(ctx)->Monitor(step, t);
}

PetscErrorCode TSAdaptChoose_SPH(TSAdapt adapt, TS ts, PetscReal h, PetscInt *next_sc, PetscReal *next_h,
                                 PetscBool *accept, PetscReal *wlte, PetscReal *wltea, PetscReal *wlter) {
  PetscFunctionBeginUser;
  void *ctx;
  PetscCall(TSGetApplicationContext(ts, &ctx));
  PetscCheck(ctx, PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_WRONGSTATE, "TSAdapt sph needs an impactsph Integrator");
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
  if (X_) VecDestroy(&X_);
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

PetscErrorCode Integrator::Setup(Particles &particles, const Domain &domain, Scheme &scheme, Real default_max_time) {
  PetscFunctionBeginUser;
  particles_ = &particles;
  domain_ = &domain;
  scheme_ = &scheme;
  MPI_Comm comm = particles.Comm();
  PetscCall(RegisterTSAdaptSPH());
  Real cmax = 0;
  for (const auto &ph : scheme.GetMaterials().Phases()) cmax = std::max(cmax, ph.c);
  Real blowup_factor = 10;
  char prefix[PETSC_MAX_PATH_LEN] = "blowup";
  PetscOptionsBegin(comm, nullptr, "Time integration", "impactsph");
  PetscCall(PetscOptionsReal("-ts_sph_C1", "C1 of eq. (10), convection [-]", "Integrator", constants_.C[0], &constants_.C[0], nullptr));
  PetscCall(PetscOptionsReal("-ts_sph_C2", "C2 of eq. (10), viscosity [-]", "Integrator", constants_.C[1], &constants_.C[1], nullptr));
  PetscCall(PetscOptionsReal("-ts_sph_C3", "C3 of eq. (10), surface tension [-]", "Integrator", constants_.C[2], &constants_.C[2], nullptr));
  PetscCall(PetscOptionsReal("-ts_sph_C4", "C4 of eq. (10), acceleration [-]", "Integrator", constants_.C[3], &constants_.C[3], nullptr));
  PetscCall(PetscOptionsReal("-blowup_speed_over_c", "Stop when any |u| exceeds this times the largest speed of sound [-]",
                             "Integrator", blowup_factor, &blowup_factor, nullptr));
  PetscCall(PetscOptionsInt("-sph_monitor", "Print a monitor line every N steps (0: never)", "Integrator", monitor_every_, &monitor_every_, nullptr));
  PetscCall(PetscOptionsString("-blowup_dump", "Path prefix of the per-rank CSV dump written on blow-up", "Integrator", prefix, prefix, sizeof prefix, nullptr));
  PetscOptionsEnd();
  for (int k = 0; k < 4; ++k)
    PetscCheck(std::isfinite(constants_.C[k]) && constants_.C[k] > 0 && constants_.C[k] <= 2, comm, PETSC_ERR_ARG_OUTOFRANGE,
               "-ts_sph_C%d must be in (0, 2], got %g", k + 1, (double)constants_.C[k]);
  PetscCheck(blowup_factor > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-blowup_speed_over_c must be > 0, got %g", (double)blowup_factor);
  PetscCheck(monitor_every_ >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-sph_monitor must be >= 0, got %d", (int)monitor_every_);
  blowup_speed_ = blowup_factor * cmax;
  dump_prefix_ = prefix;

  const size_t nphase = scheme.GetMaterials().Phases().size();  // per-phase counts, never empty
  if (book_.removed_per_phase.size() < nphase) book_.removed_per_phase.resize(nphase, 0);
  if (book_.added_per_phase.size() < nphase) book_.added_per_phase.resize(nphase, 0);
  PetscCall(Migrate(particles, domain, &book_, removal_));
  PetscCall(scheme.Rebuild(particles));
  PetscCall(TSCreate(comm, &ts_));
  PetscCall(TSSetApplicationContext(ts_, this));
  PetscCall(TSSetType(ts_, TSRK));
  PetscCall(TSRKSetType(ts_, TSRK3));  // rk 2b amplifies undamped particle-scale acoustic modes (tests/time/test_acoustic_stability.cpp)
  PetscCall(TSSetProblemType(ts_, TS_NONLINEAR));
  PetscCall(TSSetRHSFunction(ts_, nullptr, RHSTrampoline, this));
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
  if (monitor_every_ > 0) PetscCall(TSMonitorSet(ts_, MonitorTrampoline, this, nullptr));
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
  if (X_) {
    PetscCall(TSReset(ts_));  // keeps time, step number and dt; drops vectors of the old size
    PetscCall(VecDestroy(&X_));
  }
  X_ = X;
  PetscCall(TSSetSolution(ts_, X_));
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

PetscErrorCode Integrator::RHS(Vec X, Vec F) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscInt nl;
  PetscCall(VecGetLocalSize(X, &nl));
  const PetscInt n = nl / (2 * dim);
  const Real *a;
  Real *f;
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
  PetscCall(scheme_->Evaluate(x_.data(), u_.data(), dudt_.data()));
  PetscCall(VecGetArray(F, &f));
  for (PetscInt i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) {
      f[2 * dim * i + d] = u_[dim * i + d];  // dx/dt = u
      f[2 * dim * i + dim + d] = dudt_[dim * i + d];
    }
  PetscCall(VecRestoreArray(F, &f));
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
    char path[PETSC_MAX_PATH_LEN];
    PetscCall(PetscSNPrintf(path, sizeof path, "%s-rank%d.csv", dump_prefix_.c_str(), (int)rank));
    FILE *fp = std::fopen(path, "w");
    bool dumped = fp != nullptr;
    if (fp) {
      std::fprintf(fp, "id,x[m],y[m],z[m],ux[m/s],uy[m/s],uz[m/s]\n");
      for (PetscInt i = 0; i < n; ++i) {
        std::fprintf(fp, "%lld", (long long)id[i]);
        for (int d = 0; d < 3; ++d) std::fprintf(fp, ",%.17g", d < dim ? (double)xs[dim * i + d] : 0.0);
        for (int d = 0; d < 3; ++d) std::fprintf(fp, ",%.17g", d < dim ? (double)us[dim * i + d] : 0.0);
        std::fprintf(fp, "\n");
      }
      dumped = !std::ferror(fp);
      dumped = std::fclose(fp) == 0 && dumped;
    }
    const std::string dump_note = dumped ? std::string("state dumped to ") + path
                                         : std::string("no state dump: cannot write ") + path + " (-blowup_dump, -run_dir)";
    if (bad >= 0)
      PetscCall(PetscPrintf(PETSC_COMM_SELF,
                            "[%d] impactsph: blow-up at step %d, t = %.9e s: particle id %lld at (%g, %g, %g) m has |u| = %g m/s "
                            "(limit %g m/s = -blowup_speed_over_c x max c); %s\n",
                            (int)rank, (int)StepNumber(), (double)Time(), (long long)id[bad], (double)xs[dim * bad],
                            (double)xs[dim * bad + 1], dim == 3 ? (double)xs[dim * bad + 2] : 0.0, (double)worst,
                            (double)blowup_speed_, dump_note.c_str()));
    // The error below may abort all ranks: every rank's message and dump must be out first.
    std::fflush(stdout);
    PetscCallMPI(MPI_Barrier(particles_->Comm()));
  }
  PetscCall(particles_->RestoreField(field::kId, &id));
  PetscCall(particles_->RestoreField(field::kVelocity, &us));
  PetscCall(particles_->RestoreField(field::kPosition, &xs));
  PetscCheck(!gbad, particles_->Comm(), PETSC_ERR_FP, "numerical blow-up at step %d, t = %g s (see the message above)",
             (int)StepNumber(), (double)Time());
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::PostStep() {
  PetscFunctionBeginUser;
  Vec X;
  PetscCall(TSGetSolution(ts_, &X));
  PetscCall(VecToSwarm(X));
  PetscCall(scheme_->StoreFields(*particles_));  // V, rho, p of the last stage travel with the particles
  PetscCall(CheckBlowUp());
  PetscCall(RunStage(StepStage::kBeforeMigration));
  PetscCall(Migrate(*particles_, *domain_, &book_, removal_));
  PetscCall(scheme_->Rebuild(*particles_));
  PetscCall(NewSolution());
  PetscCall(RunStage(StepStage::kAfterMigration));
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
  PetscCallMPI(MPI_Allreduce(dev.data(), gdev.data(), (int)dev.size(), MPIU_REAL, MPI_MAX, particles_->Comm()));
  PetscCall(PetscPrintf(particles_->Comm(), "%6d SPH t=%.6e s dt=%.4e s (%s) N=%d", (int)step, (double)t, (double)dt,
                        last_limit_.binding >= 0 ? kTermNames[last_limit_.binding] : "-", (int)N));
  for (int k = 0; k < mat.NumPhases(); ++k)
    if (!mat.Get(k).IsWall()) PetscCall(PetscPrintf(particles_->Comm(), " max|rho/rho0-1|_%s=%.2e", mat.Get(k).name.c_str(), (double)gdev[k]));
  PetscCall(PetscPrintf(particles_->Comm(), "\n"));
  PetscFunctionReturn(0);
}

PetscErrorCode Integrator::Solve() {
  PetscFunctionBeginUser;
  PetscCall(TSSolve(ts_, nullptr));
  Vec X;
  PetscCall(TSGetSolution(ts_, &X));
  PetscCall(VecToSwarm(X));
  PetscCall(EvaluateSwarmState());
  PetscFunctionReturn(0);
}

}  // namespace impactsph
