// SPDX-License-Identifier: BSD-2-Clause
// A check of the impact set-up that changes none of its numbers: the droplet must fit the
// domain of Figure 2 (the plate, the air layer under the top wall and the inlet tube).
#pragma once
#include "impactsph/impact/setup/geometry.hpp"
#include "impactsph/impact/setup/shape.hpp"

namespace impactsph {

// The droplet (its centre set) must keep at least dx from the plate's edge r = D_w/2 (else
// the outflow buffer cuts it), from the top wall z = H_out outside the tube (r > D_in/2) and
// from the tube wall r = D_in/2 where it reaches into the tube. An error naming the options
// and the size they need otherwise. Collective (same values on every rank).
PetscErrorCode CheckDropletFits(MPI_Comm comm, const ImpactGeometry &g, const DropletShape &shape,
                                Real D0);

}  // namespace impactsph
