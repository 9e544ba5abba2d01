// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/boundary/walls.hpp"

#include <cmath>

#include "impactsph/operators/pair_loop.hpp"
#include "impactsph/physics/terms.hpp"

namespace impactsph {

PetscErrorCode ExtrapolateWalls(const CellList &cells, const QuinticKernel &kernel,
                                const Materials &materials, const SortedState &s,
                                const Real *wall_u_owned, Real *p_owned, Real *rho_owned,
                                Real *nu_owned, Real *u_owned, const unsigned char *selected) {
  PetscFunctionBeginUser;
  const int dim = kernel.Dim();
  const Real *g = materials.Gravity();
  PairWork work;
  KeptKernelValues fluid;
  auto inert = [&](PetscInt i, const Phase &ph) {  // no fluid in reach
    p_owned[i] = materials.BackgroundPressure();
    rho_owned[i] = ph.rho0;
    nu_owned[i] = 0;
    for (int d = 0; d < dim; ++d) u_owned[dim * i + d] = wall_u_owned[dim * i + d];
  };
  // r_w - r_f for the fluid entries only, with the lists' expression (x_a - x_b on the cell
  // list's copies), so the same bits as the lists' displacements
  const Real *X = cells.X(0), *Y = cells.X(1), *Z = cells.X(2);
  const PetscInt nt = cells.NumTotal();
  std::vector<unsigned char> fluid_slot(
      nt);  // per sorted slot: a fluid particle (one load per entry below)
  for (PetscInt b = 0; b < nt; ++b) fluid_slot[b] = !materials.Get((int)s.phase[b]).IsWall();
  ForEachOwnedNeighbourhood<PairValues::kNone, false>(
      cells, kernel, kernel.Support(), work,
      [&](PetscInt a, PetscInt i) {
        if (!materials.Get(s.phase[a]).IsWall() || (selected && !selected[i])) return true;
        // the walls deep in the plate have only walls in reach: no kernel values needed
        PetscInt m = 0;
        const PetscInt *list = cells.KeptSlots(a, kernel.Support(), &m);
        if (!list) return false;
        unsigned char any = 0;  // the whole list, without a branch per entry (it vectorises)
        for (PetscInt j = 0; j < m; ++j) any |= fluid_slot[list[j]];
        if (any) return false;
        inert(i, materials.Get(s.phase[a]));
        return true;
      },
      [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *) {
        const Phase &ph = materials.Get(s.phase[a]);
        // the fluid neighbours in list order, and W for them only: the sums start at +0, and a
        // wall's term (weight 0) adds +-0, which leaves any such sum as it is
        fluid.Fill(kernel, nl, fluid_slot.data());
        Real sw = 0, sp = 0, srho = 0, snu = 0, sg = 0, su[3] = {0, 0, 0};
        for (PetscInt k = 0; k < fluid.n; ++k) {
          const PetscInt b = fluid.b[k];
          const Real wj = fluid.w[k];
          sw += wj;
          sp += s.p[b] * wj;
          srho += s.rho[b] * wj;
          snu += s.nu[b] * wj;
          const Real gr = g[0] * (X[a] - X[b]) + g[1] * (Y[a] - Y[b]) +
                          g[2] * (Z[a] - Z[b]);  // g . (r_w - r_f)
          sg += s.rho[b] * gr * wj;
          for (int d = 0; d < dim; ++d) su[d] += s.u[dim * b + d] * wj;
        }
        const Real *uw = wall_u_owned + dim * i;
        if (sw > 0) {
          p_owned[i] = (sp + sg) / sw;
          rho_owned[i] = srho / sw;
          nu_owned[i] = snu / sw;
          for (int d = 0; d < dim; ++d)
            u_owned[dim * i + d] =
                ph.wall == WallKind::NoSlip ? 2.0 * uw[d] - su[d] / sw : su[d] / sw;
        } else {  // fluid in the list but none with a weight
          inert(i, ph);
        }
      });
  PetscFunctionReturn(0);
}

PetscErrorCode WallBoundary::SetFromOptions(const TermEnv &env) {
  PetscFunctionBeginUser;
  active_ = env.materials->AnyWall();
  by_phase_ = active_ && split_ && split_->ByPhase();
  PetscFunctionReturn(0);
}

PetscErrorCode WallBoundary::Apply(const TermEnv &env, Evaluation &e) {
  PetscFunctionBeginUser;
  if (!active_) PetscFunctionReturn(0);
  const unsigned char *selected = nullptr;
  if (by_phase_ && split_->Part() == EvalPart::kImplicit) {
    // the implicit part under the phase split reads only the walls an implicit pair reaches
    // (the others enter it with a zero factor); the explicit part extrapolates every wall
    PetscCall(UpdateWallReach(env, e, *split_, work_));
    selected = split_->Share().wall_reach.data();
  }
  PetscCall(ExtrapolateWalls(env.nb->Cells(), *env.kernel, *env.materials, e.s, e.u_given,
                             e.p.data(), e.rho.data(), e.nu.data(), e.u.data(), selected));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
