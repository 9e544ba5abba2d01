// SPDX-License-Identifier: BSD-2-Clause
// Undamped acoustics: inviscid gas at rest in a periodic box (24 x 24 lattice), random
// particle velocities at Mach 1e-3, so every wavelength down to the particle scale is
// excited, over 20 acoustic crossings L/c with the step of eq. (10). The kinetic energy
// rises about 8.5x as the square lattice rearranges under the background pressure (the
// lattice artefact the packing of Section 2.3 removes); that rise is converged in dt (rk 4
// at C1 = 0.5 and 0.25 agree) and is the reference. The explicit midpoint rule (rk 2b)
// amplifies an undamped oscillation of frequency omega by |G|^2 = 1 + (omega dt)^4 / 4 per
// step: at the default C1 = 0.5 its kinetic energy grows far beyond the reference, at
// C1 = 0.25 it does not. Three-stage third-order RK (rk 3, stable on the imaginary axis up
// to |omega dt| = sqrt(3)) matches the reference at C1 = 0.5 for 3 evaluations per step
// (rk 2b needs 4 per the same time): why rk 3 is the default (seen first as sloshing gas in
// the impact domain). IMEX (-ts_type arkimex): with mu = 0 the implicit part is empty and
// the explicit tableau of each offered -ts_arkimex_type carries the acoustics alone, at the
// same C1 = 0.5 (the viscous bound, which IMEX drops from eq. 10, is absent here anyway).
#include <petscts.h>

#include <cmath>
#include <string>

#include "check.hpp"
#include "periodic_box.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

impactsph_test::BoxProblem Acoustic() {
  impactsph_test::BoxProblem b;
  b.dim = 2;
  b.n = 24;
  Phase g;
  g.name = "gas";
  g.rho0 = 1;
  g.mu = 0;  // inviscid: nothing but the time integrator can damp or amplify
  g.c = 100;
  b.phases = {g};
  b.p_back = 0.05 * g.rho0 * g.c * g.c;  // Gamma = 0.05 (eq. 9)
  b.init = impactsph_test::InitialVelocity::Random;
  b.U = 1e-3 * g.c;
  return b;
}

PetscErrorCode KineticEnergy(const Particles &p, Real *E) {
  PetscFunctionBeginUser;
  PetscInt n;
  Real *u, *m, loc = 0;
  PetscCall(p.LocalSize(&n));
  PetscCall(p.GetField(field::kVelocity, &u));
  PetscCall(p.GetField(field::kMass, &m));
  const int dim = p.Dim();
  for (PetscInt i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) loc += 0.5 * m[i] * u[dim * i + d] * u[dim * i + d];
  PetscCall(p.RestoreField(field::kMass, &m));
  PetscCall(p.RestoreField(field::kVelocity, &u));
  PetscCallMPI(MPI_Allreduce(&loc, E, 1, MPIU_REAL, MPI_SUM, p.Comm()));
  PetscFunctionReturn(0);
}

