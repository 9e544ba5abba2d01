// SPDX-License-Identifier: BSD-2-Clause
// What a checkpoint or packed state records of the impact (io/run_identity.hpp): the options
// that shape the geometry and the physics a restart must continue with; LoadCheckpoint
// compares them with the file's. Changes no number.
#include "impact_case.hpp"
#include "impactsph/io/run_identity.hpp"

namespace impactsph {

void RecordImpactIdentity(const ImpactParams &P, const Materials &mat) {
  const ImpactGeometry &g = P.g;
  AddGeometryOption("-impact_D_in", g.D_in, true);
  AddGeometryOption("-impact_D_w", g.D_w, true);
  AddGeometryOption("-impact_H_in", g.H_in, true);
  AddGeometryOption("-impact_H_out", g.H_out, true);
  AddGeometryOption("-impact_lattice", (Real)P.lattice, true, kLatticeKindNames);
  // The stage before the shape: a packing has no droplet, and the stage says why.
  AddGeometryOption("-impact_stage", (Real)P.stage, false, kStageNames);
  AddGeometryOption("-impact_D0", P.D0, false);
  AddGeometryOption("-impact_resolution", P.resolution, false);
  AddGeometryOption("-impact_shape", (Real)P.shape, false, kImpactShapeNames);
  AddGeometryOption("-impact_cube_angles[0]", P.angles[0], false);
  AddGeometryOption("-impact_cube_angles[1]", P.angles[1], false);
  AddGeometryOption("-impact_theta", P.theta_deg, false);
  AddGeometryOption("-impact_gap", P.gap_over_dx, false);
  // The physics (a packed state, gas only, is reused across them: these are not of the domain).
  AddGeometryOption("-impact_U0", P.U0, false);
  AddGeometryOption("-impact_inlet_ratio", P.inlet_ratio, false);
  AddGeometryOption("-p_back", mat.BackgroundPressure(), false);
  for (int d = 0; d < 3; ++d)
    AddGeometryOption("-gravity[" + std::to_string(d) + "]", mat.Gravity()[d], false);
  for (int a = 0; a < mat.NumPhases(); ++a)
    for (int b = a + 1; b < mat.NumPhases(); ++b)
      AddGeometryOption("-sigma_" + mat.Get(a).name + "_" + mat.Get(b).name, mat.Sigma(a, b),
                        false);
}

}  // namespace impactsph
