// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/io/particle_h5.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace impactsph {

namespace {

std::uint64_t MixWord(std::uint64_t h, std::uint64_t w) {
  h ^= w + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ULL;
  return h ^ (h >> 29);
}

}  // namespace

std::uint64_t FieldHashSum(const void *data, PetscInt n, size_t bytes) {
  const unsigned char *p = static_cast<const unsigned char *>(data);
  std::uint64_t sum = 0;
  for (PetscInt i = 0; i < n; ++i) {
    std::uint64_t h = 0x2545f4914f6cdd1dULL;
    for (size_t k = 0; k < bytes; k += 8) {
      std::uint64_t w = 0;
      std::memcpy(&w, p + (size_t)i * bytes + k, std::min<size_t>(8, bytes - k));
      h = MixWord(h, w);
    }
    sum += h;
  }
  return sum;
}

std::string ChecksumHex(std::uint64_t sum) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)sum);
  return buf;
}

namespace {

PetscErrorCode FieldChecksum(MPI_Comm comm, const void *data, PetscInt n, size_t bytes,
                             std::string *hex) {
  PetscFunctionBeginUser;
  const std::uint64_t sum = FieldHashSum(data, n, bytes);
  std::uint64_t total = 0;
  PetscCallMPI(MPI_Allreduce(&sum, &total, 1, MPI_UINT64_T, MPI_SUM, comm));
  *hex = ChecksumHex(total);
  PetscFunctionReturn(0);
}

// The dataset's `checksum` attribute (when it has one: files of older builds have none)
// against the hex of what was read; `what` names the kind of dataset in the error.
PetscErrorCode CheckChecksum(PetscViewer viewer, MPI_Comm comm, const char *path,
                             const std::string &got, const char *source, const char *what) {
  PetscFunctionBeginUser;
  PetscBool has_sum;
  PetscCall(PetscViewerHDF5HasAttribute(viewer, path, "checksum", &has_sum));
  if (!has_sum) PetscFunctionReturn(0);
  char *want = nullptr;
  PetscCall(PetscViewerHDF5ReadAttribute(viewer, path, "checksum", PETSC_STRING, nullptr, &want));
  const bool same = got == want;
  PetscCall(PetscFree(want));
  PetscCheck(same, comm, PETSC_ERR_FILE_UNEXPECTED,
             "%s is damaged: its %s %s differs from the checksum written with it", source, what,
             path);
  PetscFunctionReturn(0);
}

// HDF5 calls return a negative value on failure (HDF5 prints its own error stack).
#define IMPACTSPH_H5(expr)                                                                  \
  do {                                                                                      \
    if ((expr) < 0) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "HDF5 call failed: %s", #expr); \
  } while (0)
// A collective transfer whose failure every rank learns of at once (a full disk may fail the
// write on one rank only: the others would go on into the next collective call and wait forever).
#define IMPACTSPH_H5_ALL(comm, expr)                                      \
  do {                                                                    \
    int bad_ = (expr) < 0 ? 1 : 0, any_ = 0;                              \
    PetscCallMPI(MPI_Allreduce(&bad_, &any_, 1, MPI_INT, MPI_MAX, comm)); \
    if (any_)                                                             \
      SETERRQ(comm, PETSC_ERR_FILE_WRITE, "HDF5 call failed on %s: %s",   \
              bad_ ? "this rank" : "another rank", #expr);                \
  } while (0)

PetscErrorCode NativeTypes(PetscDataType type, hid_t *mem) {
  PetscFunctionBeginUser;
  if (type == PETSC_INT)
    *mem = sizeof(PetscInt) == 8 ? H5T_NATIVE_INT64 : H5T_NATIVE_INT32;
  else if (type == PETSC_INT64)
    *mem = H5T_NATIVE_INT64;
  else if (type == PETSC_REAL && sizeof(PetscReal) == sizeof(double))
    *mem = H5T_NATIVE_DOUBLE;  // small replicated arrays
  else
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SUP,
            "particle field type %s is not supported by the HDF5 output", PetscDataTypes[type]);
  PetscFunctionReturn(0);
}

std::string Join(const char *group, const std::string &name) {
  std::string g(group);
  if (g.empty() || g.back() != '/') g += '/';
  return g + name;
}

// First global row of this rank and the global row count.
PetscErrorCode RowRange(MPI_Comm comm, PetscInt n, long long *offset, long long *total) {
  PetscFunctionBeginUser;
  long long ln = n;
  *offset = 0;
  PetscCallMPI(MPI_Exscan(&ln, offset, 1, MPI_LONG_LONG, MPI_SUM, comm));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) *offset = 0;
  PetscCallMPI(MPI_Allreduce(&ln, total, 1, MPI_LONG_LONG, MPI_SUM, comm));
  PetscFunctionReturn(0);
}

