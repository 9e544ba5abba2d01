// SPDX-License-Identifier: BSD-2-Clause
// The split of the right-hand side of eq. (4) into an explicit part and a linear implicit
// part, when the time integration asks for one (SchemeNeeds::implicit_split). The scheme owns
// it, sets the part of each evaluation and hands it to the units whose work depends on it
// (UsesOperatorSplit); Term, TermEnv and Evaluation carry none of it. A physics header because
// the units that use it sit below the scheme.
#pragma once
#include <petscsys.h>

#include <utility>
#include <vector>

#include "impactsph/core/config.hpp"
#include "impactsph/physics/material.hpp"

namespace impactsph {

// Which units one evaluation runs: every unit (no split); the explicit part (state,
// boundaries, the units without an implicit operator, accelerations); the implicit part
// (state, boundaries, the units of the implicit operator only).
enum class EvalPart { kAll, kExplicit, kImplicit };

class OperatorSplit {
 public:
  // Eq. (5b) split by phase at one set of positions: shared by the explicit and the implicit
  // viscous unit, the walls and the Jacobian, made once per positions_version
  // (physics/terms.hpp: UpdateWallReach and MomentumTerm).
  struct PhaseShare {
    PetscInt version = -1;          // positions_version it belongs to (-1: none)
    PetscInt reach_version = -1;    // that of wall_reach (made first, by the walls)
    std::vector<Real> implicit_nu;  // per sorted slot: the implicit part of nu [m^2/s]
    std::vector<unsigned char>
        wall_reach;  // per owned particle: a no-slip wall with implicit-phase fluid in reach
    std::vector<unsigned char>
        active;  // per sorted slot (owned ones set): the row has a pair with an implicit part
  };
  // By the scheme at set-up: per phase, whether its viscosity is in the implicit part;
  // by_phase when some fluid phase stays in the explicit part (eq. 5b split by phase).
  void Set(std::vector<char> implicit_phase, bool by_phase) {
    implicit_phase_ = std::move(implicit_phase);
    by_phase_ = by_phase;
  }
  void Begin(EvalPart part) { part_ = part; }  // by the scheme, at each evaluation
  EvalPart Part() const { return part_; }      // the part being evaluated
  bool ByPhase() const { return by_phase_; }
  bool ImplicitPhase(PetscInt phase) const { return implicit_phase_[phase] != 0; }
  PhaseShare &Share() { return share_; }
  const PhaseShare &Share() const { return share_; }

 private:
  EvalPart part_ = EvalPart::kAll;
  std::vector<char> implicit_phase_;
  bool by_phase_ = false;
  PhaseShare share_;
};

// A unit whose work depends on the split (the viscous units: their part of nu; the walls:
// which walls an implicit evaluation extrapolates). The scheme hands it its split before
// SetFromOptions; other units never see the split.
class UsesOperatorSplit {
 public:
  virtual ~UsesOperatorSplit() = default;
  virtual void UseSplit(OperatorSplit *split) = 0;
};

// -imex_implicit_phases: per phase, whether its viscosity is implicit (default: every fluid
// phase); *some_explicit when a fluid phase is left explicit. Errors name the option.
PetscErrorCode ReadImplicitPhases(MPI_Comm comm, const Materials &materials,
                                  std::vector<char> *implicit, bool *some_explicit);

}  // namespace impactsph
