// SPDX-License-Identifier: BSD-2-Clause
// Initial particle arrangements of Section 2.3 filling the geometry of Figure 2:
// a regular (Cartesian) lattice or the cylindrical lattice (concentric circles separated
// by dx radially and azimuthally). Ids come from the (layer, point) index, so they do
// not depend on the decomposition.
#pragma once
#include <array>
#include <vector>

#include "impactsph/domain/domain.hpp"
#include "impactsph/impact/setup/geometry.hpp"
#include "impactsph/impact/setup/shape.hpp"
#include "impactsph/particles/particles.hpp"

namespace impactsph {

enum class LatticeKind { Cartesian = 0, Cylindrical = 1 };
extern const char *const kLatticeKindNames[];

struct PhaseRoles {
  PetscInt gas = 0, plate = 1, top = 2;
  Real rho_gas = 1, rho_plate = 1, rho_top = 1;  // [kg/m^3]
};

struct Placement {
  std::vector<std::array<Real, 2>> layer;  // in-plane pattern of one layer [m]
  std::vector<std::array<Real, 2>> inlet;  // its points inside the tube (new inlet layers)
  Real top_inlet_z = 0;                    // z of the highest inlet-buffer layer [m]
  GlobalId next_id = 0;                    // first id free after the initial particles
};

// In-plane pattern covering the disc r < radius.
std::vector<std::array<Real, 2>> LayerPattern(LatticeKind kind, Real dx, Real radius);

// placement->layer and ->inlet for geometry g (what FillImpactDomain sets; a restart or a
// packed state needs them to create the next inlet layers).
void SetLayerPatterns(LatticeKind kind, const ImpactGeometry &g, Placement *placement);

// Appends this rank's particles of every role (collective); inlet buffer particles move
// with velocity (0, 0, -inlet_speed). Walls are phases plate/top, the rest gas. Masses are
// rho0 * particle_volume (LatticeParticleVolume in kernel/quintic.hpp for the Cartesian lattice).
PetscErrorCode FillImpactDomain(Particles &particles, const Domain &domain, const ImpactGeometry &g,
                                LatticeKind kind, const PhaseRoles &roles, Real inlet_speed,
                                Real particle_volume, Placement *placement);

// Section 2.3, last step: the droplet painted into the placed gas. The centre moves by the
// quarter-dx search that keeps the lattice volume nearest nominal (shape's centre is
// updated); interior gas particles inside the shape take the droplet's phase, density rho_d
// [kg/m^3] and velocity u0 [m/s], with m = rho_d V (each keeps its volume).
// The centre moves by given_shift [dx] when not null, else by the best-volume offset
// (DropletShape::BestCentreShift) in x, y and, if search_z, z; shift [dx] returns the one
// used. *volume_error: |lattice volume / nominal - 1|. Collective.
PetscErrorCode PlaceDroplet(Particles &particles, DropletShape &shape, PetscInt gas, PetscInt drop,
                            Real rho_d, const Real u0[3], Real dx, const Real *given_shift,
                            bool search_z, Real shift[3], Real *volume_error);

}  // namespace impactsph
