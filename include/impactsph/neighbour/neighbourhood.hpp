// SPDX-License-Identifier: BSD-2-Clause
// Owned + ghost particles of this rank, ready for kernel sums: the halo plan (rebuilt
// after each migration), the ghosted positions and ids, and the sorted cell list.
#pragma once
#include <vector>

#include "impactsph/neighbour/cell_list.hpp"
#include "impactsph/parallel/halo.hpp"
#include "impactsph/particles/particles.hpp"

namespace impactsph {

class Neighbourhood {
 public:
  // After a migration: halo plan from the swarm's positions, ghost ids (collective).
  PetscErrorCode Rebuild(const Particles &particles, const Domain &domain);
  // Owned positions (n_owned * dim, may differ from the swarm's within a step):
  // ghost positions refreshed, cell list rebuilt (collective).
  PetscErrorCode Update(const Real *x_owned);
  PetscErrorCode UpdateFromSwarm(const Particles &particles);

  PetscInt NumOwned() const { return n_owned_; }
  PetscInt NumGhosts() const { return halo_.NumGhosts(); }
  PetscInt NumTotal() const { return n_owned_ + halo_.NumGhosts(); }
  const Domain &GetDomain() const { return *domain_; }
  Halo &GetHalo() { return halo_; }
  const CellList &Cells() const { return cells_; }
  // Neighbour lists at this radius are scanned once per Update and shared by every sum.
  void KeepListsAt(Real radius) { cells_.KeepListsAt(radius); }
  void SetVerletSkin(Real skin_over_radius) { cells_.SetVerletSkin(skin_over_radius); }
  void ForgetCandidates() { cells_.ForgetCandidates(); }
  const std::vector<Real> &Positions() const { return x_; }  // local order, owned first
  const std::vector<GlobalId> &Ids() const { return id_; }

  // local[0 .. n_owned*bs) given; fills the ghost tail by halo broadcast (collective).
  template <typename T>
  PetscErrorCode FillGhosts(T *local, int bs = 1) {
    return halo_.Broadcast(local, local + (size_t)n_owned_ * bs, bs);
  }
  // owned (n_owned*bs) -> sorted (NumTotal()*bs), ghosts refreshed on the way (collective).
  template <typename T>
  PetscErrorCode GhostedSorted(const T *owned, std::vector<T> &sorted, int bs = 1) {
    PetscFunctionBeginUser;
    std::vector<T> &local = Scratch<T>();
    local.resize((size_t)NumTotal() * bs);
    std::copy(owned, owned + (size_t)n_owned_ * bs, local.begin());
    PetscCall(FillGhosts(local.data(), bs));
    sorted.resize(local.size());
    cells_.Gather(local.data(), sorted.data(), bs);
    PetscFunctionReturn(0);
  }
  size_t MemoryBytes() const;

 private:
  template <typename T>
  std::vector<T> &Scratch();
  PetscErrorCode CheckFinite(const Real *x_owned) const;
  const Domain *domain_ = nullptr;
  PetscInt n_owned_ = 0;
  Halo halo_;
  CellList cells_;
  std::vector<Real> x_;
  std::vector<GlobalId> id_;
  std::vector<Real> scratch_real_;
  std::vector<PetscInt> scratch_int_;
  std::vector<GlobalId> scratch_id_;
};

template <>
inline std::vector<Real> &Neighbourhood::Scratch<Real>() {
  return scratch_real_;
}
template <>
inline std::vector<PetscInt> &Neighbourhood::Scratch<PetscInt>() {
  return scratch_int_;
}
template <>
inline std::vector<GlobalId> &Neighbourhood::Scratch<GlobalId>() {
  return scratch_id_;
}

}  // namespace impactsph
