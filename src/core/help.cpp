// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/core/help.hpp"

#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace impactsph {

namespace {

std::set<std::string> &ApplicationOptions() {
  static std::set<std::string> names;
  return names;
}

std::string g_held;  // the help output PETSc printed so far (rank 0)
bool g_holding = false, g_short = false;
PetscErrorCode (*g_vfprintf)(FILE *, const char[], va_list) = nullptr;

// Every PETSc print to stdout (help and the case's own lines) goes through PetscVFPrintf; the
// type lists (-sf_type, -dm_vec_type, ...) bypass PetscHelpPrintf, so it is held here. Other
// ranks print nothing to stdout; stderr (errors) passes.
PetscErrorCode HoldStdout(FILE *fd, const char format[], va_list ap) {
  if (fd != stdout) return g_vfprintf(fd, format, ap);
  va_list copy;
  va_copy(copy, ap);
  const int n = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  if (n > 0) {
    std::vector<char> buf((size_t)n + 1);
    std::vsnprintf(buf.data(), buf.size(), format, ap);
    g_held.append(buf.data(), (size_t)n);
  }
  return 0;
}

const char *const kRule = "----------------------------------------\n";

// The held text as blocks: the text before the first rule, then one block per rule.
std::vector<std::string> Blocks(const std::string &text) {
  std::vector<std::string> out;
  size_t at = 0;
  const size_t len = std::strlen(kRule);
  while (true) {
    const size_t next = text.find(kRule, at == 0 ? 0 : at + len);
    if (next == std::string::npos) {
      out.push_back(text.substr(at));
      break;
    }
    out.push_back(text.substr(at, next - at));
    at = next;
  }
  return out;
}

// A block is the application's when one of its lines starts with an option the application reads.
bool ApplicationBlock(const std::string &block) {
  std::istringstream in(block);
  std::string line;
  while (std::getline(in, line)) {
    size_t i = line.find_first_not_of(' ');
    if (i == std::string::npos || i == 0 || line[i] != '-') continue;
    size_t j = i + 1;
    while (j < line.size() && (std::isalnum((unsigned char)line[j]) || line[j] == '_')) ++j;
    if (ApplicationOptions().count(line.substr(i, j - i))) return true;
  }
  return false;
}

void FlushAtExit() { FinishHelpListing(); }

}  // namespace

void NoteApplicationOption(const char *prefix, const char *name) {
  if (!g_holding || !name || name[0] != '-') return;
  ApplicationOptions().insert(prefix && prefix[0] ? std::string("-") + prefix + (name + 1)
                                                  : std::string(name));
}

bool BeginHelpListing(int &argc, char **argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a != "-help" && a != "--help") continue;
    const std::string v = i + 1 < argc ? argv[i + 1] : "";
    if (v == "intro") return false;  // PETSc prints the introduction and exits
    for (const char *e :
         {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK", "SLURM_PROCID"}) {  // rank 0 alone lists
      const char *r = std::getenv(e);
      if (r && std::string(r) != "0") return false;
    }
    g_short = v == "impactsph";
    if (g_short) {  // PETSc reads -help's value as a switch: the word is the application's, not
                    // PETSc's
      for (int j = i + 1; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      argv[argc] = nullptr;
    }
    g_holding = true;
    g_vfprintf = PetscVFPrintf;
    PetscVFPrintf = HoldStdout;
    std::atexit(FlushAtExit);
    return true;
  }
  return false;
}

// A group as listed: its title and its options' lines (indented); what the case printed while
// it was being set up for the listing (its report, its "# ..." lines) is left out.
std::string OptionLines(const std::string &block) {
  std::istringstream in(block);
  std::string line, out;
  bool first = true;
  while (std::getline(in, line)) {
    const bool rule = line + "\n" == kRule;
    if (rule || (first && !line.empty() && line.back() == ':') || (!line.empty() && line[0] == ' '))
      out += line + "\n";
    if (!rule) first = false;
  }
  return out;
}

void FinishHelpListing() {
  if (!g_holding) return;
  g_holding = false;
  if (g_vfprintf) PetscVFPrintf = g_vfprintf;
  int initialized = 0, finalized = 0, rank = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (initialized && !finalized) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const std::vector<std::string> blocks = Blocks(g_held);
  g_held.clear();
  if (rank != 0 || blocks.empty()) return;
  std::string app, petsc;
  for (size_t k = 1; k < blocks.size(); ++k) {
    const bool version = k == 1;  // PETSc's version and addresses: not an option group
    if (version)
      petsc += blocks[k];
    else if (ApplicationBlock(blocks[k]))
      app += OptionLines(blocks[k]);
    else
      petsc += OptionLines(blocks[k]);
  }
  std::fputs(blocks[0].c_str(), stdout);  // the application's introduction
  std::fputs(kRule, stdout);
  std::fputs("impactsph's options, in the order the case reads them:\n", stdout);
  std::fputs(app.c_str(), stdout);
  std::fputs(kRule, stdout);
  if (g_short) {
    std::fputs("PETSc's own options are left out (-help alone lists them after these).\n", stdout);
  } else {
    std::fputs(
        "PETSc's own options (its version, the generic ones, then those of the objects this case "
        "configures):\n",
        stdout);
    std::fputs(petsc.c_str(), stdout);
  }
  std::fflush(stdout);
}

}  // namespace impactsph
