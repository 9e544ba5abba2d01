// SPDX-License-Identifier: BSD-2-Clause
// The PETSc TS integration of eq. (4) on a periodic Taylor-Green flow (16x16, one phase) and
// the two-phase box: the default scheme (rk 3) and adapt ("sph"), the initial step against
// an independent evaluation of eq. (10), -ts_max_time honoured exactly, other TS schemes
// (rk 4, ssp) running to the same state, and second order in time of rk 2b at fixed dt
// (-ts_adapt_type none -ts_dt) against a 16x finer reference (and fourth order of rk 4);
// kick-drift-kick (-ts_type kdk): second order without viscosity, first order with it.
#include <petscts.h>

#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "periodic_box.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

using Options = std::vector<std::pair<std::string, std::string>>;

// Taylor-Green vortex of verification.md: L = 1, U = 1, rho = 1000, Re = U L / nu = 100, c = 10 U.
impactsph_test::BoxProblem TaylorGreen(int n) {
  impactsph_test::BoxProblem b;
  b.dim = 2;
  b.n = n;
  Phase f;
  f.name = "fluid";
  f.rho0 = 1000;
  f.mu = 10;  // nu = 1e-2 m^2/s
  f.c = 10;
  b.phases = {f};
  b.p_back = 0.05 * f.rho0 * f.c * f.c;
  b.init = impactsph_test::InitialVelocity::TaylorGreen;
  b.U = 1;
  return b;
}

struct Result {
  impactsph_test::State s;
  Real t = 0;
  PetscInt steps = 0;
  double seconds = 0;
};

