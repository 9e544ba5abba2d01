#!/usr/bin/python3
# SPDX-License-Identifier: BSD-2-Clause
"""Independent reference for capillary::SlabWaveMode (test_capillary_theory.cpp), in 30 digits.

The periodic stack of the capillary-wave-2d case: a liquid layer (y in [-d1, 0]) and a gas layer
(y in [0, d2]), period d1 + d2, so the gas's top y = d2 is the next liquid layer's bottom. Each
layer carries phi = A e^{ky} + B e^{-ky} and psi = C e^{my} + D e^{-my} (scaled to
the layer's ends) (m^2 = k^2 + s rho / mu),
u_x = i k phi + psi', u_y = phi' - i k psi, p = -rho s phi, times e^{ikx + st}. At both
interfaces: u_x, u_y and the shear stress mu (u_x' + i k u_y) continuous, and
s (sigma_yy above - sigma_yy below) = sigma k^2 u_y (sigma_yy = -p + 2 mu u_y'). The 8 x 8
determinant has the varicose and the sinuous modes as roots; the C++ code reduces the stack by
the varicose symmetry to a 4 x 4 system. Here no symmetry is assumed: mpmath's Muller iteration
on the full determinant, started at the inviscid varicose frequency
omega^2 = sigma k^3 / (rho1 coth(k d1 / 2) + rho2 coth(k d2 / 2)).
Prints s = -gamma + i omega for the cases the C++ test checks.
"""
import mpmath as mp

mp.mp.dps = 30


def det(s, k, d1, d2, rho1, mu1, rho2, mu2, sigma):
    I = mp.mpc(0, 1)
    layers = [(rho1, mu1), (rho2, mu2)]

    spans = [(-d1, mp.mpf(0)), (mp.mpf(0), d2)]

    def fields(layer, y):
        # e^{+q (y - top)} and e^{-q (y - bottom)}: every entry at most of order 1
        rho, mu = layers[layer]
        bottom, top = spans[layer]
        m = mp.sqrt(k * k + s * rho / mu)
        out = []  # per unknown (A, B, C, D): (u_x, u_y, shear, sigma_yy)
        for kind, sg in (("phi", 1), ("phi", -1), ("psi", 1), ("psi", -1)):
            y0 = top if sg > 0 else bottom
            if kind == "phi":
                e = mp.exp(sg * k * (y - y0))
                phi, dphi, ddphi = e, sg * k * e, k * k * e
                psi = dpsi = ddpsi = 0
            else:
                e = mp.exp(sg * m * (y - y0))
                psi, dpsi, ddpsi = e, sg * m * e, m * m * e
                phi = dphi = ddphi = 0
            ux = I * k * phi + dpsi
            uy = dphi - I * k * psi
            dux = I * k * dphi + ddpsi
            duy = ddphi - I * k * dpsi
            out.append((ux, uy, mu * (dux + I * k * uy), rho * s * phi + 2 * mu * duy))
        return out

    M = mp.zeros(8, 8)
    # interface 1: liquid (columns 0-3) at y = 0 below, gas (4-7) at y = 0 above
    # interface 2: gas at y = d2 below, liquid at y = -d1 above
    for row0, (below, yb), (above, ya) in ((0, (0, 0), (1, 0)), (4, (1, d2), (0, -d1))):
        fb, fa = fields(below, yb), fields(above, ya)
        for j in range(4):
            cb, ca = 4 * below + j, 4 * above + j
            for r in range(3):
                M[row0 + r, cb] += fb[j][r]
                M[row0 + r, ca] -= fa[j][r]
            M[row0 + 3, ca] += s * fa[j][3]
            M[row0 + 3, cb] += -s * fb[j][3] - sigma * k * k * fb[j][1]
    return mp.det(M)


def mode(k, d1, d2, rho1, mu1, rho2, mu2, sigma):
    w0 = mp.sqrt(sigma * k ** 3 / (rho1 * mp.coth(k * d1 / 2) + rho2 * mp.coth(k * d2 / 2)))
    # continuation in the viscosity from nearly inviscid fluids, as the C++ code, but on the full system
    s = mp.mpc(0, w0)
    for j in range(1, 41):
        fac = mp.mpf(10) ** (-6 * (1 - mp.mpf(j) / 40))
        g0 = det(s, k, d1, d2, rho1, mu1 * fac, rho2, mu2 * fac, sigma)
        g = lambda z: det(z, k, d1, d2, rho1, mu1 * fac, rho2, mu2 * fac, sigma) / g0
        s = mp.findroot(g, (s, s * (1 + mp.mpf("1e-4")), s * (1 - mp.mpf("1e-4"))), solver="muller")
    return s, w0


if __name__ == "__main__":
    k = 2 * mp.pi / mp.mpf("0.5")
    for name, args in (
        ("capillary-wave-2d, mu 0.5", (k, mp.mpf("0.25"), mp.mpf("0.25"), 1000, mp.mpf("0.5"), 1000, mp.mpf("0.5"), 1)),
        ("capillary-wave-2d, mu 0.05", (k, mp.mpf("0.25"), mp.mpf("0.25"), 1000, mp.mpf("0.05"), 1000, mp.mpf("0.05"), 1)),
        ("unequal layers, density ratio 100", (k, mp.mpf("0.2"), mp.mpf("0.3"), 1000, mp.mpf("0.05"), 10, mp.mpf("0.0005"), 1)),
    ):
        s, w0 = mode(*args)
        print("%s: s = %s %s  (inviscid varicose omega %s)" % (name, mp.nstr(s.real, 17), mp.nstr(s.imag, 17), mp.nstr(w0, 17)))
