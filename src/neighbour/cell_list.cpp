// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/neighbour/cell_list.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "impactsph/core/log.hpp"
#include "impactsph/core/simd.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(IMPACTSPH_NO_CLONES)
#include <immintrin.h>
#define IMPACTSPH_AVX512_ROWS 1
#endif

namespace impactsph {

namespace {
// Whether this CPU runs the AVX-512 list passes (whatever UseWideRows says): the (x, y, z, 0)
// records they read are kept only then.
bool CpuHasAVX512Lists() {
#ifdef IMPACTSPH_AVX512_ROWS
  static const bool have = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return have;
#else
  return false;
#endif
}
}  // namespace

PetscErrorCode CellList::Build(const Domain &domain, PetscInt n_owned, PetscInt n_total,
                               const Real *x, const GlobalId *id) {
  PetscFunctionBeginUser;
  PetscCall(RegisterLogEvents());
  PetscCall(PetscLogEventBegin(Events().neighbour_search, 0, 0, 0, 0));
  domain_ = &domain;
  dim_ = domain.Dim();
  n_owned_ = n_owned;
  // Local box of global cells covering every owned and ghost particle.
  int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int d = 0; d < dim_; ++d) {
    lo[d] = INT_MAX;
    hi[d] = INT_MIN;
  }
  key_.resize(n_total);
  for (PetscInt i = 0; i < n_total; ++i)
    for (int d = 0; d < dim_; ++d) {
      const int c = domain.CellCoord(d, x[dim_ * i + d]);
      lo[d] = std::min(lo[d], c);
      hi[d] = std::max(hi[d], c);
    }
  long long ncells = 1;
  for (int d = 0; d < 3; ++d) {
    if (n_total == 0 || d >= dim_) lo[d] = hi[d] = 0;
    c0_[d] = lo[d];
    nc_[d] = hi[d] - lo[d] + 1;
    ncells *= nc_[d];
  }
  PetscCheck(ncells < (1LL << 31), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "neighbour grid of %lld cells: particles are spread far outside the domain", ncells);
  for (PetscInt i = 0; i < n_total; ++i) {
    int c[3] = {0, 0, 0};
    for (int d = 0; d < dim_; ++d) c[d] = domain.CellCoord(d, x[dim_ * i + d]) - c0_[d];
    key_[i] = c[0] + nc_[0] * (c[1] + nc_[1] * c[2]);
  }
  // Counting sort by cell, then by id inside each cell.
  cell_start_.assign(ncells + 1, 0);
  for (PetscInt i = 0; i < n_total; ++i) cell_start_[key_[i] + 1]++;
  for (long long c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(n_total);
  {
    std::vector<PetscInt> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (PetscInt i = 0; i < n_total; ++i) order_[fill[key_[i]]++] = i;
  }
  for (long long c = 0; c < ncells; ++c) {
    auto b = order_.begin() + cell_start_[c], e = order_.begin() + cell_start_[c + 1];
    if (e - b > 1) std::sort(b, e, [id](PetscInt p, PetscInt q) { return id[p] < id[q]; });
  }
  owned_slots_.clear();
  owned_slots_.reserve(n_owned);
  for (int d = 0; d < 3; ++d) {  // padded: the AVX2 row pass loads whole vectors
    sx_[d].resize(n_total + kRowPad);
    std::fill(sx_[d].end() - kRowPad, sx_[d].end(), 0.0);
  }
  const bool records =
      CpuHasAVX512Lists();  // the AVX-512 list passes read them; no other CPU needs them
  sxyz_.resize(records ? 4 * (size_t)n_total : 0);
  for (PetscInt k = 0; k < n_total; ++k) {
    const PetscInt i = order_[k];
    for (int d = 0; d < 3; ++d) sx_[d][k] = d < dim_ ? x[dim_ * i + d] : 0.0;
    if (records) {
      for (int d = 0; d < 3; ++d) sxyz_[4 * k + d] = sx_[d][k];
      sxyz_[4 * k + 3] = 0.0;
    }
    if (i < n_owned) owned_slots_.push_back(k);
  }
  kept_valid_ = false;
  kept_through_ = 0;
  kept_next_owned_ = 0;
  ChooseCandidates(n_owned, n_total, x, id);
  PetscCall(PetscLogEventEnd(Events().neighbour_search, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

// Whether this Build's lists are filtered from the last gathering's candidates (the same
// particles, none moved half the skin), and whether its scans gather new ones.
void CellList::ChooseCandidates(PetscInt n_owned, PetscInt n_total, const Real *x,
                                const GlobalId *id) {
  const bool same = (PetscInt)set_ids_.size() == n_total && set_n_owned_ == n_owned &&
                    std::equal(id, id + n_total, set_ids_.begin());
  if (!same) {
    last_set_builds_ = same_set_builds_;
    same_set_builds_ = 0;
    set_ids_.assign(id, id + n_total);
    set_n_owned_ = n_owned;
    verlet_valid_ = false;
  }
  ++same_set_builds_;
  const Real skin = verlet_skin_ * keep_radius_;
  if (verlet_valid_) {
    Real d2 = 0;
    for (PetscInt k = 0; k < n_total * dim_; k += dim_) {
      Real s = 0;
      for (int d = 0; d < dim_; ++d)
        s += (x[k + d] - verlet_x_[k + d]) * (x[k + d] - verlet_x_[k + d]);
      d2 = std::max(d2, s);
    }
    verlet_valid_ =
        4 * d2 <
        0.98 * skin * skin;  // |dr_a| + |dr_b| < skin: no pair outside R + skin came within R
  }
  from_candidates_ = verlet_valid_;
  if (from_candidates_) {
    ++filters_since_gather_;
  } else if (gathering_) {  // the candidates of the last gathering are spent
    last_gather_filters_ = filters_since_gather_;
    gathering_ = false;
  }
  // Gather candidates on this Build's scans when the last set (or this one) was built more than
  // once, and the last gathering served at least kMinFilters builds or kRetryAfter builds went
  // by without one: a gathering scan (radius R (1 + skin), candidates stored) costs more than a
  // plain one, a filter less, and one filter does not repay it (kdk on one rank: particles
  // stay, but the fastest gas moves half the skin in one or two steps).
  constexpr int kMinFilters = 2, kRetryAfter = 8;
  const bool eligible = !verlet_valid_ && skin > 0 && keep_radius_ > 0 &&
                        (last_set_builds_ >= 2 || same_set_builds_ >= 2);
  build_verlet_ =
      eligible && (last_gather_filters_ >= kMinFilters || refused_gathers_ >= kRetryAfter);
  if (build_verlet_) {
    verlet_x_.assign(x, x + n_total * dim_);
    gathering_ = true;
    filters_since_gather_ = 0;
    refused_gathers_ = 0;
  } else if (eligible) {
    ++refused_gathers_;
  }
  if (from_candidates_) {  // local index -> slot of this Build, for the filter only
    slot_of_.resize(n_total);
    for (PetscInt k = 0; k < n_total; ++k) slot_of_[order_[k]] = k;
  }
}

size_t CellList::MemoryBytes() const {
  return order_.capacity() * sizeof(PetscInt) + owned_slots_.capacity() * sizeof(PetscInt) +
         (kept_.capacity() + kept_start_.capacity()) * sizeof(PetscInt) +
         cell_start_.capacity() * sizeof(PetscInt) + key_.capacity() * sizeof(PetscInt) +
         (sx_[0].capacity() + sx_[1].capacity() + sx_[2].capacity() + sxyz_.capacity()) *
             sizeof(Real) +
         (verlet_.capacity() + vstart_.capacity() + vlen_.capacity() + slot_of_.capacity()) *
             sizeof(PetscInt) +
         set_ids_.capacity() * sizeof(GlobalId) + verlet_x_.capacity() * sizeof(Real);
}

namespace {

// Slot range [begin, end) of one x-row of cells, in output order.
struct SlotRange {
  PetscInt begin, end;
};
constexpr int kMaxRanges = 64;  // flushed when full; a particle visits ~20 rows at 2 cells per R
constexpr int kMaxRows = 64;    // rows of cells per batch of the row setup (Scan)

// out[k] = |r_a - r_b|^2 for the contiguous slots b = begin + k: a pure streaming loop that
// vectorises. Same expression (and so the same bits) as the displacement pass below.
inline void RowDistances(Real xa, Real ya, Real za, const Real *__restrict X,
                         const Real *__restrict Y, const Real *__restrict Z, PetscInt len,
                         Real *__restrict out) {
  for (PetscInt k = 0; k < len; ++k) {
    const Real dx = xa - X[k], dy = ya - Y[k], dz = za - Z[k];
    out[k] = dx * dx + dy * dy + dz * dz;
  }
}

// nl.dx, dy, dz = r_a - r_b for the entries [first, n) of a list of slots b: the one expression
// of every list's displacements (scan, kept lists, candidates), so they agree bit for bit.
inline void Displacements(Real xa, Real ya, Real za, const Real *__restrict X,
                          const Real *__restrict Y, const Real *__restrict Z, PetscInt first,
                          PetscInt n, NeighbourList &nl) {
  const PetscInt *B = nl.b.data();
  Real *DX = nl.dx.data(), *DY = nl.dy.data(), *DZ = nl.dz.data();
  for (PetscInt j = first; j < n; ++j) {
    const PetscInt b = B[j];
    DX[j] = xa - X[b];
    DY[j] = ya - Y[b];
    DZ[j] = za - Z[b];
  }
}

#ifdef IMPACTSPH_AVX512_ROWS
// The row pass with AVX-512: eight candidates per iteration, r2 as in RowDistances (the same
// IEEE operations in the same order, so the same bits), the accepted (slot, r2) compressed in
// registers and stored whole: up to 8 entries past the returned count are overwritten (the
// caller reserves them). Same list, order and values as the scalar compaction.
__attribute__((target("avx512f,avx512vl"))) PetscInt RowAcceptAVX512(
    Real xa, Real ya, Real za, const Real *__restrict X, const Real *__restrict Y,
    const Real *__restrict Z, PetscInt begin, PetscInt len, Real R2, PetscInt *__restrict B,
    Real *__restrict RR) {
  static_assert(sizeof(PetscInt) == 4 || sizeof(PetscInt) == 8, "PetscInt of 32 or 64 bits");
  const __m512d vxa = _mm512_set1_pd(xa), vya = _mm512_set1_pd(ya), vza = _mm512_set1_pd(za),
                vR2 = _mm512_set1_pd(R2);
  PetscInt m = 0;
  for (PetscInt k = 0; k < len; k += 8) {
    const PetscInt left = len - k;
    const __mmask8 lanes = left >= 8 ? (__mmask8)0xFF : (__mmask8)((1u << left) - 1u);
    const __m512d dx = _mm512_sub_pd(vxa, _mm512_maskz_loadu_pd(lanes, X + k));
    const __m512d dy = _mm512_sub_pd(vya, _mm512_maskz_loadu_pd(lanes, Y + k));
    const __m512d dz = _mm512_sub_pd(vza, _mm512_maskz_loadu_pd(lanes, Z + k));
    const __m512d r2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                     _mm512_mul_pd(dz, dz));
    const __mmask8 keep = _mm512_mask_cmp_pd_mask(lanes, r2, vR2, _CMP_LT_OQ);
    _mm512_storeu_pd(RR + m, _mm512_maskz_compress_pd(keep, r2));
    if (sizeof(PetscInt) == 4) {
      const __m256i slot = _mm256_add_epi32(_mm256_set1_epi32((int)(begin + k)),
                                            _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
      _mm256_storeu_si256((__m256i *)(void *)(B + m), _mm256_maskz_compress_epi32(keep, slot));
    } else {
      const __m512i slot = _mm512_add_epi64(_mm512_set1_epi64((long long)(begin + k)),
                                            _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7));
      _mm512_storeu_si512((void *)(B + m), _mm512_maskz_compress_epi64(keep, slot));
    }
    m += __builtin_popcount((unsigned)keep);
  }
  return m;
}

// The same row pass with AVX2 (no compress instruction): four candidates per iteration, the
// accepted lanes moved to the front by a permutation looked up from the 4-bit keep mask and
// stored whole (up to 4 entries past the returned count overwritten). Same list, order, bits.
struct Avx2Compress {
  alignas(32) int pd[16][8];     // _mm256_permutevar8x32_ps indices: kept double lanes first
  alignas(16) int epi32[16][4];  // _mm_permutevar_ps indices: kept 32-bit lanes first
  Avx2Compress() {
    for (int mask = 0; mask < 16; ++mask) {
      for (int l = 0; l < 8; ++l) pd[mask][l] = 0;
      for (int l = 0; l < 4; ++l) epi32[mask][l] = 0;
      int p = 0;
      for (int l = 0; l < 4; ++l)
        if (mask >> l & 1) {
          pd[mask][2 * p] = 2 * l;
          pd[mask][2 * p + 1] = 2 * l + 1;
          epi32[mask][p] = l;
          ++p;
        }
    }
  }
};
const Avx2Compress g_avx2_compress;

__attribute__((target("avx2"))) PetscInt RowAcceptAVX2(
    Real xa, Real ya, Real za, const Real *__restrict X, const Real *__restrict Y,
    const Real *__restrict Z, PetscInt begin, PetscInt len, Real R2, PetscInt *__restrict B,
    Real *__restrict RR) {
  const __m256d vxa = _mm256_set1_pd(xa), vya = _mm256_set1_pd(ya), vza = _mm256_set1_pd(za),
                vR2 = _mm256_set1_pd(R2);
  const __m256i lane = _mm256_setr_epi64x(0, 1, 2, 3);
  PetscInt m = 0;
  for (PetscInt k = 0; k < len; k += 4) {
    const __m256i in =
        _mm256_cmpgt_epi64(_mm256_set1_epi64x((long long)(len - k)), lane);  // lanes < len - k
    // whole loads: past the row they read the next rows or the padding (CellList::Build), whose
    // lanes the mask drops
    const __m256d dx = _mm256_sub_pd(vxa, _mm256_loadu_pd(X + k));
    const __m256d dy = _mm256_sub_pd(vya, _mm256_loadu_pd(Y + k));
    const __m256d dz = _mm256_sub_pd(vza, _mm256_loadu_pd(Z + k));
    const __m256d r2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                                     _mm256_mul_pd(dz, dz));
    const int keep = _mm256_movemask_pd(
        _mm256_and_pd(_mm256_cmp_pd(r2, vR2, _CMP_LT_OQ), _mm256_castsi256_pd(in)));
    const __m256i perm = _mm256_load_si256((const __m256i *)(const void *)g_avx2_compress.pd[keep]);
    _mm256_storeu_pd(RR + m,
                     _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(r2), perm)));
    if (sizeof(PetscInt) == 4) {
      const __m128i slot =
          _mm_add_epi32(_mm_set1_epi32((int)(begin + k)), _mm_setr_epi32(0, 1, 2, 3));
      const __m128i ctrl =
          _mm_load_si128((const __m128i *)(const void *)g_avx2_compress.epi32[keep]);
      _mm_storeu_si128((__m128i *)(void *)(B + m),
                       _mm_castps_si128(_mm_permutevar_ps(_mm_castsi128_ps(slot), ctrl)));
    } else {
      const __m256i slot = _mm256_add_epi64(_mm256_set1_epi64x((long long)(begin + k)), lane);
      _mm256_storeu_si256((__m256i *)(void *)(B + m), _mm256_permutevar8x32_epi32(slot, perm));
    }
    m += __builtin_popcount((unsigned)keep);
  }
  return m;
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored \
    "-Wmaybe-uninitialized"  // GCC 12: the intrinsics' undefined pass-through operand
// r_a - r_b of eight neighbours from their records q[k] = (x, y, z, 0): [q0 | q2], [q1 | q3],
// [q4 | q6], [q5 | q7], whose unpacks pair neighbours 0-1, 2-3, ..., then the lanes in order;
// and r2 as in RowDistances.
__attribute__((target("avx512f,avx512vl"))) inline void Displacements8(const __m256d q[8],
                                                                       __m512d xa, __m512d ya,
                                                                       __m512d za, __m512d *dx,
                                                                       __m512d *dy, __m512d *dz,
                                                                       __m512d *r2) {
  const __m512d zA = _mm512_insertf64x4(_mm512_castpd256_pd512(q[0]), q[2], 1);
  const __m512d zB = _mm512_insertf64x4(_mm512_castpd256_pd512(q[1]), q[3], 1);
  const __m512d zC = _mm512_insertf64x4(_mm512_castpd256_pd512(q[4]), q[6], 1);
  const __m512d zD = _mm512_insertf64x4(_mm512_castpd256_pd512(q[5]), q[7], 1);
  const __m512d lo0 = _mm512_unpacklo_pd(zA, zB),
                hi0 = _mm512_unpackhi_pd(zA, zB);  // (x, z), (y, 0) of 0-3
  const __m512d lo1 = _mm512_unpacklo_pd(zC, zD), hi1 = _mm512_unpackhi_pd(zC, zD);  // of 4-7
  *dx = _mm512_sub_pd(xa, _mm512_shuffle_f64x2(lo0, lo1, 0x88));
  *dy = _mm512_sub_pd(ya, _mm512_shuffle_f64x2(hi0, hi1, 0x88));
  *dz = _mm512_sub_pd(za, _mm512_shuffle_f64x2(lo0, lo1, 0xDD));
  *r2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(*dx, *dx), _mm512_mul_pd(*dy, *dy)),
                      _mm512_mul_pd(*dz, *dz));
}