// Runs with -ts_rk_type rk (empty: the default; "arkimex:T": -ts_type arkimex
// -ts_arkimex_type T) and returns max over the run and final kinetic energy relative to the
// initial one.
PetscErrorCode Run(const char *rk, const char *C1, Real *peak, Real *final_ratio, PetscInt *steps) {
  PetscFunctionBeginUser;
  const std::string spec(rk);
  const bool imex = spec.rfind("arkimex:", 0) == 0, kdk = spec.rfind("kdk", 0) == 0,
             kdk_implicit = spec == "kdk:implicit";
  if (kdk) PetscCall(PetscOptionsSetValue(nullptr, "-ts_type", "kdk"));
  if (kdk_implicit) PetscCall(PetscOptionsSetValue(nullptr, "-ts_kdk_implicit_viscosity", "1"));
  if (imex) {
    PetscCall(PetscOptionsSetValue(nullptr, "-ts_type", "arkimex"));
    PetscCall(PetscOptionsSetValue(nullptr, "-ts_arkimex_type", spec.substr(8).c_str()));
  } else if (rk[0] && !kdk)
    PetscCall(PetscOptionsSetValue(nullptr, "-ts_rk_type", rk));
  if (C1[0]) PetscCall(PetscOptionsSetValue(nullptr, "-ts_sph_C1", C1));
  const impactsph_test::BoxProblem b = Acoustic();
  const Real T = 20 * b.L / b.phases[0].c;
  Simulation sim;
  PetscCall(impactsph_test::SetupBox(PETSC_COMM_WORLD, b, &sim, T));
  if (imex) {
    PetscCall(PetscOptionsClearValue(nullptr, "-ts_type"));
    PetscCall(PetscOptionsClearValue(nullptr, "-ts_arkimex_type"));
  } else if (kdk) {
    PetscCall(PetscOptionsClearValue(nullptr, "-ts_type"));
    if (kdk_implicit) PetscCall(PetscOptionsClearValue(nullptr, "-ts_kdk_implicit_viscosity"));
  } else if (rk[0])
    PetscCall(PetscOptionsClearValue(nullptr, "-ts_rk_type"));
  if (C1[0]) PetscCall(PetscOptionsClearValue(nullptr, "-ts_sph_C1"));
  Real E0;
  PetscCall(KineticEnergy(sim.particles, &E0));
  Real Emax = E0;
  sim.integrator.AddPostStepHook([&Emax](Integrator &I) -> PetscErrorCode {
    PetscFunctionBeginUser;
    Real E;
    PetscCall(KineticEnergy(I.GetParticles(), &E));
    Emax = std::max(Emax, E);
    PetscFunctionReturn(0);
  });
  PetscCall(sim.integrator.Solve());
  Real E1;
  PetscCall(KineticEnergy(sim.particles, &E1));
  *peak = Emax / E0;
  *final_ratio = E1 / E0;
  *steps = sim.integrator.StepNumber();
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  {
    Real peak3, fin3, peak4, fin4, peak4s, fin4s, peak2, fin2;
    PetscInt steps;
    PetscCall(Run("", "", &peak3, &fin3, &steps));
    PetscCall(PetscPrintf(
        PETSC_COMM_WORLD,
        "# default (rk 3): %d steps, kinetic energy max %.4e, final %.4e of the initial\n",
        (int)steps, (double)peak3, (double)fin3));
    PetscCall(Run("4", "", &peak4, &fin4, &steps));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "# rk 4: kinetic energy max %.4e, final %.4e\n",
                          (double)peak4, (double)fin4));
    PetscCall(Run("4", "0.25", &peak4s, &fin4s, &steps));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "# rk 4, C1 = 0.25: %d steps, kinetic energy max %.4e, final %.4e\n",
                          (int)steps, (double)peak4s, (double)fin4s));
    PetscCall(Run("2b", "", &peak2, &fin2, &steps));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "# rk 2b: kinetic energy max %.4e, final %.4e\n",
                          (double)peak2, (double)fin2));
    CheckTrue("rk 2b at the default C1 = 0.5 amplifies: kinetic energy > 10x the reference's",
              peak2 > 10 * peak4s);
    PetscCall(Run("2b", "0.25", &peak2, &fin2, &steps));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "# rk 2b, C1 = 0.25: kinetic energy max %.4e, final %.4e\n",
                          (double)peak2, (double)fin2));
    CheckClose("rk 2b at C1 = 0.25 is stable: peak kinetic energy within 5% of the reference",
               peak2, peak4s, 0.05 * peak4s);
    // rk 3 damps a little (its stability polynomial is inside the unit circle on the imaginary
    // axis): it must not exceed the reference and must not damp the physics away
    CheckTrue(
        "default rk 3 at C1 = 0.5 does not amplify: peak kinetic energy <= 1.005 x the reference "
        "(rk 4, C1 = 0.25)",
        peak3 <= 1.005 * peak4s);
    CheckTrue(
        "default rk 3 at C1 = 0.5 damps at most 5%: peak and final kinetic energy >= 0.95 x the "
        "reference's",
        peak3 >= 0.95 * peak4s && fin3 >= 0.95 * fin4s);
    CheckClose("rk 4: the reference is converged in dt (C1 = 0.5 vs 0.25, within 0.5%)", peak4,
               peak4s, 0.005 * peak4s);
    // IMEX types offered (README): the explicit tableau at C1 = 0.5 neither amplifies nor
    // damps the acoustics by more than rk 3 may (ars443 amplifies: kinetic energy peak
    // 9.65 against the reference's 8.48, +14%, measured; not offered)
    for (const char *type : {"3", "2e", "4"}) {
      Real peak, fin;
      const std::string spec = std::string("arkimex:") + type;
      PetscCall(Run(spec.c_str(), "", &peak, &fin, &steps));
      PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                            "# arkimex %s: %d steps, kinetic energy max %.4e, final %.4e\n", type,
                            (int)steps, (double)peak, (double)fin));
      CheckTrue((std::string("arkimex ") + type +
                 " at C1 = 0.5 does not amplify: peak <= 1.005 x the reference")
                    .c_str(),
                peak <= 1.005 * peak4s);
      CheckTrue((std::string("arkimex ") + type + " at C1 = 0.5 damps at most 5%").c_str(),
                peak >= 0.95 * peak4s && fin >= 0.95 * fin4s);
    }
    // Kick-drift-kick (-ts_type kdk), one evaluation per step: the leapfrog neither damps nor
    // amplifies an undamped oscillation below omega dt = 2, so it must match the reference
    // closer than rk 3, at the same C1 = 0.5 and a third of rk 3's evaluations
    Real peakk, fink;
    PetscInt steps_kdk;
    PetscCall(Run("kdk", "", &peakk, &fink, &steps_kdk));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                          "# kdk: %d steps, kinetic energy max %.4e, final %.4e\n", (int)steps_kdk,
                          (double)peakk, (double)fink));
    CheckClose(
        "kdk at C1 = 0.5: peak kinetic energy within 0.25% of the reference (measured 0.05%)",
        peakk, peak4s, 0.0025 * peak4s);
    CheckClose(
        "kdk at C1 = 0.5: final kinetic energy within 0.25% of the reference (measured 0.05%)",
        fink, fin4s, 0.0025 * fin4s);
    // with -ts_kdk_implicit_viscosity (here mu = 0: the implicit kick must leave the
    // acoustics exactly as they are)
    Real peaki, fini;
    PetscCall(Run("kdk:implicit", "", &peaki, &fini, &steps));
    PetscCall(
        PetscPrintf(PETSC_COMM_WORLD,
                    "# kdk, implicit viscosity: %d steps, kinetic energy max %.4e, final %.4e\n",
                    (int)steps, (double)peaki, (double)fini));
    CheckClose(
        "kdk with the implicit viscous kick (mu = 0): peak kinetic energy as without it (1e-9)",
        peaki, peakk, 1e-9 * peakk);
    CheckClose(
        "kdk with the implicit viscous kick (mu = 0): final kinetic energy as without it (1e-9)",
        fini, fink, 1e-9 * fink);
  }
  const int rc = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return rc;
}
