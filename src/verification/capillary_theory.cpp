// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/verification/capillary_theory.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

namespace impactsph {
namespace capillary {

using cplx = std::complex<double>;

double LambDropFrequency(int dim, int n, double R, double rho_i, double rho_o, double sigma) {
  if (dim == 2) return std::sqrt(n * (n * n - 1.0) * sigma / (R * R * R * (rho_i + rho_o)));
  return std::sqrt(n * (n + 1.0) * (n - 1.0) * (n + 2.0) * sigma /
                   (R * R * R * ((n + 1.0) * rho_i + n * rho_o)));
}

double LambWaveFrequency(double k, double rho_l, double rho_u, double sigma) {
  return std::sqrt(sigma * k * k * k / (rho_l + rho_u));
}

cplx BesselIRatio(double nu, cplx z) {
  // I_{nu-1} / I_nu = 2 nu / z + I_{nu+1} / I_nu: f = b_0 + 1 / (b_1 + 1 / (b_2 + ...)),
  // b_j = 2 (nu + j) / z, by the modified Lentz method (converges for every z != 0).
  const double tiny = 1e-300;
  cplx f = 2.0 * nu / z;
  if (std::abs(f) < tiny) f = tiny;
  cplx C = f, D = 0;
  for (int j = 1; j < 200000; ++j) {
    const cplx b = 2.0 * (nu + j) / z;
    D = b + D;
    if (std::abs(D) < tiny) D = tiny;
    D = 1.0 / D;
    C = b + 1.0 / C;
    if (std::abs(C) < tiny) C = tiny;
    const cplx delta = C * D;
    f *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return f;
}

cplx BesselKScaled(double nu, cplx z) {
  // The integrand decays as exp(-Re z (cosh t - 1)) and turns at the rate |z| sinh t: the
  // trapezoidal rule on the whole line (the integrand is even and entire) converges
  // geometrically once a step turns the phase by a fraction of a radian.
  double T = 0.5;
  while (z.real() * (std::cosh(T) - 1) - nu * T < 46 && T < 60) T += 0.25;
  const double rate = std::abs(z) * std::sinh(T) + nu + 1;
  const int N = (int)std::ceil(T / std::min(0.02, 0.2 / rate));
  const double h = T / N;
  cplx sum = 0.5;  // t = 0: exp(0) cosh(0), half weight (the even half-line)
  for (int j = 1; j <= N; ++j) {
    const double t = j * h;
    sum += std::exp(-z * (std::cosh(t) - 1.0)) * std::cosh(nu * t);
  }
  return sum * h;
}

cplx BesselKRatio(int n, cplx z) {
  // K_0, K_1 by quadrature, then K_{m+1} = K_{m-1} + (2 m / z) K_m (stable upwards for K).
  cplx km1 = BesselKScaled(0, z), k = BesselKScaled(1, z);
  for (int m = 1; m < n; ++m) {
    const cplx kp1 = km1 + (2.0 * m / z) * k;
    km1 = k, k = kp1;
  }
  return km1 / k;
}

namespace {

// k_m(z) (2 z)^... up to e^{-z} / z: sum_{j <= m} (m + j)! / (j! (m - j)!) (2 z)^{-j}.
cplx SphericalKPoly(int m, cplx z) {
  cplx sum = 0, p = 1;
  for (int j = 0; j <= m; ++j) {
    double c = 1;  // (m + j)! / (j! (m - j)!)
    for (int a = m - j + 1; a <= m + j; ++a) c *= a;
    for (int a = 2; a <= j; ++a) c /= a;
    sum += c * p;
    p /= 2.0 * z;
  }
  return sum;
}

}  // namespace

cplx SphericalBesselKRatio(int n, cplx z) {
  return SphericalKPoly(n - 1, z) / SphericalKPoly(n, z);
}

namespace {

// One basis field of a fluid at the interface: normal velocity U and its normal derivative,
// tangential velocity V and its derivative, and the potential g (pressure -rho s g; 0 for
// the rotational fields). The shear stress is mu (V' - V/R + U/R) for the drops (both
// dimensions, with u_theta = V dY/dtheta) and mu (V' + i k U) for the plane.
struct Basis {
  cplx U, dU, V, dV, g;
};

// The four fields (inner potential, inner rotational, outer potential, outer rotational)
// of a drop at r = R for the rate s.
void DropBasis(int dim, int n, double R, cplx s, const Fluid &in, const Fluid &out, Basis b[4]) {
  const cplx q1 = std::sqrt(s * in.rho / in.mu), q2 = std::sqrt(s * out.rho / out.mu);
  const cplx z1 = q1 * R, z2 = q2 * R;
  const double N = dim == 2 ? n : n * (n + 1.0);  // u_r = N f / r of the rotational field
  cplx r1, r2;                                    // f' / f / q at the interface
  if (dim == 2) {
    r1 = BesselIRatio(n, z1) - (double)n / z1;   // I_n' / I_n = I_{n-1} / I_n - n / z
    r2 = -BesselKRatio(n, z2) - (double)n / z2;  // K_n' / K_n = -K_{n-1} / K_n - n / z
  } else {
    r1 = BesselIRatio(n + 0.5, z1) - (n + 1.0) / z1;      // i_n' / i_n
    r2 = -SphericalBesselKRatio(n, z2) - (n + 1.0) / z2;  // k_n' / k_n
  }
  auto rot = [&](cplx q, cplx z, cplx r) {
    const double L = dim == 2 ? n * (double)n : n * (n + 1.0);
    const cplx f = 1.0, fp = q * r,
               fpp = q * q * (-(dim - 1.0) * r / z + 1.0 + L / (z * z));  // Bessel's equation
    Basis x;
    x.U = N * f / R, x.dU = N * (fp / R - f / (R * R));
    if (dim == 2)
      x.V = fp / (double)n, x.dV = fpp / (double)n;  // u_theta = -f' sin: V = f' / n
    else
      x.V = fp + f / R, x.dV = fpp + fp / R - f / (R * R);  // u_theta = (r f)' / r dY/dtheta
    x.g = 0;
    return x;
  };
  const double R2 = R * R;
  b[0] = {n / R, n * (n - 1.0) / R2, 1.0 / R, (n - 1.0) / R2, 1.0};  // phi = (r / R)^n
  b[1] = rot(q1, z1, r1);
  const double m = dim == 2 ? n : n + 1.0;  // phi = (R / r)^m outside
  b[2] = {-m / R, m * (m + 1.0) / R2, 1.0 / R, -(m + 1.0) / R2, 1.0};
  b[3] = rot(q2, z2, r2);
}

// coth(m a) for Re m > 0, a > 0, without overflow at large |m a|; 1 at a = infinity.
cplx Coth(cplx m, double a) {
  if (!std::isfinite(a)) return 1.0;
  const cplx e = std::exp(-2.0 * m * a);
  return (1.0 + e) / (1.0 - e);
}

// The plane y = 0 between a lower and an upper layer of half-thicknesses a_lo, a_up, each
// mirror-symmetric about its midplane (the varicose mode of a periodic stack of layers; a =
// infinity: two half-spaces). U = u_y, V = u_x; fields e^{i k x} times, below, cosh k(y + a_lo)
// and the stream function sinh m1 (y + a_lo); above, cosh k(y - a_up) and sinh m2 (y - a_up),
// each scaled to the plane. u = grad phi + curl(psi z).
void WaveBasis(double k, double a_lo, double a_up, cplx s, const Fluid &lo, const Fluid &up,
               Basis b[4]) {
  const cplx I(0, 1);
  const cplx m1 = std::sqrt(k * k + s * lo.rho / lo.mu), m2 = std::sqrt(k * k + s * up.rho / up.mu);
  const double T1 = std::tanh(k * a_lo), T2 = std::tanh(k * a_up);
  const cplx C1 = Coth(m1, a_lo), C2 = Coth(m2, a_up);
  b[0] = {k * T1, k * k, I * k, I * k * k * T1, 1.0};
  b[1] = {-I * k, -I * k * m1 * C1, m1 * C1, m1 * m1, 0.0};
  b[2] = {-k * T2, k * k, I * k, -I * k * k * T2, 1.0};
  b[3] = {-I * k, I * k * m2 * C2, -m2 * C2, m2 * m2, 0.0};
}

// det M(s): rows continuity of U and V, of the shear stress, and the normal-stress jump
// (times s, so that zeta = U / s does not divide) against sigma * stiffness * U_inner.
cplx Determinant(const Basis b[4], cplx s, const Fluid &in, const Fluid &out, double sigma,
                 double stiffness, bool plane, double R_or_k) {
  const cplx I(0, 1);
  Eigen::Matrix4cd M;
  for (int j = 0; j < 4; ++j) {
    const bool inner = j < 2;
    const double sg = inner ? 1 : -1, mu = inner ? in.mu : out.mu, rho = inner ? in.rho : out.rho;
    const Basis &x = b[j];
    M(0, j) = sg * x.U;
    M(1, j) = sg * x.V;
    M(2, j) = sg * mu * (plane ? x.dV + I * R_or_k * x.U : x.dV - x.V / R_or_k + x.U / R_or_k);
    const cplx sn = rho * s * x.g + 2.0 * mu * x.dU;  // sigma_nn = -p + 2 mu dU/dn
    M(3, j) = inner ? -s * sn - sigma * stiffness * x.U : s * sn;
  }
  return M.determinant();
}

// Continuation from (almost) inviscid fluids to the given ones, secant on det M / det M(s0)
// at each stage. eval(s, f) is det M at rate s with both viscosities times f.
template <class Eval>
PetscErrorCode FollowRoot(Eval eval, double omega0, double f0, const char *what, Mode *mode) {
  PetscFunctionBeginUser;
  cplx s_prev = cplx(0, omega0), s = s_prev;
  const int stages = f0 < 1 ? 24 : 1;
  for (int st = 0; st < stages; ++st) {
    const double f = stages == 1 ? 1.0 : f0 * std::pow(1.0 / f0, (st + 1.0) / stages);
    cplx x0 = st >= 1 ? s + 0.5 * (s - s_prev) : s;  // extrapolated start
    cplx x1 = x0 + cplx(-1e-3, 1e-3) * omega0;
    const cplx scale = eval(x0, f);
    if (!(std::abs(scale) > 0) || !std::isfinite(std::abs(scale))) {
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED,
              "%s: the determinant is %s at the start of stage %d", what,
              std::abs(scale) > 0 ? "not finite" : "zero", st);
    }
    cplx F0 = 1.0, F1 = eval(x1, f) / scale;
    bool ok = false;
    for (int it = 0; it < 100; ++it) {
      if (F1 == F0) break;
      const cplx x2 = x1 - F1 * (x1 - x0) / (F1 - F0);
      x0 = x1, F0 = F1, x1 = x2;
      if (std::abs(x1 - x0) < 1e-14 * omega0) {
        ok = true;
        break;
      }
      F1 = eval(x1, f) / scale;
    }
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "%s: the normal mode was lost at viscosity factor %.3e (stage %d)", what, f, st);
    PetscCheck(ok && std::isfinite(std::abs(x1)) && x1.imag() >= 0, PETSC_COMM_SELF,
               PETSC_ERR_NOT_CONVERGED, "%s", msg);
    s_prev = s, s = x1;
  }
  mode->s = s;
  mode->omega_inviscid = omega0;
  PetscFunctionReturn(0);
}

PetscErrorCode CheckFluid(const char *name, const Fluid &f) {
  PetscFunctionBeginUser;
  char msg[200];
  std::snprintf(
      msg, sizeof msg,
      "capillary theory: the %s fluid needs rho > 0 kg/m^3 and mu > 0 Pa s, got rho %g, mu %g",
      name, f.rho, f.mu);
  PetscCheck(std::isfinite(f.rho) && std::isfinite(f.mu) && f.rho > 0 && f.mu > 0, PETSC_COMM_SELF,
             PETSC_ERR_ARG_OUTOFRANGE, "%s", msg);
  PetscFunctionReturn(0);
}

// Start where |q R| ~ 300 at the inviscid frequency, so that boundary layers start thin.
double StartFactor(double omega0, double length, const Fluid &a, const Fluid &b) {
  const double qR = std::sqrt(omega0 * std::min(a.rho / a.mu, b.rho / b.mu)) * length;
  return std::min(1.0, (qR / 300) * (qR / 300));
}

}  // namespace

PetscErrorCode DropMode(int dim, int n, double R, Fluid inner, Fluid outer, double sigma,
                        Mode *mode) {
  PetscFunctionBeginUser;
  PetscCheck(dim == 2 || dim == 3, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "capillary theory: dim must be 2 or 3, got %d", dim);
  PetscCheck(n >= 2 && n <= 20, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "capillary theory: mode n must be in [2, 20], got %d", n);
  PetscCheck(std::isfinite(R) && R > 0 && std::isfinite(sigma) && sigma > 0, PETSC_COMM_SELF,
             PETSC_ERR_ARG_OUTOFRANGE,
             "capillary theory: R [m] and sigma [N/m] must be finite and > 0");
  PetscCall(CheckFluid("inner", inner));
  PetscCall(CheckFluid("outer", outer));
  const double omega0 = LambDropFrequency(dim, n, R, inner.rho, outer.rho, sigma);
  const double stiffness = (dim == 2 ? n * n - 1.0 : (n - 1.0) * (n + 2.0)) / (R * R);
  auto eval = [&](cplx s, double f) {
    const Fluid a{inner.rho, inner.mu * f}, b{outer.rho, outer.mu * f};
    Basis basis[4];
    DropBasis(dim, n, R, s, a, b, basis);
    return Determinant(basis, s, a, b, sigma, stiffness, false, R);
  };
  char what[64];
  std::snprintf(what, sizeof what, "capillary theory (%dD drop, mode %d)", dim, n);
  PetscCall(FollowRoot(eval, omega0, StartFactor(omega0, R, inner, outer), what, mode));
  PetscFunctionReturn(0);
}

PetscErrorCode WaveMode(double k, Fluid lower, Fluid upper, double sigma, Mode *mode) {
  PetscFunctionBeginUser;
  PetscCheck(std::isfinite(k) && k > 0 && std::isfinite(sigma) && sigma > 0, PETSC_COMM_SELF,
             PETSC_ERR_ARG_OUTOFRANGE,
             "capillary theory: k [1/m] and sigma [N/m] must be finite and > 0");
  PetscCall(CheckFluid("lower", lower));
  PetscCall(CheckFluid("upper", upper));
  const double omega0 = LambWaveFrequency(k, lower.rho, upper.rho, sigma);
  auto eval = [&](cplx s, double f) {
    const Fluid a{lower.rho, lower.mu * f}, b{upper.rho, upper.mu * f};
    Basis basis[4];
    WaveBasis(k, INFINITY, INFINITY, s, a, b, basis);
    return Determinant(basis, s, a, b, sigma, k * k, true, k);
  };
  PetscCall(FollowRoot(eval, omega0, StartFactor(omega0, 1.0 / k, lower, upper),
                       "capillary theory (planar wave)", mode));
  PetscFunctionReturn(0);
}

double LambSlabWaveFrequency(double k, double d_lo, double d_up, double rho_l, double rho_u,
                             double sigma) {
  return std::sqrt(sigma * k * k * k /
                   (rho_l / std::tanh(0.5 * k * d_lo) + rho_u / std::tanh(0.5 * k * d_up)));
}

PetscErrorCode SlabWaveMode(double k, double d_lower, double d_upper, Fluid lower, Fluid upper,
                            double sigma, Mode *mode) {
  PetscFunctionBeginUser;
  PetscCheck(std::isfinite(k) && k > 0 && std::isfinite(sigma) && sigma > 0, PETSC_COMM_SELF,
             PETSC_ERR_ARG_OUTOFRANGE,
             "capillary theory: k [1/m] and sigma [N/m] must be finite and > 0");
  PetscCheck(d_lower > 0 && d_upper > 0 && !std::isnan(d_lower) && !std::isnan(d_upper),
             PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "capillary theory: the layer thicknesses must be > 0 m, got %g and %g", d_lower,
             d_upper);
  PetscCall(CheckFluid("lower", lower));
  PetscCall(CheckFluid("upper", upper));
  const double omega0 = LambSlabWaveFrequency(k, d_lower, d_upper, lower.rho, upper.rho, sigma);
  auto eval = [&](cplx s, double f) {
    const Fluid a{lower.rho, lower.mu * f}, b{upper.rho, upper.mu * f};
    Basis basis[4];
    WaveBasis(k, 0.5 * d_lower, 0.5 * d_upper, s, a, b, basis);
    return Determinant(basis, s, a, b, sigma, k * k, true, k);
  };
  PetscCall(FollowRoot(eval, omega0, StartFactor(omega0, 1.0 / k, lower, upper),
                       "capillary theory (periodic layers)", mode));
  PetscFunctionReturn(0);
}

}  // namespace capillary
}  // namespace impactsph
