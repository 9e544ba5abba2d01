// SPDX-License-Identifier: BSD-2-Clause
#include "convergence.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace impactsph::fit {

const char *ToString(Convergence c) {
  switch (c) {
    case Convergence::kMonotone:
      return "monotone";
    case Convergence::kOscillatory:
      return "oscillatory";
    case Convergence::kDiverging:
      return "diverging";
    case Convergence::kTwoGrids:
      return "two grids";
    case Convergence::kConverged:
      return "converged";
    default:
      return "one grid";
  }
}

namespace {

// Celik et al. (2008), eqs. (3)-(4): p = (ln|e32/e21| + q(p)) / ln r21,
// q(p) = ln((r21^p - s) / (r32^p - s)), s = sign(e32/e21); fixed-point iteration. Celik takes
// the absolute value of the numerator; for monotone data (s = 1) we keep its sign, so that
// differences growing toward the fine grid give p <= 0 (diverging) instead of a positive order.
double ObservedOrder(double r21, double r32, double e21, double e32, bool *ok) {
  const double s = (e32 / e21) > 0 ? 1.0 : -1.0, l = std::log(std::fabs(e32 / e21));
  auto step = [&](double p) {
    const double a = std::pow(r21, p) - s, b = std::pow(r32, p) - s;
    if (!(a > 0 && b > 0)) return (double)NAN;
    const double num = l + std::log(a / b);
    return (s > 0 ? num : std::fabs(num)) / std::log(r21);
  };
  double p = (s > 0 ? l : std::fabs(l)) / std::log(r21);
  *ok = false;
  for (int it = 0; it < 500 && p > 0; ++it) {
    const double next = step(p);
    if (!std::isfinite(next)) return NAN;
    if (std::fabs(next - p) <= 1e-14 * std::max(1.0, std::fabs(next))) {
      *ok = next > 0;
      return next;
    }
    p = next;
  }
  return NAN;
}

}  // namespace

GridConvergence EstimateGridConvergence(std::vector<double> h, std::vector<double> f,
                                        double p_assumed, double p_min, double p_max) {
  GridConvergence g;
  std::vector<size_t> idx(h.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return h[a] < h[b]; });
  std::vector<double> hs, fs;
  for (size_t k = 0; k < idx.size() && k < 3; ++k) hs.push_back(h[idx[k]]), fs.push_back(f[idx[k]]);
  g.grids = (int)hs.size();
  if (hs.empty()) return g;
  g.f_fine = fs[0];
  if (hs.size() == 1) {
    g.note = "one resolution: no estimate";
    return g;
  }
  const double r21 = hs[1] / hs[0], e21 = fs[1] - fs[0];
  auto finish = [&](double p, double safety) {
    g.p = p;
    g.safety = safety;
    const double rp = std::pow(r21, p);
    g.f_extrapolated = (rp * fs[0] - fs[1]) / (rp - 1);
    g.gci = safety * std::fabs(e21 / fs[0]) / (rp - 1);
    g.uncertainty = g.gci * std::fabs(fs[0]);
  };
  const double scale =
      std::max({std::fabs(fs[0]), std::fabs(fs[1]), hs.size() > 2 ? std::fabs(fs[2]) : 0.0});
  if (std::fabs(e21) <= 1e-12 * scale) {
    g.kind = Convergence::kConverged;
    g.p = NAN;
    g.f_extrapolated = fs[0];
    g.gci = 0;
    g.uncertainty = 0;
    g.note = "the two finest values agree to round-off";
    return g;
  }
  if (hs.size() == 2) {
    g.kind = Convergence::kTwoGrids;
    g.note = "two resolutions: assumed order, Fs = 3";
    finish(p_assumed, 3.0);
    return g;
  }
  const double r32 = hs[2] / hs[1], e32 = fs[2] - fs[1];
  bool ok = false;
  const double p = std::fabs(e32) > 0 ? ObservedOrder(r21, r32, e21, e32, &ok) : NAN;
  g.p_observed = ok ? p : NAN;
  const bool oscillatory = e32 / e21 < 0;
  if (!ok) {
    g.kind = Convergence::kDiverging;
    g.note =
        "no observed order (the differences do not shrink toward the fine grid): assumed order, Fs "
        "= 3";
    finish(p_assumed, 3.0);
    return g;
  }
  g.kind = oscillatory ? Convergence::kOscillatory : Convergence::kMonotone;
  if (p < p_min || p > p_max) {
    g.note = std::string("observed order outside the bounds: clipped, Fs = 3");
    finish(std::clamp(p, p_min, p_max), 3.0);
    return g;
  }
  if (oscillatory) g.note = "oscillatory: order from the magnitudes of the differences";
  finish(p, 1.25);
  return g;
}

