// SPDX-License-Identifier: BSD-2-Clause
// The TS type "kdk" (kick-drift-kick leapfrog, src/time/kick_drift_kick.cpp) and what it needs
// from whoever owns the particles: the TS knows this interface only, not the Integrator.
#pragma once
#include <petscts.h>

#include <vector>

#include "impactsph/core/types.hpp"

namespace impactsph {

class Particles;

// What the kdk stepper asks of its owner between its kicks and its one evaluation.
class KickDriftKickHost {
 public:
  virtual ~KickDriftKickHost() = default;
  // The particles in the TS vector's order; they carry the field step_rate (the last
  // evaluation's du/dt and shifting drift, kept for the next step's first kick).
  virtual Particles &KdkParticles() = 0;
  // dx/dt - u of the last evaluation [m/s], dim per owned particle; empty: dx/dt = u.
  virtual const std::vector<Real> &KdkLastDrift() const = 0;
  // -ts_kdk_implicit_viscosity: backward Euler for the implicit units at the end of the step;
  // a no-op without them. Collective.
  virtual PetscErrorCode KdkImplicitKick(Vec X, Real dt) = 0;
};

// Registers the TS type of kick-drift-kick leapfrog (-ts_type kdk, kTSKickDriftKick); idempotent.
PetscErrorCode RegisterTSKDK();

// Gives a TS of type kdk its host (kept, not owned); does nothing for other TS types.
PetscErrorCode TSKDKSetHost(TS ts, KickDriftKickHost *host);

}  // namespace impactsph
