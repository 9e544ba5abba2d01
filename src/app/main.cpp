// impactsph: multiphase SPH of a molten sand particle (or droplet) impacting a wall.
// Every parameter is a PETSc option; run with -help for the list.
#include <petscsys.h>

#include <string>

#include "impactsph/cases/registry.hpp"
#include "impactsph/core/log.hpp"

static const char help[] =
    "impactsph: multiphase weakly compressible SPH (Chaussonnet et al. 2020) on PETSc DMSwarm.\n"
    "Run a case with -case NAME (see -help for the list), usually from an options file:\n"
    "  mpiexec -n 2 impactsph -options_file examples/sand-reference.opts\n"
    "-help prints each option as the case reads it; add -ts_max_steps 0 to list a case's options\n"
    "without running it, e.g. impactsph -options_file examples/sand-reference.opts -help -ts_max_steps 0\n";

int main(int argc, char **argv) {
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
  PetscCall(PetscOptionsString("-case", help_text.c_str(), "impactsph", name, name, sizeof name, nullptr));
  PetscOptionsEnd();
  const impactsph::CaseEntry *which = nullptr;
  for (const auto &c : cases)
    if (name == std::string(c.name)) which = &c;
  PetscCheck(which, PETSC_COMM_WORLD, PETSC_ERR_ARG_UNKNOWN_TYPE, "unknown -case %s; allowed: %s", name, list.c_str());
  PetscCall(which->run(PETSC_COMM_WORLD));
  PetscCall(PetscFinalize());
  return 0;
}
