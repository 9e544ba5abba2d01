// SPDX-License-Identifier: BSD-2-Clause
// The multiphase WCSPH scheme of Section 2.1: the right-hand side of eq. (4) as a list of
// units (physics/term.hpp) run in their groups: state (3, 7), boundaries (openings, walls),
// forces (5a-5c), accelerations (5d). The scheme owns the evaluation's data and refreshes
// ghost copies where a unit reads what an earlier one wrote; it knows no physics itself.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "impactsph/physics/operator_split.hpp"
#include "impactsph/physics/term.hpp"
#include "impactsph/physics/terms.hpp"
#include "impactsph/physics/viscous_operator.hpp"

namespace impactsph {

// The built-in physical terms (physics/terms.hpp) and boundary units (boundary/walls.hpp)
// in the registry (idempotent; Scheme::Setup calls it).
PetscErrorCode RegisterBuiltinUnits();

// What the time integration asks of the scheme (TimeScheme::Needs in time/time_scheme.hpp).
struct SchemeNeeds {
  bool implicit_split = false;   // the viscous term (eqs. 5b-6) split off for an implicit solve
  bool positions_repeat = true;  // evaluations come again at nearly the same positions (the
                                 // stages of a step): Verlet candidates pay; else a scan each
};

class Scheme {
 public:
  // Reads -sph_terms (the list of units, default volume,eos,walls,pressure_viscous,
  // surface_tension,gravity) and -sph_terms_add (extra registered units), creates them and
  // runs their SetFromOptions. With needs.implicit_split (IMEX, kdk's implicit kick) a fused
  // unit is replaced by the units of its split (TermRegistry::SplitOf: pressure_viscous ->
  // pressure, viscosity); the units with a linear implicit operator (Term::Implicit) make
  // the implicit part.
  // Collective.
  PetscErrorCode Setup(const SphConfig &cfg, const Domain &domain, const Materials &materials,
                       const SchemeNeeds &needs);
  // A unit made by the caller (the openings' buffers), before or after Setup; its
  // SetFromOptions runs once the scheme is set up. Collective.
  PetscErrorCode AddUnit(std::unique_ptr<Term> unit);
  // After every migration: halo plan, ghosted constant fields (phase, mass), units. Collective.
  PetscErrorCode Rebuild(const Particles &particles);
  // du/dt of the owned particles (dim each, local order) at positions x and velocities u
  // (dim each). Particles with prescribed motion (walls, buffers) get du/dt = 0. Collective.
  // part: which units run (EvalPart, physics/operator_split.hpp); kImplicit gives f_I's du/dt.
  PetscErrorCode Evaluate(const Real *x, const Real *u, Real *dudt, EvalPart part = EvalPart::kAll);
  // IMEX: J = shift I - d[0 ; du/dt of the implicit units]/dX at the state of the last
  // kImplicit evaluation, into J (MATAIJ, block size dim, 2 dim rows per owned particle in
  // local order; preallocated here). Collective.
  PetscErrorCode AssembleImplicitJacobian(Real shift, Mat J);
  // The u rows with implicit terms alone, as a new matrix whose rows and columns are those
  // particles in rank and local order (kdk's implicit kick: the other rows are shift I with a
  // zero right-hand side). Collective.
  PetscErrorCode AssembleImplicitSystem(Real shift, Mat *Jr);
  // After either assembly: per owned particle, 1 when its u row has implicit terms
  // (the others are shift I with a zero right-hand side: their increment is zero).
  const std::vector<unsigned char> &ImplicitRows() const { return rows_.Written(); }
  // After AssembleImplicitSystem: the owned particles of its rows, in its order.
  const std::vector<PetscInt> &ImplicitSystemRows() const { return rows_.ReducedRows(); }
  bool Imex() const { return imex_; }
  // -neighbour_verlet_skin as set up (a fraction of R; 0: no Verlet candidates)
  Real VerletSkin() const { return verlet_skin_; }
  // Whether a unit runs in an evaluation of this part.
  bool Runs(const Term &unit, EvalPart part) const;
  // Writes volume, density and pressure of the last evaluation into the swarm.
  PetscErrorCode StoreFields(Particles &particles) const;
  // Global eq. (10) limit: every unit's bound from the last evaluation at velocities u, and
  // the acceleration bound C4 sqrt(h / |a|) (IMEX: |a| of the last explicit plus implicit
  // evaluation); units treated implicitly (IMEX) do not bound the step. Collective.
  PetscErrorCode StableTimeStep(const Real *u, const TimeStepConstants &k,
                                TimeStepLimit *limit) const;

