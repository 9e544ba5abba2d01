// SPDX-License-Identifier: BSD-2-Clause
// Determinism over process counts: volumes (eq. 3), interpolation (1a) and both gradients
// on a perturbed lattice (seeded by id) are bitwise equal, particle by particle, to the
// same computation done serially in the same program (rank 0, its own Domain on
// PETSC_COMM_SELF). Also after moving the particles within the skin and refreshing the
// ghosts without a rebuild (Neighbourhood::Update). Several process grids, 2D and 3D.
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "check.hpp"
#include "impactsph/domain/domain.hpp"
#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/neighbourhood.hpp"
#include "impactsph/operators/sums.hpp"
#include "impactsph/parallel/migrate.hpp"
#include "particle_fixture.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

constexpr BoundaryKind P = BoundaryKind::Periodic, C = BoundaryKind::Closed;

struct Case {
  std::string name;
  int dim;
  Real lower[3], upper[3];
  BoundaryKind bc[3];
  Real dx;  // = h
};

// Values per particle, in this order: V, f_h, grad_diff (dim), grad_summed (dim), V after
// the in-skin move.
int RecordSize(int dim) { return 3 + 2 * dim; }

PetscErrorCode Compute(MPI_Comm comm, const Case &c, const int grid[3],
                       std::vector<GlobalId> *ids_out, std::vector<Real> *rec_out, int *grid_out) {
  PetscFunctionBeginUser;
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  const int dim = c.dim;
  const Real h = c.dx;
  PetscCall(impactsph_test::SetProcessGrid(dim, grid));
  Domain dom;
  PetscCall(dom.Setup(comm, dim, c.lower, c.upper, c.bc, 3 * h, 0.5 * h));
  const int decide[3] = {0, 0, 0};
  PetscCall(impactsph_test::SetProcessGrid(dim, decide));
  for (int d = 0; d < 3; ++d) grid_out[d] = dom.ProcGrid(d);

  Particles particles;
  PetscCall(particles.Create(comm, dim));
  PetscCall(particles.FinalizeFields());
  if (rank == 0) {
    int n[3] = {1, 1, 1};
    for (int d = 0; d < dim; ++d) n[d] = (int)std::lround((c.upper[d] - c.lower[d]) / c.dx);
    const GlobalId N = (GlobalId)n[0] * n[1] * n[2];
    std::vector<GlobalId> ids(N);
    std::vector<Real> x((size_t)N * dim), mass(N, 1.0);
    for (GlobalId id = 0; id < N; ++id) {
      const GlobalId idx[3] = {id % n[0], (id / n[0]) % n[1], id / ((GlobalId)n[0] * n[1])};
      ids[id] = id;
      for (int d = 0; d < dim; ++d) {
        Real v =
            c.lower[d] + (idx[d] + 0.5) * c.dx + 0.25 * c.dx * impactsph_test::Symmetric(id, d);
        if (c.bc[d] == C) v = std::min(std::max(v, c.lower[d]), c.upper[d]);
        x[(size_t)dim * id + d] = v;  // periodic axes: wrapped by Migrate
      }
    }
    PetscCall(impactsph_test::AppendParticles(particles, ids, x, mass));
  }
  PetscCall(Migrate(particles, dom, nullptr));

  Neighbourhood nb;
  PetscCall(nb.Rebuild(particles, dom));
  PetscCall(nb.UpdateFromSwarm(particles));
  const QuinticKernel kernel(dim, h);
  const PetscInt n = nb.NumOwned();
  const std::vector<Real> xo(nb.Positions().begin(), nb.Positions().begin() + (size_t)n * dim);
  std::vector<Real> V(n), f(n), fh(n), gd((size_t)n * dim), gs((size_t)n * dim), V2(n);
  PetscCall(ComputeVolumes(nb.Cells(), kernel, V.data()));
  for (PetscInt a = 0; a < n; ++a) {
    const Real *xa = &xo[(size_t)dim * a];
    Real v = 0.1 * xa[1];
    Real p = std::sin(2 * M_PI * xa[0] / (c.upper[0] - c.lower[0])) *
             std::cos(2 * M_PI * xa[1] / (c.upper[1] - c.lower[1]));
    if (dim == 3) p *= std::cos(2 * M_PI * xa[2] / (c.upper[2] - c.lower[2]));
    f[a] = p + v;
  }
  std::vector<Real> Vs, fs;
  PetscCall(nb.GhostedSorted(V.data(), Vs));
  PetscCall(nb.GhostedSorted(f.data(), fs));
  PetscCall(Interpolate(nb.Cells(), kernel, Vs.data(), fs.data(), fh.data()));
  PetscCall(GradientDifferenced(nb.Cells(), kernel, Vs.data(), fs.data(), gd.data()));
  PetscCall(GradientSummed(nb.Cells(), kernel, Vs.data(), fs.data(), gs.data()));

  // Move each particle by up to 0.2 h per axis (within the 0.5 h skin, closed axes kept
  // inside), refresh the ghosts and the cell list without a halo rebuild, recompute V.
  std::vector<Real> xm = xo;
  const std::vector<GlobalId> idv(nb.Ids().begin(), nb.Ids().begin() + n);
  for (PetscInt a = 0; a < n; ++a)
    for (int d = 0; d < dim; ++d) {
      Real v = xm[(size_t)dim * a + d] + 0.2 * h * impactsph_test::Symmetric(idv[a], 10 + d);
      if (c.bc[d] == C) v = std::min(std::max(v, c.lower[d]), c.upper[d]);
      xm[(size_t)dim * a + d] = v;
    }
  PetscCall(nb.Update(xm.data()));
  PetscCall(ComputeVolumes(nb.Cells(), kernel, V2.data()));

  // Gather (id, record) to rank 0 of comm.
  const int rs = RecordSize(dim);
  std::vector<Real> rec((size_t)n * rs);
  for (PetscInt a = 0; a < n; ++a) {
    Real *r = &rec[(size_t)rs * a];
    r[0] = V[a];
    r[1] = fh[a];
    for (int d = 0; d < dim; ++d) {
      r[2 + d] = gd[(size_t)dim * a + d];
      r[2 + dim + d] = gs[(size_t)dim * a + d];
    }
    r[2 + 2 * dim] = V2[a];
  }
  int ln = (int)n;
  std::vector<int> counts(size), displs(size + 1, 0), rcounts(size), rdispls(size);
  PetscCallMPI(MPI_Gather(&ln, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm));
  for (int r = 0; r < size; ++r) {
    displs[r + 1] = displs[r] + counts[r];
    rcounts[r] = counts[r] * rs;
    rdispls[r] = displs[r] * rs;
  }
  std::vector<GlobalId> gid(rank == 0 ? displs[size] : 0);
  std::vector<Real> grec(rank == 0 ? (size_t)displs[size] * rs : 0);
  PetscCallMPI(MPI_Gatherv(idv.data(), ln, MPI_INT64_T, gid.data(), counts.data(), displs.data(),
                           MPI_INT64_T, 0, comm));
  PetscCallMPI(MPI_Gatherv(rec.data(), ln * rs, MPI_DOUBLE, grec.data(), rcounts.data(),
                           rdispls.data(), MPI_DOUBLE, 0, comm));
  if (rank == 0) {  // sorted by id
    std::vector<int> perm(gid.size());
    for (size_t k = 0; k < perm.size(); ++k) perm[k] = (int)k;
    std::sort(perm.begin(), perm.end(), [&](int a, int b) { return gid[a] < gid[b]; });
    ids_out->resize(gid.size());
    rec_out->resize(grec.size());
    for (size_t k = 0; k < perm.size(); ++k) {
      (*ids_out)[k] = gid[perm[k]];
      std::copy(&grec[(size_t)rs * perm[k]], &grec[(size_t)rs * perm[k]] + rs,
                &(*rec_out)[(size_t)rs * k]);
    }
  }
  PetscFunctionReturn(0);
}