// Collective raw-data transfer where the library is parallel (every rank calls, possibly
// with an empty selection).
hid_t TransferList() {
  hid_t dxpl = H5Pcreate(H5P_DATASET_XFER);
#if defined(H5_HAVE_PARALLEL)
  if (dxpl >= 0) H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE);
#endif
  return dxpl;
}

// Selects rows [offset, offset + n) x all columns of a [total, bs] (or [total]) space.
PetscErrorCode SelectRows(hid_t fspace, int rank, long long offset, PetscInt n, PetscInt bs,
                          hid_t *mspace) {
  PetscFunctionBeginUser;
  hsize_t start[2] = {(hsize_t)offset, 0}, count[2] = {(hsize_t)n, (hsize_t)bs};
  *mspace = H5Screate_simple(rank, count, nullptr);
  IMPACTSPH_H5(*mspace);
  if (n > 0) {
    IMPACTSPH_H5(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr));
  } else {
    IMPACTSPH_H5(H5Sselect_none(fspace));
    IMPACTSPH_H5(H5Sselect_none(*mspace));
  }
  PetscFunctionReturn(0);
}

// Rows [offset, offset + n) of an integer (or, for the small replicated arrays, real) dataset
// through the HDF5 C API, offset = the rows of the lower ranks: write creates the dataset of
// all ranks' rows, read opens it. Collective.
PetscErrorCode TransferRows(PetscViewer viewer, MPI_Comm comm, const std::string &path,
                            PetscDataType type, void *data, PetscInt n, PetscInt bs, bool write) {
  PetscFunctionBeginUser;
  hid_t file, mem = H5I_INVALID_HID;
  PetscCall(PetscViewerHDF5GetFileId(viewer, &file));
  PetscCall(NativeTypes(type, &mem));
  long long offset, total;
  PetscCall(RowRange(comm, n, &offset, &total));
  const int rank = bs > 1 ? 2 : 1;
  hid_t fspace, dset;
  if (write) {
    const hsize_t dims[2] = {(hsize_t)total, (hsize_t)bs};
    fspace = H5Screate_simple(rank, dims, nullptr);
    IMPACTSPH_H5(fspace);
    dset = H5Dcreate2(file, path.c_str(), mem, fspace, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    PetscCheck(dset >= 0, comm, PETSC_ERR_FILE_WRITE,
               "cannot create HDF5 dataset %s (does it exist already?)", path.c_str());
  } else {
    dset = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    PetscCheck(dset >= 0, comm, PETSC_ERR_FILE_READ, "cannot open HDF5 dataset %s", path.c_str());
    fspace = H5Dget_space(dset);
    IMPACTSPH_H5(fspace);
  }
  hid_t mspace;
  PetscCall(SelectRows(fspace, rank, offset, n, bs, &mspace));
  herr_t written = 0;
  if (total >
      0) {  // an empty contiguous dataset has no file address: a collective transfer of it fails
    hid_t dxpl = TransferList();
    IMPACTSPH_H5(dxpl);
    if (write)
      written = H5Dwrite(dset, mem, mspace, fspace, dxpl, data);
    else
      IMPACTSPH_H5(
          H5Dread(dset, mem, mspace, fspace, dxpl, data));  // HDF5 converts stored integer widths
    IMPACTSPH_H5(H5Pclose(dxpl));
  }
  IMPACTSPH_H5(H5Sclose(mspace));
  IMPACTSPH_H5(H5Sclose(fspace));
  const herr_t closed = H5Dclose(dset);
  if (write)
    IMPACTSPH_H5_ALL(comm, written < 0 ? written : closed);
  else
    IMPACTSPH_H5(closed);
  PetscFunctionReturn(0);
}

PetscErrorCode WriteRows(PetscViewer viewer, MPI_Comm comm, const std::string &path,
                         PetscDataType type, const void *data, PetscInt n, PetscInt bs) {
  return TransferRows(viewer, comm, path, type, const_cast<void *>(data), n, bs,
                      true);  // only read from
}

PetscErrorCode ReadRows(PetscViewer viewer, MPI_Comm comm, const std::string &path,
                        PetscDataType type, void *data, PetscInt n, PetscInt bs) {
  return TransferRows(viewer, comm, path, type, data, n, bs, false);
}

}  // namespace

