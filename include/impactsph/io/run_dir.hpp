// SPDX-License-Identifier: BSD-2-Clause
// Application-level set-up of a run's outputs and options, before and after a case runs.
//
// One run directory: -run_dir DIR puts every output of the run in DIR, created and checked
// for writability before the case starts: it is the default of -output_dir (snapshots),
// -diag_output_dir (impact.csv, summary.json, pressure maps), -checkpoint_file
// (DIR/checkpoint.h5, so -restart latest resumes from DIR), -blowup_dump (DIR/blowup) and
// -impact_pack_output (DIR/packed.h5). An option given explicitly keeps its value. Without
// -run_dir every default is as before (the current directory).
//
// Options that were given but never read (a misspelt -impact_U00) are reported once the case
// is set up (CheckUnusedOptions, called before the first step and again after the case):
// -unused_options warn (default: a warning per option), error (stop before the first step) or
// ignore. Options that PETSc reads only later (-log_view, -options_left, -malloc_dump, other
// -*_view viewers, ...) are not reported.
#pragma once
#include <string>
#include <vector>

#include "impactsph/core/types.hpp"

namespace impactsph {

// Reads -run_dir and sets the defaults above. Under -help (ListingOnly) creates nothing and
// adds -ts_max_steps 0, so that a listing never steps. Call before the case. Collective.
PetscErrorCode SetupRunDirectory(MPI_Comm comm);

// Reports the options never read so far (see above); only the first call reports. Collective.
PetscErrorCode CheckUnusedOptions(MPI_Comm comm);

}  // namespace impactsph

namespace impactsph {

// A run owns its directory (the impact case's -diag_output_dir, -run_dir by default):
// - the lock file DIR/.impactsph.lock (host, pid, start time), created atomically (O_EXCL) by
//   rank 0 and removed when the process exits; a second run into DIR stops at once with a
//   message naming the first. A lock whose process is gone (same host, no such pid) is stale
//   and taken over, with a note; a lock of another host is never guessed stale.
// - a run that is not a restart refuses a directory that holds results (results: the files
//   it would write, e.g. impact.csv, summary.json, the checkpoints, the snapshots) unless
//   -run_dir_overwrite is given, which removes them first (named).
// Nothing under -help. Collective.
PetscErrorCode ClaimRunDirectory(MPI_Comm comm, const std::string &dir, bool restart,
                                 const std::vector<std::string> &results);
// Removes this process's lock file, if any (also done at exit). Not collective.
void ReleaseRunDirectory();

}  // namespace impactsph
