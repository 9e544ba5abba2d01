// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/verification/oscillation_fit.hpp"
#include "impactsph/verification/verify.hpp"

#include <string>

#include "impactsph/core/csv_table.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/io/paths.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace impactsph {

namespace {

// Start values: period from the mean spacing of the crossings of e - mean (half a period
// apart), rate from least squares on log |extremum|, amplitude and phase from the first
// quarter period.
DampedSine Guess(const std::vector<Real> &t, const std::vector<Real> &e, bool with_offset) {
  DampedSine g;
  double mean = 0;
  if (with_offset) {
    for (Real v : e) mean += v;
    mean /= e.size();
  }
  std::vector<double> cross, te, ae;
  for (size_t k = 1; k < t.size(); ++k) {
    const double a = e[k - 1] - mean, b = e[k] - mean;
    if ((a < 0 && b >= 0) || (a > 0 && b <= 0))
      cross.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-a) / (b - a));
    if (k + 1 < t.size() &&
        ((e[k] > e[k - 1] && e[k] >= e[k + 1]) || (e[k] < e[k - 1] && e[k] <= e[k + 1])))
      te.push_back(t[k]), ae.push_back(std::fabs(e[k] - mean));
  }
  g.half_periods = cross.size() >= 2 ? (int)cross.size() - 1 : 0;
  if (g.half_periods < 1) return g;
  const double period = 2 * (cross.back() - cross.front()) / (cross.size() - 1);
  g.omega = 2 * M_PI / period;
  std::vector<double> ts, ls;  // extrema at least a third of a period apart
  for (size_t k = 0; k < te.size(); ++k)
    if ((ts.empty() || te[k] - ts.back() > period / 3) && ae[k] > 0)
      ts.push_back(te[k]), ls.push_back(std::log(ae[k]));
  if (ts.size() >= 2) {
    double st = 0, sl = 0, stt = 0, stl = 0;
    for (size_t k = 0; k < ts.size(); ++k)
      st += ts[k], sl += ls[k], stt += ts[k] * ts[k], stl += ts[k] * ls[k];
    const double m = (double)ts.size();
    g.gamma = -(m * stl - st * sl) / (m * stt - st * st);
  }
  // phase: the first crossing upwards or downwards is at omega t + phase = j pi
  const double a = e[0] - mean;
  const double j = std::ceil((g.omega * cross.front()) / M_PI - 0.5);
  g.phase = j * M_PI - g.omega * cross.front();
  double peak = 0;
  for (Real v : e) peak = std::max(peak, std::fabs(v - mean));
  g.A = peak * std::exp(g.gamma * t.front());
  if (std::sin(g.omega * t[0] + g.phase) * a < 0) g.phase += M_PI;  // the sign of the first sample
  g.offset = mean;
  return g;
}

}  // namespace

DampedSine FitDampedSine(const std::vector<Real> &t, const std::vector<Real> &e, bool with_offset) {
  DampedSine p = Guess(t, e, with_offset);
  if (p.half_periods < 2 || t.size() < 8) return p;
  const int np = with_offset ? 5 : 4;
  auto residual = [&](const double *x, Eigen::VectorXd *r, Eigen::MatrixXd *J) {
    const size_t m = t.size();
    r->resize(m);
    if (J) J->resize(m, np);
    for (size_t k = 0; k < m; ++k) {
      const double tk = t[k], d = std::exp(-x[2] * tk), s = std::sin(x[1] * tk + x[3]),
                   c = std::cos(x[1] * tk + x[3]);
      (*r)(k) = x[0] * d * s + (np == 5 ? x[4] : 0.0) - e[k];
      if (J) {
        (*J)(k, 0) = d * s;
        (*J)(k, 1) = x[0] * d * c * tk;
        (*J)(k, 2) = -x[0] * d * s * tk;
        (*J)(k, 3) = x[0] * d * c;
        if (np == 5) (*J)(k, 4) = 1;
      }
    }
  };
  double x[5] = {p.A, p.omega, p.gamma, p.phase, p.offset};
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  residual(x, &r, &J);
  double cost = r.squaredNorm(), lambda = 1e-3;
  bool converged = false;
  for (int it = 0; it < 200 && !converged; ++it) {
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    Eigen::MatrixXd Adamped = JtJ;
    for (int i = 0; i < np; ++i) Adamped(i, i) *= 1 + lambda;
    const Eigen::VectorXd dx = Adamped.ldlt().solve(-g);
    double y[5];
    for (int i = 0; i < 5; ++i) y[i] = x[i] + (i < np ? dx(i) : 0.0);
    Eigen::VectorXd ry;
    residual(y, &ry, nullptr);
    const double cy = ry.squaredNorm();
    if (std::isfinite(cy) && cy <= cost) {
      const double gain = cost - cy;
      std::copy(y, y + 5, x);
      residual(x, &r, &J);
      converged = gain <= 1e-14 * cost || dx.norm() <= 1e-12 * (std::fabs(x[1]) + std::fabs(x[0]));
      cost = cy;
      lambda = std::max(lambda / 3, 1e-12);
    } else {
      lambda *= 4;
      if (lambda > 1e12) break;
    }
  }
  double peak = 0;
  for (Real v : e) peak = std::max(peak, std::fabs(v - (np == 5 ? x[4] : 0.0)));
  p.A = x[0], p.omega = x[1], p.gamma = x[2], p.phase = x[3], p.offset = np == 5 ? x[4] : 0.0;
  if (p.A < 0) p.A = -p.A, p.phase += M_PI;
  p.rms = peak > 0 ? std::sqrt(cost / t.size()) / peak : NAN;
  p.ok = converged && std::isfinite(p.omega) && p.omega > 0;
  return p;
}

