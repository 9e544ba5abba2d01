// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/physics/surface_tension.hpp"

#include <algorithm>
#include <cmath>

#include "impactsph/core/log.hpp"
#include "impactsph/operators/pair_loop.hpp"

namespace impactsph {

void SurfaceTension::Setup(const Materials &materials, const QuinticKernel &kernel,
                           Real normal_threshold, CurvatureMode curvature) {
  materials_ = &materials;
  curvature_ = curvature;
  kernel_ = kernel;
  threshold_ = normal_threshold;
  const int n = materials.NumPhases();
  interacts_.assign(n * n, 0.0);
  active_ = false;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      if (a != b && materials.Sigma(a, b) > 0 && !materials.Get(a).IsWall() &&
          !materials.Get(b).IsWall()) {
        interacts_[a * n + b] = 1.0;
        active_ = true;
      }
}

namespace {

// kappa from the moments A (normals) and B (positions) of pass 2: Adami's d tr(A) / tr(B), or
// tr(A B^-1) (Corrected) where B is well conditioned.
Real CurvatureFromMoments(const Real A[3][3], const Real B[3][3], int dim,
                          CurvatureMode curvature_) {
  Real trA = 0, trB = 0;
  for (int k = 0; k < dim; ++k) {
    trA += A[k][k];
    trB += B[k][k];
  }
  Real kappa = trB > 0 ? dim * trA / trB : 0.0;
  if (curvature_ == CurvatureMode::Corrected && trB > 0) {
    // tr(A B^-1) = sum_kl A_kl adj(B)_lk / det(B); B is symmetric positive semi-definite.
    Real adj[3][3], det;
    if (dim == 2) {
      adj[0][0] = B[1][1], adj[0][1] = -B[0][1], adj[1][0] = -B[1][0], adj[1][1] = B[0][0];
      det = B[0][0] * B[1][1] - B[0][1] * B[1][0];
    } else {
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          const int k1 = (l + 1) % 3, k2 = (l + 2) % 3, l1 = (k + 1) % 3, l2 = (k + 2) % 3;
          adj[k][l] = B[k1][l1] * B[k2][l2] - B[k1][l2] * B[k2][l1];
        }
      det = B[0][0] * adj[0][0] + B[0][1] * adj[1][0] + B[0][2] * adj[2][0];
    }
    // det > 1e-2 (tr B / d)^d: the smallest eigenvalue of B above ~3e-3 of the others.
    if (det > 1e-2 * std::pow(trB / dim, dim)) {
      Real t = 0;
      for (int k = 0; k < dim; ++k)
        for (int l = 0; l < dim; ++l) t += A[k][l] * adj[l][k];
      kappa = t / det;
    }
  }
  return kappa;
}

}  // namespace

PetscErrorCode SurfaceTension::AddForce(Neighbourhood &nb, const SortedState &s,
                                        Real *force_owned) {
  PetscFunctionBeginUser;
  if (!active_) PetscFunctionReturn(0);
  const int dim = kernel_.Dim();
  const PetscInt n = nb.NumOwned();
  gradC_.assign((size_t)n * dim, 0.0);
  normal_.assign((size_t)n * (dim + 1), 0.0);  // n (dim) and the interface flag as a real
  kappa_.assign(n, 0.0);
  flag_.assign(n, 0);
  NormalsPass(nb.Cells(), s);
  PetscCall(nb.GhostedSorted(normal_.data(), nsorted_, dim + 1));
  CurvaturePass(nb.Cells(), s, force_owned);
  PetscFunctionReturn(0);
}

