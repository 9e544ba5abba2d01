// SPDX-License-Identifier: BSD-2-Clause
// The evaluation side of the openings: the buffers' ambient state and the outflow condition.
#include <cmath>

#include "impactsph/boundary/openings.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/operators/kernel_values.hpp"
#include "impactsph/operators/pair_loop.hpp"

namespace impactsph {

PetscErrorCode BufferState::Rebuild(const TermEnv &env, const Particles &particles) {
  PetscFunctionBeginUser;
  const PetscInt n = env.nb->NumOwned();
  zone_.resize(env.nb->NumTotal());
  FieldView<PetscInt> zone;
  PetscCall(zone.Get(particles, field::kZone));
  for (PetscInt i = 0; i < n; ++i) zone_[i] = zone[i];
  PetscCall(zone.Restore());
  PetscCall(
      env.nb->FillGhosts(zone_.data()));  // ghosted: outflow buffers read their neighbours' zones
  PetscFunctionReturn(0);
}

PetscErrorCode BufferState::Apply(const TermEnv &env, Evaluation &e) {
  PetscFunctionBeginUser;
  const Materials &mat = *env.materials;
  zone_sorted_.resize(e.n_total);
  env.nb->Cells().Gather(zone_.data(), zone_sorted_.data());
  for (PetscInt i = 0; i < e.n; ++i) {
    if (zone_[i] == kInterior) continue;
    e.prescribed[i] = 1;
    const Phase &ph = mat.Get((int)e.phase[i]);
    if (ph.IsWall()) continue;
    e.rho[i] = ph.rho0;  // buffer at an opening: ambient state
    e.p[i] = mat.BackgroundPressure();
    e.nu[i] = ph.Nu();
  }
  PetscFunctionReturn(0);
}

PetscErrorCode OutflowBuffer::SetFromOptions(const TermEnv &env) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(env.comm, nullptr, "Outflow buffer", "impactsph");
  PetscCall(OptionsReal("-outflow_impedance",
                        "Outflow buffer pressure p_back + Z rho0 c u_n: Z in units of rho0 c [-] "
                        "(1: non-reflecting for "
                        "normal plane waves; 0: p = p_back, which reflects them)",
                        "OutflowBuffer", impedance_, &impedance_, nullptr));
  PetscCall(OptionsBool("-outflow_characteristic",
                        "Outflow buffer at p_back moving with the outgoing invariant: u_n = "
                        "u_n,interior + (p_interior - p_back) / (rho0 c) "
                        "(instead of the impedance pressure)",
                        "OutflowBuffer", characteristic_, &characteristic_, nullptr));
  PetscOptionsEnd();
  PetscCheck(std::isfinite(impedance_) && impedance_ >= 0 && impedance_ <= 10, env.comm,
             PETSC_ERR_ARG_OUTOFRANGE,
             "-outflow_impedance must be in [0, 10] (units of rho0 c), got %g", (double)impedance_);
  RecordChoice("-outflow_impedance", impedance_);
  RecordChoice("-outflow_characteristic", characteristic_ ? "true" : "false");
  PetscFunctionReturn(0);
}

PetscErrorCode OutflowBuffer::Apply(const TermEnv &env, Evaluation &e) {
  PetscFunctionBeginUser;
  const int dim = e.dim;
  const Materials &mat = *env.materials;
  const QuinticKernel &kernel = *env.kernel;
  const std::vector<PetscInt> &zone = zones_->ZoneLocal(), &zone_sorted = zones_->ZoneSorted();
  buffer_u_.assign((size_t)e.n * dim, NAN);
  buffer_p_.assign((size_t)e.n, NAN);
  // The Shepard means over the interior fluid neighbours (ghosted velocities and pressures),
  // their kernel values only (KeptKernelValues)
  const PetscInt nt = (PetscInt)zone_sorted.size();
  interior_.resize(nt);
  for (PetscInt b = 0; b < nt; ++b)
    interior_[b] = zone_sorted[b] == kInterior && !mat.Get((int)e.s.phase[b]).IsWall();
  PairWork work;
  KeptKernelValues interior;
  ForEachOwnedNeighbourhood<PairValues::kNone, false>(
      env.nb->Cells(), kernel, kernel.Support(), work,
      [&](PetscInt, PetscInt i) { return zone[i] != kOutflowBuffer; },
      [&](PetscInt, PetscInt i, const NeighbourList &nl, const Real *) {
        interior.Fill(kernel, nl, interior_.data());
        Real sw = 0, sp = 0, su[3] = {0, 0, 0};
        for (PetscInt t = 0; t < interior.n; ++t) {
          const PetscInt b = interior.b[t];
          const Real wj = interior.w[t];
          sw += wj;
          sp += wj * e.s.p[b];
          for (int d = 0; d < dim; ++d) su[d] += wj * e.s.u[dim * b + d];
        }
        if (sw > 0) {
          for (int d = 0; d < dim; ++d) buffer_u_[dim * i + d] = su[d] / sw;
          buffer_p_[i] = sp / sw;
        }
      });
  // The outflow condition: outgoing acoustic waves leave.
  for (PetscInt i = 0; i < e.n; ++i) {
    if (zone[i] != kOutflowBuffer || !std::isfinite(buffer_u_[dim * i])) continue;
    Real nrm[3] = {0, 0, 0}, un = 0;
    normal_(e.x + dim * i, nrm);
    for (int d = 0; d < dim; ++d) un += buffer_u_[dim * i + d] * nrm[d];
    const Phase &ph = mat.Get((int)e.phase[i]);
    if (characteristic_) {  // p_back, and the velocity of the outgoing invariant p + rho0 c u_n
      const Real du = (buffer_p_[i] - mat.BackgroundPressure()) / (ph.rho0 * ph.c);
      for (int d = 0; d < dim; ++d) buffer_u_[dim * i + d] += du * nrm[d];
    } else {
      e.p[i] = mat.BackgroundPressure() + impedance_ * ph.rho0 * ph.c * un;
    }
  }
  PetscFunctionReturn(0);
}

}  // namespace impactsph
