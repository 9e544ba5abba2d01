// SPDX-License-Identifier: BSD-2-Clause
// Unit tests of the physics with hand-computable answers: the equation of state (7) and
// its inverse, the inter-particle viscosity (6), the Cleary factor K of eq. (5b) (lattice
// calibration checked by the full viscous operator on a periodic shear lattice, 2D and 3D),
// the time-step criterion (10) with each term made the binding one, and the errors of
// Materials::SetFromOptions for out-of-range values.
#include <petscsys.h>

#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "impactsph/cases/setup.hpp"
#include "impactsph/physics/eos.hpp"
#include "impactsph/physics/timestep.hpp"
#include "impactsph/physics/viscosity.hpp"
#include "periodic_box.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

void TestEquationOfState() {
  Phase w;
  w.rho0 = 1000;
  w.c = 10;
  w.gamma = 7;
  const Real p_back = 5000;
  // At rho0 the bracket of eq. (7) vanishes: p = p_back exactly.
  CheckTrue("eos(7): p(rho0) == p_back bitwise", EquationOfState(w, p_back, 1000.0) == p_back);
  // rho = 1.01 rho0: 1.01^7 = 1.07213535210701 (exact decimal), p = 1e5/7 * 0.07213535210701 +
  // 5000.
  CheckClose("eos(7): p(1.01 rho0), gamma 7 [Pa]", EquationOfState(w, p_back, 1010.0),
             6030.505030100143, 1e-12 * 6030.5);
  // gamma = 1: p = c^2 (rho - rho0) + p_back = 100 * (-10) + 5000.
  Phase lin = w;
  lin.gamma = 1;
  CheckClose("eos(7): gamma 1 is linear [Pa]", EquationOfState(lin, p_back, 990.0), 4000.0,
             1e-12 * 4000);
  // Inverse: rho(p(rho)) = rho over compression and expansion.
  double worst = 0;
  for (Real rho : {900.0, 950.0, 999.0, 1000.0, 1000.5, 1020.0, 1100.0}) {
    const Real back = DensityFromPressure(w, p_back, EquationOfState(w, p_back, rho));
    worst = std::max(worst, std::fabs(back / rho - 1));
  }
  CheckClose("eos(7): max |rho(p(rho))/rho - 1| over [900, 1100] kg/m^3", worst, 0.0, 1e-14);
  CheckTrue("eos(7): rho(p_back) == rho0 bitwise",
            DensityFromPressure(w, p_back, p_back) == 1000.0);
}

void TestInterParticleViscosity() {
  // Equal phases: 2 rho rho/(2 rho) (nu + nu)/2 = rho nu = mu.
  CheckClose("visc(6): equal phases give mu [Pa s]", InterParticleViscosity(1000, 1000, 1e-6, 1e-6),
             1e-3, 1e-18);
  // Water (1000, nu 1e-6) / air (1.2, nu 1.5e-5): 2*1000*1.2/1001.2 * 8e-6 = 1.9176987614862e-5 Pa
  // s.
  const Real wa = InterParticleViscosity(1000, 1.2, 1e-6, 1.5e-5);
  CheckClose("visc(6): water/air [Pa s]", wa, 1.9176987614862166e-05, 1e-12 * 1.9e-5);
  CheckTrue("visc(6): symmetric in (a, b) bitwise",
            wa == InterParticleViscosity(1.2, 1000, 1.5e-5, 1e-6));
}

// du/dt of the periodic shear u = (U sin(2 pi y), 0[, 0]) on an n^dim lattice of the unit box,
// through Scheme::Evaluate with the given -viscosity_K_mode; returns the least-squares ratio
// of du_x/dt to nu lap u_x = -nu (2 pi)^2 U sin(2 pi y), the largest |du_y/dt|, |du_z/dt|
// relative to max|nu lap u|, and the scheme's K.
struct ShearResult {
  double ratio = 0, cross = 0, predicted = 0, K = 0;
};

