#include "impactsph/boundary/walls.hpp"

#include <cmath>

#include "impactsph/operators/pair_loop.hpp"

namespace impactsph {

PetscErrorCode ExtrapolateWalls(const CellList &cells, const QuinticKernel &kernel, const Materials &materials,
                                const SortedState &s, const Real *wall_u_owned, Real *p_owned, Real *rho_owned,
                                Real *nu_owned, Real *u_owned) {
  PetscFunctionBeginUser;
  const int dim = kernel.Dim();
  const Real *g = materials.Gravity();
  std::vector<Real> is_fluid(materials.NumPhases());
  for (int i = 0; i < materials.NumPhases(); ++i) is_fluid[i] = materials.Get(i).IsWall() ? 0.0 : 1.0;
  std::vector<Real> w;
  PairWork work;
  ForEachOwnedNeighbourhood<PairValues::kW, true>(
      cells, kernel, kernel.Support(), work, [&](PetscInt a, PetscInt) { return !materials.Get(s.phase[a]).IsWall(); },
      [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *wk) {
        const Phase &ph = materials.Get(s.phase[a]);
        if (w.size() < (size_t)nl.n) w.resize(nl.n);
        for (PetscInt j = 0; j < nl.n; ++j) w[j] = wk[j] * is_fluid[s.phase[nl.b[j]]];  // fluid neighbours only
        Real sw = 0, sp = 0, srho = 0, snu = 0, sg = 0, su[3] = {0, 0, 0};
        for (PetscInt j = 0; j < nl.n; ++j) {
          const PetscInt b = nl.b[j];
          const Real wj = w[j];
          sw += wj;
          sp += s.p[b] * wj;
          srho += s.rho[b] * wj;
          snu += s.nu[b] * wj;
          const Real gr = g[0] * nl.dx[j] + g[1] * nl.dy[j] + g[2] * nl.dz[j];  // g . (r_w - r_f)
          sg += s.rho[b] * gr * wj;
          for (int d = 0; d < dim; ++d) su[d] += s.u[dim * b + d] * wj;
        }
        const Real *uw = wall_u_owned + dim * i;
        if (sw > 0) {
          p_owned[i] = (sp + sg) / sw;
          rho_owned[i] = srho / sw;
          nu_owned[i] = snu / sw;
          for (int d = 0; d < dim; ++d)
            u_owned[dim * i + d] = ph.wall == WallKind::NoSlip ? 2.0 * uw[d] - su[d] / sw : su[d] / sw;
        } else {  // no fluid in reach: inert
          p_owned[i] = materials.BackgroundPressure();
          rho_owned[i] = ph.rho0;
          nu_owned[i] = 0;
          for (int d = 0; d < dim; ++d) u_owned[dim * i + d] = uw[d];
        }
      });
  PetscFunctionReturn(0);
}

PetscErrorCode MirrorWallVelocities(const CellList &cells, const QuinticKernel &kernel, const Materials &materials,
                                    const SortedState &s, const Real *wall_u_owned, const unsigned char *selected, Real *u_owned) {
  PetscFunctionBeginUser;
  const int dim = kernel.Dim();
  std::vector<Real> is_fluid(materials.NumPhases());
  for (int i = 0; i < materials.NumPhases(); ++i) is_fluid[i] = materials.Get(i).IsWall() ? 0.0 : 1.0;
  std::vector<Real> w;
  PairWork work;
  ForEachOwnedNeighbourhood<PairValues::kW, false>(
      cells, kernel, kernel.Support(), work,
      [&](PetscInt a, PetscInt i) { return !selected[i] || materials.Get(s.phase[a]).wall != WallKind::NoSlip; },
      [&](PetscInt, PetscInt i, const NeighbourList &nl, const Real *wk) {
        if (w.size() < (size_t)nl.n) w.resize(nl.n);
        for (PetscInt j = 0; j < nl.n; ++j) w[j] = wk[j] * is_fluid[s.phase[nl.b[j]]];  // the expressions of ExtrapolateWalls
        Real sw = 0, su[3] = {0, 0, 0};
        for (PetscInt j = 0; j < nl.n; ++j) {
          const PetscInt b = nl.b[j];
          sw += w[j];
          for (int d = 0; d < dim; ++d) su[d] += s.u[dim * b + d] * w[j];
        }
        const Real *uw = wall_u_owned + dim * i;
        for (int d = 0; d < dim; ++d) u_owned[dim * i + d] = sw > 0 ? 2.0 * uw[d] - su[d] / sw : uw[d];
      });
  PetscFunctionReturn(0);
}

PetscErrorCode WallBoundary::Apply(const TermEnv &env, Evaluation &e) {
  PetscFunctionBeginUser;
  if (!active_) PetscFunctionReturn(0);
  if (e.part == EvalPart::kImplicit && e.same_positions && e.imex.version == e.positions_version) {
    // f_I of the IMEX split at the last positions: p, rho and nu stand; only the velocities of
    // the walls an implicit pair reaches change (the other walls' enter with a zero factor)
    PetscCall(MirrorWallVelocities(env.nb->Cells(), *env.kernel, *env.materials, e.s, e.u_given, e.imex.wall_reach.data(), e.u.data()));
    PetscFunctionReturn(0);
  }
  PetscCall(ExtrapolateWalls(env.nb->Cells(), *env.kernel, *env.materials, e.s, e.u_given, e.p.data(), e.rho.data(), e.nu.data(),
                             e.u.data()));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
