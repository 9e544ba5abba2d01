#include "impactsph/cases/setup.hpp"

#include "impactsph/core/options.hpp"
#include "impactsph/io/run_identity.hpp"
#include "impactsph/io/snapshot.hpp"

namespace impactsph {

PetscErrorCode Simulation::Begin(MPI_Comm comm, const std::function<PetscErrorCode(Particles &)> &register_fields) {
  PetscFunctionBeginUser;
  PetscCall(SphConfigFromOptions(comm, &cfg));
  PetscCall(materials.SetFromOptions(comm, cfg.dim));
  for (int a = 0; a < materials.NumPhases(); ++a)
    for (int b = 0; b < a; ++b)
      PetscCheck(materials.Get(a).name != materials.Get(b).name, comm, PETSC_ERR_ARG_WRONG,
                 "-phases names the phase %s twice; each phase name must appear once", materials.Get(a).name.c_str());
  SetRunDiscretisation(cfg.dim, cfg.dx, cfg.h_over_dx, materials);  // recorded in checkpoints (io/run_identity.hpp)
  PetscCall(particles.Create(comm, cfg.dim));
  if (register_fields) PetscCall(register_fields(particles));
  PetscCall(RegisterIntegratorFields(particles));
  PetscCall(particles.FinalizeFields());
  PetscFunctionReturn(0);
}

PetscErrorCode Simulation::BeginCase(MPI_Comm comm, const char *case_name, int dim, Real default_dx,
                                     std::initializer_list<PhaseRequest> phases) {
  PetscFunctionBeginUser;
  cfg.dim = dim;
  cfg.dx = default_dx;
  PetscCall(Begin(comm));
  PetscCheck(cfg.dim == dim, comm, PETSC_ERR_ARG_WRONG, "%s is %d-dimensional: -dim %d", case_name, dim, dim);
  for (const PhaseRequest &r : phases) PetscCall(RequirePhase(comm, materials, r.name, r.index));
  PetscFunctionReturn(0);
}

PetscErrorCode Simulation::Prepare(Real default_max_time, Real u_max) {
  PetscFunctionBeginUser;
  PetscCall(materials.ReportStability(particles.Comm(), u_max));
  PetscCall(scheme.Setup(cfg, domain, materials));
  {  // the scheme's units and their choices, for checkpoints (a restart must keep them)
    std::string listed;
    for (const auto &name : scheme.ListedUnits()) listed += (listed.empty() ? "" : ",") + name;
    AddPhysicsOption("-sph_terms", listed);
    for (const auto &u : scheme.Units())
      for (const auto &c : u->Choices()) AddPhysicsOption(c.first, c.second);
  }
  PetscCall(integrator.Setup(particles, domain, scheme, default_max_time));
  if (restart.pending) PetscCall(FinishRestart(&restart, integrator));
  if (!restart_read) {
    PetscBool set = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, "-restart", &set));
    PetscCheck(!set, particles.Comm(), PETSC_ERR_SUP, "-restart: this case does not continue from checkpoints");
  }
  PetscFunctionReturn(0);
}

PetscErrorCode RestartIfRequested(Simulation &sim, PetscBool *restarted) {
  PetscFunctionBeginUser;
  MPI_Comm comm = sim.particles.Comm();
  char file[PETSC_MAX_PATH_LEN] = "";
  PetscBool set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Restart", "impactsph");
  PetscCall(OptionsString("-restart", "Continue the run from this checkpoint file (written by -checkpoint_every or "
                               "-checkpoint_final), on any number of ranks; latest: the newest valid one of -checkpoint_file", "RestartIfRequested", file, file, sizeof file, &set));
  PetscOptionsEnd();
  sim.restart_read = true;
  set = set && file[0] ? PETSC_TRUE : PETSC_FALSE;
  std::string path = file;
  if (set && path == "latest") {  // the newest valid checkpoint of the -checkpoint_file set (-run_dir)
    std::string ck;
    PetscInt step;
    PetscCall(CheckpointFileOption(&ck));
    PetscCall(FindLatestCheckpoint(comm, ck, &path, &step));
    PetscCheck(!path.empty(), comm, PETSC_ERR_FILE_OPEN,
               "-restart latest: no valid checkpoint %s or %s.<N> (set by -checkpoint_file or -run_dir)", ck.c_str(), ck.c_str());
    PetscCall(PetscPrintf(comm, "# restart latest: %s (step %d)\n", path.c_str(), (int)step));
  }
  if (set) PetscCall(LoadCheckpoint(path.c_str(), sim.particles, sim.domain, &sim.restart));
  if (restarted) *restarted = set;
  PetscFunctionReturn(0);
}

PetscErrorCode AttachOutput(Simulation &sim) {
  PetscFunctionBeginUser;
  PetscCheck(!sim.restart.pending, sim.particles.Comm(), PETSC_ERR_ORDER, "AttachOutput: call sim.Prepare first");
  if (sim.output_attached) PetscFunctionReturn(0);
  PetscCall(AttachSnapshots(sim.integrator));
  PetscCall(AttachCheckpoints(sim.integrator));
  sim.output_attached = true;
  PetscFunctionReturn(0);
}

PetscErrorCode RequirePhase(MPI_Comm comm, const Materials &m, const char *name, PetscInt *index) {
  PetscFunctionBeginUser;
  *index = m.Find(name);
  PetscCheck(*index >= 0, comm, PETSC_ERR_ARG_WRONG, "this case needs a phase named %s in -phases", name);
  PetscFunctionReturn(0);
}

}  // namespace impactsph