PetscErrorCode SetOptions(const Options &opts, bool set) {
  PetscFunctionBeginUser;
  for (const auto &o : opts) {
    if (set)
      PetscCall(PetscOptionsSetValue(nullptr, o.first.c_str(),
                                     o.second.empty() ? nullptr : o.second.c_str()));
    else
      PetscCall(PetscOptionsClearValue(nullptr, o.first.c_str()));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Run(const impactsph_test::BoxProblem &b, const Options &opts, Real max_time,
                   Result *r) {
  PetscFunctionBeginUser;
  PetscCall(SetOptions(opts, true));
  Simulation sim;
  PetscCall(impactsph_test::SetupBox(PETSC_COMM_WORLD, b, &sim, max_time));
  PetscCall(SetOptions(opts, false));
  PetscLogDouble t0, t1;
  PetscCall(PetscTime(&t0));
  PetscCall(sim.integrator.Solve());
  PetscCall(PetscTime(&t1));
  r->seconds = t1 - t0;
  r->t = sim.integrator.Time();
  r->steps = sim.integrator.StepNumber();
  PetscCall(impactsph_test::GatherState(sim.particles, &r->s));
  PetscFunctionReturn(0);
}

// max |u - u_ref| over particles, by id (periodic positions compared through velocities).
double VelocityError(const Result &a, const Result &ref) {
  double e = 0;
  for (size_t k = 0; k < a.s.u.size(); ++k)
    e = std::max(e, (double)std::fabs(a.s.u[k] - ref.s.u[k]));
  return e;
}

// Position error with the periodic wrap undone (L = 1).
double PositionError(const Result &a, const Result &ref) {
  double e = 0;
  for (size_t k = 0; k < a.s.x.size(); ++k) {
    double d = a.s.x[k] - ref.s.x[k];
    d -= std::round(d);
    e = std::max(e, std::fabs(d));
  }
  return e;
}

// A program that sets up a case itself (no application main) gets PETSc's solver options
// checked by the Integrator: each bad value below is refused at set-up.
PetscErrorCode TestSolverOptionsChecked() {
  PetscFunctionBeginUser;
  const Options bad[] = {{{"-ts_dt", "-1"}},        {{"-ts_max_steps", "-3"}},
                         {{"-ts_max_time", "inf"}}, {{"-ts_adapt_dt_max", "0"}},
                         {{"-ksp_rtol", "2"}},      {{"-snes_max_it", "0"}},
                         {{"-ts_dt", "abc"}},       {{"-ts_monitor_solution_vtk", "a-%03d.vtu"}}};
  for (const Options &o : bad) {
    PetscCall(SetOptions(o, true));
    Simulation sim;
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
    const PetscErrorCode ierr =
        impactsph_test::SetupBox(PETSC_COMM_WORLD, TaylorGreen(8), &sim, 1.0);
    PetscCall(PetscPopErrorHandler());
    PetscCall(SetOptions(o, false));
    char what[160];
    std::snprintf(what, sizeof what, "%s %s is refused when a program sets up the case",
                  o[0].first.c_str(), o[0].second.c_str());
    CheckTrue(what, ierr == PETSC_ERR_ARG_OUTOFRANGE || ierr == PETSC_ERR_USER_INPUT ||
                        ierr == PETSC_ERR_SUP);
  }
  PetscFunctionReturn(0);
}

// -neighbour_verlet_skin defaults to 0.05 of R, and to 0 under -ts_type kdk (one evaluation per
// set of positions: candidates do not pay there); a given value holds under either.
PetscErrorCode TestVerletSkinDefault() {
  PetscFunctionBeginUser;
  struct Case {
    Options opts;
    Real skin;
    const char *what;
  } cases[] = {{{}, 0.05, "default -neighbour_verlet_skin 0.05 (rk)"},
               {{{"-ts_type", "kdk"}}, 0.0, "default -neighbour_verlet_skin 0 under -ts_type kdk"},
               {{{"-ts_type", "kdk"}, {"-neighbour_verlet_skin", "0.1"}},
                0.1,
                "-neighbour_verlet_skin 0.1 holds under -ts_type kdk"}};
  for (const Case &c : cases) {
    PetscCall(SetOptions(c.opts, true));
    Simulation sim;
    PetscCall(impactsph_test::SetupBox(PETSC_COMM_WORLD, TaylorGreen(8), &sim, 1.0));
    PetscCall(SetOptions(c.opts, false));
    CheckClose(c.what, sim.scheme.VerletSkin(), c.skin, 0);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode TestDefaults() {
  PetscFunctionBeginUser;
  Simulation sim;
  PetscCall(impactsph_test::SetupBox(PETSC_COMM_WORLD, TaylorGreen(16), &sim, 1.0));
  TS ts = sim.integrator.GetTS();
  TSType type;
  TSRKType rk;
  TSAdapt adapt;
  TSAdaptType atype;
  PetscCall(TSGetType(ts, &type));
  PetscCall(TSRKGetType(ts, &rk));
  PetscCall(TSGetAdapt(ts, &adapt));
  PetscCall(TSAdaptGetType(adapt, &atype));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "# default TS: -ts_type %s -ts_rk_type %s -ts_adapt_type %s\n", type, rk,
                        atype));
  CheckTrue("default -ts_type rk", std::string(type) == TSRK);
  CheckTrue("default -ts_rk_type 3 (three-stage third order)", std::string(rk) == TSRK3);
  CheckTrue("default -ts_adapt_type sph (eq. 10)", std::string(atype) == "sph");
  PetscFunctionReturn(0);
}

// The initial step after Setup against eq. (10) evaluated here, term by term, on the initial
// state: dt = min_a min(C1 h/(|u_a| + c), C2 h^2/nu_a, C3 sqrt(rho_a h^3/(2 pi sigma)), C4
// sqrt(h/|a_a|)).
PetscErrorCode TestInitialStep(const impactsph_test::BoxProblem &b, const Options &opts,
                               const char *label, int expect_term) {
  PetscFunctionBeginUser;
  PetscCall(SetOptions(opts, true));
  Simulation sim;
  PetscCall(impactsph_test::SetupBox(PETSC_COMM_WORLD, b, &sim, 1.0));
  PetscCall(SetOptions(opts, false));
  PetscReal dt_ts;
  PetscCall(TSGetTimeStep(sim.integrator.GetTS(), &dt_ts));
  const int dim = b.dim;
  PetscInt n;
  PetscCall(sim.particles.LocalSize(&n));
  Real *x, *u;
  PetscInt *phase;
  PetscCall(sim.particles.GetField(field::kPosition, &x));
  PetscCall(sim.particles.GetField(field::kVelocity, &u));
  PetscCall(sim.particles.GetField(field::kPhase, &phase));
  std::vector<Real> xs(x, x + (size_t)n * dim), us(u, u + (size_t)n * dim), a((size_t)n * dim);
  std::vector<PetscInt> ph(phase, phase + n);
  PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
  PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
  PetscCall(sim.particles.RestoreField(field::kPosition, &x));
  PetscCall(sim.scheme.Evaluate(xs.data(), us.data(), a.data()));
  const auto &rho = sim.scheme.Density();
  const Real *C = sim.integrator.Constants().C, h = sim.cfg.H();
  double dt[4] = {INFINITY, INFINITY, INFINITY, INFINITY}, gdt[4];
  for (PetscInt i = 0; i < n; ++i) {
    const Phase &p = b.phases[ph[i]];
    double s2 = 0, a2 = 0;
    for (int d = 0; d < dim; ++d) {
      s2 += us[dim * i + d] * us[dim * i + d];
      a2 += a[dim * i + d] * a[dim * i + d];
    }
    dt[0] = std::min(dt[0], C[0] * h / (std::sqrt(s2) + p.c));
    dt[1] = std::min(dt[1], C[1] * h * h * rho[i] / p.mu);
    if (b.sigma > 0)
      dt[2] = std::min(dt[2], C[2] * std::sqrt(rho[i] * h * h * h / (2 * M_PI * b.sigma)));
    dt[3] = std::min(dt[3], C[3] * std::sqrt(h / std::sqrt(a2)));
  }
  PetscCallMPI(MPI_Allreduce(dt, gdt, 4, MPI_DOUBLE, MPI_MIN, PETSC_COMM_WORLD));
  int term = 0;
  for (int k = 1; k < 4; ++k)
    if (gdt[k] < gdt[term]) term = k;
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "# %s: TSGetTimeStep = %.10e s; eq. (10) here: convection %.4e, viscosity "
                        "%.4e, surface tension %.4e, "
                        "acceleration %.4e s; integrator's binding term %d\n",
                        label, (double)dt_ts, gdt[0], gdt[1], gdt[2], gdt[3],
                        sim.integrator.LastLimit().binding));
  char what[200];
  std::snprintf(what, sizeof what, "%s: initial TS step == eq. (10) on the initial state", label);
  CheckClose(what, dt_ts, gdt[term], 1e-14 * gdt[term]);
  std::snprintf(what, sizeof what, "%s: binding term %d (expected %d), integrator reports %d",
                label, term, expect_term, sim.integrator.LastLimit().binding);
  CheckTrue(what, term == expect_term && sim.integrator.LastLimit().binding == expect_term);
  PetscFunctionReturn(0);
}

