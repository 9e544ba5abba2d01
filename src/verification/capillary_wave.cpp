// SPDX-License-Identifier: BSD-2-Clause
// Planar capillary wave at small amplitude (issue "Surface tension in motion"), 2D: a slab of
// 'liquid' (y in [Ly/4, 3Ly/4)) in 'gas', periodic box Lx x Ly with Lx one wavelength, no
// gravity. The box is a periodic stack of the liquid slab and the gas layer, Ly/2 thick each,
// whose two interfaces are coupled through both layers (by e^{-k Ly/2}: 4% at Ly = Lx). It is
// started with the inviscid varicose mode of that stack (the interfaces in opposite phase, the
// slab thickening where cos k x > 0; ModeVelocity). The amplitude is read from the liquid's
// Fourier moment, exact to first order: zeta = (1/Lx) sum_liquid cos(k x) dx^2 (both
// interfaces: 2 zeta Lx / 2), reported as eps = k zeta. Checked against the viscous normal mode
// of the same stack (verification/capillary_theory.hpp, SlabWaveMode; Lamb's omega^2 = sigma
// k^3 / (rho_1 coth(k Ly/4) + rho_2 coth(k Ly/4)) beside it, and the two half-spaces' mode in
// the header line), frequency and damping from a damped-sine fit of the odd part of a +u and a
// -u run.
#include <cmath>
#include <cstdio>
#include <vector>

#include "impactsph/cases/setup.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/verification/capillary_theory.hpp"
#include "impactsph/verification/cases.hpp"
#include "impactsph/verification/oscillation_fit.hpp"
#include "impactsph/verification/verify.hpp"

