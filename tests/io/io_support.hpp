// SPDX-License-Identifier: BSD-2-Clause
// Shared by the io tests: a small wall-bounded channel built through Simulation with
// restart support (the pattern of io/output.hpp), per-run options, a gather of every
// particle field by id, and a serial HDF5 reader of one particle group (independent of the
// writer's code).
#pragma once
#include <hdf5.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "impactsph/cases/setup.hpp"
#include "impactsph/cases/setup.hpp"
#include "particle_fixture.hpp"

namespace impactsph_test {

using namespace impactsph;
using Options = std::vector<std::pair<std::string, std::string>>;

inline PetscErrorCode SetOptions(const Options &opts, bool set) {
  PetscFunctionBeginUser;
  for (const auto &o : opts) {
    if (set)
      PetscCall(PetscOptionsSetValue(nullptr, o.first.c_str(),
                                     o.second.empty() ? nullptr : o.second.c_str()));
    else
      PetscCall(PetscOptionsClearValue(nullptr, o.first.c_str()));
  }
  PetscFunctionReturn(0);
}

// Channel: periodic along x (and y in 3D), no-slip walls (3 layers) below 0 and above H on
// the last axis; fluid rho0 1000, nu 1e-7 m^2/s, c = 10 U; initial shear u_x = U sin(pi z/H)
// plus a cross flow U sin(2 pi x/L) sin(pi z/H) along the last axis, so that particles
// cross rank boundaries within a few tens of steps.
struct Channel {
  int dim = 2;
  int n = 16;                          // fluid particles per axis
  Real L = 1e-3;                       // periodic length = fluid height H [m]
  Real U = 1e-2;                       // [m/s]
  bool shuffle_after_restart = false;  // permute the local particle order after loading
};

// Local rows of every field in a random order (the order must not matter).
inline PetscErrorCode ShuffleLocal(Particles &p, unsigned seed) {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscCall(p.LocalSize(&n));
  std::vector<PetscInt> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 rng(seed);
  std::shuffle(perm.begin(), perm.end(), rng);
  for (const auto &f : p.Fields()) {
    size_t ts;
    PetscCall(PetscDataTypeGetSize(f.type, &ts));
    const size_t row = ts * f.bs;
    char *d;
    PetscCall(p.GetField(f.name.c_str(), &d));
    std::vector<char> copy(d, d + row * n);
    for (PetscInt i = 0; i < n; ++i) std::memcpy(d + row * i, &copy[row * perm[i]], row);
    PetscCall(p.RestoreField(f.name.c_str(), &d));
  }
  PetscFunctionReturn(0);
}

// Builds the channel on comm; -restart (if set) replaces the initial particles. Reads the
// TS, -output_* and -checkpoint_* options present now. Collective.
inline PetscErrorCode SetupChannel(MPI_Comm comm, const Channel &c, Simulation *sim,
                                   PetscBool *restarted) {
  PetscFunctionBeginUser;
  namespace f = impactsph::field;
  const int dim = c.dim, last = dim - 1;
  const Real dx = c.L / c.n;
  sim->cfg.dim = dim;
  sim->cfg.dx = dx;
  const Real nl = std::ceil(sim->cfg.Radius() / dx);
  Real lo[3] = {0, 0, 0}, hi[3] = {c.L, c.L, c.L};
  lo[last] = -nl * dx;
  hi[last] = c.L + nl * dx;
  BoundaryKind bc[3] = {BoundaryKind::Periodic, BoundaryKind::Periodic, BoundaryKind::Periodic};
  bc[last] = BoundaryKind::Closed;
  PetscCall(sim->domain.Setup(comm, dim, lo, hi, bc, sim->cfg.Radius(), sim->cfg.Skin()));
  Phase fluid, wall;
  fluid.name = "fluid";
  fluid.rho0 = 1000;
  fluid.mu = 1e-4;
  fluid.c = 10 * c.U;
  wall = fluid;
  wall.name = "wall";
  wall.wall = WallKind::NoSlip;
  sim->materials.SetPhases({fluid, wall}, 0.05 * fluid.rho0 * fluid.c * fluid.c, dim);
  PetscCall(sim->particles.Create(comm, dim));
  PetscCall(sim->particles.FinalizeFields());
  PetscCall(RestartIfRequested(*sim, restarted));
  if (*restarted && c.shuffle_after_restart) PetscCall(ShuffleLocal(sim->particles, 12345));
  if (!*restarted) {
    LatticeSpec s;
    s.dx = dx;
    for (int d = 0; d < dim; ++d) {
      s.lower[d] = 0;
      s.upper[d] = c.L;
    }
    long long count = 0, first = 0;
    s.phase = 0;
    PetscCall(AddLattice(sim->particles, sim->domain, s, &count));
    first += count;
    s.phase = 1;
    s.lower[last] = -nl * dx;
    s.upper[last] = 0;
    s.first_id = first;
    PetscCall(AddLattice(sim->particles, sim->domain, s, &count));
    first += count;
    s.lower[last] = c.L;
    s.upper[last] = c.L + nl * dx;
    s.first_id = first;
    PetscCall(AddLattice(sim->particles, sim->domain, s, &count));
    PetscInt n;
    Real *x, *u;
    PetscInt *ph;
    PetscCall(sim->particles.LocalSize(&n));
    PetscCall(sim->particles.GetField(f::kPosition, &x));
    PetscCall(sim->particles.GetField(f::kVelocity, &u));
    PetscCall(sim->particles.GetField(f::kPhase, &ph));
    for (PetscInt i = 0; i < n; ++i) {
      if (ph[i] != 0) continue;
      const Real X = x[dim * i], Z = x[dim * i + last];
      u[dim * i] = c.U * std::sin(M_PI * Z / c.L);
      u[dim * i + last] = c.U * std::sin(2 * M_PI * X / c.L) * std::sin(M_PI * Z / c.L);
    }
    PetscCall(sim->particles.RestoreField(f::kPhase, &ph));
    PetscCall(sim->particles.RestoreField(f::kVelocity, &u));
    PetscCall(sim->particles.RestoreField(f::kPosition, &x));
  }
  PetscCall(sim->Prepare(1.0, c.U));
  PetscFunctionReturn(0);
}

// Every field of every particle, sorted by id: rows[f] holds row_bytes[f] bytes per particle.
struct FieldTable {
  std::vector<std::string> names;
  std::vector<size_t> row_bytes;
  std::vector<bool> real;
  std::vector<GlobalId> id;
  std::vector<int> rank;  // owner rank (gathers only)
  std::vector<std::vector<char>> rows;
};

// Gathers the swarm to rank 0 of the particles' communicator (others get an empty table).
inline PetscErrorCode GatherFields(const Particles &p, FieldTable *t) {
  PetscFunctionBeginUser;
  MPI_Comm comm = p.Comm();
  PetscMPIInt size, rank;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscInt n;
  PetscCall(p.LocalSize(&n));
  *t = FieldTable();
  size_t rec = sizeof(int);
  for (const auto &f : p.Fields()) {
    size_t ts;
    PetscCall(PetscDataTypeGetSize(f.type, &ts));
    t->names.push_back(f.name);
    t->row_bytes.push_back(ts * f.bs);
    t->real.push_back(f.type == PETSC_REAL);
    rec += ts * f.bs;
  }
  std::vector<char> mine(rec * n);
  size_t off = 0;
  for (size_t k = 0; k < t->names.size(); ++k) {
    char *d;
    PetscCall(p.GetField(t->names[k].c_str(), &d));
    for (PetscInt i = 0; i < n; ++i)
      std::memcpy(&mine[rec * i + off], d + t->row_bytes[k] * i, t->row_bytes[k]);
    PetscCall(p.RestoreField(t->names[k].c_str(), &d));
    off += t->row_bytes[k];
  }
  for (PetscInt i = 0; i < n; ++i) std::memcpy(&mine[rec * i + off], &rank, sizeof(int));
  int bytes = (int)mine.size();
  std::vector<int> counts(size), displs(size, 0);
  PetscCallMPI(MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm));
  for (int r = 1; r < size; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<char> all(rank == 0 ? (size_t)displs[size - 1] + counts[size - 1] : 0);
  PetscCallMPI(MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), displs.data(),
                           MPI_BYTE, 0, comm));
  if (rank != 0) {
    t->names.clear();
    PetscFunctionReturn(0);
  }
  const size_t total = all.size() / rec;
  size_t id_off = 0, id_k = 0;
  for (size_t k = 0, o = 0; k < t->names.size(); o += t->row_bytes[k], ++k)
    if (t->names[k] == field::kId) id_off = o, id_k = k;
  (void)id_k;
  std::vector<GlobalId> ids(total);
  for (size_t i = 0; i < total; ++i) std::memcpy(&ids[i], &all[rec * i + id_off], sizeof(GlobalId));
  std::vector<size_t> perm(total);
  std::iota(perm.begin(), perm.end(), 0);
  std::sort(perm.begin(), perm.end(), [&](size_t a, size_t b) { return ids[a] < ids[b]; });
  t->id.resize(total);
  t->rank.resize(total);
  t->rows.assign(t->names.size(), {});
  for (size_t k = 0; k < t->names.size(); ++k) t->rows[k].resize(t->row_bytes[k] * total);
  for (size_t j = 0; j < total; ++j) {
    const char *r = &all[rec * perm[j]];
    t->id[j] = ids[perm[j]];
    size_t o = 0;
    for (size_t k = 0; k < t->names.size(); ++k) {
      std::memcpy(&t->rows[k][t->row_bytes[k] * j], r + o, t->row_bytes[k]);
      o += t->row_bytes[k];
    }
    std::memcpy(&t->rank[j], r + o, sizeof(int));
  }
  PetscFunctionReturn(0);
}