// The ratio the lattice must give: on a regular lattice with offsets o (units dx), the
// x-row sums of eq. (5b) reduce to du_x/dt = sin(k y) K nu V sum_o F o_x^2 dx^2 (1 - cos(k o_y dx))
// / (r^2 + eta^2).
double PredictedShearRatio(int dim, int n, double K, double eta_over_h) {
  const double dx = 1.0 / n, k = 2 * M_PI, eta2 = eta_over_h * eta_over_h * dx * dx;
  const QuinticKernel kern(dim, dx);
  double sumW = 0, S = 0;
  const int zl = dim == 3 ? 3 : 0;
  for (int oz = -zl; oz <= zl; ++oz)
    for (int oy = -3; oy <= 3; ++oy)
      for (int ox = -3; ox <= 3; ++ox) {
        const double r = dx * std::sqrt((double)(ox * ox + oy * oy + oz * oz));
        if (r >= kern.Support()) continue;
        sumW += kern.W(r);
        S += kern.F(r) * ox * ox * dx * dx * (1 - std::cos(k * oy * dx)) / (r * r + eta2);
      }
  // 1/rho_a = V / m = 1 / (rho0 dx^d sumW): nu of the scheme is mu / rho_a, not mu / rho0.
  return K * S / sumW / (-k * k) / (std::pow(dx, dim) * sumW);
}

PetscErrorCode ShearOnLattice(int dim, int n, const char *mode, ShearResult *res) {
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsSetValue(nullptr, "-viscosity_K_mode", mode));
  impactsph_test::BoxProblem b;
  b.dim = dim;
  b.n = n;
  Phase ph;
  ph.name = "fluid";
  ph.rho0 = 1000;
  ph.mu = 1e-3;
  ph.c = 10;
  b.phases = {ph};
  // p_back = 0: the lattice pressure (rho0 dx^d sum W ~ rho0 (1 - 1e-4)) is then a few Pa and the
  // summed pressure force (5a), zero by symmetry, leaves only 1e-12-level round-off.
  b.p_back = 0;
  b.init = impactsph_test::InitialVelocity::Shear;
  b.U = 1.0;
  const int grid[3] = {1, 1, 1};
  b.proc_grid = grid;
  Simulation sim;
  PetscCall(impactsph_test::SetupBox(PETSC_COMM_SELF, b, &sim, 1.0));
  PetscCall(PetscOptionsClearValue(nullptr, "-viscosity_K_mode"));
  PetscInt np;
  PetscCall(sim.particles.LocalSize(&np));
  Real *x, *u;
  PetscCall(sim.particles.GetField(field::kPosition, &x));
  PetscCall(sim.particles.GetField(field::kVelocity, &u));
  std::vector<Real> xs(x, x + (size_t)np * dim), us(u, u + (size_t)np * dim),
      dudt((size_t)np * dim);
  PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
  PetscCall(sim.particles.RestoreField(field::kPosition, &x));
  PetscCall(sim.scheme.Evaluate(xs.data(), us.data(), dudt.data()));
  const Real nu = ph.mu / ph.rho0, k = 2 * M_PI;
  double num = 0, den = 0, cross = 0, lapmax = 0;
  for (PetscInt i = 0; i < np; ++i) {
    const double lap = -nu * k * k * std::sin(k * xs[dim * i + 1]);
    num += dudt[dim * i] * lap;
    den += lap * lap;
    lapmax = std::max(lapmax, std::fabs(lap));
    for (int d = 1; d < dim; ++d) cross = std::max(cross, std::fabs((double)dudt[dim * i + d]));
  }
  res->ratio = num / den;
  res->cross = cross / lapmax;
  res->K = sim.scheme.Find<MomentumTerm>()->K();
  res->predicted = PredictedShearRatio(dim, n, res->K, sim.materials.EtaOverH());
  PetscFunctionReturn(0);
}

