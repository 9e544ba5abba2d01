// SPDX-License-Identifier: BSD-2-Clause
// The eq. (18) fit (fit/fit.cpp) on synthetic data: exact power laws are recovered to round-off,
// unvaried and collinear variables are dropped, and with noise the reported standard errors
// match the scatter of the estimates over many noise draws (fixed seed), as does the full
// covariance for a prediction away from the reference (and a straight line by hand). The grid
// convergence estimate (fit/convergence.cpp) on f(h) = f0 + C h^p: order and limit to round-off,
// and the oscillatory, diverging, two-grid and out-of-bounds cases. The least-squares uncertainty
// of Eca & Hoekstra (2014) on four or more grids: an exact power law, the same with +-1% scatter
// (every sign pattern), a higher-order set, the resolution study's F_N*,max and a non-converging
// set.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "convergence.hpp"
#include "fit.hpp"

using impactsph::fit::FitPowerLaw;
using impactsph::fit::PowerLawFit;

static int failures = 0;
#define CHECK(cond, ...)                               \
  do {                                                 \
    if (!(cond)) {                                     \
      std::printf("FAIL %s:%d: ", __FILE__, __LINE__); \
      std::printf(__VA_ARGS__);                        \
      std::printf("\n");                               \
      ++failures;                                      \
    }                                                  \
  } while (0)

// The 21-run design of Section 4.1: the reference, then each variable at 0.5, 0.8, 1.2, 1.5.
static Eigen::MatrixXd Design(int vary /* bit mask of varied variables */) {
  std::vector<std::vector<double>> rows = {{1, 1, 1, 1, 1}};
  const double f[4] = {0.5, 0.8, 1.2, 1.5};
  for (int j = 0; j < 5; ++j)
    if (vary & (1 << j))
      for (double v : f) {
        std::vector<double> r(5, 1.0);
        r[j] = v;
        rows.push_back(r);
      }
  Eigen::MatrixXd X(rows.size(), 5);
  for (size_t i = 0; i < rows.size(); ++i)
    for (int j = 0; j < 5; ++j)
      X(i, j) = rows[i][j] * (j == 0 ? 250.0 / 241 : j == 1 ? 25.0 / 24.7 : 1.0);
  return X;
}

static const std::vector<std::string> kNames = {"U0", "D0", "mu", "rho", "sigma"};
static const double kA = 3.745, kE[5] = {-0.379, 0.022, 0.278, -0.596, 0.031};

static Eigen::VectorXd Law(const Eigen::MatrixXd &X, const double *e) {
  Eigen::VectorXd y(X.rows());
  for (int i = 0; i < X.rows(); ++i) {
    double v = kA;
    for (int j = 0; j < 5; ++j) v *= std::pow(X(i, j), e[j]);
    y[i] = v;
  }
  return y;
}

// splitmix64 and Box-Muller: the same normal deviates on every platform
static uint64_t state = 20260111;
static double Uniform() {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return ((z ^ (z >> 31)) >> 11) * (1.0 / 9007199254740992.0) + 0x1p-54;
}
static double Normal() {
  return std::sqrt(-2 * std::log(Uniform())) * std::cos(2 * M_PI * Uniform());
}

