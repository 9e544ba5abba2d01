// eqs. (5a), (5b), (6) as scheme units; the viscous bound of eq. (10).
#include "impactsph/physics/terms.hpp"
#include "impactsph/physics/viscosity.hpp"
#include "impactsph/physics/viscous_operator.hpp"

namespace impactsph {

const char *MomentumTerm::Name() const {
  if (explicit_part_) return "pressure_viscous_explicit";
  switch (parts_) {
    case MomentumParts::kPressure: return "pressure";
    case MomentumParts::kViscous: return "viscosity";
    default: return "pressure_viscous";
  }
}

unsigned MomentumTerm::ReadsNeighbours() const {
  const unsigned pressure = kFieldV | kFieldP, viscous = kFieldV | kFieldRho | kFieldNu | kFieldU;
  return parts_ == MomentumParts::kPressure ? pressure : parts_ == MomentumParts::kViscous ? viscous : pressure | viscous;
}

PetscErrorCode MomentumTerm::SetFromOptions(const TermEnv &env) {
  PetscFunctionBeginUser;
  const char *const modes[] = {"lattice", "continuum", "ViscosityK", "", nullptr};
  PetscEnum mode = (PetscEnum)0;
  Real K = -1;
  PetscOptionsBegin(env.comm, nullptr, "Viscous term (5b)", "impactsph");
  PetscCall(PetscOptionsEnum("-viscosity_K_mode", "K of eq. (5b): lattice (exact shear on the initial lattice) or continuum (2(d+2))",
                             "MomentumTerm", modes, mode, &mode, nullptr));
  PetscCall(PetscOptionsReal("-viscosity_K", "Override K of eq. (5b) [-]", "MomentumTerm", K, &K, nullptr));
  PetscOptionsEnd();
  if (parts_ == MomentumParts::kViscous || explicit_part_) {
    bool some_explicit = false;
    PetscCall(ReadImplicitPhases(env.comm, *env.materials, &implicit_phase_, &some_explicit));
    split_ = some_explicit;
    PetscCheck(split_ || !explicit_part_, env.comm, PETSC_ERR_ARG_WRONG,
               "unit pressure_viscous_explicit is the explicit part of the IMEX split of eq. (5b): it needs -ts_type arkimex with "
               "-imex_implicit_phases naming some, not all, of the fluid phases");
  }
  const int dim = env.domain->Dim();
  K_ = mode == 0 ? ClearyFactorLattice(dim, env.cfg->h_over_dx, env.materials->EtaOverH()) : ClearyFactorContinuum(dim);
  if (K > 0) K_ = K;
  PetscFunctionReturn(0);
}

PetscErrorCode MomentumTerm::Apply(const TermEnv &env, Evaluation &e) {
  PetscFunctionBeginUser;
  const Materials &mat = *env.materials;
  if (parts_ != MomentumParts::kPressure) {  // slip walls take no part in the viscous term
    e.s.visc.resize(e.n_total);
    for (PetscInt k = 0; k < e.n_total; ++k) e.s.visc[k] = mat.Get((int)e.s.phase[k]).wall == WallKind::Slip ? 0.0 : 1.0;
  }
  const Real eta = mat.EtaOverH() * env.kernel->H();
  if (split_) {
    SplitViscosity(env, e);
    PetscCall(AddMomentumForces(parts_, env.nb->Cells(), *env.kernel, mat, e.s, eta * eta, K_, e.force.data(), nu_part_.data(),
                                explicit_part_ ? nullptr : active_.data()));
  } else {
    PetscCall(AddMomentumForces(parts_, env.nb->Cells(), *env.kernel, mat, e.s, eta * eta, K_, e.force.data()));
  }
  PetscFunctionReturn(0);
}

// The implicit part of nu: the listed phases' and the no-slip walls' (whose nu is extrapolated
// from the fluid they touch); the explicit part: the other phases'. The two add up to nu.
void MomentumTerm::SplitViscosity(const TermEnv &env, const Evaluation &e) {
  const Materials &mat = *env.materials;
  nu_part_.resize(e.n_total);
  for (PetscInt k = 0; k < e.n_total; ++k) {
    const int ph = (int)e.s.phase[k];
    const bool implicit = mat.Get(ph).IsWall() || implicit_phase_[ph];
    nu_part_[k] = implicit != explicit_part_ ? e.s.nu[k] : 0.0;
  }
  if (explicit_part_) return;
  // rows with an implicit pair: their own part or a neighbour's is nonzero
  const CellList &cells = env.nb->Cells();
  active_.assign(e.n_total, 0);
  for (PetscInt a : cells.OwnedSlots()) {
    PetscInt m = 0;
    const PetscInt *list = cells.KeptSlots(a, env.kernel->Support(), &m);
    bool any = nu_part_[a] != 0 || !list;
    for (PetscInt j = 0; j < m && !any; ++j) any = nu_part_[list[j]] != 0;
    active_[a] = any;
  }
}

// d f_v / du (physics/viscous_operator.hpp); the walls' weights once per assembly (count pass).
PetscErrorCode MomentumTerm::AddJacobian(const TermEnv &env, const Evaluation &e, JacobianRows &rows) {
  PetscFunctionBeginUser;
  if (parts_ != MomentumParts::kViscous) PetscFunctionReturn(0);
  if (rows.GetPass() == JacobianRows::Pass::kCount) PetscCall(WallShepardWeights(env, e, rows, &shepard_, &shepard_width_));
  if (split_) {
    SplitViscosity(env, e);
    PetscCall(AddViscousJacobian(env, e, K_, shepard_, shepard_width_, rows, nu_part_.data(), active_.data()));
  } else {
    PetscCall(AddViscousJacobian(env, e, K_, shepard_, shepard_width_, rows));
  }
  PetscFunctionReturn(0);
}

void MomentumTerm::StepLimit(const TermEnv &env, const Evaluation &e, const Real *u, const TimeStepConstants &k,
                             TimeStepLimit *lim) const {
  if (parts_ == MomentumParts::kPressure) return;
  const Materials &mat = *env.materials;
  const Real h = env.kernel->H();
  for (PetscInt i = 0; i < e.n; ++i) {
    const Phase &ph = mat.Get((int)e.phase[i]);
    if (ph.IsWall() || (split_ && implicit_phase_[e.phase[i]])) continue;  // split: only the explicit phases bound dt
    const Real nu = ph.mu / e.rho[i];
    if (nu > 0) lim->Min(ViscousStep(k, h, nu), kViscosity);
  }
}

PetscErrorCode ReadImplicitPhases(MPI_Comm comm, const Materials &materials, std::vector<char> *implicit, bool *some_explicit) {
  PetscFunctionBeginUser;
  const int np = materials.NumPhases();
  char *names[16];
  PetscInt count = 16;
  PetscBool set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "IMEX split of the viscous term (5b)", "impactsph");
  PetscCall(PetscOptionsStringArray("-imex_implicit_phases",
                                    "IMEX: fluid phases whose viscosity (5b) is implicit (default: all); the others stay explicit and bound dt by C2 h^2/nu",
                                    "MomentumTerm", names, &count, &set));
  PetscOptionsEnd();
  implicit->assign(np, 0);
  std::string fluids;
  for (int k = 0; k < np; ++k)
    if (!materials.Get(k).IsWall()) fluids += (fluids.empty() ? "" : ", ") + materials.Get(k).name;
  if (!set) {
    for (int k = 0; k < np; ++k) (*implicit)[k] = !materials.Get(k).IsWall();
    *some_explicit = false;
    PetscFunctionReturn(0);
  }
  PetscErrorCode bad = 0;
  std::string unknown;
  for (PetscInt c = 0; c < count; ++c) {
    int found = -1;
    for (int k = 0; k < np; ++k)
      if (materials.Get(k).name == names[c] && !materials.Get(k).IsWall()) found = k;
    if (found < 0 && unknown.empty()) unknown = names[c];
    else if (found >= 0) (*implicit)[found] = 1;
    PetscCall(PetscFree(names[c]));
  }
  bad = unknown.empty() ? 0 : 1;
  PetscCheck(!bad, comm, PETSC_ERR_ARG_OUTOFRANGE, "-imex_implicit_phases: '%s' is not a fluid phase (fluid phases: %s)",
             unknown.c_str(), fluids.c_str());
  PetscCheck(count > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-imex_implicit_phases: give at least one of the fluid phases %s", fluids.c_str());
  *some_explicit = false;
  for (int k = 0; k < np; ++k)
    if (!materials.Get(k).IsWall() && !(*implicit)[k]) *some_explicit = true;
  PetscFunctionReturn(0);
}

}  // namespace impactsph
