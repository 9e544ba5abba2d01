// SPDX-License-Identifier: BSD-2-Clause
// Particle storage in a PETSc DMSwarm (DMSWARM_BASIC). The engine's fields are registered
// by Create(); modules register more with RegisterField() before FinalizeFields().
#pragma once
#include <petscdmswarm.h>

#include <string>
#include <vector>

#include "impactsph/core/types.hpp"

namespace impactsph {

namespace field {
constexpr const char *kPosition = "position";  // [m], dim components
constexpr const char *kVelocity = "velocity";  // [m/s], dim components
constexpr const char *kMass = "mass";          // [kg]
constexpr const char *kVolume = "volume";      // [m^3] (m^2 in 2D), eq. (3)
constexpr const char *kDensity = "density";    // [kg/m^3]
constexpr const char *kPressure = "pressure";  // [Pa]
constexpr const char *kPhase = "phase";        // material index (PetscInt)
constexpr const char *kId = "id";              // unique 64-bit id
// Kick-drift-kick (-ts_type kdk) only: the rates of the step's last evaluation, carried to
// the next step's first kick (time/integrator.hpp): [drift (dim) m/s, acceleration (dim)
// m/s^2, valid (1 or 0)]. Optional: a file without it reads as zeros (not valid).
constexpr const char *kStepRate = "step_rate";
}  // namespace field

// Pointers to every core field, checked out together (Particles::GetCoreFields).
struct CoreFields {
  Real *x = nullptr, *u = nullptr, *m = nullptr, *V = nullptr, *rho = nullptr, *p = nullptr;
  PetscInt *phase = nullptr;
  GlobalId *id = nullptr;
};

struct FieldSpec {
  std::string name;
  PetscDataType type;
  PetscInt bs;
  bool optional = false;  // a checkpoint or packed state without it reads as zeros
};

class Particles {
 public:
  Particles() = default;
  Particles(const Particles &) = delete;
  Particles &operator=(const Particles &) = delete;
  ~Particles();

  // Creates the swarm and registers the core fields (not yet finalized).
  PetscErrorCode Create(MPI_Comm comm, int dim);
  // Extra per-particle field; bs components of type (PETSC_REAL, PETSC_INT, PETSC_INT64).
  // optional: a file without the field reads as zeros (io/particle_h5.hpp).
  PetscErrorCode RegisterField(const std::string &name, PetscDataType type, PetscInt bs,
                               bool optional = false);
  bool HasField(const std::string &name) const;
  PetscErrorCode FinalizeFields();

  DM Swarm() const { return dm_; }
  MPI_Comm Comm() const { return comm_; }
  int Dim() const { return dim_; }
  const std::vector<FieldSpec> &Fields() const { return fields_; }
  PetscErrorCode LocalSize(PetscInt *n) const;
  PetscErrorCode GlobalSize(PetscInt *n) const;
  // Resizes the local particle count (new particles have undefined fields).
  PetscErrorCode SetLocalSize(PetscInt n);
  // Appends n local particles with every registered field zeroed; *first = index of the first.
  PetscErrorCode AppendZeroed(PetscInt n, PetscInt *first);
  // Gives local particles [first, n) new unique ids, in rank order (MPI_Exscan), and
  // advances NextId() by the global count of new particles. Collective.
  PetscErrorCode AssignIds(PetscInt first = 0);
  GlobalId NextId() const { return next_id_; }
  void SetNextId(GlobalId next) { next_id_ = next; }

  // Checks out / restores all core fields at once (for code that writes whole particles).
  PetscErrorCode GetCoreFields(CoreFields *f) const;
  PetscErrorCode RestoreCoreFields(CoreFields *f) const;

  template <typename T>
  PetscErrorCode GetField(const char *name, T **data) const {
    PetscFunctionBeginUser;
    PetscCall(DMSwarmGetField(dm_, name, nullptr, nullptr, reinterpret_cast<void **>(data)));
    PetscFunctionReturn(0);
  }
  template <typename T>
  PetscErrorCode RestoreField(const char *name, T **data) const {
    PetscFunctionBeginUser;
    PetscCall(DMSwarmRestoreField(dm_, name, nullptr, nullptr, reinterpret_cast<void **>(data)));
    PetscFunctionReturn(0);
  }

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  int dim_ = 3;
  DM dm_ = nullptr;
  bool finalized_ = false;
  std::vector<FieldSpec> fields_;
  GlobalId next_id_ = 0;
};

// One field checked out for a scope: Get, index, Restore (or the destructor restores it).
//   FieldView<Real> x;  PetscCall(x.Get(particles, field::kPosition));  ... x[3 * i] ...
template <typename T>
class FieldView {
 public:
  FieldView() = default;
  FieldView(const FieldView &) = delete;
  FieldView &operator=(const FieldView &) = delete;
  ~FieldView() {
    if (data_) PetscCallAbort(particles_->Comm(), particles_->RestoreField(name_, &data_));
  }
  PetscErrorCode Get(const Particles &particles, const char *name) {
    PetscFunctionBeginUser;
    PetscCall(Restore());
    particles_ = &particles;
    name_ = name;
    PetscCall(particles.GetField(name, &data_));
    PetscFunctionReturn(0);
  }
  PetscErrorCode Restore() {
    PetscFunctionBeginUser;
    if (data_) PetscCall(particles_->RestoreField(name_, &data_));
    data_ = nullptr;
    PetscFunctionReturn(0);
  }
  T &operator[](PetscInt i) const { return data_[i]; }
  T *Data() const { return data_; }

 private:
  const Particles *particles_ = nullptr;
  const char *name_ = nullptr;
  T *data_ = nullptr;
};

}  // namespace impactsph