// A kept list's entries with AVX-512, eight per iteration: B = L, r_ab = r_a - r_b and r2 as in
// RowDistances / Displacements (the same IEEE operations, so the same bits). The positions come
// from the records xyz (x, y, z, 0 per slot): eight 32-byte loads and a transpose instead of 24
// single loads, and whole-vector stores (the scalar loop was bound by its five stores a pair).
// Lanes past n are neither loaded from L nor stored.
template <bool kDisplacements>
__attribute__((target("avx512f,avx512vl"))) void KeptAVX512(
    Real xa, Real ya, Real za, const Real *__restrict xyz, const PetscInt *__restrict L, PetscInt n,
    PetscInt *__restrict B, Real *__restrict RR, Real *__restrict DX, Real *__restrict DY,
    Real *__restrict DZ) {
  const __m512d vxa = _mm512_set1_pd(xa), vya = _mm512_set1_pd(ya), vza = _mm512_set1_pd(za);
  for (PetscInt j = 0; j < n; j += 8) {
    const PetscInt left = n - j;
    const __mmask8 lanes = left >= 8 ? (__mmask8)0xFF : (__mmask8)((1u << left) - 1u);
    if constexpr (sizeof(PetscInt) == 4)
      _mm256_mask_storeu_epi32((void *)(B + j), lanes,
                               _mm256_maskz_loadu_epi32(lanes, (const void *)(L + j)));
    else
      _mm512_mask_storeu_epi64((void *)(B + j), lanes,
                               _mm512_maskz_loadu_epi64(lanes, (const void *)(L + j)));
    __m256d q[8];
    if (left >= 8)
      for (int k = 0; k < 8; ++k) q[k] = _mm256_loadu_pd(xyz + 4 * (size_t)L[j + k]);
    else
      for (int k = 0; k < 8; ++k)
        q[k] = _mm256_loadu_pd(xyz + 4 * (size_t)L[j + (k < left ? k : 0)]);
    __m512d dx, dy, dz, r2;
    Displacements8(q, vxa, vya, vza, &dx, &dy, &dz, &r2);
    _mm512_mask_storeu_pd(RR + j, lanes, r2);
    if (kDisplacements) {
      _mm512_mask_storeu_pd(DX + j, lanes, dx);
      _mm512_mask_storeu_pd(DY + j, lanes, dy);
      _mm512_mask_storeu_pd(DZ + j, lanes, dz);
    }
  }
}
// Verlet candidates filtered with AVX-512, eight per iteration: slot b = slot_of[cand[j]], r2 as
// in RowDistances (the same bits), the (slot, r2) with r2 < R2 compressed and stored whole: up
// to 8 entries past the returned count are overwritten (the caller reserves them). The same
// entries in the same order as the scalar filter (whose loop waited on its dependent loads).
template <typename Int>
__attribute__((target("avx512f,avx512vl"))) PetscInt CandidatesAVX512(
    Real xa, Real ya, Real za, const Real *__restrict xyz, const PetscInt *__restrict slot_of,
    const Int *__restrict cand, PetscInt len, Real R2, PetscInt *__restrict B,
    Real *__restrict RR) {
  const __m512d vxa = _mm512_set1_pd(xa), vya = _mm512_set1_pd(ya), vza = _mm512_set1_pd(za),
                vR2 = _mm512_set1_pd(R2);
  PetscInt m = 0;
  alignas(32) PetscInt b[8];
  for (PetscInt j = 0; j < len; j += 8) {
    const PetscInt left = len - j;
    const __mmask8 lanes = left >= 8 ? (__mmask8)0xFF : (__mmask8)((1u << left) - 1u);
    const int k_end = left >= 8 ? 8 : (int)left;
    for (int k = 0; k < 8; ++k) b[k] = slot_of[cand[j + (k < k_end ? k : 0)]];
    __m256d q[8];
    for (int k = 0; k < 8; ++k) q[k] = _mm256_loadu_pd(xyz + 4 * (size_t)b[k]);
    __m512d dx, dy, dz, r2;
    Displacements8(q, vxa, vya, vza, &dx, &dy, &dz, &r2);
    const __mmask8 keep = _mm512_mask_cmp_pd_mask(lanes, r2, vR2, _CMP_LT_OQ);
    _mm512_storeu_pd(RR + m, _mm512_maskz_compress_pd(keep, r2));
    if constexpr (sizeof(PetscInt) == 4)
      _mm256_storeu_si256(
          (__m256i *)(void *)(B + m),
          _mm256_maskz_compress_epi32(keep, _mm256_load_si256((const __m256i *)(const void *)b)));
    else
      _mm512_storeu_si512((void *)(B + m),
                          _mm512_maskz_compress_epi64(keep, _mm512_load_si512((const void *)b)));
    m += __builtin_popcount((unsigned)keep);
  }
  return m;
}
#pragma GCC diagnostic pop

