// SPDX-License-Identifier: BSD-2-Clause
// Regular lattice of particles at cell centres x = lower + (i + 1/2) dx.
// Ids come from the lattice index, so they do not depend on the decomposition.
#pragma once
#include "impactsph/domain/domain.hpp"
#include "impactsph/particles/particles.hpp"

namespace impactsph {

struct LatticeSpec {
  Real lower[3] = {0, 0, 0}, upper[3] = {1, 1, 1};  // region filled [m]
  Real dx = 0.1;                                    // spacing [m]
  Real density = 1000;                              // rho0 [kg/m^3]: mass = rho0 dx^dim
  PetscInt phase = 0;
  GlobalId first_id = 0;  // id = first_id + lattice index
};

// Appends the lattice points owned by this rank to the swarm (collective).
// Sets position, velocity (0), mass, volume (dx^dim), density, pressure (0), phase, id.
// Returns the global number of lattice points in *count (may be null).
PetscErrorCode AddLattice(Particles &particles, const Domain &domain, const LatticeSpec &spec,
                          long long *count);

}  // namespace impactsph
