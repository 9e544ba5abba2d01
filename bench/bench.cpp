// SPDX-License-Identifier: BSD-2-Clause
// impactsph-bench: throughput of the engine's hot paths on a 3D periodic lattice.
// Prints one line per figure, "name value unit". Run with -help for the options.
#include <petscsys.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

#include "force_loop.hpp"
#include "rhs.hpp"
#include "impactsph/cases/lattice.hpp"
#include "impactsph/core/config.hpp"
#include "impactsph/core/log.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/neighbourhood.hpp"
#include "impactsph/operators/sums.hpp"
#include "impactsph/parallel/migrate.hpp"

static const char help[] =
    "impactsph-bench: engine throughput on a 3D periodic lattice (h = dx by default).\n"
    "Output: one line per figure, 'name value unit'; times are means over -bench_repeats,\n"
    "each the maximum over ranks; rates are owned particles per second per rank (core),\n"
    "*_best from the fastest repeat. step_* times one step end to end: ghost build,\n"
    "neighbour search, volumes, four ghosted sorted fields and the momentum-shaped loop.\n"
    "*_rate_cpu use the working thread's CPU time instead of wall time (less sensitive to\n"
    "other jobs on a shared machine; blind to time spent waiting).\n"
    "  -bench_n <47>             lattice points per axis (47^3 ~ 1e5, 100^3 = 1e6)\n"
    "  -bench_dx <1e-5>          lattice spacing [m]\n"
    "  -bench_h_over_dx <1>      smoothing length h over dx\n"
    "  -bench_skin_over_h <0.5>  halo skin in units of h\n"
    "  -bench_repeats <5>        timed repetitions of each figure\n"
    "  -bench_warmup <1>         untimed repetitions before the timed ones\n"
    "  -bench_checksum           also print bitwise checksums of the volumes and forces\n"
    "                            (rank-count independent when results are bitwise equal)\n"
    "The domain options (-domain_*) are set by the benchmark; -neighbour_cells_per_radius\n"
    "and -da_processors_x/y/z are honoured.\n"
    "rhs_rate[_surface_tension][_cpu]: Scheme::Evaluate on a two-phase box (-bench_rhs_n), a\n"
    "neighbour scan in every evaluation (_cpu_best: the fastest evaluation's CPU time);\n"
    "rhs_rate[_surface_tension]_three_stages[_cpu]: three evaluations per particle set (the\n"
    "stages of an rk 3 step: two filter Verlet candidates). rhs[_surface_tension]_time_wide_\n"
    "over_portable_cpu (_avx2_over_portable_cpu): the CPU time of evaluations with the widest\n"
    "(AVX-512, else AVX2) passes (with the AVX2 ones) over that with the portable ones (same\n"
    "bits), the forms alternating.\n"
    "The impact itself: bench/impact-bench (cost_* lines per resolution, projection to\n"
    "D0/dx = 41.7) and bench/scaling-model (strong scaling from its ghost counts).\n";

