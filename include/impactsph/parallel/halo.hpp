// SPDX-License-Identifier: BSD-2-Clause
// Ghost (halo) particles kept outside the swarm and refreshed with a PetscSF:
// roots are owned particles, leaves are ghosts (neighbour-rank copies and periodic images).
// Rebuilt after each migration; Broadcast() refreshes any per-particle field.
#pragma once
#include <petscsf.h>

#include <map>
#include <vector>

#include "impactsph/domain/domain.hpp"

namespace impactsph {

// The halo restricted to some owned particles (Halo::Subset): roots are the selected owned
// particles in local order, leaves their ghost copies in ghost order. For fields too wide
// to broadcast for every particle (the walls' Shepard chains of the implicit operator's Jacobian).
struct HaloSubset {
  HaloSubset() = default;
  HaloSubset(const HaloSubset &) = delete;
  HaloSubset &operator=(const HaloSubset &) = delete;
  ~HaloSubset();
  PetscInt num_roots = 0, num_leaves = 0;
  std::vector<PetscInt> root_of_owned;  // per owned particle: its root, -1 if not selected
  std::vector<PetscInt> leaf_of_ghost;  // per ghost: its leaf, -1 if its particle is not selected
  PetscSF sf = nullptr;
};

class Halo {
 public:
  Halo() = default;
  Halo(const Halo &) = delete;
  Halo &operator=(const Halo &) = delete;
  ~Halo();

  // Collective. x_owned: n_owned * dim positions [m] of the owned particles, already
  // wrapped and on their owner rank. Every owned particle within HaloReach() of another
  // rank's box (or of its own box through a periodic boundary) becomes a ghost there.
  PetscErrorCode Build(const Domain &domain, PetscInt n_owned, const Real *x_owned);

  PetscInt NumOwned() const { return n_owned_; }
  PetscInt NumGhosts() const { return (PetscInt)shift_.size(); }
  const std::vector<int> &ShiftCodes() const { return shift_; }
  // Traffic of this rank (for cost models): ghosts received from other ranks, the ranks they
  // come from (messages per broadcast), and since construction the broadcasts and their bytes
  // received from other ranks.
  PetscInt NumRemoteGhosts() const { return n_remote_; }
  int NumSourceRanks() const { return n_sources_; }
  long long Broadcasts() const { return broadcasts_; }
  double BytesReceived() const { return bytes_received_; }

  // ghost[g*bs .. g*bs+bs) = owned[root(g)*bs ..]. Collective.
  PetscErrorCode Broadcast(const void *owned, void *ghost, MPI_Datatype base, int bs);
  template <typename T>
  PetscErrorCode Broadcast(const T *owned, T *ghost, int bs = 1);
  // The plan of the selected owned particles (selected: one per owned particle). Collective.
  PetscErrorCode Subset(const std::vector<unsigned char> &selected, HaloSubset *plan);
  // leaves[l*bs .. l*bs+bs) = roots[root(l)*bs ..] over a plan of Subset. Collective.
  PetscErrorCode Broadcast(const HaloSubset &plan, const Real *roots, Real *leaves, int bs);
  // Positions: broadcast then apply each ghost's periodic shift.
  PetscErrorCode BroadcastPositions(const Real *x_owned, Real *x_ghost);

 private:
  PetscErrorCode Unit(MPI_Datatype base, int bs, MPI_Datatype *unit);
  const Domain *domain_ = nullptr;
  MPI_Comm comm_ = MPI_COMM_NULL;  // private duplicate for the build messages
  PetscInt n_owned_ = 0;
  std::vector<int> shift_;
  PetscInt n_remote_ = 0;
  int n_sources_ = 0;
  long long broadcasts_ = 0;
  double bytes_received_ = 0;
  PetscSF sf_ = nullptr;
  std::map<std::pair<MPI_Datatype, int>, MPI_Datatype> units_;
};

template <typename T>
struct MpiTypeOf;
template <>
struct MpiTypeOf<double> {
  static MPI_Datatype Get() { return MPI_DOUBLE; }
};
template <>
struct MpiTypeOf<int> {
  static MPI_Datatype Get() { return MPI_INT; }
};
template <>
struct MpiTypeOf<long long> {
  static MPI_Datatype Get() { return MPI_LONG_LONG; }
};
template <>
struct MpiTypeOf<long> {
  static MPI_Datatype Get() { return MPI_LONG; }
};

template <typename T>
PetscErrorCode Halo::Broadcast(const T *owned, T *ghost, int bs) {
  return Broadcast(static_cast<const void *>(owned), static_cast<void *>(ghost),
                   MpiTypeOf<T>::Get(), bs);
}

}  // namespace impactsph