PetscErrorCode GetIOEvents(const IOEvents **events) {
  static IOEvents ev;
  static bool registered = false;
  PetscFunctionBeginUser;
  if (!registered) {
    PetscClassId id;
    PetscCall(PetscClassIdRegister("impactsph-io", &id));
    PetscCall(PetscLogEventRegister("IOSnapshot", id, &ev.snapshot));
    PetscCall(PetscLogEventRegister("IOCheckpoint", id, &ev.checkpoint));
    PetscCall(PetscLogEventRegister("IORestartLoad", id, &ev.restart));
    registered = true;
  }
  *events = &ev;
  PetscFunctionReturn(0);
}

const char *FieldUnits(const std::string &name, int dim) {
  if (name == field::kPosition) return "m";
  if (name == field::kVelocity) return "m/s";
  if (name == field::kMass) return dim == 2 ? "kg/m" : "kg";  // 2D: per unit depth
  if (name == field::kVolume) return dim == 2 ? "m^2" : "m^3";
  if (name == field::kDensity) return "kg/m^3";
  if (name == field::kPressure) return "Pa";
  if (name == field::kStepRate) return "m/s (drift, dim), m/s^2 (acceleration, dim), - (valid)";
  return "-";
}

PetscErrorCode DatasetShape(PetscViewer viewer, const char *group, const char *name,
                            long long *rows, long long *cols, PetscBool *is_integer) {
  PetscFunctionBeginUser;
  hid_t file;
  PetscCall(PetscViewerHDF5GetFileId(viewer, &file));
  *rows = -1;
  *cols = 0;
  *is_integer = PETSC_FALSE;
  const std::string path = Join(group, name);
  // H5Lexists needs every intermediate link to exist: check the group first.
  htri_t has = H5Lexists(file, group, H5P_DEFAULT);
  if (has > 0) has = H5Lexists(file, path.c_str(), H5P_DEFAULT);
  if (has <= 0) PetscFunctionReturn(0);
  hid_t dset = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  IMPACTSPH_H5(dset);
  hid_t space = H5Dget_space(dset), type = H5Dget_type(dset);
  IMPACTSPH_H5(space);
  IMPACTSPH_H5(type);
  hsize_t dims[H5S_MAX_RANK];
  const int nd = H5Sget_simple_extent_dims(space, dims, nullptr);
  IMPACTSPH_H5(nd);
  *rows = nd >= 1 ? (long long)dims[0] : 1;
  *cols = nd >= 2 ? (long long)dims[1] : 1;
  *is_integer = H5Tget_class(type) == H5T_INTEGER ? PETSC_TRUE : PETSC_FALSE;
  IMPACTSPH_H5(H5Tclose(type));
  IMPACTSPH_H5(H5Sclose(space));
  IMPACTSPH_H5(H5Dclose(dset));
  PetscFunctionReturn(0);
}

