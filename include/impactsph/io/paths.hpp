// SPDX-License-Identifier: BSD-2-Clause
// Output paths of a run: every output directory is created and checked for writability
// before the first step, every path is checked against the file system's limits, parallel
// HDF5 files open with paths of any length, and a listing of the options (-help) writes
// nothing.
//
// Long paths: Open MPI's MPI-IO (ompio) queries its shared-file-pointer components on every
// MPI_File_open, even when no shared-file-pointer operation is ever used; the "lockedfile"
// component copies "<path>.locktest.<rank>" into a 256-byte stack buffer, so a path of about
// 244 characters or more aborts the process ("buffer overflow detected") inside H5Fcreate or
// H5Fopen. No MPI_Info hint or HDF5 file access property avoids that query. OpenHDF5 therefore
// opens a file with a long path from inside its directory: every rank changes into it, opens
// the file by its own name (which MPI-IO then sees) and changes back; the open file does not
// depend on the working directory afterwards.
#pragma once
#include <petscviewerhdf5.h>

#include <string>

namespace impactsph {

// True when the run only lists its options (-help or -h): the cases set up (so that every
// option is shown) but no output file or directory is created, truncated or written, and no
// step is taken.
bool ListingOnly();

// Directory part of a file path ("." when there is none) and the file name.
std::string DirName(const std::string &path);
std::string BaseName(const std::string &path);

// An error naming option when path cannot be used on this system: longer than PATH_MAX (with
// room for the ".tmp" of an atomic write) or a file name longer than NAME_MAX. Collective
// (every rank has the same path).
PetscErrorCode CheckPathLength(MPI_Comm comm, const char *option, const std::string &path);

// mkdir -p dir and a probe that a file can be created in it, on rank 0; an error on every
// rank naming option, the directory and the reason otherwise. Does nothing when ListingOnly().
// Collective.
PetscErrorCode PrepareOutputDir(MPI_Comm comm, const char *option, const std::string &dir);

// An output file's path: not a directory (nor ending in '/'), its directory prepared as by
// PrepareOutputDir. Collective.
PetscErrorCode PrepareOutputFile(MPI_Comm comm, const char *option, const std::string &path);

// An output file of the run, claimed before the first step: an existing path must be a regular
// file (outputs are written to a temporary name and renamed over theirs, which would replace a
// device, a pipe or a socket), and no two options may name the same file (one output would
// overwrite the other). The same option may claim its file again. Call after its directory
// exists (PrepareOutputDir / PrepareOutputFile); nothing when ListingOnly(). Collective.
PetscErrorCode ClaimOutputFile(MPI_Comm comm, const char *option, const std::string &path);

// PetscViewerHDF5Open for a path of any length (see above). Collective.
PetscErrorCode OpenHDF5(MPI_Comm comm, const std::string &path, PetscFileMode mode,
                        PetscViewer *viewer);

}  // namespace impactsph
