// SPDX-License-Identifier: BSD-2-Clause
// Operator demonstration on a periodic regular lattice: volumes (3), partition of unity,
// interpolation (1a) and gradients of f = prod_d sin(2 pi x_d / L_d), with their errors.
#pragma once
#include "impactsph/core/config.hpp"
#include "impactsph/domain/domain.hpp"

namespace impactsph {

struct OperatorDemoResult {
  long long particles = 0;
  Real dx = 0;
  Real unity_error = 0;        // max |sum_b V_b W_ab - 1|, V from eq. (3)
  Real volume_spread = 0;      // (max V - min V) / mean V
  Real interp_error = 0;       // max |f_h - f| / max |f|
  Real grad_diff_error = 0;    // max |grad_h f - grad f| / max |grad f|, differenced form
  Real grad_summed_error = 0;  // same, summed form (1b)
};

// Collective. The domain must be periodic on every axis with lengths a multiple of dx.
PetscErrorCode RunOperatorDemo(const SphConfig &cfg, const Domain &domain, OperatorDemoResult *res);

}  // namespace impactsph
