// SPDX-License-Identifier: BSD-2-Clause
// Conservation in a periodic two-phase box (no walls, no gravity): 2D 24x24 lattice with a
// disc of a lighter, less viscous phase (rho ratio 10, mu ratio 100) and random velocities
// seeded by particle id, 200 steps with the step of eq. (10): the default integrator (rk 3)
// for sigma = 0, rk 2b for sigma > 0 (below).
// - Linear momentum: the pressure and viscous forces (5a, 5b) are pairwise antisymmetric,
//   so sum_a m_a u_a is conserved to round-off (sigma = 0). The CSF surface tension (5c)
//   is not pairwise: with sigma > 0 the momentum changes by its net impulse, which is
//   predicted exactly from the scheme's own colour gradient and curvature (rk 2b updates
//   with its last stage only, U+ = U + dt F(U*)), and the residual is round-off.
// - Mass: every particle keeps its mass (eq. 3): count, per-id masses and per-phase sums
//   are identical bitwise.
#include <petscsys.h>

#include <cmath>
#include <cstring>

#include "check.hpp"
#include "periodic_box.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

struct Drift {
  double max_rel = 0;     // max over steps of |P(t) - P(0) - J_st(t)| / sum m |u|(0)
  double max_raw = 0;     // max over steps of |P(t) - P(0)| / sum m |u|(0)
  Real J[3] = {0, 0, 0};  // net surface-tension impulse sum_steps dt sum_a V_a f_st,a [kg m/s]
  double J_abs = 0;       // sum_steps dt sum_a V_a |f_st,a| [kg m/s]
  Real t_prev = 0;
};

// dt sum_a V_a f_st,a of the step just taken, from the last (midpoint) stage evaluation, which
// alone defines the rk 2b update. Both phases share sigma, so f_st = -sigma kappa grad C (5c).
PetscErrorCode AddSurfaceTensionImpulse(Integrator &in, Real sigma, Drift *dr) {
  PetscFunctionBeginUser;
  const Real t = in.Time(), dt = t - dr->t_prev;
  dr->t_prev = t;
  if (sigma <= 0) PetscFunctionReturn(0);
  const Scheme &sc = in.GetScheme();
  const int dim = in.GetDomain().Dim();
  const SurfaceTension &st = sc.Find<SurfaceTensionTerm>()->Model();
  const auto &g = st.ColourGradient();
  const auto &kappa = st.Curvature();
  const auto &V = sc.Volume();  // same (pre-migration) order as the surface-tension arrays
  Real loc[4] = {0, 0, 0, 0}, glob[4];
  for (size_t i = 0; i < kappa.size(); ++i) {
    Real f2 = 0;
    for (int d = 0; d < dim; ++d) {
      const Real f = -sigma * kappa[i] * g[dim * i + d];
      loc[d] += V[i] * f;
      f2 += f * f;
    }
    loc[3] += V[i] * std::sqrt(f2);
  }
  PetscCallMPI(MPI_Allreduce(loc, glob, 4, MPIU_REAL, MPI_SUM, in.GetParticles().Comm()));
  for (int d = 0; d < 3; ++d) dr->J[d] += dt * glob[d];
  dr->J_abs += dt * glob[3];
  PetscFunctionReturn(0);
}

