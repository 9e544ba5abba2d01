// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/cases/setup.hpp"

#include <cmath>

#include "impactsph/core/options.hpp"
#include "impactsph/io/run_identity.hpp"
#include "impactsph/io/snapshot.hpp"

namespace impactsph {

PetscErrorCode Simulation::Begin(
    MPI_Comm comm, const std::function<PetscErrorCode(Particles &)> &register_fields) {
  PetscFunctionBeginUser;
  PetscCall(SphConfigFromOptions(comm, &cfg));
  PetscCall(materials.SetFromOptions(comm, cfg.dim));
  for (int a = 0; a < materials.NumPhases(); ++a)
    for (int b = 0; b < a; ++b)
      PetscCheck(materials.Get(a).name != materials.Get(b).name, comm, PETSC_ERR_ARG_WRONG,
                 "-phases names the phase %s twice; each phase name must appear once",
                 materials.Get(a).name.c_str());
  SetRunDiscretisation(cfg.dim, cfg.dx, cfg.h_over_dx,
                       materials);  // recorded in checkpoints (io/run_identity.hpp)
  PetscCall(particles.Create(comm, cfg.dim));
  if (register_fields) PetscCall(register_fields(particles));
  PetscCall(time.SetFromOptions(comm));
  PetscCall(time.RegisterFields(particles));
  PetscCall(particles.FinalizeFields());
  PetscFunctionReturn(0);
}

PetscErrorCode Simulation::BeginCase(MPI_Comm comm, const char *case_name, int dim, Real default_dx,
                                     std::initializer_list<PhaseRequest> phases) {
  PetscFunctionBeginUser;
  cfg.dim = dim;
  cfg.dx = default_dx;
  PetscCall(Begin(comm));
  PetscCheck(cfg.dim == dim, comm, PETSC_ERR_ARG_WRONG, "%s is %d-dimensional: -dim %d", case_name,
             dim, dim);
  for (const PhaseRequest &r : phases) PetscCall(RequirePhase(comm, materials, r.name, r.index));
  PetscFunctionReturn(0);
}

PetscErrorCode Simulation::Prepare(Real default_max_time, Real u_max) {
  PetscFunctionBeginUser;
  PetscCall(materials.ReportStability(particles.Comm(), u_max));
  PetscCall(scheme.Setup(cfg, domain, materials, time.Needs()));
  {  // the scheme's units and their choices, for checkpoints (a restart must keep them)
    std::string listed;
    for (const auto &name : scheme.ListedUnits()) listed += (listed.empty() ? "" : ",") + name;
    AddPhysicsOption("-sph_terms", listed);
    for (const auto &u : scheme.Units())
      for (const auto &c : u->Choices()) AddPhysicsOption(c.first, c.second);
  }
  PetscCall(BalanceAtStart());
  PetscCall(integrator.Setup(particles, domain, scheme, time,
                             default_max_time));  // migrates to the cut grid
  if (balance.Every() > 0) {
    PetscCall(integrator.AddProcess(StepStage::kBeforeMigration, "balance", [this](Integrator &I) {
      if (I.StepNumber() % balance.Every()) return PetscErrorCode(0);
      return balance.Apply(domain, particles, scheme.Imex() ? &scheme.ImplicitRows() : nullptr);
    }));
    // the cuts travel in checkpoints, so that a restart on the same grid continues with them
    integrator.AddCheckpointState("domain_balance", [this](StateSection *st) {
      LoadBalance::SaveCuts(domain, st);
      return PetscErrorCode(0);
    });
  }
  if (restart.pending) PetscCall(FinishRestart(&restart, integrator));
  if (!restart_read) {
    PetscBool set = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, "-restart", &set));
    PetscCheck(!set, particles.Comm(), PETSC_ERR_SUP,
               "-restart: this case does not continue from checkpoints");
  }
  PetscFunctionReturn(0);
}

// -domain_balance_every: the first cut, by the particles' counts, before the set-up's
// migration. A restart has its cuts already (RestartIfRequested: the checkpoint's, when they
// fit this grid; else PETSc's even cells until the next balance step), because its particles
// must stay where the loading put them.
PetscErrorCode Simulation::BalanceAtStart() {
  PetscFunctionBeginUser;
  PetscCall(balance.SetFromOptions(particles.Comm()));
  if (balance.Every() == 0 || restart.pending) PetscFunctionReturn(0);
  PetscCall(balance.Apply(domain, particles, nullptr));
  PetscFunctionReturn(0);
}

namespace {
// The cuts of a checkpoint's /state/domain_balance (LoadBalance::SaveCuts), if it has them
// and they fit the domain's grid.
PetscErrorCode RestoreBalanceCuts(const char *file, Domain &domain) {
  PetscFunctionBeginUser;
  StateSection st;
  PetscBool found = PETSC_FALSE;
  PetscCall(ReadCheckpointState(domain.Comm(), file, "domain_balance", &st, &found));
  bool restored = false;
  if (found) PetscCall(LoadBalance::RestoreCuts(st, domain, &restored));
  PetscFunctionReturn(0);
}
}  // namespace