// The box of each phase's particles (owned and ghosts) into box_: lower and upper corner.
void SurfaceTension::PhaseBoxes(const CellList &cells, const SortedState &s) {
  const int nph = materials_->NumPhases();
  const PetscInt nt = cells.NumTotal();
  const int dim3 = 3;
  box_.assign((size_t)nph * 2 * dim3, 0.0);
  for (int q = 0; q < nph; ++q)
    for (int d = 0; d < dim3; ++d) {
      box_[(q * 2 + 0) * dim3 + d] = INFINITY;
      box_[(q * 2 + 1) * dim3 + d] = -INFINITY;
    }
  for (int d = 0; d < dim3; ++d) {
    const Real *X = cells.X(d);
    for (PetscInt k = 0; k < nt; ++k) {
      Real *lo = &box_[(s.phase[k] * 2 + 0) * dim3], *hi = &box_[(s.phase[k] * 2 + 1) * dim3];
      lo[d] = std::min(lo[d], X[k]);
      hi[d] = std::max(hi[d], X[k]);
    }
  }
}

// Whether slot a lies within the kernel's support of the box of phase q (PhaseBoxes).
bool SurfaceTension::NearPhaseBox(const CellList &cells, PetscInt a, int q) const {
  const int dim3 = 3;
  const Real reach = kernel_.Support() * (1 + 1e-9);
  for (int d = 0; d < dim3; ++d) {
    const Real x = cells.X(d)[a];
    if (x < box_[(q * 2 + 0) * dim3 + d] - reach || x > box_[(q * 2 + 1) * dim3 + d] + reach)
      return false;
  }
  return true;
}

// Whether slot a has no neighbour of a phase it shares a surface tension with (then its sums
// of pass 1 are exact zeros): its phase has none, or it is far from the boxes of those phases,
// or its kept list holds none of them.
bool SurfaceTension::NoInterfaceNeighbour(const CellList &cells, const SortedState &s,
                                          PetscInt a) const {
  const int nph = materials_->NumPhases();
  const PetscInt pa = s.phase[a];
  if (materials_->SigmaMax((int)pa) <= 0 || materials_->Get((int)pa).IsWall()) return true;
  bool near = false;
  for (int q = 0; q < nph && !near; ++q)
    near = interacts_[pa * nph + q] != 0 && NearPhaseBox(cells, a, q);
  if (!near) return true;  // as the list walk would find
  PetscInt nk;
  const PetscInt *kept = cells.KeptSlots(a, kernel_.Support(), &nk);
  if (!kept) return false;
  const Real *on = &interacts_[pa * nph];
  for (PetscInt j = 0; j < nk; ++j)
    if (on[s.phase[kept[j]]] != 0) return false;
  return true;
}

void SurfaceTension::NormalsPass(const CellList &cells, const SortedState &s) {
  const int dim = kernel_.Dim(), nph = materials_->NumPhases();
  const Real h = kernel_.H();
  PairWork work;
  // Pass 1: grad C_a = 1/V_a sum_b (V_a^2 + V_b^2) C_ab grad_a W_ab over particles b of phases
  // that share a surface tension with a (colour 0 in a's phase, 1 in the other), with the
  // density-weighted C_ab = rho_a/(rho_a + rho_b) of Hu & Adams (2006) / Adami et al. (2010)
  // for the force. Normal and interface flag come from the same sum with C_ab = 1/2 (the
  // geometry of the interface): with the weighted one the light phase's gradient is
  // rho_l/rho_h of the heavy phase's, falls under the threshold at large density ratios, and
  // the curvature sums of pass 2 became one-sided (+91% in 2D at rho ratio 1000).
  // A particle without a neighbour of a phase it interacts with sums exact zeros (grad C = +0,
  // no flag): it is skipped on its kept slots, before its list and kernel values are formed.
  // The box of each phase's particles (owned and ghosts): a particle farther than R from the
  // box of every phase it interacts with has no such neighbour, and its list is not walked.
  PhaseBoxes(cells, s);
  auto no_sigma = [&](PetscInt a, PetscInt) { return NoInterfaceNeighbour(cells, s, a); };
  ForEachOwnedNeighbourhood<PairValues::kF, true>(
      cells, kernel_, kernel_.Support(), work, no_sigma,
      [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *F) {
        const PetscInt pa = s.phase[a];
        const Real Va = s.V[a], rhoa = s.rho[a];
        Real g[3] = {0, 0, 0}, q[3] = {0, 0, 0};
        for (PetscInt j = 0; j < nl.n; ++j) {
          const PetscInt b = nl.b[j];
          const Real on = interacts_[pa * nph + s.phase[b]];
          const Real c = on * (Va * Va + s.V[b] * s.V[b]) / Va * F[j];
          const Real w = rhoa / (rhoa + s.rho[b]);
          g[0] += w * c * nl.dx[j];
          g[1] += w * c * nl.dy[j];
          g[2] += w * c * nl.dz[j];
          q[0] += 0.5 * c * nl.dx[j];
          q[1] += 0.5 * c * nl.dy[j];
          q[2] += 0.5 * c * nl.dz[j];
        }
        const Real mag = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        for (int d = 0; d < dim; ++d) gradC_[dim * i + d] = g[d];
        if (mag > threshold_ / h) {
          flag_[i] = 1;
          for (int d = 0; d < dim; ++d) normal_[(dim + 1) * i + d] = q[d] / mag;
          normal_[(dim + 1) * i + dim] = 1.0;
        }
      });
}

