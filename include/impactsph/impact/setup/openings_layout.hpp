// SPDX-License-Identifier: BSD-2-Clause
// The openings of Figure 2 (Section 2.2) as the boundary units take them: the inlet plane
// z_in = H_out + H_in across the tube (r < D_in/2), under the inlet buffer up to z_in + the
// buffer's height; the outflow through r = D_w/2 in the air layer (z < H_out), and the
// removal of particles beyond the outflow buffer, r > D_w/2 + its width.
#pragma once
#include "impactsph/boundary/openings.hpp"
#include "impactsph/impact/setup/geometry.hpp"

namespace impactsph {

inline OpeningsLayout ImpactOpeningsLayout(const ImpactGeometry &g) {
  OpeningsLayout o;
  o.dx = g.dx;
  o.inlet.plane = g.Zin();
  o.inlet.radius = g.Rin();
  o.inlet.top = g.ZtopBuffer();
  o.outflow.radius = g.Rw();
  o.outflow.below = g.H_out;
  o.outflow.removal = g.Rout();
  return o;
}

}  // namespace impactsph
