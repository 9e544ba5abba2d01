// SPDX-License-Identifier: BSD-2-Clause
// inclined-droplet: the case package's own program (not in the application's table of cases):
// PETSc, the engine's run set-up (-help listing, -run_dir, unused options), then the case.
//   mpiexec -n 2 inclined-droplet -options_file tests/case_package/inclined-droplet.opts
#include <petscsys.h>

#include "impactsph/core/help.hpp"
#include "impactsph/core/log.hpp"
#include "impactsph/io/run_dir.hpp"
#include "impactsph/time/stop_request.hpp"
#include "inclined_droplet.hpp"

static const char help[] =
    "inclined-droplet: a 2D viscous droplet falling onto an inclined no-slip plate and sliding "
    "down,\n"
    "a case package over libimpactsph (tests/case_package). Its options start with -incline_;\n"
    "the engine's (-phases liquid,plate, -liquid_mu, -dx, ...) come from an options file:\n"
    "  inclined-droplet -options_file tests/case_package/inclined-droplet.opts\n";

int main(int argc, char **argv) {
  impactsph::BeginHelpListing(argc, argv);  // -help: this program's groups first
  PetscCall(PetscInitialize(&argc, &argv, nullptr, help));
  PetscCall(impactsph::RegisterLogEvents());
  PetscCall(impactsph::SetupRunDirectory(PETSC_COMM_WORLD));  // under -help: no step is taken
  impactsph::InstallStopSignals();
  impactsph::RunOutcome outcome;
  PetscCall(incline::RunInclinedDroplet(PETSC_COMM_WORLD, &outcome));
  PetscCall(impactsph::CheckUnusedOptions(PETSC_COMM_WORLD));  // a misspelt option is reported
  impactsph::FinishHelpListing();
  PetscCall(PetscFinalize());
  return outcome.stopped ? impactsph::kExitStopped : 0;
}
