// SPDX-License-Identifier: BSD-2-Clause
// Load balance of the process grid (src/parallel/balance.cpp): the cuts of one axis on
// weights worked out by hand and on random weights (every range within the heaviest cell of
// an even share), the minimum width, Domain::SetCellStarts (its checks, the owners it
// implies), the cuts through a checkpoint section, and LoadBalance::Apply on particles crowded into
// one end of the box and a weighted cluster: after the migration each rank owns an even share of
// the weight, within what the cells allow.
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "check.hpp"
#include "impactsph/domain/domain.hpp"
#include "impactsph/parallel/balance.hpp"
#include "impactsph/parallel/migrate.hpp"
#include "particle_fixture.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

bool Same(const std::vector<int> &a, const std::vector<int> &b) { return a == b; }

std::string Str(const std::vector<int> &v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
  return s;
}

void CheckCuts(const char *what, const std::vector<int> &got, const std::vector<int> &want) {
  const std::string text =
      std::string(what) + ": cuts " + Str(got) + " (expected " + Str(want) + ")";
  CheckTrue(text.c_str(), Same(got, want));
}

void TestCuts() {
  CheckCuts("12 even cells on 3", BalancedCuts(std::vector<double>(12, 1.0), 3, 1), {0, 4, 8, 12});
  // total 28, half 14 = the weight of cells 0-4 exactly
  CheckCuts("two heavy cells on 2", BalancedCuts({1, 1, 1, 1, 10, 10, 1, 1, 1, 1}, 2, 1),
            {0, 5, 10});
  // all weight in cell 0: the cuts go as far left as two cells per range allow
  CheckCuts("one heavy cell, min 2 cells", BalancedCuts({100, 0, 0, 0, 0, 0, 0, 0, 0, 0}, 3, 2),
            {0, 2, 4, 10});
  CheckCuts("no weight: even widths", BalancedCuts(std::vector<double>(10, 0.0), 3, 1),
            {0, 3, 6, 10});
  CheckCuts("1 range", BalancedCuts({3, 4, 5}, 1, 1), {0, 3});
  // 5 cells on 2 ranks cannot give 4 each: 2 each at least
  const std::vector<int> narrow = BalancedCuts({0, 0, 0, 0, 9}, 2, 4);
  CheckTrue("5 cells, 2 ranks, min 4 (as wide as the cells allow)",
            narrow.size() == 3 && narrow[1] >= 2 && narrow[1] <= 3);
  // random weights: every range within the heaviest cell of an even share (each cut is the
  // nearer boundary to its target), the same cuts for the same weights
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 40 + 7 * trial, P = 2 + trial % 7;
    std::vector<double> w(n);
    double total = 0, wmax = 0;
    for (int c = 0; c < n; ++c) {
      w[c] =
          std::floor(50 * (1 + impactsph_test::Symmetric((std::uint64_t)c, (std::uint64_t)trial)));
      if (c % 11 == 3) w[c] *= 20;  // clusters
      total += w[c];
      wmax = std::max(wmax, w[c]);
    }
    const std::vector<int> s = BalancedCuts(w, P, 1);
    double worst = 0;
    bool increasing = s.size() == (size_t)P + 1 && s.front() == 0 && s.back() == n;
    for (int k = 0; k < P && increasing; ++k) {
      increasing = s[k + 1] > s[k];
      double sum = 0;
      for (int c = s[k]; c < s[k + 1]; ++c) sum += w[c];
      worst = std::max(worst, std::fabs(sum - total / P));
    }
    char what[160];
    std::snprintf(what, sizeof what,
                  "random weights, %d cells on %d: increasing cuts, every range within the "
                  "heaviest cell (%.0f) of %.1f",
                  n, P, wmax, total / P);
    CheckTrue(what, increasing && worst <= wmax);
    CheckTrue("the same weights give the same cuts", Same(s, BalancedCuts(w, P, 1)));
  }
}

