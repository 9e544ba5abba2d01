// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/io/paths.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <string>

namespace impactsph {

namespace {

// Paths shorter than this open directly: the Open MPI buffer (256 bytes) holds the path plus
// ".locktest." and a rank number of up to 6 digits.
constexpr size_t kDirectOpen = 200;

// mkdir -p; returns 0 or errno.
int MakeDirs(const std::string &dir) {
  std::string part;
  std::stringstream ss(dir);
  std::string item;
  if (!dir.empty() && dir[0] == '/') part = "/";
  while (std::getline(ss, item, '/')) {
    if (item.empty()) continue;
    part += item;
    if (mkdir(part.c_str(), 0777) != 0 && errno != EEXIST) return errno;
    part += '/';
  }
  struct stat st;
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return ENOTDIR;
  return 0;
}

// Creates and removes a probe file in dir; returns 0 or errno.
int ProbeWritable(const std::string &dir) {
  char name[64];
  std::snprintf(name, sizeof name, "/.impactsph-write-probe-%ld", (long)getpid());
  const std::string probe = dir + name;
  const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return errno;
  int status = 0;
  if (write(fd, "x", 1) != 1) status = errno ? errno : EIO;
  if (close(fd) != 0 && !status) status = errno;
  unlink(probe.c_str());
  return status;
}

}  // namespace

bool ListingOnly() {
  PetscBool help = PETSC_FALSE;
  if (PetscOptionsHasHelp(nullptr, &help)) return false;
  return help == PETSC_TRUE;
}

std::string DirName(const std::string &path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string BaseName(const std::string &path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

PetscErrorCode CheckPathLength(MPI_Comm comm, const char *option, const std::string &path) {
  PetscFunctionBeginUser;
  PetscCheck(!path.empty(), comm, PETSC_ERR_ARG_WRONG, "%s must not be empty", option);
  PetscCheck(path.size() + 16 < (size_t)PATH_MAX, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "%s: the path has %zu characters; this system allows at most %d (PATH_MAX, with room "
             "for a temporary suffix): %.80s...",
             option, path.size(), (int)PATH_MAX - 17, path.c_str());
  const std::string base = BaseName(path);
  PetscCheck(base.size() + 16 <= (size_t)NAME_MAX, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "%s: the file name '%.40s...' has %zu characters; at most %d are allowed (NAME_MAX, "
             "with room for a temporary suffix)",
             option, base.c_str(), base.size(), (int)NAME_MAX - 16);
  PetscFunctionReturn(0);
}

PetscErrorCode PrepareOutputDir(MPI_Comm comm, const char *option, const std::string &dir) {
  PetscFunctionBeginUser;
  if (ListingOnly()) PetscFunctionReturn(0);
  PetscCall(CheckPathLength(comm, option, dir + "/x"));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  int status[2] = {0, 0};  // stage (1: create, 2: write), errno
  if (rank == 0) {
    if ((status[1] = MakeDirs(dir)))
      status[0] = 1;
    else if ((status[1] = ProbeWritable(dir)))
      status[0] = 2;
  }
  PetscCallMPI(MPI_Bcast(status, 2, MPI_INT, 0, comm));
  PetscCheck(status[0] != 1, comm, PETSC_ERR_FILE_OPEN, "%s: cannot create the directory %s: %s",
             option, dir.c_str(), std::strerror(status[1]));
  PetscCheck(status[0] != 2, comm, PETSC_ERR_FILE_WRITE,
             "%s: cannot write into the directory %s: %s", option, dir.c_str(),
             std::strerror(status[1]));
  PetscFunctionReturn(0);
}

PetscErrorCode PrepareOutputFile(MPI_Comm comm, const char *option, const std::string &path) {
  PetscFunctionBeginUser;
  PetscCall(CheckPathLength(comm, option, path));
  PetscCheck(path.back() != '/', comm, PETSC_ERR_ARG_WRONG, "%s %s names a directory, not a file",
             option, path.c_str());
  if (ListingOnly()) PetscFunctionReturn(0);
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  int is_dir = 0;
  struct stat st;
  if (rank == 0) is_dir = stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
  PetscCallMPI(MPI_Bcast(&is_dir, 1, MPI_INT, 0, comm));
  PetscCheck(!is_dir, comm, PETSC_ERR_ARG_WRONG, "%s %s is a directory, not a file", option,
             path.c_str());
  PetscCall(PrepareOutputDir(comm, option, DirName(path)));
  PetscCall(ClaimOutputFile(comm, option, path));
  PetscFunctionReturn(0);
}

namespace {
// Output files claimed so far by this process (rank 0 keeps the list): canonical path -> option.
std::map<std::string, std::string> &Claims() {
  static std::map<std::string, std::string> claims;
  return claims;
}
}  // namespace

PetscErrorCode ClaimOutputFile(MPI_Comm comm, const char *option, const std::string &path) {
  PetscFunctionBeginUser;
  if (ListingOnly()) PetscFunctionReturn(0);
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  int status = 0;  // 1: not a regular file, 2: claimed by another option
  char other[256] = "";
  if (rank == 0) {
    struct stat st;
    if (stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) status = 1;
    char dir[PATH_MAX];
    const std::string canonical =
        (realpath(DirName(path).c_str(), dir) ? std::string(dir) : DirName(path)) + "/" +
        BaseName(path);
    auto it = Claims().find(canonical);
    if (!status && it != Claims().end() && it->second != option) {
      status = 2;
      std::snprintf(other, sizeof other, "%s", it->second.c_str());
    }
    if (!status) Claims()[canonical] = option;
  }
  PetscCallMPI(MPI_Bcast(&status, 1, MPI_INT, 0, comm));
  PetscCallMPI(MPI_Bcast(other, (int)sizeof other, MPI_CHAR, 0, comm));
  PetscCheck(status != 1, comm, PETSC_ERR_ARG_WRONG,
             "%s %s exists and is not a regular file (a device, pipe, socket or directory): an "
             "output is written to a temporary "
             "file and renamed over its name, which would replace it; name a regular file",
             option, path.c_str());
  PetscCheck(status != 2, comm, PETSC_ERR_ARG_WRONG,
             "%s %s is also the output file of %s: one would overwrite the other; give them "
             "different names",
             option, path.c_str(), other);
  PetscFunctionReturn(0);
}

PetscErrorCode OpenHDF5(MPI_Comm comm, const std::string &path, PetscFileMode mode,
                        PetscViewer *viewer) {
  PetscFunctionBeginUser;
  if (path.size() < kDirectOpen) {
    PetscCall(PetscViewerHDF5Open(comm, path.c_str(), mode, viewer));
    PetscFunctionReturn(0);
  }
  const std::string dir = DirName(path), base = BaseName(path);
  const int cwd = open(".", O_RDONLY | O_DIRECTORY);
  int err = cwd < 0 ? errno : 0;
  if (!err && chdir(dir.c_str()) != 0) err = errno;
  int any = err;
  PetscCallMPI(MPI_Allreduce(&err, &any, 1, MPI_INT, MPI_MAX, comm));
  if (any) {
    if (!err && cwd >= 0 && fchdir(cwd) != 0) err = errno;
    if (cwd >= 0) close(cwd);
    SETERRQ(comm, PETSC_ERR_FILE_OPEN, "cannot enter the directory of %s to open it: %s",
            path.c_str(), std::strerror(any));
  }
  const PetscErrorCode ierr = PetscViewerHDF5Open(comm, base.c_str(), mode, viewer);
  const int back = fchdir(cwd) == 0 ? 0 : errno;
  close(cwd);
  PetscCall(ierr);
  PetscCheck(!back, PETSC_COMM_SELF, PETSC_ERR_SYS,
             "cannot return to the working directory after opening %s: %s", path.c_str(),
             std::strerror(back));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
