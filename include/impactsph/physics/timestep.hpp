// SPDX-License-Identifier: BSD-2-Clause
// Adaptive time step of eq. (10): convection, viscosity, surface tension, acceleration.
#pragma once
#include <algorithm>
#include <cmath>

#include "impactsph/core/types.hpp"

namespace impactsph {

struct TimeStepConstants {
  // C1..C4 of eq. (10). The paper's C2 is 0.25; with the midpoint rule, no-slip walls
  // and the lattice-exact viscous K, Poiseuille flow at h = dx blows up at C2 = 0.25
  // and 0.2 and is stable at 0.15: the default is 0.125 (-ts_sph_C2 0.25 restores it).
  // (Measured with rk 2b; under the default rk 3 the main job is stable at 0.25.)
  Real C[4] = {0.5, 0.125, 0.25, 0.5};
};

enum TimeStepTerm { kConvection = 0, kViscosity = 1, kSurfaceTension = 2, kAcceleration = 3 };

struct TimeStepLimit {
  Real dt = INFINITY;  // [s]
  int binding = -1;    // TimeStepTerm that set dt
  void Min(Real cand, int term) {
    if (cand < dt) {
      dt = cand;
      binding = term;
    }
  }
};

// The four bounds of eq. (10), each owned by the unit whose physics it limits (physics/
// terms.hpp): h [m], |u| [m/s], c [m/s], nu [m^2/s], rho [kg/m^3], sigma [N/m], |a| [m/s^2].
inline Real ConvectionStep(const TimeStepConstants &k, Real h, Real speed, Real c) {
  return k.C[0] * h / (speed + c);
}
inline Real ViscousStep(const TimeStepConstants &k, Real h, Real nu) { return k.C[1] * h * h / nu; }
inline Real SurfaceTensionStep(const TimeStepConstants &k, Real h, Real rho, Real sigma) {
  return k.C[2] * std::sqrt(rho * h * h * h / (2.0 * M_PI * sigma));
}
inline Real AccelerationStep(const TimeStepConstants &k, Real h, Real accel) {
  return k.C[3] * std::sqrt(h / accel);
}

// eq. (10) for one particle (sigma = 0: no surface tension).
inline TimeStepLimit ParticleTimeStep(const TimeStepConstants &k, Real h, Real speed, Real c,
                                      Real nu, Real rho, Real sigma, Real accel) {
  TimeStepLimit lim;
  lim.Min(ConvectionStep(k, h, speed, c), kConvection);
  if (nu > 0) lim.Min(ViscousStep(k, h, nu), kViscosity);
  if (sigma > 0) lim.Min(SurfaceTensionStep(k, h, rho, sigma), kSurfaceTension);
  if (accel > 0) lim.Min(AccelerationStep(k, h, accel), kAcceleration);
  return lim;
}

}  // namespace impactsph
