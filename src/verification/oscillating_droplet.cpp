// SPDX-License-Identifier: BSD-2-Clause
// Capillary oscillation of a drop at small amplitude (issue "Surface tension in motion"): a
// circle (sphere) of 'liquid' in 'gas', periodic box, no gravity, started with the velocity
// of the linear mode n (the potential flow of Lamb's normal mode, continuous normal velocity
// at r = R), so that the shape amplitude is eps(t) = eps0 sin(omega t) e^{-gamma t}. The
// amplitude is read from the liquid's moment: 2D eps = <Re((z - z_c)^n)> / R^n, 3D (n = 2,
// axis z) eps = <r^2 P_2(cos theta)> / (0.6 R^2), both exact to first order in eps.
// Checked against the normal mode of two viscous fluids (verification/capillary_theory.hpp, the
// frequency and the damping rate), read by a least-squares damped-sine fit
// (verification/oscillation_fit.hpp); Lamb's inviscid frequency, eq. (5c)'s sigma kappa as the
// only restoring force, is reported beside it:
//   2D omega^2 = n (n^2 - 1) sigma / (R^3 (rho_i + rho_o))
//   3D omega^2 = n (n + 1)(n - 1)(n + 2) sigma / (R^3 ((n + 1) rho_i + n rho_o))
#include <cmath>
#include <complex>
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

struct OscillationOptions {
  Real L = 1.0, R = 0.17, eps = 0.05, t_fit = 0;  // [m], [m], [-], [s]
  PetscInt mode = 2, report_every = 0;
};