namespace {
// Reads a small 1D dataset on rank 0 and broadcasts it (empty when missing).
template <typename T>
PetscErrorCode ReadReplicated(PetscViewer viewer, MPI_Comm comm, const char *path,
                              PetscDataType type, MPI_Datatype mpi_type, std::vector<T> *values,
                              const char *source) {
  PetscFunctionBeginUser;
  std::string p(path);
  const size_t slash = p.rfind('/');
  const std::string group = slash == 0 ? "/" : p.substr(0, slash), name = p.substr(slash + 1);
  long long rows, cols;
  PetscBool is_int;
  PetscCall(DatasetShape(viewer, group.c_str(), name.c_str(), &rows, &cols, &is_int));
  values->clear();
  if (rows < 0) PetscFunctionReturn(0);
  const bool want_int = type != PETSC_REAL;
  PetscCheck((is_int == PETSC_TRUE) == want_int && cols == 1, comm, PETSC_ERR_FILE_UNEXPECTED,
             "dataset %s is not a 1D %s array", path, want_int ? "integer" : "real");
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  values->resize((size_t)rows);
  PetscCall(ReadRows(viewer, comm, path, type, values->data(), rank == 0 ? (PetscInt)rows : 0, 1));
  PetscCallMPI(MPI_Bcast(values->data(), (int)rows, mpi_type, 0, comm));
  PetscCall(CheckChecksum(viewer, comm, path,
                          ChecksumHex(FieldHashSum(values->data(), (PetscInt)rows, sizeof(T))),
                          source, "dataset"));
  PetscFunctionReturn(0);
}

// Writes rank 0's copy of a small array known on every rank.
template <typename T>
PetscErrorCode WriteReplicated(PetscViewer viewer, MPI_Comm comm, const char *path,
                               PetscDataType type, const std::vector<T> &values) {
  PetscFunctionBeginUser;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(WriteRows(viewer, comm, path, type, values.data(),
                      rank == 0 ? (PetscInt)values.size() : 0, 1));
  char sum[17];  // rank 0's, as its values are the ones written
  std::snprintf(
      sum, sizeof sum, "%s",
      ChecksumHex(FieldHashSum(values.data(), (PetscInt)values.size(), sizeof(T))).c_str());
  PetscCallMPI(MPI_Bcast(sum, sizeof sum, MPI_CHAR, 0, comm));
  PetscCall(PetscViewerHDF5WriteAttribute(viewer, path, "checksum", PETSC_STRING, sum));
  PetscFunctionReturn(0);
}
}  // namespace

PetscErrorCode WriteReplicatedInt64(PetscViewer viewer, MPI_Comm comm, const char *path,
                                    const std::vector<long long> &values) {
  static_assert(sizeof(long long) == sizeof(PetscInt64), "long long must be 64-bit");
  return WriteReplicated(viewer, comm, path, PETSC_INT64, values);
}

PetscErrorCode ReadReplicatedInt64(PetscViewer viewer, MPI_Comm comm, const char *path,
                                   std::vector<long long> *values, const char *source) {
  return ReadReplicated(viewer, comm, path, PETSC_INT64, MPI_LONG_LONG, values, source);
}

PetscErrorCode WriteReplicatedReal(PetscViewer viewer, MPI_Comm comm, const char *path,
                                   const std::vector<Real> &values) {
  return WriteReplicated(viewer, comm, path, PETSC_REAL, values);
}

PetscErrorCode ReadReplicatedReal(PetscViewer viewer, MPI_Comm comm, const char *path,
                                  std::vector<Real> *values, const char *source) {
  return ReadReplicated(viewer, comm, path, PETSC_REAL, MPIU_REAL, values, source);
}