std::vector<Real> OddPart(const std::vector<Real> &tp, const std::vector<Real> &ep,
                          const std::vector<Real> &tm, const std::vector<Real> &em) {
  std::vector<Real> e = ep;
  size_t j = 0;
  for (size_t k = 0; k < e.size(); ++k) {
    const Real t = tp[k];
    while (j + 2 < tm.size() && tm[j + 1] < t) ++j;
    Real m = em.empty() ? 0 : em.back();
    if (j + 1 < tm.size()) {
      const Real w = (t - tm[j]) / (tm[j + 1] - tm[j]);
      m = em[j] + std::min<Real>(1, std::max<Real>(0, w)) * (em[j + 1] - em[j]);
    }
    e[k] = 0.5 * (e[k] - m);
  }
  return e;
}

PetscErrorCode WriteOscillationSeries(MPI_Comm comm, const char *option, const char *path,
                                      const std::vector<Real> &t, const std::vector<Real> &ep,
                                      const std::vector<Real> &e) {
  PetscFunctionBeginUser;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  // the header of names, the units in the sidecar PATH-metadata.json (core/csv_table.hpp)
  static const std::vector<CsvColumn> columns = {
      {"t", "s", "double", "time of the run started with +u"},
      {"eps_plus", "-", "double", "shape amplitude eps of the run started with +u"},
      {"eps_minus_interpolated", "-", "double",
       "shape amplitude eps of the run started with -u, interpolated to t"},
      {"eps_odd", "-", "double", "odd part (eps_plus - eps_minus) / 2, the fitted series"}};
  int ok = 1;
  std::string error;
  if (rank == 0) {
    FILE *fp = std::fopen(path, "w");
    ok = fp != nullptr;
    if (fp) {
      std::fputs(CsvHeader(columns).c_str(), fp);
      for (size_t k = 0; k < e.size(); ++k)
        std::fprintf(fp, "%.9e,%.9e,%.9e,%.9e\n", (double)t[k], (double)ep[k],
                     (double)(ep[k] - 2 * e[k]), (double)e[k]);
      ok = std::fclose(fp) == 0;
    }
    if (!ok) error = std::string("cannot write ") + path;
    if (ok)
      ok = WriteCsvMetadata(
          path, columns, "impactsph oscillation series: the shape amplitude of the +u and -u runs",
          &error);
  }
  PetscCallMPI(MPI_Bcast(&ok, 1, MPI_INT, 0, comm));
  char msg[PETSC_MAX_PATH_LEN + 128] = "";
  if (rank == 0) std::snprintf(msg, sizeof msg, "%s", error.c_str());
  PetscCallMPI(MPI_Bcast(msg, (int)sizeof msg, MPI_CHAR, 0, comm));
  PetscCheck(ok, comm, PETSC_ERR_FILE_WRITE, "%s: %s", option, msg);
  PetscFunctionReturn(0);
}

