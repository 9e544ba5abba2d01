// SPDX-License-Identifier: BSD-2-Clause
// Decomposition independence of the whole scheme: the periodic two-phase box (rho ratio 10,
// random velocities, with surface tension) run for 100 steps on 2 ranks (process grids 2x1
// and 1x2) and on PETSC_COMM_SELF on rank 0 gives bitwise identical particles (positions,
// velocities, final time), compared by id with memcmp. It holds because every sum runs in
// the (global cell, id) order of the cell list and the only reduction on the path of the
// state is the MPI_MINLOC of the time step (10), which is exact.
#include <petscsys.h>

#include <cstring>

#include "check.hpp"
#include "periodic_box.hpp"

using namespace impactsph;
using impactsph_test::CheckTrue;

namespace {

struct Result {
  impactsph_test::State s;
  Real t = 0;
  PetscInt steps = 0;
  double seconds = 0;
};

PetscErrorCode Run(MPI_Comm comm, const int grid[3], Real sigma, int steps, Result *r) {
  PetscFunctionBeginUser;
  char value[16];
  std::snprintf(value, sizeof value, "%d", steps);
  PetscCall(PetscOptionsSetValue(nullptr, "-ts_max_steps", value));
  impactsph_test::BoxProblem b = impactsph_test::TwoPhaseBox(sigma);
  b.proc_grid = grid;
  Simulation sim;
  PetscCall(impactsph_test::SetupBox(comm, b, &sim, 1e9));
  PetscCall(PetscOptionsClearValue(nullptr, "-ts_max_steps"));
  PetscLogDouble t0, t1;
  PetscCall(PetscTime(&t0));
  PetscCall(sim.integrator.Solve());
  PetscCall(PetscTime(&t1));
  r->seconds = t1 - t0;
  r->t = sim.integrator.Time();
  r->steps = sim.integrator.StepNumber();
  PetscCall(impactsph_test::GatherState(sim.particles, &r->s));
  const int none[3] = {0, 0, 0};
  PetscCall(impactsph_test::SetProcessGrid(2, none));
  PetscFunctionReturn(0);
}

// Number of particles whose position or velocity differs in any bit, and the largest difference.
void Compare(const Result &a, const Result &b, const char *label) {
  const int dim = a.s.dim;
  char what[200];
  const bool same_ids = a.s.id == b.s.id;
  std::snprintf(what, sizeof what, "%s: same particle ids (%d)", label, (int)a.s.id.size());
  CheckTrue(what, same_ids);
  if (!same_ids) return;
  int differ = 0;
  double maxdx = 0, maxdu = 0;
  for (size_t k = 0; k < a.s.id.size(); ++k) {
    const Real *xa = &a.s.x[dim * k], *xb = &b.s.x[dim * k], *ua = &a.s.u[dim * k],
               *ub = &b.s.u[dim * k];
    if (std::memcmp(xa, xb, dim * sizeof(Real)) || std::memcmp(ua, ub, dim * sizeof(Real)))
      ++differ;
    for (int d = 0; d < dim; ++d) {
      maxdx = std::max(maxdx, (double)std::fabs(xa[d] - xb[d]));
      maxdu = std::max(maxdu, (double)std::fabs(ua[d] - ub[d]));
    }
  }
  PetscPrintf(PETSC_COMM_SELF,
              "# %s: %d particles differ in any bit; max |dx| = %.3e m, max |du| = %.3e m/s; t = "
              "%.17g / %.17g s\n",
              label, differ, maxdx, maxdu, (double)a.t, (double)b.t);
  std::snprintf(what, sizeof what, "%s: positions and velocities bitwise identical", label);
  CheckTrue(what, differ == 0);
  std::snprintf(what, sizeof what, "%s: same step count and final time bitwise", label);
  CheckTrue(what, a.steps == b.steps && std::memcmp(&a.t, &b.t, sizeof(Real)) == 0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscMPIInt size, rank;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  const int steps = 100;
  const Real sigma = 1.0;
  const int gx[3] = {size, 1, 1}, gy[3] = {1, size, 1}, g1[3] = {1, 1, 1};
  Result rx, ry, r1;
  PetscCall(Run(PETSC_COMM_WORLD, gx, sigma, steps, &rx));
  PetscCall(Run(PETSC_COMM_WORLD, gy, sigma, steps, &ry));
  if (rank == 0) {
    PetscCall(Run(PETSC_COMM_SELF, g1, sigma, steps, &r1));
    PetscCall(PetscPrintf(PETSC_COMM_SELF,
                          "# %d steps: %d ranks %dx1 %.2f s, %d ranks 1x%d %.2f s, 1 rank %.2f s\n",
                          steps, size, size, rx.seconds, size, size, ry.seconds, r1.seconds));
    CheckTrue("the runs took the requested steps",
              rx.steps == steps && ry.steps == steps && r1.steps == steps);
    char label[64];
    std::snprintf(label, sizeof label, "%d ranks (%dx1) vs 1 rank", size, size);
    Compare(rx, r1, label);
    std::snprintf(label, sizeof label, "%d ranks (1x%d) vs 1 rank", size, size);
    Compare(ry, r1, label);
    // The state evolved: a comparison of unchanged initial data would prove nothing.
    double change = 0;
    for (size_t k = 0; k < r1.s.id.size(); ++k)
      for (int d = 0; d < 2; ++d)
        change = std::max(change, std::fabs(r1.s.u[2 * k + d] - impactsph_test::Symmetric(
                                                                    (std::uint64_t)r1.s.id[k], d)));
    PetscCall(PetscPrintf(PETSC_COMM_SELF,
                          "# max |u(t) - u(0)| = %.3f m/s (U = 1 m/s), t = %.4e s\n", change,
                          (double)r1.t));
    CheckTrue("the velocities changed by > 0.1 m/s", change > 0.1);
  }
  const int rc = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return rc;
}