PetscErrorCode TestClearyFactor() {
  PetscFunctionBeginUser;
  CheckClose("K(5b) continuum 2D = 2(d+2)", ClearyFactorContinuum(2), 8.0, 0);
  CheckClose("K(5b) continuum 3D = 2(d+2)", ClearyFactorContinuum(3), 10.0, 0);
  // Lattice K exceeds the continuum one by the lattice shortfall of the moment A
  // (0.83 / 0.88 of -1/(d+2) at h = dx, eta = 0.1 h).
  const double k2 = ClearyFactorLattice(2, 1.0, 0.1), k3 = ClearyFactorLattice(3, 1.0, 0.1);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "# K lattice 2D = %.6f (continuum 8), 3D = %.6f (continuum 10)\n", k2, k3));
  CheckTrue("K(5b) lattice 2D in (8/0.86, 8/0.80)", k2 > 8 / 0.86 && k2 < 8 / 0.80);
  CheckTrue("K(5b) lattice 3D in (10/0.91, 10/0.85)", k3 > 10 / 0.91 && k3 < 10 / 0.85);

  // The discrete viscous operator on a shear lattice: ratio to nu lap u.
  struct Run {
    int dim, n;
  };
  double err_prev = 0;
  int n_prev = 0;
  for (const Run r : {Run{2, 20}, Run{2, 40}, Run{3, 12}, Run{3, 24}}) {
    ShearResult lat, con;
    PetscCall(ShearOnLattice(r.dim, r.n, "lattice", &lat));
    PetscCall(ShearOnLattice(r.dim, r.n, "continuum", &con));
    char what[160];
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "# shear %dD n = %d: du/dt / (nu lap u) lattice K %.6f -> %.6f "
                          "(predicted %.6f), continuum K %.1f -> %.6f; "
                          "max|du_y/dt| / max|nu lap u| = %.2e\n",
                          r.dim, r.n, lat.K, lat.ratio, lat.predicted, con.K, con.ratio,
                          lat.cross));
    // The measured operator is the lattice sum predicted by hand (catches any stray term).
    std::snprintf(what, sizeof what, "shear %dD n=%d: measured ratio == lattice-sum prediction",
                  r.dim, r.n);
    CheckClose(what, lat.ratio, lat.predicted, 1e-11);
    // Cross-stream: zero by symmetry up to the round-off of the pressure force, where the EOS
    // turns a density round-off eps rho0 into eps rho0 c^2 of pressure: scale eps c^2 / (h nu k^2
    // U).
    const double roundoff = 2.2e-16 * 100.0 / ((1.0 / r.n) * 1e-6 * 4 * M_PI * M_PI);
    std::snprintf(what, sizeof what,
                  "shear %dD n=%d: cross-stream du/dt = %.1f x round-off scale %.2e, < 50", r.dim,
                  r.n, lat.cross / roundoff, roundoff);
    CheckTrue(what, lat.cross < 50 * roundoff);
    // Lattice K: exact up to the O((k dx)^2) truncation: 1 - ratio < 0.125 (k dx)^2.
    const double kdx2 = std::pow(2 * M_PI / r.n, 2);
    std::snprintf(what, sizeof what,
                  "shear %dD n=%d lattice K: |1 - ratio| < 0.125 (k dx)^2 = %.4f", r.dim, r.n,
                  0.125 * kdx2);
    CheckTrue(what, std::fabs(1 - lat.ratio) < 0.125 * kdx2);
    // Continuum K: the same operator scaled by K_cont / K_lat, i.e. 17% (2D) / 12% (3D) weak.
    std::snprintf(what, sizeof what,
                  "shear %dD n=%d: continuum ratio / lattice ratio == K_cont / K_lat", r.dim, r.n);
    CheckClose(what, con.ratio / lat.ratio, con.K / lat.K, 1e-9);
    // At the finer n of each dimension the truncation error is < 1%: the continuum K is then
    // the 17% / 12% shortfall of the lattice moment.
    if (r.n == 40 || r.n == 24) {
      const double weak = 1 - con.ratio;
      std::snprintf(what, sizeof what, "shear %dD n=%d continuum K: too weak by %.1f%%, in %s",
                    r.dim, r.n, 100 * weak, r.dim == 2 ? "[15%, 19%]" : "[10%, 14%]");
      CheckTrue(what, r.dim == 2 ? weak > 0.15 && weak < 0.19 : weak > 0.10 && weak < 0.14);
    }
    // Order of the lattice-K truncation error between n and 2n.
    if (n_prev && r.n == 2 * n_prev) {
      const double order = std::log2(err_prev / std::fabs(1 - lat.ratio));
      PetscCall(
          PetscPrintf(PETSC_COMM_WORLD,
                      "# shear %dD: observed order of |1 - ratio| between n = %d and %d: %.3f\n",
                      r.dim, n_prev, r.n, order));
      std::snprintf(what, sizeof what, "shear %dD: |1 - ratio| falls at order 2 (+-0.1)", r.dim);
      CheckClose(what, order, 2.0, 0.1);
    }
    err_prev = std::fabs(1 - lat.ratio);
    n_prev = r.n;
  }
  PetscFunctionReturn(0);
}

