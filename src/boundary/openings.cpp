// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/boundary/openings.hpp"

#include <cmath>

namespace impactsph {

void Openings::Setup(const OpeningsLayout &layout, PetscInt gas_phase, Real gas_mass, Real gas_rho,
                     const std::vector<std::array<Real, 2>> &inlet, Real top_z, GlobalId first_id) {
  layout_ = layout;
  gas_ = gas_phase;
  gas_mass_ = gas_mass;
  gas_rho_ = gas_rho;
  inlet_ = inlet;
  z_last_ = top_z;
  t_last_ = 0;
  next_id_ = first_id;
}

void Openings::SetInletSpeed(Real w, Real t) {
  z_last_ -= w_ * (t - t_last_);  // the top layer where the old speed left it
  t_last_ = t;
  w_ = w;
}

PetscErrorCode Openings::RegisterFields(Particles &particles) {
  PetscFunctionBeginUser;
  PetscCall(particles.RegisterField(field::kZone, PETSC_INT, 1));
  PetscFunctionReturn(0);
}

void Openings::MakeUnits(std::unique_ptr<Term> *buffers, std::unique_ptr<Term> *outflow) {
  auto zones = std::make_unique<BufferState>();
  auto out = std::make_unique<OutflowBuffer>(
      zones.get(), [](const Real *x, Real *n) {  // radial, parallel to the plate
        const Real r = std::hypot(x[0], x[1]);
        n[0] = r > 0 ? x[0] / r : 0;
        n[1] = r > 0 ? x[1] / r : 0;
        n[2] = 0;
      });
  outflow_unit_ = out.get();
  *buffers = std::move(zones);
  *outflow = std::move(out);
}

PetscErrorCode Openings::Save(StateSection *s) const {
  PetscFunctionBeginUser;
  s->reals = {w_, z_last_, t_last_, t_first_entry_, t_last_entry_, wt_};
  s->ints = {(long long)next_id_, created_, entered_, n_first_entry_, n_last_entry_, outflow_};
  PetscFunctionReturn(0);
}

PetscErrorCode Openings::Load(MPI_Comm comm, const StateSection &s) {
  PetscFunctionBeginUser;
  PetscCheck(s.reals.size() == 6 && s.ints.size() == 6, comm, PETSC_ERR_FILE_UNEXPECTED,
             "checkpoint section openings: %d reals and %d integers, expected 6 and 6",
             (int)s.reals.size(), (int)s.ints.size());
  w_ = s.reals[0];
  z_last_ = s.reals[1];
  t_last_ = s.reals[2];
  t_first_entry_ = s.reals[3];
  t_last_entry_ = s.reals[4];
  wt_ = s.reals[5];
  next_id_ = (GlobalId)s.ints[0];
  created_ = s.ints[1];
  entered_ = s.ints[2];
  n_first_entry_ = s.ints[3];
  n_last_entry_ = s.ints[4];
  outflow_ = s.ints[5];
  PetscFunctionReturn(0);
}

PetscErrorCode Openings::PreMigration(Particles &P, const Materials &mat, Real t,
                                      MassBookkeeping *book) {
  PetscFunctionBeginUser;
  PetscCheck(outflow_unit_, P.Comm(), PETSC_ERR_ORDER, "Openings::PreMigration: MakeUnits first");
  PetscCall(UpdateZones(P, mat, t));
  PetscCall(CreateInletLayers(P, mat, t, book));
  PetscFunctionReturn(0);
}

// Zone transitions through the inlet plane and the outflow cylinder, and the buffers' motion.
PetscErrorCode Openings::UpdateZones(Particles &P, const Materials &mat, Real t) {
  PetscFunctionBeginUser;
  PetscInt n;
  Real *x, *u;
  PetscInt *phase, *zone;
  PetscCall(P.LocalSize(&n));
  PetscCall(P.GetField(field::kPosition, &x));
  PetscCall(P.GetField(field::kVelocity, &u));
  PetscCall(P.GetField(field::kPhase, &phase));
  PetscCall(P.GetField(field::kZone, &zone));
  long long entered = 0, outflow = 0,
            from_buffer =
                0;  // net inlet crossings, net outflow crossings, buffer particles crossing z_in
  const std::vector<Real> &bu =
      outflow_unit_->BufferVelocity();  // local order of the last evaluation: before migration
  const Real Rw2 = layout_.outflow.radius * layout_.outflow.radius;
  for (PetscInt i = 0; i < n; ++i) {
    if (mat.Get((int)phase[i]).IsWall()) continue;
    const Real *xi = x + 3 * i;
    const Real r2 = xi[0] * xi[0] + xi[1] * xi[1];
    if (zone[i] == kInterior && xi[2] >= layout_.inlet.plane &&
        r2 < layout_.inlet.radius * layout_.inlet.radius) {
      zone[i] = kInletBuffer;  // pushed back up into the inlet: it rejoins the plug
      --entered;
    }
    if (zone[i] == kInletBuffer) {
      if (xi[2] < layout_.inlet.plane) {
        zone[i] = kInterior;  // joins the flow in the tube
        u[3 * i] += wt_;
        ++entered;
        ++from_buffer;
      } else {
        u[3 * i] = u[3 * i + 1] = 0;
        u[3 * i + 2] = -w_;
      }
    } else if (xi[2] < layout_.outflow.below) {
      const PetscInt was = zone[i];
      zone[i] = r2 >= Rw2 ? kOutflowBuffer : kInterior;
      if (phase[i] == gas_)
        outflow += (zone[i] == kOutflowBuffer) -
                   (was == kOutflowBuffer);  // net gas crossings of the outflow cylinder
      // an outflow buffer particle moves with the flow next to it (when it has interior
      // neighbours), so the buffer drains and does not dam the outflow
      if (was == kOutflowBuffer && zone[i] == kOutflowBuffer && (size_t)(3 * i + 2) < bu.size() &&
          std::isfinite(bu[3 * i])) {
        // no backflow: the buffer takes only the outward part of the normal velocity, so it
        // never recedes from the removal radius (which would empty its outer edge)
        const Real r = std::sqrt(r2), n0 = xi[0] / r, n1 = xi[1] / r;
        const Real un = std::min<Real>(0, bu[3 * i] * n0 + bu[3 * i + 1] * n1);
        u[3 * i] = bu[3 * i] - un * n0;
        u[3 * i + 1] = bu[3 * i + 1] - un * n1;
      }
      // buffer particles feel no wall: they move parallel to the plate (the outflow is radial)
      if (zone[i] == kOutflowBuffer) u[3 * i + 2] = 0;
    }
  }
  PetscCall(P.RestoreField(field::kZone, &zone));
  PetscCall(P.RestoreField(field::kPhase, &phase));
  PetscCall(P.RestoreField(field::kVelocity, &u));
  PetscCall(P.RestoreField(field::kPosition, &x));
  long long loc[3] = {entered, outflow, from_buffer}, glob[3];
  PetscCallMPI(MPI_Allreduce(loc, glob, 3, MPI_LONG_LONG, MPI_SUM, P.Comm()));
  entered_ += glob[0];
  outflow_ += glob[1];
  // The end points of the measured flux are the steps at which a layer crosses z_in (the plug
  // moves whole layers: at least half a layer in one step). Gas that drifts back above z_in
  // rejoins the plug (-1) and crosses again a few steps later (+1) one particle at a time: such
  // steps are no layer crossing (taken as end points, they made n_last == n_first and the
  // measured flux exactly 0 in a run with one layer crossing).
  if (glob[2] > 0 && 2 * glob[2] >= (long long)inlet_.size()) {
    if (t_first_entry_ < 0) {
      t_first_entry_ = t;
      n_first_entry_ = entered_;
    }
    t_last_entry_ = t;
    n_last_entry_ = entered_;
  }
  PetscFunctionReturn(0);
}

// New inlet layers whenever the top layer has moved down by dx, all created on rank 0 (they
// migrate to their owners right after).
PetscErrorCode Openings::CreateInletLayers(Particles &P, const Materials &mat, Real t,
                                           MassBookkeeping *book) {
  PetscFunctionBeginUser;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(P.Comm(), &rank));
  const Real dx = layout_.dx;
  const long long nl = (long long)inlet_.size();
  while (w_ > 0 && z_last_ - w_ * (t - t_last_) + dx <= layout_.inlet.top - 0.5 * dx) {
    const Real z = z_last_ - w_ * (t - t_last_) + dx;
    if (rank == 0) {
      PetscInt first;
      PetscCall(P.AppendZeroed((PetscInt)nl, &first));
      CoreFields f;
      PetscCall(P.GetCoreFields(&f));
      FieldView<PetscInt> zv;
      PetscCall(zv.Get(P, field::kZone));
      for (long long q = 0; q < nl; ++q) {
        const PetscInt a = first + (PetscInt)q;
        f.x[3 * a] = inlet_[q][0];
        f.x[3 * a + 1] = inlet_[q][1];
        f.x[3 * a + 2] = z;
        f.u[3 * a + 2] = -w_;
        f.m[a] = gas_mass_;
        f.V[a] = gas_mass_ / gas_rho_;
        f.rho[a] = gas_rho_;
        f.p[a] = mat.BackgroundPressure();
        f.phase[a] = gas_;
        zv[a] = kInletBuffer;
        f.id[a] = next_id_ + q;  // deterministic: the same on any number of ranks
      }
      PetscCall(zv.Restore());
      PetscCall(P.RestoreCoreFields(&f));
    }
    next_id_ += nl;
    created_ += nl;
    book->Count(book->added_per_phase, gas_, nl);
    z_last_ = z;
    t_last_ = t;
  }
  P.SetNextId(std::max(P.NextId(), next_id_));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