bool g_wide_rows = true, g_avx2_rows_only = false;

bool HaveAVX512Rows() { return CpuHasAVX512Lists() && g_wide_rows && !g_avx2_rows_only; }
bool HaveAVX2Rows() {
  static const bool have = __builtin_cpu_supports("avx2");
  return have && g_wide_rows;
}
#endif

// The distance from x to the slab [c0, c1] of a row of cells along one axis (0 inside it).
inline Real GapToCell(Real x, Real c0, Real c1) {
  return std::max<Real>(std::max<Real>(c0 - x, x - c1), 0.0);
}

// Passes (1) and (2) of a scan over the rows [ranges, ranges + nr): the (slot, r2) with
// r2 < R2 appended to B, RR from entry n on, rows in order, slots ascending; returns the new
// count. The widest row pass the CPU has (AVX-512, AVX2), else the portable one: the same
// entries, order and bits. B and RR hold n + the rows' candidates + 8 entries.
inline PetscInt AcceptRows(Real xa, Real ya, Real za, const Real *X, const Real *Y, const Real *Z,
                           const SlotRange *ranges, int nr, Real R2, PetscInt n, PetscInt *B,
                           Real *RR) {
#ifdef IMPACTSPH_AVX512_ROWS
  if (HaveAVX512Rows()) {
    for (int r = 0; r < nr; ++r) {
      const PetscInt begin = ranges[r].begin, len = ranges[r].end - begin;
      n += RowAcceptAVX512(xa, ya, za, X + begin, Y + begin, Z + begin, begin, len, R2, B + n,
                           RR + n);
    }
    return n;
  }
  if (HaveAVX2Rows()) {
    for (int r = 0; r < nr; ++r) {
      const PetscInt begin = ranges[r].begin, len = ranges[r].end - begin;
      n +=
          RowAcceptAVX2(xa, ya, za, X + begin, Y + begin, Z + begin, begin, len, R2, B + n, RR + n);
    }
    return n;
  }
#endif
  for (int r = 0; r < nr; ++r) {
    const PetscInt begin = ranges[r].begin, len = ranges[r].end - begin;
    Real *cand =
        RR + n;  // candidates' r2 at [n, n + len); compacted in place (write index <= read index)
    RowDistances(xa, ya, za, X + begin, Y + begin, Z + begin, len, cand);
    PetscInt m = n;
    for (PetscInt k = 0; k < len; ++k) {
      const Real r2 = cand[k];
      B[m] = begin + k;
      RR[m] = r2;
      m += (r2 < R2);
    }
    n = m;
  }
  return n;
}

}  // namespace