PetscErrorCode RestartIfRequested(Simulation &sim, PetscBool *restarted) {
  PetscFunctionBeginUser;
  MPI_Comm comm = sim.particles.Comm();
  char file[PETSC_MAX_PATH_LEN] = "";
  PetscBool set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Restart", "impactsph");
  PetscCall(
      OptionsString("-restart",
                    "Continue the run from this checkpoint file (written by -checkpoint_every or "
                    "-checkpoint_final), on any number of ranks; latest: the newest valid one of "
                    "-checkpoint_file",
                    "RestartIfRequested", file, file, sizeof file, &set));
  PetscOptionsEnd();
  sim.restart_read = true;
  set = set && file[0] ? PETSC_TRUE : PETSC_FALSE;
  std::string path = file;
  if (set &&
      path == "latest") {  // the newest valid checkpoint of the -checkpoint_file set (-run_dir)
    std::string ck;
    PetscInt step;
    PetscCall(CheckpointFileOption(&ck));
    PetscCall(FindLatestCheckpoint(comm, ck, &path, &step));
    PetscCheck(
        !path.empty(), comm, PETSC_ERR_FILE_OPEN,
        "-restart latest: no valid checkpoint %s or %s.<N> (set by -checkpoint_file or -run_dir)",
        ck.c_str(), ck.c_str());
    PetscCall(PetscPrintf(comm, "# restart latest: %s (step %d)\n", path.c_str(), (int)step));
  }
  if (set) {
    PetscCall(sim.balance.SetFromOptions(comm));
    if (sim.balance.Every() > 0)
      PetscCall(RestoreBalanceCuts(path.c_str(), sim.domain));  // before the loading's migration
    PetscCall(LoadCheckpoint(path.c_str(), sim.particles, sim.domain, &sim.restart));
  }
  if (restarted) *restarted = set;
  PetscFunctionReturn(0);
}

PetscErrorCode AttachOutput(Simulation &sim) {
  PetscFunctionBeginUser;
  PetscCheck(!sim.restart.pending, sim.particles.Comm(), PETSC_ERR_ORDER,
             "AttachOutput: call sim.Prepare first");
  if (sim.output_attached) PetscFunctionReturn(0);
  PetscCall(AttachSnapshots(sim.integrator));
  PetscCall(AttachCheckpoints(sim.integrator));
  sim.output_attached = true;
  PetscFunctionReturn(0);
}

PetscErrorCode PeriodicTwoPhaseBox(Simulation &sim, const char *name, int dim, const Real side[3],
                                   PetscInt liquid, PetscInt gas, Real *sigma, long long *ntotal) {
  PetscFunctionBeginUser;
  const MPI_Comm comm = sim.particles.Comm();
  const Real dx = sim.cfg.dx;
  for (int d = 0; d < dim; ++d) {
    const Real ncell = side[d] / dx;
    PetscCheck(std::fabs(ncell - std::round(ncell)) < 1e-9 * ncell, comm, PETSC_ERR_ARG_WRONG,
               "%s: the box side %g m must be a multiple of -dx %g m", name, (double)side[d],
               (double)dx);
  }
  *sigma = sim.materials.Sigma((int)liquid, (int)gas);
  PetscCheck(*sigma > 0, comm, PETSC_ERR_ARG_WRONG, "%s needs -sigma_liquid_gas > 0 N/m", name);
  const Real lo[3] = {0, 0, 0}, hi[3] = {side[0], side[1], dim == 3 ? side[2] : side[1]};
  const BoundaryKind bc[3] = {BoundaryKind::Periodic, BoundaryKind::Periodic,
                              BoundaryKind::Periodic};
  PetscCall(sim.domain.Setup(comm, dim, lo, hi, bc, sim.cfg.Radius(), sim.cfg.Skin()));
  LatticeSpec s;
  s.dx = dx;
  for (int d = 0; d < dim; ++d) s.upper[d] = side[d];
  s.density = sim.materials.Get((int)gas).rho0;
  s.phase = gas;
  PetscCall(AddLattice(sim.particles, sim.domain, s, ntotal));
  PetscFunctionReturn(0);
}

PetscErrorCode PaintPhase(Simulation &sim, PetscInt phase,
                          const std::function<bool(const Real *)> &inside,
                          const std::function<void(const Real *, Real *)> &velocity,
                          long long *painted) {
  PetscFunctionBeginUser;
  const int dim = sim.domain.Dim();
  const Real dx = sim.cfg.dx, rho = sim.materials.Get((int)phase).rho0;
  PetscInt np;
  Real *x, *u, *m, *rh;
  PetscInt *ph;
  PetscCall(sim.particles.LocalSize(&np));
  PetscCall(sim.particles.GetField(field::kPosition, &x));
  PetscCall(sim.particles.GetField(field::kVelocity, &u));
  PetscCall(sim.particles.GetField(field::kMass, &m));
  PetscCall(sim.particles.GetField(field::kDensity, &rh));
  PetscCall(sim.particles.GetField(field::kPhase, &ph));
  long long count = 0;
  for (PetscInt i = 0; i < np; ++i) {
    if (velocity) velocity(&x[dim * i], &u[dim * i]);
    if (!inside(&x[dim * i])) continue;
    ph[i] = phase;
    m[i] = rho * std::pow(dx, dim);
    rh[i] = rho;
    ++count;
  }
  PetscCall(sim.particles.RestoreField(field::kPhase, &ph));
  PetscCall(sim.particles.RestoreField(field::kDensity, &rh));
  PetscCall(sim.particles.RestoreField(field::kMass, &m));
  PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
  PetscCall(sim.particles.RestoreField(field::kPosition, &x));
  long long total = 0;
  PetscCallMPI(MPI_Allreduce(&count, &total, 1, MPI_LONG_LONG, MPI_SUM, sim.particles.Comm()));
  if (painted) *painted = total;
  PetscFunctionReturn(0);
}

PetscErrorCode RequirePhase(MPI_Comm comm, const Materials &m, const char *name, PetscInt *index) {
  PetscFunctionBeginUser;
  *index = m.Find(name);
  PetscCheck(*index >= 0, comm, PETSC_ERR_ARG_WRONG, "this case needs a phase named %s in -phases",
             name);
  PetscFunctionReturn(0);
}

}  // namespace impactsph
