// SPDX-License-Identifier: BSD-2-Clause
// The TS type "kdk": kick-drift-kick leapfrog (velocity Verlet) for eq. (4), one evaluation
// of the right-hand side per step. With variable dt (eq. 10) each step is
//   u_h     = u_n + dt/2 a_n                     (kick)
//   x_n+1   = x_n + dt (u_h + s_n)               (drift; s = particle-shifting drift)
//   a_n+1   = a(x_n+1, u_h)                      (the step's one evaluation)
//   u_n+1   = u_h + dt/2 a_n+1                   (kick)
// and a_n+1, s_n+1 are kept in the particle field step_rate for the next step's first kick:
// they travel with the particles through migration and into checkpoints, so a restart
// continues bit for bit. Pressure and surface tension depend on positions only: for them
// this is the symplectic leapfrog, stable for undamped oscillations up to omega dt = 2 (rk 3:
// sqrt 3). The viscous and wall terms depend on u: the evaluation takes the half-step
// velocity u_h, stable for a viscous decay rate lambda up to lambda dt = 2 (as forward
// Euler), so eq. (10) with C2 = 0.125 holds as under rk 3. (The predicted velocity
// u_h + dt/2 a_n of SWIFT and GADGET is stable only to lambda dt = 1: tried, it blows up
// Poiseuille and Couette at C2 = 0.125.)
// -ts_kdk_implicit_viscosity: the implicit units (the viscosity of -imex_implicit_phases) leave
// the kicks and act by backward Euler at the end of the step, at the new positions (a Lie
// splitting: first order in their coupling, L-stable, one linear solve per step), and their
// bound C2 h^2/nu leaves eq. (10).
#include <petsc/private/tsimpl.h>

#include <algorithm>

#include "impactsph/time/kick_drift_kick.hpp"

#include "impactsph/particles/particles.hpp"
#include "impactsph/time/time_scheme.hpp"