template <bool kDisplacements>
IMPACTSPH_SIMD_CLONES void CellList::Scan(PetscInt a, Real radius, NeighbourList &nl) const {
  const Domain &dom = *domain_;
  const Real xa = sx_[0][a], ya = sx_[1][a], za = sx_[2][a];
  const Real R2 = radius * radius, Rpad = radius * (1.0 + 1e-12);
  const Real *X = sx_[0].data(), *Y = sx_[1].data(), *Z = sx_[2].data();
  int ylo = 0, yhi = 0, zlo = 0, zhi = 0;
  ylo = std::max(dom.CellCoord(1, ya - Rpad) - c0_[1], 0);
  yhi = std::min(dom.CellCoord(1, ya + Rpad) - c0_[1], nc_[1] - 1);
  if (dim_ == 3) {
    zlo = std::max(dom.CellCoord(2, za - Rpad) - c0_[2], 0);
    zhi = std::min(dom.CellCoord(2, za + Rpad) - c0_[2], nc_[2] - 1);
  }
  const Real csy = dom.CellSize(1), csz = dom.CellSize(2);
  const Real ly = dom.Lower()[1], lz = dom.Lower()[2];
  PetscInt n = 0;
  // Candidates are processed in three passes per batch of rows: (1) squared distances of
  // every candidate of a row (vectorised), (2) branch-free compaction of (slot, r2) for
  // r2 < R2, (3) displacements of the accepted neighbours only. The list, its order and
  // its values are those of the single-pass scan: rows in (z, y) order, slots ascending.
  SlotRange ranges[kMaxRanges];
  int nr = 0;
  PetscInt ncand = 0;
  // Out of line, one copy, as the compiler made it before its passes moved to AcceptRows (so the
  // scan's code is unchanged): it is called at three places.
  auto flush = [&]() __attribute__((noinline)) {
    nl.Reserve(
        (size_t)(n + ncand + 8));  // 8: the whole-vector stores of the AVX-512 / AVX2 row passes
    const PetscInt first = n;
    n = AcceptRows(xa, ya, za, X, Y, Z, ranges, nr, R2, n, nl.b.data(), nl.r2.data());
    if (kDisplacements) Displacements(xa, ya, za, X, Y, Z, first, n, nl);
    nr = 0;
    ncand = 0;
  };
  // The rows' x extents in passes of their own (the square roots and cell coordinates of all
  // rows are independent, so they pipeline and vectorise): the rows, cells and order of a
  // row-at-a-time loop, so the same candidates.
  Real rem[kMaxRows], cell_lo[kMaxRows], cell_hi[kMaxRows];
  PetscInt row_of[kMaxRows];
  int nrows = 0;
  const Real lx = dom.Lower()[0], icx = dom.InvCellSize(0);
  const int xmax = nc_[0] - 1;
  auto rows = [&]() {
    for (int k = 0; k < nrows; ++k) {  // Domain::CellCoord of x_a -+ the row's extent
      const Real ext = std::sqrt(std::max<Real>(rem[k], 0.0));
      cell_lo[k] = std::floor((xa - ext - lx) * icx);
      cell_hi[k] = std::floor((xa + ext - lx) * icx);
    }
    for (int k = 0; k < nrows; ++k) {
      if (rem[k] < 0) continue;
      const int xlo = std::max(static_cast<int>(cell_lo[k]) - c0_[0], 0);
      const int xhi = std::min(static_cast<int>(cell_hi[k]) - c0_[0], xmax);
      if (xlo > xhi) continue;
      const PetscInt begin = cell_start_[row_of[k] + xlo], end = cell_start_[row_of[k] + xhi + 1];
      if (end == begin) continue;
      ranges[nr++] = {begin, end};
      ncand += end - begin;
      if (nr == kMaxRanges) flush();
    }
    nrows = 0;
  };
  for (int cz = zlo; cz <= zhi; ++cz) {
    Real dzmin = 0;
    if (dim_ == 3) {
      const Real zc0 = lz + (cz + c0_[2]) * csz;
      dzmin = GapToCell(za, zc0, zc0 + csz);
    }
    for (int cy = ylo; cy <= yhi; ++cy) {
      const Real yc0 = ly + (cy + c0_[1]) * csy;
      const Real dymin = GapToCell(ya, yc0, yc0 + csy);
      rem[nrows] = Rpad * Rpad - dymin * dymin - dzmin * dzmin;
      row_of[nrows++] = nc_[0] * (cy + nc_[1] * cz);
      if (nrows == kMaxRows) rows();
    }
  }
  rows();
  if (nr) flush();
  nl.n = n;
}