PetscErrorCode ReadOscillationVerdict(MPI_Comm comm, const char *name, OscillationVerdict *v) {
  PetscFunctionBeginUser;
  PetscBool check = v->check_damping ? PETSC_TRUE : PETSC_FALSE,
            check_f = v->check_frequency ? PETSC_TRUE : PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "Verification against the two-fluid viscous theory",
                    "impactsph");
  PetscCall(OptionsReal(
      "-verify_tolerance",
      "Tolerance on |omega / omega_theory - 1|, omega_theory the two-fluid viscous normal mode [-]",
      name, v->tol_omega, &v->tol_omega, nullptr));
  PetscCall(OptionsReal("-verify_damping_tolerance", "Tolerance on |gamma / gamma_theory - 1| [-]",
                        name, v->tol_gamma, &v->tol_gamma, nullptr));
  PetscCall(OptionsBool(
      "-verify_damping",
      "Assert the damping rate (false: report it only, see the surface-tension results)", name,
      check, &check, nullptr));
  PetscCall(
      OptionsBool("-verify_frequency",
                  "Assert the frequency (false: report it only, see the surface-tension results)",
                  name, check_f, &check_f, nullptr));
  PetscOptionsEnd();
  v->check_damping = check;
  v->check_frequency = check_f;
  PetscCall(CheckTolerance(comm, "-verify_tolerance", v->tol_omega));
  PetscCall(CheckTolerance(comm, "-verify_damping_tolerance", v->tol_gamma));
  PetscFunctionReturn(0);
}

PetscErrorCode VerifyOscillation(MPI_Comm comm, const OscillationVerdict &v,
                                 const std::vector<Real> &t, const std::vector<Real> &e,
                                 const capillary::Mode &theory) {
  PetscFunctionBeginUser;
  const DampedSine fit = FitDampedSine(t, e, v.with_offset);
  const Real omega_t = theory.Omega(), gamma_t = theory.Gamma();
  PetscCall(PetscPrintf(
      comm,
      "# %s: %d steps, %.2f s wall%s; fit from t = %g s over %d half periods (rms residual %.3f): "
      "omega %.6e rad/s "
      "(%.4f of the viscous theory's, %.4f of Lamb's), gamma %.4e 1/s (%.3f of the theory's)\n",
      v.name, v.steps, v.wall, v.runs, (double)v.t_fit, fit.half_periods, fit.rms, fit.omega,
      fit.omega / omega_t, fit.omega / theory.omega_inviscid, fit.gamma, fit.gamma / gamma_t));
  VerifyReport report(comm, v.name);
  const Real nan = NAN;
  const std::string p = v.prefix;
  if (v.check_frequency)
    PetscCall(
        report.Check((p + "frequency").c_str(), fit.ok ? fit.omega : nan, omega_t, v.tol_omega));
  else
    PetscCall(
        report.Report((p + "frequency").c_str(), fit.ok ? fit.omega : nan, omega_t, v.tol_omega));
  if (v.check_damping)
    PetscCall(
        report.Check((p + "damping").c_str(), fit.ok ? fit.gamma : nan, gamma_t, v.tol_gamma));
  else
    PetscCall(
        report.Report((p + "damping").c_str(), fit.ok ? fit.gamma : nan, gamma_t, v.tol_gamma));
  PetscCall(report.Report((p + "frequency_vs_inviscid_lamb").c_str(), fit.ok ? fit.omega : nan,
                          theory.omega_inviscid, 1.0));
  PetscCall(report.Finish());
  PetscFunctionReturn(0);
}

PetscErrorCode RunOscillationCase(
    MPI_Comm comm, OscillationVerdict v, bool both, const char *series_option, const char *series,
    const std::function<PetscErrorCode(Real, OscillationRun *)> &simulate) {
  PetscFunctionBeginUser;
  OscillationRun plus, minus;
  PetscCall(simulate(1, &plus));
  if (ListingOnly()) PetscFunctionReturn(0);  // -help: no step taken, nothing to check
  std::vector<Real> e = plus.eps;
  if (both) {
    PetscCall(simulate(-1, &minus));
    e = OddPart(plus.t, plus.eps, minus.t, minus.eps);
  }
  if (series && series[0])
    PetscCall(WriteOscillationSeries(comm, series_option, series, plus.t, plus.eps, e));
  v.with_offset = !both;
  v.steps = plus.steps + minus.steps, v.wall = plus.wall + minus.wall,
  v.runs = both ? " (+u and -u runs)" : "";
  PetscCall(VerifyOscillation(comm, v, plus.t, e, plus.theory));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
