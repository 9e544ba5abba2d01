#!/usr/bin/python3
# SPDX-License-Identifier: BSD-2-Clause
"""The initial-value solution of a 2D drop's linear capillary oscillation between two viscous
fluids, against which the normal mode of include/impactsph/verification/capillary_theory.hpp is checked.

The verification case oscillating-droplet-2d starts from the irrotational flow of mode n (stream
function A r^n sin(n theta) inside, A R^2n r^-n sin(n theta) outside, zeta(0) = 0) and fits a
damped sine to the shape from a start time on. Its reference is the normal mode e^{st}; the
initial-value solution also holds the vorticity's transient (the start has none, the mode a
layer sqrt(2 nu / omega) thick). This script computes it and fits it over the same window, so
the difference between the two references is known rather than assumed.

Laplace transform in t: each fluid's stream function is a r^{+-n} + b I_n(q r) / K_n(q r), q^2
= s rho / mu; the initial flow enters only the pressure, p = -rho (s phi - phi_0). Five linear
interface conditions at r = R (u_r, u_theta, shear stress, normal stress with sigma (n^2 - 1)
zeta / R^2, kinematic s zeta = u_r) give zeta(s); the Bromwich integral is taken on a Talbot-type
contour s = m (theta cot theta + i v theta), midpoint rule, which encloses the mode's poles and
the branch cut of q along the negative axis.

Needs numpy and scipy (Debian: python3-scipy); not used by the test suite.
Example (the CTest's drop): capillary_initial_value.py -R 0.17043 -mu 0.5 -t0 2 -t1 24.2"""
import argparse
import sys

import numpy as np

try:
    import scipy.special as sp
    from scipy.optimize import curve_fit
except ImportError:
    sys.exit("capillary_initial_value.py: needs scipy (Debian: apt-get install python3-scipy)")


def zeta_hat(s, n, R, rho_i, rho_o, mu_i, mu_o, sigma, A=1.0):
    """Laplace transform of the interface amplitude zeta(t) [m s] for the start described above."""
    s = np.asarray(s, complex)
    qi, qo = np.sqrt(s * rho_i / mu_i), np.sqrt(s * rho_o / mu_o)
    zi, zo = qi * R, qo * R
    # the rotational columns are scaled (ive, kve): only their ratio at r = R enters
    I = sp.ive(n, zi)
    Ip = qi * (sp.ive(n - 1, zi) - n / zi * I)
    K = sp.kve(n, zo)
    Kp = -qo * (sp.kve(n - 1, zo) + n / zo * K)
    z0 = np.zeros_like(s)
    one = np.ones_like(s)
    # unknowns: a_i, b_i, a_o, b_o, zeta
    F_i = [R**n * one, I, z0, z0]
    F_o = [z0, z0, R**-n * one, K]
    dF_i = [n * R**(n - 1) * one, Ip, z0, z0]
    dF_o = [z0, z0, -n * R**(-n - 1) * one, Kp]
    d2F_i = [n * (n - 1) * R**(n - 2) * one, qi**2 * I - Ip / R + n**2 * I / R**2, z0, z0]
    d2F_o = [z0, z0, n * (n + 1) * R**(-n - 2) * one, qo**2 * K - Kp / R + n**2 * K / R**2]
    M = np.zeros(s.shape + (5, 5), complex)
    b = np.zeros(s.shape + (5,), complex)
    for j in range(4):
        M[..., 0, j] = F_i[j] - F_o[j]                                   # u_r
        M[..., 1, j] = dF_i[j] - dF_o[j]                                 # u_theta
        M[..., 2, j] = (mu_i * (d2F_i[j] - dF_i[j] / R + n**2 * F_i[j] / R**2)
                        - mu_o * (d2F_o[j] - dF_o[j] / R + n**2 * F_o[j] / R**2))  # shear stress
        M[..., 3, j] = 2 * n * (mu_i * (dF_i[j] / R - F_i[j] / R**2) - mu_o * (dF_o[j] / R - F_o[j] / R**2))
        M[..., 4, j] = -(n / R) * F_i[j]                                 # kinematic
    M[..., 3, 0] += rho_i * s * R**n                                     # normal stress: -p_i + p_o
    M[..., 3, 2] += rho_o * s * R**-n
    M[..., 3, 4] = sigma * (n**2 - 1) / R**2
    M[..., 4, 4] = s
    b[..., 3] = A * (rho_i + rho_o) * R**n                               # the start's impulse
    return np.linalg.solve(M, b[..., None])[..., 4, 0]


