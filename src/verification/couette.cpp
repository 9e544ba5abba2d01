// SPDX-License-Identifier: BSD-2-Clause
// Couette flow (verification.md): fluid between a fixed no-slip plate at y = 0 and a
// no-slip plate at y = L moving at V along x (periodic x), from rest. The top plate's wall
// particles carry the velocity V (the prescribed wall velocity of the Adami extrapolation)
// and are advected with it, so they cross the periodic boundary. Transient solution
// (separation of variables, u(y,0) = 0, u(0) = 0, u(L) = V):
//   u(y,t) = V y / L + sum_{n>=1} 2 V (-1)^n / (n pi) sin(n pi y / L) exp(-n^2 pi^2 nu t / L^2)
#include <cmath>

#include "impactsph/cases/setup.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/verification/cases.hpp"
#include "impactsph/verification/channel.hpp"
#include "impactsph/verification/verify.hpp"

namespace impactsph {

namespace {
Real CouetteSeries(Real V, Real nu, Real L, Real y, Real t) {
  Real u = V * y / L;
  if (t <= 0) return y >= L ? V : 0;
  for (int n = 1; n <= 400; ++n) {
    const Real decay = std::exp(-n * n * M_PI * M_PI * nu * t / (L * L));
    if (decay < 1e-300) break;
    u += 2 * V * (n % 2 ? -1.0 : 1.0) / (n * M_PI) * std::sin(n * M_PI * y / L) * decay;
  }
  return u;
}

// max |u_x - u_exact(y, t)| over the fluid particles and max |u_y|. Collective.
PetscErrorCode ProfileError(Simulation &sim, PetscInt fluid, Real V, Real nu, Real L, Real t,
                            Real *err, Real *vmax) {
  PetscFunctionBeginUser;
  Real g[2];
  PetscCall(ParticleMax(
      sim, 2, [&](PetscInt ph) { return ph == fluid; },
      [&](const Real *x, const Real *u, Real *v) -> PetscErrorCode {
        v[0] = std::fabs(u[0] - CouetteSeries(V, nu, L, x[1], t));
        v[1] = std::fabs(u[1]);
        return 0;
      },
      g));
  *err = g[0];
  *vmax = g[1];
  PetscFunctionReturn(0);
}
}  // namespace

PetscErrorCode RunCouette2D(MPI_Comm comm, RunOutcome *) {
  PetscFunctionBeginUser;
  Simulation sim;
  Real L = 1e-3, V = 1e-3, tol = 0.02, tol_transient = 0.02, t_transient = 0.025;
  PetscInt columns = 8;
  PetscOptionsBegin(comm, nullptr, "Couette flow", "impactsph");
  PetscCall(OptionsReal("-channel_width", "Distance L between the plates [m]", "couette", L, &L,
                        nullptr));
  PetscCall(OptionsInt("-channel_columns", "Periodic length along x in particles [-]", "couette",
                       columns, &columns, nullptr));
  PetscCall(OptionsReal("-couette_velocity", "Velocity V of the top plate along x [m/s]", "couette",
                        V, &V, nullptr));
  PetscCall(OptionsReal("-verify_tolerance",
                        "Tolerance on max|u - u_exact| / V at the final time [-]", "couette", tol,
                        &tol, nullptr));
  PetscCall(OptionsReal("-verify_transient_time",
                        "Time of the transient profile check (0: none) [s]", "couette", t_transient,
                        &t_transient, nullptr));
  PetscCall(OptionsReal("-verify_transient_tolerance",
                        "Tolerance on max|u - u_exact| / V at the transient check [-]", "couette",
                        tol_transient, &tol_transient, nullptr));
  PetscOptionsEnd();
  PetscCall(CheckTolerance(comm, "-verify_tolerance", tol));
  PetscCall(CheckTolerance(comm, "-verify_transient_tolerance", tol_transient));
  PetscCheck(IsFinitePositive(L), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-channel_width must be finite and > 0 m, got %g", (double)L);
  PetscCheck(V != 0 && std::isfinite(V), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-couette_velocity must be finite and != 0 m/s, got %g", (double)V);
  PetscCheck(t_transient >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-verify_transient_time must be >= 0 s, got %g", (double)t_transient);
  PetscInt fluid, wall;
  PetscCall(sim.BeginCase(comm, "couette-2d", 2, L / 20, {{"fluid", &fluid}, {"wall", &wall}}));
  const Real dx = sim.cfg.dx;
  PetscCheck(std::fabs(L / dx - std::round(L / dx)) < 1e-9 * L / dx, comm, PETSC_ERR_ARG_WRONG,
             "-channel_width %g m must be a multiple of -dx %g m", (double)L, (double)dx);
  PetscCheck(sim.materials.Get((int)wall).wall == WallKind::NoSlip, comm, PETSC_ERR_ARG_WRONG,
             "couette-2d needs -wall_wall noslip");
  Channel ch;
  PetscCall(ch.Setup(comm, sim, L, columns));
  const Phase &pf = sim.materials.Get((int)fluid);
  long long nf;
  PetscCall(ch.AddLayer(sim, fluid, 0, L, 0, &nf));
  PetscInt top_begin;
  PetscCall(ch.AddWalls(sim, wall, nf, &top_begin));
  {  // the moving plate: its particles carry V (dudt = 0 for walls keeps it)
    PetscInt n;
    Real *u;
    PetscCall(sim.particles.LocalSize(&n));
    PetscCall(sim.particles.GetField(field::kVelocity, &u));
    for (PetscInt i = top_begin; i < n; ++i) u[2 * i] = V;
    PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
  }
  const Real nu = pf.Nu();
  PetscCheck(nu > 0, comm, PETSC_ERR_ARG_WRONG, "couette-2d needs -fluid_mu > 0");
  // a plate faster than sound leaves the weakly compressible model (c >= 10 |V| is the usual rule;
  // eq. 10 warns below it)
  PetscCheck(std::fabs(V) < pf.c, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-couette_velocity must be below -fluid_c = %g m/s in magnitude, got %g m/s",
             (double)pf.c, (double)V);
  PetscCall(sim.Prepare(0.5, std::fabs(V)));
  PetscCall(AttachOutput(sim));  // -output_*, -checkpoint_* (cases/setup.hpp)

  // Transient check at the first step reaching t_transient (compared at that step's time).
  Real t_tr = -1, err_tr = 0, v_tr = 0;
  if (t_transient > 0)
    sim.integrator.AddPostStepHook([&](Integrator &in) -> PetscErrorCode {
      PetscFunctionBeginUser;
      if (t_tr < 0 && in.Time() >= t_transient) {
        t_tr = in.Time();
        PetscCall(ProfileError(sim, fluid, V, nu, L, t_tr, &err_tr, &v_tr));
      }
      PetscFunctionReturn(0);
    });
  PetscCall(sim.integrator.Solve());
  if (ListingOnly())
    PetscFunctionReturn(0);  // -help: set up for the listing, no step taken, nothing to check
  const Real t = sim.integrator.Time();
  Real err, vmax;
  PetscCall(ProfileError(sim, fluid, V, nu, L, t, &err, &vmax));
  PetscCall(PetscPrintf(comm,
                        "# couette-2d: t = %.4e s, %d steps, dx = %.3e m, V = %.3e m/s, Re = %.3e, "
                        "top plate moved %.3e m, max|v| = %.3e m/s\n",
                        (double)t, (int)sim.integrator.StepNumber(), (double)dx, (double)V,
                        (double)(V * L / nu), (double)(V * t), (double)vmax));
  VerifyReport report(comm, "couette-2d");
  if (t_tr >= 0) {
    PetscCall(PetscPrintf(comm, "# couette-2d: transient check at t = %.4e s (L^2 / nu = %.3e s)\n",
                          (double)t_tr, (double)(L * L / nu)));
    PetscCall(
        report.Check("transient_profile_max_error_over_V", err_tr, 0, tol_transient, std::fabs(V)));
  }
  PetscCall(report.Check("velocity_profile_max_error_over_V", err, 0, tol, std::fabs(V)));
  PetscCall(report.Finish());
  PetscFunctionReturn(0);
}

}  // namespace impactsph
