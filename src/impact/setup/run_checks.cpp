// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/impact/setup/run_checks.hpp"

#include <algorithm>
#include <cmath>

namespace impactsph {

PetscErrorCode CheckDropletFits(MPI_Comm comm, const ImpactGeometry &g, const DropletShape &shape,
                                Real D0) {
  PetscFunctionBeginUser;
  const Real dx = g.dx, r_tube = g.Rin() - dx;
  Real r_max = 0,
       z_outside = -INFINITY;  // largest distance from the axis; highest point beyond r_tube
  if (shape.Kind() == ShapeKind::Sphere) {
    const Real *c = shape.Centre(), R = 0.5 * D0, rc = std::hypot(c[0], c[1]);
    r_max = rc + R;
    if (r_max > r_tube) {  // the sphere's highest point at a distance >= r_tube from the axis
      const Real d = std::max<Real>(r_tube - rc, 0);
      z_outside = c[2] + (d < R ? std::sqrt(R * R - d * d) : 0);
    }
  } else {
    for (const auto &v : shape.Vertices()) {
      const Real r = std::hypot(v[0], v[1]);
      r_max = std::max(r_max, r);
      if (r > r_tube) z_outside = std::max(z_outside, v[2]);
    }
  }
  PetscCheck(r_max <= g.Rw() - dx, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "the droplet (%g m from the axis) does not fit the plate: need -impact_D_w >= %g m "
             "(droplet + dx each side), got %g m",
             (double)r_max, (double)(2 * (r_max + dx)), (double)g.D_w);
  PetscCheck(
      z_outside <= g.H_out - dx, comm, PETSC_ERR_ARG_OUTOFRANGE,
      "the droplet does not fit the air layer and the inlet tube: outside r = -impact_D_in/2 - dx "
      "= %g m it reaches z = %g m, "
      "above -impact_H_out - dx = %g m; raise -impact_H_out or widen -impact_D_in (now %g m, %g m)",
      (double)r_tube, (double)z_outside, (double)(g.H_out - dx), (double)g.H_out, (double)g.D_in);
  PetscFunctionReturn(0);
}

}  // namespace impactsph
