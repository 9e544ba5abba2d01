// SPDX-License-Identifier: BSD-2-Clause
// eqs. (5a), (5b), (6) as scheme units; the viscous bound of eq. (10).
#include <algorithm>
#include <cmath>

#include "impactsph/core/options.hpp"
#include "impactsph/physics/terms.hpp"
#include "impactsph/physics/viscosity.hpp"
#include "impactsph/physics/viscous_operator.hpp"

namespace impactsph {

const char *MomentumTerm::Name() const {
  if (explicit_part_) return "pressure_viscous_explicit";
  switch (parts_) {
    case MomentumParts::kPressure:
      return "pressure";
    case MomentumParts::kViscous:
      return "viscosity";
    default:
      return "pressure_viscous";
  }
}

unsigned MomentumTerm::ReadsNeighbours() const {
  const unsigned pressure = kFieldV | kFieldP, viscous = kFieldV | kFieldRho | kFieldNu | kFieldU;
  return parts_ == MomentumParts::kPressure  ? pressure
         : parts_ == MomentumParts::kViscous ? viscous
                                             : pressure | viscous;
}

PetscErrorCode MomentumTerm::SetFromOptions(const TermEnv &env) {
  PetscFunctionBeginUser;
  const char *const modes[] = {"lattice", "continuum", "ViscosityK", "", nullptr};
  PetscEnum mode = (PetscEnum)0;
  Real K = -1;
  PetscBool K_set = PETSC_FALSE;
  PetscOptionsBegin(env.comm, nullptr, "Viscous term (5b)", "impactsph");
  PetscCall(OptionsEnum(
      "-viscosity_K_mode",
      "K of eq. (5b): lattice (exact shear on the initial lattice) or continuum (2(d+2))",
      "MomentumTerm", modes, mode, &mode, nullptr));
  PetscCall(
      OptionsReal("-viscosity_K", "Override K of eq. (5b) [-]", "MomentumTerm", K, &K, &K_set));
  PetscOptionsEnd();
  if (parts_ == MomentumParts::kViscous || explicit_part_) {
    by_phase_ = split_ && split_->ByPhase();
    PetscCheck(by_phase_ || !explicit_part_, env.comm, PETSC_ERR_ARG_WRONG,
               "unit pressure_viscous_explicit is the explicit part of the IMEX split of eq. (5b): "
               "it needs -ts_type arkimex with "
               "-imex_implicit_phases naming some, not all, of the fluid phases");
  }
  const int dim = env.domain->Dim();
  K_ = mode == 0 ? ClearyFactorLattice(dim, env.cfg->h_over_dx, env.materials->EtaOverH())
                 : ClearyFactorContinuum(dim);
  if (K_set) {
    PetscCheck(IsFinitePositive(K), env.comm, PETSC_ERR_ARG_OUTOFRANGE,
               "-viscosity_K must be finite and > 0, got %g", (double)K);
    K_ = K;
  }
  if (parts_ != MomentumParts::kPressure) {
    RecordChoice("-viscosity_K_mode", modes[mode]);
    RecordChoice("-viscosity_K", K_);  // the K in use, given or from the mode
  }
  PetscFunctionReturn(0);
}

PetscErrorCode MomentumTerm::Apply(const TermEnv &env, Evaluation &e) {
  PetscFunctionBeginUser;
  const Materials &mat = *env.materials;
  if (parts_ != MomentumParts::kPressure) {  // slip walls take no part in the viscous term
    e.s.visc.resize(e.n_total);
    for (PetscInt k = 0; k < e.n_total; ++k)
      e.s.visc[k] = mat.Get((int)e.s.phase[k]).wall == WallKind::Slip ? 0.0 : 1.0;
  }
  const Real eta = mat.EtaOverH() * env.kernel->H();
  if (by_phase_) {
    PetscCall(SplitViscosity(env, e));
    PetscCall(AddMomentumForces(
        parts_, env.nb->Cells(), *env.kernel, mat, e.s, eta * eta, K_, e.force.data(),
        nu_part_.data(), explicit_part_ ? nullptr : split_->Share().active.data(), &pair_records_));
  } else {
    PetscCall(AddMomentumForces(parts_, env.nb->Cells(), *env.kernel, mat, e.s, eta * eta, K_,
                                e.force.data(), nullptr, nullptr, &pair_records_));
  }
  PetscFunctionReturn(0);
}

namespace {
// The neighbour slots of slot k at the kernel support: an owned slot's kept list, a ghost's
// scanned into work (same slots and order as a kept list would hold).
const PetscInt *SlotNeighbours(const CellList &cells, Real R, PetscInt k, PetscInt n_owned,
                               NeighbourList &work, PetscInt *m) {
  if (cells.Order()[k] < n_owned) return cells.KeptSlots(k, R, m);
  cells.ScanDistances(k, R, work);
  *m = work.n;
  return work.b.data();
}
}  // namespace

PetscErrorCode UpdateWallReach(const TermEnv &env, const Evaluation &e, OperatorSplit &split,
                               NeighbourList &work) {
  PetscFunctionBeginUser;
  OperatorSplit::PhaseShare &sp = split.Share();
  if (sp.reach_version == e.positions_version) PetscFunctionReturn(0);
  const Materials &mat = *env.materials;
  const CellList &cells = env.nb->Cells();
  const Real R = env.kernel->Support();
  const auto &order = cells.Order();
  const PetscInt n = e.n, nt = e.n_total;
  sp.wall_reach.assign(n, 0);
  for (PetscInt k = 0; k < nt; ++k) {
    if (!split.ImplicitPhase(e.s.phase[k])) continue;  // walls are never implicit phases
    PetscInt m = 0;
    const PetscInt *list = SlotNeighbours(cells, R, k, n, work, &m);
    PetscCheck(list, PETSC_COMM_SELF, PETSC_ERR_PLIB,
               "UpdateWallReach: no neighbour lists at the kernel support");
    for (PetscInt j = 0; j < m; ++j) {
      const PetscInt b = list[j];
      if (order[b] < n && mat.Get((int)e.s.phase[b]).wall == WallKind::NoSlip)
        sp.wall_reach[order[b]] = 1;
    }
  }
  sp.reach_version = e.positions_version;
  PetscFunctionReturn(0);
}

// The implicit part of nu: the listed phases'; the explicit part: the other phases'. A no-slip
// wall's nu is the Shepard mean of its fluid neighbours' (ExtrapolateWalls): it splits the
// same way, into the mean over the implicit-phase neighbours and the rest (same weights,
// same divisor), so that the gas next to the plate far from the droplet has no implicit part.
// The two parts add up to nu. It depends on the positions only (nu = mu / rho): computed
// once per positions_version into the split's share for both parts, the walls and the
// Jacobian. Collective (the walls' parts go to their ghost copies).
PetscErrorCode MomentumTerm::UpdatePhaseShare(const TermEnv &env, const Evaluation &e) {
  PetscFunctionBeginUser;
  OperatorSplit::PhaseShare &sp = split_->Share();
  if (sp.version == e.positions_version) PetscFunctionReturn(0);
  const Materials &mat = *env.materials;
  const CellList &cells = env.nb->Cells();
  const Real R = env.kernel->Support();
  const auto &order = cells.Order();
  const PetscInt n = e.n, nt = e.n_total;
  PetscCall(UpdateWallReach(env, e, *split_, ghost_list_));
  // their share of nu, owned walls in local order
  wall_nu_owned_.assign(n, 0.0);
  const Real *X = cells.X(0), *Y = cells.X(1), *Z = cells.X(2);
  for (PetscInt a : cells.OwnedSlots()) {
    if (!sp.wall_reach[order[a]]) continue;
    PetscInt m = 0;
    const PetscInt *list = cells.KeptSlots(a, R, &m);
    Real sw = 0, snu = 0;
    for (PetscInt j = 0; j < m; ++j) {
      const PetscInt b = list[j];
      const int pb = (int)e.s.phase[b];
      if (mat.Get(pb).IsWall()) continue;
      const Real dx = X[a] - X[b], dy = Y[a] - Y[b], dz = Z[a] - Z[b];
      const Real w = env.kernel->W(std::sqrt(dx * dx + dy * dy + dz * dz));
      sw += w;
      if (split_->ImplicitPhase(pb)) snu += w * e.s.nu[b];
    }
    wall_nu_owned_[order[a]] = sw > 0 ? snu / sw : 0.0;
  }
  PetscCall(env.nb->GhostedSorted(wall_nu_owned_.data(), wall_nu_sorted_));
  sp.implicit_nu.resize(nt);
  for (PetscInt k = 0; k < nt; ++k) {
    const int ph = (int)e.s.phase[k];
    const Phase &p = mat.Get(ph);
    if (p.wall == WallKind::NoSlip)
      sp.implicit_nu[k] = std::min(wall_nu_sorted_[k], e.s.nu[k]);
    else if (p.IsWall())
      sp.implicit_nu[k] = 0;  // slip walls take no part in (5b)
    else
      sp.implicit_nu[k] = split_->ImplicitPhase(ph) ? e.s.nu[k] : 0.0;
  }
  // rows with an implicit pair: their own part or a neighbour's is nonzero (self is in its list)
  sp.active.assign(nt, 0);
  for (PetscInt k = 0; k < nt; ++k) {
    if (sp.implicit_nu[k] == 0) continue;
    PetscInt m = 0;
    const PetscInt *list = SlotNeighbours(cells, R, k, n, ghost_list_, &m);
    for (PetscInt j = 0; j < m; ++j)
      if (order[list[j]] < n) sp.active[list[j]] = 1;
  }
  sp.version = e.positions_version;
  PetscFunctionReturn(0);
}

// This unit's part of nu per sorted slot (nu_part_).
PetscErrorCode MomentumTerm::SplitViscosity(const TermEnv &env, const Evaluation &e) {
  PetscFunctionBeginUser;
  PetscCall(UpdatePhaseShare(env, e));
  const std::vector<Real> &implicit_nu = split_->Share().implicit_nu;
  nu_part_.resize(e.n_total);
  for (PetscInt k = 0; k < e.n_total; ++k)
    nu_part_[k] = explicit_part_ ? e.s.nu[k] - implicit_nu[k] : implicit_nu[k];
  PetscFunctionReturn(0);
}

// d f_v / du (physics/viscous_operator.hpp); the walls' chains once per assembly.
PetscErrorCode MomentumTerm::AddJacobian(const TermEnv &env, const Evaluation &e,
                                         JacobianRows &rows) const {
  PetscFunctionBeginUser;
  if (parts_ != MomentumParts::kViscous) PetscFunctionReturn(0);
  if (by_phase_) {
    // the split of the last evaluation's positions (its Apply made it)
    const OperatorSplit::PhaseShare &sp = split_->Share();
    PetscCheck(sp.version == e.positions_version, PETSC_COMM_SELF, PETSC_ERR_ORDER,
               "MomentumTerm::AddJacobian: the IMEX split is not that of the last evaluation");
    PetscCall(WallShepardWeights(env, e, rows, &chains_,
                                 sp.wall_reach.data()));  // walls an implicit pair reaches
    PetscCall(AddViscousJacobian(env, e, K_, chains_, rows, nu_part_.data(), sp.active.data()));
  } else {
    PetscCall(WallShepardWeights(env, e, rows, &chains_));
    PetscCall(AddViscousJacobian(env, e, K_, chains_, rows));
  }
  PetscFunctionReturn(0);
}

void MomentumTerm::StepLimit(const TermEnv &env, const Evaluation &e, const Real *u,
                             const TimeStepConstants &k, TimeStepLimit *lim) const {
  if (parts_ == MomentumParts::kPressure) return;
  const Materials &mat = *env.materials;
  const Real h = env.kernel->H();
  for (PetscInt i = 0; i < e.n; ++i) {
    const Phase &ph = mat.Get((int)e.phase[i]);
    if (ph.IsWall() || (by_phase_ && split_->ImplicitPhase(e.phase[i])))
      continue;  // split: only the explicit phases bound dt
    const Real nu = ph.mu / e.rho[i];
    if (nu > 0) lim->Min(ViscousStep(k, h, nu), kViscosity);
  }
}

}  // namespace impactsph
