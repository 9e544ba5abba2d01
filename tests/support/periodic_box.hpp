// SPDX-License-Identifier: BSD-2-Clause
// Shared set-up of the physics and time-integration tests: a fully periodic box filled
// with a regular lattice (no walls, no gravity), an optional disc/ball of a second phase,
// and reproducible initial velocities, driven through Simulation / Integrator; plus an
// all-rank gather of the particle state by id.
#pragma once
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "impactsph/cases/setup.hpp"
#include "particle_fixture.hpp"

namespace impactsph_test {

using impactsph::Phase;
using impactsph::Simulation;

enum class InitialVelocity { Random, Shear, TaylorGreen };

struct BoxProblem {
  int dim = 2;
  int n = 24;    // particles per axis
  Real L = 1.0;  // box side [m]
  std::vector<Phase> phases;
  Real p_back = 0;       // [Pa]
  Real sigma = 0;        // surface tension between phases 0 and 1 [N/m]
  Real disc_radius = 0;  // phase 1 inside |x - centre| < disc_radius [m] (0: one phase)
  InitialVelocity init = InitialVelocity::Random;
  Real U = 1.0;                    // velocity amplitude [m/s]
  const int *proc_grid = nullptr;  // -da_processors_x/y/z for this run (null: PETSc decides)
};

// Two fluids with equal rho0 c^2 (eq. 8) and Gamma = p_back / (rho0 c^2) = 0.05 (eq. 9):
// heavy (rho0 1000, nu 1e-3) and light (rho0 100, nu 1e-4), c >= 10 U for U = 1 m/s.
inline BoxProblem TwoPhaseBox(Real sigma) {
  BoxProblem b;
  Phase heavy, light;
  heavy.name = "heavy";
  heavy.rho0 = 1000;
  heavy.mu = 1.0;
  heavy.c = 10;
  light.name = "light";
  light.rho0 = 100;
  light.mu = 0.01;
  light.c = 10 * std::sqrt(10.0);
  b.phases = {heavy, light};
  b.p_back = 0.05 * heavy.rho0 * heavy.c * heavy.c;
  b.sigma = sigma;
  b.disc_radius = 0.25 * b.L;
  b.init = InitialVelocity::Random;
  b.U = 1.0;
  return b;
}

// Builds the whole simulation on comm: domain, materials, lattice, velocities, scheme and
// integrator (Integrator::Setup reads the TS options present now). Collective.
inline PetscErrorCode SetupBox(MPI_Comm comm, const BoxProblem &b, Simulation *sim, Real max_time) {
  PetscFunctionBeginUser;
  namespace f = impactsph::field;
  const int dim = b.dim;
  sim->cfg.dim = dim;
  sim->cfg.dx = b.L / b.n;
  if (b.proc_grid) {
    PetscCall(SetProcessGrid(dim, b.proc_grid));
  } else {
    const int none[3] = {0, 0, 0};
    PetscCall(SetProcessGrid(dim, none));
  }
  const Real lo[3] = {0, 0, 0}, hi[3] = {b.L, b.L, b.L};
  const impactsph::BoundaryKind bc[3] = {impactsph::BoundaryKind::Periodic,
                                         impactsph::BoundaryKind::Periodic,
                                         impactsph::BoundaryKind::Periodic};
  PetscCall(sim->domain.Setup(comm, dim, lo, hi, bc, sim->cfg.Radius(), sim->cfg.Skin()));
  sim->materials.SetPhases(b.phases, b.p_back, dim);
  if (b.sigma > 0) sim->materials.SetSurfaceTension(0, 1, b.sigma);
  PetscCall(sim->particles.Create(comm, dim));
  PetscCall(sim->time.SetFromOptions(comm));
  PetscCall(sim->time.RegisterFields(sim->particles));
  PetscCall(sim->particles.FinalizeFields());
  impactsph::LatticeSpec s;
  for (int d = 0; d < dim; ++d) {
    s.lower[d] = 0;
    s.upper[d] = b.L;
  }
  s.dx = sim->cfg.dx;
  s.density = b.phases[0].rho0;
  s.phase = 0;
  PetscCall(impactsph::AddLattice(sim->particles, sim->domain, s, nullptr));
  PetscInt n;
  PetscCall(sim->particles.LocalSize(&n));
  Real *x, *u, *m, *V, *rho;
  PetscInt *phase;
  GlobalId *id;
  PetscCall(sim->particles.GetField(f::kPosition, &x));
  PetscCall(sim->particles.GetField(f::kVelocity, &u));
  PetscCall(sim->particles.GetField(f::kMass, &m));
  PetscCall(sim->particles.GetField(f::kVolume, &V));
  PetscCall(sim->particles.GetField(f::kDensity, &rho));
  PetscCall(sim->particles.GetField(f::kPhase, &phase));
  PetscCall(sim->particles.GetField(f::kId, &id));
  for (PetscInt i = 0; i < n; ++i) {
    Real r2 = 0;
    for (int d = 0; d < dim; ++d) r2 += (x[dim * i + d] - 0.5 * b.L) * (x[dim * i + d] - 0.5 * b.L);
    if (b.disc_radius > 0 && r2 < b.disc_radius * b.disc_radius) {
      phase[i] = 1;
      rho[i] = b.phases[1].rho0;
      m[i] = rho[i] * V[i];
    }
    for (int d = 0; d < dim; ++d) {
      const Real k = 2 * M_PI / b.L, X = x[dim * i], Y = x[dim * i + 1];
      if (b.init == InitialVelocity::Random)
        u[dim * i + d] = b.U * Symmetric((std::uint64_t)id[i], (std::uint64_t)d);
      else if (b.init == InitialVelocity::Shear)
        u[dim * i + d] = d == 0 ? b.U * std::sin(k * Y) : 0.0;
      else  // Taylor-Green: u = -U cos(kx) sin(ky), v = U sin(kx) cos(ky) (w = 0)
        u[dim * i + d] = d == 0   ? -b.U * std::cos(k * X) * std::sin(k * Y)
                         : d == 1 ? b.U * std::sin(k * X) * std::cos(k * Y)
                                  : 0.0;
    }
  }
  PetscCall(sim->particles.RestoreField(f::kId, &id));
  PetscCall(sim->particles.RestoreField(f::kPhase, &phase));
  PetscCall(sim->particles.RestoreField(f::kDensity, &rho));
  PetscCall(sim->particles.RestoreField(f::kVolume, &V));
  PetscCall(sim->particles.RestoreField(f::kMass, &m));
  PetscCall(sim->particles.RestoreField(f::kVelocity, &u));
  PetscCall(sim->particles.RestoreField(f::kPosition, &x));
  PetscCall(sim->scheme.Setup(sim->cfg, sim->domain, sim->materials, sim->time.Needs()));
  PetscCall(sim->integrator.Setup(sim->particles, sim->domain, sim->scheme, sim->time, max_time));
  PetscFunctionReturn(0);
}

// The particle state of every rank, gathered to every rank and sorted by id.
struct State {
  int dim = 2;
  std::vector<GlobalId> id;
  std::vector<PetscInt> phase;
  std::vector<Real> x, u;  // dim per particle
  std::vector<Real> m;
};

inline PetscErrorCode GatherState(const impactsph::Particles &p, State *s) {
  PetscFunctionBeginUser;
  namespace f = impactsph::field;
  MPI_Comm comm = p.Comm();
  const int dim = p.Dim();
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscInt n;
  PetscCall(p.LocalSize(&n));
  Real *x, *u, *m;
  PetscInt *ph;
  GlobalId *id;
  PetscCall(p.GetField(f::kPosition, &x));
  PetscCall(p.GetField(f::kVelocity, &u));
  PetscCall(p.GetField(f::kMass, &m));
  PetscCall(p.GetField(f::kPhase, &ph));
  PetscCall(p.GetField(f::kId, &id));
  // One record of doubles per particle: id and phase are exact as doubles (< 2^53).
  const int w = 3 + 2 * dim;
  std::vector<double> rec((size_t)n * w);
  for (PetscInt i = 0; i < n; ++i) {
    double *r = &rec[(size_t)i * w];
    r[0] = (double)id[i];
    r[1] = (double)ph[i];
    r[2] = m[i];
    for (int d = 0; d < dim; ++d) {
      r[3 + d] = x[dim * i + d];
      r[3 + dim + d] = u[dim * i + d];
    }
  }
  PetscCall(p.RestoreField(f::kId, &id));
  PetscCall(p.RestoreField(f::kPhase, &ph));
  PetscCall(p.RestoreField(f::kMass, &m));
  PetscCall(p.RestoreField(f::kVelocity, &u));
  PetscCall(p.RestoreField(f::kPosition, &x));
  int ln = (int)n * w;
  std::vector<int> counts(size), displs(size, 0);
  PetscCallMPI(MPI_Allgather(&ln, 1, MPI_INT, counts.data(), 1, MPI_INT, comm));
  for (int r = 1; r < size; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  const int total = (displs[size - 1] + counts[size - 1]) / w;
  std::vector<double> all((size_t)total * w);
  PetscCallMPI(MPI_Allgatherv(rec.data(), ln, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                              MPI_DOUBLE, comm));
  std::vector<int> perm(total);
  std::iota(perm.begin(), perm.end(), 0);
  std::sort(perm.begin(), perm.end(),
            [&](int a, int b) { return all[(size_t)a * w] < all[(size_t)b * w]; });
  s->dim = dim;
  s->id.resize(total);
  s->phase.resize(total);
  s->m.resize(total);
  s->x.resize((size_t)total * dim);
  s->u.resize((size_t)total * dim);
  for (int k = 0; k < total; ++k) {
    const double *r = &all[(size_t)perm[k] * w];
    s->id[k] = (GlobalId)r[0];
    s->phase[k] = (PetscInt)r[1];
    s->m[k] = r[2];
    for (int d = 0; d < dim; ++d) {
      s->x[(size_t)dim * k + d] = r[3 + d];
      s->u[(size_t)dim * k + d] = r[3 + dim + d];
    }
  }
  PetscFunctionReturn(0);
}

// Total momentum sum_a m_a u_a and its scale sum_a m_a |u_a| (local sums + MPI_Allreduce).
inline PetscErrorCode Momentum(const impactsph::Particles &p, Real P[3], Real *scale) {
  PetscFunctionBeginUser;
  namespace f = impactsph::field;
  const int dim = p.Dim();
  PetscInt n;
  PetscCall(p.LocalSize(&n));
  Real *u, *m;
  PetscCall(p.GetField(f::kVelocity, &u));
  PetscCall(p.GetField(f::kMass, &m));
  Real loc[4] = {0, 0, 0, 0};
  for (PetscInt i = 0; i < n; ++i) {
    Real s2 = 0;
    for (int d = 0; d < dim; ++d) {
      loc[d] += m[i] * u[dim * i + d];
      s2 += u[dim * i + d] * u[dim * i + d];
    }
    loc[3] += m[i] * std::sqrt(s2);
  }
  PetscCall(p.RestoreField(f::kMass, &m));
  PetscCall(p.RestoreField(f::kVelocity, &u));
  Real glob[4];
  PetscCallMPI(MPI_Allreduce(loc, glob, 4, MPIU_REAL, MPI_SUM, p.Comm()));
  for (int d = 0; d < 3; ++d) P[d] = glob[d];
  *scale = glob[3];
  PetscFunctionReturn(0);
}

}  // namespace impactsph_test