PetscErrorCode Run(Real sigma, int steps, double tol) {
  PetscFunctionBeginUser;
  MPI_Comm comm = PETSC_COMM_WORLD;
  char value[16];
  std::snprintf(value, sizeof value, "%d", steps);
  PetscCall(PetscOptionsSetValue(nullptr, "-ts_max_steps", value));
  // the CSF impulse is predicted from the one stage that makes an rk 2b update
  if (sigma > 0) PetscCall(PetscOptionsSetValue(nullptr, "-ts_rk_type", "2b"));
  const impactsph_test::BoxProblem b = impactsph_test::TwoPhaseBox(sigma);
  Simulation sim;
  PetscCall(impactsph_test::SetupBox(comm, b, &sim, 1e9));
  PetscCall(PetscOptionsClearValue(nullptr, "-ts_max_steps"));
  PetscCall(PetscOptionsClearValue(nullptr, "-ts_rk_type"));
  impactsph_test::State s0, s1;
  PetscCall(impactsph_test::GatherState(sim.particles, &s0));
  Real P0[3], scale0;
  PetscCall(impactsph_test::Momentum(sim.particles, P0, &scale0));
  Drift drift;
  sim.integrator.AddPostStepHook([&](Integrator &in) -> PetscErrorCode {
    PetscFunctionBeginUser;
    Real P[3], sc;
    PetscCall(AddSurfaceTensionImpulse(in, b.sigma, &drift));
    PetscCall(impactsph_test::Momentum(in.GetParticles(), P, &sc));
    double e = 0, raw = 0;
    for (int d = 0; d < b.dim; ++d) {
      e += (P[d] - P0[d] - drift.J[d]) * (P[d] - P0[d] - drift.J[d]);
      raw += (P[d] - P0[d]) * (P[d] - P0[d]);
    }
    drift.max_rel = std::max(drift.max_rel, std::sqrt(e) / scale0);
    drift.max_raw = std::max(drift.max_raw, std::sqrt(raw) / scale0);
    PetscFunctionReturn(0);
  });
  PetscLogDouble t0, t1;
  PetscCall(PetscTime(&t0));
  PetscCall(sim.integrator.Solve());
  PetscCall(PetscTime(&t1));
  PetscCall(impactsph_test::GatherState(sim.particles, &s1));
  Real P1[3], scale1;
  PetscCall(impactsph_test::Momentum(sim.particles, P1, &scale1));
  const PetscInt nsteps = sim.integrator.StepNumber();
  PetscInt nheavy = 0;
  for (PetscInt p : s0.phase) nheavy += p == 0;
  PetscCall(PetscPrintf(
      comm,
      "# sigma = %g N/m: %d particles (%d heavy, %d light), %d steps to t = %.4e s in %.2f s; "
      "|P(0)| / sum m|u| = %.3e, sum m|u| (end / start) = %.4f; over the steps, / sum m|u|(0): "
      "max |P(t) - P(0)| = %.3e, surface-tension impulse: net |J_st| = %.3e, sum |f_st| dt = %.3e; "
      "max |P(t) - P(0) - J_st(t)| = %.3e\n",
      (double)sigma, (int)s0.id.size(), (int)nheavy, (int)(s0.id.size() - nheavy), (int)nsteps,
      (double)sim.integrator.Time(), t1 - t0, std::sqrt(P0[0] * P0[0] + P0[1] * P0[1]) / scale0,
      scale1 / scale0, drift.max_raw,
      std::sqrt(drift.J[0] * drift.J[0] + drift.J[1] * drift.J[1]) / scale0, drift.J_abs / scale0,
      drift.max_rel));
  char what[200];
  std::snprintf(what, sizeof what, "sigma=%g: %d steps taken", (double)sigma, steps);
  CheckTrue(what, nsteps == steps);
  // The flow must be doing something: viscosity and pressure waves change sum m|u|.
  std::snprintf(what, sizeof what, "sigma=%g: the flow evolved (sum m|u| changed by > 1%%)",
                (double)sigma);
  CheckTrue(what, std::fabs(scale1 / scale0 - 1) > 0.01);
  std::snprintf(what, sizeof what, "sigma=%g: max_t |P(t) - P(0) - J_st(t)| / sum m|u|(0)",
                (double)sigma);
  CheckClose(what, drift.max_rel, 0.0, tol);
  if (sigma > 0) {  // the surface-tension force acted: the prediction is not trivially zero
    std::snprintf(what, sizeof what,
                  "sigma=%g: surface tension changed the momentum (|J_st| > 1e6 x tolerance)",
                  (double)sigma);
    CheckTrue(what,
              std::sqrt(drift.J[0] * drift.J[0] + drift.J[1] * drift.J[1]) / scale0 > 1e6 * tol);
  }
  // Mass: same particles, each with its mass bitwise; per-phase sums in id order therefore equal.
  std::snprintf(what, sizeof what, "sigma=%g: particle count unchanged (%d)", (double)sigma,
                (int)s0.id.size());
  CheckTrue(what, s0.id.size() == s1.id.size() && s0.id == s1.id);
  bool same_mass = s0.m.size() == s1.m.size() &&
                   std::memcmp(s0.m.data(), s1.m.data(), s0.m.size() * sizeof(Real)) == 0;
  bool same_phase = s0.phase == s1.phase;
  std::snprintf(what, sizeof what, "sigma=%g: every particle keeps its mass and phase (bitwise)",
                (double)sigma);
  CheckTrue(what, same_mass && same_phase);
  for (int ph = 0; ph < 2; ++ph) {
    Real m0 = 0, m1 = 0;
    for (size_t k = 0; k < s0.m.size(); ++k)
      if (s0.phase[k] == ph) m0 += s0.m[k];
    for (size_t k = 0; k < s1.m.size(); ++k)
      if (s1.phase[k] == ph) m1 += s1.m[k];
    std::snprintf(what, sizeof what, "sigma=%g: phase %d mass %.17g kg unchanged bitwise",
                  (double)sigma, ph, (double)m0);
    CheckTrue(what, std::memcmp(&m0, &m1, sizeof(Real)) == 0);
  }
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscCall(Run(0.0, 200, 1e-14));  // measured ~1e-16
  PetscCall(Run(1.0, 200, 1e-14));
  const int rc = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return rc;
}
