// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/impact/setup/geometry.hpp"

#include <cmath>

namespace impactsph {

Role ImpactGeometry::Classify(const Real x[3]) const {
  const Real r = std::sqrt(x[0] * x[0] + x[1] * x[1]), z = x[2];
  if (r >= Rout()) return Role::None;
  if (z < -wall) return Role::None;
  if (z < 0) return Role::Plate;                                     // substrate, no-slip
  if (z < H_out) return r < Rw() ? Role::Gas : Role::OutflowBuffer;  // air layer
  if (r >= Rin()) {
    if (z < H_out + wall) return Role::TopWall;  // slip wall above the air layer
    if (r < Rin() + wall && z < ZtopBuffer()) return Role::TopWall;  // the tube's own wall
    return Role::None;
  }
  if (z < Zin()) return Role::Gas;  // inside the tube
  if (z < ZtopBuffer()) return Role::InletBuffer;
  return Role::None;
}

}  // namespace impactsph
