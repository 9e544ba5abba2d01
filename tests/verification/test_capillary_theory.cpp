// SPDX-License-Identifier: BSD-2-Clause
// The linear theory of capillary oscillations (verification/capillary_theory.hpp) against values
// computed independently in 30-digit arithmetic (mpmath 1.2's Bessel functions and
// determinant, its Muller root finder started at Lamb's frequency), and against its limits:
// Lamb's inviscid frequency, and the damping of a drop in a void, (n - 1)(2 n + 1) nu / R^2
// (3D) and 2 n (n - 1) nu / R^2 (2D), of a bubble, (n + 2)(2 n + 1) nu / R^2, and of deep
// water, 2 nu k^2, which the viscous roots approach as sqrt(nu). The periodic stack of layers
// (SlabWaveMode) against the same computation without its symmetry (slab_wave_reference.py).
#include <petscsys.h>

#include <cmath>
#include <complex>
#include <vector>

#include "check.hpp"
#include "impactsph/verification/capillary_theory.hpp"
#include "impactsph/verification/oscillation_fit.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;
using cplx = std::complex<double>;

namespace {

void CheckComplex(const char *what, cplx got, cplx want, double rel) {
  char name[160];
  std::snprintf(name, sizeof name, "%s (relative |error|)", what);
  CheckClose(name, std::abs(got - want) / std::abs(want), 0.0, rel);
}

capillary::Mode Drop(int dim, int n, double R, capillary::Fluid a, capillary::Fluid b,
                     double sigma) {
  capillary::Mode m{};
  const PetscErrorCode ierr = capillary::DropMode(dim, n, R, a, b, sigma, &m);
  CheckTrue("DropMode returns without error", ierr == 0);
  return m;
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  // Bessel pieces (mpmath: besseli(nu-1, z) / besseli(nu, z), ...)
  CheckComplex("I_1/I_2 at 0.5+0.3i", capillary::BesselIRatio(2, {0.5, 0.3}),
               {5.9657140142084688, -3.480095888614863}, 1e-13);
  CheckComplex("I_1/I_2 at 5+5i", capillary::BesselIRatio(2, {5, 5}),
               {1.1459672544953238, -0.19130368840991175}, 1e-13);
  CheckComplex("I_1/I_2 at 30+40i", capillary::BesselIRatio(2, {30, 40}),
               {1.017775817675219, -0.02472519406582821}, 1e-13);
  CheckComplex("I_1.5/I_2.5 at 3+7i", capillary::BesselIRatio(2.5, {3, 7}),
               {1.0571806672724725, -0.28176112946559216}, 1e-13);
  CheckComplex("I_3/I_4 at 0.2+1.5i", capillary::BesselIRatio(4, {0.2, 1.5}),
               {0.71986934481887842, -5.08743555475234}, 1e-13);
  CheckComplex("K_1/K_2 at 0.3+0.4i", capillary::BesselKRatio(2, {0.3, 0.4}),
               {0.16717198837266231, 0.16874061762113255}, 1e-12);
  CheckComplex("K_1/K_2 at 3+4i", capillary::BesselKRatio(2, {3, 4}),
               {0.81142692008282297, 0.17435002880270851}, 1e-12);
  CheckComplex("K_1/K_2 at 20+25i", capillary::BesselKRatio(2, {20, 25}),
               {0.97038060346221101, 0.034826207915518715}, 1e-12);
  CheckComplex("K_3/K_4 at 1+3i", capillary::BesselKRatio(4, {1, 3}),
               {0.35591445802048028, 0.42863938654668297}, 1e-12);
  CheckComplex("K_0/K_1 at 8+9i", capillary::BesselKRatio(1, {8, 9}),
               {0.97226564567914641, 0.02859202026704481}, 1e-12);
  CheckComplex("k_1/k_2 at 0.3+0.4i", capillary::SphericalBesselKRatio(2, {0.3, 0.4}),
               {0.10766014633417948, 0.12662386143049127}, 1e-14);
  CheckComplex("k_2/k_3 at 3+4i", capillary::SphericalBesselKRatio(3, {3, 4}),
               {0.62429002173760606, 0.2709487413224879}, 1e-14);

  // Normal modes against the independent determinant's roots
  const capillary::Fluid w{1000, 0.05};
  CheckComplex("2D drop n=2, equal fluids (oscillating-droplet-2d)", Drop(2, 2, 0.17, w, w, 1).s,
               {-0.027730215663757263, 0.75542010381826926}, 1e-10);
  CheckComplex("2D drop n=4, equal fluids", Drop(2, 4, 0.17, w, w, 1).s,
               {-0.09936675840139727, 2.3785580811289477}, 1e-10);
  CheckComplex("3D drop n=2, equal fluids", Drop(3, 2, 0.17, w, w, 1).s,
               {-0.039251320873368386, 0.95186588833105815}, 1e-10);
  CheckComplex("2D drop n=2, density ratio 100", Drop(2, 2, 0.17, w, {10, 0.0005}, 1).s,
               {-0.0077545344529240114, 1.098195426661547}, 1e-10);
  CheckComplex("3D drop n=2, 1 mm water-like drop in air",
               Drop(3, 2, 1e-3, {1000, 0.01}, {1.2, 1.8e-5}, 0.07).s,
               {-44.908085444279623, 742.40818971736581}, 1e-10);
  {
    capillary::Mode m{};
    CheckTrue("WaveMode returns", capillary::WaveMode(4 * M_PI, w, w, 1, &m) == 0);
    CheckComplex("planar wave k=4 pi, equal fluids", m.s,
                 {-0.033320869842816974, 0.96472395352576254}, 1e-10);
    CheckTrue("WaveMode returns",
              capillary::WaveMode(8 * M_PI, {1000, 0.02}, {10, 0.0002}, 1, &m) == 0);
    CheckComplex("planar wave k=8 pi, density ratio 100", m.s,
                 {-0.026626605018558154, 3.9605066277120471}, 1e-10);
    // The periodic stack of capillary-wave-2d (k = 2 pi / 0.5 m, layers of 0.25 m), against the
    // full 8 x 8 system of both interfaces without the symmetry (slab_wave_reference.py)
    const double kw = 2 * M_PI / 0.5;
    CheckTrue("SlabWaveMode returns",
              capillary::SlabWaveMode(kw, 0.25, 0.25, {1000, 0.5}, {1000, 0.5}, 1, &m) == 0);
    CheckComplex("slab wave, capillary-wave-2d, mu 0.5", m.s,
                 {-0.12954098173678418, 0.8480125826816718}, 1e-10);
    CheckTrue("SlabWaveMode returns", capillary::SlabWaveMode(kw, 0.25, 0.25, w, w, 1, &m) == 0);
    CheckComplex("slab wave, capillary-wave-2d, mu 0.05", m.s,
                 {-0.035818177580843011, 0.92049513332832865}, 1e-10);
    CheckClose("slab wave: Lamb's varicose omega", m.omega_inviscid, 0.95393885049611387, 1e-14);
    CheckTrue("SlabWaveMode returns",
              capillary::SlabWaveMode(kw, 0.2, 0.3, w, {10, 0.0005}, 1, &m) == 0);
    CheckComplex("slab wave, layers 0.2 / 0.3 m, density ratio 100", m.s,
                 {-0.016111967168833766, 1.2909050234360877}, 1e-10);
    // deep layers (k d / 2 = 20): the two half-spaces' mode
    capillary::Mode deep{};
    CheckTrue("WaveMode returns", capillary::WaveMode(kw, w, w, 1, &deep) == 0);
    CheckTrue("SlabWaveMode returns",
              capillary::SlabWaveMode(kw, 40 / kw, 40 / kw, w, w, 1, &m) == 0);
    CheckComplex("slab wave, deep layers = planar wave", m.s, deep.s, 1e-12);
  }

  // Limits: nearly inviscid -> Lamb; a drop in a void, a bubble, deep water -> the classical
  // irrotational damping, with an error that shrinks as sqrt(nu) (measured 1e-3 at the
  // smaller viscosity below, 3e-3 at the larger).
  const capillary::Fluid thin{1e-9, 1e-15};
  for (int dim = 2; dim <= 3; ++dim) {
    const double R = 0.17, nu = 5e-8;
    const capillary::Mode inv = Drop(dim, 2, R, {1000, 1e-9}, {1000, 1e-9}, 1);
    CheckClose(dim == 2 ? "2D: omega / Lamb at mu 1e-9 Pa s" : "3D: omega / Lamb at mu 1e-9 Pa s",
               inv.Omega() / inv.omega_inviscid, 1, 1e-4);
    const capillary::Mode drop = Drop(dim, 2, R, {1000, 1000 * nu}, thin, 1);
    const capillary::Mode bubble = Drop(dim, 2, R, thin, {1000, 1000 * nu}, 1);
    const double gd = (dim == 2 ? 4.0 : 5.0) * nu / (R * R),
                 gb = (dim == 2 ? 12.0 : 20.0) * nu / (R * R);
    CheckClose(dim == 2 ? "2D drop in a void: gamma / (4 nu / R^2)"
                        : "3D drop in a void: gamma / (5 nu / R^2)",
               drop.Gamma() / gd, 1, 3e-3);
    CheckClose(dim == 2 ? "2D bubble: gamma / (12 nu / R^2)" : "3D bubble: gamma / (20 nu / R^2)",
               bubble.Gamma() / gb, 1, 6e-3);
  }
  {
    capillary::Mode m{};
    const double k = 4 * M_PI, nu = 5e-8;
    CheckTrue("WaveMode returns", capillary::WaveMode(k, {1000, 1000 * nu}, thin, 1, &m) == 0);
    CheckClose("deep water: gamma / (2 nu k^2)", m.Gamma() / (2 * nu * k * k), 1, 6e-3);
    CheckClose("deep water: omega / Lamb", m.Omega() / m.omega_inviscid, 1, 1e-3);
    CheckTrue("SlabWaveMode returns",
              capillary::SlabWaveMode(k, 0.25, 0.25, {1000, 1e-9}, {1000, 1e-9}, 1, &m) == 0);
    CheckClose("slab wave: omega / Lamb's varicose omega at mu 1e-9 Pa s",
               m.Omega() / m.omega_inviscid, 1, 1e-4);
  }

  // The damped-sine fit on a synthetic series (three periods, a deterministic +-1e-4 wiggle
  // as noise, and an offset when asked): the parameters back to well under the 3% / 15% the
  // cases assert.
  for (int off = 0; off <= 1; ++off) {
    std::vector<Real> t, e;
    for (int k = 0; k < 3000; ++k) {
      const double tk = 0.2 + 25.0 * k / 2999;
      t.push_back(tk);
      e.push_back(0.05 * std::exp(-0.03 * tk) * std::sin(0.75 * tk + 0.2) +
                  1e-4 * std::sin(37.0 * tk * tk) + (off ? 0.004 : 0));
    }
    const DampedSine f = FitDampedSine(t, e, off == 1);
    CheckTrue(off ? "fit with offset converged" : "fit converged", f.ok && f.half_periods >= 5);
    CheckClose("fit: omega / 0.75", f.omega / 0.75, 1, 2e-4);
    CheckClose("fit: gamma / 0.03", f.gamma / 0.03, 1, 2e-3);
    CheckClose("fit: A / 0.05", f.A / 0.05, 1, 2e-3);
    if (off) CheckClose("fit: offset", f.offset, 0.004, 1e-5);
  }

  // Bad input is refused (no NaN mode)
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  capillary::Mode m{};
  CheckTrue("n = 1 refused", capillary::DropMode(2, 1, 0.17, w, w, 1, &m) != 0);
  CheckTrue("R = 0 refused", capillary::DropMode(3, 2, 0, w, w, 1, &m) != 0);
  CheckTrue("mu = 0 refused", capillary::DropMode(2, 2, 0.17, w, {1000, 0}, 1, &m) != 0);
  CheckTrue("sigma NaN refused", capillary::WaveMode(1, w, w, NAN, &m) != 0);
  CheckTrue("layer 0 m refused", capillary::SlabWaveMode(1, 0, 1, w, w, 1, &m) != 0);
  CheckTrue("layer NaN refused", capillary::SlabWaveMode(1, 1, NAN, w, w, 1, &m) != 0);
  PetscCall(PetscPopErrorHandler());
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