// ---------------------------------------------------------------- Eca & Hoekstra (2014)
const char *ToString(ErrorForm f) {
  switch (f) {
    case ErrorForm::kFreeOrder:
      return "free order";
    case ErrorForm::kFirstOrder:
      return "first order";
    case ErrorForm::kSecondOrder:
      return "second order";
    case ErrorForm::kFirstSecond:
      return "first+second order";
    default:
      return "none";
  }
}

namespace {

constexpr double kOrderStep = 0.005, kOrderMin = kOrderStep, kOrderMax = 8;

// The grids sorted finest first, in t = h / h_1 (t_1 = 1: the fits are then invariant to h's
// units and well scaled), with the weights v_i = n_g w_i (1 unweighted), so sum v = n_g.
struct Grids {
  std::vector<double> t, f, v;
  double h1 = NAN;
};

Eigen::MatrixXd Design(const Grids &g, ErrorForm form, double p) {
  const int n = (int)g.t.size(), k = form == ErrorForm::kFirstSecond ? 3 : 2;
  Eigen::MatrixXd X(n, k);
  for (int i = 0; i < n; ++i) {
    const double t = g.t[i];
    X(i, 0) = 1;
    X(i, 1) = form == ErrorForm::kFreeOrder     ? std::pow(t, p)
              : form == ErrorForm::kSecondOrder ? t * t
                                                : t;
    if (k == 3) X(i, 2) = t * t;
  }
  return X;
}

struct Solved {
  Eigen::VectorXd beta, r;  // coefficients (in t), residuals f - fit
  double s2 = INFINITY;     // sum v r^2
};

Solved Solve(const Grids &g, const Eigen::MatrixXd &X) {
  const int n = (int)X.rows();
  Eigen::VectorXd sv(n), y(n);
  for (int i = 0; i < n; ++i) sv[i] = std::sqrt(g.v[i]), y[i] = g.f[i];
  Solved s;
  s.beta = (sv.asDiagonal() * X).colPivHouseholderQr().solve(sv.asDiagonal() * y);
  s.r = y - X * s.beta;
  s.s2 = 0;
  for (int i = 0; i < n; ++i) s.s2 += g.v[i] * s.r[i] * s.r[i];
  if (!std::isfinite(s.s2)) s.s2 = INFINITY;
  return s;
}

// dS^2/dp of the free-order fit with phi_0 and alpha at their least squares for this p (the
// envelope theorem: only the explicit dependence on p remains): -2 alpha sum v r t^p ln t.
double Slope(const Grids &g, double p) {
  const Solved s = Solve(g, Design(g, ErrorForm::kFreeOrder, p));
  double d = 0;
  for (size_t i = 0; i < g.t.size(); ++i)
    d += g.v[i] * s.r[i] * std::pow(g.t[i], p) * std::log(g.t[i]);
  return -2 * s.beta[1] * d;
}

// The order of least S^2 in [kOrderMin, kOrderMax]: a scan, then bisection on dS^2/dp between
// the scan's neighbours of its least value (golden section if dS^2/dp does not change sign).
double FreeOrder(const Grids &g, bool *at_bound) {
  const int steps = (int)std::lround(kOrderMax / kOrderStep);
  double best = INFINITY;
  int kb = 1;
  for (int k = 1; k <= steps; ++k) {
    const double s2 = Solve(g, Design(g, ErrorForm::kFreeOrder, k * kOrderStep)).s2;
    if (s2 < best) best = s2, kb = k;
  }
  *at_bound = kb == 1 || kb == steps;
  if (*at_bound) return kb * kOrderStep;
  double a = (kb - 1) * kOrderStep, b = (kb + 1) * kOrderStep;
  double ga = Slope(g, a), gb = Slope(g, b);
  if (ga <= 0 && gb >= 0) {
    for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
      const double m = 0.5 * (a + b), gm = Slope(g, m);
      if (gm == 0) return m;
      (gm < 0 ? a : b) = m;
    }
    return 0.5 * (a + b);
  }
  const double ratio = 0.5 * (std::sqrt(5.0) - 1);
  for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
    const double c = b - ratio * (b - a), d = a + ratio * (b - a);
    if (Solve(g, Design(g, ErrorForm::kFreeOrder, c)).s2 <
        Solve(g, Design(g, ErrorForm::kFreeOrder, d)).s2)
      b = d;
    else
      a = c;
  }
  return 0.5 * (a + b);
}

