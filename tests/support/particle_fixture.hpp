// SPDX-License-Identifier: BSD-2-Clause
// Shared helpers of the particle-core tests: reproducible per-id random numbers,
// programmatic process grids, particle insertion and an all-rank gather by id.
#pragma once
#include <petscsys.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <vector>

#include "impactsph/core/types.hpp"
#include "impactsph/particles/particles.hpp"

namespace impactsph_test {

using impactsph::GlobalId;
using impactsph::Real;

// splitmix64 finaliser: a bijective mix of 64 bits.
inline std::uint64_t Mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Uniform in [-1, 1), a function of (id, stream) only: the same on every rank count.
inline double Symmetric(std::uint64_t id, std::uint64_t stream) {
  const std::uint64_t r = Mix64(Mix64(id) ^ Mix64(stream * 0xD1B54A32D192ED03ull + 1));
  return (double)(r >> 11) * 0x1.0p-52 - 1.0;
}

// Sets -da_processors_x/y/z for the next Domain::Setup; 0 (or an axis >= dim) clears the
// option so that PETSc decides.
inline PetscErrorCode SetProcessGrid(int dim, const int grid[3]) {
  PetscFunctionBeginUser;
  const char *names[3] = {"-da_processors_x", "-da_processors_y", "-da_processors_z"};
  for (int d = 0; d < 3; ++d) {
    if (d < dim && grid[d] > 0) {
      char value[16];
      std::snprintf(value, sizeof value, "%d", grid[d]);
      PetscCall(PetscOptionsSetValue(nullptr, names[d], value));
    } else {
      PetscCall(PetscOptionsClearValue(nullptr, names[d]));
    }
  }
  PetscFunctionReturn(0);
}

// Appends n particles (positions x: n*dim, ids, masses) to the local swarm, with zero
// velocity and pressure, unit density, volume = mass. Not collective.
inline PetscErrorCode AppendParticles(impactsph::Particles &p, const std::vector<GlobalId> &ids,
                                      const std::vector<Real> &x, const std::vector<Real> &mass) {
  PetscFunctionBeginUser;
  namespace f = impactsph::field;
  const int dim = p.Dim();
  PetscInt n0;
  PetscCall(p.LocalSize(&n0));
  const PetscInt n = (PetscInt)ids.size();
  PetscCall(p.SetLocalSize(n0 + n));
  Real *px, *pu, *pm, *pV, *prho, *pp;
  PetscInt *phase;
  GlobalId *pid;
  PetscCall(p.GetField(f::kPosition, &px));
  PetscCall(p.GetField(f::kVelocity, &pu));
  PetscCall(p.GetField(f::kMass, &pm));
  PetscCall(p.GetField(f::kVolume, &pV));
  PetscCall(p.GetField(f::kDensity, &prho));
  PetscCall(p.GetField(f::kPressure, &pp));
  PetscCall(p.GetField(f::kPhase, &phase));
  PetscCall(p.GetField(f::kId, &pid));
  for (PetscInt q = 0; q < n; ++q) {
    const PetscInt a = n0 + q;
    for (int d = 0; d < dim; ++d) {
      px[dim * a + d] = x[dim * q + d];
      pu[dim * a + d] = 0;
    }
    pm[a] = mass[q];
    pV[a] = mass[q];
    prho[a] = 1;
    pp[a] = 0;
    phase[a] = 0;
    pid[a] = ids[q];
  }
  PetscCall(p.RestoreField(f::kId, &pid));
  PetscCall(p.RestoreField(f::kPhase, &phase));
  PetscCall(p.RestoreField(f::kPressure, &pp));
  PetscCall(p.RestoreField(f::kDensity, &prho));
  PetscCall(p.RestoreField(f::kVolume, &pV));
  PetscCall(p.RestoreField(f::kMass, &pm));
  PetscCall(p.RestoreField(f::kVelocity, &pu));
  PetscCall(p.RestoreField(f::kPosition, &px));
  PetscFunctionReturn(0);
}

// Every rank's particles gathered to every rank (MPI_Allgatherv), sorted by id.
struct GatheredParticles {
  std::vector<GlobalId> id;
  std::vector<Real> x;     // dim per particle
  std::vector<int> owner;  // rank that owned it
};

inline PetscErrorCode AllGatherParticles(const impactsph::Particles &p, GatheredParticles *g) {
  PetscFunctionBeginUser;
  MPI_Comm comm = p.Comm();
  const int dim = p.Dim();
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscInt n;
  PetscCall(p.LocalSize(&n));
  Real *x;
  GlobalId *id;
  PetscCall(p.GetField(impactsph::field::kPosition, &x));
  PetscCall(p.GetField(impactsph::field::kId, &id));
  std::vector<GlobalId> lid(id, id + n);
  std::vector<Real> lx(x, x + (size_t)n * dim);
  PetscCall(p.RestoreField(impactsph::field::kId, &id));
  PetscCall(p.RestoreField(impactsph::field::kPosition, &x));
  int ln = (int)n;
  std::vector<int> counts(size), displs(size + 1, 0), xcounts(size), xdispls(size, 0);
  PetscCallMPI(MPI_Allgather(&ln, 1, MPI_INT, counts.data(), 1, MPI_INT, comm));
  for (int r = 0; r < size; ++r) {
    displs[r + 1] = displs[r] + counts[r];
    xcounts[r] = counts[r] * dim;
    xdispls[r] = displs[r] * dim;
  }
  const int total = displs[size];
  std::vector<GlobalId> aid(total);
  std::vector<Real> ax((size_t)total * dim);
  PetscCallMPI(MPI_Allgatherv(lid.data(), ln, MPI_INT64_T, aid.data(), counts.data(), displs.data(),
                              MPI_INT64_T, comm));
  PetscCallMPI(MPI_Allgatherv(lx.data(), ln * dim, MPI_DOUBLE, ax.data(), xcounts.data(),
                              xdispls.data(), MPI_DOUBLE, comm));
  std::vector<int> perm(total);
  std::iota(perm.begin(), perm.end(), 0);
  std::sort(perm.begin(), perm.end(), [&](int a, int b) { return aid[a] < aid[b]; });
  g->id.resize(total);
  g->x.resize((size_t)total * dim);
  g->owner.resize(total);
  for (int k = 0; k < total; ++k) {
    const int src = perm[k];
    g->id[k] = aid[src];
    for (int d = 0; d < dim; ++d) g->x[(size_t)dim * k + d] = ax[(size_t)dim * src + d];
    g->owner[k] = (int)(std::upper_bound(displs.begin(), displs.end(), src) - displs.begin()) - 1;
  }
  PetscFunctionReturn(0);
}

}  // namespace impactsph_test
