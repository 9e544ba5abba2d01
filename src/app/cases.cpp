// SPDX-License-Identifier: BSD-2-Clause
// The cases the application runs (-case NAME), from the impact package and the verification
// cases; adding a case adds one entry here.
#include "cases.hpp"

#include "impactsph/impact/case/run_impact.hpp"
#include "impactsph/verification/cases.hpp"

namespace impactsph {

const std::vector<CaseEntry> &Cases() {
  static const std::vector<CaseEntry> cases = {
      {"operator-demo", "kernel sums on a periodic lattice, with their errors",
       RunOperatorDemoCase},
      {"impact", "viscous droplet (molten sand) impacting a no-slip plate in a gas (Section 4)",
       RunImpact},
      {"poiseuille-2d", "body-force driven flow between no-slip plates vs the series solution",
       RunPoiseuille2D},
      {"square-droplet-2d",
       "square of liquid in gas relaxing to a circle: Laplace pressure sigma/R",
       RunSquareDroplet2D},
      {"square-droplet-3d",
       "cube of liquid in gas relaxing to a sphere: Laplace pressure 2 sigma/R",
       RunSquareDroplet3D},
      {"oscillating-droplet-2d",
       "circle of liquid in gas oscillating in mode n at small amplitude vs the two-fluid viscous "
       "mode",
       RunOscillatingDroplet2D},
      {"oscillating-droplet-3d",
       "sphere of liquid in gas oscillating in mode 2 at small amplitude vs the two-fluid viscous "
       "mode",
       RunOscillatingDroplet3D},
      {"capillary-wave-2d",
       "slab of liquid in gas whose planar interfaces oscillate at small amplitude vs the viscous "
       "dispersion relation",
       RunCapillaryWave2D},
      {"couette-2d", "shear flow between a fixed and a moving no-slip plate vs the series solution",
       RunCouette2D},
      {"taylor-green-2d", "decaying periodic vortex array vs the exact exponential decay",
       RunTaylorGreen2D},
      {"two-phase-poiseuille-2d",
       "two fluid layers of different viscosity between no-slip plates vs the steady profile",
       RunTwoPhasePoiseuille2D},
      {"hydrostatic-2d", "fluid column at rest in a walled tank under gravity vs p = rho g (H - y)",
       RunHydrostatic2D},
  };
  return cases;
}

}  // namespace impactsph