PetscErrorCode WriteRowIndex(PetscViewer viewer, const char *path, const Particles &particles) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles.Comm();
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  long long offset, total;
  PetscCall(RowRange(comm, n, &offset, &total));
  PetscCheck(total <= PETSC_MAX_INT, comm, PETSC_ERR_SUP,
             "%lld particles: the row index of %s needs 64-bit PetscInt", total, path);
  std::vector<PetscInt> rows((size_t)n);
  for (PetscInt i = 0; i < n; ++i) rows[i] = (PetscInt)(offset + i);
  PetscCall(WriteRows(viewer, comm, path, PETSC_INT, rows.data(), n, 1));
  PetscFunctionReturn(0);
}

PetscErrorCode WriteParticleFields(PetscViewer viewer, const char *group,
                                   const Particles &particles,
                                   const std::vector<std::string> &names) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles.Comm();
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  PetscCall(PetscViewerHDF5PushGroup(viewer, group));
  PetscCall(PetscViewerHDF5WriteGroup(viewer, nullptr));
  for (const FieldSpec &f : particles.Fields()) {
    bool wanted = names.empty();
    for (const auto &w : names) wanted = wanted || w == f.name;
    if (!wanted) continue;
    const std::string path = Join(group, f.name);
    if (f.type == PETSC_REAL) {
      Real *data;
      Vec v;
      PetscCall(particles.GetField(f.name.c_str(), &data));
      PetscCall(VecCreateMPIWithArray(comm, f.bs, n * f.bs, PETSC_DETERMINE, data, &v));
      PetscCall(PetscObjectSetName((PetscObject)v, f.name.c_str()));
      PetscCall(VecView(v, viewer));
      PetscCall(VecDestroy(&v));
      PetscCall(particles.RestoreField(f.name.c_str(), &data));
    } else {
      void *data;
      PetscCall(particles.GetField(f.name.c_str(), &data));
      PetscCall(WriteRows(viewer, comm, path, f.type, data, n, f.bs));
      PetscCall(particles.RestoreField(f.name.c_str(), &data));
    }
    PetscCall(PetscViewerHDF5WriteAttribute(viewer, path.c_str(), "units", PETSC_STRING,
                                            FieldUnits(f.name, particles.Dim())));
    size_t tsize;
    void *data;
    std::string sum;
    PetscCall(PetscDataTypeGetSize(f.type, &tsize));
    PetscCall(particles.GetField(f.name.c_str(), &data));
    PetscCall(FieldChecksum(comm, data, n, tsize * f.bs, &sum));
    PetscCall(particles.RestoreField(f.name.c_str(), &data));
    PetscCall(
        PetscViewerHDF5WriteAttribute(viewer, path.c_str(), "checksum", PETSC_STRING, sum.c_str()));
  }
  PetscCall(PetscViewerHDF5PopGroup(viewer));
  PetscFunctionReturn(0);
}

