// SPDX-License-Identifier: BSD-2-Clause
// The unit of the scheme (PySPH's Equation, ABLATE's process): one physical term of eq. (4)
// or one boundary condition. A unit reads its options (SetFromOptions, its own prefix),
// declares the fields it writes and the fields it reads from neighbours, logs its own event,
// may bound the step (eq. 10) and may provide a linear implicit operator. The scheme runs
// the units in their groups and refreshes ghost copies only where a unit reads a field that
// an earlier one wrote (docs/architecture.md).
#pragma once
#include <petscsys.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "impactsph/core/config.hpp"
#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/neighbourhood.hpp"
#include "impactsph/physics/material.hpp"
#include "impactsph/physics/state.hpp"
#include "impactsph/physics/timestep.hpp"

namespace impactsph {

// Fields of one evaluation with ghost copies (SortedState): a unit that writes one (owned
// part) marks it stale; a later unit reading it from neighbours gets it refreshed first.
enum EvalField : unsigned {
  kFieldV = 1u,
  kFieldRho = 2u,
  kFieldP = 4u,
  kFieldNu = 8u,
  kFieldU = 16u
};

// Order of the groups in one evaluation: per-particle state (eqs. 3, 7), boundary values
// (openings, walls), force densities summed into force (eq. 4: 5a-5c), then accelerations
// (per unit mass: gravity 5d, body forces) after du/dt = force / rho.
enum class TermGroup { kState = 0, kBoundary = 1, kForce = 2, kAcceleration = 3 };

// One evaluation's data. Owned arrays in local order, n = owned particles; sorted arrays
// (s) over owned + ghosts in cell-list order.
struct Evaluation {
  int dim = 3;
  PetscInt n = 0, n_total = 0;
  const Real *x = nullptr;  // owned positions [m], dim each
  const Real *u_given =
      nullptr;  // owned velocities given to Evaluate [m/s] (walls: their prescribed motion)
  std::vector<PetscInt> phase;      // owned + ghost tail (local order), constant between migrations
  std::vector<Real> m;              // owned + ghost tail [kg]
  std::vector<Real> V, rho, p, nu;  // owned: eq. (3) [m^3], [kg/m^3], eq. (7) [Pa], [m^2/s]
  std::vector<Real> u;      // owned velocity as neighbours see it [m/s] (no-slip walls: mirrored)
  std::vector<Real> force;  // owned force density [N/m^3], dim each
  std::vector<Real> accel;  // owned du/dt [m/s^2], dim each
  std::vector<unsigned char>
      prescribed;           // owned: 1 where the motion is prescribed (walls, buffers): du/dt = 0
  std::vector<Real> drift;  // owned dx/dt - u [m/s], dim each (particle shifting); empty: dx/dt = u
  SortedState s;            // sorted slots
  PetscInt positions_version = 0;  // changes whenever the positions change (cache key)
};

// What every unit may use, fixed for a run.
struct TermEnv {
  MPI_Comm comm = MPI_COMM_NULL;
  const SphConfig *cfg = nullptr;
  const Domain *domain = nullptr;
  const Materials *materials = nullptr;
  const QuinticKernel *kernel = nullptr;
  Neighbourhood *nb = nullptr;
};

class Particles;
class JacobianRows;

// The second operator part a unit may provide besides its explicit contribution (Apply): a
// term linear in u at fixed positions (the viscous term, eqs. 5b-6) as a linear operator with
// its Jacobian, which the scheme puts in the implicit part when the time integration splits
// the operator (physics/operator_split.hpp).
class LinearImplicitOperator {
 public:
  virtual ~LinearImplicitOperator() = default;
  // Adds d(force density)/du of the owned particles at the state of the last evaluation e
  // (fixed positions, V, rho, nu) to rows. Collective.
  virtual PetscErrorCode AddJacobian(const TermEnv &env, const Evaluation &e,
                                     JacobianRows &rows) const = 0;
};

// Contributions to eq. (4): pressure (5a), viscosity (5b), surface tension (5c), gravity (5d),
// the shifting velocity.
enum AddsBits : unsigned {
  kAddsPressure = 1u << 0,
  kAddsViscosity = 1u << 1,
  kAddsSurfaceTension = 1u << 2,
  kAddsGravity = 1u << 3,
  kAddsShifting = 1u << 4
};

// A number as the shortest decimal that reads back to the same double (records, messages).
std::string ExactDecimal(Real value);

class Term {
 public:
  virtual ~Term() = default;
  // Registry name; also the -log_view event "SPH<Name>" and the options prefix's stem.
  virtual const char *Name() const = 0;
  virtual TermGroup Group() const = 0;
  // Within a group, lower runs first (openings set fluid buffer values before walls
  // extrapolate from the fluid).
  virtual int Priority() const { return 0; }
  // The contributions to eq. (4) it adds (Adds* bits): two listed units that add the same one
  // would count that force twice, which the scheme refuses.
  virtual unsigned Adds() const { return 0; }
  virtual unsigned Writes() const { return 0; }           // EvalField bits (owned part written)
  virtual unsigned ReadsNeighbours() const { return 0; }  // EvalField bits read at neighbour slots
  // Its output is a function of the positions (and of what only a rebuild changes: masses,
  // phases, zones): a state unit the scheme may skip when the positions equal those of the
  // last evaluation (an implicit part is evaluated at the last stage's positions).
  virtual bool PositionsOnly() const { return false; }
  // The operator parts it provides: every unit its explicit contribution (Apply); a unit
  // linear in u at fixed positions also its linear implicit operator (nullptr: none).
  virtual const LinearImplicitOperator *Implicit() const { return nullptr; }
  // Options and constants; after the materials and the kernel are known. Collective.
  virtual PetscErrorCode SetFromOptions(const TermEnv &env) { return 0; }
  // After each migration (new local particles and halo). Collective.
  virtual PetscErrorCode Rebuild(const TermEnv &env, const Particles &particles) { return 0; }
  // The unit's contribution to one evaluation. Collective.
  virtual PetscErrorCode Apply(const TermEnv &env, Evaluation &e) = 0;
  // Its bound of eq. (10) on the owned particles at velocities u (the new state) with the
  // fields of the last evaluation; lim->Min(dt, TimeStepTerm).
  virtual void StepLimit(const TermEnv &env, const Evaluation &e, const Real *u,
                         const TimeStepConstants &k, TimeStepLimit *lim) const {}
  PetscLogEvent Event() const { return event_; }
  void SetEvent(PetscLogEvent ev) { event_ = ev; }
  // The options that shape this unit's physics, with the values it was set up with (option,
  // text): recorded in checkpoints, which a restart must continue unchanged.
  const std::vector<std::pair<std::string, std::string>> &Choices() const { return choices_; }