PetscErrorCode TestMaxTimeAndSchemes() {
  PetscFunctionBeginUser;
  const impactsph_test::BoxProblem tg = TaylorGreen(16);
  const Real T = 0.0123;  // not a multiple of any step
  Result r2, r4, rs, ref;
  PetscCall(Run(tg, {{"-ts_max_time", "0.0123"}}, 1.0, &r2));
  PetscCall(Run(tg, {{"-ts_max_time", "0.0123"}, {"-ts_rk_type", "4"}}, 1.0, &r4));
  PetscCall(Run(tg, {{"-ts_max_time", "0.0123"}, {"-ts_type", "ssp"}}, 1.0, &rs));
  PetscCall(Run(tg, {{"-ts_max_time", "0.0123"}, {"-ts_adapt_type", "none"}, {"-ts_dt", "1.23e-5"}},
                1.0, &ref));
  struct Row {
    const char *name;
    const Result *r;
  };
  for (const Row &row : {Row{"rk 2b (sph)", &r2}, Row{"rk 4 (sph)", &r4}, Row{"ssp (sph)", &rs},
                         Row{"rk 2b dt = T/1000", &ref}}) {
    PetscCall(PetscPrintf(
        PETSC_COMM_WORLD,
        "# %-18s: %4d steps in %.2f s, t_end - T = %.3e s, max|u - u_ref| = %.3e m/s\n", row.name,
        (int)row.r->steps, row.r->seconds, (double)(row.r->t - T), VelocityError(*row.r, ref)));
    char what[160];
    std::snprintf(what, sizeof what, "%s: final time == -ts_max_time %.4g s", row.name, (double)T);
    CheckClose(what, row.r->t, T, 0);
  }
  // rk 4 and ssp reach the state of rk 2b: same flow, within rk 2b's own time error.
  const double e2 = VelocityError(r2, ref), e4 = VelocityError(r4, ref),
               es = VelocityError(rs, ref);
  CheckTrue("rk 2b at the eq. (10) step: max|u - u_ref| < 1e-3 U", e2 < 1e-3);
  CheckTrue("rk 4 at the eq. (10) step: closer to the reference than rk 2b", e4 < e2);
  CheckTrue("ssp: max|u - u_ref| < 1e-3 U", es < 1e-3);
  PetscFunctionReturn(0);
}