PetscErrorCode ReadParticleFields(PetscViewer viewer, const char *group, Particles &particles,
                                  const char *source) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles.Comm();
  PetscInt n, N;
  PetscCall(particles.LocalSize(&n));
  PetscCall(particles.GlobalSize(&N));
  PetscCall(PetscViewerHDF5PushGroup(viewer, group));
  for (const FieldSpec &f : particles.Fields()) {
    long long rows, cols;
    PetscBool is_int;
    PetscCall(DatasetShape(viewer, group, f.name.c_str(), &rows, &cols, &is_int));
    if (rows < 0 &&
        f.optional) {  // e.g. the step rates of -ts_type kdk in a state written under rk
      size_t tsize;
      char *data;
      PetscCall(PetscDataTypeGetSize(f.type, &tsize));
      PetscCall(particles.GetField(f.name.c_str(), &data));
      if (n) std::memset(data, 0, tsize * (size_t)n * f.bs);
      PetscCall(particles.RestoreField(f.name.c_str(), &data));
      continue;
    }
    PetscCheck(rows >= 0, comm, PETSC_ERR_FILE_UNEXPECTED,
               "particle field %s is missing from %s in the HDF5 file", f.name.c_str(), group);
    PetscCheck(rows == N && cols == f.bs && (is_int == (f.type != PETSC_REAL)), comm,
               PETSC_ERR_FILE_UNEXPECTED,
               "dataset %s/%s is %lld x %lld (%s), the swarm field needs %d x %d (%s)", group,
               f.name.c_str(), rows, cols, is_int ? "integer" : "real", (int)N, (int)f.bs,
               f.type == PETSC_REAL ? "real" : "integer");
    if (f.type == PETSC_REAL) {
      Vec v;
      PetscCall(VecCreate(comm, &v));
      PetscCall(VecSetSizes(v, n * f.bs, N * f.bs));
      PetscCall(VecSetBlockSize(v, f.bs));
      PetscCall(VecSetType(v, VECSTANDARD));
      PetscCall(PetscObjectSetName((PetscObject)v, f.name.c_str()));
      PetscCall(VecLoad(v, viewer));  // allocates its own array: copy into the field after
      const Real *a;
      Real *data;
      PetscCall(VecGetArrayRead(v, &a));
      PetscCall(particles.GetField(f.name.c_str(), &data));
      if (n) std::memcpy(data, a, sizeof(Real) * (size_t)n * f.bs);
      PetscCall(particles.RestoreField(f.name.c_str(), &data));
      PetscCall(VecRestoreArrayRead(v, &a));
      PetscCall(VecDestroy(&v));
    } else {
      void *data;
      PetscCall(particles.GetField(f.name.c_str(), &data));
      PetscCall(ReadRows(viewer, comm, Join(group, f.name), f.type, data, n, f.bs));
      PetscCall(particles.RestoreField(f.name.c_str(), &data));
    }
    const std::string path = Join(group, f.name);
    size_t tsize;
    void *data;
    std::string got;
    PetscCall(PetscDataTypeGetSize(f.type, &tsize));
    PetscCall(particles.GetField(f.name.c_str(), &data));
    PetscCall(FieldChecksum(comm, data, n, tsize * f.bs,
                            &got));  // collective: every rank hashes its rows
    PetscCall(particles.RestoreField(f.name.c_str(), &data));
    PetscCall(CheckChecksum(viewer, comm, path.c_str(), got, source, "particle field"));
  }
  PetscCall(PetscViewerHDF5PopGroup(viewer));
  PetscFunctionReturn(0);
}

