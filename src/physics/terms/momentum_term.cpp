// eqs. (5a), (5b), (6) as scheme units; the viscous bound of eq. (10).
#include "impactsph/physics/terms.hpp"
#include "impactsph/physics/viscosity.hpp"
#include "impactsph/physics/viscous_operator.hpp"

namespace impactsph {

const char *MomentumTerm::Name() const {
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
  PetscCall(AddMomentumForces(parts_, env.nb->Cells(), *env.kernel, mat, e.s, eta * eta, K_, e.force.data()));
  PetscFunctionReturn(0);
}

// d f_v / du (physics/viscous_operator.hpp); the walls' weights once per assembly (count pass).
PetscErrorCode MomentumTerm::AddJacobian(const TermEnv &env, const Evaluation &e, JacobianRows &rows) {
  PetscFunctionBeginUser;
  if (parts_ != MomentumParts::kViscous) PetscFunctionReturn(0);
  if (rows.GetPass() == JacobianRows::Pass::kCount) PetscCall(WallShepardWeights(env, e, rows, &shepard_, &shepard_width_));
  PetscCall(AddViscousJacobian(env, e, K_, shepard_, shepard_width_, rows));
  PetscFunctionReturn(0);
}

void MomentumTerm::StepLimit(const TermEnv &env, const Evaluation &e, const Real *u, const TimeStepConstants &k,
                             TimeStepLimit *lim) const {
  if (parts_ == MomentumParts::kPressure) return;
  const Materials &mat = *env.materials;
  const Real h = env.kernel->H();
  for (PetscInt i = 0; i < e.n; ++i) {
    const Phase &ph = mat.Get((int)e.phase[i]);
    if (ph.IsWall()) continue;
    const Real nu = ph.mu / e.rho[i];
    if (nu > 0) lim->Min(ViscousStep(k, h, nu), kViscosity);
  }
}

}  // namespace impactsph
