// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/parallel/halo.hpp"

#include <algorithm>
#include <cmath>

#include "impactsph/core/log.hpp"

namespace impactsph {

Halo::~Halo() {
  if (sf_) PetscSFDestroy(&sf_);
  for (auto &u : units_) MPI_Type_free(&u.second);
  if (comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

PetscErrorCode Halo::Unit(MPI_Datatype base, int bs, MPI_Datatype *unit) {
  PetscFunctionBeginUser;
  if (bs == 1) {
    *unit = base;
    PetscFunctionReturn(0);
  }
  auto key = std::make_pair(base, bs);
  auto it = units_.find(key);
  if (it == units_.end()) {
    MPI_Datatype t;
    PetscCallMPI(MPI_Type_contiguous(bs, base, &t));
    PetscCallMPI(MPI_Type_commit(&t));
    it = units_.emplace(key, t).first;
  }
  *unit = it->second;
  PetscFunctionReturn(0);
}

// (About 90 lines: one collective sequence — send lists, the two-sided exchange of (rank, index)
// pairs, the SF — whose steps share their arrays; split, each piece would take them all.)
// 1. Per destination rank, the (owned index, shift code) pairs it needs, in index order.
static std::map<int, std::vector<PetscInt>> HaloSendLists(const Domain &domain, PetscMPIInt rank,
                                                          PetscInt n_owned, const Real *x_owned) {
  const int dim = domain.Dim();
  std::map<int, std::vector<PetscInt>> sends;  // rank -> [index, code, index, code, ...]
  std::vector<std::pair<int, int>> dest;
  // A particle deeper than HaloReach() inside this rank's box (with a margin far above
  // round-off) has no destination: no other box, and no periodic image, comes within reach.
  // Skipping HaloDestinations for it leaves the send lists unchanged.
  Real inner_lo[3] = {0, 0, 0}, inner_hi[3] = {0, 0, 0};
  {
    Real blo[3] = {0, 0, 0}, bhi[3] = {0, 0, 0};
    domain.RankBox(rank, blo, bhi);
    const Real g = domain.HaloReach();
    for (int d = 0; d < dim; ++d) {
      const Real margin =
          1e-6 * g + 1e-12 * (std::fabs(domain.Lower()[d]) + std::fabs(domain.Upper()[d]));
      inner_lo[d] = blo[d] + g + margin;
      inner_hi[d] = bhi[d] - g - margin;
    }
  }
  for (PetscInt i = 0; i < n_owned; ++i) {
    const Real *xi = x_owned + dim * i;
    bool interior = true;
    for (int d = 0; d < dim; ++d)
      interior = interior && xi[d] >= inner_lo[d] && xi[d] <= inner_hi[d];
    if (interior) continue;
    dest.clear();
    domain.HaloDestinations(x_owned + dim * i, rank, dest);
    for (const auto &d : dest) {
      auto &v = sends[d.first];
      v.push_back(i);
      v.push_back(d.second);
    }
  }
  return sends;
}

// 2-3. The pairs each source sends here, received in ascending source rank (a fixed ghost
// layout): source k's pairs at recv[2 offset[k] ...], fromranks[k] its rank. Collective.
static PetscErrorCode ExchangeHaloPairs(MPI_Comm comm, std::map<int, std::vector<PetscInt>> &sends,
                                        std::vector<PetscMPIInt> *sources,
                                        std::vector<PetscInt> *offset_out,
                                        std::vector<PetscInt> *recv_out) {
  PetscFunctionBeginUser;
  // how many pairs each destination gets (two-sided discovery)
  std::vector<PetscMPIInt> toranks, tocounts;
  for (const auto &s : sends) {
    toranks.push_back(s.first);
    tocounts.push_back((PetscMPIInt)(s.second.size() / 2));
  }
  PetscMPIInt nfrom = 0, *fromranks = nullptr, *fromcounts = nullptr;
  PetscCall(PetscCommBuildTwoSided(comm, 1, MPI_INT, (PetscMPIInt)toranks.size(), toranks.data(),
                                   tocounts.data(), &nfrom, &fromranks, &fromcounts));
  // the pair lists, received in ascending source rank
  std::vector<PetscMPIInt> order(nfrom);
  for (PetscMPIInt k = 0; k < nfrom; ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](PetscMPIInt a, PetscMPIInt b) { return fromranks[a] < fromranks[b]; });
  std::vector<PetscInt> offset(nfrom + 1, 0);
  for (PetscMPIInt k = 0; k < nfrom; ++k) offset[k + 1] = offset[k] + fromcounts[order[k]];
  std::vector<PetscInt> recv(2 * offset[nfrom]);
  std::vector<MPI_Request> req;
  const int tag = 7301;
  for (PetscMPIInt k = 0; k < nfrom; ++k) {
    req.emplace_back();
    PetscCallMPI(MPI_Irecv(recv.data() + 2 * offset[k], 2 * fromcounts[order[k]], MPIU_INT,
                           fromranks[order[k]], tag, comm, &req.back()));
  }
  for (auto &s : sends) {
    req.emplace_back();
    PetscCallMPI(MPI_Isend(s.second.data(), (PetscMPIInt)s.second.size(), MPIU_INT, s.first, tag,
                           comm, &req.back()));
  }
  PetscCallMPI(MPI_Waitall((PetscMPIInt)req.size(), req.data(), MPI_STATUSES_IGNORE));
  sources->resize(nfrom);
  for (PetscMPIInt k = 0; k < nfrom; ++k) (*sources)[k] = fromranks[order[k]];
  PetscCall(PetscFree(fromranks));
  PetscCall(PetscFree(fromcounts));
  *offset_out = std::move(offset);
  *recv_out = std::move(recv);
  PetscFunctionReturn(0);
}

PetscErrorCode Halo::Build(const Domain &domain, PetscInt n_owned, const Real *x_owned) {
  PetscFunctionBeginUser;
  PetscCall(RegisterLogEvents());
  PetscCall(PetscLogEventBegin(Events().ghost_build, 0, 0, 0, 0));
  domain_ = &domain;
  if (comm_ == MPI_COMM_NULL) PetscCallMPI(MPI_Comm_dup(domain.Comm(), &comm_));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  n_owned_ = n_owned;
  std::map<int, std::vector<PetscInt>> sends = HaloSendLists(domain, rank, n_owned, x_owned);
  std::vector<PetscMPIInt> from;  // source ranks, ascending
  std::vector<PetscInt> offset, recv;
  PetscCall(ExchangeHaloPairs(comm_, sends, &from, &offset, &recv));
  const PetscMPIInt nfrom = (PetscMPIInt)from.size();
  // 4. The ghost SF: leaf g -> (source rank, source index).
  const PetscInt nghost = offset[nfrom];
  PetscSFNode *remote;
  PetscCall(PetscMalloc1(nghost, &remote));
  shift_.resize(nghost);
  n_remote_ = 0;
  n_sources_ = 0;
  for (PetscMPIInt k = 0; k < nfrom; ++k)
    if (from[k] != rank) {
      n_remote_ += offset[k + 1] - offset[k];
      ++n_sources_;
    }
  for (PetscMPIInt k = 0; k < nfrom; ++k) {
    for (PetscInt g = offset[k]; g < offset[k + 1]; ++g) {
      remote[g].rank = from[k];
      remote[g].index = recv[2 * g];
      shift_[g] = (int)recv[2 * g + 1];
    }
  }
  if (sf_) PetscCall(PetscSFDestroy(&sf_));
  PetscCall(PetscSFCreate(comm_, &sf_));
  PetscCall(
      PetscSFSetGraph(sf_, n_owned, nghost, nullptr, PETSC_COPY_VALUES, remote, PETSC_OWN_POINTER));
  PetscCall(PetscSFSetUp(sf_));
  PetscCall(PetscLogEventEnd(Events().ghost_build, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode Halo::Broadcast(const void *owned, void *ghost, MPI_Datatype base, int bs) {
  PetscFunctionBeginUser;
  PetscCheck(sf_, PETSC_COMM_SELF, PETSC_ERR_ORDER, "Halo::Broadcast before Halo::Build");
  PetscCall(PetscLogEventBegin(Events().ghost_update, 0, 0, 0, 0));
  MPI_Datatype unit;
  PetscCall(Unit(base, bs, &unit));
  PetscCall(PetscSFBcastBegin(sf_, unit, owned, ghost, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(sf_, unit, owned, ghost, MPI_REPLACE));
  PetscMPIInt usize;
  PetscCallMPI(MPI_Type_size(unit, &usize));
  ++broadcasts_;
  bytes_received_ += (double)n_remote_ * usize;
  PetscCall(PetscLogEventEnd(Events().ghost_update, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

HaloSubset::~HaloSubset() {
  if (sf) PetscSFDestroy(&sf);
}

PetscErrorCode Halo::Subset(const std::vector<unsigned char> &selected, HaloSubset *plan) {
  PetscFunctionBeginUser;
  PetscCheck(sf_, PETSC_COMM_SELF, PETSC_ERR_ORDER, "Halo::Subset before Halo::Build");
  PetscCheck((PetscInt)selected.size() == n_owned_, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
             "Halo::Subset: %d flags for %d owned particles", (int)selected.size(), (int)n_owned_);
  const PetscInt nghost = NumGhosts();
  plan->root_of_owned.assign(n_owned_, -1);
  plan->num_roots = 0;
  for (PetscInt i = 0; i < n_owned_; ++i)
    if (selected[i]) plan->root_of_owned[i] = plan->num_roots++;
  std::vector<PetscInt> root_of_ghost(nghost, -1);  // the root's index on its own rank
  PetscCall(Broadcast(plan->root_of_owned.data(), root_of_ghost.data(), MPIU_INT, 1));
  const PetscSFNode *remote;
  PetscCall(PetscSFGetGraph(sf_, nullptr, nullptr, nullptr, &remote));
  plan->leaf_of_ghost.assign(nghost, -1);
  plan->num_leaves = 0;
  for (PetscInt g = 0; g < nghost; ++g)
    if (root_of_ghost[g] >= 0) plan->leaf_of_ghost[g] = plan->num_leaves++;
  PetscSFNode *sub;
  PetscCall(PetscMalloc1(plan->num_leaves, &sub));
  for (PetscInt g = 0; g < nghost; ++g)
    if (plan->leaf_of_ghost[g] >= 0) {
      sub[plan->leaf_of_ghost[g]].rank =
          remote[g].rank;  // leaves contiguous: ghost g is leaf g of sf_
      sub[plan->leaf_of_ghost[g]].index = root_of_ghost[g];
    }
  if (plan->sf) PetscCall(PetscSFDestroy(&plan->sf));
  PetscCall(PetscSFCreate(comm_, &plan->sf));
  PetscCall(PetscSFSetGraph(plan->sf, plan->num_roots, plan->num_leaves, nullptr, PETSC_COPY_VALUES,
                            sub, PETSC_OWN_POINTER));
  PetscCall(PetscSFSetUp(plan->sf));
  PetscFunctionReturn(0);
}

PetscErrorCode Halo::Broadcast(const HaloSubset &plan, const Real *roots, Real *leaves, int bs) {
  PetscFunctionBeginUser;
  PetscCheck(plan.sf, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "Halo::Broadcast of a subset before Halo::Subset");
  PetscCall(PetscLogEventBegin(Events().ghost_update, 0, 0, 0, 0));
  MPI_Datatype unit;
  PetscCall(Unit(MPIU_REAL, bs, &unit));
  PetscCall(PetscSFBcastBegin(plan.sf, unit, roots, leaves, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(plan.sf, unit, roots, leaves, MPI_REPLACE));
  PetscCall(PetscLogEventEnd(Events().ghost_update, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode Halo::BroadcastPositions(const Real *x_owned, Real *x_ghost) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscCall(Broadcast(x_owned, x_ghost, dim));
  for (size_t g = 0; g < shift_.size(); ++g)
    if (shift_[g] != kNoShift) domain_->ApplyShift(shift_[g], x_ghost + dim * g);
  PetscFunctionReturn(0);
}

}  // namespace impactsph
