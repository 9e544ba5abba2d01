// SPDX-License-Identifier: BSD-2-Clause
// Ghost (halo) completeness: after Migrate + Neighbourhood::Rebuild/Update, every owned
// particle's neighbour list (ids within the radius, with their distances) equals a serial
// brute-force search that every rank does redundantly over all particles (gathered with
// MPI_Allgatherv), with every periodic image. Perturbed lattices, reproducible by id, plus
// particles placed exactly on and next to every rank corner and the domain's upper corner;
// periodic, mixed periodic/closed/open and thin periodic boxes (two images within R); 2D
// and 3D; several process grids (2x2x2 on 8 ranks). Then again after every particle moved
// within the halo skin and the ghosts were refreshed without a rebuild.
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "check.hpp"
#include "impactsph/domain/domain.hpp"
#include "impactsph/neighbour/neighbourhood.hpp"
#include "impactsph/parallel/migrate.hpp"
#include "particle_fixture.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

constexpr BoundaryKind P = BoundaryKind::Periodic, C = BoundaryKind::Closed, O = BoundaryKind::Open;

struct Case {
  std::string name;
  int dim;
  Real lower[3], upper[3];
  BoundaryKind bc[3];
  Real dx;  // lattice spacing, h = dx
  int cells_per_radius;
  int grid8[3];  // a second process grid used on 8 ranks (besides 2x2x2 / 4x2)
};

// Keeps a coordinate inside the box on non-periodic axes (closed: [lo, hi]; open: [lo, hi)).
Real Clamp(const Case &c, int d, Real x) {
  if (c.bc[d] == P) return x;
  if (x < c.lower[d]) return c.lower[d];
  if (c.bc[d] == C) return std::min(x, c.upper[d]);
  return x >= c.upper[d] ? std::nextafter(c.upper[d], c.lower[d]) : x;
}

// The particle set: a lattice perturbed by up to 0.3 dx per axis (every 5th id unperturbed,
// so some sit exactly on x = lower + i dx), then 3^dim points at and 1e-10 dx around each
// rank's lower corner and the domain's upper corner. Same on every rank.
void MakeParticles(const Case &c, const Domain &domain, int nranks, std::vector<GlobalId> &ids,
                   std::vector<Real> &x) {
  const int dim = c.dim;
  int n[3] = {1, 1, 1};
  for (int d = 0; d < dim; ++d) n[d] = (int)std::lround((c.upper[d] - c.lower[d]) / c.dx);
  GlobalId id = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i, ++id) {
        const int idx[3] = {i, j, k};
        ids.push_back(id);
        for (int d = 0; d < dim; ++d) {
          const Real jitter = id % 5 == 0 ? 0.0 : 0.3 * c.dx * impactsph_test::Symmetric(id, d);
          x.push_back(Clamp(c, d, c.lower[d] + idx[d] * c.dx + jitter));
        }
      }
  std::vector<std::vector<Real>> corners;
  for (int r = 0; r < nranks; ++r) {
    Real lo[3], hi[3];
    domain.RankBox(r, lo, hi);
    corners.emplace_back(lo, lo + dim);
  }
  corners.emplace_back(c.upper, c.upper + dim);
  const Real eps = 1e-10 * c.dx;
  const int nn = dim == 3 ? 27 : 9;
  for (const auto &corner : corners)
    for (int m = 0; m < nn; ++m) {
      ids.push_back(id++);
      int code = m;
      for (int d = 0; d < dim; ++d, code /= 3)
        x.push_back(Clamp(c, d, corner[d] + (code % 3 - 1) * eps));
    }
}

struct Pair {
  GlobalId id;
  Real r2;
  bool operator<(const Pair &o) const { return id < o.id || (id == o.id && r2 < o.r2); }
};

struct Stats {
  long long owned = 0, pairs = 0, mismatched_lists = 0, borderline = 0, ghosts = 0, bad_ghosts = 0,
            dup_ghosts = 0, mismatched_moved = 0;
  double max_dr = 0;
};

