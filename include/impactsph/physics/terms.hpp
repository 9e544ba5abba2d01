// SPDX-License-Identifier: BSD-2-Clause
// The built-in physical terms of eq. (4) as scheme units (physics/term.hpp), one file each
// in src/physics/terms/. Default composition (-sph_terms): volume, eos, walls,
// pressure_viscous, surface_tension, gravity; the openings add theirs (boundary/openings.hpp).
#pragma once
#include "impactsph/operators/pair_loop.hpp"
#include "impactsph/physics/momentum.hpp"
#include "impactsph/physics/operator_split.hpp"
#include "impactsph/physics/surface_tension.hpp"
#include "impactsph/physics/term.hpp"
#include "impactsph/physics/viscous_operator.hpp"

namespace impactsph {

// Registers every built-in unit by name (idempotent).
PetscErrorCode RegisterBuiltinTerms();

// "volume": V_a = 1 / sum_b W_ab and rho_a = m_a / V_a, eq. (3).
class VolumeTerm : public Term {
 public:
  const char *Name() const override { return "volume"; }
  TermGroup Group() const override { return TermGroup::kState; }
  bool PositionsOnly() const override { return true; }
  unsigned Writes() const override { return kFieldV | kFieldRho; }
  PetscErrorCode Apply(const TermEnv &env, Evaluation &e) override;
};

// "eos": p from eq. (7) with the background pressure (walls: p_back until extrapolated) and
// the kinematic viscosity nu = mu / rho that eq. (6) averages; bounds dt by C1 h / (|u| + c).
class EquationOfStateTerm : public Term {
 public:
  const char *Name() const override { return "eos"; }
  TermGroup Group() const override { return TermGroup::kState; }
  bool PositionsOnly() const override { return true; }
  int Priority() const override { return 1; }
  unsigned Writes() const override { return kFieldP | kFieldNu; }
  PetscErrorCode Apply(const TermEnv &env, Evaluation &e) override;
  void StepLimit(const TermEnv &env, const Evaluation &e, const Real *u, const TimeStepConstants &k,
                 TimeStepLimit *lim) const override;
};

// "pressure_viscous" (5a + 5b in one pair loop, the default), "pressure" (5a) and
// "viscosity" (5b with eq. 6; linear in u: it provides a linear implicit operator). Options
// -viscosity_K_mode, -viscosity_K. The viscous ones bound dt by C2 h^2 / nu. Split by phase
// (-imex_implicit_phases, a strict subset of the fluid phases): eq. (6) is linear in the nu of the
// pair, so (5b) splits exactly by splitting nu per particle into an implicit part (the listed
// phases; of a no-slip wall's extrapolated nu, the listed phases' share) and an explicit part (the
// rest): "viscosity" sums the implicit part, "pressure_viscous_explicit" (5a + the explicit part in
// one loop) the rest; only the explicit phases bound dt by C2 h^2/nu.
class MomentumTerm : public Term, public LinearImplicitOperator, public UsesOperatorSplit {
 public:
  explicit MomentumTerm(MomentumParts parts, bool explicit_part = false)
      : parts_(parts), explicit_part_(explicit_part) {}
  const char *Name() const override;
  TermGroup Group() const override { return TermGroup::kForce; }
  unsigned Adds() const override {
    return parts_ == MomentumParts::kPressure  ? kAddsPressure
           : parts_ == MomentumParts::kViscous ? kAddsViscosity
                                               : kAddsPressure | kAddsViscosity;
  }
  unsigned ReadsNeighbours() const override;
  const LinearImplicitOperator *Implicit() const override {
    return parts_ == MomentumParts::kViscous ? this : nullptr;
  }
  PetscErrorCode AddJacobian(const TermEnv &env, const Evaluation &e,
                             JacobianRows &rows) const override;
  void UseSplit(OperatorSplit *split) override { split_ = split; }
  PetscErrorCode SetFromOptions(const TermEnv &env) override;
  PetscErrorCode Apply(const TermEnv &env, Evaluation &e) override;
  void StepLimit(const TermEnv &env, const Evaluation &e, const Real *u, const TimeStepConstants &k,
                 TimeStepLimit *lim) const override;
  Real K() const { return K_; }  // K of eq. (5b) [-]

