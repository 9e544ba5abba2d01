// SPDX-License-Identifier: BSD-2-Clause
// Convergence of the SPH interpolation (1a) and of the differenced gradient of
// f = prod_d sin(2 pi x_d / L) on a periodic regular lattice (h = dx), 2D and 3D, through
// RunOperatorDemo: the observed order between successive resolutions is printed and asserted.
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "check.hpp"
#include "impactsph/kernel/quintic.hpp"
#include "impactsph/verification/operator_demo.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

// Exact errors of the lattice operators for this field. On a regular lattice, with
// r_a - r_b = o dx (o integer) and W radial, the terms odd in any o_d cancel, so
//   f_h = G f,          G  = V sum_o W(|o| dx) prod_d cos(k o_d dx),
//   grad_h f = (G'/k) grad f,  G' = -V sum_o F(|o| dx) o_x dx sin(k o_x dx) prod_{d>0} cos(k o_d
//   dx),
// with V = 1 / sum_o W (eq. 3). The demo's errors are then |1 - G| max_a |f(x_a)| and
// |G'/k - 1| max_a |grad f(x_a)| / k, maxima over the lattice points (cell centres).
struct Predicted {
  double interp = 0, grad = 0;
};

Predicted Predict(int dim, int n) {
  const double dx = 1.0 / n, k = 2 * M_PI;
  const QuinticKernel kern(dim, dx);
  double S = 0, G = 0, Gp = 0;
  const int zl = dim == 3 ? 3 : 0;
  for (int oz = -zl; oz <= zl; ++oz)
    for (int oy = -3; oy <= 3; ++oy)
      for (int ox = -3; ox <= 3; ++ox) {
        const double r = dx * std::sqrt((double)(ox * ox + oy * oy + oz * oz));
        if (r >= kern.Support()) continue;
        const double w = kern.W(r), F = kern.F(r);
        const double cy = std::cos(k * oy * dx), cz = dim == 3 ? std::cos(k * oz * dx) : 1.0;
        S += w;
        G += w * std::cos(k * ox * dx) * cy * cz;
        Gp -= F * ox * dx * std::sin(k * ox * dx) * cy * cz;
      }
  G /= S;
  Gp /= S;
  // Maxima of |f| and |grad f| / k over the lattice points x = (i + 1/2) dx.
  double fmax = 0, gmax = 0;
  const int nz = dim == 3 ? n : 1;
  for (int iz = 0; iz < nz; ++iz)
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix) {
        const int idx[3] = {ix, iy, iz};
        double sn[3], cs[3], f = 1;
        for (int d = 0; d < dim; ++d) {
          sn[d] = std::sin(k * (idx[d] + 0.5) * dx);
          cs[d] = std::cos(k * (idx[d] + 0.5) * dx);
          f *= sn[d];
        }
        double g2 = 0;
        for (int d = 0; d < dim; ++d) {
          double g = cs[d];
          for (int e = 0; e < dim; ++e)
            if (e != d) g *= sn[e];
          g2 += g * g;
        }
        fmax = std::max(fmax, std::fabs(f));
        gmax = std::max(gmax, std::sqrt(g2));
      }
  Predicted p;
  p.interp = std::fabs(1 - G) * fmax;
  p.grad = std::fabs(Gp / k - 1) * gmax;
  return p;
}

