// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/verification/operator_demo.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "impactsph/cases/lattice.hpp"
#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/neighbourhood.hpp"
#include "impactsph/operators/sums.hpp"
#include "impactsph/parallel/migrate.hpp"
#include "impactsph/verification/cases.hpp"

namespace impactsph {

// (About 90 lines: the demo prints one table of operators and errors, row after row.)
PetscErrorCode RunOperatorDemo(const SphConfig &cfg, const Domain &domain,
                               OperatorDemoResult *res) {
  PetscFunctionBeginUser;
  MPI_Comm comm = domain.Comm();
  const int dim = domain.Dim();
  for (int d = 0; d < dim; ++d)
    PetscCheck(domain.Periodic(d), comm, PETSC_ERR_ARG_WRONG,
               "the operator demonstration needs -domain_bc periodic on every axis");
  Particles particles;
  PetscCall(particles.Create(comm, dim));
  PetscCall(particles.FinalizeFields());
  LatticeSpec spec;
  for (int d = 0; d < dim; ++d) {
    spec.lower[d] = domain.Lower()[d];
    spec.upper[d] = domain.Upper()[d];
    const Real n = domain.Length(d) / cfg.dx;
    PetscCheck(
        std::fabs(n - std::round(n)) < 1e-9 * n, comm, PETSC_ERR_ARG_WRONG,
        "operator demonstration: domain length on axis %d (%g m) is not a multiple of -dx %g m", d,
        (double)domain.Length(d), (double)cfg.dx);
  }
  spec.dx = cfg.dx;
  PetscCall(AddLattice(particles, domain, spec, &res->particles));
  PetscCall(Migrate(particles, domain, nullptr));
  Neighbourhood nb;
  PetscCall(nb.Rebuild(particles, domain));
  PetscCall(nb.UpdateFromSwarm(particles));
  const QuinticKernel kernel(dim, cfg.H());
  const PetscInt n = nb.NumOwned();
  const CellList &cells = nb.Cells();

  std::vector<Real> V(n), f(n), fh(n), gd(n * dim), gs(n * dim), unity(n), one(n, 1.0);
  PetscCall(ComputeVolumes(cells, kernel, V.data()));
  const Real *x = nb.Positions().data();
  Real k[3] = {0, 0, 0};
  for (int d = 0; d < dim; ++d) k[d] = 2 * M_PI / domain.Length(d);
  auto field = [&](const Real *xa, Real *grad) {
    Real s[3], c[3], val = 1;
    for (int d = 0; d < dim; ++d) {
      s[d] = std::sin(k[d] * (xa[d] - domain.Lower()[d]));
      c[d] = std::cos(k[d] * (xa[d] - domain.Lower()[d]));
      val *= s[d];
    }
    for (int d = 0; d < dim; ++d) {
      Real g = k[d] * c[d];
      for (int e = 0; e < dim; ++e)
        if (e != d) g *= s[e];
      grad[d] = g;
    }
    return val;
  };
  std::vector<Real> gex(n * dim);
  for (PetscInt a = 0; a < n; ++a) f[a] = field(x + dim * a, gex.data() + dim * a);
  std::vector<Real> Vs, fs, ones;
  PetscCall(nb.GhostedSorted(V.data(), Vs));
  PetscCall(nb.GhostedSorted(f.data(), fs));
  PetscCall(nb.GhostedSorted(one.data(), ones));
  PetscCall(Interpolate(cells, kernel, Vs.data(), ones.data(), unity.data()));
  PetscCall(Interpolate(cells, kernel, Vs.data(), fs.data(), fh.data()));
  PetscCall(GradientDifferenced(cells, kernel, Vs.data(), fs.data(), gd.data()));
  PetscCall(GradientSummed(cells, kernel, Vs.data(), fs.data(), gs.data()));

  Real loc[6] = {0, 0, 0, 0, 0, 0};  // unity, interp, grad_d, grad_s, -minV, maxV
  loc[4] = -1e300;
  loc[5] = -1e300;
  Real sumV = 0;
  for (PetscInt a = 0; a < n; ++a) {
    loc[0] = std::max(loc[0], std::fabs(unity[a] - 1.0));
    loc[1] = std::max(loc[1], std::fabs(fh[a] - f[a]));
    Real ed = 0, es = 0;
    for (int d = 0; d < dim; ++d) {
      ed += std::pow(gd[dim * a + d] - gex[dim * a + d], 2);
      es += std::pow(gs[dim * a + d] - gex[dim * a + d], 2);
    }
    loc[2] = std::max(loc[2], std::sqrt(ed));
    loc[3] = std::max(loc[3], std::sqrt(es));
    loc[4] = std::max(loc[4], -V[a]);
    loc[5] = std::max(loc[5], V[a]);
    sumV += V[a];
  }
  Real glob[6], gsumV;
  PetscCallMPI(MPI_Allreduce(loc, glob, 6, MPIU_REAL, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(&sumV, &gsumV, 1, MPIU_REAL, MPI_SUM, comm));
  Real kmax = 0;
  for (int d = 0; d < dim; ++d) kmax = std::max(kmax, k[d]);
  res->dx = cfg.dx;
  res->unity_error = glob[0];
  res->interp_error = glob[1];  // max |f| = 1
  res->grad_diff_error = glob[2] / kmax;
  res->grad_summed_error = glob[3] / kmax;
  res->volume_spread = (glob[5] + glob[4]) / (gsumV / res->particles);
  PetscFunctionReturn(0);
}

PetscErrorCode RunOperatorDemoCase(MPI_Comm comm, RunOutcome *) {
  PetscFunctionBeginUser;
  SphConfig cfg;
  cfg.dx = 1.0 / 32;
  PetscCall(SphConfigFromOptions(comm, &cfg));
  Domain domain;
  PetscCall(domain.SetFromOptions(comm, cfg.dim, cfg.Radius(), cfg.Skin(),
                                  1.0));  // 32 particles per metre by default
  OperatorDemoResult r;
  PetscCall(RunOperatorDemo(cfg, domain, &r));
  PetscCall(PetscPrintf(
      comm, "# operator demonstration: f = prod sin(2 pi x_d / L_d) on a periodic lattice\n"));
  PetscCall(PetscPrintf(comm, "particles %lld -\n", r.particles));
  PetscCall(PetscPrintf(comm, "dx %.6e m\n", (double)r.dx));
  PetscCall(PetscPrintf(comm, "partition_of_unity_error %.3e -\n", (double)r.unity_error));
  PetscCall(PetscPrintf(comm, "volume_spread %.3e -\n", (double)r.volume_spread));
  PetscCall(PetscPrintf(comm, "interpolation_error %.6e -\n", (double)r.interp_error));
  PetscCall(PetscPrintf(comm, "gradient_differenced_error %.6e -\n", (double)r.grad_diff_error));
  PetscCall(PetscPrintf(comm, "gradient_summed_error %.6e -\n", (double)r.grad_summed_error));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