void SurfaceTension::CurvaturePass(const CellList &cells, const SortedState &s, Real *force_owned) {
  const int dim = kernel_.Dim(), nph = materials_->NumPhases();
  PairWork work;
  // Pass 2: kappa_a = div n from A_kl = sum_b phi_ab V_b (n_b - n_a)_k (grad_a W_ab)_l and
  // B_kl = sum_b phi_ab V_b (r_b - r_a)_k (grad_a W_ab)_l, phi_ab = 1 for neighbours with a normal
  // (sign of n_b flipped in the other phase so that both point the same way). Adami et al.
  // (2010): kappa = d tr(A) / tr(B), exact for linear fields when the neighbourhood is isotropic;
  // the band of interface particles is not (thin across it), which biases kappa by +7% (2D) /
  // +4% (3D) at every resolution. Corrected (default): kappa = tr(A B^-1), exact for linear
  // fields on any neighbourhood; Adami's form where B is near-singular.
  const int dn = dim + 1;
  ForEachOwnedNeighbourhood<PairValues::kF, true>(
      cells, kernel_, kernel_.Support(), work, [&](PetscInt, PetscInt i) { return !flag_[i]; },
      [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *F) {
        const PetscInt pa = s.phase[a];
        const Real *na = &nsorted_[dn * a];
        Real A[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}},
             B[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
        for (PetscInt j = 0; j < nl.n; ++j) {
          const PetscInt b = nl.b[j];
          const PetscInt pb = s.phase[b];
          const Real phi = nsorted_[dn * b + dim] * (pb == pa ? 1.0 : interacts_[pa * nph + pb]);
          const Real sgn = pb == pa ? 1.0 : -1.0;
          const Real *nbv = &nsorted_[dn * b];
          const Real r[3] = {nl.dx[j], nl.dy[j], nl.dz[j]};  // r_a - r_b
          const Real w = phi * F[j] * s.V[b];                // grad_a W_ab V_b phi = w r
          for (int k = 0; k < dim; ++k) {
            const Real dn_k = sgn * nbv[k] - na[k], dr_k = -r[k];
            for (int l = 0; l < dim; ++l) {
              A[k][l] += dn_k * w * r[l];
              B[k][l] += dr_k * w * r[l];
            }
          }
        }
        const Real kappa = CurvatureFromMoments(A, B, dim, curvature_);
        kappa_[i] = kappa;
        const Real sigma = materials_->SigmaMax((int)pa);
        for (int d = 0; d < dim; ++d)
          force_owned[dim * i + d] += -sigma * kappa * gradC_[dim * i + d];  // eq. (5c)
      });
}

}  // namespace impactsph
