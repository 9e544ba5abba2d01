// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/io/run_dir.hpp"

#include <fcntl.h>
#include <petscsys.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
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

bool ReadLate(const std::string &name) {  // options PETSc reads after the set-up (PetscFinalize,
                                          // TSSolve's viewers)
  static const char *const late[] = {"options_left",   "malloc_dump",  "malloc_view",
                                     "malloc_debug",   "memory_view",  "objects_dump",
                                     "log_",           "help",         "h",
                                     "unused_options", "options_view", "check_pointer_intensity"};
  for (const char *p : late) {
    const size_t n = std::strlen(p);
    if (name.compare(0, n, p) == 0 && (p[n - 1] == '_' || name.size() == n)) return true;
  }
  return name.size() >= 4 &&
         (name.find("_view") != std::string::npos || name.compare(name.size() - 4, 4, "view") == 0);
}

}  // namespace

PetscErrorCode SetupRunDirectory(MPI_Comm comm) {
  PetscFunctionBeginUser;
  char dir[PETSC_MAX_PATH_LEN] = "";
  PetscBool set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Run directory", "impactsph");
  PetscCall(OptionsString(
      "-run_dir",
      "Directory of every output of the run (snapshots, impact.csv, summary.json, checkpoints, "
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
  const std::pair<const char *, std::string> defaults[] = {
      {"-output_dir", d},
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
  if (done) PetscFunctionReturn(0);
  done = true;
  const char *const modes[] = {"warn", "error", "ignore", "UnusedOptions", "UNUSED_", nullptr};
  PetscEnum mode = (PetscEnum)0;
  PetscOptionsBegin(comm, nullptr, "Unused options", "impactsph");
  PetscCall(OptionsEnum(
      "-unused_options",
      "Options given but never read (e.g. misspelt): warn, error (stop before the first step) "
      "or ignore",
      "CheckUnusedOptions", modes, mode, &mode, nullptr));
  PetscOptionsEnd();
  if (ListingOnly() || mode == (PetscEnum)2)
    PetscFunctionReturn(0);  // read first, so that -help lists it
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
    list += std::string(list.empty() ? "" : ", ") + "-" + name +
            (values[i] ? std::string(" ") + values[i] : std::string());
    if (mode == (PetscEnum)0)
      PetscCall(PetscPrintf(comm,
                            "# WARNING: option -%s was given but is not used by this run "
                            "(misspelt? not read by this case?)\n",
                            names[i]));
  }
  PetscCall(PetscOptionsLeftRestore(nullptr, &n, &names, &values));
  PetscCheck(mode != (PetscEnum)1 || list.empty(), comm, PETSC_ERR_ARG_WRONG,
             "options given but not used by this run (misspelt? not read by this case?): %s "
             "(-unused_options error)",
             list.c_str());
  PetscFunctionReturn(0);
}

namespace {

std::string &HeldLock() {  // the lock file this process created (rank 0), removed at exit
  static std::string path;
  return path;
}

void ReleaseLock() {
  if (!HeldLock().empty()) unlink(HeldLock().c_str());
  HeldLock().clear();
}

std::string HostName() {
  char host[256] = "";
  if (gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "unknown-host");
  return host;
}

// rank 0: 0 when taken; otherwise the reason in *why
int TakeLock(const std::string &path, std::string *why, std::string *note) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      char text[512];
      const std::time_t now = std::time(nullptr);
      char when[64];
      std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%S", std::localtime(&now));
      const int n = std::snprintf(text, sizeof text, "host %s\npid %ld\nstarted %s\n",
                                  HostName().c_str(), (long)getpid(), when);
      const bool ok = write(fd, text, (size_t)n) == n;
      const int err = errno;
      close(fd);
      if (!ok) {
        unlink(path.c_str());
        *why = "cannot write the lock file " + path + ": " + std::strerror(err);
        return 1;
      }
      HeldLock() = path;
      static bool registered = false;
      if (!registered) std::atexit(ReleaseLock), registered = true;
      return 0;
    }
    if (errno != EEXIST) {
      *why = "cannot create the lock file " + path + ": " + std::strerror(errno);
      return 1;
    }
    std::ifstream in(path);
    std::string key, host, started;
    long pid = -1;
    while (in >> key) {
      if (key == "host")
        in >> host;
      else if (key == "pid")
        in >> pid;
      else if (key == "started")
        in >> started;
    }
    const bool here = host == HostName();
    const bool gone = here && pid > 0 && kill((pid_t)pid, 0) != 0 && errno == ESRCH;
    if (!gone || attempt > 0) {
      *why =
          "the run directory is in use by the run of pid " + std::to_string(pid) + " on host " +
          (host.empty() ? "?" : host) + " started " + (started.empty() ? "?" : started) +
          " (lock file " + path + "); wait for that run to end" +
          (here
               ? ""
               : ", or remove the lock file if it is gone (a lock of another host is not checked)");
      return 2;
    }
    *note = "# run directory: taking over the stale lock " + path + " of pid " +
            std::to_string(pid) + " (no such process on " + host + ")\n";
    unlink(path.c_str());
  }
  return 1;
}