template <bool kDisplacements>
bool CellList::KeepThrough(PetscInt a, NeighbourList &nl) const {
  const PetscInt nt = NumTotal();
  if (kept_through_ == 0) {
    kept_start_.assign(nt + 1, 0);
    kept_.clear();
  }
  bool scanned = false;
  while (kept_through_ < nt && kept_through_ <= a) {
    const PetscInt s = kept_through_;
    if (kept_next_owned_ < owned_slots_.size() && owned_slots_[kept_next_owned_] == s) {
      NeighbourList &into = s == a ? nl : kept_work_;  // the caller's list: into its own work space
      if (verlet_valid_) {
        if (s == a)
          FromCandidates<kDisplacements>(s, into);
        else
          FromCandidates<false>(s, into);
      } else if (build_verlet_) {
        if (s == a)
          ScanKeepingCandidates<kDisplacements>(s, into);
        else
          ScanKeepingCandidates<false>(s, into);
      } else {
        if (s == a)
          Scan<kDisplacements>(s, keep_radius_, into);
        else
          Scan<false>(s, keep_radius_, into);
      }
      kept_.insert(kept_.end(), into.b.begin(), into.b.begin() + into.n);
      scanned = s == a;
      ++kept_next_owned_;
    }
    kept_start_[s + 1] = (PetscInt)kept_.size();
    ++kept_through_;
    if (kept_next_owned_ ==
        owned_slots_.size()) {  // the rest are ghosts: empty lists, and the lists are complete
      for (PetscInt g = kept_through_; g < nt; ++g) kept_start_[g + 1] = (PetscInt)kept_.size();
      kept_through_ = nt;
    }
  }
  if (kept_through_ == nt) {
    kept_valid_ = true;
    if (build_verlet_)
      verlet_valid_ = true;  // the next Build of the same particles may filter them
  }
  return scanned;
}

