// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/verification/channel.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace impactsph {

PetscErrorCode Channel::Setup(MPI_Comm comm, Simulation &sim, Real width, PetscInt ncolumns) {
  PetscFunctionBeginUser;
  dx = sim.cfg.dx;
  L = width;
  columns = ncolumns;
  nlayer = std::ceil(sim.cfg.Radius() / dx);
  PetscCheck(columns * dx >= sim.cfg.Radius() + sim.cfg.Skin(), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-channel_columns %d too small: the periodic length must be >= 3h + skin",
             (int)columns);
  PetscCheck(columns <= 100000, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-channel_columns must be at most 100000 (a periodic channel needs a few), got %d",
             (int)columns);
  const Real lo[2] = {0, -nlayer * dx}, hi[2] = {columns * dx, L + nlayer * dx};
  const BoundaryKind bc[2] = {BoundaryKind::Periodic, BoundaryKind::Closed};
  PetscCall(sim.domain.Setup(comm, 2, lo, hi, bc, sim.cfg.Radius(), sim.cfg.Skin()));
  PetscFunctionReturn(0);
}

PetscErrorCode Channel::AddLayer(Simulation &sim, PetscInt phase, Real y0, Real y1,
                                 long long first_id, long long *count) const {
  PetscFunctionBeginUser;
  LatticeSpec s;
  s.dx = dx;
  s.lower[0] = 0;
  s.upper[0] = columns * dx;
  s.lower[1] = y0;
  s.upper[1] = y1;
  s.density = sim.materials.Get((int)phase).rho0;
  s.phase = phase;
  s.first_id = first_id;
  PetscCall(AddLattice(sim.particles, sim.domain, s, count));
  PetscFunctionReturn(0);
}

PetscErrorCode Channel::AddWalls(Simulation &sim, PetscInt wall, long long first_id,
                                 PetscInt *top_begin) const {
  PetscFunctionBeginUser;
  long long nw;
  PetscCall(AddLayer(sim, wall, -nlayer * dx, 0, first_id, &nw));
  if (top_begin) PetscCall(sim.particles.LocalSize(top_begin));
  PetscCall(AddLayer(sim, wall, L, L + nlayer * dx, first_id + nw, nullptr));
  PetscFunctionReturn(0);
}

PetscErrorCode ParticleMax(
    Simulation &sim, int nvalues, const std::function<bool(PetscInt phase)> &select,
    const std::function<PetscErrorCode(const Real *x, const Real *u, Real *v)> &values,
    Real *gmax) {
  PetscFunctionBeginUser;
  const int dim = sim.cfg.dim;
  PetscInt n;
  Real *x, *u;
  PetscInt *phase;
  PetscCall(sim.particles.LocalSize(&n));
  PetscCall(sim.particles.GetField(field::kPosition, &x));
  PetscCall(sim.particles.GetField(field::kVelocity, &u));
  PetscCall(sim.particles.GetField(field::kPhase, &phase));
  std::vector<Real> loc(nvalues, 0.0), v(nvalues);
  for (PetscInt i = 0; i < n; ++i) {
    if (!select(phase[i])) continue;
    PetscCall(values(x + dim * i, u + dim * i, v.data()));
    for (int k = 0; k < nvalues; ++k) loc[k] = std::max(loc[k], v[k]);
  }
  PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
  PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
  PetscCall(sim.particles.RestoreField(field::kPosition, &x));
  PetscCallMPI(MPI_Allreduce(loc.data(), gmax, nvalues, MPIU_REAL, MPI_MAX, sim.particles.Comm()));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
