// SPDX-License-Identifier: BSD-2-Clause
// A damped oscillation read from a time series: the least-squares fit of
// e(t) = A e^{-gamma t} sin(omega t + phase) (+ c when asked) by Levenberg-Marquardt, started
// from the zero crossings (period) and the ratio of successive extrema (rate). Used by the
// dynamic surface-tension cases (oscillating drop, capillary wave).
#pragma once
#include <functional>
#include <vector>

#include "impactsph/core/types.hpp"
#include "impactsph/verification/capillary_theory.hpp"

namespace impactsph {

struct DampedSine {
  double A = 0, omega = 0, gamma = 0, phase = 0, offset = 0;  // [-], [rad/s], [1/s], [rad], [-]
  double rms = 0;        // rms residual relative to max |e - offset|
  int half_periods = 0;  // crossings of the series minus one
  bool ok = false;       // converged, and at least 2 half periods seen
};

// t, e: samples (t increasing). with_offset: fit a constant as well.
DampedSine FitDampedSine(const std::vector<Real> &t, const std::vector<Real> &e, bool with_offset);

// The odd part (e_plus - e_minus) / 2 of a run started with +u and one started with -u, on
// the first run's times (the second's linearly interpolated): what the lattice does by
// itself (its start-up, its own content of the mode) is even in u and cancels.
std::vector<Real> OddPart(const std::vector<Real> &t_plus, const std::vector<Real> &e_plus,
                          const std::vector<Real> &t_minus, const std::vector<Real> &e_minus);

// t, e_plus, e_minus (interpolated) and the odd part as CSV (rank 0 writes; the error, on
// every rank, names the option and the file). Collective.
PetscErrorCode WriteOscillationSeries(MPI_Comm comm, const char *option, const char *path,
                                      const std::vector<Real> &t, const std::vector<Real> &e_plus,
                                      const std::vector<Real> &e_odd);

// The verdict of a dynamic surface-tension case: the damped-sine fit of e(t) (from the series'
// first time on) against the theory's mode, printed, then VERIFY <name> <prefix>frequency
// (within tol_omega; reported only when check_frequency is false), <prefix>damping (within
// tol_gamma; reported only when check_damping is false) and <prefix>frequency_vs_inviscid_lamb
// (reported), and an error when a check failed. run: "<steps> steps, <wall> s wall ..." context for
// the printed line. Collective.
struct OscillationVerdict {
  const char *name = "", *prefix = "";
  Real t_fit = 0, tol_omega = 0.03, tol_gamma = 0.15;
  bool check_frequency = true, check_damping = true, with_offset = false;
  int steps = 0;
  double wall = 0;
  const char *runs = "";
};
// -verify_tolerance, -verify_damping_tolerance, -verify_damping into v (tolerances checked).
PetscErrorCode ReadOscillationVerdict(MPI_Comm comm, const char *case_name, OscillationVerdict *v);
PetscErrorCode VerifyOscillation(MPI_Comm comm, const OscillationVerdict &v,
                                 const std::vector<Real> &t, const std::vector<Real> &e,
                                 const capillary::Mode &theory);

// One run of a dynamic case started with sign * its mode's velocity: eps(t) from the fit's
// start on, the theory's mode for it, its steps and wall time.
struct OscillationRun {
  std::vector<Real> t, eps;
  capillary::Mode theory{};
  int steps = 0;
  double wall = 0;
};

// The pattern of the dynamic cases: simulate(+1) and, when both, simulate(-1) and their odd
// part; the series to `series` when given (its option named in errors); then the verdict (v's
// steps, wall and runs filled here). simulate(sign, run) returns early, with an empty run,
// under -help. Collective.
PetscErrorCode RunOscillationCase(
    MPI_Comm comm, OscillationVerdict v, bool both, const char *series_option, const char *series,
    const std::function<PetscErrorCode(Real sign, OscillationRun *run)> &simulate);

}  // namespace impactsph