namespace impactsph {

namespace {

struct WaveOptions {
  Real Lx = 0.5, Ly = 0.5, eps = 0.05, t_fit = 0;  // [m], [m], [-], [s]
  PetscInt periods = 3;
};

PetscErrorCode ReadWaveOptions(MPI_Comm comm, const char *name, WaveOptions *o, char *series,
                               size_t len, PetscBool *both) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Capillary wave", "impactsph");
  PetscCall(
      OptionsReal("-wave_length", "Wavelength = box side Lx [m]", name, o->Lx, &o->Lx, nullptr));
  PetscCall(OptionsReal(
      "-wave_box_height",
      "Box side Ly: the slab of liquid is Ly/2 thick, the gas between its images Ly/2 [m]", name,
      o->Ly, &o->Ly, nullptr));
  PetscCall(OptionsReal("-wave_amplitude",
                        "Slope amplitude eps0 = k zeta0 the initial velocity gives [-]", name,
                        o->eps, &o->eps, nullptr));
  PetscCall(OptionsInt("-wave_periods", "Run this many periods of the viscous theory's mode [-]",
                       name, o->periods, &o->periods, nullptr));
  PetscCall(OptionsReal("-wave_fit_start", "The damped sine is fitted from this time on [s]", name,
                        o->t_fit, &o->t_fit, nullptr));
  PetscCall(OptionsBool(
      "-wave_antisymmetric",
      "Run +u and -u and keep the odd part of eps(t) (the lattice's own motion cancels)", name,
      *both, both, nullptr));
  PetscCall(
      OptionsString("-wave_series",
                    "Write t, eps of the +u run, of the -u run and their odd part to this CSV file",
                    name, series, series, len, nullptr));
  PetscOptionsEnd();
  PetscCheck(IsFinitePositive(o->Lx), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-wave_length must be finite and > 0 m, got %g", (double)o->Lx);
  PetscCheck(
      IsFinitePositive(o->Ly) && o->Ly >= 0.5 * o->Lx, comm, PETSC_ERR_ARG_OUTOFRANGE,
      "-wave_box_height must be >= -wave_length / 2 (the interfaces' fields overlap), got %g m",
      (double)o->Ly);
  PetscCheck(o->eps > 0 && o->eps <= 0.3, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-wave_amplitude must be in (0, 0.3], got %g", (double)o->eps);
  PetscCheck(o->periods >= 2 && o->periods <= 50, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-wave_periods must be in [2, 50], got %d", (int)o->periods);
  PetscCheck(o->t_fit >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-wave_fit_start must be >= 0 s, got %g", (double)o->t_fit);
  PetscFunctionReturn(0);
}

// Signed distance to the nearest image of y0 in a period Ly.
Real PeriodicOffset(Real y, Real y0, Real Ly) {
  Real d = y - y0;
  d -= Ly * std::round(d / Ly);
  return d;
}

// Velocity of the slab's inviscid varicose mode at (x, y): interface y1 = Ly/4 moving with
// amplitude -U, y2 = 3 Ly/4 with +U (the slab thickens where cos k x > 0); u = grad phi with
// phi = A cos(k x) cosh(k (y - Ly/2)) in the liquid and -A cos(k x) cosh(k y) in the gas (y
// taken to the nearest image), A = U / (k sinh(k Ly/4)): the normal velocity is continuous,
// the tangential one jumps (the vortex sheet of an irrotational start).
void ModeVelocity(Real k, Real Ly, Real U, Real x, Real y, Real *u) {
  const Real A = U / (k * std::sinh(0.25 * k * Ly));
  const Real yl = PeriodicOffset(y, 0.5 * Ly, Ly);  // from the liquid's midplane
  const bool liquid = std::fabs(yl) < 0.25 * Ly;
  const Real yc = liquid ? yl : PeriodicOffset(y, 0, Ly), a = liquid ? A : -A;
  u[0] = -a * k * std::sin(k * x) * std::cosh(k * yc);
  u[1] = a * k * std::cos(k * x) * std::sinh(k * yc);
}

// k zeta from the liquid's Fourier moment (see the head of the file).
PetscErrorCode Amplitude(const Particles &particles, PetscInt liquid, Real k, Real Lx, Real dx,
                         Real *eps) {
  PetscFunctionBeginUser;
  PetscInt np;
  Real *x;
  PetscInt *ph;
  PetscCall(particles.LocalSize(&np));
  PetscCall(particles.GetField(field::kPosition, &x));
  PetscCall(particles.GetField(field::kPhase, &ph));
  Real sum = 0, gsum;
  for (PetscInt i = 0; i < np; ++i)
    if (ph[i] == liquid) sum += std::cos(k * x[2 * i]);
  PetscCall(particles.RestoreField(field::kPhase, &ph));
  PetscCall(particles.RestoreField(field::kPosition, &x));
  PetscCallMPI(MPI_Allreduce(&sum, &gsum, 1, MPIU_REAL, MPI_SUM, particles.Comm()));
  *eps = k * gsum * dx * dx / Lx;
  PetscFunctionReturn(0);
}

PetscErrorCode Simulate(MPI_Comm comm, const WaveOptions &o, Real sign, OscillationRun *out) {
  PetscFunctionBeginUser;
  const char *name = "capillary-wave-2d";
  Simulation sim;
  PetscInt liquid, gas;
  PetscCall(sim.BeginCase(comm, name, 2, o.Lx / 30, {{"liquid", &liquid}, {"gas", &gas}}));
  const Real dx = sim.cfg.dx, side[3] = {o.Lx, o.Ly, 0};
  Real sigma;
  long long ntotal, nliq = 0;
  PetscCall(PeriodicTwoPhaseBox(sim, name, 2, side, liquid, gas, &sigma, &ntotal));
  const Real q = 0.25 * o.Ly / dx;
  PetscCheck(std::fabs(q - std::round(q)) < 1e-9 * q, comm, PETSC_ERR_ARG_WRONG,
             "%s: -wave_box_height / 4 (%g m) must be a multiple of -dx %g m, so that the "
             "interfaces lie between lattice rows",
             name, (double)(0.25 * o.Ly), (double)dx);
  const Phase &pl = sim.materials.Get((int)liquid), &pg = sim.materials.Get((int)gas);
  const Real k = 2 * M_PI / o.Lx;
  // the box is a periodic stack of the liquid slab and the gas layer, Ly/2 thick each: its
  // varicose mode is the reference; two half-spaces' mode printed beside (e^{-k Ly/2} apart)
  PetscCall(capillary::SlabWaveMode(k, 0.5 * o.Ly, 0.5 * o.Ly, {pl.rho0, pl.mu}, {pg.rho0, pg.mu},
                                    sigma, &out->theory));
  capillary::Mode planar;
  PetscCall(capillary::WaveMode(k, {pl.rho0, pl.mu}, {pg.rho0, pg.mu}, sigma, &planar));
  const Real omega0 = out->theory.omega_inviscid,
             U = sign * o.eps / k * omega0;  // zeta0 = U / omega, eps0 = k zeta0
  PetscCall(PaintPhase(
      sim, liquid, [&](const Real *x) { return x[1] >= 0.25 * o.Ly && x[1] < 0.75 * o.Ly; },
      [&](const Real *x, Real *u) { ModeVelocity(k, o.Ly, U, x[0], x[1], u); }, &nliq));
  const Real omega = out->theory.Omega();
  PetscCall(PetscPrintf(comm,
                        "# %s: %lld particles (%lld liquid), dx = %.4e m, wavelength %.4e m = %.1f "
                        "dx, box height %.4e m, eps0 = %+.3g "
                        "(u = %.3e m/s); Lamb omega = %.6e rad/s; two-fluid viscous mode omega = "
                        "%.6e rad/s (period %.6e s), "
                        "gamma = %.4e 1/s (the periodic layers' varicose mode; two half-spaces: "
                        "omega %.6e rad/s, gamma %.4e 1/s)\n",
                        name, ntotal, nliq, (double)dx, (double)o.Lx, (double)(o.Lx / dx),
                        (double)o.Ly, (double)(sign * o.eps), (double)std::fabs(U), (double)omega0,
                        (double)omega, (double)(2 * M_PI / omega), (double)out->theory.Gamma(),
                        (double)planar.Omega(), (double)planar.Gamma()));
  PetscCall(sim.Prepare(2 * M_PI / omega * o.periods,
                        std::max<Real>(std::fabs(U), std::sqrt(sigma * k / pl.rho0))));
  PetscCall(AttachOutput(sim));
  sim.integrator.AddPostStepHook([&](Integrator &in) -> PetscErrorCode {
    PetscFunctionBeginUser;
    Real e;
    PetscCall(Amplitude(in.GetParticles(), liquid, k, o.Lx, dx, &e));
    if (in.Time() >= o.t_fit) out->t.push_back(in.Time()), out->eps.push_back(e);
    PetscFunctionReturn(0);
  });
  const double w0 = MPI_Wtime();
  PetscCall(sim.integrator.Solve());
  out->steps = (int)sim.integrator.StepNumber();
  out->wall = MPI_Wtime() - w0;
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RunCapillaryWave2D(MPI_Comm comm, RunOutcome *) {
  PetscFunctionBeginUser;
  const char *name = "capillary-wave-2d";
  WaveOptions o;
  PetscBool both = PETSC_TRUE;
  char series[PETSC_MAX_PATH_LEN] = "";
  PetscCall(ReadWaveOptions(comm, name, &o, series, sizeof series, &both));
  OscillationVerdict v;
  PetscCall(ReadOscillationVerdict(comm, name, &v));
  v.name = name, v.prefix = "capillary_wave_", v.t_fit = o.t_fit;
  PetscCall(RunOscillationCase(
      comm, v, both, "-wave_series", series,
      [&](Real sign, OscillationRun *run) { return Simulate(comm, o, sign, run); }));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
