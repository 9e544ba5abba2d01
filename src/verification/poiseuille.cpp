// SPDX-License-Identifier: BSD-2-Clause
// Poiseuille flow (verification.md): body force F along x between no-slip plates
// y = 0 and y = L, from rest, compared with the transient series solution.
#include <cmath>

#include "impactsph/cases/setup.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/verification/cases.hpp"
#include "impactsph/verification/channel.hpp"
#include "impactsph/verification/verify.hpp"

namespace impactsph {

namespace {
Real PoiseuilleSeries(Real F, Real nu, Real L, Real y, Real t) {
  Real u = F / (2 * nu) * y * (L - y);
  for (int n = 0; n < 200; ++n) {
    const Real k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * M_PI * M_PI * M_PI * k * k * k) * std::sin(k * M_PI * y / L) *
         std::exp(-k * k * M_PI * M_PI * nu * t / (L * L));
  }
  return u;
}
}  // namespace

PetscErrorCode RunPoiseuille2D(MPI_Comm comm, RunOutcome *) {
  PetscFunctionBeginUser;
  Simulation sim;
  Real L = 1e-3, tol = 0.02;
  PetscInt columns = 8;
  PetscOptionsBegin(comm, nullptr, "Poiseuille flow", "impactsph");
  PetscCall(OptionsReal("-channel_width", "Distance L between the plates [m]", "poiseuille", L, &L,
                        nullptr));
  PetscCall(OptionsInt("-channel_columns", "Periodic length along x in particles [-]", "poiseuille",
                       columns, &columns, nullptr));
  PetscCall(OptionsReal("-verify_tolerance", "Tolerance on max|u - u_exact| / u_max [-]",
                        "poiseuille", tol, &tol, nullptr));
  PetscOptionsEnd();
  PetscCall(CheckTolerance(comm, "-verify_tolerance", tol));
  PetscCheck(IsFinitePositive(L), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-channel_width must be finite and > 0 m, got %g", (double)L);
  PetscInt fluid, wall;
  PetscCall(sim.BeginCase(comm, "poiseuille-2d", 2, L / 20, {{"fluid", &fluid}, {"wall", &wall}}));
  const Real dx = sim.cfg.dx;
  Channel ch;
  PetscCall(ch.Setup(comm, sim, L, columns));
  const Phase &pf = sim.materials.Get((int)fluid);
  long long nf;
  PetscCall(ch.AddLayer(sim, fluid, 0, L, 0, &nf));
  PetscCall(ch.AddWalls(sim, wall, nf, nullptr));
  const Real F = sim.materials.Gravity()[0], nu = pf.Nu();
  PetscCheck(F != 0 && nu > 0, comm, PETSC_ERR_ARG_WRONG,
             "poiseuille-2d needs -gravity F,0 with F != 0 and -fluid_mu > 0");
  const Real umax = F * L * L / (8 * nu);
  PetscCall(sim.Prepare(0.5, std::fabs(umax)));
  PetscCall(AttachOutput(sim));  // -output_*, -checkpoint_* (cases/setup.hpp)
  PetscCall(sim.integrator.Solve());
  if (ListingOnly())
    PetscFunctionReturn(0);  // -help: set up for the listing, no step taken, nothing to check
  const Real t = sim.integrator.Time();
  // Compare the fluid velocity profile with the series solution at the final time.
  Real g[4];  // max |u - u_exact|, max u, max u_exact, max |v|
  PetscCall(ParticleMax(
      sim, 4, [&](PetscInt ph) { return ph == fluid; },
      [&](const Real *x, const Real *u, Real *v) -> PetscErrorCode {
        const Real ue = PoiseuilleSeries(F, nu, L, x[1], t);
        v[0] = std::fabs(u[0] - ue);
        v[1] = u[0];
        v[2] = ue;
        v[3] = std::fabs(u[1]);
        return 0;
      },
      g));
  const Real gerr = g[0], gumeas = g[1], guex = g[2], gvmax = g[3];
  PetscCall(PetscPrintf(comm,
                        "# poiseuille-2d: t = %.4e s, %d steps, dx = %.3e m, max|v| = %.3e m/s\n",
                        (double)t, (int)sim.integrator.StepNumber(), (double)dx, (double)gvmax));
  VerifyReport report(comm, "poiseuille-2d");
  PetscCall(report.Check("velocity_profile_max_error", guex + gerr, guex, tol, umax));
  PetscCall(report.Check("centreline_velocity", gumeas, guex, tol));
  PetscCall(report.Finish());
  PetscFunctionReturn(0);
}

}  // namespace impactsph
