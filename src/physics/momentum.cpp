// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/physics/momentum.hpp"

#include <cmath>
#include <vector>

#include "impactsph/core/simd.hpp"
#include "impactsph/operators/pair_loop.hpp"
#include "impactsph/physics/viscosity.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(IMPACTSPH_NO_CLONES)
#include <immintrin.h>
#define IMPACTSPH_WIDE_PAIRS 1
#endif

namespace impactsph {

namespace {

// sc[j] = V_b F_ab [bracket of (5a) + (5b)] for every neighbour: a loop without a carried sum,
// so that it vectorises (gathers, two divisions per pair); the same IEEE operations per pair
// as the scalar form. The force is then summed in list order (Sum below).
template <bool kPressure, bool kViscous, int kDim>
IMPACTSPH_SIMD_CLONES void PairScale(
    PetscInt n, const PetscInt *__restrict B, const Real *__restrict DX, const Real *__restrict DY,
    const Real *__restrict DZ, const Real *__restrict R2, const Real *__restrict F,
    const Real *__restrict V, const Real *__restrict p, const Real *__restrict rho,
    const Real *__restrict nu, const Real *__restrict visc, const Real *__restrict u, Real pa,
    Real rhoa, Real nua, Real uax, Real uay, Real uaz, Real eta2, Real K, Real *__restrict sc) {
  for (PetscInt j = 0; j < n; ++j) {
    const PetscInt b = B[j];
    Real bracket;  // eq. (5a) + eq. (5b): both along r_ab through grad_a W_ab = F r_ab
    if (kViscous) {
      const Real ux = uax - u[kDim * b], uy = uay - u[kDim * b + 1],
                 uz = kDim == 3 ? uaz - u[kDim * b + 2] : 0.0;
      const Real mu_ab = InterParticleViscosity(rhoa, rho[b], nua, nu[b]) * visc[b];  // eq. (6)
      const Real ur = ux * DX[j] + uy * DY[j] + uz * DZ[j];
      bracket = kPressure ? -(pa + p[b]) + K * mu_ab * ur / (R2[j] + eta2)
                          : K * mu_ab * ur / (R2[j] + eta2);
    } else {
      bracket = -(pa + p[b]);
    }
    sc[j] = V[b] * F[j] * bracket;
  }
}

#ifdef IMPACTSPH_WIDE_PAIRS
bool g_wide_pairs = true, g_avx2_only = false;  // UseWidePairScale

bool HaveAVX512Pairs() {
  static const bool have = __builtin_cpu_supports("avx512f");
  return have && g_wide_pairs && !g_avx2_only;
}
bool HaveAVX2Pairs() {
  static const bool have = __builtin_cpu_supports("avx2");
  return have && g_wide_pairs;
}

// What the 3D pressure-viscous bracket reads of neighbour b, one 64-byte record per sorted
// slot, in this order: the eight values of eight neighbours are eight whole loads and an 8 x 8
// transpose instead of 64 single loads (the compiler's gathers were the largest part of the
// pair loop).
constexpr int kRecord = 8;  // u_x, u_y, u_z, rho, nu, visc, p, V

void FillRecords(PetscInt nt, const Real *u, const Real *rho, const Real *nu, const Real *visc,
                 const Real *p, const Real *V, Real *__restrict rec) {
  for (PetscInt b = 0; b < nt; ++b) {
    Real *r = rec + (size_t)kRecord * b;
    r[0] = u[3 * b], r[1] = u[3 * b + 1], r[2] = u[3 * b + 2];
    r[3] = rho[b], r[4] = nu[b], r[5] = visc[b], r[6] = p[b], r[7] = V[b];
  }
}

// PairScale<true, true, 3> eight neighbours at a time from the records: the same IEEE
// operations in the same order per pair (no FMA: separate multiplies and adds), so the same
// bits. -(p_a + p_b) + t is computed as t - (p_a + p_b), the same IEEE result.
// (GCC 12 warns falsely of the undefined pass-through operand inside its unpack and shuffle
// intrinsics.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
__attribute__((target("avx512f"))) void PairScaleAVX512(
    PetscInt n, const PetscInt *__restrict B, const Real *__restrict DX, const Real *__restrict DY,
    const Real *__restrict DZ, const Real *__restrict R2, const Real *__restrict F,
    const Real *__restrict rec, Real pa, Real rhoa, Real nua, Real uax, Real uay, Real uaz,
    Real eta2, Real K, Real *__restrict sc) {
  const __m512d vpa = _mm512_set1_pd(pa), vrhoa = _mm512_set1_pd(rhoa), vnua = _mm512_set1_pd(nua);
  const __m512d vuax = _mm512_set1_pd(uax), vuay = _mm512_set1_pd(uay), vuaz = _mm512_set1_pd(uaz);
  const __m512d veta2 = _mm512_set1_pd(eta2), vK = _mm512_set1_pd(K);
  for (PetscInt j = 0; j < n; j += 8) {
    const PetscInt left =
        n - j;  // the last block's missing lanes read the block's first record, and are not stored
    const __mmask8 lanes = left >= 8 ? (__mmask8)0xFF : (__mmask8)((1u << left) - 1u);
    __m512d r[8];
    for (int k = 0; k < 8; ++k)
      r[k] = _mm512_loadu_pd(rec + (size_t)kRecord * (k < left ? B[j + k] : B[j]));
    // transpose: t = pairs of neighbours per field pair, v = quads, f[q] = field q of all eight
    __m512d t[8], v[8], f[8];
    for (int k = 0; k < 4; ++k) {
      t[2 * k] = _mm512_unpacklo_pd(r[2 * k], r[2 * k + 1]);      // fields 0 2 4 6
      t[2 * k + 1] = _mm512_unpackhi_pd(r[2 * k], r[2 * k + 1]);  // fields 1 3 5 7
    }
    for (int h = 0; h < 2; ++h)      // neighbours 0-3, 4-7
      for (int o = 0; o < 2; ++o) {  // even, odd fields
        const __m512d a = t[4 * h + o], b = t[4 * h + 2 + o];
        v[4 * h + 2 * o] = _mm512_shuffle_f64x2(a, b, 0x88);      // fields o, 4 + o
        v[4 * h + 2 * o + 1] = _mm512_shuffle_f64x2(a, b, 0xDD);  // fields 2 + o, 6 + o
      }
    for (int o = 0; o < 2; ++o)
      for (int w = 0; w < 2; ++w) {
        const __m512d a = v[2 * o + w], b = v[4 + 2 * o + w];
        f[o + 2 * w] = _mm512_shuffle_f64x2(a, b, 0x88);
        f[4 + o + 2 * w] = _mm512_shuffle_f64x2(a, b, 0xDD);
      }
    const __m512d dx = _mm512_maskz_loadu_pd(lanes, DX + j),
                  dy = _mm512_maskz_loadu_pd(lanes, DY + j),
                  dz = _mm512_maskz_loadu_pd(lanes, DZ + j);
    const __m512d ux = _mm512_sub_pd(vuax, f[0]), uy = _mm512_sub_pd(vuay, f[1]),
                  uz = _mm512_sub_pd(vuaz, f[2]);
    const __m512d mu = _mm512_mul_pd(
        _mm512_mul_pd(_mm512_div_pd(_mm512_mul_pd(vrhoa, f[3]), _mm512_add_pd(vrhoa, f[3])),
                      _mm512_add_pd(vnua, f[4])),
        f[5]);
    const __m512d ur = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(ux, dx), _mm512_mul_pd(uy, dy)),
                                     _mm512_mul_pd(uz, dz));
    const __m512d visc = _mm512_div_pd(_mm512_mul_pd(_mm512_mul_pd(vK, mu), ur),
                                       _mm512_add_pd(_mm512_maskz_loadu_pd(lanes, R2 + j), veta2));
    const __m512d bracket = _mm512_sub_pd(visc, _mm512_add_pd(vpa, f[6]));
    _mm512_mask_storeu_pd(
        sc + j, lanes,
        _mm512_mul_pd(_mm512_mul_pd(f[7], _mm512_maskz_loadu_pd(lanes, F + j)), bracket));
  }
}
// The same with AVX2, four neighbours at a time: two 32-byte loads per record and two 4 x 4
// transposes; the last block's missing lanes are neither loaded from the lists nor stored.
__attribute__((target("avx2"))) void PairScaleAVX2(
    PetscInt n, const PetscInt *__restrict B, const Real *__restrict DX, const Real *__restrict DY,
    const Real *__restrict DZ, const Real *__restrict R2, const Real *__restrict F,
    const Real *__restrict rec, Real pa, Real rhoa, Real nua, Real uax, Real uay, Real uaz,
    Real eta2, Real K, Real *__restrict sc) {
  const __m256d vpa = _mm256_set1_pd(pa), vrhoa = _mm256_set1_pd(rhoa), vnua = _mm256_set1_pd(nua);
  const __m256d vuax = _mm256_set1_pd(uax), vuay = _mm256_set1_pd(uay), vuaz = _mm256_set1_pd(uaz);
  const __m256d veta2 = _mm256_set1_pd(eta2), vK = _mm256_set1_pd(K);
  for (PetscInt j = 0; j < n; j += 4) {
    const PetscInt left = n - j;
    const __m256i lanes =
        _mm256_setr_epi64x(-1, left > 1 ? -1 : 0, left > 2 ? -1 : 0, left > 3 ? -1 : 0);
    __m256d f[8];
    for (int half = 0; half < 2; ++half) {  // fields 0-3, 4-7
      __m256d r[4];
      for (int k = 0; k < 4; ++k)
        r[k] = _mm256_loadu_pd(rec + (size_t)kRecord * (k < left ? B[j + k] : B[j]) + 4 * half);
      const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]),
                    t1 = _mm256_unpackhi_pd(r[0], r[1]);  // fields 0 2, 1 3 of 0-1
      const __m256d t2 = _mm256_unpacklo_pd(r[2], r[3]),
                    t3 = _mm256_unpackhi_pd(r[2], r[3]);  // of 2-3
      f[4 * half + 0] = _mm256_permute2f128_pd(t0, t2, 0x20);
      f[4 * half + 1] = _mm256_permute2f128_pd(t1, t3, 0x20);
      f[4 * half + 2] = _mm256_permute2f128_pd(t0, t2, 0x31);
      f[4 * half + 3] = _mm256_permute2f128_pd(t1, t3, 0x31);
    }
    const __m256d dx = _mm256_maskload_pd(DX + j, lanes), dy = _mm256_maskload_pd(DY + j, lanes),
                  dz = _mm256_maskload_pd(DZ + j, lanes);
    const __m256d ux = _mm256_sub_pd(vuax, f[0]), uy = _mm256_sub_pd(vuay, f[1]),
                  uz = _mm256_sub_pd(vuaz, f[2]);
    const __m256d mu = _mm256_mul_pd(
        _mm256_mul_pd(_mm256_div_pd(_mm256_mul_pd(vrhoa, f[3]), _mm256_add_pd(vrhoa, f[3])),
                      _mm256_add_pd(vnua, f[4])),
        f[5]);
    const __m256d ur = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ux, dx), _mm256_mul_pd(uy, dy)),
                                     _mm256_mul_pd(uz, dz));
    const __m256d visc = _mm256_div_pd(_mm256_mul_pd(_mm256_mul_pd(vK, mu), ur),
                                       _mm256_add_pd(_mm256_maskload_pd(R2 + j, lanes), veta2));
    const __m256d bracket = _mm256_sub_pd(visc, _mm256_add_pd(vpa, f[6]));
    _mm256_maskstore_pd(
        sc + j, lanes,
        _mm256_mul_pd(_mm256_mul_pd(f[7], _mm256_maskload_pd(F + j, lanes)), bracket));
  }
}
#pragma GCC diagnostic pop
#endif