void CheckStep(const char *what, const TimeStepLimit &l, double dt, int term) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "dt(10) %s: value [s]", what);
  CheckClose(buf, l.dt, dt, 1e-14 * dt);
  std::snprintf(buf, sizeof buf, "dt(10) %s: binding term is %d (got %d)", what, term, l.binding);
  CheckTrue(buf, l.binding == term);
}

void TestTimeStep() {
  const TimeStepConstants k;
  CheckTrue("dt(10): default C = {0.5, 0.125, 0.25, 0.5}",
            k.C[0] == 0.5 && k.C[1] == 0.125 && k.C[2] == 0.25 && k.C[3] == 0.5);
  const Real h = 1e-3, rho = 1000;
  // Convection: 0.5 h / (|u| + c) = 0.5e-3 / (2 + 8) = 5e-5 s; the others: nu 1e-6 -> 0.125 s,
  // sigma 1/(2 pi) -> 0.25 sqrt(rho h^3) = 2.5e-4 s, |a| 1 -> 0.5 sqrt(1e-3) = 0.0158 s.
  CheckStep("convection binds", ParticleTimeStep(k, h, 2, 8, 1e-6, rho, 1 / (2 * M_PI), 1), 5e-5,
            kConvection);
  // Viscosity: nu = 1 m^2/s -> 0.125 h^2 / nu = 1.25e-7 s.
  CheckStep("viscosity binds", ParticleTimeStep(k, h, 2, 8, 1.0, rho, 1 / (2 * M_PI), 1), 1.25e-7,
            kViscosity);
  // Surface tension: slow sound (c = 1e-3 -> 0.5 s), sigma = 1/(2 pi) -> 2.5e-4 s.
  CheckStep("surface tension binds", ParticleTimeStep(k, h, 0, 1e-3, 1e-6, rho, 1 / (2 * M_PI), 1),
            2.5e-4, kSurfaceTension);
  // Acceleration: |a| = 1e5 -> 0.5 sqrt(1e-3 / 1e5) = 5e-5 s.
  CheckStep("acceleration binds", ParticleTimeStep(k, h, 0, 1e-3, 1e-6, rho, 0, 1e5), 5e-5,
            kAcceleration);
  // Absent terms (nu = sigma = |a| = 0) are skipped: convection alone.
  CheckStep("only convection when nu = sigma = a = 0",
            ParticleTimeStep(k, h, 0, 1e-3, 0, rho, 0, 0), 0.5, kConvection);
  // The constants scale their own term: C1 = 0.25 halves the convective step.
  TimeStepConstants k2 = k;
  k2.C[0] = 0.25;
  CheckStep("C1 = 0.25", ParticleTimeStep(k2, h, 2, 8, 1e-6, rho, 0, 0), 2.5e-5, kConvection);
}

// Runs Materials::SetFromOptions with the given options set (and cleared afterwards);
// returns the error code and PETSc's message of the first error.
PetscErrorCode TryMaterials(const std::vector<std::pair<const char *, const char *>> &opts,
                            PetscErrorCode *ierr, std::string *message, Materials *out = nullptr) {
  PetscFunctionBeginUser;
  for (const auto &o : opts) PetscCall(PetscOptionsSetValue(nullptr, o.first, o.second));
  Materials m;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  *ierr = m.SetFromOptions(PETSC_COMM_SELF, 2);
  PetscCall(PetscPopErrorHandler());
  message->clear();
  if (*ierr) {
    const char *text = nullptr;
    char *specific = nullptr;
    PetscCall(PetscErrorMessage(*ierr, &text, &specific));
    if (specific) *message = specific;
  }
  for (const auto &o : opts) PetscCall(PetscOptionsClearValue(nullptr, o.first));
  if (out) *out = m;
  PetscFunctionReturn(0);
}

