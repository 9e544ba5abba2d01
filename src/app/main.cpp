// impactsph: multiphase SPH of a molten sand particle (or droplet) impacting a wall.
// Every parameter is a PETSc option; run with -help for the list.
#include <petscsys.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "impactsph/cases/registry.hpp"
#include "impactsph/core/log.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/io/run_dir.hpp"
#include "impactsph/io/run_identity.hpp"

static const char help[] =
    "impactsph: multiphase weakly compressible SPH (Chaussonnet et al. 2020) on PETSc DMSwarm.\n"
    "Run a case with -case NAME (see -help for the list), usually from an options file:\n"
    "  mpiexec -n 2 impactsph -options_file examples/sand-reference.opts\n"
    "-help lists each option as the case reads it: the case is set up, no step is taken and no file is\n"
    "written, e.g. impactsph -options_file examples/sand-reference.opts -help -ts_max_steps 0\n";

// PETSc follows -options_file inside options files without a depth limit: a file that
// includes itself (or a cycle of files) overflows the stack before any message. Followed here
// first, before PetscInitialize; a missing file is left to PETSc's own error.
static bool OptionsFileCycle(const std::string &file, std::vector<std::string> &chain, std::string *why) {
  for (const auto &f : chain)
    if (f == file) {
      *why = "-options_file " + file + " includes itself (through " + std::to_string(chain.size()) + " file(s))";
      return true;
    }
  if (chain.size() >= 32) {
    *why = "-options_file nested more than 32 deep at " + file;
    return true;
  }
  std::ifstream in(file);
  if (!in) return false;
  chain.push_back(file);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::string w, next;
    while (words >> w)
      if (w == "-options_file" && words >> next && OptionsFileCycle(next, chain, why)) return true;
  }
  chain.pop_back();
  return false;
}

// The message on stderr of the rank that caught the exception, then MPI_Abort: the other
// ranks may be waiting in a collective call and cannot be told otherwise.
[[noreturn]] static void ExceptionExit(const std::string &what) {
  PetscMPIInt rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  std::fprintf(stderr, "[%d] impactsph: %s\n", (int)rank, what.c_str());
  std::fflush(stderr);
  MPI_Abort(PETSC_COMM_WORLD, 1);
  std::exit(1);
}

int main(int argc, char **argv) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "-options_file") {
      std::vector<std::string> chain;
      std::string why;
      if (OptionsFileCycle(argv[i + 1], chain, &why)) {
        std::fprintf(stderr, "impactsph: %s\n", why.c_str());
        return 1;
      }
    }
  PetscCall(PetscInitialize(&argc, &argv, nullptr, help));
  PetscCall(impactsph::RegisterLogEvents());
  const auto &cases = impactsph::Cases();
  std::string list, help_text = "Case to run:";
  for (const auto &c : cases) {
    list += (list.empty() ? "" : ", ") + std::string(c.name);
    help_text += std::string(" ") + c.name + " (" + c.help + ");";
  }
  char name[64] = "operator-demo";
  PetscOptionsBegin(PETSC_COMM_WORLD, nullptr, "impactsph", "impactsph");
  PetscCall(OptionsString("-case", help_text.c_str(), "impactsph", name, name, sizeof name, nullptr));
  PetscOptionsEnd();
  const impactsph::CaseEntry *which = nullptr;
  for (const auto &c : cases)
    if (name == std::string(c.name)) which = &c;
  PetscCheck(which, PETSC_COMM_WORLD, PETSC_ERR_ARG_UNKNOWN_TYPE, "unknown -case %s; allowed: %s", name, list.c_str());
  impactsph::SetRunCase(which->name);
  PetscCall(impactsph::SetupRunDirectory(PETSC_COMM_WORLD));
  // A C++ exception (memory exhausted, a size beyond any container) ends the run with a
  // message and a non-zero exit on every rank instead of std::terminate.
  try {
    PetscCall(which->run(PETSC_COMM_WORLD));
  } catch (const std::bad_alloc &) {
    ExceptionExit("out of memory: an allocation failed (std::bad_alloc); the case's particle count or a size set by an option "
                  "(-impact_resolution, the domain, a diagnostic's bins) exceeds this machine's memory");
  } catch (const std::length_error &e) {
    ExceptionExit(std::string("a size set by an option exceeds what a container can hold (std::length_error: ") + e.what() + ")");
  } catch (const std::exception &e) {
    ExceptionExit(std::string("internal error: uncaught C++ exception: ") + e.what());
  }
  PetscCall(impactsph::CheckUnusedOptions(PETSC_COMM_WORLD));  // the cases without checkpoints (the impact case checks before its first step)
  PetscCall(PetscFinalize());
  return 0;
}
