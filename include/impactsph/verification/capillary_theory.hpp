// SPDX-License-Identifier: BSD-2-Clause
// Linear theory of capillary oscillations between two viscous, incompressible fluids: the
// normal mode e^{s t}, s = -gamma + i omega, of a drop (2D circle, mode cos n theta; 3D
// sphere, mode P_n(cos theta)) in an outer fluid, and of a planar interface (wavenumber k)
// between two semi-infinite fluids or in a periodic stack of layers. The reference against which
// the dynamics of eq. (5c) are verified (issue "Surface tension in motion").
//
// Each fluid's velocity is grad phi (potential, pressure p = -rho s phi) plus a rotational
// part (2D stream function / 3D poloidal field, Helmholtz equation with q^2 = s rho / mu:
// I_n, K_n in 2D, the modified spherical Bessel functions i_n, k_n in 3D, e^{+-m y}, m^2 =
// k^2 + q^2, for the plane). The interface conditions, linearised: continuous normal and
// tangential velocity, continuous shear stress, and a jump of normal stress equal to sigma
// times the curvature's perturbation (2D (n^2 - 1) zeta / R^2, 3D (n - 1)(n + 2) zeta / R^2,
// plane k^2 zeta). A non-trivial amplitude needs det M(s) = 0 (Miller & Scriven 1968;
// Prosperetti 1980; Lamb 1932, sections 275, 355). The root is followed from Lamb's
// inviscid i omega_0 by continuation in the viscosities.
#pragma once
#include <complex>

#include "impactsph/core/types.hpp"

namespace impactsph {
namespace capillary {

struct Fluid {
  double rho = 0;  // density [kg/m^3], > 0
  double mu = 0;   // dynamic viscosity [Pa s], > 0
};

struct Mode {
  std::complex<double> s;  // growth rate of e^{s t} [1/s]: s = -gamma + i omega
  double omega_inviscid;   // Lamb's frequency of the same interface [rad/s]
  double Omega() const { return s.imag(); }
  double Gamma() const { return -s.real(); }
};

// Lamb's inviscid frequency [rad/s] of a drop of radius R [m] (dim 2: n (n^2 - 1) sigma /
// (R^3 (rho_i + rho_o)); dim 3: n (n+1)(n-1)(n+2) sigma / (R^3 ((n+1) rho_i + n rho_o))).
double LambDropFrequency(int dim, int n, double R, double rho_inner, double rho_outer,
                         double sigma);
// omega^2 = sigma k^3 / (rho_1 + rho_2) [rad/s].
double LambWaveFrequency(double k, double rho_lower, double rho_upper, double sigma);

// Normal mode n >= 2 of a drop of radius R [m] with surface tension sigma [N/m]. Errors
// (naming the argument and its range) on bad input, and PETSC_ERR_NOT_CONVERGED when the
// root is lost. Not collective.
PetscErrorCode DropMode(int dim, int n, double R, Fluid inner, Fluid outer, double sigma,
                        Mode *mode);
// Normal mode of a planar interface, wavenumber k [1/m], fluid 'lower' below.
PetscErrorCode WaveMode(double k, Fluid lower, Fluid upper, double sigma, Mode *mode);
// A periodic stack of layers, 'lower' d_lower [m] thick and 'upper' d_upper [m] (the
// capillary-wave-2d box: a slab in its periodic images), in the varicose mode: neighbouring
// interfaces in opposite phase, each layer mirror-symmetric about its midplane. Two
// half-spaces as d -> infinity. Inviscid: omega^2 = sigma k^3 / (rho_l coth(k d_l / 2) +
// rho_u coth(k d_u / 2)).
PetscErrorCode SlabWaveMode(double k, double d_lower, double d_upper, Fluid lower, Fluid upper,
                            double sigma, Mode *mode);
double LambSlabWaveFrequency(double k, double d_lower, double d_upper, double rho_lower,
                             double rho_upper, double sigma);

// Bessel-function pieces, public for their tests: I_{nu-1}(z) / I_nu(z) (continued fraction,
// nu > 0), K_{n-1}(z) / K_n(z) for integer n >= 1, and the spherical k_{n-1}(z) / k_n(z)
// (finite sums), all for Re z > 0.
std::complex<double> BesselIRatio(double nu, std::complex<double> z);
std::complex<double> BesselKRatio(int n, std::complex<double> z);
std::complex<double> SphericalBesselKRatio(int n, std::complex<double> z);
// e^z K_nu(z), Re z > 0 (trapezoidal rule on int_0^inf exp(-z (cosh t - 1)) cosh(nu t) dt).
std::complex<double> BesselKScaled(double nu, std::complex<double> z);

}  // namespace capillary
}  // namespace impactsph
