// SPDX-License-Identifier: BSD-2-Clause
// The plane channel of the Poiseuille and Couette verification flows (verification.md):
// periodic along x over `columns` particles, fluid in 0 <= y <= L between closed walls
// nlayer = ceil(3h / dx) particles deep, so the wall extrapolation sees a full kernel.
#pragma once
#include <functional>

#include "impactsph/cases/setup.hpp"

namespace impactsph {

struct Channel {
  Real dx = 0, L = 0, nlayer = 0;
  PetscInt columns = 0;
  // Checks -channel_columns (the periodic length must hold 3h + skin) and sets the domain
  // [0, columns dx] x [-nlayer dx, L + nlayer dx], periodic in x, closed in y. Collective.
  PetscErrorCode Setup(MPI_Comm comm, Simulation &sim, Real width, PetscInt ncolumns);
  // Lattice of `phase` (at its rho0) over the columns and y0 <= y < y1, ids from first_id;
  // the global count in *count (may be null). Collective.
  PetscErrorCode AddLayer(Simulation &sim, PetscInt phase, Real y0, Real y1, long long first_id,
                          long long *count) const;
  // The wall layers below y = 0 and above y = L, ids from first_id; *top_begin (may be null)
  // is the local index of the first top-wall particle. Collective.
  PetscErrorCode AddWalls(Simulation &sim, PetscInt wall, long long first_id,
                          PetscInt *top_begin) const;
};

// gmax[k] = max(0, max over the particles with select(phase) of v[k]), k < nvalues, where
// values(x, u, v) fills v from the particle's position and velocity (dim entries each),
// called in local order. Collective (MPI_MAX).
PetscErrorCode ParticleMax(
    Simulation &sim, int nvalues, const std::function<bool(PetscInt phase)> &select,
    const std::function<PetscErrorCode(const Real *x, const Real *u, Real *v)> &values, Real *gmax);

}  // namespace impactsph