// The list of owned slot a at the kept radius from a scan at radius (1 + skin): its slots kept
// as candidates (local indices), the entries with r2 < R^2 (same bits: the scan's r2) returned.
template <bool kDisplacements>
void CellList::ScanKeepingCandidates(PetscInt a, NeighbourList &nl) const {
  const Real R2 = keep_radius_ * keep_radius_;
  Scan<false>(a, keep_radius_ * (1 + verlet_skin_), verlet_work_);
  const PetscInt i = order_[a];
  if (vstart_.size() < (size_t)n_owned_) vstart_.resize(n_owned_), vlen_.resize(n_owned_);
  if (kept_next_owned_ == 0) verlet_.clear();  // the first owned slot of this Build
  vstart_[i] = (PetscInt)verlet_.size();
  vlen_[i] = verlet_work_.n;
  nl.Reserve((size_t)verlet_work_.n);
  PetscInt m = 0;
  for (PetscInt j = 0; j < verlet_work_.n; ++j) {
    const PetscInt b = verlet_work_.b[j];
    verlet_.push_back(order_[b]);
    nl.b[m] = b;
    nl.r2[m] = verlet_work_.r2[j];
    m += verlet_work_.r2[j] < R2;
  }
  nl.n = m;
  if (kDisplacements)
    Displacements(sx_[0][a], sx_[1][a], sx_[2][a], sx_[0].data(), sx_[1].data(), sx_[2].data(), 0,
                  m, nl);
}

