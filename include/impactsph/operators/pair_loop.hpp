// SPDX-License-Identifier: BSD-2-Clause
// The one neighbour loop of impactsph (SWIFT writes its pair loop once and passes the physics
// in): for each owned particle, in ascending sorted slot, the neighbour list within a radius
// and, in a separate vectorised pass (operators/kernel_values.hpp), the kernel values W_ab or
// F_ab = W'(r_ab)/r_ab; then the physics runs over the list in list order. Every kernel sum
// of src/ (eqs. 1a, 1b, 3, 5a-5c, walls, buffers) goes through it, so the order of each sum is
// fixed by the global cell grid and the ids: bitwise equal results on any number of ranks.
#pragma once
#include <vector>

#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/cell_list.hpp"
#include "impactsph/operators/kernel_values.hpp"

namespace impactsph {

// What the pass before the physics computes for every pair: nothing, W or F = W'/r; and
// whether the physics needs the displacements r_a - r_b (nl.dx, dy, dz) or only |r_ab|.
enum class PairValues { kNone, kW, kF };

// Work space of one loop (reused across calls by terms that run every evaluation).
struct PairWork {
  NeighbourList nl;
  std::vector<Real> k;  // W or F per neighbour
};

// skip(a, i) -> bool: owned particle at sorted slot a (local index i) takes no part.
// body(a, i, nl, k): the physics of particle a over its list; k[j] = W or F of neighbour j.
template <PairValues kValues, bool kDisplacements, typename Skip, typename Body>
void ForEachOwnedNeighbourhood(const CellList &cells, const QuinticKernel &kernel, Real radius,
                               PairWork &work, Skip &&skip, Body &&body) {
  const auto &order = cells.Order();
  NeighbourList &nl = work.nl;
  for (PetscInt a : cells.OwnedSlots()) {
    const PetscInt i = order[a];
    if (skip(a, i)) continue;
    if (kDisplacements)
      cells.Neighbours(a, radius, nl);
    else
      cells.NeighbourDistances(a, radius, nl);
    if (kValues == PairValues::kW)
      KernelValues(kernel, nl, work.k);
    else if (kValues == PairValues::kF)
      KernelDerivatives(kernel, nl, work.k);
    body(a, i, (const NeighbourList &)nl, (const Real *)work.k.data());
  }
}

// The common case: every owned particle, kernel support radius.
template <PairValues kValues, bool kDisplacements, typename Body>
void ForEachOwnedNeighbourhood(const CellList &cells, const QuinticKernel &kernel, PairWork &work,
                               Body &&body) {
  ForEachOwnedNeighbourhood<kValues, kDisplacements>(
      cells, kernel, kernel.Support(), work, [](PetscInt, PetscInt) { return false; }, body);
}

}  // namespace impactsph
