// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/operators/kernel_values.hpp"

#include <algorithm>
#include <cmath>

#include "impactsph/core/simd.hpp"

namespace impactsph {

namespace {

IMPACTSPH_SIMD_CLONES void KernelValuesLoop(const QuinticKernel k, PetscInt n,
                                            const Real *__restrict r2, Real *__restrict W) {
  for (PetscInt j = 0; j < n; ++j) W[j] = k.W(std::sqrt(r2[j]));
}

IMPACTSPH_SIMD_CLONES void KernelDerivativesLoop(const QuinticKernel k, PetscInt n,
                                                 const Real *__restrict r2, Real *__restrict F) {
  for (PetscInt j = 0; j < n; ++j) {
    const Real r = std::sqrt(r2[j]);
    F[j] = k.dWdr(r) / std::max<Real>(r, 1e-300);  // self term: W'(0) = 0
  }
}

}  // namespace

void KernelValues(const QuinticKernel &k, const NeighbourList &nl, std::vector<Real> &w) {
  if (w.size() < (size_t)nl.n) w.resize(nl.n);
  KernelValuesLoop(k, nl.n, nl.r2.data(), w.data());
}

void KeptKernelValues::Fill(const QuinticKernel &k, const NeighbourList &nl,
                            const unsigned char *keep) {
  if (b.size() < (size_t)nl.n) b.resize(nl.n), r2.resize(nl.n), w.resize(nl.n);
  PetscInt m = 0;
  for (PetscInt j = 0; j < nl.n; ++j) {  // branch-free compaction
    b[m] = nl.b[j];
    r2[m] = nl.r2[j];
    m += keep[nl.b[j]] != 0;
  }
  n = m;
  KernelValuesLoop(k, m, r2.data(), w.data());
}

void KernelDerivatives(const QuinticKernel &k, const NeighbourList &nl, std::vector<Real> &F) {
  if (F.size() < (size_t)nl.n) F.resize(nl.n);
  KernelDerivativesLoop(k, nl.n, nl.r2.data(), F.data());
}

}  // namespace impactsph
