// SPDX-License-Identifier: BSD-2-Clause
// Two-phase Poiseuille flow (verification.md): body force F (per unit mass) along x between
// no-slip plates y = 0 and y = L (periodic x), fluid "lower" (rho1, mu1) in 0 < y < a and
// fluid "upper" (rho2, mu2) in a < y < L, from rest. Steady state: the shear stress
// tau = mu du/dy is continuous, d tau / dy = -rho_i F in each layer, u(0) = u(L) = 0; with
// b = L - a:
//   tau0 = [rho1 F a^2 / (2 mu1) + rho1 F a b / mu2 + rho2 F b^2 / (2 mu2)] / (a / mu1 + b / mu2)
//   u1(y) = (tau0 y - rho1 F y^2 / 2) / mu1                                    (0 <= y <= a)
//   u2(y) = u1(a) + [(tau0 - rho1 F a)(y - a) - rho2 F (y - a)^2 / 2] / mu2    (a <= y <= L)
// Compared at t_end, which must be several times the slowest decay time (the case prints
// L^2 / (pi^2 nu_min), an upper bound of it).
#include <cmath>

#include "impactsph/cases/setup.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/verification/cases.hpp"
#include "impactsph/verification/channel.hpp"
#include "impactsph/verification/verify.hpp"

namespace impactsph {

namespace {
struct TwoLayer {
  Real F, L, a, rho1, mu1, rho2, mu2, tau0;
  TwoLayer(Real F_, Real L_, Real a_, Real rho1_, Real mu1_, Real rho2_, Real mu2_)
      : F(F_), L(L_), a(a_), rho1(rho1_), mu1(mu1_), rho2(rho2_), mu2(mu2_) {
    const Real b = L - a;
    tau0 = (rho1 * F * a * a / (2 * mu1) + rho1 * F * a * b / mu2 + rho2 * F * b * b / (2 * mu2)) /
           (a / mu1 + b / mu2);
  }
  Real U1(Real y) const { return (tau0 * y - rho1 * F * y * y / 2) / mu1; }
  Real operator()(Real y) const {
    if (y <= a) return U1(y);
    const Real s = y - a;
    return U1(a) + ((tau0 - rho1 * F * a) * s - rho2 * F * s * s / 2) / mu2;
  }
};

struct TwoPhaseOptions {
  Real L = 1e-3, a = -1, tol = 0.02;  // [m], [m] (default L/2), [-]
  PetscInt columns = 8;               // -channel_columns [particles]
  PetscBool print_profile = PETSC_FALSE;
};

PetscErrorCode ReadTwoPhaseOptions(MPI_Comm comm, TwoPhaseOptions *o) {
  PetscFunctionBeginUser;
  PetscBool a_set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Two-phase Poiseuille flow", "impactsph");
  PetscCall(OptionsReal("-channel_width", "Distance L between the plates [m]",
                        "two-phase-poiseuille", o->L, &o->L, nullptr));
  PetscCall(
      OptionsReal("-interface_height",
                  "Height a of the interface between the lower and upper fluid [m] (default L/2)",
                  "two-phase-poiseuille", o->a, &o->a, &a_set));
  PetscCall(OptionsInt("-channel_columns", "Periodic length along x in particles [-]",
                       "two-phase-poiseuille", o->columns, &o->columns, nullptr));
  PetscCall(OptionsReal("-verify_tolerance", "Tolerance on max|u - u_exact| / max u_exact [-]",
                        "two-phase-poiseuille", o->tol, &o->tol, nullptr));
  PetscCall(OptionsBool("-verify_print_profile",
                        "Print y, u, u_exact of every fluid particle at t_end (rank order)",
                        "two-phase-poiseuille", o->print_profile, &o->print_profile, nullptr));
  PetscOptionsEnd();
  PetscCall(CheckTolerance(comm, "-verify_tolerance", o->tol));
  PetscCheck(IsFinitePositive(o->L), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-channel_width must be finite and > 0 m, got %g", (double)o->L);
  if (!a_set) o->a = o->L / 2;
  PetscCheck(o->a > 0 && o->a < o->L, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-interface_height must be in (0, %g) m, got %g", (double)o->L, (double)o->a);
  PetscFunctionReturn(0);
}

// The channel with fluid "lower" below y = a and "upper" above, between no-slip walls; lower,
// upper their phases. Collective.
PetscErrorCode SetupTwoLayers(MPI_Comm comm, const TwoPhaseOptions &o, Simulation &sim,
                              PetscInt *lower, PetscInt *upper) {
  PetscFunctionBeginUser;
  const Real L = o.L, a = o.a;
  PetscInt wall;
  PetscCall(sim.BeginCase(comm, "two-phase-poiseuille-2d", 2, L / 20,
                          {{"lower", lower}, {"upper", upper}, {"wall", &wall}}));
  const Real dx = sim.cfg.dx;
  for (Real len : {L, a})
    PetscCheck(std::fabs(len / dx - std::round(len / dx)) < 1e-9 * len / dx, comm,
               PETSC_ERR_ARG_WRONG,
               "-channel_width %g m and -interface_height %g m must be multiples of -dx %g m",
               (double)L, (double)a, (double)dx);
  PetscCheck(sim.materials.Get((int)wall).wall == WallKind::NoSlip, comm, PETSC_ERR_ARG_WRONG,
             "two-phase-poiseuille-2d needs -wall_wall noslip");
  Channel ch;
  PetscCall(ch.Setup(comm, sim, L, o.columns));
  long long n1, n2;
  PetscCall(ch.AddLayer(sim, *lower, 0, a, 0, &n1));
  PetscCall(ch.AddLayer(sim, *upper, a, L, n1, &n2));
  PetscCall(ch.AddWalls(sim, wall, n1 + n2, nullptr));
  const Phase &p1 = sim.materials.Get((int)*lower), &p2 = sim.materials.Get((int)*upper);
  PetscCheck(
      sim.materials.Gravity()[0] > 0 && p1.mu > 0 && p2.mu > 0, comm, PETSC_ERR_ARG_WRONG,
      "two-phase-poiseuille-2d needs -gravity F,0 with F > 0, -lower_mu > 0 and -upper_mu > 0");
  PetscFunctionReturn(0);
}

// The profile at t_end against the steady two-layer solution.
PetscErrorCode ReportTwoLayers(MPI_Comm comm, Simulation &sim, const TwoPhaseOptions &o,
                               PetscInt lower, PetscInt upper, const TwoLayer &exact) {
  PetscFunctionBeginUser;
  const Real t = sim.integrator.Time();
  const PetscBool print_profile = o.print_profile;
  Real glob[4];  // max |u - u_exact|, max u, max u_exact (at the particles), max |v|
  PetscCall(ParticleMax(
      sim, 4, [&](PetscInt ph) { return ph == lower || ph == upper; },
      [&](const Real *x, const Real *u, Real *v) -> PetscErrorCode {
        PetscFunctionBeginUser;
        const Real ue = exact(x[1]);
        v[0] = std::fabs(u[0] - ue);
        v[1] = u[0];
        v[2] = ue;
        v[3] = std::fabs(u[1]);
        if (print_profile)
          PetscCall(PetscSynchronizedPrintf(comm, "# profile y=%.6e u=%.6e exact=%.6e\n",
                                            (double)x[1], (double)u[0], (double)ue));
        PetscFunctionReturn(0);
      },
      glob));
  if (print_profile) PetscCall(PetscSynchronizedFlush(comm, PETSC_STDOUT));
  const Phase &p1 = sim.materials.Get((int)lower), &p2 = sim.materials.Get((int)upper);
  const Real nu_min = std::min(p1.Nu(), p2.Nu());
  PetscCall(PetscPrintf(comm,
                        "# two-phase-poiseuille-2d: t = %.4e s (L^2/(pi^2 nu_min) = %.3e s), %d "
                        "steps, dx = %.3e m, mu2/mu1 = %g, "
                        "u(a) = %.5e m/s, max|v| = %.3e m/s\n",
                        (double)t, (double)(o.L * o.L / (M_PI * M_PI * nu_min)),
                        (int)sim.integrator.StepNumber(), (double)sim.cfg.dx,
                        (double)(p2.mu / p1.mu), (double)exact(o.a), (double)glob[3]));
  VerifyReport report(comm, "two-phase-poiseuille-2d");
  PetscCall(report.Check("velocity_profile_max_error_over_umax", glob[0], 0, o.tol, glob[2]));
  PetscCall(report.Check("max_velocity", glob[1], glob[2], o.tol));
  PetscCall(report.Finish());
  PetscFunctionReturn(0);
}
}  // namespace

PetscErrorCode RunTwoPhasePoiseuille2D(MPI_Comm comm, RunOutcome *) {
  PetscFunctionBeginUser;
  Simulation sim;
  TwoPhaseOptions o;
  PetscCall(ReadTwoPhaseOptions(comm, &o));
  PetscInt lower, upper;
  PetscCall(SetupTwoLayers(comm, o, sim, &lower, &upper));
  const Phase &p1 = sim.materials.Get((int)lower), &p2 = sim.materials.Get((int)upper);
  const TwoLayer exact(sim.materials.Gravity()[0], o.L, o.a, p1.rho0, p1.mu, p2.rho0, p2.mu);
  Real umax = 0;  // of the steady profile, for the time step's velocity scale
  for (int k = 0; k <= 1000; ++k) umax = std::max(umax, std::fabs(exact(o.L * k / 1000)));
  PetscCall(sim.Prepare(0.35, umax));
  PetscCall(AttachOutput(sim));  // -output_*, -checkpoint_* (cases/setup.hpp)
  PetscCall(sim.integrator.Solve());
  if (ListingOnly())
    PetscFunctionReturn(0);  // -help: set up for the listing, no step taken, nothing to check
  PetscCall(ReportTwoLayers(comm, sim, o, lower, upper, exact));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