int main() {
  // 1. exact data, all five variables varied (21 runs): round-off recovery
  {
    const Eigen::MatrixXd X = Design(31);
    const PowerLawFit f = FitPowerLaw(X, Law(X, kE), kNames);
    CHECK(f.n == 21 && f.dof == 15, "n %d dof %d", f.n, f.dof);
    CHECK(std::fabs(f.a() / kA - 1) < 1e-13, "a %.17g", f.a());
    for (int j = 0; j < 5; ++j)
      CHECK(f.used[j] && std::fabs(f.beta[j + 1] - kE[j]) < 1e-13, "exponent %d: %.17g vs %g", j,
            f.beta[j + 1], kE[j]);
    CHECK(std::fabs(f.r2 - 1) < 1e-13 && f.max_rel_dev < 1e-13 && f.within5 == 21,
          "R2 %.17g dev %g within %d", f.r2, f.max_rel_dev, f.within5);
    for (int j = 0; j < 6; ++j) CHECK(f.se[j] < 1e-12, "se %d = %g for exact data", j, f.se[j]);
    std::printf("exact: a %.17g, max |exponent error| ", f.a());
    double m = 0;
    for (int j = 0; j < 5; ++j) m = std::max(m, std::fabs(f.beta[j + 1] - kE[j]));
    std::printf("%.3g\n", m);
  }
  // 2. sigma never varied: its exponent is dropped with a note, the others recovered
  {
    const Eigen::MatrixXd X = Design(15);
    double e[5] = {kE[0], kE[1], kE[2], kE[3], 0};
    const PowerLawFit f = FitPowerLaw(X, Law(X, e), kNames);
    CHECK(!f.used[4] && f.beta[5] == 0 && std::isnan(f.se[5]), "sigma used %d", (int)f.used[4]);
    CHECK(f.notes.size() == 1 && f.notes[0] == "sigma not varied: exponent dropped", "notes: %s",
          f.notes.empty() ? "" : f.notes[0].c_str());
    for (int j = 0; j < 4; ++j)
      CHECK(std::fabs(f.beta[j + 1] - kE[j]) < 1e-13, "exponent %d: %.17g", j, f.beta[j + 1]);
    CHECK(f.dof == 17 - 5, "dof %d", f.dof);
    // the covariance: NaN in sigma's row and column, its diagonal the squared standard errors
    bool nan_ok = true, diag_ok = true, sym_ok = true;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        nan_ok &= std::isnan(f.cov(i, j)) == (i == 5 || j == 5);
        sym_ok &= (i == 5 || j == 5) || f.cov(i, j) == f.cov(j, i);
      }
    for (int i = 0; i < 5; ++i) diag_ok &= std::sqrt(f.cov(i, i)) == f.se[i];
    CHECK(nan_ok && diag_ok && sym_ok,
          "dropped sigma: covariance nan pattern %d, diagonal = se^2 %d, symmetric %d", nan_ok,
          diag_ok, sym_ok);
  }
  // 3. mu varied together with D (collinear): mu's exponent is dropped, not split arbitrarily
  {
    Eigen::MatrixXd X = Design(3);
    X.col(2) = X.col(1);
    const PowerLawFit f = FitPowerLaw(X, Law(X, kE), kNames);
    CHECK(f.used[1] && !f.used[2], "D used %d, mu used %d", (int)f.used[1], (int)f.used[2]);
    bool note = false;
    for (auto &s : f.notes)
      note |= s == "mu varies together with other variables: exponent dropped";
    CHECK(note, "no collinearity note");
    CHECK(std::fabs(f.beta[2] - (kE[1] + kE[2])) < 1e-13, "D takes both exponents: %.17g",
          f.beta[2]);
  }
  // 4. two runs differing in U and D: the columns cannot be separated, D is dropped; no
  //    degree of freedom is left, so there are no standard errors
  {
    Eigen::MatrixXd X(2, 5);
    X << 0.5, 1, 1, 1, 1, 1, 2, 1, 1, 1;
    Eigen::VectorXd y(2);
    y << 2.0, 3.0;
    const PowerLawFit f = FitPowerLaw(X, y, kNames);
    CHECK(f.used[0] && !f.used[1] && f.dof == 0, "used U %d D %d dof %d", (int)f.used[0],
          (int)f.used[1], f.dof);
    CHECK(std::isnan(f.se[0]) && std::isnan(f.se[1]),
          "standard errors without a degree of freedom: %g %g", f.se[0], f.se[1]);
    CHECK(f.cov.rows() == 6 && f.cov.array().isNaN().all() && std::isnan(f.s),
          "no degree of freedom: covariance and s must be NaN");
    CHECK(std::fabs(f.fitted[0] - 2) < 1e-14 && std::fabs(f.fitted[1] - 3) < 1e-14,
          "exact fit %g %g", f.fitted[0], f.fitted[1]);
  }
  // 5. multiplicative noise (lognormal, sd s = 2%): one draw within 3 SE; over 2000 draws the
  //    rms error equals the rms reported SE and |error| < SE in ~67% (t distribution, 15 dof)
  {
    const Eigen::MatrixXd X = Design(31);
    const Eigen::VectorXd y0 = Law(X, kE);
    const int draws = 2000;
    const double s = 0.02;
    double err2[6] = {0}, se2[6] = {0}, pred_err2 = 0, pred_u2 = 0;
    int inside[6] = {0};
    // a prediction away from the reference, ln phi = g^T beta: its variance is g^T Cov g
    Eigen::VectorXd g(6);
    g << 1, std::log(1.4), std::log(0.7), std::log(1.3), std::log(0.6), std::log(1.2);
    double truth_pred = std::log(kA);
    for (int j = 0; j < 5; ++j) truth_pred += g[j + 1] * kE[j];
    for (int d = 0; d < draws; ++d) {
      Eigen::VectorXd y = y0;
      for (int i = 0; i < y.size(); ++i) y[i] *= std::exp(s * Normal());
      const PowerLawFit f = FitPowerLaw(X, y, kNames);
      const double pe = g.dot(f.beta) - truth_pred;
      pred_err2 += pe * pe / draws;
      pred_u2 += g.dot(f.cov * g) / draws;
      if (d == 0) CHECK(std::fabs(f.s / s - 1) < 0.5, "draw 0: residual sd %g, noise %g", f.s, s);
      for (int j = 0; j < 6; ++j) {
        const double truth = j == 0 ? std::log(kA) : kE[j - 1], e = f.beta[j] - truth;
        err2[j] += e * e / draws;
        se2[j] += f.se[j] * f.se[j] / draws;
        inside[j] += std::fabs(e) < f.se[j];
        if (d == 0)
          CHECK(std::fabs(e) < 3 * f.se[j], "draw 0: coefficient %d off by %g, se %g", j, e,
                f.se[j]);
      }
    }
    for (int j = 0; j < 6; ++j) {
      const double ratio = std::sqrt(err2[j] / se2[j]), frac = (double)inside[j] / draws;
      std::printf(
          "noisy: coefficient %d: rms error / rms SE = %.4f, |error| < SE in %.3f of %d draws\n", j,
          ratio, frac, draws);
      // 5 sigma of the sampling spread: ratio +-1.6%, fraction +-1.05% per sigma
      CHECK(std::fabs(ratio - 1) < 0.08, "coefficient %d: rms error / rms SE = %g", j, ratio);
      CHECK(std::fabs(frac - 0.667) < 0.053, "coefficient %d: fraction within 1 SE = %g", j, frac);
    }
    const double pred_ratio = std::sqrt(pred_err2 / pred_u2);
    std::printf("noisy: prediction g^T beta: rms error / rms sqrt(g^T Cov g) = %.4f\n", pred_ratio);
    CHECK(std::fabs(pred_ratio - 1) < 0.08, "prediction: rms error / rms u = %g", pred_ratio);
  }
  // 5b. one variable, three points: the covariance against the textbook formulas of a straight
  //     line, var(b) = s^2 / Sxx, var(ln a) = s^2 (1/n + m^2 / Sxx), cov = -s^2 m / Sxx
  {
    Eigen::MatrixXd X(3, 1);
    Eigen::VectorXd y(3);
    X << 1, 2, 4;
    y << 1.0, 1.5, 3.5;
    const PowerLawFit f = FitPowerLaw(X, y, {"x"});
    const double L[3] = {0, std::log(2.0), std::log(4.0)},
                 ly[3] = {0, std::log(1.5), std::log(3.5)};
    const double m = (L[0] + L[1] + L[2]) / 3, my = (ly[0] + ly[1] + ly[2]) / 3;
    double sxx = 0, sxy = 0;
    for (int i = 0; i < 3; ++i) sxx += (L[i] - m) * (L[i] - m), sxy += (L[i] - m) * (ly[i] - my);
    const double b = sxy / sxx, a0 = my - b * m;
    double rss = 0;
    for (int i = 0; i < 3; ++i) rss += std::pow(ly[i] - a0 - b * L[i], 2);
    const double s2 = rss / 1;
    auto near = [](double x, double ref) { return std::fabs(x - ref) <= 1e-12 * std::fabs(ref); };
    CHECK(f.dof == 1 && near(f.s, std::sqrt(s2)), "straight line: dof %d s %.17g vs %.17g", f.dof,
          f.s, std::sqrt(s2));
    CHECK(near(f.cov(1, 1), s2 / sxx) && near(f.cov(0, 0), s2 * (1.0 / 3 + m * m / sxx)) &&
              near(f.cov(0, 1), -s2 * m / sxx) && f.cov(0, 1) == f.cov(1, 0),
          "straight line: cov %.17g %.17g %.17g", f.cov(0, 0), f.cov(0, 1), f.cov(1, 1));
  }
  // 6. one variable (eqs. 20-21: q = A theta^B)
  {
    Eigen::MatrixXd X(5, 1);
    Eigen::VectorXd y(5);
    for (int i = 0; i < 5; ++i) X(i, 0) = 15.0 * (i + 1), y[i] = 16.7 * std::pow(X(i, 0), -0.391);
    const PowerLawFit f = FitPowerLaw(X, y, {"theta_i"});
    CHECK(std::fabs(f.a() / 16.7 - 1) < 1e-13 && std::fabs(f.beta[1] + 0.391) < 1e-13,
          "A %.17g B %.17g", f.a(), f.beta[1]);
  }
  // 7. grid convergence: f = f0 + C h^p on the resolution study's D0/dx = 10, 14, 20 (ratios
  //    1.4, 1.43: Celik's iteration), a fourth coarse value off the law is ignored
  {
    using impactsph::fit::Convergence;
    using impactsph::fit::EstimateGridConvergence;
    const double f0 = 0.807, C = -0.9, p = 1.3;
    std::vector<double> h = {1 / 6.0, 1 / 10.0, 1 / 14.0, 1 / 20.0}, f;
    for (double x : h) f.push_back(f0 + C * std::pow(x, p));
    f[0] += 0.2;
    const auto g = EstimateGridConvergence(h, f, 1, 0.5, 2);
    CHECK(g.kind == Convergence::kMonotone && g.grids == 3, "kind %s grids %d", ToString(g.kind),
          g.grids);
    CHECK(std::fabs(g.p_observed - p) < 1e-10 && g.p == g.p_observed, "p %.17g", g.p_observed);
    CHECK(std::fabs(g.f_extrapolated - f0) < 1e-12, "f_ext %.17g", g.f_extrapolated);
    const double r = 20.0 / 14.0, e = std::fabs(f[2] - f[3]) / std::fabs(f[3]);
    CHECK(std::fabs(g.gci - 1.25 * e / (std::pow(r, p) - 1)) < 1e-12 && g.safety == 1.25,
          "GCI %.17g", g.gci);
    CHECK(std::fabs(f[3] - f0) < g.uncertainty && g.uncertainty < 1.3 * std::fabs(f[3] - f0),
          "error %g within U %g (Fs 1.25)", std::fabs(f[3] - f0), g.uncertainty);
    // the order of the values does not matter
    const auto g2 = EstimateGridConvergence({h[3], h[1], h[2]}, {f[3], f[1], f[2]}, 1, 0.5, 2);
    CHECK(g2.p_observed == g.p_observed && g2.f_extrapolated == g.f_extrapolated,
          "order of the input changes the estimate");
  }
  // 8. oscillatory (differences change sign, magnitudes halve at r = 2: p = 1), diverging
  //    (differences grow toward the fine grid: assumed order, Fs = 3), two grids, clipped order
  {
    using impactsph::fit::Convergence;
    using impactsph::fit::EstimateGridConvergence;
    const auto osc = EstimateGridConvergence({4, 2, 1}, {1.2, 0.9, 1.05}, 1, 0.5, 2);
    CHECK(osc.kind == Convergence::kOscillatory && std::fabs(osc.p_observed - 1) < 1e-12 &&
              osc.safety == 1.25,
          "oscillatory: kind %s p %.17g", ToString(osc.kind), osc.p_observed);
    const auto div = EstimateGridConvergence({4, 2, 1}, {1.0, 1.1, 1.3}, 1.5, 0.5, 2);
    CHECK(div.kind == Convergence::kDiverging && std::isnan(div.p_observed) && div.p == 1.5 &&
              div.safety == 3,
          "diverging: kind %s p_obs %g p %g Fs %g", ToString(div.kind), div.p_observed, div.p,
          div.safety);
    const auto two = EstimateGridConvergence({1 / 10.0, 1 / 14.0}, {0.9, 0.85}, 1, 0.5, 2);
    CHECK(two.kind == Convergence::kTwoGrids && two.safety == 3 &&
              std::fabs(two.f_extrapolated - (1.4 * 0.85 - 0.9) / 0.4) < 1e-12,
          "two grids: kind %s f_ext %.17g", ToString(two.kind), two.f_extrapolated);
    std::vector<double> h = {0.4, 0.2, 0.1}, f;
    for (double x : h) f.push_back(2 + std::pow(x, 3.0));
    const auto clip = EstimateGridConvergence(h, f, 1, 0.5, 2);
    CHECK(clip.kind == Convergence::kMonotone && std::fabs(clip.p_observed - 3) < 1e-10 &&
              clip.p == 2 && clip.safety == 3,
          "clipped: p_obs %.17g p %g Fs %g", clip.p_observed, clip.p, clip.safety);
    const auto same = EstimateGridConvergence({0.4, 0.2, 0.1}, {1.5, 1.2, 1.2}, 1, 0.5, 2);
    CHECK(same.kind == Convergence::kConverged && same.uncertainty == 0, "converged: kind %s",
          ToString(same.kind));
  }
  // 9-14. Eca & Hoekstra's least squares on n_g >= 4 grids. The resolution study's grids, D0/dx
  //       10, 14, 20, 28 and 41.7; h = dx/D0.
  using impactsph::fit::ErrorForm;
  using impactsph::fit::EstimateLeastSquaresUncertainty;
  using impactsph::fit::LeastSquaresUncertainty;
  const std::vector<double> kRes = {10, 14, 20, 28, 41.7};
  // 9. phi = 1 + 0.3 h^1.5 exactly: p and phi_0 to round-off (measured: p - 1.5 = 1.9e-12,
  //    phi_0 - 1 = 4e-15, U_s 1.5e-15), the free-order fit (the weighted one: its U_s is the
  //    smaller round-off), Fs 1.25, U = 1.25 |phi_1 - 1| (0.00139 against the error 0.00111)
  {
    std::vector<double> h, f;
    for (double r : kRes) h.push_back(1 / r), f.push_back(1 + 0.3 * std::pow(1 / r, 1.5));
    const LeastSquaresUncertainty u = EstimateLeastSquaresUncertainty(h, f);
    const double err = f.back() - 1;
    CHECK(u.grids == 5 && u.chosen.form == ErrorForm::kFreeOrder && !u.p_at_bound,
          "exact: %d grids, form %s", u.grids, ToString(u.chosen.form));
    CHECK(std::fabs(u.p_observed - 1.5) < 1e-10 && u.chosen.p == u.p_observed, "exact: p %.17g",
          u.p_observed);
    CHECK(std::fabs(u.f0 - 1) < 1e-13 && std::fabs(u.chosen.alpha1 - 0.3) < 1e-10,
          "exact: f0 %.17g alpha %.17g", u.f0, u.chosen.alpha1);
    CHECK(u.standard_deviation < 1e-13 && u.safety == 1.25 && u.f_fine == f.back(),
          "exact: U_s %g Fs %g", u.standard_deviation, u.safety);
    CHECK(std::fabs(u.error_fine / err - 1) < 1e-10, "exact: eps %.17g vs %.17g", u.error_fine,
          err);
    CHECK(std::fabs(u.uncertainty / (1.25 * err) - 1) < 1e-10 && u.uncertainty > err,
          "exact: U %.17g, error %.17g", u.uncertainty, err);
    CHECK(std::fabs(u.uncertainty_relative - u.uncertainty / f.back()) < 1e-16,
          "exact: relative U %g", u.uncertainty_relative);
    CHECK(std::fabs(u.data_range - (f[0] - f.back()) / 4) < 1e-16, "exact: data range %.17g",
          u.data_range);
    // neither the order of the grids nor the unit of h changes the estimate
    std::vector<double> h2, f2;
    for (int i = 4; i >= 0; --i) h2.push_back(7 * h[(i + 2) % 5]), f2.push_back(f[(i + 2) % 5]);
    const LeastSquaresUncertainty v = EstimateLeastSquaresUncertainty(h2, f2);
    CHECK(std::fabs(v.p_observed - u.p_observed) < 1e-10 && std::fabs(v.f0 - u.f0) < 1e-13 &&
              std::fabs(v.uncertainty / u.uncertainty - 1) < 1e-9 &&
              std::fabs(v.chosen.alpha1 * std::pow(7, 1.5) - 0.3) < 1e-9,
          "exact, h x 7 and reordered: p %.17g f0 %.17g U %.17g", v.p_observed, v.f0,
          v.uncertainty);
    std::printf("least squares, exact h^1.5: p - 1.5 = %.2g, f0 - 1 = %.2g, U / error = %.6f\n",
                u.p_observed - 1.5, u.f0 - 1, u.uncertainty / err);
  }
  // 10. the same with +-1% scatter, phi_i (1 + 0.01 s_i), for every one of the 30 sign patterns s
  //     that is not all + or all - (those shift the limit instead of scattering). (a) h = dx/D0:
  //     the scatter (0.01) exceeds the discretisation error (0.0095 on the coarsest grid, 0.0011
  //     on the finest), p is not determined (measured 0.005 to 8, every branch taken) and U covers
  //     |phi_1 - 1| in all 30 (U / |phi_1 - 1| from 1.08). (b) h = 10 dx/D0 (h = 1 on the
  //     coarsest grid): the error (0.3 to 0.035) is 3-30 times the scatter; p 0.895 to 2.18
  //     (free-order or second-order fits) and U covers |phi_1 - 1| in 24 of 30: the 6 misses
  //     (U / error from 0.69; e.g. + - + - +: p 1.86, U 0.0429, error 0.0456) all have the
  //     finest value 1% high, a bias of the finest grid that no fit can see. U aims at about 95%
  //     coverage, it is no bound.
  for (int regime = 0; regime < 2; ++regime) {
    int covered = 0, total = 0, misses_fine_high = 0, free_order = 0;
    double pmin = INFINITY, pmax = -INFINITY, ratio_min = INFINITY;
    for (int m = 1; m < 31; ++m) {
      std::vector<double> h, f;
      for (int i = 0; i < 5; ++i) {
        const double x = (regime ? 10 : 1) / kRes[i], s = (m >> i) & 1 ? 0.01 : -0.01;
        h.push_back(x), f.push_back((1 + 0.3 * std::pow(x, 1.5)) * (1 + s));
      }
      const LeastSquaresUncertainty u = EstimateLeastSquaresUncertainty(h, f);
      const double err = std::fabs(f[4] - 1);
      CHECK(
          std::isfinite(u.uncertainty) && u.uncertainty > 0 && (u.safety == 1.25 || u.safety == 3),
          "scatter %d/%d: U %g Fs %g", regime, m, u.uncertainty, u.safety);
      ++total;
      covered += u.uncertainty >= err;
      misses_fine_high += u.uncertainty < err && ((m >> 4) & 1);
      free_order += u.chosen.form == ErrorForm::kFreeOrder;
      pmin = std::min(pmin, u.p_observed), pmax = std::max(pmax, u.p_observed),
      ratio_min = std::min(ratio_min, u.uncertainty / err);
    }
    std::printf(
        "least squares, +-1%% scatter, h = %sdx/D0: U covers |phi_1 - 1| in %d of %d, U / error >= "
        "%.3f, p %.3g to %.3g, "
        "free-order fit in %d\n",
        regime ? "10 " : "", covered, total, ratio_min, pmin, pmax, free_order);
    if (regime == 0) {
      CHECK(covered == total && ratio_min > 1.05, "scatter (a): covered %d of %d, U / error >= %g",
            covered, total, ratio_min);
    } else {
      CHECK(covered >= 24 && misses_fine_high == total - covered,
            "scatter (b): covered %d of %d, misses with the finest high %d", covered, total,
            misses_fine_high);
      CHECK(pmin > 0.85 && pmax < 2.25 && ratio_min > 0.65,
            "scatter (b): p %g to %g, U / error >= %g", pmin, pmax, ratio_min);
    }
  }
  // 11. phi = 2 + 0.5 h^2 + 2 h^3 (second order, a third-order term that the coarse grids feel):
  //     p 2.26 (weighted free-order fit), so the error comes from the better of the first- and
  //     second-order fits, the second-order weighted one (phi_0 1.99984, U_s 1.1e-4); Fs 3
  //     (p >= 2.1); U 0.00139 against the error 0.00032
  {
    std::vector<double> h, f;
    for (double r : kRes) h.push_back(1 / r), f.push_back(2 + 0.5 / (r * r) + 2 / (r * r * r));
    const LeastSquaresUncertainty u = EstimateLeastSquaresUncertainty(h, f);
    CHECK(u.p_observed > 2.2 && u.p_observed < 2.3 && u.fits.size() == 6,
          "second order: p %.17g, %zu fits", u.p_observed, u.fits.size());
    CHECK(u.chosen.form == ErrorForm::kSecondOrder && u.chosen.p == 2 && u.safety == 3,
          "second order: form %s Fs %g", ToString(u.chosen.form), u.safety);
    CHECK(std::fabs(u.f0 - 2) < 2e-4 && u.uncertainty > std::fabs(f.back() - 2) &&
              u.uncertainty < 5 * std::fabs(f.back() - 2),
          "second order: f0 %.17g U %g error %g", u.f0, u.uncertainty, f.back() - 2);
  }
  // 12. the resolution study's F_N*,max (kdk-split) at D0/dx 10, 14, 20, 28: 3.67, 3.96, 4.13,
  //     4.11. Celik's three finest grids: oscillatory. Least squares (measured): p 3.02 from the
  //     unweighted free-order fit, so the second-order fits; the unweighted one (phi_0 4.223,
  //     U_s 0.045 < the data range 0.153), Fs 3, eps -0.069, U 0.296 (7.2%). Asserted: what
  //     the procedure must give for p >= 2.1 without excess scatter.
  {
    const std::vector<double> h = {1 / 10.0, 1 / 14.0, 1 / 20.0, 1 / 28.0},
                              f = {3.67, 3.96, 4.13, 4.11};
    const auto c = impactsph::fit::EstimateGridConvergence(h, f, 1, 0.5, 2);
    CHECK(c.kind == impactsph::fit::Convergence::kOscillatory, "F_N*,max Celik: %s",
          ToString(c.kind));
    const LeastSquaresUncertainty u = EstimateLeastSquaresUncertainty(h, f);
    CHECK(u.grids == 4 && std::isfinite(u.uncertainty) && u.uncertainty > 0, "F_N*,max: U %g",
          u.uncertainty);
    CHECK(
        u.p_observed >= 2.1 && !u.p_at_bound && u.fits.size() == 6 &&
            (u.chosen.form == ErrorForm::kFirstOrder || u.chosen.form == ErrorForm::kSecondOrder) &&
            u.safety == 3,
        "F_N*,max: p %g form %s Fs %g", u.p_observed, ToString(u.chosen.form), u.safety);
    CHECK(u.standard_deviation < u.data_range &&
              std::fabs(u.uncertainty - (3 * std::fabs(u.error_fine) + u.standard_deviation +
                                         std::fabs(u.f_fine - u.chosen.fit_fine))) < 1e-14,
          "F_N*,max: U %.17g", u.uncertainty);
    std::printf(
        "least squares, F_N*,max 3.67 3.96 4.13 4.11: p %.3f, %s%s fit, f0 %.4f, U_s %.3g, range "
        "%.3g, Fs %g, eps %.3g, U %.3g (%.1f%%)\n",
        u.p_observed, u.chosen.weighted ? "weighted " : "", ToString(u.chosen.form), u.f0,
        u.standard_deviation, u.data_range, u.safety, u.error_fine, u.uncertainty,
        100 * u.uncertainty_relative);
  }
  // 13. differences growing toward the fine grid (the packed start's D*_end at D0/dx 10-28):
  //     no p > 0 fits better than p -> 0, so "no convergence": all six fixed fits, Fs 3
  //     (measured: the unweighted first+second-order fit, U 0.333 on 0.814)
  {
    const LeastSquaresUncertainty u =
        EstimateLeastSquaresUncertainty({1 / 10.0, 1 / 14.0, 1 / 20.0, 1 / 28.0},
                                        {0.8901495721, 0.870546276, 0.854284773, 0.8135915858});
    CHECK(u.p_at_bound && u.p_observed < 0.01 && u.fits.size() == 8 &&
              u.chosen.form != ErrorForm::kFreeOrder && u.safety == 3 &&
              std::isfinite(u.uncertainty) && u.uncertainty > std::fabs(u.error_fine),
          "no convergence: p %g bound %d %zu fits form %s Fs %g U %g", u.p_observed,
          (int)u.p_at_bound, u.fits.size(), ToString(u.chosen.form), u.safety, u.uncertainty);
  }
  // 14. what the procedure cannot take: NaN with a note
  {
    const auto three = EstimateLeastSquaresUncertainty({0.1, 0.05, 0.025}, {1, 2, 3});
    CHECK(std::isnan(three.uncertainty) && std::isnan(three.p_observed) &&
              three.chosen.form == ErrorForm::kNone &&
              three.note.find("fewer than four") != std::string::npos && three.f_fine == 3,
          "three grids: U %g note '%s'", three.uncertainty, three.note.c_str());
    const auto rep = EstimateLeastSquaresUncertainty({0.1, 0.05, 0.05, 0.025}, {1, 2, 3, 4});
    CHECK(std::isnan(rep.uncertainty) && rep.note == "repeated grid size", "repeated h: '%s'",
          rep.note.c_str());
    const auto neg = EstimateLeastSquaresUncertainty({0.1, 0.0, 0.04, 0.025}, {1, 2, 3, 4});
    CHECK(std::isnan(neg.uncertainty) && neg.note == "grid sizes must be positive and finite",
          "h = 0: '%s'", neg.note.c_str());
    const auto nan = EstimateLeastSquaresUncertainty({0.1, 0.05, 0.04, 0.025}, {1, NAN, 3, 4});
    CHECK(std::isnan(nan.uncertainty) && nan.note == "values must be finite", "NaN value: '%s'",
          nan.note.c_str());
    const auto same = EstimateLeastSquaresUncertainty({0.1, 0.05, 0.04, 0.025}, {2, 2, 2, 2});
    CHECK(same.uncertainty == 0 && same.f0 == 2 && same.note == "the values agree to round-off",
          "equal values: U %g", same.uncertainty);
  }
  std::printf("%s (%d failures)\n", failures ? "FAILED" : "passed", failures);
  return failures ? 1 : 0;
}