PetscErrorCode ReadOscillationOptions(MPI_Comm comm, const char *name, int dim,
                                      OscillationOptions *o) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Oscillating droplet", "impactsph");
  PetscCall(OptionsReal("-box_length", "Side of the periodic box [m]", name, o->L, &o->L, nullptr));
  PetscCall(OptionsReal("-droplet_radius", "Radius R of the circle / sphere of liquid [m]", name,
                        o->R, &o->R, nullptr));
  PetscCall(OptionsInt("-droplet_mode", "Mode n of the oscillation [-] (2D: n >= 2; 3D: 2)", name,
                       o->mode, &o->mode, nullptr));
  PetscCall(OptionsReal("-droplet_amplitude",
                        "Shape amplitude eps0 the initial velocity gives, relative to R [-]", name,
                        o->eps, &o->eps, nullptr));
  PetscCall(OptionsReal("-droplet_fit_start",
                        "The damped sine is fitted to eps(t) from this time on [s]", name, o->t_fit,
                        &o->t_fit, nullptr));
  PetscCall(OptionsInt("-droplet_report_every", "Print t, eps every N steps (0: never)", name,
                       o->report_every, &o->report_every, nullptr));
  PetscOptionsEnd();
  PetscCheck(IsFinitePositive(o->L), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-box_length must be finite and > 0 m, got %g", (double)o->L);
  PetscCheck(o->R > 0 && 2 * o->R < 0.8 * o->L, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-droplet_radius must be in (0, 0.4 -box_length), got %g m", (double)o->R);
  PetscCheck(dim == 2 ? (o->mode >= 2 && o->mode <= 8) : o->mode == 2, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-droplet_mode must be %s, got %d",
             dim == 2 ? "in [2, 8]" : "2 in 3D", (int)o->mode);
  PetscCheck(o->eps > 0 && o->eps <= 0.3, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-droplet_amplitude must be in (0, 0.3], got %g", (double)o->eps);
  PetscCheck(o->t_fit >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-droplet_fit_start must be >= 0 s, got %g", (double)o->t_fit);
  PetscCheck(o->report_every >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-droplet_report_every must be >= 0, got %d", (int)o->report_every);
  PetscFunctionReturn(0);
}

// Velocity of the mode's potential flow at r (from the centre c), amplitude U = u_r at r = R.
// 2D: phi_in = (U R / n) Re((z / R)^n), phi_out = -(U R / n) Re((R / z)^n).
// 3D (n = 2): phi_in = (U / (2 R)) r^2 P_2, phi_out = -(U R^4 / 3) r^-3 P_2.
void ModeVelocity(int dim, int n, Real R, Real U, const Real *r, Real *u) {
  if (dim == 2) {
    const std::complex<double> z(r[0], r[1]);
    const double rr = std::abs(z);
    std::complex<double> g;  // d phi / dz: u_x - i u_y
    if (rr < R)
      g = (double)U * std::pow(z / (double)R, n - 1);
    else
      g = (double)U * std::pow((double)R / z, n + 1);
    u[0] = g.real();
    u[1] = -g.imag();
    return;
  }
  const double x = r[0], y = r[1], zc = r[2], r2 = x * x + y * y + zc * zc, rr = std::sqrt(r2);
  if (rr < R) {  // grad (r^2 P_2) = (-x, -y, 2 z)
    const double k = U / (2 * R);
    u[0] = -k * x, u[1] = -k * y, u[2] = 2 * k * zc;
    return;
  }
  // grad (r^-3 P_2) with r^2 P_2 = q = z^2 - (x^2 + y^2) / 2: grad (q r^-5) = grad q r^-5 - 5 q
  // r^-7 r
  const double q = zc * zc - 0.5 * (x * x + y * y), r5 = r2 * r2 * rr, r7 = r5 * r2,
               k = -U * R * R * R * R / 3.0;
  u[0] = k * (-x / r5 - 5 * q * x / r7);
  u[1] = k * (-y / r5 - 5 * q * y / r7);
  u[2] = k * (2 * zc / r5 - 5 * q * zc / r7);
}

// eps of the liquid about its centre of mass (see the head of the file). Rank-independent sums
// would need the fixed-point sums of the impact diagnostics; this is a measurement, not a
// state: a last-digit difference between rank counts does not enter the run.
PetscErrorCode Amplitude(const Particles &particles, int dim, PetscInt liquid, int n, Real R,
                         Real *eps) {
  PetscFunctionBeginUser;
  PetscInt np;
  Real *x;
  PetscInt *ph;
  PetscCall(particles.LocalSize(&np));
  PetscCall(particles.GetField(field::kPosition, &x));
  PetscCall(particles.GetField(field::kPhase, &ph));
  Real loc[4] = {0, 0, 0, 0}, c[4];
  for (PetscInt i = 0; i < np; ++i)
    if (ph[i] == liquid) {
      for (int d = 0; d < dim; ++d) loc[d] += x[dim * i + d];
      loc[3] += 1;
    }
  PetscCallMPI(MPI_Allreduce(loc, c, 4, MPIU_REAL, MPI_SUM, particles.Comm()));
  for (int d = 0; d < dim; ++d) c[d] /= c[3];
  Real sum = 0, gsum;
  for (PetscInt i = 0; i < np; ++i) {
    if (ph[i] != liquid) continue;
    if (dim == 2) {
      const std::complex<double> z(x[2 * i] - c[0], x[2 * i + 1] - c[1]);
      sum += std::pow(z / (double)R, n).real();
    } else {
      const double a = x[3 * i] - c[0], b = x[3 * i + 1] - c[1], z = x[3 * i + 2] - c[2];
      sum += (z * z - 0.5 * (a * a + b * b)) / (0.6 * R * R);
    }
  }
  PetscCall(particles.RestoreField(field::kPhase, &ph));
  PetscCall(particles.RestoreField(field::kPosition, &x));
  PetscCallMPI(MPI_Allreduce(&sum, &gsum, 1, MPIU_REAL, MPI_SUM, particles.Comm()));
  *eps = gsum / c[3];
  PetscFunctionReturn(0);
}

// One run started with sign * the mode's velocity; the theory at the liquid's radius.
PetscErrorCode Simulate(MPI_Comm comm, int dim, const OscillationOptions &o, Real sign,
                        OscillationRun *out) {
  PetscFunctionBeginUser;
  const char *name = dim == 2 ? "oscillating-droplet-2d" : "oscillating-droplet-3d";
  Simulation sim;
  PetscInt liquid, gas;
  PetscCall(sim.BeginCase(comm, name, dim, o.L / (dim == 2 ? 50 : 30),
                          {{"liquid", &liquid}, {"gas", &gas}}));
  const Real dx = sim.cfg.dx, L = o.L;
  const Real side[3] = {L, L, L};
  Real sigma;
  long long ntotal, nliq;
  PetscCall(PeriodicTwoPhaseBox(sim, name, dim, side, liquid, gas, &sigma, &ntotal));
  const Phase &pl = sim.materials.Get((int)liquid), &pg = sim.materials.Get((int)gas);
  const int n = (int)o.mode;
  const Real c[3] = {0.5 * L + 0.25 * dx, 0.5 * L + 0.25 * dx,
                     0.5 * L + 0.25 * dx};  // off the lattice's symmetry lines
  auto omega_of = [&](Real R) {
    return dim == 2 ? std::sqrt(n * (n * n - 1.0) * sigma / (R * R * R * (pl.rho0 + pg.rho0)))
                    : std::sqrt(n * (n + 1.0) * (n - 1.0) * (n + 2.0) * sigma /
                                (R * R * R * ((n + 1.0) * pl.rho0 + n * pg.rho0)));
  };
  const Real U = o.eps * o.R * omega_of(o.R);  // eps0 = U / (omega R)
  // the liquid (|r - c| < R), and the mode's velocity everywhere
  auto offset = [&](const Real *x, Real *r) {
    Real r2 = 0;
    for (int d = 0; d < 3; ++d) r[d] = d < dim ? x[d] - c[d] : 0, r2 += r[d] * r[d];
    return r2;
  };
  PetscCall(PaintPhase(
      sim, liquid,
      [&](const Real *x) {
        Real r[3];
        return offset(x, r) < o.R * o.R;
      },
      [&](const Real *x, Real *u) {
        Real r[3];
        offset(x, r);
        ModeVelocity(dim, n, o.R, sign * U, r, u);
      },
      &nliq));
  // R of the circle / sphere of the liquid's area / volume: the theory's radius
  const Real R = dim == 2 ? std::sqrt(nliq * dx * dx / M_PI)
                          : std::cbrt(3.0 * nliq * dx * dx * dx / (4.0 * M_PI));
  const Real omega = omega_of(R);
  PetscCall(
      capillary::DropMode(dim, n, R, {pl.rho0, pl.mu}, {pg.rho0, pg.mu}, sigma, &out->theory));
  PetscCall(PetscPrintf(comm,
                        "# %s: %lld particles (%lld liquid), dx = %.4e m, R = %.4e m = %.2f dx, "
                        "mode %d, eps0 = %+.3g (u = %.3e m/s); "
                        "Lamb omega = %.6e rad/s; two-fluid viscous mode omega = %.6e rad/s "
                        "(period %.6e s), gamma = %.4e 1/s; Oh = %.3e\n",
                        name, ntotal, nliq, (double)dx, (double)R, (double)(R / dx), n,
                        (double)(sign * o.eps), (double)U, (double)omega,
                        (double)out->theory.Omega(), (double)(2 * M_PI / out->theory.Omega()),
                        (double)out->theory.Gamma(),
                        (double)(pl.mu / std::sqrt(pl.rho0 * sigma * R))));
  PetscCall(sim.Prepare(2 * M_PI / omega * 3, std::max(U, std::sqrt(sigma / (pl.rho0 * R)))));
  PetscCall(AttachOutput(sim));
  sim.integrator.AddPostStepHook([&](Integrator &in) -> PetscErrorCode {
    PetscFunctionBeginUser;
    Real e;
    PetscCall(Amplitude(in.GetParticles(), dim, liquid, n, R, &e));
    if (in.Time() >= o.t_fit) out->t.push_back(in.Time()), out->eps.push_back(e);
    if (o.report_every > 0 && in.StepNumber() % o.report_every == 0)
      PetscCall(PetscPrintf(comm, "# %s step %d t = %.6e s eps = %.6e\n", name,
                            (int)in.StepNumber(), (double)in.Time(), (double)e));
    PetscFunctionReturn(0);
  });
  const double w0 = MPI_Wtime();
  PetscCall(sim.integrator.Solve());
  out->steps = (int)sim.integrator.StepNumber();
  out->wall = MPI_Wtime() - w0;
  PetscFunctionReturn(0);
}

// Lamb's mode against the runs: with -droplet_antisymmetric (default) two runs, started with
// +u and -u, and eps = (eps_+ - eps_-) / 2 on the first run's times (the second's linearly
// interpolated): what the lattice circle does by itself (its start-up, the lattice's own
// mode-n content) is even in u and cancels, the mode's linear response is odd and stays.
PetscErrorCode RunOscillatingDroplet(MPI_Comm comm, int dim) {
  PetscFunctionBeginUser;
  const char *name = dim == 2 ? "oscillating-droplet-2d" : "oscillating-droplet-3d";
  OscillationOptions o;
  PetscBool both = PETSC_TRUE;
  char series[PETSC_MAX_PATH_LEN] = "";
  PetscCall(ReadOscillationOptions(comm, name, dim, &o));
  PetscOptionsBegin(comm, nullptr, "Oscillating droplet", "impactsph");
  PetscCall(OptionsBool(
      "-droplet_antisymmetric",
      "Run +u and -u and keep the odd part of eps(t) (the lattice's own motion cancels)", name,
      both, &both, nullptr));
  PetscCall(
      OptionsString("-droplet_series",
                    "Write t, eps of the +u run, of the -u run and their odd part to this CSV file",
                    name, series, series, sizeof series, nullptr));
  PetscOptionsEnd();
  OscillationVerdict v;
  PetscCall(ReadOscillationVerdict(comm, name, &v));
  v.name = name, v.prefix = "capillary_", v.t_fit = o.t_fit;
  PetscCall(RunOscillationCase(
      comm, v, both, "-droplet_series", series,
      [&](Real sign, OscillationRun *run) { return Simulate(comm, dim, o, sign, run); }));
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RunOscillatingDroplet2D(MPI_Comm comm, RunOutcome *) {
  return RunOscillatingDroplet(comm, 2);
}
PetscErrorCode RunOscillatingDroplet3D(MPI_Comm comm, RunOutcome *) {
  return RunOscillatingDroplet(comm, 3);
}

}  // namespace impactsph