namespace impactsph {

namespace {

struct KDK {
  Vec Y = nullptr, F = nullptr;  // the evaluation's state and its right-hand side
  bool primed = false;           // step rates valid for this process's run (kept over TSReset)
  std::vector<Real> uh;          // u_h of the step [m/s]
  KickDriftKickHost *host = nullptr;
};

KickDriftKickHost &Host(TS ts) { return *static_cast<KDK *>(ts->data)->host; }

// Fills the step rates of every particle from F (the right-hand side at the state X).
PetscErrorCode StoreRates(KickDriftKickHost &H, Vec F) {
  PetscFunctionBeginUser;
  Particles &P = H.KdkParticles();
  const int dim = P.Dim(), bs = 2 * dim + 1;
  PetscInt n;
  PetscCall(P.LocalSize(&n));
  const std::vector<Real> &drift = H.KdkLastDrift();
  const Real *f;
  Real *r;
  PetscCall(VecGetArrayRead(F, &f));
  PetscCall(P.GetField(field::kStepRate, &r));
  for (PetscInt i = 0; i < n; ++i) {
    for (int d = 0; d < dim; ++d) {
      r[bs * i + d] = drift.empty() ? 0.0 : drift[dim * i + d];
      r[bs * i + dim + d] = f[2 * dim * i + dim + d];
    }
    r[bs * i + 2 * dim] = 1;
  }
  PetscCall(P.RestoreField(field::kStepRate, &r));
  PetscCall(VecRestoreArrayRead(F, &f));
  PetscFunctionReturn(0);
}

// The first step of this process: the rates of a restart (checkpointed, valid) are used as
// they are; otherwise (a fresh start, a packed state) they are evaluated at the initial state.
PetscErrorCode Prime(TS ts, KDK *k) {
  PetscFunctionBeginUser;
  KickDriftKickHost &H = Host(ts);
  Particles &P = H.KdkParticles();
  const int dim = P.Dim(), bs = 2 * dim + 1;
  PetscInt n;
  PetscCall(P.LocalSize(&n));
  const Real *r;
  int invalid = 0, any = 0;
  PetscCall(P.GetField(field::kStepRate, (Real **)&r));
  for (PetscInt i = 0; i < n && !invalid; ++i) invalid = r[bs * i + 2 * dim] != 1;
  PetscCall(P.RestoreField(field::kStepRate, (Real **)&r));
  PetscCallMPI(MPI_Allreduce(&invalid, &any, 1, MPI_INT, MPI_MAX, P.Comm()));
  if (any) {
    PetscCall(TSComputeRHSFunction(ts, ts->ptime, ts->vec_sol, k->F));
    PetscCall(StoreRates(H, k->F));
  }
  k->primed = true;
  PetscFunctionReturn(0);
}

PetscErrorCode TSStep_KDK(TS ts) {
  PetscFunctionBeginUser;
  KDK *k = static_cast<KDK *>(ts->data);
  KickDriftKickHost &H = Host(ts);
  Particles &P = H.KdkParticles();
  const int dim = P.Dim(), bs = 2 * dim + 1;
  const Real dt = ts->time_step, t = ts->ptime;
  if (!k->primed) PetscCall(Prime(ts, k));
  PetscCall(TSPreStage(ts, t));
  PetscInt n;
  PetscCall(P.LocalSize(&n));
  k->uh.resize((size_t)n * dim);
  {  // kick and drift; particles added since the last evaluation (openings) have no rates yet
    const Real *x, *r;
    Real *y;
    PetscCall(VecGetArrayRead(ts->vec_sol, &x));
    PetscCall(VecGetArray(k->Y, &y));
    PetscCall(P.GetField(field::kStepRate, (Real **)&r));
    for (PetscInt i = 0; i < n; ++i) {
      const Real valid = r[bs * i + 2 * dim] == 1 ? 1.0 : 0.0;
      for (int d = 0; d < dim; ++d) {
        const Real s = valid * r[bs * i + d], a = valid * r[bs * i + dim + d];
        const Real uh = x[2 * dim * i + dim + d] + 0.5 * dt * a;
        k->uh[dim * i + d] = uh;
        y[2 * dim * i + d] = x[2 * dim * i + d] + dt * (uh + s);
        y[2 * dim * i + dim + d] = uh;
      }
    }
    PetscCall(P.RestoreField(field::kStepRate, (Real **)&r));
    PetscCall(VecRestoreArray(k->Y, &y));
    PetscCall(VecRestoreArrayRead(ts->vec_sol, &x));
  }
  PetscCall(TSComputeRHSFunction(ts, t + dt, k->Y, k->F));
  {  // second kick
    const Real *y, *f;
    Real *x;
    PetscCall(VecGetArrayRead(k->Y, &y));
    PetscCall(VecGetArrayRead(k->F, &f));
    PetscCall(VecGetArray(ts->vec_sol, &x));
    for (PetscInt i = 0; i < n; ++i)
      for (int d = 0; d < dim; ++d) {
        x[2 * dim * i + d] = y[2 * dim * i + d];
        x[2 * dim * i + dim + d] = k->uh[dim * i + d] + 0.5 * dt * f[2 * dim * i + dim + d];
      }
    PetscCall(VecRestoreArray(ts->vec_sol, &x));
    PetscCall(VecRestoreArrayRead(k->F, &f));
    PetscCall(VecRestoreArrayRead(k->Y, &y));
  }
  PetscCall(StoreRates(H, k->F));
  PetscCall(H.KdkImplicitKick(ts->vec_sol, dt));  // F holds the explicit part only
  PetscCall(TSPostStage(ts, t + dt, 0, &ts->vec_sol));
  // eq. (10) at the new velocities and the accelerations just evaluated (TSAdapt sph)
  PetscReal next = dt;
  PetscBool accept = PETSC_TRUE;
  PetscCall(TSAdaptChoose(ts->adapt, ts, dt, nullptr, &next, &accept));
  PetscCheck(accept, PetscObjectComm((PetscObject)ts), PETSC_ERR_SUP,
             "-ts_type kdk cannot reject a step (use -ts_adapt_type sph or none)");
  ts->ptime += dt;
  ts->time_step = next;
  PetscFunctionReturn(0);
}

PetscErrorCode TSSetUp_KDK(TS ts) {
  PetscFunctionBeginUser;
  KDK *k = static_cast<KDK *>(ts->data);
  PetscCall(TSCheckImplicitTerm(ts));
  PetscCheck(k->host, PetscObjectComm((PetscObject)ts), PETSC_ERR_ARG_WRONGSTATE,
             "TS type kdk needs a host for its particles (TSKDKSetHost)");
  PetscCheck(k->host->KdkParticles().HasField(field::kStepRate), PetscObjectComm((PetscObject)ts),
             PETSC_ERR_ORDER,
             "-ts_type kdk: the particle field %s was not registered (TimeScheme::RegisterFields "
             "before Particles::FinalizeFields)",
             field::kStepRate);
  PetscCall(VecDuplicate(ts->vec_sol, &k->Y));
  PetscCall(VecDuplicate(ts->vec_sol, &k->F));
  PetscCall(TSGetAdapt(ts, &ts->adapt));
  PetscCall(TSAdaptCandidatesClear(ts->adapt));
  PetscFunctionReturn(0);
}

PetscErrorCode TSReset_KDK(TS ts) {
  PetscFunctionBeginUser;
  KDK *k = static_cast<KDK *>(ts->data);
  PetscCall(VecDestroy(&k->Y));
  PetscCall(VecDestroy(&k->F));
  PetscFunctionReturn(0);
}

PetscErrorCode TSDestroy_KDK(TS ts) {
  PetscFunctionBeginUser;
  PetscCall(TSReset_KDK(ts));
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSKDKSetHost_C", nullptr));
  delete static_cast<KDK *>(ts->data);
  ts->data = nullptr;
  PetscFunctionReturn(0);
}

PetscErrorCode TSView_KDK(TS ts, PetscViewer viewer) {
  PetscFunctionBeginUser;
  PetscBool ascii;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &ascii));
  if (ascii)
    PetscCall(PetscViewerASCIIPrintf(
        viewer, "  kick-drift-kick leapfrog, one evaluation per step at the half-step velocity\n"));
  PetscFunctionReturn(0);
}