 protected:
  // For SetFromOptions: records an option's value (a number as its shortest exact decimal).
  void RecordChoice(const std::string &option, const std::string &text);
  void RecordChoice(const std::string &option, Real value);

 private:
  PetscLogEvent event_ = 0;
  std::vector<std::pair<std::string, std::string>> choices_;
};

// Units by name. The built-in ones are registered by RegisterBuiltinTerms (physics/terms.hpp);
// a case, a test or a plug-in adds its own with Register before Scheme::Setup and enables
// it with -sph_terms_add name.
class TermRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Term>()>;
  static PetscErrorCode Register(const std::string &name, Factory factory);
  static PetscErrorCode Create(MPI_Comm comm, const std::string &name, std::unique_ptr<Term> *term);
  static std::vector<std::string> Names();
  // The scheme's composition under an operator split: the fused unit is replaced by these
  // registered units, each of which provides one part (parts; by_phase when some fluid
  // phases stay explicit, eq. 5b split by phase). Built-in: pressure_viscous.
  static PetscErrorCode RegisterSplit(const std::string &fused, std::vector<std::string> parts,
                                      std::vector<std::string> by_phase);
  // The units that replace name under the split; empty: it stays as it is.
  static std::vector<std::string> SplitOf(const std::string &name, bool by_phase);

 private:
  struct Split {
    std::vector<std::string> parts, by_phase;
  };
  static std::map<std::string, Factory> &Table();
  static std::map<std::string, Split> &Splits();
};

}  // namespace impactsph
