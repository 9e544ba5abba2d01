// SPDX-License-Identifier: BSD-2-Clause
// Quintic spline kernel of eq. (2), 2D and 3D: normalisation, support, derivative, and the
// discrete moment identities on a regular periodic lattice with h = dx, computed through the
// library's neighbour search with V from eq. (3) and with V = dx^dim.
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "check.hpp"
#include "impactsph/cases/lattice.hpp"
#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/neighbourhood.hpp"
#include "impactsph/operators/sums.hpp"
#include "impactsph/parallel/migrate.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

// 8-point Gauss-Legendre on [-1, 1]: exact for polynomials of degree <= 15.
const double kGaussX[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                           -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                           0.7966664774136267,  0.9602898564975363};
const double kGaussW[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                           0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                           0.2223810344533745, 0.1012285362903763};

// Radial integral of W over the plane/space: W is a polynomial of degree 5 on each of
// [0,h], [h,2h], [2h,3h], so Gauss-Legendre per piece is exact up to round-off.
double RadialIntegral(const QuinticKernel &k) {
  const int dim = k.Dim();
  const double h = k.H();
  double sum = 0;
  for (int piece = 0; piece < 3; ++piece) {
    const double a = piece * h, b = (piece + 1) * h;
    for (int g = 0; g < 8; ++g) {
      const double r = 0.5 * (a + b) + 0.5 * (b - a) * kGaussX[g];
      const double shell = dim == 3 ? 4 * M_PI * r * r : 2 * M_PI * r;
      sum += 0.5 * (b - a) * kGaussW[g] * shell * k.W(r);
    }
  }
  return sum;
}

// Cartesian midpoint rule over the cube [-3h, 3h]^dim with m cells per axis: an independent
// check that does not rely on W being radial.
double CartesianIntegral(const QuinticKernel &k, int m) {
  const int dim = k.Dim();
  const double h = k.H(), c = 6 * h / m;
  double total = 0;
  const int mz = dim == 3 ? m : 1;
  for (int iz = 0; iz < mz; ++iz) {
    const double z = dim == 3 ? -3 * h + (iz + 0.5) * c : 0.0;
    double plane = 0;
    for (int iy = 0; iy < m; ++iy) {
      const double y = -3 * h + (iy + 0.5) * c;
      double row = 0;
      for (int ix = 0; ix < m; ++ix) {
        const double x = -3 * h + (ix + 0.5) * c;
        row += k.W(std::sqrt(x * x + y * y + z * z));
      }
      plane += row;
    }
    total += plane;
  }
  return total * std::pow(c, dim);
}

