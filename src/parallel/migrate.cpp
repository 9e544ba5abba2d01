// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/parallel/migrate.hpp"

#include <cmath>
#include <vector>

#include "impactsph/core/log.hpp"

namespace impactsph {

// (About 80 lines: one collective sequence — wrap, owner ranks, removal count, DMSwarmMigrate.)
// The removals of one migration, summed over the ranks, into book (count, mass, per phase).
static PetscErrorCode CountRemovals(MPI_Comm comm, long long count, Real mass,
                                    std::vector<long long> removed_phase, MassBookkeeping *book) {
  PetscFunctionBeginUser;
  long long local = count, global = 0;
  PetscCallMPI(MPI_Allreduce(&local, &global, 1, MPI_LONG_LONG, MPI_SUM, comm));
  Real gmass = 0;
  PetscCallMPI(MPI_Allreduce(&mass, &gmass, 1, MPIU_REAL, MPI_SUM, comm));
  book->removed_count += global;
  book->removed_mass += gmass;
  int nph = (int)removed_phase.size(), gnph = 0;
  PetscCallMPI(MPI_Allreduce(&nph, &gnph, 1, MPI_INT, MPI_MAX, comm));
  removed_phase.resize(gnph, 0);
  std::vector<long long> g(gnph, 0);
  if (gnph)
    PetscCallMPI(MPI_Allreduce(removed_phase.data(), g.data(), gnph, MPI_LONG_LONG, MPI_SUM, comm));
  for (int k = 0; k < gnph; ++k) book->Count(book->removed_per_phase, k, g[k]);
  PetscFunctionReturn(0);
}

PetscErrorCode Migrate(Particles &particles, const Domain &domain, MassBookkeeping *book,
                       const RemovalRegion &remove, bool *out_of_domain) {
  PetscFunctionBeginUser;
  PetscCall(RegisterLogEvents());
  PetscCall(PetscLogEventBegin(Events().migrate, 0, 0, 0, 0));
  DM dm = particles.Swarm();
  const int dim = particles.Dim();
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(particles.Comm(), &rank));
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  Real *x, *m;
  PetscInt *owner, *phase;
  GlobalId *id;
  PetscCall(particles.GetField(field::kPosition, &x));
  PetscCall(particles.GetField(field::kMass, &m));
  PetscCall(particles.GetField(field::kId, &id));
  PetscCall(particles.GetField(field::kPhase, &phase));
  PetscCall(DMSwarmGetField(dm, DMSwarmField_rank, nullptr, nullptr, (void **)&owner));
  std::vector<PetscInt> removed;
  std::vector<long long> removed_phase;
  Real removed_mass = 0;
  PetscErrorCode bad = 0;
  PetscInt bad_index = -1;
  for (PetscInt i = 0; i < n; ++i) {
    Real *xi = x + dim * i;
    bool finite = true;
    for (int d = 0; d < dim; ++d) finite = finite && std::isfinite(xi[d]);
    if (!finite || domain.BeyondClosed(xi)) {
      bad = finite ? 2 : 1;
      bad_index = i;
      break;
    }
    domain.Wrap(xi);
    if (domain.BeyondOpen(xi) || (remove && remove(xi))) {
      removed.push_back(i);
      removed_mass += m[i];
      if ((size_t)phase[i] >= removed_phase.size()) removed_phase.resize(phase[i] + 1, 0);
      removed_phase[phase[i]]++;
      owner[i] = rank;
      continue;
    }
    owner[i] = domain.OwnerRank(xi);
  }
  char msg[256] = "";
  if (bad) {
    const Real *xi = x + dim * bad_index;
    PetscCall(PetscSNPrintf(
        msg, sizeof msg, "particle id %lld at (%g, %g, %g) m is %s", (long long)id[bad_index],
        (double)xi[0], (double)xi[1], dim == 3 ? (double)xi[2] : 0.0,
        bad == 1 ? "not finite (numerical blow-up)" : "beyond a closed boundary of the domain"));
  }
  PetscCall(DMSwarmRestoreField(dm, DMSwarmField_rank, nullptr, nullptr, (void **)&owner));
  PetscCall(particles.RestoreField(field::kPhase, &phase));
  PetscCall(particles.RestoreField(field::kId, &id));
  PetscCall(particles.RestoreField(field::kMass, &m));
  PetscCall(particles.RestoreField(field::kPosition, &x));
  PetscMPIInt any_bad = bad ? 1 : 0, gbad;
  PetscCallMPI(MPI_Allreduce(&any_bad, &gbad, 1, MPI_INT, MPI_MAX, particles.Comm()));
  if (gbad) {
    if (out_of_domain) *out_of_domain = true;
    if (bad) PetscCall(PetscPrintf(PETSC_COMM_SELF, "[%d] impactsph: %s\n", rank, msg));
    SETERRQ(particles.Comm(), PETSC_ERR_FP,
            "migration stopped: a particle position is not finite or left a closed boundary (see "
            "above)");
  }
  // Remove from the back so that DMSwarm's move-last-into-slot never moves an unvisited point.
  for (auto it = removed.rbegin(); it != removed.rend(); ++it)
    PetscCall(DMSwarmRemovePointAtIndex(dm, *it));
  PetscCall(DMSwarmMigrate(dm, PETSC_TRUE));
  if (book)
    PetscCall(CountRemovals(particles.Comm(), (long long)removed.size(), removed_mass,
                            removed_phase, book));
  PetscCall(PetscLogEventEnd(Events().migrate, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode TotalMass(const Particles &particles, Real *mass) {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  Real *m;
  PetscCall(particles.GetField(field::kMass, &m));
  Real local = 0;
  for (PetscInt i = 0; i < n; ++i) local += m[i];
  PetscCall(particles.RestoreField(field::kMass, &m));
  PetscCallMPI(MPI_Allreduce(&local, mass, 1, MPIU_REAL, MPI_SUM, particles.Comm()));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