// The list of owned slot a from its candidates: the current slots within R, r2 with the scan's
// expression, sorted by slot (insertion sort: between the stages of a step few particles change
// cells, so the mapped candidates are nearly in order).
template <bool kDisplacements>
void CellList::FromCandidates(PetscInt a, NeighbourList &nl) const {
  const Real R2 = keep_radius_ * keep_radius_;
  const PetscInt i = order_[a], begin = vstart_[i], len = vlen_[i];
  nl.Reserve((size_t)len + 8);  // + 8: the AVX-512 filter's whole-vector stores
  const Real *__restrict X = sx_[0].data(), *__restrict Y = sx_[1].data(),
                         *__restrict Z = sx_[2].data();
  const Real xa = X[a], ya = Y[a], za = Z[a];
  PetscInt *B = nl.b.data();
  Real *RR = nl.r2.data();
  PetscInt m = 0;
#ifdef IMPACTSPH_AVX512_ROWS
  if (HaveAVX512Rows()) {
    m = CandidatesAVX512(xa, ya, za, sxyz_.data(), slot_of_.data(), verlet_.data() + begin, len, R2,
                         B, RR);
  } else
#endif
  {
    for (PetscInt j = 0; j < len; ++j) {
      const PetscInt b = slot_of_[verlet_[begin + j]];
      const Real dx = xa - X[b], dy = ya - Y[b], dz = za - Z[b];
      const Real r2 = dx * dx + dy * dy + dz * dz;
      B[m] = b;
      RR[m] = r2;
      m += r2 < R2;
    }
  }
  for (PetscInt j = 1; j < m; ++j) {
    const PetscInt b = B[j];
    const Real r2 = RR[j];
    PetscInt k = j;
    for (; k > 0 && B[k - 1] > b; --k) {
      B[k] = B[k - 1];
      RR[k] = RR[k - 1];
    }
    B[k] = b;
    RR[k] = r2;
  }
  nl.n = m;
  if (kDisplacements) Displacements(xa, ya, za, X, Y, Z, 0, m, nl);
}

