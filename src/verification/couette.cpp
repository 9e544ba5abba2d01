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
struct CouetteOptions {
  Real L = 1e-3, V = 1e-3, tol = 0.02, tol_transient = 0.02,
       t_transient = 0.025;  // [m], [m/s], [-], [-], [s]
  PetscInt columns = 8;      // -channel_columns [particles]
};

PetscErrorCode ReadCouetteOptions(MPI_Comm comm, CouetteOptions *o) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Couette flow", "impactsph");
  PetscCall(OptionsReal("-channel_width", "Distance L between the plates [m]", "couette", o->L,
                        &o->L, nullptr));
  PetscCall(OptionsInt("-channel_columns", "Periodic length along x in particles [-]", "couette",
                       o->columns, &o->columns, nullptr));
  PetscCall(OptionsReal("-couette_velocity", "Velocity V of the top plate along x [m/s]", "couette",
                        o->V, &o->V, nullptr));
  PetscCall(OptionsReal("-verify_tolerance",
                        "Tolerance on max|u - u_exact| / V at the final time [-]", "couette",
                        o->tol, &o->tol, nullptr));
  PetscCall(OptionsReal("-verify_transient_time",
                        "Time of the transient profile check (0: none) [s]", "couette",
                        o->t_transient, &o->t_transient, nullptr));
  PetscCall(OptionsReal("-verify_transient_tolerance",
                        "Tolerance on max|u - u_exact| / V at the transient check [-]", "couette",
                        o->tol_transient, &o->tol_transient, nullptr));
  PetscOptionsEnd();
  PetscCall(CheckTolerance(comm, "-verify_tolerance", o->tol));
  PetscCall(CheckTolerance(comm, "-verify_transient_tolerance", o->tol_transient));
  PetscCheck(IsFinitePositive(o->L), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-channel_width must be finite and > 0 m, got %g", (double)o->L);
  PetscCheck(o->V != 0 && std::isfinite(o->V), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-couette_velocity must be finite and != 0 m/s, got %g", (double)o->V);
  PetscCheck(o->t_transient >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-verify_transient_time must be >= 0 s, got %g", (double)o->t_transient);
  PetscFunctionReturn(0);
}

// The moving plate: the wall particles from top_begin on carry V along x (dudt = 0 for walls
// keeps it).
PetscErrorCode SetPlateVelocity(Simulation &sim, PetscInt top_begin, Real V) {
  PetscFunctionBeginUser;
  PetscInt n;
  Real *u;
  PetscCall(sim.particles.LocalSize(&n));
  PetscCall(sim.particles.GetField(field::kVelocity, &u));
  for (PetscInt i = top_begin; i < n; ++i) u[2 * i] = V;
  PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
  PetscFunctionReturn(0);
}

// The channel of fluid between the fixed and the moving plate; fluid its phase, nu its
// kinematic viscosity. Collective.
PetscErrorCode SetupCouette(MPI_Comm comm, const CouetteOptions &o, Simulation &sim,
                            PetscInt *fluid, Real *nu) {
  PetscFunctionBeginUser;
  const Real L = o.L, V = o.V;
  PetscInt wall;
  PetscCall(sim.BeginCase(comm, "couette-2d", 2, L / 20, {{"fluid", fluid}, {"wall", &wall}}));
  const Real dx = sim.cfg.dx;
  PetscCheck(std::fabs(L / dx - std::round(L / dx)) < 1e-9 * L / dx, comm, PETSC_ERR_ARG_WRONG,
             "-channel_width %g m must be a multiple of -dx %g m", (double)L, (double)dx);
  PetscCheck(sim.materials.Get((int)wall).wall == WallKind::NoSlip, comm, PETSC_ERR_ARG_WRONG,
             "couette-2d needs -wall_wall noslip");
  Channel ch;
  PetscCall(ch.Setup(comm, sim, L, o.columns));
  const Phase &pf = sim.materials.Get((int)*fluid);
  long long nf;
  PetscCall(ch.AddLayer(sim, *fluid, 0, L, 0, &nf));
  PetscInt top_begin;
  PetscCall(ch.AddWalls(sim, wall, nf, &top_begin));
  PetscCall(SetPlateVelocity(sim, top_begin, V));
  *nu = pf.Nu();
  PetscCheck(*nu > 0, comm, PETSC_ERR_ARG_WRONG, "couette-2d needs -fluid_mu > 0");
  // a plate faster than sound leaves the weakly compressible model (c >= 10 |V| is the usual rule;
  // eq. 10 warns below it)
  PetscCheck(std::fabs(V) < pf.c, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-couette_velocity must be below -fluid_c = %g m/s in magnitude, got %g m/s",
             (double)pf.c, (double)V);
  PetscFunctionReturn(0);
}

// The transient check's profile error, at the first step reaching -verify_transient_time
// (t < 0: not reached, or no check).
struct TransientProfile {
  Real t = -1, err = 0, vmax = 0;
};

// The profile errors against the series at t_end (and at the transient check).
PetscErrorCode ReportCouette(MPI_Comm comm, Simulation &sim, const CouetteOptions &o,
                             PetscInt fluid, Real nu, const TransientProfile &tr) {
  PetscFunctionBeginUser;
  const Real L = o.L, V = o.V;
  const Real t = sim.integrator.Time();
  Real err, vmax;
  PetscCall(ProfileError(sim, fluid, V, nu, L, t, &err, &vmax));
  PetscCall(PetscPrintf(comm,
                        "# couette-2d: t = %.4e s, %d steps, dx = %.3e m, V = %.3e m/s, Re = %.3e, "
                        "top plate moved %.3e m, max|v| = %.3e m/s\n",
                        (double)t, (int)sim.integrator.StepNumber(), (double)sim.cfg.dx, (double)V,
                        (double)(V * L / nu), (double)(V * t), (double)vmax));
  VerifyReport report(comm, "couette-2d");
  if (tr.t >= 0) {
    PetscCall(PetscPrintf(comm, "# couette-2d: transient check at t = %.4e s (L^2 / nu = %.3e s)\n",
                          (double)tr.t, (double)(L * L / nu)));
    PetscCall(report.Check("transient_profile_max_error_over_V", tr.err, 0, o.tol_transient,
                           std::fabs(V)));
  }
  PetscCall(report.Check("velocity_profile_max_error_over_V", err, 0, o.tol, std::fabs(V)));
  PetscCall(report.Finish());
  PetscFunctionReturn(0);
}
}  // namespace

PetscErrorCode RunCouette2D(MPI_Comm comm, RunOutcome *) {
  PetscFunctionBeginUser;
  Simulation sim;
  CouetteOptions o;
  PetscCall(ReadCouetteOptions(comm, &o));
  PetscInt fluid;
  Real nu;
  PetscCall(SetupCouette(comm, o, sim, &fluid, &nu));
  PetscCall(sim.Prepare(0.5, std::fabs(o.V)));
  PetscCall(AttachOutput(sim));  // -output_*, -checkpoint_* (cases/setup.hpp)
  TransientProfile tr;
  if (o.t_transient > 0)
    sim.integrator.AddPostStepHook([&](Integrator &in) -> PetscErrorCode {
      PetscFunctionBeginUser;
      if (tr.t < 0 && in.Time() >= o.t_transient) {
        tr.t = in.Time();
        PetscCall(ProfileError(sim, fluid, o.V, nu, o.L, tr.t, &tr.err, &tr.vmax));
      }
      PetscFunctionReturn(0);
    });
  PetscCall(sim.integrator.Solve());
  if (ListingOnly())
    PetscFunctionReturn(0);  // -help: set up for the listing, no step taken, nothing to check
  PetscCall(ReportCouette(comm, sim, o, fluid, nu, tr));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
