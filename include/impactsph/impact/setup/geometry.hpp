// SPDX-License-Identifier: BSD-2-Clause
// The domain of Figure 2 and Table 1 (axis z normal to the plate, plate surface z = 0):
// a circular no-slip plate of diameter D_w, an air layer of thickness H_out closed by a
// slip wall, an inlet tube of diameter D_in and length H_in through the top wall with its
// own (slip) wall, an inlet buffer above the tube, and an outflow buffer ring beyond
// r = D_w/2 from which particles leave at r = D_w/2 + buffer.
#pragma once
#include <cmath>

#include "impactsph/core/types.hpp"

namespace impactsph {

enum class Role { None = 0, Plate, TopWall, Gas, InletBuffer, OutflowBuffer };

struct ImpactGeometry {
  Real D_in = 0.05e-3, D_w = 0.12e-3, H_in = 0.03e-3,
       H_out = 0.03e-3;  // Table 1, real conditions [m]
  Real dx = 2.5e-6;      // [m]
  Real wall = 7.5e-6;    // wall thickness, >= R [m]
  Real outflow = 1e-5;   // outflow buffer width [m]
  Real inlet = 1e-5;     // inlet buffer height [m]

  Real Rw() const { return 0.5 * D_w; }
  Real Rin() const { return 0.5 * D_in; }
  Real Rout() const { return Rw() + outflow; }  // particles beyond are removed
  Real Zin() const { return H_out + H_in; }     // inlet plane (tube top)
  Real ZtopBuffer() const { return Zin() + inlet; }
  // Box of the Domain (closed on every axis).
  void Box(Real lo[3], Real hi[3]) const {
    lo[0] = lo[1] = -(Rout() + wall);
    hi[0] = hi[1] = Rout() + wall;
    lo[2] = -wall;
    hi[2] = ZtopBuffer() + 2 * dx;
  }
  // The top wall's discrete surface: its first particle layer (the lattice planes
  // z = -wall + (k + 1/2) dx, the first at or above H_out) minus dx/2. Equal to H_out when
  // H_out + wall is a whole number of dx (the sand cases); otherwise up to dx above it (the
  // validation cases: H_out = 7.58 dx at D0/dx 10 gives 8 dx), which is where the gas meets the
  // wall.
  Real TopSurface() const {
    const Real k = std::ceil((H_out + wall) / dx - 0.5 - 1e-9);
    return -wall + k * dx;
  }
  Role Classify(const Real x[3]) const;
  bool Removed(const Real x[3]) const { return x[0] * x[0] + x[1] * x[1] > Rout() * Rout(); }
};

}  // namespace impactsph