PetscErrorCode TestMaterialErrors() {
  PetscFunctionBeginUser;
  struct Bad {
    std::vector<std::pair<const char *, const char *>> opts;
    const char *names;  // the option the message must name
  };
  const std::vector<Bad> bad = {
      {{{"-phases", "fluid"}, {"-fluid_rho0", "-1"}}, "-fluid_rho0"},
      {{{"-phases", "fluid"}, {"-fluid_rho0", "0"}}, "-fluid_rho0"},
      {{{"-phases", "fluid"}, {"-fluid_mu", "-1e-3"}}, "-fluid_mu"},
      {{{"-phases", "fluid"}, {"-fluid_c", "0"}}, "-fluid_c"},
      {{{"-phases", "fluid"}, {"-fluid_gamma", "0.5"}}, "-fluid_gamma"},
      {{{"-phases", "fluid"}, {"-fluid_gamma", "11"}}, "-fluid_gamma"},
      {{{"-phases", "fluid"}, {"-p_back", "-1"}}, "-p_back"},
      {{{"-phases", "fluid"}, {"-viscosity_eta_over_h", "0"}}, "-viscosity_eta_over_h"},
      {{{"-phases", "fluid"}, {"-gravity", "1"}}, "-gravity"},
      {{{"-phases", "fluid"}, {"-gravity", "1,2,3"}}, "-gravity"},
      {{{"-phases", "gas,liquid"}, {"-sigma_gas_liquid", "-0.07"}}, "-sigma_gas_liquid"},
      {{{"-phases", "gas,liquid"}, {"-sigma_liquid_gas", "-0.07"}}, "-sigma_"},
      {{}, "-phases"},
  };
  for (const auto &b : bad) {
    PetscErrorCode ierr;
    std::string msg;
    PetscCall(TryMaterials(b.opts, &ierr, &msg));
    std::string what = "Materials: ";
    for (const auto &o : b.opts) what += std::string(o.first) + " " + o.second + " ";
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "# %s-> error %d: \"%s\"\n", what.c_str(), (int)ierr,
                          msg.c_str()));
    CheckTrue((what + "is an error").c_str(), ierr != 0);
    CheckTrue((what + "message names " + b.names).c_str(), msg.find(b.names) != std::string::npos);
  }
  // A valid set is read into the phases (either sigma order accepted).
  PetscErrorCode ierr;
  std::string msg;
  Materials m;
  PetscCall(TryMaterials({{"-phases", "gas,liquid"},
                          {"-liquid_rho0", "998"},
                          {"-liquid_mu", "1e-3"},
                          {"-gas_rho0", "1.2"},
                          {"-gas_gamma", "1.4"},
                          {"-sigma_liquid_gas", "0.072"},
                          {"-p_back", "100"},
                          {"-gravity", "0,-9.81"}},
                         &ierr, &msg, &m));
  CheckTrue("Materials: valid options accepted", ierr == 0);
  CheckTrue("Materials: two phases in -phases order",
            m.NumPhases() == 2 && m.Get(0).name == "gas" && m.Get(1).name == "liquid");
  if (m.NumPhases() == 2) {
    CheckClose("Materials: -liquid_rho0", m.Get(1).rho0, 998, 0);
    CheckClose("Materials: -gas_gamma", m.Get(0).gamma, 1.4, 0);
    CheckClose("Materials: -sigma_liquid_gas read as sigma(gas, liquid)", m.Sigma(0, 1), 0.072, 0);
    CheckClose("Materials: -p_back", m.BackgroundPressure(), 100, 0);
    CheckClose("Materials: -gravity y", m.Gravity()[1], -9.81, 0);
  }
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  TestEquationOfState();
  TestInterParticleViscosity();
  PetscCall(TestClearyFactor());
  TestTimeStep();
  PetscCall(TestMaterialErrors());
  const int rc = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return rc;
}