def invert(F, t, m=0.05, v=20.0, N=8000):
    """f(t) = (1/2 pi i) int e^{st} F(s) ds on s = m (th cot th + i v th), th in (-pi, pi)."""
    th = (np.arange(N) + 0.5) * np.pi / N
    s = m * (th / np.tan(th) + 1j * v * th)
    ds = m * (1 / np.tan(th) - th / np.sin(th)**2 + 1j * v)
    Fs = F(s) * ds
    t = np.atleast_1d(np.asarray(t, float))
    return np.array([(np.exp(tk * s) * Fs).sum().imag / N for tk in t])


def fit_damped_sine(t, e, omega0):
    f = lambda t, A, w, g, ph: A * np.exp(-g * t) * np.sin(w * t + ph)
    p, _ = curve_fit(f, t, e, p0=[np.abs(e).max() * np.exp(0.1 * t[0]), omega0, 0.1, 0.0], maxfev=20000)
    return p[1], p[2]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-n", type=int, default=2, help="mode n >= 2 [-]")
    ap.add_argument("-R", type=float, required=True, help="drop radius [m]")
    ap.add_argument("-rho_i", type=float, default=1000.0, help="inner density [kg/m^3]")
    ap.add_argument("-rho_o", type=float, default=1000.0, help="outer density [kg/m^3]")
    ap.add_argument("-mu", type=float, required=True, help="dynamic viscosity of both fluids [Pa s]")
    ap.add_argument("-mu_o", type=float, default=None, help="outer viscosity, if it differs [Pa s]")
    ap.add_argument("-sigma", type=float, default=1.0, help="surface tension [N/m]")
    ap.add_argument("-t0", type=float, default=2.0, help="fit window start [s]")
    ap.add_argument("-t1", type=float, default=24.2, help="fit window end [s]")
    ap.add_argument("-samples", type=int, default=2000, help="samples in the window [-]")
    a = ap.parse_args()
    if a.n < 2 or a.R <= 0 or a.mu <= 0 or a.sigma <= 0 or a.rho_i <= 0 or a.rho_o <= 0 or not 0 <= a.t0 < a.t1:
        sys.exit("capillary_initial_value.py: need -n >= 2, -R, -mu, -sigma, -rho_i, -rho_o > 0 and 0 <= -t0 < -t1")
    mu_o = a.mu if a.mu_o is None else a.mu_o
    F = lambda s: zeta_hat(s, a.n, a.R, a.rho_i, a.rho_o, a.mu, mu_o, a.sigma)
    omega_lamb = np.sqrt(a.n * (a.n**2 - 1) * a.sigma / (a.R**3 * (a.rho_i + a.rho_o)))
    t = np.linspace(a.t0, a.t1, a.samples)
    coarse, fine = invert(F, t, N=4000), invert(F, t, N=8000)
    w, g = fit_damped_sine(t, fine, omega_lamb)
    print("t_start_s,t_end_s,omega_fit_rad_s,gamma_fit_1_s,omega_lamb_rad_s,quadrature_difference")
    print("%g,%g,%.7e,%.7e,%.7e,%.1e" % (a.t0, a.t1, w, g, omega_lamb, np.abs(coarse - fine).max() / np.abs(fine).max()))


if __name__ == "__main__":
    main()
