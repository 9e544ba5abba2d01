// SPDX-License-Identifier: BSD-2-Clause
// Surface tension as a continuum surface force, eq. (5c): f_st = -sigma kappa grad C,
// following Hu & Adams (2006) for the colour gradient and Adami, Hu & Adams (2010)
// for the curvature (reproducing divergence). Active only between phase pairs with
// sigma > 0; walls take no part.
#pragma once
#include <vector>

#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/neighbourhood.hpp"
#include "impactsph/physics/material.hpp"
#include "impactsph/physics/state.hpp"

namespace impactsph {

// Curvature div n from the normals: Adami et al. (2010) normalise by the scalar d / tr(B);
// Corrected uses the full matrix B^-1 (exact for linear fields on the thin band of
// interface particles, where the scalar form is biased). See AddForce.
enum class CurvatureMode { Corrected = 0, Adami = 1 };

class SurfaceTension {
 public:
  // normal_threshold: |grad C| > normal_threshold / h marks an interface particle (grad C
  // with C_ab = 1/2, independent of the density ratio; see AddForce).
  void Setup(const Materials &materials, const QuinticKernel &kernel, Real normal_threshold = 0.01,
             CurvatureMode curvature = CurvatureMode::Corrected);
  bool Active() const { return active_; }

  // Colour gradient, normals and curvature of the owned particles (two kernel passes and
  // one ghost broadcast), then force_owned += -sigma kappa grad C [N/m^3]. Collective.
  PetscErrorCode AddForce(Neighbourhood &nb, const SortedState &s, Real *force_owned);

  // Results of the last AddForce, owned local order.
  const std::vector<Real> &ColourGradient() const {
    return gradC_;
  }  // density-weighted, dim per particle [1/m]
  const std::vector<Real> &Curvature() const { return kappa_; }  // div n [1/m]
  const std::vector<PetscInt> &InterfaceFlag() const { return flag_; }

 private:
  void NormalsPass(const CellList &cells,
                   const SortedState &s);  // grad C, normals, interface flags
  void CurvaturePass(const CellList &cells, const SortedState &s,
                     Real *force_owned);  // kappa, eq. (5c)
  // pass 1's skip of particles without an interacting neighbour
  void PhaseBoxes(const CellList &cells, const SortedState &s);
  bool NearPhaseBox(const CellList &cells, PetscInt a, int q) const;
  bool NoInterfaceNeighbour(const CellList &cells, const SortedState &s, PetscInt a) const;
  const Materials *materials_ = nullptr;
  QuinticKernel kernel_;
  bool active_ = false;
  Real threshold_ = 0.01;
  CurvatureMode curvature_ = CurvatureMode::Corrected;
  std::vector<Real> interacts_;  // nphase x nphase: 1 if sigma > 0
  std::vector<Real> gradC_, normal_, kappa_, nsorted_;
  std::vector<Real> box_;  // per phase: lower and upper corner of its particles (pass 1's skip)
  std::vector<PetscInt> flag_;
};

}  // namespace impactsph