void CheckKernelFunction(int dim, double h) {
  char what[160];
  const QuinticKernel k(dim, h);
  const double sigma = dim == 3 ? 1.0 / (120 * M_PI * h * h * h) : 7.0 / (478 * M_PI * h * h);
  std::snprintf(what, sizeof what, "%dD h=%g: normalisation constant sigma (relative)", dim, h);
  CheckClose(what, k.Sigma() / sigma, 1.0, 1e-15);
  std::snprintf(what, sizeof what, "%dD h=%g: support = 3h (relative)", dim, h);
  CheckClose(what, k.Support() / (3 * h), 1.0, 1e-15);
  // W(0) = sigma (3^5 - 6 2^5 + 15) = 66 sigma.
  std::snprintf(what, sizeof what, "%dD h=%g: W(0) / sigma = 66", dim, h);
  CheckClose(what, k.W(0) / sigma, 66.0, 1e-13);

  std::snprintf(what, sizeof what, "%dD h=%g: radial Gauss integral of W = 1", dim, h);
  CheckClose(what, RadialIntegral(k), 1.0, 1e-13);
  const int m = dim == 3 ? 120 : 600;
  std::snprintf(what, sizeof what, "%dD h=%g: Cartesian midpoint integral of W (%d^%d cells) = 1",
                dim, h, m, dim);
  CheckClose(what, CartesianIntegral(k, m), 1.0, 1e-12);

  // Compact support: zero beyond 3h, positive inside. At r = Support() itself q = r/h may
  // round to 3 - 1 ulp, leaving W ~ sigma (4e-16)^5: zero for every practical purpose (and the
  // neighbour search excludes r >= 3h anyway).
  bool zero_outside = true, positive_inside = true;
  for (int i = 1; i <= 100; ++i) {
    const double r = 3 * h * (1 + 0.01 * i);
    zero_outside = zero_outside && k.W(r) == 0.0 && k.dWdr(r) == 0.0 && k.F(r) == 0.0;
  }
  zero_outside = zero_outside && k.W(k.Support()) <= 1e-70 * sigma;
  for (int i = 0; i < 3000; ++i) positive_inside = positive_inside && k.W(3 * h * i / 3000.0) > 0;
  std::snprintf(what, sizeof what, "%dD h=%g: W = dW/dr = F = 0 for r > 3h, W(3h) < 1e-70 sigma",
                dim, h);
  CheckTrue(what, zero_outside);
  std::snprintf(what, sizeof what, "%dD h=%g: W > 0 for 0 <= r < 3h", dim, h);
  CheckTrue(what, positive_inside);
  std::snprintf(what, sizeof what, "%dD h=%g: dW/dr(0) = 0 and F(0) = 0", dim, h);
  CheckTrue(what, k.dWdr(0) == 0.0 && k.F(0) == 0.0);

  // dW/dr against a fourth-order central difference of W (step e = 1e-3 h). W is C4, so the
  // truncation error is O(e^4 W^(5)) ~ 1e-12 relative; round-off ~ eps W(0) / e ~ 2e-13.
  // Measured 3.1e-12 to 3.5e-12.
  double max_err = 0, max_dw = 0, max_ferr = 0;
  const double e = 1e-3 * h;
  for (int i = 1; i < 3000; ++i) {
    const double r = 3 * h * i / 3000.0 + 1e-4 * h;  // avoid sampling exactly at the knots
    if (r - 2 * e <= 0 || r + 2 * e >= 3 * h) continue;
    const double fd =
        (-k.W(r + 2 * e) + 8 * k.W(r + e) - 8 * k.W(r - e) + k.W(r - 2 * e)) / (12 * e);
    max_err = std::max(max_err, std::fabs(fd - k.dWdr(r)));
    max_dw = std::max(max_dw, std::fabs(k.dWdr(r)));
    max_ferr = std::max(max_ferr, std::fabs(k.F(r) * r - k.dWdr(r)) / std::fabs(k.dWdr(r)));
  }
  std::snprintf(what, sizeof what, "%dD h=%g: max |dW/dr - FD(W)| / max |dW/dr|", dim, h);
  CheckClose(what, max_err / max_dw, 0.0, 1e-11);
  std::snprintf(what, sizeof what, "%dD h=%g: max |F(r) r - dW/dr| / |dW/dr|", dim, h);
  CheckClose(what, max_ferr, 0.0, 4e-16);
}

// Infinite-lattice sums over integer offsets o with |o| dx < 3h (h = dx): the reference the
// library's neighbour sums must reproduce.
struct LatticeSums {
  int count = 0;
  double sumW = 0;
  double moment[3][3] = {{0}};  // -sum F(r) r_i r_j  (= sum (r_b - r_a) (x) grad_a W_ab, V = 1)
};

LatticeSums DirectLatticeSums(const QuinticKernel &k, double dx) {
  LatticeSums s;
  const int dim = k.Dim(), lim = 3, zl = dim == 3 ? lim : 0;
  for (int oz = -zl; oz <= zl; ++oz)
    for (int oy = -lim; oy <= lim; ++oy)
      for (int ox = -lim; ox <= lim; ++ox) {
        const double r_ab[3] = {ox * dx, oy * dx, oz * dx};
        const double r = std::sqrt(r_ab[0] * r_ab[0] + r_ab[1] * r_ab[1] + r_ab[2] * r_ab[2]);
        if (r >= k.Support()) continue;
        ++s.count;
        s.sumW += k.W(r);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) s.moment[i][j] -= k.F(r) * r_ab[i] * r_ab[j];
      }
  return s;
}