// FNV-1a over the bytes: a printed fingerprint, the same on every process count.
unsigned long long Fingerprint(const std::vector<Real> &v) {
  unsigned long long hsh = 1469598103934665603ull;
  const unsigned char *p = reinterpret_cast<const unsigned char *>(v.data());
  for (size_t i = 0; i < v.size() * sizeof(Real); ++i) hsh = (hsh ^ p[i]) * 1099511628211ull;
  return hsh;
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  MPI_Comm comm = PETSC_COMM_WORLD;
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  const std::vector<Case> cases = {
      {"3D periodic x, z / closed y", 3, {0, 0, 0}, {1.2, 1.0, 1.2}, {P, C, P}, 0.1},
      {"2D periodic", 2, {-0.25, 0.5, 0}, {1.25, 1.5, 0}, {P, P, C}, 0.05},
  };
  for (const Case &c : cases) {
    const double t0 = MPI_Wtime();
    const int dim = c.dim, rs = RecordSize(dim);
    std::vector<std::vector<int>> grids = {{0, 0, 0}};
    if (size == 8) {
      grids.push_back(dim == 3 ? std::vector<int>{2, 2, 2} : std::vector<int>{4, 2, 0});
      grids.push_back(dim == 3 ? std::vector<int>{1, 2, 4} : std::vector<int>{2, 4, 0});
    }
    if (size == 2)
      grids.push_back(dim == 3 ? std::vector<int>{2, 1, 1} : std::vector<int>{1, 2, 0});
    std::vector<std::vector<GlobalId>> pids(grids.size());
    std::vector<std::vector<Real>> precs(grids.size());
    std::vector<std::vector<int>> used(grids.size(), std::vector<int>(3));
    for (size_t g = 0; g < grids.size(); ++g) {
      const int grid[3] = {grids[g][0], grids[g][1], grids[g][2]};
      PetscCall(Compute(comm, c, grid, &pids[g], &precs[g], used[g].data()));
    }
    // Serial reference on rank 0, with the process-grid options cleared.
    if (rank == 0) {
      std::vector<GlobalId> sid;
      std::vector<Real> srec;
      int sgrid[3];
      const int decide[3] = {0, 0, 0};
      PetscCall(Compute(PETSC_COMM_SELF, c, decide, &sid, &srec, sgrid));
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "# %s: %zu particles, serial fingerprint %016llx\n",
                            c.name.c_str(), sid.size(), Fingerprint(srec)));
      for (size_t g = 0; g < grids.size(); ++g) {
        long long differ = 0;
        double maxdiff = 0;
        const bool same_ids = pids[g] == sid;
        if (same_ids)
          for (size_t k = 0; k < sid.size(); ++k)
            for (int q = 0; q < rs; ++q) {
              const Real a = precs[g][(size_t)rs * k + q], b = srec[(size_t)rs * k + q];
              if (std::memcmp(&a, &b, sizeof(Real)) != 0) ++differ;
              maxdiff = std::max(maxdiff, (double)std::fabs(a - b));
            }
        char what[256];
        std::snprintf(what, sizeof what, "%s, %d ranks, grid %dx%dx%d: same particle ids as serial",
                      c.name.c_str(), (int)size, used[g][0], used[g][1], used[g][2]);
        CheckTrue(what, same_ids && !sid.empty());
        std::snprintf(what, sizeof what,
                      "%s, %d ranks, grid %dx%dx%d: number of values (V, f_h, grad diff, grad "
                      "summed, V after "
                      "move) differing bitwise from serial (fingerprint %016llx, max |diff| %.1e)",
                      c.name.c_str(), (int)size, used[g][0], used[g][1], used[g][2],
                      Fingerprint(precs[g]), maxdiff);
        CheckClose(what, (double)differ, 0, 0);
      }
      // The values are not trivial: volumes near dx^dim, a gradient of order one.
      double vmin = 1e300, vmax = 0, gmax = 0;
      for (size_t k = 0; k < sid.size(); ++k) {
        vmin = std::min(vmin, (double)srec[(size_t)rs * k]);
        vmax = std::max(vmax, (double)srec[(size_t)rs * k]);
        for (int d = 0; d < dim; ++d)
          gmax = std::max(gmax, (double)std::fabs(srec[(size_t)rs * k + 2 + d]));
      }
      const double vlat = std::pow(c.dx, dim);
      PetscCall(PetscPrintf(PETSC_COMM_SELF,
                            "# %s: V / dx^dim in [%.4f, %.4f], max |grad f| %.3f, %.2f s\n",
                            c.name.c_str(), vmin / vlat, vmax / vlat, gmax, MPI_Wtime() - t0));
      char what[256];
      std::snprintf(what, sizeof what,
                    "%s: perturbed lattice gives non-uniform volumes near dx^dim", c.name.c_str());
      CheckTrue(what, vmin > 0.5 * vlat && vmax < 2 * vlat && vmax - vmin > 0.01 * vlat);
    }
  }
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