struct H5Set {
  std::string name;
  std::vector<hsize_t> dims;
  bool integer = false;
  size_t bytes = 0;  // per value
};

inline std::vector<std::string> H5Links(hid_t g) {
  std::vector<std::string> out;
  H5G_info_t info;
  if (H5Gget_info(g, &info) < 0) return out;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char buf[256];
    if (H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, buf, sizeof buf, H5P_DEFAULT) >=
        0)
      out.emplace_back(buf);
  }
  return out;
}

inline bool H5ReadDoubleAttr(hid_t obj, const char *name, double *v) {
  if (H5Aexists(obj, name) <= 0) return false;
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  const bool ok = a >= 0 && H5Aread(a, H5T_NATIVE_DOUBLE, v) >= 0;
  if (a >= 0) H5Aclose(a);
  return ok;
}

// Serial read of a particle group (every dataset) into a table sorted by the "id" dataset.
// Returns false (with *why) when the group, a dataset or the id is missing or malformed.
inline bool ReadH5Group(hid_t file, const std::string &group, FieldTable *t,
                        std::vector<H5Set> *sets, std::string *why) {
  *t = FieldTable();
  sets->clear();
  if (H5Lexists(file, group.c_str(), H5P_DEFAULT) <= 0) {
    *why = "no group " + group;
    return false;
  }
  hid_t g = H5Gopen2(file, group.c_str(), H5P_DEFAULT);
  std::vector<std::vector<char>> raw;
  for (const auto &name : H5Links(g)) {
    if (name == "connectivity") continue;  // a snapshot's XDMF vertex list, not a particle field
    hid_t d = H5Dopen2(g, name.c_str(), H5P_DEFAULT);
    if (d < 0) continue;
    H5Set s;
    s.name = name;
    hid_t sp = H5Dget_space(d), ty = H5Dget_type(d);
    const int nd = H5Sget_simple_extent_ndims(sp);
    s.dims.resize(nd);
    H5Sget_simple_extent_dims(sp, s.dims.data(), nullptr);
    s.integer = H5Tget_class(ty) == H5T_INTEGER;
    s.bytes = H5Tget_size(ty);
    hid_t mem =
        s.integer ? (s.bytes == 8 ? H5T_NATIVE_INT64 : H5T_NATIVE_INT32) : H5T_NATIVE_DOUBLE;
    size_t count = 1;
    for (auto v : s.dims) count *= v;
    std::vector<char> buf(count * (s.integer ? s.bytes : sizeof(double)));
    const bool ok = H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0;
    H5Tclose(ty);
    H5Sclose(sp);
    H5Dclose(d);
    if (!ok) {
      *why = "cannot read " + group + "/" + name;
      H5Gclose(g);
      return false;
    }
    sets->push_back(s);
    raw.push_back(std::move(buf));
  }
  H5Gclose(g);
  int idk = -1;
  for (size_t k = 0; k < sets->size(); ++k)
    if ((*sets)[k].name == field::kId) idk = (int)k;
  if (idk < 0 || (*sets)[idk].bytes != 8) {
    *why = "no int64 id dataset in " + group;
    return false;
  }
  const size_t N = (*sets)[idk].dims[0];
  std::vector<GlobalId> ids(N);
  std::memcpy(ids.data(), raw[idk].data(), N * sizeof(GlobalId));
  std::vector<size_t> perm(N);
  std::iota(perm.begin(), perm.end(), 0);
  std::sort(perm.begin(), perm.end(), [&](size_t a, size_t b) { return ids[a] < ids[b]; });
  t->id.resize(N);
  for (size_t j = 0; j < N; ++j) t->id[j] = ids[perm[j]];
  for (size_t k = 0; k < sets->size(); ++k) {
    const H5Set &s = (*sets)[k];
    if (s.dims.empty() || s.dims[0] != N) {
      *why = "dataset " + s.name + " has a row count other than the id's";
      return false;
    }
    const size_t row = raw[k].size() / N;
    t->names.push_back(s.name);
    t->row_bytes.push_back(row);
    t->real.push_back(!s.integer);
    t->rows.emplace_back(row * N);
    for (size_t j = 0; j < N; ++j)
      std::memcpy(&t->rows.back()[row * j], &raw[k][row * perm[j]], row);
  }
  return true;
}