bool IsRegularFile(const std::string &path) {  // results are files; a device or a pipe is not
                                               // removed (ClaimOutputFile refuses it)
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

void ReleaseRunDirectory() { ReleaseLock(); }

PetscErrorCode ClaimRunDirectory(MPI_Comm comm, const std::string &dir, bool restart,
                                 const std::vector<std::string> &results) {
  PetscFunctionBeginUser;
  PetscBool overwrite = PETSC_FALSE;
  // a title of its own: PETSc's -help prints a (prefix, title) block once, so under "Run directory"
  // (SetupRunDirectory's) this option was never listed
  PetscOptionsBegin(comm, nullptr, "Run directory: results of another run", "impactsph");
  PetscCall(OptionsBool(
      "-run_dir_overwrite",
      "Start a new run in a directory that holds the results of another, removing them (without it "
      "such a "
      "directory is refused: continue that run with -restart latest or choose another directory)",
      "ClaimRunDirectory", overwrite, &overwrite, nullptr));
  PetscOptionsEnd();
  if (ListingOnly()) PetscFunctionReturn(0);
  PetscCall(PrepareOutputDir(comm, "-diag_output_dir", dir));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  std::string why, note, found;
  int status = 0;  // 1, 2: the lock; 3: results in the way
  if (rank == 0) {
    status = TakeLock(dir + "/.impactsph.lock", &why, &note);
    if (!status && !restart) {
      for (const auto &f : results)
        if (IsRegularFile(f)) found += (found.empty() ? "" : ", ") + f;
      if (!found.empty() && !overwrite) {
        status = 3;
        why = "the run directory " + dir + " holds the results of another run (" + found +
              "): continue that run with -restart latest, start again with -run_dir_overwrite "
              "(removes them), or choose another "
              "directory (-run_dir, -diag_output_dir)";
        ReleaseLock();
      } else if (!found.empty()) {
        for (const auto &f : results)
          if (IsRegularFile(f)) std::remove(f.c_str());
        note += "# run directory: -run_dir_overwrite: removed the results of the previous run (" +
                found + ")\n";
      }
    }
  }
  PetscCallMPI(MPI_Bcast(&status, 1, MPI_INT, 0, comm));
  if (rank == 0 && !note.empty()) PetscCall(PetscPrintf(PETSC_COMM_SELF, "%s", note.c_str()));
  int len = (int)why.size();
  PetscCallMPI(MPI_Bcast(&len, 1, MPI_INT, 0, comm));
  why.resize(len);
  if (len) PetscCallMPI(MPI_Bcast(&why[0], len, MPI_CHAR, 0, comm));
  PetscCheck(status != 1, comm, PETSC_ERR_FILE_OPEN, "%s", why.c_str());
  PetscCheck(status != 2, comm, PETSC_ERR_ARG_WRONG, "%s", why.c_str());
  PetscCheck(status != 3, comm, PETSC_ERR_ARG_WRONG, "%s", why.c_str());
  PetscFunctionReturn(0);
}

}  // namespace impactsph