// min_order: every successive pair; final_order: the finest pair (the local order rises
// towards 2 as k h falls, the first pairs being pre-asymptotic).
PetscErrorCode Study(int dim, const std::vector<int> &ns, double min_order, double final_order) {
  PetscFunctionBeginUser;
  MPI_Comm comm = PETSC_COMM_WORLD;
  std::vector<OperatorDemoResult> res(ns.size());
  PetscCall(PetscPrintf(
      comm,
      "# %dD: n dx particles unity_err vol_spread interp_err grad_diff_err grad_summed_err "
      "order_interp order_grad seconds\n",
      dim));
  for (size_t i = 0; i < ns.size(); ++i) {
    SphConfig cfg;
    cfg.dim = dim;
    cfg.dx = 1.0 / ns[i];
    Real lower[3] = {0, 0, 0}, upper[3] = {1, 1, 1};
    BoundaryKind bc[3] = {BoundaryKind::Periodic, BoundaryKind::Periodic, BoundaryKind::Periodic};
    Domain domain;
    const double t0 = MPI_Wtime();
    PetscCall(domain.Setup(comm, dim, lower, upper, bc, cfg.Radius(), cfg.Skin()));
    PetscCall(RunOperatorDemo(cfg, domain, &res[i]));
    const double t1 = MPI_Wtime();
    double oi = 0, og = 0;
    if (i > 0) {
      const double ratio = std::log(res[i - 1].dx / res[i].dx);
      oi = std::log(res[i - 1].interp_error / res[i].interp_error) / ratio;
      og = std::log(res[i - 1].grad_diff_error / res[i].grad_diff_error) / ratio;
    }
    PetscCall(PetscPrintf(comm, "%dD %3d %.5e %7lld %.2e %.2e %.6e %.6e %.6e %6.3f %6.3f %.2f\n",
                          dim, ns[i], (double)res[i].dx, res[i].particles,
                          (double)res[i].unity_error, (double)res[i].volume_spread,
                          (double)res[i].interp_error, (double)res[i].grad_diff_error,
                          (double)res[i].grad_summed_error, oi, og, t1 - t0));
  }
  char what[200];
  for (size_t i = 0; i < ns.size(); ++i) {
    long long expect = 1;
    for (int d = 0; d < dim; ++d) expect *= ns[i];
    std::snprintf(what, sizeof what, "%dD n=%d: particle count = n^dim", dim, ns[i]);
    CheckTrue(what, res[i].particles == expect);
    // Regular lattice: V from eq. (3) is uniform and sum_b V_b W_ab = 1 to round-off.
    std::snprintf(what, sizeof what, "%dD n=%d: max |sum_b V_b W_ab - 1|", dim, ns[i]);
    CheckClose(what, res[i].unity_error, 0.0, 1e-14);
    std::snprintf(what, sizeof what, "%dD n=%d: volume spread (max V - min V) / mean V", dim,
                  ns[i]);
    CheckClose(what, res[i].volume_spread, 0.0, 1e-14);
    // On a regular lattice sum_b V_b grad W_ab = 0, so the summed form (1b) equals the
    // differenced one up to f_a times that round-off.
    std::snprintf(what, sizeof what,
                  "%dD n=%d: |summed - differenced gradient error| / differenced", dim, ns[i]);
    CheckClose(
        what, std::fabs(res[i].grad_summed_error - res[i].grad_diff_error) / res[i].grad_diff_error,
        0.0, 1e-9);
    // The library's errors against the exact lattice multipliers (independent summation).
    const Predicted p = Predict(dim, ns[i]);
    std::snprintf(what, sizeof what, "%dD n=%d: interpolation error / exact lattice value (%.6e)",
                  dim, ns[i], p.interp);
    CheckClose(what, res[i].interp_error / p.interp, 1.0, 1e-11);
    std::snprintf(what, sizeof what,
                  "%dD n=%d: differenced gradient error / exact lattice value (%.6e)", dim, ns[i],
                  p.grad);
    CheckClose(what, res[i].grad_diff_error / p.grad, 1.0, 1e-11);
    if (i == 0) continue;
    const double ratio = std::log(res[i - 1].dx / res[i].dx);
    const double oi = std::log(res[i - 1].interp_error / res[i].interp_error) / ratio;
    const double og = std::log(res[i - 1].grad_diff_error / res[i].grad_diff_error) / ratio;
    const double want = i + 1 == ns.size() ? final_order : min_order;
    std::snprintf(what, sizeof what,
                  "%dD n=%d->%d: observed order of the interpolation error %.4f >= %.2f", dim,
                  ns[i - 1], ns[i], oi, want);
    CheckTrue(what, oi >= want);
    std::snprintf(what, sizeof what,
                  "%dD n=%d->%d: observed order of the differenced gradient error %.4f >= %.2f",
                  dim, ns[i - 1], ns[i], og, want);
    CheckTrue(what, og >= want);
    if (i >= 2) {
      const double oi0 = std::log(res[i - 2].interp_error / res[i - 1].interp_error) /
                         std::log(res[i - 2].dx / res[i - 1].dx);
      std::snprintf(what, sizeof what,
                    "%dD n=%d->%d: interpolation order rises towards 2 (%.4f > %.4f)", dim,
                    ns[i - 1], ns[i], oi, oi0);
      CheckTrue(what, oi > oi0 && oi < 2.05);
    }
  }
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  // Measured orders (interpolation / gradient): 2D 1.921/1.965, 1.980/2.169;
  // 3D 1.707/1.734, 1.852/1.884, 1.927/1.987.
  PetscCall(Study(2, {16, 32, 64}, 1.9, 1.95));
  PetscCall(Study(3, {12, 16, 24, 32}, 1.65, 1.9));
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
