#include "impactsph/physics/momentum.hpp"

#include <cmath>
#include <vector>

#include "impactsph/core/simd.hpp"
#include "impactsph/operators/pair_loop.hpp"
#include "impactsph/physics/viscosity.hpp"

namespace impactsph {

namespace {

// sc[j] = V_b F_ab [bracket of (5a) + (5b)] for every neighbour: a loop without a carried sum,
// so that it vectorises (gathers, two divisions per pair); the same IEEE operations per pair
// as the scalar form. The force is then summed in list order (Sum below).
template <bool kPressure, bool kViscous, int kDim>
IMPACTSPH_SIMD_CLONES void PairScale(PetscInt n, const PetscInt *__restrict B, const Real *__restrict DX, const Real *__restrict DY,
                                     const Real *__restrict DZ, const Real *__restrict R2, const Real *__restrict F,
                                     const Real *__restrict V, const Real *__restrict p, const Real *__restrict rho,
                                     const Real *__restrict nu, const Real *__restrict visc, const Real *__restrict u, Real pa,
                                     Real rhoa, Real nua, Real uax, Real uay, Real uaz, Real eta2, Real K, Real *__restrict sc) {
  for (PetscInt j = 0; j < n; ++j) {
    const PetscInt b = B[j];
    Real bracket;  // eq. (5a) + eq. (5b): both along r_ab through grad_a W_ab = F r_ab
    if (kViscous) {
      const Real ux = uax - u[kDim * b], uy = uay - u[kDim * b + 1], uz = kDim == 3 ? uaz - u[kDim * b + 2] : 0.0;
      const Real mu_ab = InterParticleViscosity(rhoa, rho[b], nua, nu[b]) * visc[b];  // eq. (6)
      const Real ur = ux * DX[j] + uy * DY[j] + uz * DZ[j];
      bracket = kPressure ? -(pa + p[b]) + K * mu_ab * ur / (R2[j] + eta2) : K * mu_ab * ur / (R2[j] + eta2);
    } else {
      bracket = -(pa + p[b]);
    }
    sc[j] = V[b] * F[j] * bracket;
  }
}

template <bool kPressure, bool kViscous, int kDim>
PetscLogDouble Sum(const CellList &cells, const QuinticKernel &kernel, const Materials &materials, const SortedState &s,
                   Real eta2, Real K, Real *force_owned, const Real *nu, const unsigned char *active) {
  const Real *V = s.V.data(), *p = s.p.data(), *rho = s.rho.data(), *visc = s.visc.data();
  const Real *u = s.u.data();
  PetscLogDouble pairs = 0;
  PairWork work;
  std::vector<Real> sc;
  ForEachOwnedNeighbourhood<PairValues::kF, true>(
      cells, kernel, kernel.Support(), work,
      [&](PetscInt a, PetscInt) { return materials.Get(s.phase[a]).IsWall() || (active && !active[a]); },
      [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *F) {
        if (sc.size() < (size_t)nl.n) sc.resize(nl.n);
        const Real uaz = kDim == 3 ? u[kDim * a + 2] : 0.0;
        PairScale<kPressure, kViscous, kDim>(nl.n, nl.b.data(), nl.dx.data(), nl.dy.data(), nl.dz.data(), nl.r2.data(), F, V, p, rho,
                                             nu, visc, u, p[a], rho[a], nu[a], u[kDim * a], u[kDim * a + 1], uaz, eta2, K, sc.data());
        Real f[3] = {0, 0, 0};
        for (PetscInt j = 0; j < nl.n; ++j) {
          f[0] += sc[j] * nl.dx[j];
          f[1] += sc[j] * nl.dy[j];
          f[2] += sc[j] * nl.dz[j];
        }
        for (int d = 0; d < kDim; ++d) force_owned[kDim * i + d] += f[d];
        pairs += nl.n;
      });
  return pairs;
}

template <bool kPressure, bool kViscous>
PetscLogDouble Sum(const CellList &cells, const QuinticKernel &kernel, const Materials &materials, const SortedState &s,
                   Real eta2, Real K, Real *force_owned, const Real *nu, const unsigned char *active) {
  return kernel.Dim() == 3 ? Sum<kPressure, kViscous, 3>(cells, kernel, materials, s, eta2, K, force_owned, nu, active)
                           : Sum<kPressure, kViscous, 2>(cells, kernel, materials, s, eta2, K, force_owned, nu, active);
}

}  // namespace

PetscErrorCode AddMomentumForces(MomentumParts parts, const CellList &cells, const QuinticKernel &kernel,
                                 const Materials &materials, const SortedState &s, Real eta2, Real K, Real *force_owned,
                                 const Real *nu, const unsigned char *active) {
  PetscFunctionBeginUser;
  PetscLogDouble pairs = 0;
  if (!nu) nu = s.nu.data();
  switch (parts) {
    case MomentumParts::kPressureViscous: pairs = Sum<true, true>(cells, kernel, materials, s, eta2, K, force_owned, nu, active); break;
    case MomentumParts::kPressure: pairs = Sum<true, false>(cells, kernel, materials, s, eta2, K, force_owned, nu, active); break;
    case MomentumParts::kViscous: pairs = Sum<false, true>(cells, kernel, materials, s, eta2, K, force_owned, nu, active); break;
  }
  PetscCall(PetscLogFlops((parts == MomentumParts::kPressure ? 10.0 : 30.0) * pairs));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
