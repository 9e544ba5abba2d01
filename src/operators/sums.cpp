// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/operators/sums.hpp"

#include <cmath>

#include "impactsph/core/log.hpp"
#include "impactsph/operators/pair_loop.hpp"

namespace impactsph {

namespace {

template <bool kSummed>
PetscErrorCode Gradient(const CellList &cells, const QuinticKernel &kernel, const Real *V,
                        const Real *f, Real *grad_owned) {
  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(Events().kernel_sums, 0, 0, 0, 0));
  const int dim = kernel.Dim();
  PairWork work;
  ForEachOwnedNeighbourhood<PairValues::kF, true>(
      cells, kernel, work, [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *F) {
        Real g[3] = {0, 0, 0};
        const Real fa = f[a];
        for (PetscInt j = 0; j < nl.n; ++j) {
          const PetscInt b = nl.b[j];
          const Real s = V[b] * (kSummed ? f[b] + fa : f[b] - fa) * F[j];
          g[0] += s * nl.dx[j];
          g[1] += s * nl.dy[j];
          g[2] += s * nl.dz[j];
        }
        for (int d = 0; d < dim; ++d) grad_owned[dim * i + d] = g[d];
      });
  PetscCall(PetscLogFlops(20.0 * cells.NumOwned()));
  PetscCall(PetscLogEventEnd(Events().kernel_sums, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode ComputeVolumes(const CellList &cells, const QuinticKernel &kernel, Real *V_owned) {
  PetscFunctionBeginUser;
  PetscCall(RegisterLogEvents());
  PetscCall(PetscLogEventBegin(Events().kernel_sums, 0, 0, 0, 0));
  PetscLogDouble pairs = 0;
  PairWork work;
  ForEachOwnedNeighbourhood<PairValues::kW, false>(
      cells, kernel, work, [&](PetscInt, PetscInt i, const NeighbourList &nl, const Real *w) {
        Real sum = 0;
        for (PetscInt j = 0; j < nl.n; ++j) sum += w[j];
        V_owned[i] = 1.0 / sum;
        pairs += nl.n;
      });
  PetscCall(PetscLogFlops(25.0 * pairs));
  PetscCall(PetscLogEventEnd(Events().kernel_sums, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode Interpolate(const CellList &cells, const QuinticKernel &kernel, const Real *V,
                           const Real *f, Real *f_owned) {
  PetscFunctionBeginUser;
  PetscCall(RegisterLogEvents());
  PetscCall(PetscLogEventBegin(Events().kernel_sums, 0, 0, 0, 0));
  PairWork work;
  ForEachOwnedNeighbourhood<PairValues::kW, false>(
      cells, kernel, work, [&](PetscInt, PetscInt i, const NeighbourList &nl, const Real *w) {
        Real sum = 0;
        for (PetscInt j = 0; j < nl.n; ++j) sum += V[nl.b[j]] * f[nl.b[j]] * w[j];
        f_owned[i] = sum;
      });
  PetscCall(PetscLogEventEnd(Events().kernel_sums, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode GradientSummed(const CellList &cells, const QuinticKernel &kernel, const Real *V,
                              const Real *f, Real *grad_owned) {
  PetscCall(RegisterLogEvents());
  return Gradient<true>(cells, kernel, V, f, grad_owned);
}

PetscErrorCode GradientDifferenced(const CellList &cells, const QuinticKernel &kernel,
                                   const Real *V, const Real *f, Real *grad_owned) {
  PetscCall(RegisterLogEvents());
  return Gradient<false>(cells, kernel, V, f, grad_owned);
}

}  // namespace impactsph