namespace {

using impactsph::GlobalId;
using impactsph::Real;

struct BenchOptions {
  PetscInt n = 47;
  PetscReal dx = 1e-5;
  PetscReal h_over_dx = 1.0;
  PetscReal skin_over_h = 0.5;
  PetscInt repeats = 5;
  PetscInt warmup = 1;
  PetscBool checksum = PETSC_FALSE;
};

PetscErrorCode ReadOptions(MPI_Comm comm, BenchOptions *o) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "impactsph-bench options", "impactsph-bench");
  PetscCall(PetscOptionsBoundedInt("-bench_n", "Lattice points per axis", "bench", o->n, &o->n,
                                   nullptr, 4));
  PetscCall(OptionsReal("-bench_dx", "Lattice spacing dx [m]", "bench", o->dx, &o->dx, nullptr));
  PetscCall(OptionsReal("-bench_h_over_dx", "Smoothing length h over dx [-]", "bench", o->h_over_dx,
                        &o->h_over_dx, nullptr));
  PetscCall(OptionsReal("-bench_skin_over_h", "Halo skin in units of h [-]", "bench",
                        o->skin_over_h, &o->skin_over_h, nullptr));
  PetscCall(PetscOptionsBoundedInt("-bench_repeats", "Timed repetitions of each figure", "bench",
                                   o->repeats, &o->repeats, nullptr, 1));
  PetscCall(PetscOptionsBoundedInt("-bench_warmup", "Untimed repetitions before the timed ones",
                                   "bench", o->warmup, &o->warmup, nullptr, 0));
  PetscCall(OptionsBool("-bench_checksum", "Print bitwise checksums of volumes and forces", "bench",
                        o->checksum, &o->checksum, nullptr));
  PetscOptionsEnd();
  PetscCheck(std::isfinite(o->dx) && o->dx > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-bench_dx must be > 0 m, got %g", (double)o->dx);
  PetscCheck(o->n <= 1000, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-bench_n must be <= 1000 (1e9 particles), got %d", (int)o->n);
  PetscFunctionReturn(0);
}

// Peak resident set size of this process [bytes].
double PeakRssBytes() {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return 1024.0 * (double)ru.ru_maxrss;  // Linux: KiB
}

// Barrier, then `repeats` timed calls of op after `warmup` untimed ones; each timing is
// the maximum over ranks. Returns mean and minimum [s].
struct Timing {
  double mean = 0, best = 0;  // wall clock (MPI_Wtime)
  double cpu_mean = 0;        // CPU time of the calling thread, maximum over ranks
};
double ThreadCpuSeconds() {
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
PetscErrorCode Time(MPI_Comm comm, PetscInt warmup, PetscInt repeats,
                    const std::function<PetscErrorCode()> &op, Timing *t) {
  PetscFunctionBeginUser;
  for (PetscInt k = 0; k < warmup; ++k) PetscCall(op());
  double sum = 0, best = 1e300, cpu_sum = 0;
  for (PetscInt k = 0; k < repeats; ++k) {
    PetscCallMPI(MPI_Barrier(comm));
    const double t0 = MPI_Wtime(), c0 = ThreadCpuSeconds();
    PetscCall(op());
    double dt[2] = {MPI_Wtime() - t0, ThreadCpuSeconds() - c0}, gdt[2] = {0, 0};
    PetscCallMPI(MPI_Allreduce(dt, gdt, 2, MPI_DOUBLE, MPI_MAX, comm));
    sum += gdt[0];
    best = std::min(best, gdt[0]);
    cpu_sum += gdt[1];
  }
  t->mean = sum / repeats;
  t->best = best;
  t->cpu_mean = cpu_sum / repeats;
  PetscFunctionReturn(0);
}

std::uint64_t Mix(std::uint64_t z) {  // splitmix64 finaliser
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
std::uint64_t Bits(Real v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}
// Order-independent checksum of the bits of bs values per particle, keyed by id.
PetscErrorCode Checksum(MPI_Comm comm, PetscInt n, const GlobalId *id, const Real *v, int bs,
                        std::uint64_t *sum) {
  PetscFunctionBeginUser;
  std::uint64_t local = 0;
  for (PetscInt i = 0; i < n; ++i) {
    std::uint64_t h = Mix((std::uint64_t)id[i]);
    for (int c = 0; c < bs; ++c) h = Mix(h ^ Bits(v[bs * i + c]));
    local += h;
  }
  PetscCallMPI(MPI_Allreduce(&local, sum, 1, MPI_UINT64_T, MPI_SUM, comm));
  PetscFunctionReturn(0);
}

// Bytes of the swarm's fields on this rank (local size x field size, engine and DMSwarm fields).
PetscErrorCode SwarmBytes(const impactsph::Particles &particles, double *bytes) {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  std::vector<std::string> names;
  for (const auto &f : particles.Fields()) names.push_back(f.name);
  names.push_back(DMSwarmField_pid);
  names.push_back(DMSwarmField_rank);
  double b = 0;
  for (const auto &name : names) {
    PetscInt bs;
    PetscDataType type;
    void *data;
    size_t size;
    PetscCall(DMSwarmGetField(particles.Swarm(), name.c_str(), &bs, &type, &data));
    PetscCall(DMSwarmRestoreField(particles.Swarm(), name.c_str(), &bs, &type, &data));
    PetscCall(PetscDataTypeGetSize(type, &size));
    b += (double)n * bs * size;
  }
  *bytes = b;
  PetscFunctionReturn(0);
}

PetscErrorCode SetDomainOptions(Real L) {
  PetscFunctionBeginUser;
  char v[128];
  PetscCall(PetscSNPrintf(v, sizeof v, "0,0,0"));
  PetscCall(PetscOptionsSetValue(nullptr, "-domain_lower", v));
  PetscCall(PetscSNPrintf(v, sizeof v, "%.17g,%.17g,%.17g", (double)L, (double)L, (double)L));
  PetscCall(PetscOptionsSetValue(nullptr, "-domain_upper", v));
  PetscCall(PetscOptionsSetValue(nullptr, "-domain_bc", "periodic,periodic,periodic"));
  PetscFunctionReturn(0);
}

PetscErrorCode Line(MPI_Comm comm, const char *name, double value, const char *unit) {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(comm, "%s %.6e %s\n", name, value, unit));
  PetscFunctionReturn(0);
}

PetscErrorCode RunBench() {
  PetscFunctionBeginUser;
  MPI_Comm comm = PETSC_COMM_WORLD;
  const double rss_before = PeakRssBytes();
  BenchOptions o;
  PetscCall(ReadOptions(comm, &o));
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(comm, &size));

  impactsph::SphConfig cfg;
  cfg.dim = 3;
  cfg.dx = o.dx;
  cfg.h_over_dx = o.h_over_dx;
  cfg.skin_over_h = o.skin_over_h;
  const Real L = o.n * o.dx;
  PetscCall(SetDomainOptions(L));
  impactsph::Domain domain;
  PetscCall(domain.SetFromOptions(comm, cfg.dim, cfg.Radius(), cfg.Skin()));

  impactsph::Particles particles;
  PetscCall(particles.Create(comm, cfg.dim));
  PetscCall(particles.FinalizeFields());
  impactsph::LatticeSpec spec;
  for (int d = 0; d < 3; ++d) {
    spec.lower[d] = 0;
    spec.upper[d] = L;
  }
  spec.dx = o.dx;
  long long N = 0;
  PetscCall(impactsph::AddLattice(particles, domain, spec, &N));
  PetscCall(impactsph::Migrate(particles, domain, nullptr));

  // Ghost build (Halo::Build + ghost ids) and neighbour search (ghost positions + CellList::Build).
  impactsph::Neighbourhood nb;
  Timing t_ghost_build, t_search, t_xchg_pos, t_xchg_scalar, t_sorted, t_vol, t_force;
  PetscCall(Time(
      comm, o.warmup, o.repeats, [&]() { return nb.Rebuild(particles, domain); }, &t_ghost_build));
  const PetscInt n = nb.NumOwned();
  std::vector<Real> x_owned(3 * (size_t)n);
  std::vector<GlobalId> id_owned(n);
  {
    Real *x;
    GlobalId *id;
    PetscCall(particles.GetField(impactsph::field::kPosition, &x));
    std::copy(x, x + 3 * (size_t)n, x_owned.begin());
    PetscCall(particles.RestoreField(impactsph::field::kPosition, &x));
    PetscCall(particles.GetField(impactsph::field::kId, &id));
    std::copy(id, id + n, id_owned.begin());
    PetscCall(particles.RestoreField(impactsph::field::kId, &id));
  }
  PetscCall(Time(
      comm, o.warmup, o.repeats, [&]() { return nb.Update(x_owned.data()); }, &t_search));
  const PetscInt ntot = nb.NumTotal();

  // Ghost exchange: positions (with periodic shifts) and one scalar field.
  {
    std::vector<Real> xl(3 * (size_t)ntot), sl(ntot, 1.0);
    std::copy(x_owned.begin(), x_owned.end(), xl.begin());
    impactsph::Halo &halo = nb.GetHalo();
    PetscCall(Time(
        comm, o.warmup, o.repeats,
        [&]() { return halo.BroadcastPositions(xl.data(), xl.data() + 3 * (size_t)n); },
        &t_xchg_pos));
    PetscCall(Time(
        comm, o.warmup, o.repeats, [&]() { return halo.Broadcast(sl.data(), sl.data() + n, 1); },
        &t_xchg_scalar));
  }

  // Volumes, eq. (3).
  const impactsph::QuinticKernel kernel(cfg.dim, cfg.H());
  const impactsph::CellList &cells = nb.Cells();
  std::vector<Real> V(n);
  PetscCall(Time(
      comm, o.warmup, o.repeats,
      [&]() { return impactsph::ComputeVolumes(cells, kernel, V.data()); }, &t_vol));

  // Fields of the momentum-shaped loop: two phases (mu), smooth p and u.
  std::vector<Real> p(n), u(3 * (size_t)n), mu(n), f(3 * (size_t)n);
  const Real k = 2 * M_PI / L, U0 = 1.0, p0 = 1e5;
  for (PetscInt a = 0; a < n; ++a) {
    const Real *xa = &x_owned[3 * a];
    p[a] = p0 * (1.0 + 0.1 * std::sin(k * xa[0]) * std::cos(k * xa[1]));
    u[3 * a + 0] = U0 * std::sin(k * xa[1]);
    u[3 * a + 1] = U0 * std::sin(k * xa[2]);
    u[3 * a + 2] = U0 * std::sin(k * xa[0]);
    mu[a] = xa[2] < 0.5 * L ? 1e-3 : 1e-1;
  }
  std::vector<Real> Vs, ps, us, mus;
  PetscCall(Time(
      comm, o.warmup, o.repeats, [&]() { return nb.GhostedSorted(V.data(), Vs); }, &t_sorted));
  PetscCall(nb.GhostedSorted(p.data(), ps));
  PetscCall(nb.GhostedSorted(u.data(), us, 3));
  PetscCall(nb.GhostedSorted(mu.data(), mus));
  const Real eta2 = 0.01 * cfg.H() * cfg.H();
  impactsph_bench::ForceLoopWork work;
  double pairs = 0;
  PetscCall(Time(
      comm, o.warmup, o.repeats,
      [&]() {
        pairs = impactsph_bench::ForceLoop(cells, kernel, Vs.data(), ps.data(), us.data(),
                                           mus.data(), eta2, f.data(), work);
        return PetscErrorCode(0);
      },
      &t_force));

  // One SPH-like step end to end: ghost plan, neighbour search, volumes, the four ghosted
  // sorted fields, the momentum-shaped loop (what a time step costs between migrations).
  Timing t_step;
  PetscCall(Time(
      comm, o.warmup, o.repeats,
      [&]() {
        PetscFunctionBeginUser;
        PetscCall(nb.Rebuild(particles, domain));
        PetscCall(nb.Update(x_owned.data()));
        PetscCall(impactsph::ComputeVolumes(cells, kernel, V.data()));
        PetscCall(nb.GhostedSorted(V.data(), Vs));
        PetscCall(nb.GhostedSorted(p.data(), ps));
        PetscCall(nb.GhostedSorted(u.data(), us, 3));
        PetscCall(nb.GhostedSorted(mu.data(), mus));
        impactsph_bench::ForceLoop(cells, kernel, Vs.data(), ps.data(), us.data(), mus.data(), eta2,
                                   f.data(), work);
        PetscFunctionReturn(0);
      },
      &t_step));

  // Global figures.
  double loc[4] = {pairs, (double)nb.NumGhosts(), 0, 0}, glob[4];
  double swarm_bytes = 0;
  PetscCall(SwarmBytes(particles, &swarm_bytes));
  loc[2] = (double)nb.MemoryBytes() + swarm_bytes;
  loc[3] = PeakRssBytes() - rss_before;
  PetscCallMPI(MPI_Allreduce(loc, glob, 4, MPI_DOUBLE, MPI_SUM, comm));
  const double Nd = (double)N, P = (double)size;

  PetscCall(PetscPrintf(
      comm,
      "# impactsph-bench: %d^3 periodic lattice, h/dx = %g, R = 3h, %d cells per R, %d ranks\n",
      (int)o.n, (double)o.h_over_dx, domain.CellsPerRadius(), (int)size));
  PetscCall(PetscPrintf(comm, "particles %lld -\n", N));
  PetscCall(PetscPrintf(comm, "ranks %d -\n", (int)size));
  PetscCall(Line(comm, "neighbours_per_particle", glob[0] / Nd, "-"));
  PetscCall(Line(comm, "ghosts_per_particle", glob[1] / Nd, "-"));
  PetscCall(Line(comm, "volume_sum_rate", Nd / (P * t_vol.mean), "particles/s/core"));
  PetscCall(Line(comm, "volume_sum_rate_best", Nd / (P * t_vol.best), "particles/s/core"));
  PetscCall(Line(comm, "force_loop_rate", Nd / (P * t_force.mean), "particles/s/core"));
  PetscCall(Line(comm, "force_loop_rate_best", Nd / (P * t_force.best), "particles/s/core"));
  PetscCall(Line(comm, "step_rate", Nd / (P * t_step.mean), "particles/s/core"));
  PetscCall(Line(comm, "step_rate_best", Nd / (P * t_step.best), "particles/s/core"));
  // The same rates from CPU time: on a shared (oversubscribed) machine, wall time measures
  // the other jobs too; CPU time of the working thread is much less sensitive to them.
  PetscCall(Line(comm, "volume_sum_rate_cpu", Nd / (P * t_vol.cpu_mean), "particles/s/core"));
  PetscCall(Line(comm, "force_loop_rate_cpu", Nd / (P * t_force.cpu_mean), "particles/s/core"));
  PetscCall(Line(comm, "step_rate_cpu", Nd / (P * t_step.cpu_mean), "particles/s/core"));
  PetscCall(Line(comm, "volume_sum_time", t_vol.mean, "s"));
  PetscCall(Line(comm, "force_loop_time", t_force.mean, "s"));
  PetscCall(Line(comm, "step_time", t_step.mean, "s"));
  PetscCall(Line(comm, "neighbour_search_time", t_search.mean, "s"));
  PetscCall(Line(comm, "ghost_build_time", t_ghost_build.mean, "s"));
  PetscCall(Line(comm, "ghost_exchange_time", t_xchg_pos.mean, "s"));
  PetscCall(Line(comm, "ghost_exchange_scalar_time", t_xchg_scalar.mean, "s"));
  PetscCall(Line(comm, "ghosted_sorted_time", t_sorted.mean, "s"));
  PetscCall(Line(comm, "memory_per_particle", glob[3] / Nd, "B/particle"));
  PetscCall(Line(comm, "engine_bytes_per_particle", glob[2] / Nd, "B/particle"));
  if (o.checksum) {
    std::uint64_t cv, cf;
    PetscCall(Checksum(comm, n, id_owned.data(), V.data(), 1, &cv));
    PetscCall(Checksum(comm, n, id_owned.data(), f.data(), 3, &cf));
    PetscCall(PetscPrintf(comm, "volume_checksum %016llx -\n", (unsigned long long)cv));
    PetscCall(PetscPrintf(comm, "force_checksum %016llx -\n", (unsigned long long)cf));
  }
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, help));
  PetscCall(impactsph::RegisterLogEvents());
  PetscCall(RunBench());
  {  // full right-hand side of eq. (4), without and with surface tension (bench/rhs.cpp)
    PetscInt n = 40, repeats = 5;
    PetscBool rhs = PETSC_TRUE;
    PetscOptionsBegin(PETSC_COMM_WORLD, nullptr, "impactsph-bench rhs options", "impactsph-bench");
    PetscCall(OptionsBool("-bench_rhs", "Also time Scheme::Evaluate on a two-phase box", "bench",
                          rhs, &rhs, nullptr));
    PetscCall(PetscOptionsBoundedInt("-bench_rhs_n",
                                     "Lattice points per axis of the rhs box (even)", "bench", n,
                                     &n, nullptr, 8));
    PetscCall(PetscOptionsBoundedInt("-bench_rhs_repeats", "Timed Evaluate calls", "bench", repeats,
                                     &repeats, nullptr, 1));
    PetscOptionsEnd();
    if (rhs) {
      PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                            "# rhs: %d^3 periodic two-phase box (liquid slab in gas), h = dx\n",
                            (int)n));
      PetscCall(BenchRHS(PETSC_COMM_WORLD, n, repeats, PETSC_FALSE));
      PetscCall(BenchRHS(PETSC_COMM_WORLD, n, repeats, PETSC_TRUE));
    }
  }
  PetscCall(PetscFinalize());
  return 0;
}