// The moment identities through the library (Domain, lattice, halo, cell list, eq. (3)).
PetscErrorCode CheckLatticeIdentities(int dim) {
  PetscFunctionBeginUser;
  MPI_Comm comm = PETSC_COMM_WORLD;
  const int n = dim == 3 ? 8 : 12;
  const Real dx = 0.125, h = dx;  // exact binary spacing
  Real lower[3] = {-0.5, 0.25, 0}, upper[3];
  BoundaryKind bc[3] = {BoundaryKind::Periodic, BoundaryKind::Periodic, BoundaryKind::Periodic};
  for (int d = 0; d < 3; ++d) upper[d] = lower[d] + n * dx;
  const QuinticKernel k(dim, h);
  Domain domain;
  PetscCall(domain.Setup(comm, dim, lower, upper, bc, k.Support(), 0.5 * h));
  Particles particles;
  PetscCall(particles.Create(comm, dim));
  PetscCall(particles.FinalizeFields());
  LatticeSpec spec;
  for (int d = 0; d < dim; ++d) {
    spec.lower[d] = lower[d];
    spec.upper[d] = upper[d];
  }
  spec.dx = dx;
  long long total = 0;
  PetscCall(AddLattice(particles, domain, spec, &total));
  PetscCall(Migrate(particles, domain, nullptr));
  Neighbourhood nb;
  PetscCall(nb.Rebuild(particles, domain));
  PetscCall(nb.UpdateFromSwarm(particles));
  const CellList &cells = nb.Cells();
  const PetscInt nown = nb.NumOwned();
  std::vector<Real> V(nown);
  PetscCall(ComputeVolumes(cells, k, V.data()));
  std::vector<Real> Vs, Vlat(nown, std::pow(dx, dim)), Vlats;
  PetscCall(nb.GhostedSorted(V.data(), Vs));
  PetscCall(nb.GhostedSorted(Vlat.data(), Vlats));

  const LatticeSums ref = DirectLatticeSums(k, dx);
  const double Vref = 1.0 / ref.sumW;
  // errors: 0 count mismatch, 1 |V/Vref - 1|, 2 unity(eq.3), 3 |grad sum| h (eq.3),
  // 4 max|M - I| (eq.3), 5 unity(dx^dim), 6 |grad sum| h (dx^dim), 7 max|M - I| (dx^dim),
  // 8 max|M(eq.3) - M_direct/sumW| (library vs direct sum), 9 max off-diagonal |M_ij| (eq.3)
  double err[10] = {0};
  NeighbourList nl;
  for (PetscInt a : cells.OwnedSlots()) {
    cells.Neighbours(a, k.Support(), nl);
    if (nl.n != ref.count) err[0] = std::max(err[0], (double)std::abs((int)nl.n - ref.count));
    err[1] = std::max(err[1], std::fabs(V[cells.Order()[a]] / Vref - 1));
    for (int variant = 0; variant < 2; ++variant) {
      const std::vector<Real> &Vb = variant == 0 ? Vs : Vlats;
      double unity = 0, grad[3] = {0, 0, 0}, M[3][3] = {{0}};
      for (PetscInt j = 0; j < nl.n; ++j) {
        const PetscInt b = nl.b[j];
        const double r = std::sqrt(nl.r2[j]);
        const double r_ab[3] = {nl.dx[j], nl.dy[j], nl.dz[j]};
        const double F = k.F(r);
        unity += Vb[b] * k.W(r);
        for (int i = 0; i < 3; ++i) {
          grad[i] += Vb[b] * F * r_ab[i];
          for (int c = 0; c < 3; ++c) M[i][c] += Vb[b] * (-r_ab[i]) * (F * r_ab[c]);
        }
      }
      double gmax = 0, mdev = 0, offdiag = 0, libdev = 0;
      for (int i = 0; i < dim; ++i) {
        gmax = std::max(gmax, std::fabs(grad[i]) * h);
        for (int c = 0; c < dim; ++c) {
          mdev = std::max(mdev, std::fabs(M[i][c] - (i == c ? 1.0 : 0.0)));
          if (i != c) offdiag = std::max(offdiag, std::fabs(M[i][c]));
          libdev = std::max(libdev, std::fabs(M[i][c] - ref.moment[i][c] * Vref));
        }
      }
      err[2 + 3 * variant] = std::max(err[2 + 3 * variant], std::fabs(unity - 1));
      err[3 + 3 * variant] = std::max(err[3 + 3 * variant], gmax);
      err[4 + 3 * variant] = std::max(err[4 + 3 * variant], mdev);
      if (variant == 0) {
        err[8] = std::max(err[8], libdev);
        err[9] = std::max(err[9], offdiag);
      }
    }
  }
  double gerr[10];
  PetscCallMPI(MPI_Allreduce(err, gerr, 10, MPI_DOUBLE, MPI_MAX, comm));
  const double dxd = std::pow(dx, dim);
  const double quad_dev = std::fabs(ref.sumW * dxd - 1);  // lattice quadrature error of int W
  // Diagonal of the direct lattice second moment with V = dx^dim (isotropic by symmetry).
  const double m_lat = ref.moment[0][0] * dxd;
  char what[200];
  PetscCall(PetscPrintf(
      comm,
      "# %dD lattice h = dx = %g, %lld particles, %d neighbours each: sum_b W_ab dx^dim = %.17g, "
      "second moment diagonal (V = dx^dim) = %.17g, (V eq. 3) = %.17g\n",
      dim, dx, total, ref.count, ref.sumW * dxd, m_lat, m_lat / (ref.sumW * dxd)));
  std::snprintf(what, sizeof what, "%dD lattice: neighbours found = lattice points within 3h (%d)",
                dim, ref.count);
  CheckClose(what, gerr[0], 0.0, 0.0);
  std::snprintf(what, sizeof what, "%dD lattice: max |V_a (eq. 3) / (1/sum W) - 1|", dim);
  CheckClose(what, gerr[1], 0.0, 1e-15);
  std::snprintf(what, sizeof what, "%dD lattice, V eq. 3: max |sum_b V_b W_ab - 1|", dim);
  CheckClose(what, gerr[2], 0.0, 1e-14);
  std::snprintf(what, sizeof what, "%dD lattice, V eq. 3: max |sum_b V_b grad_a W_ab| h", dim);
  CheckClose(what, gerr[3], 0.0, 1e-14);
  std::snprintf(what, sizeof what,
                "%dD lattice, V eq. 3: max off-diagonal |sum_b V_b (r_b-r_a)(x)grad_a W_ab|", dim);
  CheckClose(what, gerr[9], 0.0, 1e-14);
  std::snprintf(what, sizeof what,
                "%dD lattice, V eq. 3: library second moment = direct lattice sum / sum W", dim);
  CheckClose(what, gerr[8], 0.0, 1e-14);
  // The deviation of the second moment from I at h = dx is the lattice quadrature error of the
  // moment integral, not round-off (it falls to ~1e-6 at h = 2 dx, see LatticeResolution):
  // measured 7.32e-4 (2D, eq. 3), 7.95e-4 (2D, dx^2), 1.021e-3 (3D, eq. 3), 1.001e-3 (3D, dx^3).
  const double tol_m3 = dim == 3 ? 1.1e-3 : 8e-4, tol_md = dim == 3 ? 1.1e-3 : 8.5e-4;
  std::snprintf(what, sizeof what,
                "%dD lattice, V eq. 3: max |sum_b V_b (r_b-r_a)(x)grad_a W_ab - I|", dim);
  CheckClose(what, gerr[4], 0.0, tol_m3);
  std::snprintf(what, sizeof what,
                "%dD lattice, V = dx^dim: max |sum_b V_b W_ab - 1| (= |sum W dx^dim - 1|)", dim);
  CheckClose(what, gerr[5], quad_dev, 1e-14);
  std::snprintf(what, sizeof what, "%dD lattice, V = dx^dim: max |sum_b V_b grad_a W_ab| h", dim);
  CheckClose(what, gerr[6], 0.0, 1e-14);
  std::snprintf(what, sizeof what,
                "%dD lattice, V = dx^dim: max |sum_b V_b (r_b-r_a)(x)grad_a W_ab - I|", dim);
  CheckClose(what, gerr[7], 0.0, tol_md);
  PetscFunctionReturn(0);
}