namespace {

herr_t CollectName(hid_t, const char *name, const H5L_info_t *, void *names) {
  static_cast<std::vector<std::string> *>(names)->push_back(name);
  return 0;
}

// The string attribute `checksum` of an open dataset (fixed length as PETSc writes it, or
// variable length): 1 read, 0 none, -1 present but unreadable.
int ReadChecksumAttribute(hid_t d, std::string *value) {
  const htri_t exists = H5Aexists(d, "checksum");
  if (exists <= 0) return exists < 0 ? -1 : 0;
  const hid_t a = H5Aopen(d, "checksum", H5P_DEFAULT);
  if (a < 0) return -1;
  const hid_t t = H5Aget_type(a);
  int result = -1;
  if (t >= 0 && H5Tget_class(t) == H5T_STRING) {
    const htri_t variable = H5Tis_variable_str(t);
    if (variable > 0) {
      char *text = nullptr;
      if (H5Aread(a, t, &text) >= 0 && text) {
        *value = text;
        result = 1;
      }
      if (text) H5free_memory(text);
    } else if (variable == 0) {
      std::vector<char> buf(H5Tget_size(t) + 1, '\0');
      if (H5Aread(a, t, buf.data()) >= 0) {
        *value = buf.data();
        result = 1;
      }
    }
  }
  if (t >= 0) H5Tclose(t);
  H5Aclose(a);
  return result;
}

// The row hash of an open dataset (rows along its first axis) in blocks of about 16 MB, so
// that a large field does not have to fit in rank 0's memory at once; false when unreadable.
bool DatasetHashSum(hid_t d, std::uint64_t *sum) {
  const hid_t ft = H5Dget_type(d), sp = H5Dget_space(d);
  const hid_t mt = ft >= 0 ? H5Tget_native_type(ft, H5T_DIR_ASCEND) : -1;
  const int rank = sp >= 0 ? H5Sget_simple_extent_ndims(sp) : -1;
  hsize_t dims[8] = {0};
  bool ok = mt >= 0 && rank >= 1 && rank <= 8 && H5Sget_simple_extent_dims(sp, dims, nullptr) >= 0;
  const size_t tsize = ok ? H5Tget_size(mt) : 0;
  size_t row_elems = 1;
  for (int k = 1; k < rank; ++k) row_elems *= (size_t)dims[k];
  const size_t row_bytes = tsize * row_elems;
  ok = ok && row_bytes > 0;
  *sum = 0;
  if (ok) {
    const hsize_t rows = dims[0], block = std::max<hsize_t>(1, (hsize_t)((16u << 20) / row_bytes));
    std::vector<unsigned char> buf((size_t)std::min(rows, block) * row_bytes);
    for (hsize_t start = 0; start < rows && ok; start += block) {
      hsize_t off[8] = {0}, cnt[8];
      for (int k = 0; k < rank; ++k) cnt[k] = dims[k];
      off[0] = start;
      cnt[0] = std::min(block, rows - start);
      const hid_t ms = H5Screate_simple(rank, cnt, nullptr);
      ok = ms >= 0 && H5Sselect_hyperslab(sp, H5S_SELECT_SET, off, nullptr, cnt, nullptr) >= 0 &&
           H5Dread(d, mt, ms, sp, H5P_DEFAULT, buf.data()) >= 0;
      if (ms >= 0) H5Sclose(ms);
      if (ok) *sum += FieldHashSum(buf.data(), (PetscInt)cnt[0], row_bytes);
    }
  }
  if (mt >= 0) H5Tclose(mt);
  if (sp >= 0) H5Sclose(sp);
  if (ft >= 0) H5Tclose(ft);
  return ok;
}

// The kind of object a link of an open group names (HDF5 1.10 and 1.12+ spell it differently).
H5O_type_t ObjectType(hid_t g, const char *name) {
#if H5_VERSION_GE(1, 12, 0)
  H5O_info2_t info;
  if (H5Oget_info_by_name3(g, name, &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
    return H5O_TYPE_UNKNOWN;
#else
  H5O_info_t info;
  if (H5Oget_info_by_name2(g, name, &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
    return H5O_TYPE_UNKNOWN;
#endif
  return info.type;
}

}  // namespace

int CompareChecksums(hid_t file, const char *group, std::string *bad) {
  const hid_t g = H5Gopen2(file, group, H5P_DEFAULT);
  if (g < 0) return -1;
  std::vector<std::string> names;
  int result = H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, CollectName, &names) < 0 ? -1 : 1;
  const std::string prefix = std::string(group) == "/" ? "" : std::string(group);
  for (size_t k = 0; k < names.size() && result == 1; ++k) {
    const std::string path = prefix + "/" + names[k];
    const H5O_type_t type = ObjectType(g, names[k].c_str());
    if (type == H5O_TYPE_GROUP) {
      result = CompareChecksums(file, path.c_str(), bad);
      continue;
    }
    if (type !=
        H5O_TYPE_DATASET) {  // a named datatype holds no data; an unreadable header is damage
      if (type == H5O_TYPE_UNKNOWN) result = -1;
      continue;
    }
    const hid_t d = H5Dopen2(g, names[k].c_str(), H5P_DEFAULT);
    if (d < 0) {
      result = -1;
      continue;
    }
    std::string want;
    const int has = ReadChecksumAttribute(d, &want);
    std::uint64_t sum;
    if (has < 0)
      result = -1;
    else if (has == 1) {
      if (!DatasetHashSum(d, &sum))
        result = -1;
      else if (ChecksumHex(sum) != want) {
        result = 0;
        *bad = path;
      }
    }
    H5Dclose(d);
  }
  H5Gclose(g);
  return result;
}

}  // namespace impactsph
