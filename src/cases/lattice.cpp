// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/cases/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace impactsph {

PetscErrorCode AddLattice(Particles &particles, const Domain &domain, const LatticeSpec &spec,
                          long long *count) {
  PetscFunctionBeginUser;
  const int dim = domain.Dim();
  PetscCheck(spec.dx > 0, particles.Comm(), PETSC_ERR_ARG_OUTOFRANGE,
             "lattice spacing must be > 0 m, got %g", (double)spec.dx);
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(particles.Comm(), &rank));
  long long n[3] = {1, 1, 1};
  for (int d = 0; d < dim; ++d) {
    n[d] = (long long)std::llround((spec.upper[d] - spec.lower[d]) / spec.dx);
    PetscCheck(n[d] >= 1, particles.Comm(), PETSC_ERR_ARG_OUTOFRANGE,
               "lattice region on axis %d holds no point", d);
  }
  Real lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  domain.RankBox(rank, lo, hi);
  // Index range that can fall in this rank's box (one point of margin), checked exactly below.
  long long i0[3] = {0, 0, 0}, i1[3] = {1, 1, 1};
  for (int d = 0; d < dim; ++d) {
    i0[d] =
        std::max<long long>(0, (long long)std::floor((lo[d] - spec.lower[d]) / spec.dx - 0.5) - 1);
    i1[d] = std::min<long long>(n[d],
                                (long long)std::ceil((hi[d] - spec.lower[d]) / spec.dx - 0.5) + 2);
  }
  std::vector<Real> xs;
  std::vector<GlobalId> ids;
  for (long long k = i0[2]; k < i1[2]; ++k)
    for (long long j = i0[1]; j < i1[1]; ++j)
      for (long long i = i0[0]; i < i1[0]; ++i) {
        const long long idx[3] = {i, j, k};
        Real x[3] = {0, 0, 0};
        for (int d = 0; d < dim; ++d) x[d] = spec.lower[d] + (idx[d] + 0.5) * spec.dx;
        if (domain.OwnerRank(x) != rank) continue;
        for (int d = 0; d < dim; ++d) xs.push_back(x[d]);
        ids.push_back(spec.first_id + i + n[0] * (j + n[1] * k));
      }
  PetscInt nold;
  const PetscInt nadd = (PetscInt)ids.size();
  PetscCall(particles.AppendZeroed(nadd, &nold));  // zone = interior, extra fields zero
  CoreFields f;
  PetscCall(particles.GetCoreFields(&f));
  const Real vol = std::pow(spec.dx, dim);
  for (PetscInt q = 0; q < nadd; ++q) {
    const PetscInt a = nold + q;
    for (int d = 0; d < dim; ++d) {
      f.x[dim * a + d] = xs[dim * q + d];
      f.u[dim * a + d] = 0;
    }
    f.m[a] = spec.density * vol;
    f.V[a] = vol;
    f.rho[a] = spec.density;
    f.p[a] = 0;
    f.phase[a] = spec.phase;
    f.id[a] = ids[q];
  }
  PetscCall(particles.RestoreCoreFields(&f));
  const long long total = n[0] * n[1] * n[2];
  particles.SetNextId(std::max<GlobalId>(particles.NextId(), spec.first_id + total));
  if (count) *count = total;
  PetscFunctionReturn(0);
}

}  // namespace impactsph
