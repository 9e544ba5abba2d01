// SPDX-License-Identifier: BSD-2-Clause
// Taylor-Green vortex (verification.md): periodic box of side L, from
//   u = -U cos(k x) sin(k y), v = U sin(k x) cos(k y),  k = 2 pi / L,
// the exact solution decays as e^{bt} with b = -2 k^2 nu (= -8 pi^2 / Re for L = 1, U = 1).
// Measured: the decay rate of max|v| and of the kinetic energy (E ~ e^{2bt}), by a least-
// squares fit of their logarithms over [t_fit_start, t_end], and max|v| at t_end against
// max|v|(0) e^{bt} (max|v|(0) is the lattice-sampled amplitude, 0.998 U at L/50).
#include <cmath>
#include <vector>

#include "impactsph/cases/setup.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/physics/eos.hpp"
#include "impactsph/verification/cases.hpp"
#include "impactsph/verification/verify.hpp"

namespace impactsph {

namespace {
// max|v| and kinetic energy sum m |u|^2 / 2 of the fluid. Collective.
PetscErrorCode Sample(Simulation &sim, Real *vmax, Real *ekin) {
  PetscFunctionBeginUser;
  PetscInt n;
  Real *u, *m;
  PetscCall(sim.particles.LocalSize(&n));
  PetscCall(sim.particles.GetField(field::kVelocity, &u));
  PetscCall(sim.particles.GetField(field::kMass, &m));
  Real lv = 0, le = 0;
  for (PetscInt i = 0; i < n; ++i) {
    lv = std::max(lv, std::fabs(u[2 * i + 1]));
    le += 0.5 * m[i] * (u[2 * i] * u[2 * i] + u[2 * i + 1] * u[2 * i + 1]);
  }
  PetscCall(sim.particles.RestoreField(field::kMass, &m));
  PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
  PetscCallMPI(MPI_Allreduce(&lv, vmax, 1, MPIU_REAL, MPI_MAX, sim.particles.Comm()));
  PetscCallMPI(MPI_Allreduce(&le, ekin, 1, MPIU_REAL, MPI_SUM, sim.particles.Comm()));
  PetscFunctionReturn(0);
}

// Slope of the least-squares line through (t_i, ln y_i).
Real LogSlope(const std::vector<Real> &t, const std::vector<Real> &y) {
  Real st = 0, sy = 0, stt = 0, sty = 0;
  const Real n = (Real)t.size();
  for (size_t i = 0; i < t.size(); ++i) {
    const Real ly = std::log(y[i]);
    st += t[i];
    sy += ly;
    stt += t[i] * t[i];
    sty += t[i] * ly;
  }
  return (n * sty - st * sy) / (n * stt - st * st);
}
// u = (-U cos kx sin ky, U sin kx cos ky); with init_p the exact pressure
// p_back - rho U^2/4 (cos 2kx + cos 2ky) put in the masses through the inverse of eq. (7).
PetscErrorCode SetVortex(Simulation &sim, const Phase &pf, Real U, Real k, PetscBool init_p) {
  PetscFunctionBeginUser;
  const Real dx = sim.cfg.dx;
  PetscInt n;
  Real *x, *u, *m;
  PetscCall(sim.particles.LocalSize(&n));
  PetscCall(sim.particles.GetField(field::kPosition, &x));
  PetscCall(sim.particles.GetField(field::kVelocity, &u));
  PetscCall(sim.particles.GetField(field::kMass, &m));
  const Real pb = sim.materials.BackgroundPressure();
  for (PetscInt i = 0; i < n; ++i) {
    const Real xi = x[2 * i], yi = x[2 * i + 1];
    u[2 * i] = -U * std::cos(k * xi) * std::sin(k * yi);
    u[2 * i + 1] = U * std::sin(k * xi) * std::cos(k * yi);
    if (init_p) {  // rho = m / V with V = dx^2 on the lattice, so the mass carries rho(p)
      const Real p = pb - pf.rho0 * U * U / 4 * (std::cos(2 * k * xi) + std::cos(2 * k * yi));
      m[i] = DensityFromPressure(pf, pb, p) * dx * dx;
    }
  }
  PetscCall(sim.particles.RestoreField(field::kMass, &m));
  PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
  PetscCall(sim.particles.RestoreField(field::kPosition, &x));

  PetscFunctionReturn(0);
}

struct TaylorGreenOptions {
  Real L = 1, U = 1, t_fit = 0.1, tol = 0.05, tol_vmax = 0.05;  // [m], [m/s], [s], [-], [-]
  PetscBool init_p = PETSC_FALSE, assert_targets = PETSC_FALSE;
  PetscInt every = 0;  // -tg_series_every [steps]
};

PetscErrorCode ReadTaylorGreenOptions(MPI_Comm comm, TaylorGreenOptions *o) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Taylor-Green vortex", "impactsph");
  PetscCall(OptionsReal("-tg_length", "Side L of the periodic box [m]", "taylor-green", o->L, &o->L,
                        nullptr));
  PetscCall(OptionsReal("-tg_velocity", "Velocity amplitude U [m/s]", "taylor-green", o->U, &o->U,
                        nullptr));
  PetscCall(OptionsBool("-tg_initial_pressure",
                        "Start from the exact pressure p_back - rho U^2/4 (cos 2kx + cos 2ky), put "
                        "in the particle masses "
                        "through the inverse of eq. (7)",
                        "taylor-green", o->init_p, &o->init_p, nullptr));
  PetscCall(OptionsInt("-tg_series_every",
                       "Print t, max|v|, U e^{bt}, E / E_0, e^{2bt} every N steps [-] (0: never)",
                       "taylor-green", o->every, &o->every, nullptr));
  PetscCall(OptionsReal("-verify_fit_start", "Start of the decay-rate fit window [s]",
                        "taylor-green", o->t_fit, &o->t_fit, nullptr));
  PetscCall(OptionsReal("-verify_tolerance",
                        "Target on the relative decay-rate error (reported, not asserted) [-]",
                        "taylor-green", o->tol, &o->tol, nullptr));
  PetscCall(OptionsReal(
      "-verify_vmax_tolerance",
      "Target on max|v| at t_end relative to max|v|(0) e^{bt} (reported, not asserted) [-]",
      "taylor-green", o->tol_vmax, &o->tol_vmax, nullptr));
  PetscCall(OptionsBool(
      "-verify_assert",
      "Assert the targets (-verify_tolerance, -verify_vmax_tolerance) instead of reporting them",
      "taylor-green", o->assert_targets, &o->assert_targets, nullptr));
  PetscOptionsEnd();
  PetscCheck(o->every >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-tg_series_every must be >= 0 steps (0: never), got %d", (int)o->every);
  PetscCall(CheckTolerance(comm, "-verify_tolerance", o->tol));
  PetscCall(CheckTolerance(comm, "-verify_vmax_tolerance", o->tol_vmax));
  PetscCheck(IsFinitePositive(o->L) && IsFinitePositive(o->U), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-tg_length and -tg_velocity must be finite and > 0, got %g m, %g m/s", (double)o->L,
             (double)o->U);
  PetscCheck(o->t_fit >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-verify_fit_start must be >= 0 s, got %g", (double)o->t_fit);
  PetscFunctionReturn(0);
}

// The periodic box of side L on the lattice at the vortex's velocity (and pressure); nu the
// fluid's kinematic viscosity, b = -2 k^2 nu the exact decay rate. Collective.
PetscErrorCode SetupVortexBox(MPI_Comm comm, const TaylorGreenOptions &o, Simulation &sim, Real *nu,
                              Real *b) {
  PetscFunctionBeginUser;
  const Real L = o.L;
  PetscInt fluid;
  PetscCall(sim.BeginCase(comm, "taylor-green-2d", 2, L / 50, {{"fluid", &fluid}}));
  const Real dx = sim.cfg.dx;
  PetscCheck(std::fabs(L / dx - std::round(L / dx)) < 1e-9 * L / dx, comm, PETSC_ERR_ARG_WRONG,
             "-tg_length %g m must be a multiple of -dx %g m", (double)L, (double)dx);
  PetscCheck(!sim.materials.AnyWall(), comm, PETSC_ERR_ARG_WRONG,
             "taylor-green-2d is wall-free: -phases fluid");
  const Real lo[2] = {0, 0}, hi[2] = {L, L};
  const BoundaryKind bc[2] = {BoundaryKind::Periodic, BoundaryKind::Periodic};
  PetscCall(sim.domain.Setup(comm, 2, lo, hi, bc, sim.cfg.Radius(), sim.cfg.Skin()));
  const Phase &pf = sim.materials.Get((int)fluid);
  const Real k = 2 * M_PI / L;
  *nu = pf.Nu();
  *b = -2 * k * k * *nu;
  PetscCheck(*nu > 0, comm, PETSC_ERR_ARG_WRONG, "taylor-green-2d needs -fluid_mu > 0");
  LatticeSpec s;
  s.dx = dx;
  s.upper[0] = L;
  s.upper[1] = L;
  s.density = pf.rho0;
  s.phase = fluid;
  PetscCall(AddLattice(sim.particles, sim.domain, s, nullptr));
  PetscCall(SetVortex(sim, pf, o.U, k, o.init_p));
  PetscFunctionReturn(0);
}

// max|v| and the kinetic energy: at the start, and after every step from -verify_fit_start on.
struct DecaySeries {
  Real v0 = 0, e0 = 0;
  std::vector<Real> t, v, e;
};

// The decay rates of max|v| and of the kinetic energy against b, and max|v| at t_end.
PetscErrorCode ReportDecay(MPI_Comm comm, Simulation &sim, const TaylorGreenOptions &o,
                           const DecaySeries &s, Real nu, Real b) {
  PetscFunctionBeginUser;
  const Real t = sim.integrator.Time();
  PetscCheck(s.t.size() >= 2, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-verify_fit_start %g s leaves fewer than 2 samples before t_end = %g s",
             (double)o.t_fit, (double)t);
  const Real bv = LogSlope(s.t, s.v), be = 0.5 * LogSlope(s.t, s.e);
  PetscCall(PetscPrintf(comm,
                        "# taylor-green-2d: t = %.4e s, %d steps, dx = %.3e m, Re = %.1f, b = %.5e "
                        "1/s, max|v|(0) = %.5e m/s, "
                        "%d samples in [%.3g, %.4g] s, initial pressure %s\n",
                        (double)t, (int)sim.integrator.StepNumber(), (double)sim.cfg.dx,
                        (double)(o.U * o.L / nu), (double)b, (double)s.v0, (int)s.t.size(),
                        (double)o.t_fit, (double)t, o.init_p ? "exact" : "p_back"));
  VerifyReport report(comm, "taylor-green-2d");
  // The paper's scheme misses the 5% target by far (report only; see the options file): the
  // Cleary term (5b) with the lattice K over-damps this flow by ~40-50% (the lattice moment
  // sum x^4 F / sum x^2 y^2 F is 3.80, not the isotropic 3: factor (3.80-1)/2), and at U = 1
  // the vortex breaks up between t = 0.1 and 0.25 s. With particle shifting (taylor-green-2d-
  // shifting.opts) it holds, and -verify_assert makes the targets checks.
  auto check = [&](const char *q, Real measured, Real expected, Real target) {
    return o.assert_targets ? report.Check(q, measured, expected, target)
                            : report.Report(q, measured, expected, target);
  };
  PetscCall(check("decay_rate_max_v", bv, b, o.tol));
  PetscCall(check("decay_rate_kinetic_energy", be, b, o.tol));
  PetscCall(check("max_v_at_t_end", s.v.back(), s.v0 * std::exp(b * t), o.tol_vmax));
  PetscCall(report.Finish());
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RunTaylorGreen2D(MPI_Comm comm, RunOutcome *) {
  PetscFunctionBeginUser;
  Simulation sim;
  TaylorGreenOptions o;
  PetscCall(ReadTaylorGreenOptions(comm, &o));
  Real nu = 0, b = 0;
  PetscCall(SetupVortexBox(comm, o, sim, &nu, &b));
  PetscCall(sim.Prepare(1.0, o.U));
  PetscCall(AttachOutput(sim));  // -output_*, -checkpoint_* (cases/setup.hpp)
  DecaySeries s;
  PetscCall(Sample(sim, &s.v0, &s.e0));
  sim.integrator.AddPostStepHook([&](Integrator &in) -> PetscErrorCode {
    PetscFunctionBeginUser;
    Real v, e;
    PetscCall(Sample(sim, &v, &e));
    if (o.every > 0 && in.StepNumber() % o.every == 0)
      PetscCall(PetscPrintf(comm, "# series t=%.5e max|v|=%.5e exact=%.5e E/E0=%.5e exact=%.5e\n",
                            (double)in.Time(), (double)v, (double)(s.v0 * std::exp(b * in.Time())),
                            (double)(e / s.e0), (double)std::exp(2 * b * in.Time())));
    if (in.Time() >= o.t_fit) {
      s.t.push_back(in.Time());
      s.v.push_back(v);
      s.e.push_back(e);
    }
    PetscFunctionReturn(0);
  });
  PetscCall(sim.integrator.Solve());
  if (ListingOnly())
    PetscFunctionReturn(0);  // -help: set up for the listing, no step taken, nothing to check
  PetscCall(ReportDecay(comm, sim, o, s, nu, b));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
