// Checks and records of the impact set-up that do not change its numbers: the droplet must
// fit the domain of Figure 2 (the plate, the air layer under the top wall and the inlet tube),
// and the options that shape the geometry are recorded for checkpoints and packed states
// (io/run_identity.hpp).
#pragma once
#include "impactsph/impact_setup/geometry.hpp"
#include "impactsph/impact_setup/shape.hpp"

namespace impactsph {

// The droplet (its centre set) must keep at least dx from the plate's edge r = D_w/2 (else
// the outflow buffer cuts it), from the top wall z = H_out outside the tube (r > D_in/2) and
// from the tube wall r = D_in/2 where it reaches into the tube. An error naming the options
// and the size they need otherwise. Collective (same values on every rank).
PetscErrorCode CheckDropletFits(MPI_Comm comm, const ImpactGeometry &g, const DropletShape &shape, Real D0);

// Records the geometry options: the domain (-impact_D_in, _D_w, _H_in, _H_out, _lattice)
// and the droplet (-impact_D0, _resolution, _shape, _cube_angles, _theta, _gap).
void RecordImpactGeometry(const ImpactGeometry &g, Real D0, Real resolution, int shape, const Real angles[2], Real theta_deg,
                          Real gap_over_dx, int lattice);

}  // namespace impactsph
