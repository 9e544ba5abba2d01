// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/neighbour/neighbourhood.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace impactsph {

PetscErrorCode Neighbourhood::Rebuild(const Particles &particles, const Domain &domain) {
  PetscFunctionBeginUser;
  domain_ = &domain;
  PetscCall(particles.LocalSize(&n_owned_));
  const int dim = domain.Dim();
  Real *x;
  GlobalId *id;
  PetscCall(particles.GetField(field::kPosition, &x));
  PetscCall(halo_.Build(domain, n_owned_, x));
  PetscCall(particles.RestoreField(field::kPosition, &x));
  PetscCall(particles.GetField(field::kId, &id));
  id_.resize(NumTotal());
  std::copy(id, id + n_owned_, id_.begin());
  PetscCall(particles.RestoreField(field::kId, &id));
  PetscCall(FillGhosts(id_.data()));
  x_.resize((size_t)NumTotal() * dim);
  PetscFunctionReturn(0);
}

PetscErrorCode Neighbourhood::Update(const Real *x_owned) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscCall(CheckFinite(x_owned));
  std::copy(x_owned, x_owned + (size_t)n_owned_ * dim, x_.begin());
  PetscCall(halo_.BroadcastPositions(x_.data(), x_.data() + (size_t)n_owned_ * dim));
  PetscCall(cells_.Build(*domain_, n_owned_, NumTotal(), x_.data(), id_.data()));
  PetscFunctionReturn(0);
}

// A stage's positions can turn non-finite between the step's blow-up checks (TS stages):
// the cell grid cannot hold them, so every rank stops here, naming the particle.
PetscErrorCode Neighbourhood::CheckFinite(const Real *x_owned) const {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  PetscInt bad = -1;
  for (PetscInt i = 0; i < n_owned_ && bad < 0; ++i)
    for (int d = 0; d < dim; ++d)
      if (!std::isfinite(x_owned[(size_t)i * dim + d])) bad = i;
  int local = bad >= 0, any = 0;
  PetscCallMPI(MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, domain_->Comm()));
  if (!any) PetscFunctionReturn(0);
  if (bad >= 0) {
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(domain_->Comm(), &rank));
    const Real *x = x_owned + (size_t)bad * dim;
    PetscCall(PetscPrintf(PETSC_COMM_SELF,
                          "[%d] impactsph: particle id %lld has a non-finite position (%g, %g, %g) "
                          "m in a stage of the time step\n",
                          (int)rank, (long long)id_[bad], (double)x[0], (double)x[1],
                          dim == 3 ? (double)x[2] : 0.0));
    std::fflush(stdout);
  }
  PetscCallMPI(MPI_Barrier(domain_->Comm()));
  SETERRQ(domain_->Comm(), PETSC_ERR_FP,
          "numerical blow-up: a non-finite particle position in a stage of the time step (see the "
          "message above)");
}

PetscErrorCode Neighbourhood::UpdateFromSwarm(const Particles &particles) {
  PetscFunctionBeginUser;
  Real *x;
  PetscCall(particles.GetField(field::kPosition, &x));
  PetscCall(Update(x));
  PetscCall(particles.RestoreField(field::kPosition, &x));
  PetscFunctionReturn(0);
}

size_t Neighbourhood::MemoryBytes() const {
  return cells_.MemoryBytes() + x_.capacity() * sizeof(Real) + id_.capacity() * sizeof(GlobalId) +
         scratch_real_.capacity() * sizeof(Real) + scratch_int_.capacity() * sizeof(PetscInt) +
         scratch_id_.capacity() * sizeof(GlobalId) + halo_.ShiftCodes().capacity() * sizeof(int);
}

}  // namespace impactsph
