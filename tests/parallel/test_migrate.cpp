// SPDX-License-Identifier: BSD-2-Clause
// Migration (src/parallel/migrate.cpp): random displacements of up to h per step, seeded by
// (id, step), over 120+ steps, with periodic, closed (reflecting) and open axes. Every rank
// replays every particle's motion, so after each Migrate it knows exactly which particles
// exist and which left through the open boundary: no particle may be lost or duplicated,
// MassBookkeeping must count the removed particles and their mass exactly, every particle
// must sit on its owner rank with its own field values, inside the box. Then edge
// positions (exactly on boundaries, an ulp outside, far jumps) and the error on a position
// beyond a closed boundary or not finite.
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "check.hpp"
#include "impactsph/domain/domain.hpp"
#include "impactsph/parallel/migrate.hpp"
#include "particle_fixture.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

constexpr BoundaryKind P = BoundaryKind::Periodic, C = BoundaryKind::Closed, O = BoundaryKind::Open;

struct Setup {
  std::string name;
  int dim;
  Real lower[3], upper[3];
  BoundaryKind bc[3];
  Real dx;  // lattice spacing = h
  int steps;
};

// Per-particle values that must travel with the particle: mass (small integers, so that
// every sum of them is exact), phase and velocity[0].
Real MassOf(GlobalId id) { return 1.0 + (Real)(id % 3); }
PetscInt PhaseOf(GlobalId id) { return (PetscInt)(id % 7); }
Real MarkOf(GlobalId id) { return 0.5 + (Real)id; }

// The replayed state of every particle.
struct Reference {
  std::vector<Real> x;
  std::vector<char> alive;
  long long removed = 0;
  Real removed_mass = 0;
};

// Displacement of particle id at step s: each component uniform in [-h, h] / sqrt(dim), so
// |d| <= h. On a closed axis a step that would leave [lower, upper] is taken backwards.
void Move(const Setup &c, const Domain &dom, GlobalId id, int step, Real *x) {
  const Real scale = c.dx / std::sqrt((Real)c.dim);
  for (int d = 0; d < c.dim; ++d) {
    const Real dd =
        scale * impactsph_test::Symmetric((std::uint64_t)id, (std::uint64_t)step * 3 + d);
    Real y = x[d] + dd;
    if (dom.Boundary(d) == C && (y < c.lower[d] || y > c.upper[d])) y = x[d] - dd;
    x[d] = y;
  }
}

bool BeyondOpenRef(const Setup &c, const Real *x) {
  for (int d = 0; d < c.dim; ++d)
    if (c.bc[d] == O && (x[d] < c.lower[d] || x[d] >= c.upper[d])) return true;
  return false;
}

struct Tally {
  long long failures_ids = 0, failures_book = 0, failures_fields = 0, failures_owner = 0,
            failures_pos = 0, failures_mass = 0;
  int first_bad_step = -1;
  double max_periodic_dev = 0;
};

