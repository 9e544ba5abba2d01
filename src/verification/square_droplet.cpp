// SPDX-License-Identifier: BSD-2-Clause
// Square (cube) droplet relaxing to a circle (sphere) under surface tension (verification.md):
// fluid 'liquid' inside fluid 'gas', both at rest, no gravity, periodic box. Once settled the
// pressure jump is the Laplace pressure dp = sigma / R (2D), 2 sigma / R (3D), R from the
// conserved area / volume of the square / cube.
#include <cmath>
#include <vector>

#include "impactsph/cases/setup.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/verification/cases.hpp"
#include "impactsph/verification/verify.hpp"

namespace impactsph {

namespace {

struct DropletStats {
  Real p_in = 0, p_out = 0;  // mean pressures away from the interface [Pa]
  long long n_in = 0, n_out = 0;
  Real umax = 0;  // max |u| over all fluid particles [m/s]
  Real centre[3] = {0, 0, 0};
};

// Pressures of the liquid inside |r - c| < R - margin and of the gas outside R + margin,
// c the liquid's centre of mass (the droplet does not cross the periodic boundary).
PetscErrorCode Measure(const Particles &particles, int dim, PetscInt liquid, Real R, Real margin,
                       DropletStats *st) {
  PetscFunctionBeginUser;
  MPI_Comm comm = particles.Comm();
  PetscInt n;
  Real *x, *u, *p;
  PetscInt *ph;
  PetscCall(particles.LocalSize(&n));
  PetscCall(particles.GetField(field::kPosition, &x));
  PetscCall(particles.GetField(field::kVelocity, &u));
  PetscCall(particles.GetField(field::kPressure, &p));
  PetscCall(particles.GetField(field::kPhase, &ph));
  Real loc[4] = {0, 0, 0, 0}, glob[4];
  for (PetscInt i = 0; i < n; ++i)
    if (ph[i] == liquid) {
      for (int d = 0; d < dim; ++d) loc[d] += x[dim * i + d];
      loc[3] += 1;
    }
  PetscCallMPI(MPI_Allreduce(loc, glob, 4, MPIU_REAL, MPI_SUM, comm));
  for (int d = 0; d < dim; ++d) st->centre[d] = glob[d] / glob[3];
  Real sums[4] = {0, 0, 0, 0}, gsums[4], umax = 0;
  for (PetscInt i = 0; i < n; ++i) {
    Real r2 = 0, u2 = 0;
    for (int d = 0; d < dim; ++d) {
      r2 += (x[dim * i + d] - st->centre[d]) * (x[dim * i + d] - st->centre[d]);
      u2 += u[dim * i + d] * u[dim * i + d];
    }
    umax = std::max(umax, std::sqrt(u2));
    const Real r = std::sqrt(r2);
    if (ph[i] == liquid && r < R - margin) {
      sums[0] += p[i];
      sums[1] += 1;
    } else if (ph[i] != liquid && r > R + margin) {
      sums[2] += p[i];
      sums[3] += 1;
    }
  }
  PetscCall(particles.RestoreField(field::kPhase, &ph));
  PetscCall(particles.RestoreField(field::kPressure, &p));
  PetscCall(particles.RestoreField(field::kVelocity, &u));
  PetscCall(particles.RestoreField(field::kPosition, &x));
  PetscCallMPI(MPI_Allreduce(sums, gsums, 4, MPIU_REAL, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(&umax, &st->umax, 1, MPIU_REAL, MPI_MAX, comm));
  st->n_in = (long long)gsums[1];
  st->n_out = (long long)gsums[3];
  st->p_in = gsums[1] > 0 ? gsums[0] / gsums[1] : NAN;
  st->p_out = gsums[3] > 0 ? gsums[2] / gsums[3] : NAN;
  PetscFunctionReturn(0);
}

struct SquareOptions {
  Real L = 1.0, a = 0.3, tol = 0.1, margin_over_h = 3.0,
       settle_fraction = 0.5;  // [m], [m], [-], [h], [-]
  PetscInt report_every = 0;
};

PetscErrorCode ReadSquareOptions(MPI_Comm comm, const char *name, SquareOptions *o) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Square droplet", "impactsph");
  PetscCall(OptionsReal("-box_length", "Side of the periodic box [m]", name, o->L, &o->L, nullptr));
  PetscCall(OptionsReal("-droplet_side", "Side a of the initial square / cube of liquid [m]", name,
                        o->a, &o->a, nullptr));
  PetscCall(OptionsReal("-droplet_margin_over_h",
                        "Pressures are averaged farther than this from r = R, in h [-]", name,
                        o->margin_over_h, &o->margin_over_h, nullptr));
  PetscCall(
      OptionsReal("-droplet_settle_fraction",
                  "dp is time-averaged (max|u| maximised) over this last fraction of the run [-]",
                  name, o->settle_fraction, &o->settle_fraction, nullptr));
  PetscCall(OptionsInt("-droplet_report_every", "Print t, dp, max|u| every N steps (0: never)",
                       name, o->report_every, &o->report_every, nullptr));
  PetscCall(OptionsReal("-verify_tolerance", "Tolerance on |dp - dp_Laplace| / dp_Laplace [-]",
                        name, o->tol, &o->tol, nullptr));
  PetscOptionsEnd();
  PetscCall(CheckTolerance(comm, "-verify_tolerance", o->tol));
  PetscCheck(IsFinitePositive(o->L), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-box_length must be finite and > 0 m, got %g", (double)o->L);
  PetscCheck(o->a > 0 && o->a < o->L, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-droplet_side must be in (0, -box_length), got %g", (double)o->a);
  PetscCheck(o->margin_over_h >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-droplet_margin_over_h must be >= 0, got %g", (double)o->margin_over_h);
  PetscCheck(o->settle_fraction > 0 && o->settle_fraction <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-droplet_settle_fraction must be in (0, 1], got %g", (double)o->settle_fraction);
  PetscCheck(o->report_every >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-droplet_report_every must be >= 0, got %d", (int)o->report_every);
  PetscFunctionReturn(0);
}

// The case as set up: its phases, R of the circle (sphere) of the square's area (volume), the
// Laplace pressure jump, the capillary velocity, the margin about r = R.
struct SquareCase {
  const char *name;
  int dim;
  PetscInt liquid = -1, gas = -1;
  Real sigma = 0, R = 0, dp_exact = 0, u_cap = 0, margin = 0;
};

// The box of both fluids with the square (cube) of liquid near its centre. Collective.
PetscErrorCode SetupSquare(MPI_Comm comm, const SquareOptions &o, Simulation &sim, SquareCase *c) {
  PetscFunctionBeginUser;
  const char *name = c->name;
  const int dim = c->dim;
  const Real L = o.L, a = o.a;
  PetscCall(sim.BeginCase(comm, name, dim, L / (dim == 2 ? 50 : 30),
                          {{"liquid", &c->liquid}, {"gas", &c->gas}}));
  const Real dx = sim.cfg.dx, h = sim.cfg.H();
  const Real side[3] = {L, L, L};
  long long ntotal;
  PetscCall(PeriodicTwoPhaseBox(sim, name, dim, side, c->liquid, c->gas, &c->sigma, &ntotal));
  // The square snapped to whole lattice cells near the box centre: its area (volume) is
  // exactly that of its particles, na^dim dx^dim.
  const long long na = std::llround(a / dx);
  PetscCheck(na >= 2, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-droplet_side %g m holds fewer than 2 particles of -dx %g m", (double)a, (double)dx);
  const Real a_lat = na * dx, sq_lo = std::round((0.5 * L - 0.5 * a_lat) / dx) * dx;
  // the square (cube) of liquid: the lattice particles inside [sq_lo, sq_lo + a_lat)^dim
  PetscCall(PaintPhase(
      sim, c->liquid,
      [&](const Real *x) {
        bool inside = true;
        for (int d = 0; d < dim; ++d) inside = inside && x[d] > sq_lo && x[d] < sq_lo + a_lat;
        return inside;
      },
      nullptr, nullptr));
  // R of the circle / sphere of the same area / volume.
  const Real R = dim == 2 ? a_lat / std::sqrt(M_PI) : a_lat * std::cbrt(3.0 / (4.0 * M_PI));
  const Real sigma = c->sigma;
  c->R = R;
  c->dp_exact = (dim - 1) * sigma / R;
  // Capillary velocity scale sqrt(sigma / (rho R)) for c >= 10 u_max (eqs. 8-9 report).
  const Phase &pl = sim.materials.Get((int)c->liquid), &pg = sim.materials.Get((int)c->gas);
  c->u_cap = std::sqrt(sigma / (std::min(pl.rho0, pg.rho0) * R));
  c->margin = o.margin_over_h * h;
  PetscCall(PetscPrintf(
      comm,
      "# %s: %lld particles, dx = %.4e m, square side %.4e m (%lld dx; -droplet_side %.4e m), "
      "R = %.4e m = %.2f dx, Laplace dp = %.4e Pa, capillary velocity %.3e m/s, Oh = %.3e\n",
      name, ntotal, (double)dx, (double)a_lat, na, (double)a, (double)R, (double)(R / dx),
      (double)c->dp_exact, (double)c->u_cap, (double)(pl.mu / std::sqrt(pl.rho0 * sigma * R))));
  PetscFunctionReturn(0);
}

// Time averages over the last settle fraction of the run, from t_settle on (the droplet keeps
// a slowly damped capillary oscillation and acoustic noise).
struct SettledAverages {
  Real t_settle = 0;
  Real dp = 0, t = 0, max_u = 0, t_prev = 0;  // integral of dp dt, its span, max|u|
};

// The process after every step that sums the averages and prints every -droplet_report_every
// steps.
void AttachSettling(MPI_Comm comm, Simulation &sim, const SquareOptions &o, const SquareCase &c,
                    SettledAverages *avg) {
  const PetscInt report_every = o.report_every;
  sim.integrator.AddPostStepHook([comm, report_every, &c, avg](Integrator &in) -> PetscErrorCode {
    PetscFunctionBeginUser;
    const Real t = in.Time(), t_settle = avg->t_settle;
    const bool report = report_every > 0 && in.StepNumber() % report_every == 0;
    if (t > t_settle || report) {
      DropletStats st;
      PetscCall(Measure(in.GetParticles(), c.dim, c.liquid, c.R, c.margin, &st));
      if (t > t_settle) {
        avg->dp += (st.p_in - st.p_out) * (t - std::max(avg->t_prev, t_settle));
        avg->t += t - std::max(avg->t_prev, t_settle);
        avg->max_u = std::max(avg->max_u, st.umax);
      }
      if (report)
        PetscCall(PetscPrintf(
            comm, "# %s step %d t = %.4e s: dp = %.4e Pa (%.4f of Laplace), max|u| = %.3e m/s\n",
            c.name, (int)in.StepNumber(), (double)t, (double)(st.p_in - st.p_out),
            (double)((st.p_in - st.p_out) / c.dp_exact), (double)st.umax));
    }
    avg->t_prev = t;
    PetscFunctionReturn(0);
  });
}

// The pressures at the end, the spurious velocities, and the check of the time-averaged jump
// against Laplace's. wall: the solve's wall time [s].
PetscErrorCode ReportSquare(MPI_Comm comm, Simulation &sim, const SquareOptions &o,
                            const SquareCase &c, const SettledAverages &avg, double wall) {
  PetscFunctionBeginUser;
  const char *name = c.name;
  const Real margin_over_h = o.margin_over_h;
  DropletStats st;
  PetscCall(Measure(sim.particles, c.dim, c.liquid, c.R, c.margin, &st));
  const Real dp = st.p_in - st.p_out;
  PetscCall(PetscPrintf(comm,
                        "# %s: t = %.4e s, %d steps, %.2f s wall; inner liquid %lld particles (r < "
                        "R - %.1f h), gas %lld "
                        "(r > R + %.1f h); p_in = %.6e Pa, p_out = %.6e Pa\n",
                        name, (double)sim.integrator.Time(), (int)sim.integrator.StepNumber(), wall,
                        st.n_in, (double)margin_over_h, st.n_out, (double)margin_over_h,
                        (double)st.p_in, (double)st.p_out));
  PetscCall(PetscPrintf(
      comm,
      "# %s: spurious velocity max|u| = %.4e m/s at the end, %.4e m/s over the last %.0f%% of the "
      "run "
      "(%.3e and %.3e of the capillary velocity); time-averaged dp = %.6e Pa (%.4f of Laplace)\n",
      name, (double)st.umax, (double)avg.max_u, (double)(100 * o.settle_fraction),
      (double)(st.umax / c.u_cap), (double)(avg.max_u / c.u_cap),
      (double)(avg.t > 0 ? avg.dp / avg.t : NAN),
      (double)(avg.t > 0 ? avg.dp / avg.t / c.dp_exact : NAN)));
  PetscCheck(st.n_in > 0 && st.n_out > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "%s: no particle farther than %g h from the interface inside (%lld) or outside "
             "(%lld): refine -dx or lower "
             "-droplet_margin_over_h",
             name, (double)margin_over_h, st.n_in, st.n_out);
  // The check uses the time average: a box acoustic mode (period L/c) keeps the
  // instantaneous dp oscillating by ~15% long after the droplet has settled.
  VerifyReport report(comm, name);
  PetscCall(
      report.Check("laplace_pressure_jump", avg.t > 0 ? avg.dp / avg.t : NAN, c.dp_exact, o.tol));
  PetscCall(report.Report("laplace_pressure_jump_final", dp, c.dp_exact, o.tol));
  PetscCall(report.Finish());
  PetscFunctionReturn(0);
}

// The case in order: box and square, the run with the time averages, the report.
PetscErrorCode RunSquareDroplet(MPI_Comm comm, int dim) {
  PetscFunctionBeginUser;
  Simulation sim;
  SquareOptions o;
  SquareCase c;
  c.name = dim == 2 ? "square-droplet-2d" : "square-droplet-3d";
  c.dim = dim;
  PetscCall(ReadSquareOptions(comm, c.name, &o));
  PetscCall(SetupSquare(comm, o, sim, &c));
  PetscCall(sim.Prepare(1.0, c.u_cap));
  PetscCall(AttachOutput(sim));  // -output_*, -checkpoint_* (cases/setup.hpp)
  PetscReal t_end;
  PetscCall(TSGetMaxTime(sim.integrator.GetTS(), &t_end));
  SettledAverages avg;
  avg.t_settle = (1.0 - o.settle_fraction) * t_end;
  AttachSettling(comm, sim, o, c, &avg);
  const double w0 = MPI_Wtime();
  PetscCall(sim.integrator.Solve());
  if (ListingOnly())
    PetscFunctionReturn(0);  // -help: set up for the listing, no step taken, nothing to check
  PetscCall(ReportSquare(comm, sim, o, c, avg, MPI_Wtime() - w0));
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RunSquareDroplet2D(MPI_Comm comm, RunOutcome *) { return RunSquareDroplet(comm, 2); }
PetscErrorCode RunSquareDroplet3D(MPI_Comm comm, RunOutcome *) { return RunSquareDroplet(comm, 3); }

}  // namespace impactsph
