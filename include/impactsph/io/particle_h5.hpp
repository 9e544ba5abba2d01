// SPDX-License-Identifier: BSD-2-Clause
// Parallel HDF5 I/O of the particle fields of a swarm: one dataset per field in a group,
// rows in rank order (rank 0's owned particles first), shape [N] for one component and
// [N, bs] otherwise. Real fields go through PETSc (VecCreateMPIWithArray + VecView, VecLoad
// into plain vectors); integer fields (PETSC_INT -> native int32, PETSC_INT64 -> native
// int64, e.g. the id) through the HDF5 C API on the viewer's file, because PETSc's IS I/O
// has no 64-bit integer with this build's 32-bit PetscInt and ids must stay exact.
#pragma once
#include <petscviewerhdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "impactsph/particles/particles.hpp"

namespace impactsph {

// PetscLogEvents of the io module (-log_view): snapshot write, checkpoint write, checkpoint
// load. Registered on first use.
struct IOEvents {
  PetscLogEvent snapshot = 0, checkpoint = 0, restart = 0;
};
PetscErrorCode GetIOEvents(const IOEvents **events);

// SI unit of a core field ("-" for phase, id and unknown fields; in 2D mass is per unit
// depth, kg/m, and volume an area, m^2).
const char *FieldUnits(const std::string &name, int dim);

// Writes the fields named in names (every registered field when empty) of the owned
// particles into the absolute group path (created) of a viewer opened for writing; each
// dataset gets a "units" attribute. Collective.
PetscErrorCode WriteParticleFields(PetscViewer viewer, const char *group,
                                   const Particles &particles,
                                   const std::vector<std::string> &names);

// The global row numbers 0..N-1 of the owned particles as an integer dataset at path (the
// vertex list of the XDMF Polyvertex topology). Collective.
PetscErrorCode WriteRowIndex(PetscViewer viewer, const char *path, const Particles &particles);

// Reads every registered field from group into the owned particles: rows
// [offset, offset + n) go to this rank, offset = sum of the local sizes of lower ranks, so
// the local size must already be set. Errors name a missing field, a type/shape mismatch, or a
// field whose checksum (written with it) differs: `source` ("-restart FILE") starts them.
// Collective.
PetscErrorCode ReadParticleFields(PetscViewer viewer, const char *group, Particles &particles,
                                  const char *source = "the HDF5 file");

// A small int64 array known on every rank (e.g. per-phase counts), as dataset path [n];
// rank 0's values are written, with a checksum attribute (FieldHashSum, 8-byte rows). Read:
// every rank gets the whole array (empty when the dataset is missing); a checksum that
// differs is an error that `source` starts. Collective.
PetscErrorCode WriteReplicatedInt64(PetscViewer viewer, MPI_Comm comm, const char *path,
                                    const std::vector<long long> &values);
PetscErrorCode ReadReplicatedInt64(PetscViewer viewer, MPI_Comm comm, const char *path,
                                   std::vector<long long> *values,
                                   const char *source = "the HDF5 file");
// The same for a small real array (stored as native double: values round-trip bit for bit).
PetscErrorCode WriteReplicatedReal(PetscViewer viewer, MPI_Comm comm, const char *path,
                                   const std::vector<Real> &values);
PetscErrorCode ReadReplicatedReal(PetscViewer viewer, MPI_Comm comm, const char *path,
                                  std::vector<Real> *values, const char *source = "the HDF5 file");

// The checksum written with each field: the sum (mod 2^64) of a hash of each row's `bytes`
// bytes, so neither the particles' order nor their ranks change it (a file overwritten in
// place or damaged on a disk reads back otherwise), and its text form (16 hex digits).
std::uint64_t FieldHashSum(const void *data, PetscInt n, size_t bytes);
std::string ChecksumHex(std::uint64_t sum);

// Serial check of a file open with the HDF5 C API (no swarm needed): 1 when every dataset
// under group (its subgroups included) that carries a checksum matches it, 0 when one
// differs (*bad = its path), -1 when the group, a dataset or a checksum cannot be read.
// Datasets are read in blocks of rows (about 16 MB). Call it with HDF5's error stack
// silenced: a damaged file is an expected answer. A field stored in another precision than
// it was computed in (PETSc's -viewer_hdf5_sp_output) cannot match its checksum.
int CompareChecksums(hid_t file, const char *group, std::string *bad);

// Shape of dataset group/name: *rows = -1 when it does not exist, *cols = 1 for a 1D
// dataset; *is_integer tells the HDF5 type class. Collective (every rank gets the answer).
PetscErrorCode DatasetShape(PetscViewer viewer, const char *group, const char *name,
                            long long *rows, long long *cols, PetscBool *is_integer);

}  // namespace impactsph