// All invariants after one Migrate; returns the number of violated ones.
PetscErrorCode CheckState(const Setup &c, const Domain &dom, Particles &particles,
                          const Reference &ref, const MassBookkeeping &book, int step, Tally *t) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles.Comm();
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const int dim = c.dim;
  long long before = t->failures_ids + t->failures_book + t->failures_fields + t->failures_owner +
                     t->failures_pos + t->failures_mass;
  // (1) the set of ids is exactly the replayed alive set
  impactsph_test::GatheredParticles all;
  PetscCall(impactsph_test::AllGatherParticles(particles, &all));
  std::vector<GlobalId> expect;
  for (size_t i = 0; i < ref.alive.size(); ++i)
    if (ref.alive[i]) expect.push_back((GlobalId)i);
  if (all.id != expect) ++t->failures_ids;
  // (2) bookkeeping: counts and (integer, hence exact) masses
  if (book.removed_count != ref.removed || book.removed_mass != ref.removed_mass)
    ++t->failures_book;
  Real total = 0, expect_total = 0;
  PetscCall(TotalMass(particles, &total));
  for (GlobalId id : expect) expect_total += MassOf(id);
  if (total != expect_total) ++t->failures_mass;
  // (3) local particles: owner, inside the box, position = replayed one, own field values
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  Real *x, *m, *u;
  PetscInt *phase;
  GlobalId *id;
  PetscCall(particles.GetField(field::kPosition, &x));
  PetscCall(particles.GetField(field::kMass, &m));
  PetscCall(particles.GetField(field::kVelocity, &u));
  PetscCall(particles.GetField(field::kPhase, &phase));
  PetscCall(particles.GetField(field::kId, &id));
  for (PetscInt i = 0; i < n; ++i) {
    const Real *xi = x + dim * i;
    const GlobalId pid = id[i];
    if (pid < 0 || pid >= (GlobalId)ref.alive.size() || !ref.alive[pid])
      continue;  // counted in (1)
    if (m[i] != MassOf(pid) || phase[i] != PhaseOf(pid) || u[dim * i] != MarkOf(pid))
      ++t->failures_fields;
    if (dom.OwnerRank(xi) != rank) ++t->failures_owner;
    bool ok = true;
    for (int d = 0; d < dim; ++d) {
      const Real lo = c.lower[d], hi = c.upper[d], xr = ref.x[(size_t)dim * pid + d];
      ok = ok && xi[d] >= lo && (c.bc[d] == C ? xi[d] <= hi : xi[d] < hi);
      if (c.bc[d] == P) {
        const Real L = hi - lo, diff = xi[d] - xr, dev = std::fabs(diff - std::round(diff / L) * L);
        t->max_periodic_dev = std::max(t->max_periodic_dev, dev);
        ok = ok && dev <= 1e-12;
      } else {
        ok = ok && xi[d] == xr;  // never wrapped: the same floating-point operations
      }
    }
    if (!ok) ++t->failures_pos;
  }
  PetscCall(particles.RestoreField(field::kId, &id));
  PetscCall(particles.RestoreField(field::kPhase, &phase));
  PetscCall(particles.RestoreField(field::kVelocity, &u));
  PetscCall(particles.RestoreField(field::kMass, &m));
  PetscCall(particles.RestoreField(field::kPosition, &x));
  const long long after = t->failures_ids + t->failures_book + t->failures_fields +
                          t->failures_owner + t->failures_pos + t->failures_mass;
  if (after > before && t->first_bad_step < 0) t->first_bad_step = step;
  PetscFunctionReturn(0);
}

// Sets the position of particle id (on whichever rank holds it) and in the reference.
PetscErrorCode Place(Particles &particles, Reference &ref, int dim, GlobalId pid,
                     const Real *xnew) {
  PetscFunctionBeginUser;
  for (int d = 0; d < dim; ++d) ref.x[(size_t)dim * pid + d] = xnew[d];
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  Real *x;
  GlobalId *id;
  PetscCall(particles.GetField(field::kPosition, &x));
  PetscCall(particles.GetField(field::kId, &id));
  for (PetscInt i = 0; i < n; ++i)
    if (id[i] == pid)
      for (int d = 0; d < dim; ++d) x[dim * i + d] = xnew[d];
  PetscCall(particles.RestoreField(field::kId, &id));
  PetscCall(particles.RestoreField(field::kPosition, &x));
  PetscFunctionReturn(0);
}

// Marks the particles the reference says left through an open boundary.
void ReferenceRemovals(const Setup &c, Reference &ref) {
  for (size_t i = 0; i < ref.alive.size(); ++i)
    if (ref.alive[i] && BeyondOpenRef(c, &ref.x[(size_t)c.dim * i])) {
      ref.alive[i] = 0;
      ++ref.removed;
      ref.removed_mass += MassOf((GlobalId)i);
    }
}

