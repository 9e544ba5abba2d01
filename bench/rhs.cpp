// SPDX-License-Identifier: BSD-2-Clause
// rhs_rate: owned particles per second per core through the whole right-hand side of
// eq. (4) (ghost refresh, cell list, volumes (3), EOS (7), pressure + viscous forces (5a, 5b),
// optionally surface tension (5c)) on a periodic n^3 box of two phases (a slab of liquid
// in gas, densities 1000 / 100 kg/m^3), h = dx, R = 3h.
#include "rhs.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "impactsph/cases/lattice.hpp"
#include "impactsph/core/log.hpp"
#include "impactsph/parallel/migrate.hpp"
#include "impactsph/physics/momentum.hpp"
#include "impactsph/scheme/scheme.hpp"
#include "impactsph/time/time_scheme.hpp"

using namespace impactsph;

PetscErrorCode BenchRHS(MPI_Comm comm, PetscInt n, PetscInt repeats, PetscBool st) {
  PetscFunctionBeginUser;
  PetscCall(
      PetscLogDefaultBegin());  // the per-event breakdown needs logging on (as -log_view does)
  PetscCall(RegisterLogEvents());
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  SphConfig cfg;
  cfg.dim = 3;
  cfg.dx = 1e-3 / n;
  Domain dom;
  const Real lo[3] = {0, 0, 0}, hi[3] = {n * cfg.dx, n * cfg.dx, n * cfg.dx};
  const BoundaryKind bc[3] = {BoundaryKind::Periodic, BoundaryKind::Periodic,
                              BoundaryKind::Periodic};
  PetscCall(dom.Setup(comm, 3, lo, hi, bc, cfg.Radius(), cfg.Skin()));
  Materials mat;
  Phase gas, liq;
  gas.name = "gas";
  gas.rho0 = 100;
  gas.mu = 1e-4;
  gas.c = 30;
  liq.name = "liquid";
  liq.rho0 = 1000;
  liq.mu = 1e-3;
  liq.c = 10;
  mat.SetPhases({gas, liq}, 0.05 * 1000 * 100, 3);
  if (st) mat.SetSurfaceTension(0, 1, 0.07);
  Particles P;
  PetscCall(P.Create(comm, 3));
  PetscCall(P.FinalizeFields());
  LatticeSpec s;
  s.dx = cfg.dx;
  for (int d = 0; d < 3; ++d) s.upper[d] = hi[d];
  s.upper[0] = 0.5 * hi[0];  // liquid slab x < L/2 (n even: whole planes)
  s.density = liq.rho0;
  s.phase = 1;
  long long nl = 0;
  PetscCall(AddLattice(P, dom, s, &nl));
  s.lower[0] = 0.5 * hi[0];
  s.upper[0] = hi[0];
  s.density = gas.rho0;
  s.phase = 0;
  s.first_id = nl;
  PetscCall(AddLattice(P, dom, s, nullptr));
  PetscCall(Migrate(P, dom, nullptr));
  Scheme scheme;
  TimeScheme time;  // -ts_type kdk: the Verlet skin's default 0, as in a run
  PetscCall(time.SetFromOptions(comm));
  PetscCall(scheme.Setup(cfg, dom, mat, time.Needs()));
  scheme.SetReuseState(
      false);  // every repeat at the same positions: time the units, not their skip
  PetscCall(scheme.Rebuild(P));
  PetscInt nloc;
  PetscCall(P.LocalSize(&nloc));
  Real *x;
  PetscCall(P.GetField(field::kPosition, &x));
  std::vector<Real> X(x, x + 3 * nloc), U(3 * nloc), A(3 * nloc);
  PetscCall(P.RestoreField(field::kPosition, &x));
  for (PetscInt i = 0; i < nloc; ++i) {  // a smooth shear so the viscous term is not zero
    U[3 * i] = 0.01 * std::sin(2 * M_PI * X[3 * i + 1] / hi[1]);
  }
  PetscCall(scheme.Evaluate(X.data(), U.data(), A.data()));  // warm-up
  const LogEvents &ev = Events();
  PetscEventPerfInfo before[5], after[5];
  const PetscLogEvent list[5] = {ev.neighbour_search, ev.ghost_update, ev.kernel_sums,
                                 ev.ghost_build, ev.migrate};
  for (int k = 0; k < 5; ++k) PetscCall(PetscLogEventGetPerfInfo(0, list[k], &before[k]));
  const auto &units = scheme.Units();  // each unit of the scheme has its own event
  std::vector<PetscEventPerfInfo> ubefore(units.size()), uafter(units.size());
  for (size_t k = 0; k < units.size(); ++k)
    PetscCall(PetscLogEventGetPerfInfo(0, units[k]->Event(), &ubefore[k]));
  PetscCallMPI(MPI_Barrier(comm));
  auto cpu = [] {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  };
  double t0 = MPI_Wtime(), c0 = cpu(), cbest = INFINITY;
  for (PetscInt r = 0; r < repeats; ++r) {
    scheme.ForgetNeighbourCandidates();  // a scan every evaluation, as after each migration (kdk:
                                         // one evaluation per step)
    const double c1 = cpu();
    PetscCall(scheme.Evaluate(X.data(), U.data(), A.data()));
    cbest = std::min(cbest, cpu() - c1);
  }
  double t = MPI_Wtime() - t0, tmax, c = cpu() - c0, cmax, cbest_max;
  PetscCallMPI(MPI_Allreduce(&t, &tmax, 1, MPI_DOUBLE, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(&c, &cmax, 1, MPI_DOUBLE, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(&cbest, &cbest_max, 1, MPI_DOUBLE, MPI_MAX, comm));
  for (int k = 0; k < 5; ++k) PetscCall(PetscLogEventGetPerfInfo(0, list[k], &after[k]));
  for (size_t k = 0; k < units.size(); ++k)
    PetscCall(PetscLogEventGetPerfInfo(0, units[k]->Event(), &uafter[k]));
  PetscInt N;
  PetscCall(P.GlobalSize(&N));
  const char *suffix = st ? "_surface_tension" : "";
  PetscCall(PetscPrintf(comm, "rhs_rate%s %.6e particles/s/core\n", suffix,
                        (double)N * repeats / (size * tmax)));
  // from the calling thread's CPU time (less sensitive to other jobs on a shared machine)
  PetscCall(PetscPrintf(comm, "rhs_rate%s_cpu %.6e particles/s/core\n", suffix,
                        (double)N * repeats / (size * cmax)));
  // from the fastest evaluation (the least disturbed by other jobs; the slowest rank's)
  PetscCall(PetscPrintf(comm, "rhs_rate%s_cpu_best %.6e particles/s/core\n", suffix,
                        (double)N / (size * cbest_max)));
  const char *names[2] = {"neighbour_search", "ghost_update"};
  for (int k = 0; k < 2; ++k) {
    double dt = (after[k].time - before[k].time) / repeats, dmax;
    PetscCallMPI(MPI_Allreduce(&dt, &dmax, 1, MPI_DOUBLE, MPI_MAX, comm));
    PetscCall(PetscPrintf(comm, "rhs%s_%s_time %.6e s\n", suffix, names[k], dmax));
  }
  for (size_t k = 0; k < units.size();
       ++k) {  // per unit (inclusive: its own ghost refreshes are in ghost_update too)
    double dt = (uafter[k].time - ubefore[k].time) / repeats, dmax;
    PetscCallMPI(MPI_Allreduce(&dt, &dmax, 1, MPI_DOUBLE, MPI_MAX, comm));
    PetscCall(PetscPrintf(comm, "rhs%s_unit_%s_time %.6e s\n", suffix, units[k]->Name(), dmax));
  }
  PetscCall(PetscPrintf(comm, "rhs%s_total_time %.6e s\n", suffix, tmax / repeats));
  {  // three evaluations per particle set, as the stages of an rk 3 step: the second and third
     // filter the first one's Verlet candidates (-neighbour_verlet_skin)
    for (int k = 0; k < 3; ++k)
      PetscCall(scheme.Evaluate(X.data(), U.data(), A.data()));  // the pattern's warm-up
    PetscCallMPI(MPI_Barrier(comm));
    const PetscInt n3 = 3 * ((repeats + 2) / 3);
    double s0 = MPI_Wtime(), d0 = cpu();
    for (PetscInt r = 0; r < n3; ++r) {
      if (r % 3 == 0) scheme.ForgetNeighbourCandidates();
      PetscCall(scheme.Evaluate(X.data(), U.data(), A.data()));
    }
    double s = MPI_Wtime() - s0, smax, d = cpu() - d0, dmax;
    PetscCallMPI(MPI_Allreduce(&s, &smax, 1, MPI_DOUBLE, MPI_MAX, comm));
    PetscCallMPI(MPI_Allreduce(&d, &dmax, 1, MPI_DOUBLE, MPI_MAX, comm));
    PetscCall(PetscPrintf(comm, "rhs_rate%s_three_stages %.6e particles/s/core\n", suffix,
                          (double)N * n3 / (size * smax)));
    PetscCall(PetscPrintf(comm, "rhs_rate%s_three_stages_cpu %.6e particles/s/core\n", suffix,
                          (double)N * n3 / (size * dmax)));
  }
  {  // the wide passes (the scan's rows, the kept lists, the pressure-viscous pairs: AVX-512 or
     // AVX2 where the CPU has them) against the portable ones (the same bits), alternating
     // evaluation by evaluation so that both see the same load on a shared machine
    const bool wide_rows = CellList::UseWideRows(true), wide_pairs = UseWidePairScale(true);
    const bool avx2 = CellList::UseWideRows(true, true) && UseWidePairScale(true, true);
    double c[3] = {0, 0, 0}, cmax3[3];  // portable, AVX2, widest
    for (PetscInt r = 0; r < 3 * repeats; ++r) {
      const int form = 2 - r % 3;
      CellList::UseWideRows(form > 0, form == 1);
      UseWidePairScale(form > 0, form == 1);
      scheme.ForgetNeighbourCandidates();
      const double c1 = cpu();
      PetscCall(scheme.Evaluate(X.data(), U.data(), A.data()));
      c[form] += cpu() - c1;
    }
    CellList::UseWideRows(true);
    UseWidePairScale(true);
    PetscCallMPI(MPI_Allreduce(c, cmax3, 3, MPI_DOUBLE, MPI_MAX, comm));
    if (wide_rows || wide_pairs)
      PetscCall(PetscPrintf(comm, "rhs%s_time_wide_over_portable_cpu %.4f -\n", suffix,
                            cmax3[2] / cmax3[0]));
    if (avx2)
      PetscCall(PetscPrintf(comm, "rhs%s_time_avx2_over_portable_cpu %.4f -\n", suffix,
                            cmax3[1] / cmax3[0]));
  }
  PetscFunctionReturn(0);
}
