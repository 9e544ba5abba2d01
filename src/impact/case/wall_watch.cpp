// SPDX-License-Identifier: BSD-2-Clause
// Wall penetration watch (-impact_wall_penetration): every step, before migration, the fluid
// particles deeper than -impact_wall_penetration_depth (default 1 dx: halfway between the
// wall's first and second particle layers) below the plate's surface (z = 0) or the top
// wall's discrete surface, and the deepest excursion of the run (any depth). Found at
// D0/dx = 20 from the lattice: a gas particle trapped between the droplet and the plate is
// driven through the plate's layers at t* ~ 0.15 (1.3 dx deep at step 300) and leaves the
// domain 30 steps later; at D0/dx = 10 gas particles dip to 0.52 dx and come back out.
// warn (default): a message (the first ten), counted; remove: they leave the run, counted
// per phase in the mass balance and reported; stop: the run ends with the particles named.
#include <cmath>

#include "impact_case.hpp"

namespace impactsph {

// This rank's fluid particles deeper than -impact_wall_penetration_depth in the plate or the
// top wall (local index and depth), and the deepest excursion at any depth.
PetscErrorCode ImpactCase::FindWallPenetrations(Particles &particles, std::vector<PetscInt> *deep,
                                                std::vector<Real> *depth, Real *deepest) const {
  PetscFunctionBeginUser;
  const ImpactGeometry &g = P_.g;
  const Real top = g.TopSurface();
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  const Real limit = P_.wall_penetration_depth * g.dx;
  FieldView<Real> x;
  FieldView<PetscInt> phase;
  PetscCall(x.Get(particles, field::kPosition));
  PetscCall(phase.Get(particles, field::kPhase));
  for (PetscInt i = 0; i < n; ++i) {
    if (sim_.materials.Get((int)phase[i]).IsWall()) continue;
    const Real *xi = x.Data() + 3 * i;
    const Role role = g.Classify(xi);
    const bool in_top = role == Role::TopWall && xi[2] >= top;
    if (role != Role::Plate && !in_top) continue;
    const Real d =
        role == Role::Plate ? -xi[2] : std::min(xi[2] - top, std::hypot(xi[0], xi[1]) - g.Rin());
    *deepest = std::max(*deepest, d);
    if (d > limit) {
      deep->push_back(i);
      depth->push_back(d);
    }
  }
  PetscFunctionReturn(0);
}

// The first five of this rank's deep particles, each rank in turn. Collective.
PetscErrorCode ImpactCase::PrintWallPenetrations(Integrator &in, const std::vector<PetscInt> &deep,
                                                 const std::vector<Real> &depth) const {
  PetscFunctionBeginUser;
  const char *const actions[] = {"stop", "remove", "warn"};
  const int action = (int)P_.wall_penetration;
  const Real dx = P_.g.dx;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  {
    Particles &particles = in.GetParticles();
    FieldView<Real> x, u;
    FieldView<PetscInt> phase;
    FieldView<GlobalId> id;
    PetscCall(x.Get(particles, field::kPosition));
    PetscCall(u.Get(particles, field::kVelocity));
    PetscCall(phase.Get(particles, field::kPhase));
    PetscCall(id.Get(particles, field::kId));
    for (size_t k = 0; k < deep.size() && k < 5; ++k) {
      const PetscInt i = deep[k];
      const Real *xi = x.Data() + 3 * i, *ui = u.Data() + 3 * i;
      PetscCall(PetscPrintf(
          PETSC_COMM_SELF,
          "[%d] impactsph: wall penetration at step %d, t = %.9e s: %s particle id %lld at (%g, "
          "%g, %g) m, %.3f dx "
          "past the wall surface, u = (%g, %g, %g) m/s (-impact_wall_penetration %s%s)\n",
          (int)rank, (int)in.StepNumber(), (double)in.Time(),
          sim_.materials.Get((int)phase[i]).name.c_str(), (long long)id[i], (double)xi[0],
          (double)xi[1], (double)xi[2], (double)(depth[k] / dx), (double)ui[0], (double)ui[1],
          (double)ui[2], actions[action],
          action == 2 && penetrations_ >= 10 ? "; further ones only counted" : ""));
    }
  }
  std::fflush(stdout);
  PetscCallMPI(MPI_Barrier(comm_));
  PetscFunctionReturn(0);
}

// -impact_wall_penetration remove: the deep particles leave the run from the back (DMSwarm moves
// the last point into the freed slot), counted per phase in the mass balance. Collective.
PetscErrorCode ImpactCase::RemoveFromWalls(Integrator &in, const std::vector<PetscInt> &deep,
                                           long long global) {
  PetscFunctionBeginUser;
  Particles &particles = in.GetParticles();
  const int np = sim_.materials.NumPhases();
  std::vector<long long> per_phase(np, 0), gper(np, 0);
  Real mass = 0, gmass = 0;
  {
    FieldView<PetscInt> phase;
    FieldView<Real> m;
    PetscCall(phase.Get(particles, field::kPhase));
    PetscCall(m.Get(particles, field::kMass));
    for (PetscInt i : deep) {
      per_phase[phase[i]]++;
      mass += m[i];
    }
  }
  for (auto it = deep.rbegin(); it != deep.rend(); ++it)
    PetscCall(DMSwarmRemovePointAtIndex(particles.Swarm(), *it));
  PetscCallMPI(MPI_Allreduce(per_phase.data(), gper.data(), np, MPI_LONG_LONG, MPI_SUM, comm_));
  PetscCallMPI(MPI_Allreduce(&mass, &gmass, 1, MPIU_REAL, MPI_SUM, comm_));
  MassBookkeeping &book = in.Book();
  book.removed_count += global;
  book.removed_mass += gmass;
  for (int k = 0; k < np; ++k) book.Count(book.removed_per_phase, k, gper[k]);
  removed_in_walls_ += global;
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactCase::WatchWalls(Integrator &in) {
  PetscFunctionBeginUser;
  std::vector<PetscInt> deep;
  std::vector<Real> depth;
  Real deepest = 0;
  PetscCall(FindWallPenetrations(in.GetParticles(), &deep, &depth, &deepest));
  long long local = (long long)deep.size(), global = 0;
  PetscCallMPI(MPI_Allreduce(&local, &global, 1, MPI_LONG_LONG, MPI_SUM, comm_));
  Real gdeepest = 0;
  PetscCallMPI(MPI_Allreduce(&deepest, &gdeepest, 1, MPIU_REAL, MPI_MAX, comm_));
  deepest_in_walls_ = std::max(deepest_in_walls_, gdeepest);
  if (!global) PetscFunctionReturn(0);
  const int action = (int)P_.wall_penetration;
  const bool quiet = action == 2 && penetrations_ >= 10;  // warn: the first ten, then counted
  penetrations_ += global;
  if (!quiet) PetscCall(PrintWallPenetrations(in, deep, depth));
  if (action == 0) {
    char what[160];
    PetscCall(PetscSNPrintf(
        what, sizeof what,
        "%lld fluid particle(s) deeper than %g dx in a wall at step %d, t = %.9e s", global,
        (double)P_.wall_penetration_depth, (int)in.StepNumber(), (double)in.Time()));
    in.NoteCollectiveFailure(what);
  }
  PetscCheck(
      action != 0, comm_, PETSC_ERR_NOT_CONVERGED,
      "wall penetration at step %d, t = %g s: %lld fluid particle(s) deeper than %g dx in a wall "
      "(see above; "
      "-impact_wall_penetration_depth); -impact_wall_penetration remove or warn lets the run go on",
      (int)in.StepNumber(), (double)in.Time(), global, (double)P_.wall_penetration_depth);
  if (action == 2) PetscFunctionReturn(0);
  PetscCall(RemoveFromWalls(in, deep, global));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
