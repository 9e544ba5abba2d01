// SPDX-License-Identifier: BSD-2-Clause
// Cell-linked list over owned + ghost particles, on the domain's *global* cell grid.
// Particles are sorted by (cell, id) into structure-of-arrays copies, so that
// (i) each x-row of cells is one contiguous range (cache-friendly inner loops) and
// (ii) the order of neighbour contributions is fixed by the global grid and the ids,
// not by the decomposition: sums are bitwise equal on any number of ranks.
#pragma once
#include <vector>

#include "impactsph/domain/domain.hpp"

namespace impactsph {

// Neighbours of one particle, in deterministic order. Filled by CellList::Neighbours.
struct NeighbourList {
  PetscInt n = 0;
  std::vector<PetscInt> b;           // sorted slot of each neighbour
  std::vector<Real> r2, dx, dy, dz;  // r_a - r_b and its squared length
  void Reserve(size_t cap) {
    if (b.size() < cap) {
      b.resize(cap);
      r2.resize(cap);
      dx.resize(cap);
      dy.resize(cap);
      dz.resize(cap);
    }
  }
};

class CellList {
 public:
  // x: n_total * dim positions (owned first, then ghosts), id: n_total ids.
  PetscErrorCode Build(const Domain &domain, PetscInt n_owned, PetscInt n_total, const Real *x,
                       const GlobalId *id);

  PetscInt NumOwned() const { return n_owned_; }
  PetscInt NumTotal() const { return (PetscInt)order_.size(); }
  // sorted slot -> local index (owned < NumOwned() <= ghosts)
  const std::vector<PetscInt> &Order() const { return order_; }
  // sorted slots of the owned particles, ascending
  const std::vector<PetscInt> &OwnedSlots() const { return owned_slots_; }
  const Real *X(int d) const { return sx_[d].data(); }
  PetscInt NumCells() const { return (PetscInt)cell_start_.size() - 1; }
  size_t MemoryBytes() const;

  // sorted[k*bs + c] = local[Order()[k]*bs + c]
  template <typename T>
  void Gather(const T *local, T *sorted, int bs = 1) const {
    const PetscInt n = NumTotal();
    for (PetscInt k = 0; k < n; ++k)
      for (int c = 0; c < bs; ++c) sorted[k * bs + c] = local[order_[k] * bs + c];
  }

  // All particles b (self included) with |r_a - r_b|^2 < radius^2, radius <= the
  // domain's interaction radius; order: z-row, y-row, then (cell, id).
  void Neighbours(PetscInt a, Real radius, NeighbourList &nl) const;
  // Lists at this radius (the kernel support) are kept from their first use until the next
  // Build: one scan per evaluation for all units. Only the slots are kept; r_ab and r2 are
  // recomputed with the scan's own expressions, so lists and values are bitwise those of a scan.
  // The first unit that walks the owned slots in ascending order builds them as it goes and
  // takes each list from the scan itself (no second pass over the pairs).
  void KeepListsAt(Real radius) { keep_radius_ = radius; }
  // Verlet candidates: when the same particles (ids, local order) are built again, as in the
  // stages of one time step, the kept lists are filtered from candidates within
  // radius (1 + skin) found by the last scan, while no particle has moved skin radius / 2 since;
  // each filtered list is sorted by slot, so lists and bits are those of a scan. Candidates are
  // gathered only after a set of particles was built at least twice (skin 0: never), and only
  // while the last gathering served two builds or more (else again after eight builds).
  void SetVerletSkin(Real skin_over_radius) { verlet_skin_ = skin_over_radius; }
  // Drops the candidates (the next lists come from a scan), as a migration would: for benchmarks.
  void ForgetCandidates() {
    set_ids_.clear();
    verlet_valid_ = false;
  }
  // Kept lists of the last evaluation that came from candidates (0: from a scan).
  bool ListsFromCandidates() const { return from_candidates_; }
  // Whether the last Build's scans gather candidates.
  bool GathersCandidates() const { return build_verlet_; }
  size_t KeptPairs() const { return kept_.size(); }
  // The kept list of slot a (ascending slots, as Neighbours gives them) when lists at this
  // radius are kept, else nullptr; *n its length.
  const PetscInt *KeptSlots(PetscInt a, Real radius, PetscInt *n) const;
  // The list of any slot (owned or ghost; a ghost's is cut at the local box) by a scan,
  // without displacements: the bits of the kept lists where both exist.
  void ScanDistances(PetscInt a, Real radius, NeighbourList &nl) const;
  // The same list (n, b, r2: same particles, order and bits) without the displacements
  // dx, dy, dz, which are left unspecified: for sums that need only |r_ab| (eq. 3, 1a).
  void NeighbourDistances(PetscInt a, Real radius, NeighbourList &nl) const;
  // The scan's row pass (AVX-512 or else AVX2), the kept lists' pass and the candidates'
  // filter (AVX-512) where the CPU has them (the default; avx2_only: the AVX2 row pass even
  // where AVX-512 exists, the other two portable), or the portable passes (same lists and
  // bits). Returns whether a wide pass is in use. For tests and benchmarks.
  static bool UseWideRows(bool on, bool avx2_only = false);

