// SPDX-License-Identifier: BSD-2-Clause
// CellList contract that the bitwise determinism rests on: particles (owned + ghosts) are
// sorted by (global cell, id), with cells ordered z, y, x (x fastest); Neighbours(a) lists
// every particle within the radius, self included once, in that order (strictly increasing
// sorted slots), with r_a - r_b and |r_a - r_b|^2 exactly as documented. On a perturbed
// lattice, periodic x and z, closed y; 1 and 2 ranks. The kept lists the sums read (KeepListsAt)
// are checked against all slots within R too, also as they are built on first use.
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <tuple>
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

PetscErrorCode Run(int dim, int cells_per_radius) {
  PetscFunctionBeginUser;
  MPI_Comm comm = PETSC_COMM_WORLD;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const Real dx = 0.1, h = dx, R = 3 * h;
  const Real lower[3] = {0, -0.3, 0.1}, upper[3] = {1.2, 0.7, 1.0};
  const BoundaryKind bc[3] = {BoundaryKind::Periodic, BoundaryKind::Closed, BoundaryKind::Periodic};
  Domain dom;
  PetscCall(dom.Setup(comm, dim, lower, upper, bc, R, 0.5 * h, cells_per_radius));
  Particles particles;
  PetscCall(particles.Create(comm, dim));
  PetscCall(particles.FinalizeFields());
  if (rank == 0) {
    int n[3] = {1, 1, 1};
    for (int d = 0; d < dim; ++d) n[d] = (int)std::lround((upper[d] - lower[d]) / dx);
    std::vector<GlobalId> ids;
    std::vector<Real> x;
    // ids deliberately not in lattice order (a bijective scramble), so that the sort by id
    // inside a cell is really exercised; every 4th point is doubled at the same position.
    const GlobalId N = (GlobalId)n[0] * n[1] * n[2];
    for (GlobalId q = 0; q < N; ++q) {
      const GlobalId idx[3] = {q % n[0], (q / n[0]) % n[1], q / ((GlobalId)n[0] * n[1])};
      std::vector<Real> p(dim);
      for (int d = 0; d < dim; ++d)
        p[d] =
            std::min(upper[d], std::max(lower[d], lower[d] + (idx[d] + 0.5) * dx +
                                                      0.45 * dx * impactsph_test::Symmetric(q, d)));
      const int copies = q % 4 == 0 ? 2 : 1;
      for (int k = 0; k < copies; ++k) {
        ids.push_back((GlobalId)((q * 2 + k) * 7919 % (4 * N + 1)));
        x.insert(x.end(), p.begin(), p.end());
      }
    }
    PetscCall(
        impactsph_test::AppendParticles(particles, ids, x, std::vector<Real>(ids.size(), 1.0)));
  }
  PetscCall(Migrate(particles, dom, nullptr));
  Neighbourhood nb;
  PetscCall(nb.Rebuild(particles, dom));
  PetscCall(nb.UpdateFromSwarm(particles));
  const CellList &cl = nb.Cells();
  const PetscInt nown = nb.NumOwned(), ntot = nb.NumTotal();
  const std::vector<PetscInt> &order = cl.Order();
  const std::vector<Real> &lx = nb.Positions();
  const std::vector<GlobalId> &lid = nb.Ids();

  // Sorted arrays: a permutation; owned slots ascending and exactly those with order < nown;
  // X(d) is the gathered position; (cell z, y, x, id) strictly increasing along the slots.
  std::vector<char> hit(ntot, 0);
  bool perm = (PetscInt)order.size() == ntot, coords = true, sorted = true;
  for (PetscInt k = 0; k < ntot && perm; ++k) {
    perm = order[k] >= 0 && order[k] < ntot && !hit[order[k]];
    if (perm) hit[order[k]] = 1;
  }
  std::vector<PetscInt> owned;
  for (PetscInt k = 0; k < ntot && perm; ++k)
    if (order[k] < nown) owned.push_back(k);
  const bool slots_ok = perm && owned == cl.OwnedSlots() && (PetscInt)owned.size() == nown;
  auto key = [&](PetscInt k) {
    const Real *p = &lx[(size_t)dim * order[k]];
    return std::make_tuple(dim == 3 ? dom.CellCoord(2, p[2]) : 0, dom.CellCoord(1, p[1]),
                           dom.CellCoord(0, p[0]), lid[order[k]]);
  };
  for (PetscInt k = 0; k < ntot && perm; ++k) {
    for (int d = 0; d < dim; ++d) coords = coords && cl.X(d)[k] == lx[(size_t)dim * order[k] + d];
    if (k > 0) sorted = sorted && key(k - 1) < key(k);
  }
  // Gather with a block size.
  std::vector<Real> local((size_t)ntot * 2), gathered((size_t)ntot * 2);
  for (PetscInt i = 0; i < ntot; ++i) {
    local[2 * i] = (Real)i;
    local[2 * i + 1] = -(Real)lid[i];
  }
  cl.Gather(local.data(), gathered.data(), 2);
  bool gather_ok = perm;
  for (PetscInt k = 0; k < ntot && gather_ok; ++k)
    gather_ok = gathered[2 * k] == (Real)order[k] && gathered[2 * k + 1] == -(Real)lid[order[k]];

  // Neighbour lists: order, self term, exact displacements, radius, and every slot within the
  // radius listed (against all slots), by the scan's row pass in each form (AVX-512 where the
  // CPU has it, AVX2, and the portable one) and from the kept lists.
  long long bad_order = 0, bad_self = 0, bad_values = 0, bad_radius = 0, bad_set = 0, bad_forms = 0,
            pairs = 0;
  NeighbourList nl, nl_portable, nl_avx2;
  const Real *X = cl.X(0), *Y = cl.X(1), *Z = cl.X(2);
  for (const Real radius : {R, 0.4 * R}) {
    for (PetscInt a : cl.OwnedSlots()) {
      CellList::UseWideRows(false);
      cl.ScanDistances(a, radius, nl_portable);
      CellList::UseWideRows(true, true);  // the AVX2 row pass, also where AVX-512 exists
      cl.ScanDistances(a, radius, nl_avx2);
      CellList::UseWideRows(true);
      cl.Neighbours(a, radius, nl);
      std::vector<PetscInt> all;
      for (PetscInt b = 0; b < ntot; ++b) {
        const Real ddx = X[a] - X[b], ddy = Y[a] - Y[b], ddz = Z[a] - Z[b];
        if (ddx * ddx + ddy * ddy + ddz * ddz < radius * radius) all.push_back(b);
      }
      if (std::vector<PetscInt>(nl.b.begin(), nl.b.begin() + nl.n) != all) ++bad_set;
      bool same = nl_portable.n == nl.n && nl_avx2.n == nl.n;
      for (PetscInt j = 0; j < nl.n && same; ++j)
        same = nl_portable.b[j] == nl.b[j] && nl_portable.r2[j] == nl.r2[j] &&
               nl_avx2.b[j] == nl.b[j] && nl_avx2.r2[j] == nl.r2[j];
      if (!same) ++bad_forms;
      pairs += nl.n;
      int self = 0;
      for (PetscInt j = 0; j < nl.n; ++j) {
        const PetscInt b = nl.b[j];
        if (j > 0 && !(nl.b[j - 1] < b)) ++bad_order;
        if (b == a) ++self;
        const Real ddx = cl.X(0)[a] - cl.X(0)[b], ddy = cl.X(1)[a] - cl.X(1)[b],
                   ddz = cl.X(2)[a] - cl.X(2)[b];
        if (nl.dx[j] != ddx || nl.dy[j] != ddy || nl.dz[j] != ddz ||
            nl.r2[j] != ddx * ddx + ddy * ddy + ddz * ddz)
          ++bad_values;
        if (!(nl.r2[j] < radius * radius)) ++bad_radius;
      }
      if (self != 1) ++bad_self;
    }
  }
  // Kept lists at R (what the sums read), against all slots within R.
  long long bad_kept = 0, kept_pairs = 0;
  nb.KeepListsAt(R);
  PetscCall(
      nb.UpdateFromSwarm(particles));  // a new cell list: the kept lists are built on first use
  for (PetscInt a : cl.OwnedSlots()) {
    std::vector<PetscInt> all;
    for (PetscInt b = 0; b < ntot; ++b) {
      const Real ddx = X[a] - X[b], ddy = Y[a] - Y[b], ddz = Z[a] - Z[b];
      if (ddx * ddx + ddy * ddy + ddz * ddz < R * R) all.push_back(b);
    }
    PetscInt m = 0;
    const PetscInt *kept = cl.KeptSlots(a, R, &m);
    if (!kept || std::vector<PetscInt>(kept, kept + m) != all) ++bad_kept;
    kept_pairs += m;
  }
  // The kept lists built as the first unit walks them (CellList::KeepThrough): lists and bits of
  // a scan for every request, ascending with skipped slots, a ghost slot and a KeptSlots call
  // in between (which builds the rest), then descending (one build through the last slot).
  long long bad_walk = 0;
  auto check_list = [&](PetscInt a, const NeighbourList &nl, bool displacements) {
    const Real *X = cl.X(0), *Y = cl.X(1), *Z = cl.X(2);
    std::vector<PetscInt> all;
    for (PetscInt b = 0; b < ntot; ++b) {
      const Real ddx = X[a] - X[b], ddy = Y[a] - Y[b], ddz = Z[a] - Z[b];
      if (ddx * ddx + ddy * ddy + ddz * ddz < R * R) all.push_back(b);
    }
    bool ok = std::vector<PetscInt>(nl.b.begin(), nl.b.begin() + nl.n) == all;
    for (PetscInt j = 0; j < nl.n && ok; ++j) {
      const PetscInt b = nl.b[j];
      const Real ddx = X[a] - X[b], ddy = Y[a] - Y[b], ddz = Z[a] - Z[b];
      ok = nl.r2[j] == ddx * ddx + ddy * ddy + ddz * ddz &&
           (!displacements || (nl.dx[j] == ddx && nl.dy[j] == ddy && nl.dz[j] == ddz));
    }
    if (!ok) ++bad_walk;
  };
  for (int order = 0; order < 2; ++order) {
    PetscCall(nb.UpdateFromSwarm(particles));
    std::vector<PetscInt> slots = cl.OwnedSlots();
    if (order == 1) std::reverse(slots.begin(), slots.end());
    NeighbourList nl;
    for (size_t k = 0; k < slots.size(); ++k) {
      if (order == 0 && k % 3 == 2) continue;
      if (order == 0 && k == slots.size() / 3 &&
          ntot > cl.NumOwned()) {  // a ghost's request: an empty kept list
        PetscInt ghost = 0;
        while (ghost < ntot && cl.Order()[ghost] < cl.NumOwned()) ++ghost;
        cl.NeighbourDistances(ghost, R, nl);
        if (nl.n != 0) ++bad_walk;
      }
      if (order == 0 && k == 2 * slots.size() / 3) {
        PetscInt m = 0;
        if (!cl.KeptSlots(slots.back(), R, &m) || m == 0) ++bad_walk;
      }
      const bool displacements = k % 2 == 0;
      if (displacements)
        cl.Neighbours(slots[k], R, nl);
      else
        cl.NeighbourDistances(slots[k], R, nl);
      check_list(slots[k], nl, displacements);
    }
    for (int form = 0; form < 3;
         ++form) {  // what the later units read: every kept list, by the kept
      CellList::UseWideRows(form < 2,
                            form == 1);  // lists' pass in each form (widest; AVX2 rows: portable)
      for (PetscInt a : cl.OwnedSlots()) {
        cl.Neighbours(a, R, nl);
        check_list(a, nl, true);
        cl.NeighbourDistances(a, R, nl);
        check_list(a, nl, false);
      }
    }
    CellList::UseWideRows(true);
  }
  // Verlet candidates (skin 0.4 R, so that particles change cells and the insertion sort works):
  // the same particles built again after moves below skin R / 2 filter the first build's
  // candidates; a move beyond it scans again. Every list must be a scan's.
  long long bad_verlet = 0, from_candidates = 0, builds = 0;
  long filtered_rounds = 0, gathering_rounds = 0;  // bit k: round k
  {
    nb.SetVerletSkin(0.4);
    Real *xs;
    PetscInt nloc;
    PetscCall(particles.LocalSize(&nloc));
    std::vector<Real> x0;
    PetscCall(particles.GetField(field::kPosition, &xs));
    x0.assign(xs, xs + nloc * dim);
    PetscCall(particles.RestoreField(field::kPosition, &xs));
    GlobalId *gid;
    // max |move| / R of each build from the start; round 4 moves 0.3 R > 0.4 R / 2 from round 0's
    // positions (a new scan), round 5 0.02 R further along round 4's directions (filtered).
    // Round 6 moves far again: round 4's candidates served one build only, so rounds 6-13 scan
    // without gathering (small moves along round 6's directions), round 14 gathers again (eight
    // builds refused), round 15 filters.
    const int rounds = 16;
    const Real amplitude[rounds] = {0,    0.02, 0.05, 0.09, 0.3,  0.32, 0.9,  0.91,
                                    0.92, 0.93, 0.94, 0.95, 0.96, 0.97, 0.98, 0.99};
    const int direction[rounds] = {0, 1, 2, 3, 4, 4, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6};
    for (int round = 0; round < rounds; ++round) {
      PetscCall(particles.GetField(field::kPosition, &xs));
      PetscCall(particles.GetField(field::kId, &gid));
      for (PetscInt i = 0; i < nloc; ++i)
        for (int d = 0; d < dim; ++d) {  // a move per particle, direction from its id
          const double u =
              std::sin(12.9898 * (double)(gid[i] + 1) + 78.233 * (d + 1) + 3.7 * direction[round]);
          xs[dim * i + d] = x0[dim * i + d] + amplitude[round] * R * u / std::sqrt((double)dim);
        }
      PetscCall(particles.RestoreField(field::kId, &gid));
      PetscCall(particles.RestoreField(field::kPosition, &xs));
      // the widest passes (rows, kept lists, candidates), the AVX2 row pass with the portable
      // others, and the portable ones in turn
      CellList::UseWideRows(round % 3 != 2, round % 3 == 1);
      PetscCall(nb.UpdateFromSwarm(particles));
      NeighbourList nl;
      for (PetscInt a : cl.OwnedSlots()) {
        cl.Neighbours(a, R, nl);
        check_list(a, nl, true);
      }
      CellList::UseWideRows(true);
      bad_verlet += bad_walk;
      bad_walk = 0;
      from_candidates += cl.ListsFromCandidates() ? 1 : 0;
      if (cl.ListsFromCandidates()) filtered_rounds |= 1L << round;
      if (cl.GathersCandidates()) gathering_rounds |= 1L << round;
      ++builds;
    }
    nb.SetVerletSkin(0);
  }
  int flags[4] = {slots_ok ? 0 : 1, coords ? 0 : 1, sorted ? 0 : 1, gather_ok ? 0 : 1}, gflags[4];
  PetscCallMPI(MPI_Allreduce(flags, gflags, 4, MPI_INT, MPI_MAX, comm));
  long long loc[7] = {bad_order, bad_self, bad_values, bad_radius, pairs, bad_set, bad_forms},
            glob[7];
  PetscCallMPI(MPI_Allreduce(loc, glob, 7, MPI_LONG_LONG, MPI_SUM, comm));
  char what[200];
  long long kl[5] = {bad_kept, kept_pairs, bad_walk, bad_verlet, from_candidates}, kg[5];
  PetscCallMPI(MPI_Allreduce(kl, kg, 5, MPI_LONG_LONG, MPI_SUM, comm));
  PetscMPIInt nranks;
  PetscCallMPI(MPI_Comm_size(comm, &nranks));
  PetscCall(PetscPrintf(comm,
                        "# %dD, %d cells per R: %lld neighbour pairs checked, %lld in kept lists\n",
                        dim, cells_per_radius, glob[4], kg[1]));
  std::snprintf(
      what, sizeof what,
      "%dD cpr %d: Order() a permutation, OwnedSlots() = slots of owned particles, ascending", dim,
      cells_per_radius);
  CheckTrue(what, gflags[0] == 0);
  std::snprintf(what, sizeof what, "%dD cpr %d: X(d)[slot] = position of Order()[slot]", dim,
                cells_per_radius);
  CheckTrue(what, gflags[1] == 0);
  std::snprintf(what, sizeof what, "%dD cpr %d: slots sorted by (cell z, y, x, id), strictly", dim,
                cells_per_radius);
  CheckTrue(what, gflags[2] == 0);
  std::snprintf(what, sizeof what, "%dD cpr %d: Gather (bs = 2) = local[Order()[k]]", dim,
                cells_per_radius);
  CheckTrue(what, gflags[3] == 0);
  std::snprintf(what, sizeof what, "%dD cpr %d: neighbour slots not strictly increasing", dim,
                cells_per_radius);
  CheckClose(what, (double)glob[0], 0, 0);
  std::snprintf(what, sizeof what, "%dD cpr %d: lists without exactly one self entry", dim,
                cells_per_radius);
  CheckClose(what, (double)glob[1], 0, 0);
  std::snprintf(what, sizeof what, "%dD cpr %d: entries whose dx, dy, dz, r2 differ from r_a - r_b",
                dim, cells_per_radius);
  CheckClose(what, (double)glob[2], 0, 0);
  std::snprintf(what, sizeof what, "%dD cpr %d: entries with r2 >= radius^2", dim,
                cells_per_radius);
  CheckClose(what, (double)glob[3], 0, 0);
  std::snprintf(what, sizeof what,
                "%dD cpr %d: lists that are not all slots within the radius, ascending", dim,
                cells_per_radius);
  CheckClose(what, (double)glob[5], 0, 0);
  std::snprintf(
      what, sizeof what,
      "%dD cpr %d: lists where the AVX-512 and the portable row pass differ (slots, r2 bits)", dim,
      cells_per_radius);
  CheckClose(what, (double)glob[6], 0, 0);
  std::snprintf(what, sizeof what,
                "%dD cpr %d: kept lists (radius R) that are not all slots within R, ascending", dim,
                cells_per_radius);
  CheckClose(what, (double)kg[0], 0, 0);
  std::snprintf(what, sizeof what,
                "%dD cpr %d: lists built on first use (ascending with gaps, a ghost, descending) "
                "that differ from a scan",
                dim, cells_per_radius);
  CheckClose(what, (double)kg[2], 0, 0);
  std::snprintf(what, sizeof what,
                "%dD cpr %d: lists from Verlet candidates (moves of 0.02-0.3 R, skin 0.4 R) that "
                "differ from a scan",
                dim, cells_per_radius);
  CheckClose(what, (double)kg[3], 0, 0);
  // rounds 1-3, 5 and 15 filter (5 on every rank), rounds 0, 4 and 14 gather
  std::snprintf(what, sizeof what,
                "%dD cpr %d: builds served by candidates, summed over ranks (%lld builds per rank)",
                dim, cells_per_radius, builds);
  CheckClose(what, (double)kg[4], 5.0 * nranks, 0);
  long masks[2] = {filtered_rounds, gathering_rounds}, lo[2], hi[2];
  PetscCallMPI(MPI_Allreduce(masks, lo, 2, MPI_LONG, MPI_BAND, comm));
  PetscCallMPI(MPI_Allreduce(masks, hi, 2, MPI_LONG, MPI_BOR, comm));
  const long filtered_expected = 1L << 1 | 1L << 2 | 1L << 3 | 1L << 5 | 1L << 15,
             gathering_expected = 1L << 0 | 1L << 4 | 1L << 14;
  std::snprintf(
      what, sizeof what,
      "%dD cpr %d: the rounds served by candidates are 1-3, 5, 15 on every rank (bits %#lx..%#lx)",
      dim, cells_per_radius, (unsigned long)lo[0], (unsigned long)hi[0]);
  CheckTrue(what, lo[0] == filtered_expected && hi[0] == filtered_expected);
  std::snprintf(what, sizeof what,
                "%dD cpr %d: the rounds that gather are 0, 4 and 14 (one filter does not repay a "
                "gathering; bits %#lx..%#lx)",
                dim, cells_per_radius, (unsigned long)lo[1], (unsigned long)hi[1]);
  CheckTrue(what, lo[1] == gathering_expected && hi[1] == gathering_expected);
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscCall(PetscPrintf(
      PETSC_COMM_WORLD, "# scan row pass: %s\n",
      CellList::UseWideRows(true) ? "wide (AVX-512 or AVX2) and portable" : "portable only"));
  for (int dim = 2; dim <= 3; ++dim)
    for (int cpr : {1, 2, 4}) PetscCall(Run(dim, cpr));
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