 private:
  PetscErrorCode UpdatePhaseShare(const TermEnv &env, const Evaluation &e);
  PetscErrorCode SplitViscosity(const TermEnv &env, const Evaluation &e);
  MomentumParts parts_;
  bool explicit_part_;              // the explicit part of the split (5b)
  OperatorSplit *split_ = nullptr;  // the scheme's (UseSplit)
  bool by_phase_ = false;           // -imex_implicit_phases leaves some fluid phases explicit
  std::vector<Real> nu_part_;       // this unit's part of nu per sorted slot
  std::vector<Real> pair_records_;  // work space of the AVX-512 pair pass (AddMomentumForces)
  std::vector<Real> wall_nu_owned_,
      wall_nu_sorted_;  // no-slip walls: the implicit phases' share of nu
  Real K_ = 8;
  mutable WallChains chains_;  // walls' Shepard chains of the Jacobian being assembled (work)
  NeighbourList ghost_list_;
};

// split.Share().wall_reach at e.positions_version: the owned no-slip walls with fluid of an
// implicit phase (split.ImplicitPhase) in reach. Found from the implicit particles' own lists:
// the neighbour relation is symmetric to the bit (r2 the same both ways); a ghost's list is
// scanned.
PetscErrorCode UpdateWallReach(const TermEnv &env, const Evaluation &e, OperatorSplit &split,
                               NeighbourList &work);

// "surface_tension": eq. (5c) (CSF; physics/surface_tension.hpp). Options
// -surface_tension_curvature, -surface_tension_normal_threshold. Bounds dt by C3.
class SurfaceTensionTerm : public Term {
 public:
  const char *Name() const override { return "surface_tension"; }
  TermGroup Group() const override { return TermGroup::kForce; }
  unsigned Adds() const override { return kAddsSurfaceTension; }
  int Priority() const override { return 10; }
  unsigned ReadsNeighbours() const override { return kFieldV | kFieldRho; }
  PetscErrorCode SetFromOptions(const TermEnv &env) override;
  PetscErrorCode Apply(const TermEnv &env, Evaluation &e) override;
  void StepLimit(const TermEnv &env, const Evaluation &e, const Real *u, const TimeStepConstants &k,
                 TimeStepLimit *lim) const override;
  const SurfaceTension &Model() const { return st_; }

 private:
  SurfaceTension st_;
};

// "gravity": eq. (5d), g per unit mass (-gravity) on every particle whose motion is not prescribed.
class GravityTerm : public Term {
 public:
  const char *Name() const override { return "gravity"; }
  TermGroup Group() const override { return TermGroup::kAcceleration; }
  unsigned Adds() const override { return kAddsGravity; }
  PetscErrorCode Apply(const TermEnv &env, Evaluation &e) override;
};

// "shifting" (not in the default composition; -sph_terms_add shifting): particle shifting
// after Lind et al. (2012) in rate form. The particles move with u + du_s instead of u,
// du_s = -A h U grad C (Skillen et al. 2013's D = A h U dt per step, divided by dt), with
// grad C_a = sum_b V_b (1 + R (W_ab / W(dx))^n) grad_a W_ab (the (W/W(dx))^n term of
// Monaghan 2000 against pairing, as in Sun et al. 2017's delta+-SPH); U is the largest fluid
// speed of the evaluation (or -shifting_speed). The velocity is carried to the shifted
// position to first order (Lind et al.'s Taylor correction, the ALE term of a frame moving
// with du_s): du/dt += (du_s . grad) u, grad u_a = sum_b V_b (u_b - u_a) grad_a W_ab. The
// volume (3) follows the positions and the mass stays, so mass is conserved exactly.
// Particles with prescribed motion are not shifted, nor those of phases left out of
// -shifting_phases (the impact's gas: shifted, it drifts out through the outflow buffer).
// With U the speed of sound (-shifting_speed_of_sound) and R = 0, du_s = -A h c grad C is the
// transport velocity of Adami, Hu & Adams (2013) in rate form: their u~ - u = -(dt/2)(p_b/m_a)
// sum_b (V_a^2 + V_b^2) grad_a W_ab is -dt (p_b / rho) grad C for equal volumes, so A h c =
// dt p_b / rho with p_b = (A / C1) rho c^2 at dt = C1 h / c. With -p_back 0 the background
// pressure then acts on the transport only, not on the momentum (examples/transport-velocity.opts).
// Options -shifting_A, -shifting_R, -shifting_n, -shifting_speed, -shifting_speed_of_sound,
// -shifting_velocity_correction.
class ShiftingTerm : public Term {
 public:
  const char *Name() const override { return "shifting"; }
  TermGroup Group() const override { return TermGroup::kAcceleration; }
  unsigned Adds() const override { return kAddsShifting; }
  int Priority() const override { return 100; }
  unsigned ReadsNeighbours() const override { return kFieldV | kFieldU; }
  PetscErrorCode SetFromOptions(const TermEnv &env) override;
  PetscErrorCode Apply(const TermEnv &env, Evaluation &e) override;

 private:
  Real A_ = 2, R_ = 0.2, n_ = 4, speed_ = 0, w_dx_ = 1;
  PetscBool correct_ = PETSC_TRUE, sound_ = PETSC_FALSE;
  std::vector<char> shifted_;  // per phase: its particles are shifted (-shifting_phases)
  PairWork work_;              // kept across evaluations
};

}  // namespace impactsph
