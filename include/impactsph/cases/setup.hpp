// SPDX-License-Identifier: BSD-2-Clause
// Shared set-up of the cases: the simulation objects in the order they depend on each
// other, and the standard way to run them.
#pragma once
#include <functional>
#include <initializer_list>

#include "impactsph/cases/lattice.hpp"
#include "impactsph/core/config.hpp"
#include "impactsph/io/checkpoint.hpp"
#include "impactsph/parallel/balance.hpp"
#include "impactsph/scheme/scheme.hpp"
#include "impactsph/time/integrator.hpp"

namespace impactsph {

struct Simulation {
  SphConfig cfg;
  Domain domain;
  Materials materials;
  Particles particles;
  Scheme scheme;
  TimeScheme time;  // read by Begin, before the particle fields and the scheme
  Integrator integrator;
  LoadBalance balance;   // -domain_balance_every: cut by Prepare, then every that many steps
  RestartState restart;  // filled by RestartIfRequested, applied by Prepare
  // Reads the SPH config (defaults in cfg), materials and particle fields; the domain is
  // set by the case. register_fields (optional) adds the case's own particle fields before
  // FinalizeFields, e.g. RegisterImpactFields. Collective.
  PetscErrorCode Begin(MPI_Comm comm,
                       const std::function<PetscErrorCode(Particles &)> &register_fields = nullptr);
  // The common opening of a case: the case's dim and default dx [m], Begin, a check that
  // -dim was not changed, and the phases it needs by name (an error names -phases).
  struct PhaseRequest {
    const char *name;
    PetscInt *index;
  };
  PetscErrorCode BeginCase(MPI_Comm comm, const char *case_name, int dim, Real default_dx,
                           std::initializer_list<PhaseRequest> phases);
  // After the particles are placed: migrate, scheme, TS set-up, stability report; then a
  // pending restart's time, step, dt and field values. A -restart that the case did not
  // read (RestartIfRequested) is an error.
  PetscErrorCode Prepare(Real default_max_time, Real u_max);
  PetscErrorCode BalanceAtStart();
  bool restart_read = false;  // RestartIfRequested was called
  bool output_attached = false;
};

// The pattern of a case:
//   PetscCall(sim.Begin(comm));  ... set up sim.domain ...
//   PetscBool restarted;
//   PetscCall(RestartIfRequested(sim, &restarted));   // -restart <file>
//   if (!restarted) { ... place the particles ... }
//   PetscCall(sim.Prepare(t_end, u_max));              // restart's time/step/dt
//   PetscCall(AttachOutput(sim));                      // -output_*, -checkpoint_*
//   PetscCall(sim.integrator.Solve());
// Reads -restart <file>; when given, replaces the swarm by the checkpoint's particles
// (sim.domain must be set up) and leaves the run state for Simulation::Prepare.
// *restarted may be null. RestartIfRequested may also be called after placing the
// particles: it then discards them. Collective.
PetscErrorCode RestartIfRequested(Simulation &sim, PetscBool *restarted);

// After Prepare: AttachSnapshots + AttachCheckpoints (once). Every case calls it. Collective.
PetscErrorCode AttachOutput(Simulation &sim);

// The opening of the two-phase verification cases (square droplet, oscillating drop,
// capillary wave): a periodic box [0, side_d)^dim filled with a lattice of phase 'gas'
// (dx must divide every side), and sigma between 'liquid' and 'gas', which must be > 0.
// After BeginCase. Collective.
PetscErrorCode PeriodicTwoPhaseBox(Simulation &sim, const char *case_name, int dim,
                                   const Real side[3], PetscInt liquid, PetscInt gas, Real *sigma,
                                   long long *ntotal);

// Gives the particles where inside(x) holds (x: the particle's position) the phase 'phase',
// its rho0 and the mass rho0 dx^dim, and every particle, when velocity is set, the velocity
// velocity(x, u). *painted: the painted particles on all ranks (may be null). Collective.
PetscErrorCode PaintPhase(Simulation &sim, PetscInt phase,
                          const std::function<bool(const Real *x)> &inside,
                          const std::function<void(const Real *x, Real *u)> &velocity,
                          long long *painted);

// Phase index by name, or an error naming the -phases option.
PetscErrorCode RequirePhase(MPI_Comm comm, const Materials &m, const char *name, PetscInt *index);

}  // namespace impactsph
