// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/particles/particles.hpp"

namespace impactsph {

Particles::~Particles() {
  if (dm_) DMDestroy(&dm_);
}

PetscErrorCode Particles::Create(MPI_Comm comm, int dim) {
  PetscFunctionBeginUser;
  PetscCheck(dim == 2 || dim == 3, comm, PETSC_ERR_ARG_OUTOFRANGE, "-dim must be 2 or 3, got %d",
             dim);
  comm_ = comm;
  dim_ = dim;
  PetscCall(DMCreate(comm, &dm_));
  PetscCall(DMSetType(dm_, DMSWARM));
  PetscCall(DMSetDimension(dm_, dim));
  PetscCall(DMSwarmSetType(dm_, DMSWARM_BASIC));
  PetscCall(DMSwarmInitializeFieldRegister(dm_));
  PetscCall(RegisterField(field::kPosition, PETSC_REAL, dim));
  PetscCall(RegisterField(field::kVelocity, PETSC_REAL, dim));
  PetscCall(RegisterField(field::kMass, PETSC_REAL, 1));
  PetscCall(RegisterField(field::kVolume, PETSC_REAL, 1));
  PetscCall(RegisterField(field::kDensity, PETSC_REAL, 1));
  PetscCall(RegisterField(field::kPressure, PETSC_REAL, 1));
  PetscCall(RegisterField(field::kPhase, PETSC_INT, 1));
  PetscCall(RegisterField(field::kId, PETSC_INT64, 1));
  PetscFunctionReturn(0);
}

PetscErrorCode Particles::RegisterField(const std::string &name, PetscDataType type, PetscInt bs,
                                        bool optional) {
  PetscFunctionBeginUser;
  PetscCheck(!finalized_, comm_, PETSC_ERR_ORDER, "field %s registered after FinalizeFields()",
             name.c_str());
  for (const auto &f : fields_)
    PetscCheck(f.name != name, comm_, PETSC_ERR_ARG_WRONG, "particle field %s registered twice",
               name.c_str());
  PetscCall(DMSwarmRegisterPetscDatatypeField(dm_, name.c_str(), bs, type));
  fields_.push_back({name, type, bs, optional});
  PetscFunctionReturn(0);
}

bool Particles::HasField(const std::string &name) const {
  for (const auto &f : fields_)
    if (f.name == name) return true;
  return false;
}

PetscErrorCode Particles::FinalizeFields() {
  PetscFunctionBeginUser;
  PetscCall(DMSwarmFinalizeFieldRegister(dm_));
  PetscCall(DMSwarmSetLocalSizes(dm_, 0, -1));  // a fresh swarm reports size -1 otherwise
  finalized_ = true;
  PetscFunctionReturn(0);
}

PetscErrorCode Particles::LocalSize(PetscInt *n) const {
  PetscFunctionBeginUser;
  PetscCall(DMSwarmGetLocalSize(dm_, n));
  PetscFunctionReturn(0);
}

PetscErrorCode Particles::GlobalSize(PetscInt *n) const {
  PetscFunctionBeginUser;
  PetscCall(DMSwarmGetSize(dm_, n));
  PetscFunctionReturn(0);
}

PetscErrorCode Particles::SetLocalSize(PetscInt n) {
  PetscFunctionBeginUser;
  PetscCall(DMSwarmSetLocalSizes(dm_, n, -1));
  PetscFunctionReturn(0);
}

PetscErrorCode Particles::GetCoreFields(CoreFields *f) const {
  PetscFunctionBeginUser;
  PetscCall(GetField(field::kPosition, &f->x));
  PetscCall(GetField(field::kVelocity, &f->u));
  PetscCall(GetField(field::kMass, &f->m));
  PetscCall(GetField(field::kVolume, &f->V));
  PetscCall(GetField(field::kDensity, &f->rho));
  PetscCall(GetField(field::kPressure, &f->p));
  PetscCall(GetField(field::kPhase, &f->phase));
  PetscCall(GetField(field::kId, &f->id));
  PetscFunctionReturn(0);
}

PetscErrorCode Particles::RestoreCoreFields(CoreFields *f) const {
  PetscFunctionBeginUser;
  PetscCall(RestoreField(field::kId, &f->id));
  PetscCall(RestoreField(field::kPhase, &f->phase));
  PetscCall(RestoreField(field::kPressure, &f->p));
  PetscCall(RestoreField(field::kDensity, &f->rho));
  PetscCall(RestoreField(field::kVolume, &f->V));
  PetscCall(RestoreField(field::kMass, &f->m));
  PetscCall(RestoreField(field::kVelocity, &f->u));
  PetscCall(RestoreField(field::kPosition, &f->x));
  PetscFunctionReturn(0);
}

PetscErrorCode Particles::AppendZeroed(PetscInt n, PetscInt *first) {
  PetscFunctionBeginUser;
  PetscInt old;
  PetscCall(LocalSize(&old));
  PetscCall(SetLocalSize(old + n));
  for (const auto &f : fields_) {
    void *data;
    PetscInt bs;
    PetscDataType type;
    PetscCall(DMSwarmGetField(dm_, f.name.c_str(), &bs, &type, &data));
    size_t size;
    PetscCall(PetscDataTypeGetSize(type, &size));
    PetscCall(
        PetscMemzero(static_cast<char *>(data) + (size_t)old * bs * size, (size_t)n * bs * size));
    PetscCall(DMSwarmRestoreField(dm_, f.name.c_str(), &bs, &type, &data));
  }
  *first = old;
  PetscFunctionReturn(0);
}

PetscErrorCode Particles::AssignIds(PetscInt first) {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscCall(LocalSize(&n));
  PetscCheck(first >= 0 && first <= n, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "AssignIds: first %d not in [0, %d]", (int)first, (int)n);
  long long local = n - first, offset = 0, total = 0;
  PetscCallMPI(MPI_Exscan(&local, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm_));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  if (rank == 0) offset = 0;
  PetscCallMPI(MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, comm_));
  GlobalId *id;
  PetscCall(GetField(field::kId, &id));
  for (PetscInt i = first; i < n; ++i) id[i] = next_id_ + offset + (i - first);
  PetscCall(RestoreField(field::kId, &id));
  next_id_ += total;
  PetscFunctionReturn(0);
}

}  // namespace impactsph