PetscErrorCode RunSetup(const Setup &c) {
  PetscFunctionBeginUser;
  MPI_Comm comm = PETSC_COMM_WORLD;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const int dim = c.dim;
  const double t0 = MPI_Wtime();
  Domain dom;
  PetscCall(dom.Setup(comm, dim, c.lower, c.upper, c.bc, 3 * c.dx, 0.5 * c.dx));
  // Cell-centred lattice, all inserted on rank 0 and distributed by the first Migrate.
  int n[3] = {1, 1, 1};
  for (int d = 0; d < dim; ++d) n[d] = (int)std::lround((c.upper[d] - c.lower[d]) / c.dx);
  const GlobalId N = (GlobalId)n[0] * n[1] * n[2];
  Reference ref;
  ref.x.resize((size_t)N * dim);
  ref.alive.assign(N, 1);
  std::vector<GlobalId> ids(N);
  std::vector<Real> mass(N);
  for (GlobalId id = 0; id < N; ++id) {
    const GlobalId idx[3] = {id % n[0], (id / n[0]) % n[1], id / ((GlobalId)n[0] * n[1])};
    for (int d = 0; d < dim; ++d) ref.x[(size_t)dim * id + d] = c.lower[d] + (idx[d] + 0.5) * c.dx;
    ids[id] = id;
    mass[id] = MassOf(id);
  }
  Particles particles;
  PetscCall(particles.Create(comm, dim));
  PetscCall(particles.FinalizeFields());
  if (rank == 0) {
    PetscCall(impactsph_test::AppendParticles(particles, ids, ref.x, mass));
    Real *u;
    PetscInt *phase;
    PetscCall(particles.GetField(field::kVelocity, &u));
    PetscCall(particles.GetField(field::kPhase, &phase));
    for (GlobalId id = 0; id < N; ++id) {
      u[dim * id] = MarkOf(id);
      phase[id] = PhaseOf(id);
    }
    PetscCall(particles.RestoreField(field::kPhase, &phase));
    PetscCall(particles.RestoreField(field::kVelocity, &u));
  }
  MassBookkeeping book;
  Tally t;
  PetscCall(Migrate(particles, dom, &book));
  PetscCall(CheckState(c, dom, particles, ref, book, 0, &t));

  // Random walk.
  for (int step = 1; step <= c.steps; ++step) {
    for (GlobalId id = 0; id < N; ++id)
      if (ref.alive[id]) Move(c, dom, id, step, &ref.x[(size_t)dim * id]);
    ReferenceRemovals(c, ref);
    PetscInt nl;
    PetscCall(particles.LocalSize(&nl));
    Real *x;
    GlobalId *id;
    PetscCall(particles.GetField(field::kPosition, &x));
    PetscCall(particles.GetField(field::kId, &id));
    for (PetscInt i = 0; i < nl; ++i) Move(c, dom, id[i], step, x + dim * i);
    PetscCall(particles.RestoreField(field::kId, &id));
    PetscCall(particles.RestoreField(field::kPosition, &x));
    PetscCall(Migrate(particles, dom, &book));
    PetscCall(CheckState(c, dom, particles, ref, book, step, &t));
  }
  const long long walk_removed = ref.removed;

  // Edge positions, applied to alive particles in id order: exactly on each boundary, an
  // ulp outside, far outside on periodic axes (several periods: a jump across all ranks).
  std::vector<std::vector<Real>> edges;
  Real mid[3];
  for (int d = 0; d < dim; ++d) mid[d] = 0.5 * (c.lower[d] + c.upper[d]);
  for (int d = 0; d < dim; ++d) {
    const Real lo = c.lower[d], hi = c.upper[d], L = hi - lo;
    std::vector<Real> vals = {lo, hi, std::nextafter(lo, lo - 1), std::nextafter(hi, hi + 1),
                              std::nextafter(hi, lo)};
    if (c.bc[d] == P) vals.insert(vals.end(), {lo - 3.5 * L, hi + 4.25 * L, lo - L, hi + L});
    for (Real v : vals) {
      if (c.bc[d] == C && (v < lo || v > hi)) continue;  // an error, tested below
      std::vector<Real> p(mid, mid + dim);
      p[d] = v;
      edges.push_back(p);
    }
  }
  {
    size_t e = 0;
    for (GlobalId id = 0; id < N && e < edges.size(); ++id)
      if (ref.alive[id]) PetscCall(Place(particles, ref, dim, id, edges[e++].data()));
    ReferenceRemovals(c, ref);
    PetscCall(Migrate(particles, dom, &book));
    PetscCall(CheckState(c, dom, particles, ref, book, c.steps + 1, &t));
  }
  char what[256];
  const char *tag = c.name.c_str();
  PetscInt gsize;
  PetscCall(particles.GlobalSize(&gsize));
  PetscCall(PetscPrintf(
      comm,
      "# %s: %lld particles, %d steps: %lld removed by the walk, %lld by the edge step, %d left; "
      "process grid %dx%dx%d; max periodic deviation %.2e m; %.2f s\n",
      tag, (long long)N, c.steps, walk_removed, ref.removed - walk_removed, (int)gsize,
      dom.ProcGrid(0), dom.ProcGrid(1), dom.ProcGrid(2), t.max_periodic_dev, MPI_Wtime() - t0));
  long long loc[6] = {t.failures_ids,   t.failures_book, t.failures_fields,
                      t.failures_owner, t.failures_pos,  t.failures_mass},
            glob[6];
  PetscCallMPI(MPI_Allreduce(loc, glob, 6, MPI_LONG_LONG, MPI_SUM, comm));
  int first_bad = t.first_bad_step < 0 ? 1 << 30 : t.first_bad_step, gfirst;
  PetscCallMPI(MPI_Allreduce(&first_bad, &gfirst, 1, MPI_INT, MPI_MIN, comm));
  if (gfirst < (1 << 30))
    PetscCall(PetscPrintf(comm, "# %s: first failing step %d\n", tag, gfirst));
  auto chk = [&](const char *s, long long v) {
    std::snprintf(what, sizeof what, "%s: migrations where %s", tag, s);
    CheckClose(what, (double)v, 0, 0);
  };
  chk("the id set differs from the replayed alive set (lost or duplicated)", glob[0]);
  chk("MassBookkeeping removed count/mass differs from the replayed one", glob[1]);
  chk("TotalMass differs from the alive particles' mass", glob[2 + 3]);
  chk("a particle's mass/phase/velocity are not its own", glob[2]);
  chk("a particle is not on its owner rank", glob[3]);
  chk("a position is outside the box or not the replayed one", glob[4]);
  std::snprintf(what, sizeof what,
                "%s: the walk removed some but not all particles (the test has teeth)", tag);
  CheckTrue(what, walk_removed > N / 20 && walk_removed < N - N / 20);
  std::snprintf(what, sizeof what, "%s: removed count = %lld (replayed)", tag, ref.removed);
  CheckClose(what, (double)book.removed_count, (double)ref.removed, 0);

  // A position beyond a closed boundary, then a non-finite one: Migrate fails on every rank
  // (collectively) and leaves the swarm usable; after undoing the move it succeeds again.
  int closed_axis = -1;
  for (int d = 0; d < dim; ++d)
    if (c.bc[d] == C) closed_axis = d;
  GlobalId victim = -1;
  for (GlobalId id = 0; id < N && victim < 0; ++id)
    if (ref.alive[id]) victim = id;
  std::vector<Real> keep(&ref.x[(size_t)dim * victim], &ref.x[(size_t)dim * victim] + dim);
  for (int trial = 0; trial < 2; ++trial) {
    if (trial == 0 && closed_axis < 0) continue;
    std::vector<Real> bad = keep;
    if (trial == 0)
      bad[closed_axis] = c.upper[closed_axis] + 0.25 * c.dx;
    else
      bad[0] = NAN;
    PetscCall(Place(particles, ref, dim, victim, bad.data()));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
    const PetscErrorCode ierr = Migrate(particles, dom, &book);
    PetscCall(PetscPopErrorHandler());
    int failed = ierr != 0, all_failed;
    PetscCallMPI(MPI_Allreduce(&failed, &all_failed, 1, MPI_INT, MPI_MIN, comm));
    std::snprintf(what, sizeof what, "%s: Migrate fails on every rank for a position %s", tag,
                  trial == 0 ? "beyond a closed boundary" : "that is NaN");
    CheckTrue(what, all_failed == 1);
    PetscCall(Place(particles, ref, dim, victim, keep.data()));
    PetscCall(Migrate(particles, dom, &book));
    Tally t2;
    PetscCall(CheckState(c, dom, particles, ref, book, -1, &t2));
    std::snprintf(what, sizeof what,
                  "%s: after the failed Migrate (%s) the swarm migrates correctly again", tag,
                  trial == 0 ? "closed" : "NaN");
    long long l2 = t2.failures_ids + t2.failures_book + t2.failures_fields + t2.failures_owner +
                   t2.failures_pos + t2.failures_mass,
              g2;
    PetscCallMPI(MPI_Allreduce(&l2, &g2, 1, MPI_LONG_LONG, MPI_SUM, comm));
    CheckClose(what, (double)g2, 0, 0);
  }
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  const std::vector<Setup> setups = {
      {"3D periodic x / closed y / open z",
       3,
       {0.1, -0.2, 0.0},
       {1.3, 0.8, 1.5},
       {P, C, O},
       0.1,
       120},
      {"3D open x / periodic y, z", 3, {-0.35, 0.0, 0.05}, {0.85, 0.9, 0.85}, {O, P, P}, 0.1, 120},
      {"2D open x / periodic y", 2, {0.0, -0.4, 0}, {1.0, 0.8, 0}, {O, P, C}, 0.05, 150},
  };
  for (const Setup &s : setups) PetscCall(RunSetup(s));
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
