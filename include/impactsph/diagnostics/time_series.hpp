// SPDX-License-Identifier: BSD-2-Clause
// Post-processing of sampled time series (Section 4.1-4.2): the force as the smoothed time
// derivative of the momentum (eq. 13) and the characteristic values of a transient.
// Pure functions on plain vectors (serial, deterministic), shared by ImpactDiagnostics,
// tests and anyone re-analysing a CSV.
#pragma once
#include <vector>

#include "impactsph/core/types.hpp"

namespace impactsph {

// Raw derivative: backward difference d_k = (q_k - q_{k-1}) / (t_k - t_{k-1}), d_0 = 0.
// It is the exact derivative of the piecewise-linear q on (t_{k-1}, t_k], so
// sum_k d_k (t_k - t_{k-1}) = q_last - q_0 up to round-off.
std::vector<Real> BackwardDerivative(const std::vector<Real> &t, const std::vector<Real> &q);

// Smoothed derivative at every sample: the least-squares slope of the piecewise-linear q(t)
// over the continuous window [t_k - W, t_k + W] (uniform weight in time, so non-uniform steps
// need no special care). By parts this equals the raw derivative averaged with the
// Epanechnikov kernel K(s) = 3/(4W) (1 - (s/W)^2): a convolution of unit mass, so the
// integral over all time of the smoothed derivative is exactly q_last - q_0. Outside
// [t_0, t_last] q is held constant (zero derivative): a derivative that has not decayed within
// W of either end is biased towards zero there. Exact for linear q inside the record.
// W <= 0 returns the raw derivative. t must be strictly increasing.
std::vector<Real> SmoothedDerivative(const std::vector<Real> &t, const std::vector<Real> &q,
                                     Real W);

// Trapezoid rule of y over t from index i0 to the end.
Real Trapezoid(const std::vector<Real> &t, const std::vector<Real> &y, size_t i0 = 0);

// Characteristic values of a pulse phi(t) (Section 4.2), all times as given (pass t measured
// from the impact). Samples with t < t_from are ignored.
struct PulseValues {
  bool found = false;    // a positive peak exists at t >= t_from
  Real peak = 0;         // phi_max
  Real t_peak = 0;       // T_max,phi: the sample of the maximum
  bool decayed = false;  // phi fell to 5% of the peak after it
  Real t_5 = 0;   // T_5%,phi: first crossing of 0.05 phi_max after the peak (linear interpolation)
  Real mean = 0;  // phi_mean: (1/(T_5% - t_from)) int_{t_from}^{T_5%} phi dt (trapezoid)
};
PulseValues AnalysePulse(const std::vector<Real> &t, const std::vector<Real> &phi, Real t_from,
                         Real fraction = 0.05);

// First time at which y reaches `fraction` of its final value y.back() (linear interpolation
// between samples), for t >= t_from: T_95%,D* with fraction 0.95. Returns false when y.back() <= 0.
bool TimeToFractionOfFinal(const std::vector<Real> &t, const std::vector<Real> &y, Real t_from,
                           Real fraction, Real *t_reach);

// Dips of y deeper than `prominence` (hysteresis: y falls `prominence` below its running
// maximum, then rises `prominence` above the minimum): the tipping count of a rolling cube
// from the minima of D* (Section 4.4, Figure 14).
int CountDips(const std::vector<Real> &y, Real prominence);

}  // namespace impactsph
