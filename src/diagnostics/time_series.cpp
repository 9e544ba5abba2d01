// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/diagnostics/time_series.hpp"

#include <algorithm>
#include <cmath>

namespace impactsph {

namespace {
// Cumulative Epanechnikov kernel: C(u) = int_{-1}^{u} 3/4 (1 - v^2) dv.
Real CumulativeKernel(Real u) {
  if (u <= -1) return 0;
  if (u >= 1) return 1;
  return 0.5 + 0.75 * u - 0.25 * u * u * u;
}
}  // namespace

std::vector<Real> BackwardDerivative(const std::vector<Real> &t, const std::vector<Real> &q) {
  std::vector<Real> d(q.size(), 0.0);
  for (size_t k = 1; k < q.size(); ++k) d[k] = (q[k] - q[k - 1]) / (t[k] - t[k - 1]);
  return d;
}

std::vector<Real> SmoothedDerivative(const std::vector<Real> &t, const std::vector<Real> &q,
                                     Real W) {
  const size_t n = q.size();
  if (!(W > 0) || n < 2) return BackwardDerivative(t, q);
  std::vector<Real> s(n, 0.0);
  size_t first = 1;  // first interval (t_{j-1}, t_j] that can reach the window
  for (size_t k = 0; k < n; ++k) {
    const Real lo = t[k] - W, hi = t[k] + W;
    while (first < n && t[first] <= lo) ++first;
    Real sum = 0;
    for (size_t j = first; j < n && t[j - 1] < hi; ++j) {
      // share of the kernel on interval j times the interval's slope
      const Real w = CumulativeKernel((t[j] - t[k]) / W) - CumulativeKernel((t[j - 1] - t[k]) / W);
      sum += w * (q[j] - q[j - 1]) / (t[j] - t[j - 1]);
    }
    s[k] = sum;
  }
  return s;
}

Real Trapezoid(const std::vector<Real> &t, const std::vector<Real> &y, size_t i0) {
  Real sum = 0;
  for (size_t k = i0 + 1; k < y.size(); ++k) sum += 0.5 * (y[k] + y[k - 1]) * (t[k] - t[k - 1]);
  return sum;
}

PulseValues AnalysePulse(const std::vector<Real> &t, const std::vector<Real> &phi, Real t_from,
                         Real fraction) {
  PulseValues v;
  const size_t n = phi.size();
  size_t i0 = 0;
  while (i0 < n && t[i0] < t_from) ++i0;
  size_t ipk = n;
  for (size_t k = i0; k < n; ++k)
    if (std::isfinite(phi[k]) && phi[k] > 0 && (ipk == n || phi[k] > phi[ipk])) ipk = k;
  if (ipk == n) return v;
  v.found = true;
  v.peak = phi[ipk];
  v.t_peak = t[ipk];
  const Real level = fraction * v.peak;
  for (size_t k = ipk + 1; k < n; ++k) {
    if (phi[k] <= level) {
      const Real a = phi[k - 1], b = phi[k];
      const Real f = a > b ? (a - level) / (a - b) : 1;
      v.t_5 = t[k - 1] + f * (t[k] - t[k - 1]);
      v.decayed = true;
      // mean from the first sample at t >= t_from to T_5%: trapezoid over whole intervals, then the
      // partial last one
      Real integral = 0;
      for (size_t j = i0 + 1; j < k; ++j)
        integral += 0.5 * (phi[j] + phi[j - 1]) * (t[j] - t[j - 1]);
      integral += 0.5 * (a + level) * (v.t_5 - t[k - 1]);
      const Real span = v.t_5 - t[i0];
      v.mean = span > 0 ? integral / span : 0;
      break;
    }
  }
  return v;
}

bool TimeToFractionOfFinal(const std::vector<Real> &t, const std::vector<Real> &y, Real t_from,
                           Real fraction, Real *t_reach) {
  if (y.empty() || !(y.back() > 0)) return false;
  const Real level = fraction * y.back();
  for (size_t k = 0; k < y.size(); ++k) {
    if (t[k] < t_from || !(y[k] >= level)) continue;
    if (k == 0 || t[k - 1] < t_from || y[k - 1] >= level) {
      *t_reach = t[k];
    } else {
      const Real f = (level - y[k - 1]) / (y[k] - y[k - 1]);
      *t_reach = t[k - 1] + f * (t[k] - t[k - 1]);
    }
    return true;
  }
  return false;
}

int CountDips(const std::vector<Real> &y, Real prominence) {
  int dips = 0;
  bool falling = false;
  Real top = -INFINITY, bottom = INFINITY;
  for (Real v : y) {
    if (!std::isfinite(v)) continue;
    if (!falling) {
      top = std::max(top, v);
      if (v < top - prominence) {
        falling = true;
        bottom = v;
      }
    } else {
      bottom = std::min(bottom, v);
      if (v > bottom + prominence) {
        ++dips;
        falling = false;
        top = v;
      }
    }
  }
  return dips;
}

}  // namespace impactsph