ErrorFit Fit(const Grids &g, ErrorForm form, bool weighted, bool *at_bound = nullptr) {
  const int n = (int)g.t.size(),
            npar = form == ErrorForm::kFirstOrder || form == ErrorForm::kSecondOrder ? 2 : 3;
  ErrorFit e;
  e.form = form;
  e.weighted = weighted;
  bool bound = false;
  e.p = form == ErrorForm::kFreeOrder     ? FreeOrder(g, &bound)
        : form == ErrorForm::kFirstOrder  ? 1
        : form == ErrorForm::kSecondOrder ? 2
                                          : NAN;
  if (at_bound) *at_bound = bound;
  const Eigen::MatrixXd X = Design(g, form, e.p);
  const Solved s = Solve(g, X);
  e.f0 = s.beta[0];
  const double q =
      form == ErrorForm::kFirstSecond ? 1 : e.p;  // t = h / h1: alpha_h = alpha_t / h1^q
  e.alpha1 = s.beta[1] / std::pow(g.h1, q);
  e.alpha2 = form == ErrorForm::kFirstSecond ? s.beta[2] / (g.h1 * g.h1) : NAN;
  e.error_fine = form == ErrorForm::kFirstSecond ? s.beta[1] + s.beta[2] : s.beta[1];  // at t = 1
  e.fit_fine = e.f0 + e.error_fine;
  e.standard_deviation = std::sqrt(s.s2 / (n - npar));
  Eigen::VectorXd sv(n);
  for (int i = 0; i < n; ++i) sv[i] = std::sqrt(g.v[i]);
  const Eigen::MatrixXd A = sv.asDiagonal() * X, N = (A.transpose() * A).inverse();
  e.f0_standard_error = e.standard_deviation * std::sqrt(std::max(0.0, N(0, 0)));
  return e;
}

// The fit of smaller U_s; ties keep the first.
const ErrorFit &Better(const ErrorFit &a, const ErrorFit &b) {
  return b.standard_deviation < a.standard_deviation ? b : a;
}

}  // namespace

