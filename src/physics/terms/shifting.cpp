// SPDX-License-Identifier: BSD-2-Clause
// Particle shifting in rate form (Lind et al. 2012; Skillen et al. 2013; the anti-pairing
// term of Monaghan 2000 as in Sun et al. 2017). Not part of the paper's scheme: an option.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "impactsph/core/options.hpp"
#include "impactsph/operators/pair_loop.hpp"
#include "impactsph/physics/terms.hpp"

namespace impactsph {

PetscErrorCode ShiftingTerm::SetFromOptions(const TermEnv &env) {
  PetscFunctionBeginUser;
  const Materials &mat = *env.materials;
  char *names[16];
  PetscInt nnames = 16;
  PetscBool set = PETSC_FALSE;
  PetscOptionsBegin(env.comm, nullptr, "Particle shifting", "impactsph");
  PetscCall(
      OptionsReal("-shifting_A",
                  "Shifting coefficient A of du_s = -A h U grad C [-] (Skillen et al. 2013: 1-6)",
                  "ShiftingTerm", A_, &A_, nullptr));
  PetscCall(OptionsReal("-shifting_R", "Anti-pairing weight R of (1 + R (W/W(dx))^n) [-]",
                        "ShiftingTerm", R_, &R_, nullptr));
  PetscCall(
      OptionsReal("-shifting_n", "Anti-pairing exponent n [-]", "ShiftingTerm", n_, &n_, nullptr));
  PetscCall(OptionsReal("-shifting_speed",
                        "Reference speed U [m/s]; 0: the largest fluid speed of each evaluation",
                        "ShiftingTerm", speed_, &speed_, nullptr));
  PetscCall(OptionsBool("-shifting_speed_of_sound",
                        "Reference speed U = the largest speed of sound of the shifted phases "
                        "(the transport-velocity form of Adami et al. 2013 in rate form, with "
                        "-p_back 0: examples/transport-velocity.opts)",
                        "ShiftingTerm", sound_, &sound_, nullptr));
  PetscCall(OptionsBool("-shifting_velocity_correction",
                        "Carry u to the shifted position: du/dt += (du_s . grad) u", "ShiftingTerm",
                        correct_, &correct_, nullptr));
  PetscCall(OptionsStringArray("-shifting_phases",
                               "Phases whose particles are shifted (default: every fluid phase)",
                               "ShiftingTerm", names, &nnames, &set));
  PetscOptionsEnd();
  shifted_.assign(mat.NumPhases(), 0);
  for (int k = 0; k < mat.NumPhases(); ++k) shifted_[k] = !set && !mat.Get(k).IsWall();
  for (PetscInt j = 0; set && j < nnames; ++j) {
    const int k = mat.Find(names[j]);
    std::string given = names[j];
    PetscCall(PetscFree(names[j]));
    PetscCheck(k >= 0 && !mat.Get(k).IsWall(), env.comm, PETSC_ERR_ARG_WRONG,
               "-shifting_phases: %s is not a fluid phase of -phases", given.c_str());
    shifted_[k] = 1;
  }
  PetscCheck(std::isfinite(A_) && A_ >= 0 && A_ <= 20, env.comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-shifting_A must be in [0, 20], got %g", (double)A_);
  PetscCheck(std::isfinite(R_) && R_ >= 0 && R_ <= 1, env.comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-shifting_R must be in [0, 1], got %g", (double)R_);
  PetscCheck(std::isfinite(n_) && n_ >= 1 && n_ <= 8, env.comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-shifting_n must be in [1, 8], got %g", (double)n_);
  PetscCheck(std::isfinite(speed_) && speed_ >= 0, env.comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-shifting_speed must be >= 0 m/s (0: the largest fluid speed), got %g",
             (double)speed_);
  char given[32];
  std::snprintf(given, sizeof given, "%g", (double)speed_);  // PETSc's %g prints 2 as "2."
  PetscCheck(!(sound_ && speed_ > 0), env.comm, PETSC_ERR_ARG_INCOMP,
             "-shifting_speed_of_sound and -shifting_speed %s m/s both set the reference speed U: "
             "give one",
             given);
  if (sound_) {  // a constant: D = A h c
    speed_ = 0;
    for (int k = 0; k < mat.NumPhases(); ++k)
      if (shifted_[k]) speed_ = std::max(speed_, mat.Get(k).c);
  }
  w_dx_ = env.kernel->W(env.cfg->dx);
  RecordChoice("-shifting_A", A_);
  RecordChoice("-shifting_R", R_);
  RecordChoice("-shifting_n", n_);
  RecordChoice("-shifting_speed", speed_);
  RecordChoice("-shifting_speed_of_sound", sound_ ? "true" : "false");
  RecordChoice("-shifting_velocity_correction", correct_ ? "true" : "false");
  std::string shifted;
  for (int k = 0; k < mat.NumPhases(); ++k)
    if (shifted_[k]) shifted += (shifted.empty() ? "" : ",") + mat.Get(k).name;
  RecordChoice("-shifting_phases", shifted);
  PetscFunctionReturn(0);
}

PetscErrorCode ShiftingTerm::Apply(const TermEnv &env, Evaluation &e) {
  PetscFunctionBeginUser;
  const int dim = e.dim;
  const PetscInt n = e.n;
  Real U = speed_;
  if (U == 0) {  // a maximum is exact in any order: rank-independent
    Real u2 = 0;
    for (PetscInt i = 0; i < n; ++i) {
      if (e.prescribed[i] || !shifted_[e.phase[i]]) continue;
      Real s = 0;
      for (int d = 0; d < dim; ++d) s += e.u_given[dim * i + d] * e.u_given[dim * i + d];
      u2 = std::max(u2, s);
    }
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &u2, 1, MPIU_REAL, MPI_MAX, env.comm));
    U = std::sqrt(u2);
  }
  const Real D = A_ * env.kernel->H() * U;  // [m^2/s]
  const Real inv_w = 1.0 / w_dx_, R = R_, pw = n_;
  const bool integer4 = pw == 4;
  const QuinticKernel &kernel = *env.kernel;
  const std::vector<Real> &V = e.s.V, &us = e.s.u;
  e.drift.assign((size_t)n * dim, 0.0);
  ForEachOwnedNeighbourhood<PairValues::kF, true>(
      env.nb->Cells(), kernel, kernel.Support(), work_,
      [&](PetscInt, PetscInt i) { return e.prescribed[i] != 0 || !shifted_[e.phase[i]]; },
      [&](PetscInt a, PetscInt i, const NeighbourList &nl, const Real *F) {
        Real gc[3] = {0, 0, 0}, gu[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
        const Real *ua = &us[(size_t)dim * a];
        for (PetscInt j = 0; j < nl.n; ++j) {
          const PetscInt b = nl.b[j];
          const Real r[3] = {nl.dx[j], nl.dy[j], nl.dz[j]};
          const Real q = kernel.W(std::sqrt(nl.r2[j])) * inv_w;
          const Real tensile = integer4 ? (q * q) * (q * q) : std::pow(q, pw);
          const Real s = V[b] * F[j];
          for (int d = 0; d < dim; ++d) gc[d] += s * (1.0 + R * tensile) * r[d];
          for (int c = 0; c < dim; ++c) {
            const Real du = us[(size_t)dim * b + c] - ua[c];
            for (int d = 0; d < dim; ++d) gu[c][d] += s * du * r[d];
          }
        }
        Real *drift = &e.drift[(size_t)dim * i];
        for (int d = 0; d < dim; ++d) drift[d] = -D * gc[d];
        if (!correct_) return;
        for (int c = 0; c < dim; ++c) {
          Real conv = 0;
          for (int d = 0; d < dim; ++d) conv += gu[c][d] * drift[d];
          e.accel[(size_t)dim * i + c] += conv;
        }
      });
  PetscFunctionReturn(0);
}

}  // namespace impactsph
