// SPDX-License-Identifier: BSD-2-Clause
// Benchmark kernel with the shape of the SPH momentum equation (not the physics: that
// lives in src/physics). For each owned particle a, over its neighbours b:
//   f_a = sum_b V_b F(r_ab) r_ab [ -(p_a + p_b) + mu_ab (u_ab . r_ab) / (r_ab^2 + eta^2) ]
// with F = W'(r)/r, u_ab = u_a - u_b, mu_ab = 2 mu_a mu_b / (mu_a + mu_b) (Cleary-type
// viscous term). Neighbour data V, p, u (3 components), mu are read from arrays indexed
// by sorted slot (Neighbourhood::GhostedSorted); f is written by owned local index.
// As in the library's sums: per-pair factors are computed in a vectorisable loop into
// a buffer, the sum then runs in neighbour-list order, so the result is deterministic.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/cell_list.hpp"

namespace impactsph_bench {

using impactsph::CellList;
using impactsph::NeighbourList;
using impactsph::QuinticKernel;
using impactsph::Real;

struct ForceLoopWork {
  NeighbourList nl;
  std::vector<Real> s;  // per-pair scalar factor
};

// Returns the number of (a, b) pairs visited (self included).
inline double ForceLoop(const CellList &cells, const QuinticKernel &kernel, const Real *V,
                        const Real *p, const Real *u, const Real *mu, Real eta2, Real *f_owned,
                        ForceLoopWork &work) {
  NeighbourList &nl = work.nl;
  const auto &order = cells.Order();
  const int dim = kernel.Dim();
  double pairs = 0;
  for (PetscInt a : cells.OwnedSlots()) {
    cells.Neighbours(a, kernel.Support(), nl);
    const PetscInt n = nl.n;
    if (work.s.size() < (size_t)n) work.s.resize(n);
    const PetscInt *B = nl.b.data();
    const Real *R2 = nl.r2.data(), *DX = nl.dx.data(), *DY = nl.dy.data(), *DZ = nl.dz.data();
    Real *S = work.s.data();
    const Real pa = p[a], mua = mu[a];
    const Real uax = u[3 * a], uay = u[3 * a + 1], uaz = u[3 * a + 2];
    for (PetscInt j = 0; j < n; ++j) {
      const PetscInt b = B[j];
      const Real r2 = R2[j], r = std::sqrt(r2);
      const Real F = kernel.dWdr(r) / std::max<Real>(r, 1e-300);  // self term: W'(0) = 0
      const Real udotr =
          (uax - u[3 * b]) * DX[j] + (uay - u[3 * b + 1]) * DY[j] + (uaz - u[3 * b + 2]) * DZ[j];
      const Real mub = mu[b], muab = 2.0 * mua * mub / (mua + mub);
      S[j] = V[b] * F * (-(pa + p[b]) + muab * udotr / (r2 + eta2));
    }
    Real fx = 0, fy = 0, fz = 0;
    for (PetscInt j = 0; j < n; ++j) {
      fx += S[j] * DX[j];
      fy += S[j] * DY[j];
      fz += S[j] * DZ[j];
    }
    Real *fa = f_owned + 3 * order[a];
    fa[0] = fx;
    fa[1] = fy;
    fa[2] = dim == 3 ? fz : 0.0;
    pairs += n;
  }
  return pairs;
}

}  // namespace impactsph_bench
