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

namespace {

// The regular lattice of spacing cfg.dx filling the periodic domain, on its owners; count its
// particles. Collective.
PetscErrorCode DemoLattice(const SphConfig &cfg, const Domain &domain, Particles &particles,
                           long long *count) {
  PetscFunctionBeginUser;
  MPI_Comm comm = domain.Comm();
  const int dim = domain.Dim();
  for (int d = 0; d < dim; ++d)
    PetscCheck(domain.Periodic(d), comm, PETSC_ERR_ARG_WRONG,
               "the operator demonstration needs -domain_bc periodic on every axis");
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
  PetscCall(AddLattice(particles, domain, spec, count));
  PetscCall(Migrate(particles, domain, nullptr));
  PetscFunctionReturn(0);
}

// The test field f = prod_d sin(k_d (x_d - lower_d)), k_d = 2 pi / L_d: one period per axis.
struct SineProduct {
  int dim;
  const Real *lower;
  Real k[3] = {0, 0, 0};
  explicit SineProduct(const Domain &domain) : dim(domain.Dim()), lower(domain.Lower()) {
    for (int d = 0; d < dim; ++d) k[d] = 2 * M_PI / domain.Length(d);
  }
  // f(xa), and its exact gradient into grad.
  Real operator()(const Real *xa, Real *grad) const {
    Real s[3], c[3], val = 1;
    for (int d = 0; d < dim; ++d) {
      s[d] = std::sin(k[d] * (xa[d] - lower[d]));
      c[d] = std::cos(k[d] * (xa[d] - lower[d]));
      val *= s[d];
    }
    for (int d = 0; d < dim; ++d) {
      Real g = k[d] * c[d];
      for (int e = 0; e < dim; ++e)
        if (e != d) g *= s[e];
      grad[d] = g;
    }
    return val;
  }
  Real KMax() const {
    Real kmax = 0;
    for (int d = 0; d < dim; ++d) kmax = std::max(kmax, k[d]);
    return kmax;
  }
};

// On the owned particles: f and its exact gradient gex; the volumes V (3), the partition of
// unity, the interpolant fh (1a), the differenced and the summed (1b) gradients gd, gs.
struct DemoFields {
  std::vector<Real> f, gex, V, unity, fh, gd, gs;
};

PetscErrorCode ApplyOperators(Neighbourhood &nb, const QuinticKernel &kernel,
                              const SineProduct &field, DemoFields *o) {
  PetscFunctionBeginUser;
  const int dim = field.dim;
  const PetscInt n = nb.NumOwned();
  const CellList &cells = nb.Cells();
  o->V.resize(n);
  o->f.resize(n);
  o->fh.resize(n);
  o->gd.resize(n * dim);
  o->gs.resize(n * dim);
  o->unity.resize(n);
  o->gex.resize(n * dim);
  std::vector<Real> one(n, 1.0);
  PetscCall(ComputeVolumes(cells, kernel, o->V.data()));
  const Real *x = nb.Positions().data();
  for (PetscInt a = 0; a < n; ++a) o->f[a] = field(x + dim * a, o->gex.data() + dim * a);
  std::vector<Real> Vs, fs, ones;
  PetscCall(nb.GhostedSorted(o->V.data(), Vs));
  PetscCall(nb.GhostedSorted(o->f.data(), fs));
  PetscCall(nb.GhostedSorted(one.data(), ones));
  PetscCall(Interpolate(cells, kernel, Vs.data(), ones.data(), o->unity.data()));
  PetscCall(Interpolate(cells, kernel, Vs.data(), fs.data(), o->fh.data()));
  PetscCall(GradientDifferenced(cells, kernel, Vs.data(), fs.data(), o->gd.data()));
  PetscCall(GradientSummed(cells, kernel, Vs.data(), fs.data(), o->gs.data()));
  PetscFunctionReturn(0);
}

// The errors' maxima over all ranks (the gradient errors relative to max |grad f| = kmax), the
// spread of the volumes.
PetscErrorCode ReduceErrors(MPI_Comm comm, int dim, const DemoFields &o, Real kmax,
                            OperatorDemoResult *res) {
  PetscFunctionBeginUser;
  Real loc[6] = {0, 0, 0, 0, 0, 0};  // unity, interp, grad_d, grad_s, -minV, maxV
  loc[4] = -1e300;
  loc[5] = -1e300;
  Real sumV = 0;
  const PetscInt n = (PetscInt)o.V.size();
  for (PetscInt a = 0; a < n; ++a) {
    loc[0] = std::max(loc[0], std::fabs(o.unity[a] - 1.0));
    loc[1] = std::max(loc[1], std::fabs(o.fh[a] - o.f[a]));
    Real ed = 0, es = 0;
    for (int d = 0; d < dim; ++d) {
      ed += std::pow(o.gd[dim * a + d] - o.gex[dim * a + d], 2);
      es += std::pow(o.gs[dim * a + d] - o.gex[dim * a + d], 2);
    }
    loc[2] = std::max(loc[2], std::sqrt(ed));
    loc[3] = std::max(loc[3], std::sqrt(es));
    loc[4] = std::max(loc[4], -o.V[a]);
    loc[5] = std::max(loc[5], o.V[a]);
    sumV += o.V[a];
  }
  Real glob[6], gsumV;
  PetscCallMPI(MPI_Allreduce(loc, glob, 6, MPIU_REAL, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(&sumV, &gsumV, 1, MPIU_REAL, MPI_SUM, comm));
  res->unity_error = glob[0];
  res->interp_error = glob[1];  // max |f| = 1
  res->grad_diff_error = glob[2] / kmax;
  res->grad_summed_error = glob[3] / kmax;
  res->volume_spread = (glob[5] + glob[4]) / (gsumV / res->particles);
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RunOperatorDemo(const SphConfig &cfg, const Domain &domain,
                               OperatorDemoResult *res) {
  PetscFunctionBeginUser;
  Particles particles;
  PetscCall(DemoLattice(cfg, domain, particles, &res->particles));
  Neighbourhood nb;
  PetscCall(nb.Rebuild(particles, domain));
  PetscCall(nb.UpdateFromSwarm(particles));
  const QuinticKernel kernel(domain.Dim(), cfg.H());
  const SineProduct field(domain);
  DemoFields fields;
  PetscCall(ApplyOperators(nb, kernel, field, &fields));
  res->dx = cfg.dx;
  PetscCall(ReduceErrors(domain.Comm(), domain.Dim(), fields, field.KMax(), res));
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