  const QuinticKernel &Kernel() const { return kernel_; }
  const Materials &GetMaterials() const { return *materials_; }
  Neighbourhood &GetNeighbourhood() { return nb_; }
  PetscInt NumOwned() const { return nb_.NumOwned(); }
  const std::vector<Real> &Volume() const { return e_.V; }
  const std::vector<Real> &Density() const { return e_.rho; }
  const std::vector<Real> &Pressure() const { return e_.p; }
  const std::vector<Real> &AccelerationMagnitude() const { return amag_; }
  const std::vector<PetscInt> &PhaseOwned() const { return e_.phase; }  // first NumOwned() entries
  const SortedState &State() const { return e_.s; }
  const Evaluation &LastEvaluation() const { return e_; }
  // -sph_reuse_state from code: a benchmark that evaluates the same positions again must
  // switch it off, or it times the skip instead of the units.
  void SetReuseState(bool reuse) { reuse_state_ = reuse ? PETSC_TRUE : PETSC_FALSE; }
  // The next evaluation scans for its neighbours as after a migration (no Verlet candidates):
  // for benchmarks that evaluate the same particles again.
  void ForgetNeighbourCandidates() { nb_.ForgetCandidates(); }
  const std::vector<std::unique_ptr<Term>> &Units() const { return units_; }
  // The units as -sph_terms and -sph_terms_add list them (before an IMEX split), in order.
  const std::vector<std::string> &ListedUnits() const { return listed_; }
  // The first unit of type T (nullptr if none), e.g. Find<MomentumTerm>().
  template <typename T>
  T *Find() const {
    for (const auto &u : units_)
      if (auto *t = dynamic_cast<T *>(u.get())) return t;
    return nullptr;
  }

 private:
  PetscErrorCode ReadOptions(const SchemeNeeds &needs, std::vector<std::string> *names);
  PetscErrorCode CreateUnits(const std::vector<std::string> &names, bool some_explicit);
  PetscErrorCode CheckStateFields() const;
  PetscErrorCode RefreshGhosts(unsigned fields);
  // the steps of Evaluate
  PetscErrorCode UpdatePositions(const Real *x, bool *same_x);
  void BeginEvaluation(const Real *x, const Real *u, EvalPart part);
  PetscErrorCode ApplyUnits(EvalPart part, bool same_x);
  void ToAccelerations();
  void StoreAccelerations(EvalPart part, Real *dudt);
  PetscErrorCode Insert(std::unique_ptr<Term> unit);
  PetscErrorCode ImplicitRowsOf(Real shift, Mat J, bool written_only);
  bool setup_ = false;
  bool imex_ = false;
  unsigned implicit_reads_ = 0;  // EvalField bits the implicit units read from neighbours
  PetscLogEvent jacobian_event_ = 0, matrix_event_ = 0;
  std::vector<PetscInt> gid_local_,
      gid_sorted_;                  // global particle index, local order / sorted slots
  std::vector<GlobalId> id_local_;  // owned particles' ids (the implicit system's row order)
  PetscInt first_gid_ = 0;
  JacobianRows rows_;
  std::vector<Real> accel_part_[2];  // IMEX: du/dt of the last explicit / implicit evaluation
  std::vector<std::unique_ptr<Term>> pending_;
  SphConfig cfg_;
  const Domain *domain_ = nullptr;
  const Materials *materials_ = nullptr;
  QuinticKernel kernel_;
  Neighbourhood nb_;
  TermEnv env_;
  OperatorSplit split_;  // handed to the units that use it (UsesOperatorSplit)
  std::vector<std::unique_ptr<Term>> units_;
  std::vector<std::string> listed_;  // in run order (group, priority, order added)
  Real verlet_skin_ = 0.05;          // -neighbour_verlet_skin
  Evaluation e_;
  std::vector<Real> amag_, ghost_values_;
  std::vector<Real> positions_;  // owned positions of the last evaluation (local order)
  bool positions_valid_ = false;
  PetscBool reuse_state_ = PETSC_TRUE;
};

}  // namespace impactsph