// Direct lattice sums at h = dx and h = 2 dx: the second-moment deviation is a resolution
// effect of the lattice quadrature (measured at h = 2 dx: 2D 6.0e-6 (eq. 3) / 6.7e-6 (dx^2),
// 3D 5.9e-7 / 8.3e-7), and the unity deviation of V = dx^dim likewise.
PetscErrorCode LatticeResolution(int dim) {
  PetscFunctionBeginUser;
  char what[200];
  for (double hdx : {1.0, 2.0}) {
    const double dx = 1.0 / 8, h = hdx * dx;
    const QuinticKernel k(dim, h);
    LatticeSums s;
    const int lim = (int)std::ceil(3 * hdx), zl = dim == 3 ? lim : 0;
    for (int oz = -zl; oz <= zl; ++oz)
      for (int oy = -lim; oy <= lim; ++oy)
        for (int ox = -lim; ox <= lim; ++ox) {
          const double r_ab[3] = {ox * dx, oy * dx, oz * dx};
          const double r = std::sqrt(r_ab[0] * r_ab[0] + r_ab[1] * r_ab[1] + r_ab[2] * r_ab[2]);
          if (r >= k.Support()) continue;
          ++s.count;
          s.sumW += k.W(r);
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) s.moment[i][j] -= k.F(r) * r_ab[i] * r_ab[j];
        }
    const double dxd = std::pow(dx, dim);
    double dev_eq3 = 0, dev_lat = 0;
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j) {
        dev_eq3 = std::max(dev_eq3, std::fabs(s.moment[i][j] / s.sumW - (i == j)));
        dev_lat = std::max(dev_lat, std::fabs(s.moment[i][j] * dxd - (i == j)));
      }
    PetscCall(PetscPrintf(
        PETSC_COMM_WORLD,
        "# %dD direct lattice sums, h/dx = %g (%d neighbours): |sum W dx^dim - 1| = %.3e, "
        "max|M - I| with V eq. 3 = %.3e, with V = dx^dim = %.3e\n",
        dim, hdx, s.count, std::fabs(s.sumW * dxd - 1), dev_eq3, dev_lat));
    if (hdx == 2.0) {
      const double tol = dim == 3 ? 1e-6 : 1e-5;
      std::snprintf(what, sizeof what, "%dD lattice h = 2dx: max |M - I|, V eq. 3", dim);
      CheckClose(what, dev_eq3, 0.0, tol);
      std::snprintf(what, sizeof what, "%dD lattice h = 2dx: max |M - I|, V = dx^dim", dim);
      CheckClose(what, dev_lat, 0.0, tol);
    }
  }
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  for (int dim = 2; dim <= 3; ++dim) {
    for (double h : {1.0, 0.37, 1e-5}) CheckKernelFunction(dim, h);
    PetscCall(CheckLatticeIdentities(dim));
    PetscCall(LatticeResolution(dim));
  }
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
