// SPDX-License-Identifier: BSD-2-Clause
// Load balance of the process grid: the cell ranges of each split axis cut so that the
// particles' weights (one per particle, more for a particle with implicit terms, whose kick
// costs several explicit evaluations) sum evenly per range. The grid stays a tensor product
// (-da_processors_x/y/z keep the rank counts); particles move at the next migration. Sums
// do not depend on the decomposition, so no number of an explicit run changes.
#pragma once
#include <petscsys.h>

#include <vector>

#include "impactsph/core/types.hpp"

namespace impactsph {

class Domain;
class Particles;

// nproc ranges of consecutive cells (returned as nproc + 1 starts, 0 .. weight.size()) whose
// weights sum as evenly as cell boundaries allow, each at least min_cells wide (as wide as
// the cells allow when there are fewer than nproc x min_cells). All weights zero: even widths.
std::vector<int> BalancedCuts(const std::vector<double> &weight, int nproc, int min_cells);

class LoadBalance {
 public:
  // -domain_balance_every, -domain_balance_implicit_weight.
  PetscErrorCode SetFromOptions(MPI_Comm comm);
  PetscInt Every() const { return every_; }
  // Cuts every split axis of domain by the particles' weights: 1 each, 1 + w with implicit
  // terms (rows[i] != 0 for owned particle i; rows may be null or shorter). Collective.
  PetscErrorCode Apply(Domain &domain, const Particles &particles,
                       const std::vector<unsigned char> *rows) const;
  // The domain's cuts for a checkpoint (per axis: cells, ranks, the starts), and back: Restore
  // sets them when they fit the domain's grid (same cells and ranks per axis), else leaves
  // PETSc's even cells (*restored false). Restore is collective.
  static void SaveCuts(const Domain &domain, StateSection *st);
  static PetscErrorCode RestoreCuts(const StateSection &st, Domain &domain, bool *restored);

 private:
  PetscInt every_ = 0;
  Real implicit_weight_ = 7;
};

}  // namespace impactsph