PetscErrorCode TestDomainAndApply() {
  PetscFunctionBeginUser;
  MPI_Comm comm = PETSC_COMM_WORLD;
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  const int grid[3] = {(int)size, 1, 1};  // every rank along x
  PetscCall(impactsph_test::SetProcessGrid(2, grid));
  const Real lower[3] = {0, 0, 0}, upper[3] = {4.0, 1.0, 0};
  const BoundaryKind bc[3] = {BoundaryKind::Closed, BoundaryKind::Periodic, BoundaryKind::Closed};
  const Real dx = 0.05;
  Domain dom;
  PetscCall(dom.Setup(comm, 2, lower, upper, bc, 3 * dx, 0.0, 2));  // cells of 1.5 dx: 53 x 13
  const int nc = dom.NumCells(0);
  // SetCellStarts: wrong sizes and orders are errors on every rank; a valid set moves owners
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  std::vector<int> short_of_end(size + 1);
  for (int i = 0; i <= size; ++i) short_of_end[i] = i;  // ends at size < NumCells
  const PetscErrorCode e1 = dom.SetCellStarts(0, short_of_end);
  const PetscErrorCode e2 = dom.SetCellStarts(0, std::vector<int>(size + 2, 0));
  std::vector<int> flat(size + 1, 0);
  flat.back() = nc;  // ranges 0 .. size-2 empty
  const PetscErrorCode e3 = size > 1 ? dom.SetCellStarts(0, flat) : 0;
  PetscCall(PetscPopErrorHandler());
  CheckTrue("SetCellStarts refuses starts that do not end at NumCells", e1 != 0);
  CheckTrue("SetCellStarts refuses the wrong number of starts", e2 != 0);
  if (size > 1) CheckTrue("SetCellStarts refuses empty ranges", e3 != 0);
  std::vector<int> starts(size + 1);
  for (int i = 0; i <= size; ++i)
    starts[i] = i == size ? nc : i;  // ranks 0 .. size-2 one cell wide
  PetscCall(dom.SetCellStarts(0, starts));
  bool owners = true;
  for (int c = 0; c < nc; ++c) {
    const Real x[2] = {(c + 0.5) * dom.CellSize(0), 0.5};
    const int want = c < size - 1 ? c : size - 1;
    owners = owners && dom.OwnerRank(x) == want;
  }
  CheckTrue("after SetCellStarts every cell's position is owned by its range's rank",
            owners && dom.CellStarts(0) == starts);
  // the cuts through a checkpoint section: restored on the same grid, refused on another
  StateSection saved;
  LoadBalance::SaveCuts(dom, &saved);
  std::vector<int> even(size + 1);
  for (int i = 0; i <= size; ++i) even[i] = (int)((long long)nc * i / size);
  PetscCall(dom.SetCellStarts(0, even));
  bool restored = false;
  PetscCall(LoadBalance::RestoreCuts(saved, dom, &restored));
  CheckTrue("SaveCuts then RestoreCuts gives the saved cuts back",
            restored && dom.CellStarts(0) == starts);
  StateSection other = saved;
  other.ints[0] += 1;  // another cell count along x
  PetscCall(dom.SetCellStarts(0, even));
  PetscCall(LoadBalance::RestoreCuts(other, dom, &restored));
  CheckTrue("RestoreCuts leaves the cuts of another grid alone",
            !restored && dom.CellStarts(0) == even);
  PetscCall(dom.SetCellStarts(0, starts));

  // Apply: a lattice of spacing dx, twice as dense in x < 1 (the crowd), with a cluster of
  // "implicit rows" in 3 < x < 3.5 of weight 1 + 4; rank 0 creates all particles.
  Particles particles;
  PetscCall(particles.Create(comm, 2));
  PetscCall(particles.FinalizeFields());
  std::vector<GlobalId> ids;
  std::vector<Real> x, m;
  if (rank == 0) {
    GlobalId id = 0;
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 80; ++i) {
        const Real px = (i + 0.5) * dx, py = (j + 0.5) * dx;
        for (int twice = 0; twice < (px < 1.0 ? 2 : 1); ++twice) {
          ids.push_back(id++);
          x.push_back(px + 0.25 * dx * twice);
          x.push_back(py);
          m.push_back(1.0);
        }
      }
  }
  PetscCall(impactsph_test::AppendParticles(particles, ids, x, m));
  const Real w_implicit = 4;
  // a particle's weight in round 0 (counts) and round 1 (the cluster's rows weigh 1 + 4)
  auto weight = [&](int round, Real x0) {
    return 1 + (round == 1 && x0 > 3.0 && x0 < 3.5 ? w_implicit : 0.0);
  };
  PetscCall(PetscOptionsSetValue(nullptr, "-domain_balance_every", "1"));
  PetscCall(PetscOptionsSetValue(nullptr, "-domain_balance_implicit_weight", "4"));
  LoadBalance balance;
  PetscCall(balance.SetFromOptions(comm));
  MassBookkeeping book;
  for (int round = 0; round < 2; ++round) {  // counts only, then with the cluster's rows
    std::vector<unsigned char> rows;
    if (round == 1) {
      PetscInt n;
      Real *px;
      PetscCall(particles.LocalSize(&n));
      PetscCall(particles.GetField(field::kPosition, &px));
      rows.resize(n);
      for (PetscInt i = 0; i < n; ++i) rows[i] = weight(1, px[2 * i]) > 1;
      PetscCall(particles.RestoreField(field::kPosition, &px));
    }
    PetscCall(balance.Apply(dom, particles, round == 1 ? &rows : nullptr));
    // the weight per rank after the migration, against the even share; the cells allow a
    // range to miss its share by one column of cells of the heaviest kind
    std::vector<double> wcell(nc, 0.0);
    {
      PetscInt n;
      Real *px;
      PetscCall(particles.LocalSize(&n));
      PetscCall(particles.GetField(field::kPosition, &px));
      for (PetscInt i = 0; i < n; ++i) {
        const int c = std::min(std::max(dom.CellCoord(0, px[2 * i]), 0), nc - 1);
        wcell[c] += weight(round, px[2 * i]);
      }
      PetscCall(particles.RestoreField(field::kPosition, &px));
    }
    std::vector<double> wall(nc);
    PetscCallMPI(MPI_Allreduce(wcell.data(), wall.data(), nc, MPI_DOUBLE, MPI_SUM, comm));
    PetscCall(Migrate(particles, dom, &book));
    double mine = 0, total = 0, cmax = 0;
    for (int c = 0; c < nc; ++c) {
      total += wall[c];
      cmax = std::max(cmax, wall[c]);
    }
    {
      PetscInt n;
      Real *px;
      PetscCall(particles.LocalSize(&n));
      PetscCall(particles.GetField(field::kPosition, &px));
      for (PetscInt i = 0; i < n; ++i) mine += weight(round, px[2 * i]);
      PetscCall(particles.RestoreField(field::kPosition, &px));
    }
    double worst = 0, local = std::fabs(mine - total / size);
    PetscCallMPI(MPI_Allreduce(&local, &worst, 1, MPI_DOUBLE, MPI_MAX, comm));
    char what[200];
    std::snprintf(what, sizeof what,
                  "Apply (%s) on %d ranks: each rank's weight within a column of cells (%.0f) of "
                  "the even share %.1f",
                  round ? "counts and implicit rows" : "counts", (int)size, cmax, total / size);
    CheckTrue(what, worst <= cmax);
    if (size == 1)
      CheckTrue("1 rank: the cut is the whole axis",
                dom.CellStarts(0) == std::vector<int>({0, nc}));
  }
  PetscCall(PetscOptionsClearValue(nullptr, "-domain_balance_every"));
  PetscCall(PetscOptionsClearValue(nullptr, "-domain_balance_implicit_weight"));
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  TestCuts();
  PetscCall(TestDomainAndApply());
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