// Comparison of two tables by id and field name: bitwise equality and the largest
// |a - b| of the real fields (relative to the field's largest |a|).
struct Diff {
  bool same_ids = false, same_fields = false, bitwise = false;
  double max_rel = 0;
  std::string worst_field;
};

inline Diff Compare(const FieldTable &a, const FieldTable &b,
                    const std::vector<std::string> &only = {}) {
  Diff d;
  d.same_ids = a.id == b.id;
  d.same_fields = true;
  d.bitwise = d.same_ids;
  if (!d.same_ids) return d;
  for (size_t ka = 0; ka < a.names.size(); ++ka) {
    if (!only.empty() && std::find(only.begin(), only.end(), a.names[ka]) == only.end()) continue;
    size_t kb = 0;
    while (kb < b.names.size() && b.names[kb] != a.names[ka]) ++kb;
    if (kb == b.names.size() || b.row_bytes[kb] != a.row_bytes[ka]) {
      d.same_fields = false;
      d.bitwise = false;
      continue;
    }
    if (a.rows[ka] != b.rows[kb]) d.bitwise = false;
    if (a.real[ka]) {
      const double *x = reinterpret_cast<const double *>(a.rows[ka].data());
      const double *y = reinterpret_cast<const double *>(b.rows[kb].data());
      const size_t m = a.rows[ka].size() / sizeof(double);
      double scale = 0, diff = 0;
      for (size_t i = 0; i < m; ++i) {
        scale = std::max(scale, std::fabs(x[i]));
        diff = std::max(diff, std::fabs(x[i] - y[i]));
      }
      const double rel = scale > 0 ? diff / scale : diff;
      if (rel > d.max_rel || (!std::isfinite(rel))) {
        d.max_rel = rel;
        d.worst_field = a.names[ka];
      }
    } else if (a.rows[ka] != b.rows[kb]) {
      d.max_rel = INFINITY;  // integer fields must match exactly
      d.worst_field = a.names[ka];
    }
  }
  return d;
}

}  // namespace impactsph_test