void CellList::KeepLists() const {
  KeepThrough<false>(NumTotal(), kept_work_);
  kept_valid_ = true;
}

// The kept list of slot a with the scan's expressions: r_ab = r_a - r_b, r2 as in RowDistances.
template <bool kDisplacements>
IMPACTSPH_SIMD_CLONES void CellList::FromKept(PetscInt a, NeighbourList &nl) const {
  const PetscInt begin = kept_start_[a], n = kept_start_[a + 1] - begin;
  nl.Reserve((size_t)n);
  const PetscInt *__restrict L = kept_.data() + begin;
  const Real *__restrict X = sx_[0].data(), *__restrict Y = sx_[1].data(),
                         *__restrict Z = sx_[2].data();
  const Real xa = X[a], ya = Y[a], za = Z[a];
  PetscInt *__restrict B = nl.b.data();
  Real *__restrict RR = nl.r2.data(), *__restrict DX = nl.dx.data(), *__restrict DY = nl.dy.data(),
                   *__restrict DZ = nl.dz.data();
#ifdef IMPACTSPH_AVX512_ROWS
  if (HaveAVX512Rows()) {
    KeptAVX512<kDisplacements>(xa, ya, za, sxyz_.data(), L, n, B, RR, DX, DY, DZ);
    nl.n = n;
    return;
  }
#endif
  for (PetscInt j = 0; j < n; ++j) {
    const PetscInt b = L[j];
    const Real dx = xa - X[b], dy = ya - Y[b], dz = za - Z[b];
    B[j] = b;
    RR[j] = dx * dx + dy * dy + dz * dz;
    if (kDisplacements) {
      DX[j] = dx;
      DY[j] = dy;
      DZ[j] = dz;
    }
  }
  nl.n = n;
}

const PetscInt *CellList::KeptSlots(PetscInt a, Real radius, PetscInt *n) const {
  *n = 0;
  if (radius != keep_radius_) return nullptr;
  if (!kept_valid_) KeepLists();  // any slot's list, in any order: all of them now
  *n = kept_start_[a + 1] - kept_start_[a];
  return kept_.data() + kept_start_[a];
}

void CellList::Neighbours(PetscInt a, Real radius, NeighbourList &nl) const {
  if (radius == keep_radius_) {
    if (!kept_valid_ && a >= kept_through_ && KeepThrough<true>(a, nl)) return;
    FromKept<true>(a, nl);
  } else {
    Scan<true>(a, radius, nl);
  }
}

bool CellList::UseWideRows(bool on, bool avx2_only) {
#ifdef IMPACTSPH_AVX512_ROWS
  g_wide_rows = on;
  g_avx2_rows_only = avx2_only;
  return HaveAVX512Rows() || HaveAVX2Rows();
#else
  (void)on;
  (void)avx2_only;
  return false;
#endif
}

void CellList::ScanDistances(PetscInt a, Real radius, NeighbourList &nl) const {
  Scan<false>(a, radius, nl);
}

void CellList::NeighbourDistances(PetscInt a, Real radius, NeighbourList &nl) const {
  if (radius == keep_radius_) {
    if (!kept_valid_ && a >= kept_through_ && KeepThrough<false>(a, nl)) return;
    FromKept<false>(a, nl);
  } else {
    Scan<false>(a, radius, nl);
  }
}

}  // namespace impactsph