LeastSquaresUncertainty EstimateLeastSquaresUncertainty(std::vector<double> h,
                                                        std::vector<double> f) {
  LeastSquaresUncertainty u;
  const size_t n = std::min(h.size(), f.size());
  u.grids = (int)n;
  if (h.size() != f.size()) {
    u.note = "as many grid sizes as values are needed";
    return u;
  }
  std::vector<size_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  for (size_t i = 0; i < n; ++i)
    if (!(std::isfinite(h[i]) && h[i] > 0)) {
      u.note = "grid sizes must be positive and finite";
      return u;
    } else if (!std::isfinite(f[i])) {
      u.note = "values must be finite";
      return u;
    }
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return h[a] < h[b]; });
  if (n) u.f_fine = f[idx[0]];
  if (n < 4) {
    u.note = "fewer than four resolutions: the least-squares procedure needs four or more";
    return u;
  }
  Grids g;
  g.h1 = h[idx[0]];
  double inv = 0, lo = INFINITY, hi = -INFINITY;
  for (size_t k = 0; k < n; ++k) {
    const double hk = h[idx[k]];
    if (k && hk <= h[idx[k - 1]] * (1 + 1e-12)) {
      u.note = "repeated grid size";
      return u;
    }
    g.t.push_back(hk / g.h1), g.f.push_back(f[idx[k]]);
    inv += 1 / hk, lo = std::min(lo, f[idx[k]]), hi = std::max(hi, f[idx[k]]);
  }
  u.data_range = (hi - lo) / (n - 1);
  if (hi - lo <= 1e-12 * std::max(std::fabs(lo), std::fabs(hi))) {
    u.f0 = u.f_fine;
    u.standard_deviation = u.error_fine = u.uncertainty = u.uncertainty_relative = 0;
    u.note = "the values agree to round-off";
    return u;
  }
  Grids gw = g;
  g.v.assign(n, 1.0);
  for (size_t k = 0; k < n; ++k) gw.v.push_back(n * (1 / h[idx[k]]) / inv);
  // 1-2. the free-order fits give p; the branch of p gives the fit for the error estimate
  bool bound_u = false, bound_w = false;
  u.fits.push_back(Fit(g, ErrorForm::kFreeOrder, false, &bound_u));
  u.fits.push_back(Fit(gw, ErrorForm::kFreeOrder, true, &bound_w));
  const ErrorFit free = Better(u.fits[0], u.fits[1]);
  u.p_observed = free.p;
  u.p_at_bound = free.weighted ? bound_w : bound_u;
  const bool no_convergence = u.p_at_bound && u.p_observed < 1;
  std::string why;
  if (!no_convergence && u.p_observed >= 0.5 && u.p_observed < 2) {
    u.chosen = free;
    why = "0.5 <= p < 2: the free-order fit";
  } else {
    const bool high = !no_convergence && u.p_observed >= 2;
    std::vector<ErrorForm> forms = {ErrorForm::kFirstOrder, ErrorForm::kSecondOrder};
    if (!high) forms.push_back(ErrorForm::kFirstSecond);
    const size_t first = u.fits.size();
    for (ErrorForm form : forms)
      u.fits.push_back(Fit(g, form, false)), u.fits.push_back(Fit(gw, form, true));
    u.chosen = u.fits[first];
    for (size_t k = first + 1; k < u.fits.size(); ++k) u.chosen = Better(u.chosen, u.fits[k]);
    why = high ? (u.p_at_bound
                      ? "p at the search's bound 8 (the values flatten toward the fine grids): "
                      : "p >= 2: ") +
                     std::string("the better of the first- and second-order fits")
               : (no_convergence
                      ? "no convergence (the least squares of the free order lie at p -> 0): "
                      : "p < 0.5: ") +
                     std::string("the best of the first-, second- and first+second-order fits");
  }
  // 3-4. data range, safety factor, uncertainty of the finest value
  const ErrorFit &c = u.chosen;
  u.f0 = c.f0;
  u.f0_standard_error = c.f0_standard_error;
  u.standard_deviation = c.standard_deviation;
  u.error_fine = c.error_fine;
  const bool scatter = !(c.standard_deviation < u.data_range);
  u.safety = !u.p_at_bound && u.p_observed >= 0.5 && u.p_observed < 2.1 && !scatter ? 1.25 : 3.0;
  const double e = std::fabs(c.error_fine), d = std::fabs(u.f_fine - c.fit_fine);
  u.uncertainty = scatter
                      ? 3 * (c.standard_deviation / u.data_range) * (e + c.standard_deviation + d)
                      : u.safety * e + c.standard_deviation + d;
  u.uncertainty_relative = u.f_fine != 0 ? u.uncertainty / std::fabs(u.f_fine) : NAN;
  u.note =
      why +
      (scatter
           ? "; U_s >= the data range (scatter): U = 3 (U_s / range) (|eps| + U_s + |f1 - fit1|)"
           : "");
  return u;
}

}  // namespace impactsph::fit
