// The multiphase WCSPH scheme of Section 2.1: the right-hand side of eq. (4) composed of
// its terms, each in its own unit: density from volume (3), equation of state (7),
// wall extrapolation, pressure + viscous forces (5a, 5b, 6), surface tension (5c),
// gravity (5d).
#pragma once
#include <functional>
#include <vector>

#include "impactsph/core/config.hpp"
#include "impactsph/kernel/quintic.hpp"
#include "impactsph/neighbour/neighbourhood.hpp"
#include "impactsph/physics/material.hpp"
#include "impactsph/physics/state.hpp"
#include "impactsph/physics/surface_tension.hpp"
#include "impactsph/physics/timestep.hpp"

namespace impactsph {

class Scheme {
 public:
  PetscErrorCode Setup(const SphConfig &cfg, const Domain &domain, const Materials &materials);
  // After every migration: halo plan, ghosted constant fields (phase, mass). Collective.
  PetscErrorCode Rebuild(const Particles &particles);
  // du/dt of the owned particles (dim each, local order) at positions x and velocities u
  // (dim each). Wall and buffer particles get du/dt = 0 (their u is prescribed);
  // buffer particles hold p = p_back and rho = rho0 (Zone in particles.hpp); with an
  // outflow normal set, outflow-buffer particles hold p_back + Z rho0 c u_n (see below).
  PetscErrorCode Evaluate(const Real *x, const Real *u, Real *dudt);
  // Writes volume, density and pressure of the last evaluation into the swarm.
  PetscErrorCode StoreFields(Particles &particles) const;
  // Global eq. (10) limit from the last evaluation and the velocities u. Collective.
  PetscErrorCode StableTimeStep(const Real *u, const TimeStepConstants &k, TimeStepLimit *limit) const;

  const QuinticKernel &Kernel() const { return kernel_; }
  const Materials &GetMaterials() const { return *materials_; }
  Neighbourhood &GetNeighbourhood() { return nb_; }
  PetscInt NumOwned() const { return nb_.NumOwned(); }
  const std::vector<Real> &Volume() const { return V_; }
  const std::vector<Real> &Density() const { return rho_; }
  const std::vector<Real> &Pressure() const { return p_; }
  const std::vector<Real> &AccelerationMagnitude() const { return amag_; }
  const std::vector<PetscInt> &PhaseOwned() const { return phase_local_; }  // first NumOwned() entries
  const SurfaceTension &GetSurfaceTension() const { return surface_tension_; }
  const SortedState &State() const { return s_; }
  // Per owned particle (dim each): for outflow-buffer particles, the Shepard mean velocity
  // of their interior fluid neighbours at the last evaluation (NaN when none or not buffer).
  const std::vector<Real> &BufferVelocity() const { return buffer_u_; }
  Real ClearyK() const { return cleary_K_; }
  // Outward unit normal n(x) of the outflow (in-plane radial for the impact domain). With it
  // the outflow buffer is impedance-matched: p = p_back + Z rho0 c u_n, u_n = (Shepard
  // velocity of the interior neighbours) . n and Z the option -outflow_impedance (1: a plane acoustic
  // wave leaves without reflection; 0: the reflecting pressure outlet p = p_back).
  // Set on every rank (collective use in Evaluate).
  void SetOutflowNormal(std::function<void(const Real *x, Real *n)> normal) { outflow_normal_ = std::move(normal); }
  Real OutflowImpedance() const { return outflow_impedance_; }

 private:
  PetscErrorCode Ghost(const std::vector<Real *> &owned_fields, const std::vector<int> &bs,
                       const std::vector<std::vector<Real> *> &sorted_fields);
  SphConfig cfg_;
  const Domain *domain_ = nullptr;
  const Materials *materials_ = nullptr;
  QuinticKernel kernel_;
  Neighbourhood nb_;
  SurfaceTension surface_tension_;
  SortedState s_;
  Real cleary_K_ = 8;
  std::vector<PetscInt> phase_local_, zone_owned_, zone_sorted_;
  std::vector<Real> buffer_u_;
  std::function<void(const Real *, Real *)> outflow_normal_;
  Real outflow_impedance_ = 1;
  PetscBool outflow_characteristic_ = PETSC_FALSE;
  std::vector<Real> buffer_p_;  // Shepard mean pressure of the interior neighbours of outflow buffers
  PetscErrorCode BufferVelocities();
  std::vector<Real> mass_local_;
  std::vector<Real> V_, rho_, p_, nu_, ueff_, force_, amag_, pack_, packed_sorted_;
};

}  // namespace impactsph
