// SPDX-License-Identifier: BSD-2-Clause
// impactsph: multiphase SPH of a molten sand particle (or droplet) impacting a wall.
// Every parameter is a PETSc option; run with -help for the list.
#include <petscsys.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <map>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cases.hpp"
#include "impactsph/core/help.hpp"
#include "impactsph/core/log.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/core/version.hpp"
#include "impactsph/io/run_dir.hpp"
#include "impactsph/io/run_identity.hpp"
#include "impactsph/time/stop_request.hpp"

static const char help[] =
    "impactsph: multiphase weakly compressible SPH (Chaussonnet et al. 2020) on PETSc DMSwarm.\n"
    "impactsph -version prints impactsph's and PETSc's versions and exits.\n"
    "Run a case with -case NAME (see -help for the list), usually from an options file:\n"
    "  mpiexec -n 2 impactsph -options_file examples/sand-reference.opts\n"
    "-help lists impactsph's options first, in the order the case reads them, then PETSc's; -help "
    "impactsph\n"
    "lists impactsph's only. The case is set up to list them: no step is taken, nothing is "
    "written, e.g.\n"
    "  impactsph -options_file examples/sand-reference.opts -help impactsph\n";

// PETSc follows -options_file inside options files without a depth limit: a file that
// includes itself (or a cycle of files) overflows the stack before any message. Followed here
// first, before PetscInitialize; a missing file is left to PETSc's own error.
static bool OptionsFileCycle(const std::string &file, std::vector<std::string> &chain,
                             std::string *why) {
  for (const auto &f : chain)
    if (f == file) {
      *why = "-options_file " + file + " includes itself (through " + std::to_string(chain.size()) +
             " file(s))";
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

// Options given twice with different values within one source (the command line, or one
// options file) are almost always a mistake: PETSc keeps the last without a word. A later
// file or the command line overriding an earlier file is the usual layering and is not
// reported. Returns one warning line per repetition.
static std::string Tokens(const std::string &line) { return line.substr(0, line.find('#')); }
static bool IsOptionName(const std::string &w) {
  return w.size() > 1 && w[0] == '-' && !std::isdigit((unsigned char)w[1]) && w[1] != '.' &&
         w[1] != '-';
}
static void RepeatedIn(const std::vector<std::string> &words, const std::string &source,
                       std::string *warnings) {
  std::map<std::string, std::string> seen;
  for (size_t i = 0; i < words.size(); ++i) {
    if (!IsOptionName(words[i]) || words[i] == "-options_file") continue;
    std::string name = words[i],
                value = i + 1 < words.size() && !IsOptionName(words[i + 1]) ? words[i + 1] : "";
    for (auto &c : name) c = (char)std::tolower((unsigned char)c);
    auto it = seen.find(name);
    if (it != seen.end() && it->second != value)
      *warnings += "# WARNING: option " + words[i] + " is given twice " + source +
                   " with different values (" + it->second + ", then " + value +
                   "): the last one is used\n";
    seen[name] = value;
  }
}
static void RepeatedOptions(int argc, char **argv, std::string *warnings) {
  std::vector<std::string> args(argv + 1, argv + argc), files;
  RepeatedIn(args, "on the command line", warnings);
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "-options_file") files.push_back(args[i + 1]);
  for (size_t k = 0; k < files.size() && k < 64;
       ++k) {  // nested files too (cycles are refused before)
    std::ifstream in(files[k]);
    std::vector<std::string> words;
    std::string line, w;
    while (std::getline(in, line)) {
      std::istringstream ws(Tokens(line));
      while (ws >> w) words.push_back(w);
    }
    RepeatedIn(words, "in " + files[k], warnings);
    for (size_t i = 0; i + 1 < words.size(); ++i)
      if (words[i] == "-options_file") files.push_back(words[i + 1]);
  }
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

// -version: impactsph's version (project version + git describe at build time, as summary.json
// and the checkpoints record it), then PETSc's, and exit 0 without PetscInitialize (which would
// print only PETSc's banner and go on to run the case). One line pair per process: under
// mpiexec only the first rank prints.
static bool VersionRequested(int argc, char **argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "-version") return true;
  return false;
}
static int PrintVersion() {
  for (const char *v : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK", "SLURM_PROCID"}) {
    const char *r = std::getenv(v);
    if (r && std::string(r) != "0") return 0;
  }
  char petsc[256] = "";
  if (PetscGetVersion(petsc, sizeof petsc) != 0)
    std::snprintf(petsc, sizeof petsc, "PETSc (version unknown)");
  std::printf("impactsph %s\n%s\n", impactsph::CodeVersion(), petsc);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

int main(int argc, char **argv) {
  if (VersionRequested(argc, argv)) return PrintVersion();
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "-options_file") {
      std::vector<std::string> chain;
      std::string why;
      if (OptionsFileCycle(argv[i + 1], chain, &why)) {
        std::fprintf(stderr, "impactsph: %s\n", why.c_str());
        return 1;
      }
    }
  std::string repeated;
  RepeatedOptions(argc, argv, &repeated);
  impactsph::BeginHelpListing(argc, argv);  // -help: the application's groups first (core/help.hpp)
  PetscCall(PetscInitialize(&argc, &argv, nullptr, help));
  if (!repeated.empty()) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s", repeated.c_str()));
  PetscCall(impactsph::RegisterLogEvents());
  const auto &cases = impactsph::Cases();
  std::string list, help_text = "Case to run:";
  for (const auto &c : cases) {
    list += (list.empty() ? "" : ", ") + std::string(c.name);
    help_text += std::string(" ") + c.name + " (" + c.help + ");";
  }
  char name[64] = "operator-demo";
  PetscOptionsBegin(PETSC_COMM_WORLD, nullptr, "impactsph", "impactsph");
  PetscCall(
      OptionsString("-case", help_text.c_str(), "impactsph", name, name, sizeof name, nullptr));
  PetscOptionsEnd();
  const impactsph::CaseEntry *which = nullptr;
  for (const auto &c : cases)
    if (name == std::string(c.name)) which = &c;
  PetscCheck(which, PETSC_COMM_WORLD, PETSC_ERR_ARG_UNKNOWN_TYPE, "unknown -case %s; allowed: %s",
             name, list.c_str());
  impactsph::SetRunCase(which->name);
  PetscCall(impactsph::SetupRunDirectory(PETSC_COMM_WORLD));
  // A C++ exception (memory exhausted, a size beyond any container) ends the run with a
  // message and a non-zero exit on every rank instead of std::terminate.
  impactsph::InstallStopSignals();  // after PetscInitialize, whose handlers these replace
  impactsph::RunOutcome outcome;
  try {
    const PetscErrorCode ierr = which->run(PETSC_COMM_WORLD, &outcome);
    impactsph::ReleaseRunDirectory();  // before an error return, which the launcher may follow by
                                       // killing the ranks
    PetscCall(ierr);
  } catch (const std::bad_alloc &) {
    ExceptionExit(
        "out of memory: an allocation failed (std::bad_alloc); the case's particle count or a size "
        "set by an option "
        "(-impact_resolution, the domain, a diagnostic's bins) exceeds this machine's memory");
  } catch (const std::length_error &e) {
    ExceptionExit(
        std::string(
            "a size set by an option exceeds what a container can hold (std::length_error: ") +
        e.what() + ")");
  } catch (const std::exception &e) {
    ExceptionExit(std::string("internal error: uncaught C++ exception: ") + e.what());
  }
  PetscCall(impactsph::CheckUnusedOptions(
      PETSC_COMM_WORLD));  // the cases without checkpoints (the impact case checks before its first
                           // step)
  impactsph::FinishHelpListing();
  PetscCall(PetscFinalize());
  return outcome.stopped ? impactsph::kExitStopped
                         : 0;  // stopped before the end: outputs written, resumable
}
