#include "impactsph/io/run_dir.hpp"

#include <petscsys.h>

#include <cstring>
#include <string>
#include <vector>

#include "impactsph/core/options.hpp"
#include "impactsph/io/paths.hpp"

namespace impactsph {

namespace {

std::vector<std::string> &DefaultsSet() {  // the options SetupRunDirectory inserted
  static std::vector<std::string> names;
  return names;
}

bool ReadLate(const std::string &name) {  // options PETSc reads after the set-up (PetscFinalize, TSSolve's viewers)
  static const char *const late[] = {"options_left", "malloc_dump", "malloc_view", "malloc_debug", "memory_view", "objects_dump",
                                     "log_", "help", "h", "unused_options", "options_view", "check_pointer_intensity"};
  for (const char *p : late) {
    const size_t n = std::strlen(p);
    if (name.compare(0, n, p) == 0 && (p[n - 1] == '_' || name.size() == n)) return true;
  }
  return name.size() >= 4 && (name.find("_view") != std::string::npos || name.compare(name.size() - 4, 4, "view") == 0);
}

}  // namespace

PetscErrorCode SetupRunDirectory(MPI_Comm comm) {
  PetscFunctionBeginUser;
  char dir[PETSC_MAX_PATH_LEN] = "";
  PetscBool set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Run directory", "impactsph");
  PetscCall(OptionsString("-run_dir", "Directory of every output of the run (snapshots, impact.csv, summary.json, checkpoints, "
                               "blow-up dumps; created); -restart latest resumes from its newest checkpoint",
                               "SetupRunDirectory", dir, dir, sizeof dir, &set));
  PetscOptionsEnd();
  if (ListingOnly()) {  // a listing of the options sets the case up but never steps or writes
    PetscCall(PetscOptionsSetValue(nullptr, "-ts_max_steps", "0"));
    DefaultsSet().push_back("ts_max_steps");
  }
  if (!set) PetscFunctionReturn(0);
  PetscCheck(dir[0], comm, PETSC_ERR_ARG_WRONG, "-run_dir must not be empty");
  std::string d = dir;
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  PetscCall(CheckPathLength(comm, "-run_dir", d + "/checkpoint.h5.1000"));
  PetscCall(PrepareOutputDir(comm, "-run_dir", d));
  const std::pair<const char *, std::string> defaults[] = {{"-output_dir", d},
                                                           {"-diag_output_dir", d},
                                                           {"-checkpoint_file", d + "/checkpoint.h5"},
                                                           {"-blowup_dump", d + "/blowup"},
                                                           {"-impact_pack_output", d + "/packed.h5"}};
  for (const auto &o : defaults) {
    PetscBool given;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, o.first, &given));
    if (given) continue;
    PetscCall(PetscOptionsSetValue(nullptr, o.first, o.second.c_str()));
    DefaultsSet().push_back(o.first + 1);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CheckUnusedOptions(MPI_Comm comm) {
  PetscFunctionBeginUser;
  static bool done = false;
  if (done || ListingOnly()) PetscFunctionReturn(0);
  done = true;
  const char *const modes[] = {"warn", "error", "ignore", "UnusedOptions", "UNUSED_", nullptr};
  PetscEnum mode = (PetscEnum)0;
  PetscOptionsBegin(comm, nullptr, "Unused options", "impactsph");
  PetscCall(OptionsEnum("-unused_options", "Options given but never read (e.g. misspelt): warn, error (stop before the first step) "
                             "or ignore", "CheckUnusedOptions", modes, mode, &mode, nullptr));
  PetscOptionsEnd();
  if (mode == (PetscEnum)2) PetscFunctionReturn(0);
  PetscInt n;
  char **names, **values;
  PetscCall(PetscOptionsLeftGet(nullptr, &n, &names, &values));
  std::string list;
  for (PetscInt i = 0; i < n; ++i) {
    const std::string name = names[i];
    if (ReadLate(name)) continue;
    bool ours = false;
    for (const auto &d : DefaultsSet()) ours = ours || d == name;
    if (ours) continue;
    list += std::string(list.empty() ? "" : ", ") + "-" + name + (values[i] ? std::string(" ") + values[i] : std::string());
    if (mode == (PetscEnum)0)
      PetscCall(PetscPrintf(comm, "# WARNING: option -%s was given but is not used by this run (misspelt? not read by this case?)\n",
                            names[i]));
  }
  PetscCall(PetscOptionsLeftRestore(nullptr, &n, &names, &values));
  PetscCheck(mode != (PetscEnum)1 || list.empty(), comm, PETSC_ERR_ARG_WRONG,
             "options given but not used by this run (misspelt? not read by this case?): %s (-unused_options error)", list.c_str());
  PetscFunctionReturn(0);
}

}  // namespace impactsph