PetscErrorCode TestOrder(const char *rk_type, int order_expected, double min_order, Real mu = -1,
                         std::vector<int> N = {16, 32, 64}) {
  PetscFunctionBeginUser;
  impactsph_test::BoxProblem tg = TaylorGreen(16);
  if (mu >= 0) tg.phases[0].mu = mu;
  const bool kdk = std::string(rk_type) == "kdk";
  const Real T = 0.04;
  const int Nref = 16 * N.back();
  auto opts = [&](int steps, const char *type) {
    char dt[32];
    std::snprintf(dt, sizeof dt, "%.17g", (double)(T / steps));
    if (kdk)
      return Options{{"-ts_type", "kdk"},
                     {"-ts_adapt_type", "none"},
                     {"-ts_dt", dt},
                     {"-ts_max_time", "0.04"}};
    return Options{{"-ts_type", "rk"},
                   {"-ts_rk_type", type},
                   {"-ts_adapt_type", "none"},
                   {"-ts_dt", dt},
                   {"-ts_max_time", "0.04"}};
  };
  Result ref;  // same scheme, 16x finer than the finest N
  PetscCall(Run(tg, opts(Nref, rk_type), 1.0, &ref));
  std::vector<double> eu, ex;
  for (int steps : N) {
    Result r;
    PetscCall(Run(tg, opts(steps, rk_type), 1.0, &r));
    eu.push_back(VelocityError(r, ref));
    ex.push_back(PositionError(r, ref));
    char what[160];
    std::snprintf(what, sizeof what, "rk %s N = %d: %d steps to t = T", rk_type, steps, steps);
    CheckTrue(what, r.steps == steps && std::fabs(r.t - T) < 1e-15);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "# rk %s: N = %4d dt = %.3e s: max|u - u_ref| = %.3e m/s, max|x - x_ref| "
                          "= %.3e m (%.2f s)\n",
                          rk_type, steps, (double)(T / steps), eu.back(), ex.back(), r.seconds));
  }
  for (size_t k = 1; k < N.size(); ++k) {
    const double ou = std::log2(eu[k - 1] / eu[k]), ox = std::log2(ex[k - 1] / ex[k]);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "# rk %s: observed order N = %d -> %d: velocity %.3f, position %.3f\n",
                          rk_type, N[k - 1], N[k], ou, ox));
    char what[160];
    std::snprintf(what, sizeof what, "rk %s: velocity order N = %d -> %d > %.1f (expected %d)",
                  rk_type, N[k - 1], N[k], min_order, order_expected);
    CheckTrue(what, ou > min_order && ou < order_expected + 0.5);
    std::snprintf(what, sizeof what, "rk %s: position order N = %d -> %d > %.1f (expected %d)",
                  rk_type, N[k - 1], N[k], min_order, order_expected);
    CheckTrue(what, ox > min_order && ox < order_expected + 0.5);
  }
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscCall(TestDefaults());
  PetscCall(TestSolverOptionsChecked());
  PetscCall(TestVerletSkinDefault());
  // Two-phase box with surface tension: convection binds by default; with C1 = 2 and
  // C4 = 0.01 the acceleration term of the random flow binds.
  impactsph_test::BoxProblem box = impactsph_test::TwoPhaseBox(1.0);
  PetscCall(TestInitialStep(box, {}, "two-phase box, default C", kConvection));
  PetscCall(TestInitialStep(box, {{"-ts_sph_C1", "2"}, {"-ts_sph_C4", "0.01"}},
                            "two-phase box, C1 = 2, C4 = 0.01", kAcceleration));
  PetscCall(TestInitialStep(box, {{"-ts_sph_C1", "2"}, {"-ts_sph_C3", "0.01"}},
                            "two-phase box, C1 = 2, C3 = 0.01", kSurfaceTension));
  PetscCall(TestInitialStep(TaylorGreen(16), {{"-ts_sph_C2", "0.001"}}, "Taylor-Green, C2 = 0.001",
                            kViscosity));
  PetscCall(TestMaxTimeAndSchemes());
  PetscCall(TestOrder("2b", 2, 1.8));
  PetscCall(TestOrder("4", 4, 3.6));  // control: the study tells the orders apart
  PetscCall(TestOrder("kdk", 2, 1.8,
                      0.0));  // kick-drift-kick: the leapfrog, second order without viscosity
  // with it the half-step velocity makes the viscous term first order: 1.57, 1.30 from N = 16
  // to 64 (measured), the second-order pressure part fading; from N = 32 to 128 below 1.5
  PetscCall(TestOrder("kdk", 1, 0.9, -1, {32, 64, 128}));
  const int rc = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return rc;
}
