// Kernel values W(r_j) and F_j = W'(r_j)/r_j over a NeighbourList, the first loop of every
// kernel sum (eqs. 1a, 1b, 3, 5, walls). One definition (operators/kernel_values.cpp), a separate
// loop so that it vectorises (AVX2 clone, core/simd.hpp); the sums that follow run in list
// order, which keeps them deterministic. Grows out to nl.n entries, never shrinks.
#pragma once
#include <vector>

#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/cell_list.hpp"

namespace impactsph {

// w[j] = W(sqrt(nl.r2[j])), j < nl.n.
void KernelValues(const QuinticKernel &k, const NeighbourList &nl, std::vector<Real> &w);
// w[j] = W(sqrt(r2[j])), j < n: the same values for a subset of a list (bits do not depend on
// the position in the array: no contraction into FMA, core/simd.hpp).
void KernelValues(const QuinticKernel &k, PetscInt n, const Real *r2, Real *w);
// F[j] = W'(r_j) / max(r_j, 1e-300), r_j = sqrt(nl.r2[j]); the self term gives W'(0)/1e-300 = 0.
void KernelDerivatives(const QuinticKernel &k, const NeighbourList &nl, std::vector<Real> &F);

}  // namespace impactsph
