// SPDX-License-Identifier: BSD-2-Clause
// Quintic spline kernel of eq. (2), support R = 3h, with its radial derivative.
// Branch-free (max(0, .) form) so that the pair loops vectorise.
#pragma once
#include <algorithm>
#include <cmath>

#include "impactsph/core/types.hpp"

namespace impactsph {

class QuinticKernel {
 public:
  QuinticKernel() = default;
  QuinticKernel(int dim, Real h) { Set(dim, h); }

  void Set(int dim, Real h) {
    dim_ = dim;
    h_ = h;
    inv_h_ = 1.0 / h;
    // eq. (2): 1/(120 pi h^3) in 3D; 7/(478 pi h^2) in 2D.
    sigma_ = dim == 3 ? 1.0 / (120.0 * M_PI * h * h * h) : 7.0 / (478.0 * M_PI * h * h);
    support_ = 3.0 * h;
    support2_ = support_ * support_;
  }

  int Dim() const { return dim_; }
  Real H() const { return h_; }
  Real Support() const { return support_; }
  Real Support2() const { return support2_; }
  Real Sigma() const { return sigma_; }

  // W(r, h), zero for r >= 3h.
  Real W(Real r) const {
    const Real q = r * inv_h_;
    const Real a = std::max<Real>(3.0 - q, 0.0), b = std::max<Real>(2.0 - q, 0.0),
               c = std::max<Real>(1.0 - q, 0.0);
    const Real a2 = a * a, b2 = b * b, c2 = c * c;
    return sigma_ * (a2 * a2 * a - 6.0 * b2 * b2 * b + 15.0 * c2 * c2 * c);
  }

  // dW/dr.
  Real dWdr(Real r) const {
    const Real q = r * inv_h_;
    const Real a = std::max<Real>(3.0 - q, 0.0), b = std::max<Real>(2.0 - q, 0.0),
               c = std::max<Real>(1.0 - q, 0.0);
    const Real a2 = a * a, b2 = b * b, c2 = c * c;
    return -5.0 * sigma_ * inv_h_ * (a2 * a2 - 6.0 * b2 * b2 + 15.0 * c2 * c2);
  }

  // (1/r) dW/dr, so that grad_a W_ab = F(r) (r_a - r_b). Finite at r = 0 (W'(0) = 0);
  // the r = 0 value is irrelevant since it multiplies a zero vector.
  Real F(Real r) const { return r > 0 ? dWdr(r) / r : 0.0; }

 private:
  int dim_ = 3;
  Real h_ = 1, inv_h_ = 1, sigma_ = 0, support_ = 3, support2_ = 9;
};

// Volume of eq. (3) of a particle inside an infinite regular lattice of spacing dx with
// h = h_over_dx dx: V = 1 / sum_b W_ab = dx^dim / (1 + eps), |eps| = 6.3e-5 (2D), 2.0e-5 (3D) at h
// = dx. Giving lattice particles the mass rho0 V (not rho0 dx^dim) starts every phase exactly at
// rho0, so phases of different rho0 c^2 start without a pressure jump between them.
inline Real LatticeParticleVolume(int dim, Real h_over_dx, Real dx) {
  const QuinticKernel k(dim, h_over_dx);  // in units of dx
  const int m = (int)std::ceil(3.0 * h_over_dx) + 1, mz = dim == 3 ? m : 0;
  Real sum = 0;
  for (int z = -mz; z <= mz; ++z)
    for (int y = -m; y <= m; ++y)
      for (int x = -m; x <= m; ++x) sum += k.W(std::sqrt(Real(x * x + y * y + z * z)));
  return std::pow(dx, dim) / sum;
}

}  // namespace impactsph
