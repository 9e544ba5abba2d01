// The options that shape the impact's geometry, recorded for checkpoints and packed states
// (io/run_identity.hpp): LoadCheckpoint compares them with the file's. Changes no number.
#include "impact_case.hpp"
#include "impactsph/io/run_identity.hpp"

namespace impactsph {

void RecordImpactGeometry(const ImpactGeometry &g, Real D0, Real resolution, int shape, const Real angles[2], Real theta_deg,
                          Real gap_over_dx, int lattice) {
  AddGeometryOption("-impact_D_in", g.D_in, true);
  AddGeometryOption("-impact_D_w", g.D_w, true);
  AddGeometryOption("-impact_H_in", g.H_in, true);
  AddGeometryOption("-impact_H_out", g.H_out, true);
  AddGeometryOption("-impact_lattice", lattice, true);
  AddGeometryOption("-impact_D0", D0, false);
  AddGeometryOption("-impact_resolution", resolution, false);
  AddGeometryOption("-impact_shape", shape, false);
  AddGeometryOption("-impact_cube_angles[0]", angles[0], false);
  AddGeometryOption("-impact_cube_angles[1]", angles[1], false);
  AddGeometryOption("-impact_theta", theta_deg, false);
  AddGeometryOption("-impact_gap", gap_over_dx, false);
}

}  // namespace impactsph
