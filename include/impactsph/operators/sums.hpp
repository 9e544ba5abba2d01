// SPDX-License-Identifier: BSD-2-Clause
// Kernel sums of Section 2.1 over the sorted cell list: particle volume (3),
// interpolation (1a), the summed gradient (1b) and the differenced gradient.
// Inputs indexed by sorted slot (see Neighbourhood::GhostedSorted); outputs by owned
// local index. grad_a W_ab = F(r_ab) (r_a - r_b), F = W'(r)/r.
#pragma once
#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/cell_list.hpp"

namespace impactsph {

// eq. (3): V_a = 1 / sum_b W_ab.
PetscErrorCode ComputeVolumes(const CellList &cells, const QuinticKernel &kernel, Real *V_owned);
// eq. (1a): f_a = sum_b V_b f_b W_ab.
PetscErrorCode Interpolate(const CellList &cells, const QuinticKernel &kernel, const Real *V,
                           const Real *f, Real *f_owned);
// eq. (1b): grad f_a = sum_b V_b (f_b + f_a) grad_a W_ab. dim components per particle.
PetscErrorCode GradientSummed(const CellList &cells, const QuinticKernel &kernel, const Real *V,
                              const Real *f, Real *grad_owned);
// Differenced gradient: grad f_a = sum_b V_b (f_b - f_a) grad_a W_ab (blind to a constant
// field; converges on disordered lattices where the summed form does not).
PetscErrorCode GradientDifferenced(const CellList &cells, const QuinticKernel &kernel,
                                   const Real *V, const Real *f, Real *grad_owned);

}  // namespace impactsph
