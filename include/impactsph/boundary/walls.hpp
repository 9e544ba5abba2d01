// SPDX-License-Identifier: BSD-2-Clause
// Fixed wall particles after Adami, Hu & Adams (2012): pressure extrapolated from the
// fluid with the hydrostatic correction, velocity mirrored for no-slip walls.
#pragma once
#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/cell_list.hpp"
#include "impactsph/physics/material.hpp"
#include "impactsph/physics/operator_split.hpp"
#include "impactsph/physics/state.hpp"
#include "impactsph/physics/term.hpp"

namespace impactsph {

// For every owned wall particle (phase with wall != none), from its fluid neighbours f:
//   p_w = [sum_f p_f W_wf + g . sum_f rho_f (r_w - r_f) W_wf] / sum_f W_wf,
//   rho_w, nu_w = W-weighted means of the fluid's, u_w = 2 u_wall - sum_f u_f W / sum_f W.
// wall_u_owned: prescribed wall velocity per owned particle (dim). Outputs, owned local
// order, written only for wall particles: p, rho, nu, u (dim). selected (per owned particle,
// nullptr: all): only these walls.
PetscErrorCode ExtrapolateWalls(const CellList &cells, const QuinticKernel &kernel,
                                const Materials &materials, const SortedState &s,
                                const Real *wall_u_owned, Real *p_owned, Real *rho_owned,
                                Real *nu_owned, Real *u_owned,
                                const unsigned char *selected = nullptr);

// The unit "walls": the extrapolation above in every evaluation, when -phases has walls.
// Runs after the openings (priority 10) so that buffer particles hold their values.
class WallBoundary : public Term, public UsesOperatorSplit {
 public:
  const char *Name() const override { return "walls"; }
  TermGroup Group() const override { return TermGroup::kBoundary; }
  int Priority() const override { return 10; }
  unsigned Writes() const override {
    return active_ ? kFieldRho | kFieldP | kFieldNu | kFieldU : 0u;
  }
  unsigned ReadsNeighbours() const override {
    return active_ ? kFieldRho | kFieldP | kFieldNu | kFieldU : 0u;
  }
  void UseSplit(OperatorSplit *split) override { split_ = split; }
  PetscErrorCode SetFromOptions(const TermEnv &env) override;
  PetscErrorCode Apply(const TermEnv &env, Evaluation &e) override;

 private:
  bool active_ = false;             // -phases has walls
  OperatorSplit *split_ = nullptr;  // the scheme's (UseSplit)
  bool by_phase_ = false;           // -imex_implicit_phases leaves some fluid phases explicit
  NeighbourList work_;
};

}  // namespace impactsph