template <bool kPressure, bool kViscous, int kDim>
PetscLogDouble Sum(const CellList &cells, const QuinticKernel &kernel, const Materials &materials,
                   const SortedState &s, Real eta2, Real K, Real *force_owned, const Real *nu,
                   const unsigned char *active, std::vector<Real> *records_in) {
  const Real *V = s.V.data(), *p = s.p.data(), *rho = s.rho.data(), *visc = s.visc.data();
  const Real *u = s.u.data();
  PetscLogDouble pairs = 0;
  PairWork work;
  std::vector<Real> sc;
#ifdef IMPACTSPH_WIDE_PAIRS
  constexpr bool kRecords = kPressure && kViscous && kDim == 3;
  const bool wide = kRecords && HaveAVX512Pairs(), wide2 = kRecords && !wide && HaveAVX2Pairs();
  std::vector<Real> own;
  std::vector<Real> &records = records_in ? *records_in : own;
  if (wide || wide2) {
    const PetscInt nt = cells.NumTotal();
    if (records.size() < (size_t)kRecord * nt) records.resize((size_t)kRecord * nt);
    FillRecords(nt, u, rho, nu, visc, p, V, records.data());
  }
#endif
  ForEachOwnedNeighbourhood<PairValues::kF, true>(
      cells, kernel, kernel.Support(), work,
      [&](PetscInt a, PetscInt) {
        return materials.Get(s.phase[a]).IsWall() || (active && !active[a]);
      },
      [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *F) {
        if (sc.size() < (size_t)nl.n) sc.resize(nl.n);
        const Real uaz = kDim == 3 ? u[kDim * a + 2] : 0.0;
#ifdef IMPACTSPH_WIDE_PAIRS
        if (kRecords && wide)
          PairScaleAVX512(nl.n, nl.b.data(), nl.dx.data(), nl.dy.data(), nl.dz.data(), nl.r2.data(),
                          F, records.data(), p[a], rho[a], nu[a], u[kDim * a], u[kDim * a + 1], uaz,
                          eta2, K, sc.data());
        else if (kRecords && wide2)
          PairScaleAVX2(nl.n, nl.b.data(), nl.dx.data(), nl.dy.data(), nl.dz.data(), nl.r2.data(),
                        F, records.data(), p[a], rho[a], nu[a], u[kDim * a], u[kDim * a + 1], uaz,
                        eta2, K, sc.data());
        else
#endif
          PairScale<kPressure, kViscous, kDim>(nl.n, nl.b.data(), nl.dx.data(), nl.dy.data(),
                                               nl.dz.data(), nl.r2.data(), F, V, p, rho, nu, visc,
                                               u, p[a], rho[a], nu[a], u[kDim * a], u[kDim * a + 1],
                                               uaz, eta2, K, sc.data());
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
PetscLogDouble Sum(const CellList &cells, const QuinticKernel &kernel, const Materials &materials,
                   const SortedState &s, Real eta2, Real K, Real *force_owned, const Real *nu,
                   const unsigned char *active, std::vector<Real> *records) {
  return kernel.Dim() == 3 ? Sum<kPressure, kViscous, 3>(cells, kernel, materials, s, eta2, K,
                                                         force_owned, nu, active, records)
                           : Sum<kPressure, kViscous, 2>(cells, kernel, materials, s, eta2, K,
                                                         force_owned, nu, active, records);
}

}  // namespace

bool UseWidePairScale(bool on, bool avx2_only) {
#ifdef IMPACTSPH_WIDE_PAIRS
  g_wide_pairs = on;
  g_avx2_only = avx2_only;
  return avx2_only ? __builtin_cpu_supports("avx2")
                   : __builtin_cpu_supports("avx512f") || __builtin_cpu_supports("avx2");
#else
  (void)on;
  (void)avx2_only;
  return false;
#endif
}

PetscErrorCode AddMomentumForces(MomentumParts parts, const CellList &cells,
                                 const QuinticKernel &kernel, const Materials &materials,
                                 const SortedState &s, Real eta2, Real K, Real *force_owned,
                                 const Real *nu, const unsigned char *active,
                                 std::vector<Real> *records) {
  PetscFunctionBeginUser;
  PetscLogDouble pairs = 0;
  if (!nu) nu = s.nu.data();
  switch (parts) {
    case MomentumParts::kPressureViscous:
      pairs =
          Sum<true, true>(cells, kernel, materials, s, eta2, K, force_owned, nu, active, records);
      break;
    case MomentumParts::kPressure:
      pairs =
          Sum<true, false>(cells, kernel, materials, s, eta2, K, force_owned, nu, active, records);
      break;
    case MomentumParts::kViscous:
      pairs =
          Sum<false, true>(cells, kernel, materials, s, eta2, K, force_owned, nu, active, records);
      break;
  }
  PetscCall(PetscLogFlops((parts == MomentumParts::kPressure ? 10.0 : 30.0) * pairs));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
