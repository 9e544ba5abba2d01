// SPDX-License-Identifier: BSD-2-Clause
// Pressure force (5a, summed form) and viscous force (5b, Cleary, with eq. 6), the
// pairwise-antisymmetric part of eq. (4): conserves linear momentum to round-off.
#pragma once
#include <vector>

#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/cell_list.hpp"
#include "impactsph/physics/material.hpp"
#include "impactsph/physics/state.hpp"

namespace impactsph {

// Which of the two forces one pass sums: both in one pair loop (the explicit default), or
// each alone (the viscous one is linear in u, for an implicit treatment).
enum class MomentumParts { kPressureViscous, kPressure, kViscous };

// force_owned (dim per owned particle, local order) += f_p and/or f_v [N/m^3] for fluid
// particles; walls get nothing. eta2 = eta^2 [m^2], K the factor of eq. (5b).
// nu: the kinematic viscosity per sorted slot that eq. (6) averages (nullptr: s.nu), a part of
// it for an additive split of (5b) (the split by phase, -imex_implicit_phases); active: per sorted
// slot, 0 skips the row (nullptr: every fluid row). records: work space of the AVX-512 pair
// pass, kept by the caller between calls (nullptr: one for this call).
PetscErrorCode AddMomentumForces(MomentumParts parts, const CellList &cells,
                                 const QuinticKernel &kernel, const Materials &materials,
                                 const SortedState &s, Real eta2, Real K, Real *force_owned,
                                 const Real *nu = nullptr, const unsigned char *active = nullptr,
                                 std::vector<Real> *records = nullptr);
// The 3D pressure-viscous pair pass: AVX-512 or else AVX2 where the CPU has it (the default;
// avx2_only: AVX2 even where AVX-512 exists), or the portable one (same forces, bit for bit).
// Returns whether the asked wide form exists. For tests and benchmarks.
bool UseWidePairScale(bool on, bool avx2_only = false);
inline PetscErrorCode AddPressureViscousForces(const CellList &cells, const QuinticKernel &kernel,
                                               const Materials &materials, const SortedState &s,
                                               Real eta2, Real K, Real *force_owned) {
  return AddMomentumForces(MomentumParts::kPressureViscous, cells, kernel, materials, s, eta2, K,
                           force_owned);
}

}  // namespace impactsph