PetscErrorCode RunCase(const Case &c, const int grid[3], Stats *st) {
  PetscFunctionBeginUser;
  MPI_Comm comm = PETSC_COMM_WORLD;
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  const int dim = c.dim;
  const Real h = c.dx, R = 3 * h;
  PetscCall(impactsph_test::SetProcessGrid(dim, grid));
  Domain domain;
  PetscCall(domain.Setup(comm, dim, c.lower, c.upper, c.bc, R, 0.5 * h, c.cells_per_radius));
  const int decide[3] = {0, 0, 0};
  PetscCall(impactsph_test::SetProcessGrid(dim, decide));
  std::vector<GlobalId> ids;
  std::vector<Real> x;
  MakeParticles(c, domain, size, ids, x);
  const GlobalId N = (GlobalId)ids.size();

  Particles particles;
  PetscCall(particles.Create(comm, dim));
  PetscCall(particles.FinalizeFields());
  if (rank == 0)
    PetscCall(
        impactsph_test::AppendParticles(particles, ids, x, std::vector<Real>(ids.size(), 1.0)));
  PetscCall(Migrate(particles, domain, nullptr));  // distributes from rank 0 and wraps

  char what[256];
  const char *tag = c.name.c_str();
  impactsph_test::GatheredParticles all;
  PetscCall(impactsph_test::AllGatherParticles(particles, &all));
  bool ids_ok = (GlobalId)all.id.size() == N;
  for (GlobalId i = 0; ids_ok && i < N; ++i) ids_ok = all.id[i] == i;
  std::snprintf(what, sizeof what,
                "%s grid %dx%dx%d: after Migrate every id 0..%lld owned exactly once", tag,
                domain.ProcGrid(0), domain.ProcGrid(1), domain.ProcGrid(2), (long long)N - 1);
  CheckTrue(what, ids_ok);
  if (!ids_ok) PetscFunctionReturn(0);
  bool owner_ok = true, inside_ok = true;
  for (GlobalId i = 0; i < N; ++i) {
    const Real *xi = &all.x[(size_t)dim * i];
    owner_ok = owner_ok && domain.OwnerRank(xi) == all.owner[i];
    for (int d = 0; d < dim; ++d) {
      const bool in =
          xi[d] >= c.lower[d] && (c.bc[d] == C ? xi[d] <= c.upper[d] : xi[d] < c.upper[d]);
      if (!in && rank == 0)
        std::printf("# %s: particle id %lld axis %d at %.17g outside [%.17g, %.17g)\n", tag,
                    (long long)i, d, (double)xi[d], (double)c.lower[d], (double)c.upper[d]);
      inside_ok = inside_ok && in;
    }
  }
  std::snprintf(what, sizeof what, "%s: each particle is on the rank Domain::OwnerRank names", tag);
  CheckTrue(what, owner_ok);
  std::snprintf(what, sizeof what,
                "%s: every position inside the box (periodic axes wrapped to [lower, upper))", tag);
  CheckTrue(what, inside_ok);

  Neighbourhood nb;
  PetscCall(nb.Rebuild(particles, domain));
  PetscCall(nb.UpdateFromSwarm(particles));
  const CellList &cells = nb.Cells();
  const std::vector<Real> &lx = nb.Positions();
  const std::vector<GlobalId> &lid = nb.Ids();
  const PetscInt nown = nb.NumOwned();

  // Ghosts: an exact periodic image (shift in {-1, 0, 1} L per periodic axis, none on the
  // others) of the particle's owned position, never twice with the same shift on one rank.
  Real L[3] = {0, 0, 0};
  for (int d = 0; d < dim; ++d) L[d] = c.upper[d] - c.lower[d];
  std::set<std::pair<GlobalId, int>> seen;
  for (PetscInt g = nown; g < nb.NumTotal(); ++g) {
    ++st->ghosts;
    const GlobalId gid = lid[g];
    if (gid < 0 || gid >= N) {
      ++st->bad_ghosts;
      continue;
    }
    int code = 0, mult = 1;
    bool ok = true;
    for (int d = 0; d < dim; ++d, mult *= 3) {
      const Real delta = lx[(size_t)dim * g + d] - all.x[(size_t)dim * gid + d];
      const long s = c.bc[d] == P ? std::lround(delta / L[d]) : 0;
      ok = ok && std::labs(s) <= 1 && std::fabs(delta - s * L[d]) <= 1e-12;
      code += (int)(s + 1) * mult;
    }
    if (!ok) ++st->bad_ghosts;
    if (!seen.insert({gid, code}).second) ++st->dup_ghosts;
  }

  // Neighbour lists against the brute force over gx (all positions, by id): every owned
  // particle's (id, r^2) multiset must be the same.
  NeighbourList nl;
  std::vector<Pair> lib, ref;
  auto compare = [&](const std::vector<Real> &gx, Real radius, long long *mismatched) {
    const Real R2 = radius * radius, cull = radius * (1 + 1e-9);
    const std::vector<Real> &px = nb.Positions();
    for (PetscInt a : cells.OwnedSlots()) {
      const PetscInt la = cells.Order()[a];
      const Real *xa = &px[(size_t)dim * la];
      cells.Neighbours(a, radius, nl);
      lib.clear();
      ref.clear();
      for (PetscInt j = 0; j < nl.n; ++j) lib.push_back({lid[cells.Order()[nl.b[j]]], nl.r2[j]});
      for (GlobalId b = 0; b < N; ++b) {
        const Real *xb = &gx[(size_t)dim * b];
        // candidate shifts per axis
        int ns[3] = {1, 1, 1}, sh[3][3] = {{0}};
        bool any = true;
        for (int d = 0; d < 3 && any; ++d) {
          ns[d] = 0;
          if (d >= dim) {
            sh[d][ns[d]++] = 0;
            continue;
          }
          for (int s = -1; s <= 1; ++s) {
            if (s != 0 && c.bc[d] != P) continue;
            const Real img = s ? xb[d] + s * (c.upper[d] - c.lower[d]) : xb[d];
            if (std::fabs(xa[d] - img) < cull) sh[d][ns[d]++] = s;
          }
          any = ns[d] > 0;
        }
        if (!any) continue;
        for (int iz = 0; iz < ns[2]; ++iz)
          for (int iy = 0; iy < ns[1]; ++iy)
            for (int ix = 0; ix < ns[0]; ++ix) {
              const int s[3] = {sh[0][ix], sh[1][iy], sh[2][iz]};
              Real dd[3] = {0, 0, 0};
              for (int d = 0; d < dim; ++d) {
                const Real img = s[d] ? xb[d] + s[d] * (c.upper[d] - c.lower[d]) : xb[d];
                dd[d] = xa[d] - img;
              }
              const Real r2 = dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2];
              if (r2 < R2) ref.push_back({b, r2});
            }
      }
      // Pairs at |r - radius| ~ round-off (unperturbed lattice nodes 3 dx apart) are compared
      // like the others: library and test compute r^2 with the same expression and the same
      // FP flags (no fma contraction, tests/CMakeLists.txt), so they round identically.
      auto borderline = [&](const Pair &p) { return std::fabs(p.r2 - R2) <= 2e-12 * R2; };
      st->borderline += std::count_if(ref.begin(), ref.end(), borderline);
      std::sort(lib.begin(), lib.end());
      std::sort(ref.begin(), ref.end());
      bool same = lib.size() == ref.size();
      for (size_t j = 0; same && j < lib.size(); ++j) {
        same = lib[j].id == ref[j].id;
        st->max_dr = std::max(st->max_dr, std::fabs(std::sqrt(lib[j].r2) - std::sqrt(ref[j].r2)));
      }
      if (!same) {
        if (*mismatched < 3)
          std::printf(
              "[%d] %s: particle id %lld: library %zu neighbours, brute force %zu (radius %g)\n",
              rank, tag, (long long)lid[la], lib.size(), ref.size(), (double)radius);
        ++*mismatched;
      }
      st->pairs += (long long)lib.size();
    }
  };
  st->owned += nown;
  compare(all.x, R, &st->mismatched_lists);
  compare(all.x, 0.55 * R, &st->mismatched_lists);

  // Motion within a step: every particle moves by up to skin/2 per axis (so two particles
  // approach by at most the skin), the ghosts are refreshed by Neighbourhood::Update without
  // a halo rebuild; the lists must still be complete. Positions are not re-wrapped.
  std::vector<Real> moved = all.x;
  const Real amp = 0.5 * domain.Skin() * (1 - 1e-9);
  for (GlobalId b = 0; b < N; ++b)
    for (int d = 0; d < dim; ++d)
      moved[(size_t)dim * b + d] += amp * impactsph_test::Symmetric(b, 20 + d);
  std::vector<Real> xo((size_t)nown * dim);
  for (PetscInt i = 0; i < nown; ++i)
    for (int d = 0; d < dim; ++d) xo[(size_t)dim * i + d] = moved[(size_t)dim * lid[i] + d];
  PetscCall(nb.Update(xo.data()));
  compare(moved, R, &st->mismatched_moved);
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  MPI_Comm comm = PETSC_COMM_WORLD;
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  const std::vector<Case> cases = {
      {"3D periodic", 3, {-0.3, 0.1, 0.25}, {0.9, 1.3, 1.45}, {P, P, P}, 0.1, 2, {1, 4, 2}},
      {"3D periodic, 1 cell per R", 3, {0, 0, 0}, {1.2, 1.2, 1.2}, {P, P, P}, 0.1, 1, {2, 2, 2}},
      {"3D periodic x / closed y / open z",
       3,
       {0, -0.5, 0.2},
       {1.2, 0.5, 1.3},
       {P, C, O},
       0.1,
       3,
       {4, 2, 1}},
      {"3D thin periodic z (L_z = 0.4 < 2R)",
       3,
       {0, 0, 0},
       {1.2, 0.8, 0.4},
       {P, C, P},
       0.1,
       2,
       {4, 2, 1}},
      {"2D periodic, 1 cell per R",
       2,
       {0.05, -0.4, 0},
       {1.55, 0.8, 0},
       {P, P, C},
       0.1,
       1,
       {4, 2, 0}},
      {"2D open x / periodic y", 2, {0, 0, 0}, {1.2, 0.9, 0}, {O, P, C}, 0.1, 2, {2, 4, 0}},
      {"2D closed x / thin periodic y (L_y = 0.4)",
       2,
       {0, 0, 0},
       {1.5, 0.4, 0},
       {C, P, C},
       0.1,
       2,
       {8, 1, 0}},
  };
  // Process grids: PETSc's choice, and explicit ones (x fastest in the rank numbering).
  for (const Case &c : cases) {
    std::vector<std::vector<int>> grids = {{0, 0, 0}};
    if (size == 8) {
      grids.push_back(c.dim == 3 ? std::vector<int>{2, 2, 2} : std::vector<int>{4, 2, 0});
      const std::vector<int> extra(c.grid8, c.grid8 + 3);
      if (extra != grids.back()) grids.push_back(extra);
    }
    if (size == 2) {
      grids.push_back(c.dim == 3 ? std::vector<int>{1, 1, 2} : std::vector<int>{1, 2, 0});
      grids.push_back(c.dim == 3 ? std::vector<int>{2, 1, 1} : std::vector<int>{2, 1, 0});
    }
    for (const auto &gv : grids) {
      const int grid[3] = {gv[0], gv[1], gv[2]};
      const double t0 = MPI_Wtime();
      Stats st, gst;
      PetscCall(RunCase(c, grid, &st));
      long long loc[8] = {st.owned,  st.pairs,      st.mismatched_lists, st.borderline,
                          st.ghosts, st.bad_ghosts, st.dup_ghosts,       st.mismatched_moved},
                glob[8];
      PetscCallMPI(MPI_Allreduce(loc, glob, 8, MPI_LONG_LONG, MPI_SUM, comm));
      double gdr;
      PetscCallMPI(MPI_Allreduce(&st.max_dr, &gdr, 1, MPI_DOUBLE, MPI_MAX, comm));
      char what[256];
      std::snprintf(what, sizeof what, "%s grid %d,%d,%d", c.name.c_str(), grid[0], grid[1],
                    grid[2]);
      PetscCall(PetscPrintf(
          comm,
          "# %s: %lld owned particles, %lld neighbour pairs (R, 0.55R, R after the move), %lld "
          "ghosts, %lld "
          "pairs within round-off of the radius (compared too), max |dr| %.2e, %.2f s\n",
          what, glob[0], glob[1], glob[4], glob[3], gdr, MPI_Wtime() - t0));
      std::string w(what);
      CheckClose((w + ": owned particles with a wrong neighbour set (at R and 0.55R)").c_str(),
                 (double)glob[2], 0, 0);
      CheckClose(
          (w + ": same after moving up to skin/2 per axis and Update without Rebuild").c_str(),
          (double)glob[7], 0, 0);
      CheckClose((w + ": max |r_library - r_bruteforce| [m]").c_str(), gdr, 0, 1e-12);
      CheckClose((w + ": ghosts that are not an exact periodic image of their particle").c_str(),
                 (double)glob[5], 0, 0);
      CheckClose((w + ": ghosts duplicated (same id and shift) on one rank").c_str(),
                 (double)glob[6], 0, 0);
      CheckTrue((w + ": neighbour pairs were compared").c_str(), glob[1] > 0 && glob[0] > 0);
    }
  }
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