PetscErrorCode TSKDKSetHost_KDK(TS ts, KickDriftKickHost *host) {
  PetscFunctionBeginUser;
  static_cast<KDK *>(ts->data)->host = host;
  PetscFunctionReturn(0);
}

PetscErrorCode TSCreate_KDK(TS ts) {
  PetscFunctionBeginUser;
  ts->data = new KDK;
  ts->ops->setup = TSSetUp_KDK;
  ts->ops->step = TSStep_KDK;
  ts->ops->reset = TSReset_KDK;
  ts->ops->destroy = TSDestroy_KDK;
  ts->ops->view = TSView_KDK;
  ts->default_adapt_type = "sph";
  PetscCall(PetscObjectComposeFunction((PetscObject)ts, "TSKDKSetHost_C", TSKDKSetHost_KDK));
  ts->usessnes = PETSC_FALSE;
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RegisterTSKDK() {
  static bool done = false;
  PetscFunctionBeginUser;
  if (!done) PetscCall(TSRegister(kTSKickDriftKick, TSCreate_KDK));
  done = true;
  PetscFunctionReturn(0);
}

PetscErrorCode TSKDKSetHost(TS ts, KickDriftKickHost *host) {
  PetscFunctionBeginUser;
  PetscTryMethod(ts, "TSKDKSetHost_C", (TS, KickDriftKickHost *), (ts, host));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
