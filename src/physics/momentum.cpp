#include "impactsph/physics/momentum.hpp"

#include <cmath>

#include "impactsph/operators/pair_loop.hpp"
#include "impactsph/physics/viscosity.hpp"

namespace impactsph {

namespace {

template <bool kPressure, bool kViscous>
PetscLogDouble Sum(const CellList &cells, const QuinticKernel &kernel, const Materials &materials, const SortedState &s,
                   Real eta2, Real K, Real *force_owned) {
  const int dim = kernel.Dim();
  const Real *V = s.V.data(), *p = s.p.data(), *rho = s.rho.data(), *nu = s.nu.data(), *visc = s.visc.data();
  const Real *u = s.u.data();
  PetscLogDouble pairs = 0;
  PairWork work;
  ForEachOwnedNeighbourhood<PairValues::kF, true>(
      cells, kernel, kernel.Support(), work, [&](PetscInt a, PetscInt) { return materials.Get(s.phase[a]).IsWall(); },
      [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *F) {
        const Real pa = p[a], rhoa = rho[a], nua = nu[a];
        const Real uax = u[dim * a], uay = u[dim * a + 1], uaz = dim == 3 ? u[dim * a + 2] : 0.0;
        Real f[3] = {0, 0, 0};
        for (PetscInt j = 0; j < nl.n; ++j) {
          const PetscInt b = nl.b[j];
          const Real dx = nl.dx[j], dy = nl.dy[j], dz = nl.dz[j];
          Real bracket;  // eq. (5a) + eq. (5b): both along r_ab through grad_a W_ab = F r_ab
          if (kViscous) {
            const Real ux = uax - u[dim * b], uy = uay - u[dim * b + 1], uz = dim == 3 ? uaz - u[dim * b + 2] : 0.0;
            const Real mu_ab = InterParticleViscosity(rhoa, rho[b], nua, nu[b]) * visc[b];  // eq. (6)
            const Real ur = ux * dx + uy * dy + uz * dz;
            bracket = kPressure ? -(pa + p[b]) + K * mu_ab * ur / (nl.r2[j] + eta2) : K * mu_ab * ur / (nl.r2[j] + eta2);
          } else {
            bracket = -(pa + p[b]);
          }
          const Real sc = V[b] * F[j] * bracket;
          f[0] += sc * dx;
          f[1] += sc * dy;
          f[2] += sc * dz;
        }
        for (int d = 0; d < dim; ++d) force_owned[dim * i + d] += f[d];
        pairs += nl.n;
      });
  return pairs;
}

}  // namespace

PetscErrorCode AddMomentumForces(MomentumParts parts, const CellList &cells, const QuinticKernel &kernel,
                                 const Materials &materials, const SortedState &s, Real eta2, Real K, Real *force_owned) {
  PetscFunctionBeginUser;
  PetscLogDouble pairs = 0;
  switch (parts) {
    case MomentumParts::kPressureViscous: pairs = Sum<true, true>(cells, kernel, materials, s, eta2, K, force_owned); break;
    case MomentumParts::kPressure: pairs = Sum<true, false>(cells, kernel, materials, s, eta2, K, force_owned); break;
    case MomentumParts::kViscous: pairs = Sum<false, true>(cells, kernel, materials, s, eta2, K, force_owned); break;
  }
  PetscCall(PetscLogFlops((parts == MomentumParts::kPressure ? 10.0 : 30.0) * pairs));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
