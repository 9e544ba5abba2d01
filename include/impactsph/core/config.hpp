// SPDX-License-Identifier: BSD-2-Clause
// Options common to every run: dimension, particle spacing, smoothing length, halo skin.
#pragma once
#include "impactsph/core/types.hpp"

namespace impactsph {

struct SphConfig {
  int dim = 3;
  Real dx = 1e-5;          // initial particle spacing [m]
  Real h_over_dx = 1.0;    // h = dx in the paper (Section 2.1)
  Real skin_over_h = 0.5;  // halo skin, covers the motion within one step
  Real H() const { return h_over_dx * dx; }
  Real Radius() const { return 3.0 * H(); }  // R = 3h, eq. (2)
  Real Skin() const { return skin_over_h * H(); }
};

// Reads -dim, -dx [m], -sph_h_over_dx, -halo_skin_over_h; errors name the option and range.
PetscErrorCode SphConfigFromOptions(MPI_Comm comm, SphConfig *cfg);

}  // namespace impactsph