 private:
  const Domain *domain_ = nullptr;
  int dim_ = 3;
  PetscInt n_owned_ = 0;
  int c0_[3] = {0, 0, 0}, nc_[3] = {1, 1, 1};
  std::vector<PetscInt> order_, owned_slots_, cell_start_;
  static constexpr PetscInt kRowPad =
      4;  // sx_ entries past NumTotal() (0): whole-vector loads of a row's end
  std::vector<Real> sx_[3];
  std::vector<Real> sxyz_;  // x, y, z, 0 per slot (the same values): one load per neighbour in the
                            // AVX-512 list pass
  std::vector<PetscInt> key_;  // work space
  Real keep_radius_ = -1;
  mutable bool kept_valid_ = false;
  mutable std::vector<PetscInt> kept_start_, kept_;  // per sorted slot: [start, start+1) into kept_
  mutable PetscInt kept_through_ = 0;   // kept_start_ set for the slots < kept_through_
  mutable size_t kept_next_owned_ = 0;  // owned_slots_ index of the next list to build
  mutable NeighbourList kept_work_;
  // Verlet candidates (local indices, per owned local index: [vstart, vstart + vlen)), the ids
  // and positions of the build that found them.
  Real verlet_skin_ = 0;
  bool build_verlet_ = false;          // this Build's scans gather candidates
  bool from_candidates_ = false;       // this Build's lists are filtered from candidates
  mutable bool verlet_valid_ = false;  // the kept lists are filtered from the candidates
  int same_set_builds_ = 0, last_set_builds_ = 0;
  // whether gathering pays: builds served by the last gathering's candidates, and eligible
  // builds that did not gather since (Build)
  bool gathering_ = false;
  int filters_since_gather_ = 0, last_gather_filters_ = 2, refused_gathers_ = 0;
  PetscInt set_n_owned_ = -1;
  std::vector<GlobalId> set_ids_;
  std::vector<Real> verlet_x_;
  mutable std::vector<PetscInt> verlet_, vstart_, vlen_, slot_of_;
  mutable NeighbourList verlet_work_;
  void ChooseCandidates(PetscInt n_owned, PetscInt n_total, const Real *x, const GlobalId *id);
  template <bool kDisplacements>
  void FromCandidates(PetscInt a, NeighbourList &nl) const;
  template <bool kDisplacements>
  void ScanKeepingCandidates(PetscInt a, NeighbourList &nl) const;
  template <bool kDisplacements>
  void Scan(PetscInt a, Real radius, NeighbourList &nl) const;
  void KeepLists() const;
  // Builds the kept lists of the slots < a; if a is an owned slot not yet built, its list is
  // scanned into nl (with displacements if asked), kept, and true returned.
  template <bool kDisplacements>
  bool KeepThrough(PetscInt a, NeighbourList &nl) const;
  template <bool kDisplacements>
  void FromKept(PetscInt a, NeighbourList &nl) const;
};

}  // namespace impactsph
