// SPDX-License-Identifier: BSD-2-Clause
// Open boundaries of the scheme about the z axis, placed by whoever sets up the case
// (OpeningsLayout; the impact's, Figure 2, in impact/setup/openings_layout.hpp).
// Inlet: a buffer of gas particles above a disc in a plane z = const moves down at the inlet
// speed (a plug); a buffer particle crossing the inlet plane joins the interior; whenever the
// top layer has moved down by dx a new layer is created above it, so the inflow is steady and
// gap-free. Outflow: a gas particle crossing the cylinder of the outflow enters the outflow
// buffer, where it keeps its velocity and the ambient state; it is removed beyond the
// buffer's outer radius.
// Counts per phase make the mass balance exact: inside(t) = inside(0) + created - removed.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include <memory>

#include "impactsph/parallel/migrate.hpp"
#include "impactsph/physics/term.hpp"

namespace impactsph {

namespace field {
constexpr const char *kZone = "zone";  // Zone (PetscInt), registered by Openings::RegisterFields
}  // namespace field

// Interior particles follow eq. (4); buffer particles of the inlet and the outflow move
// with a prescribed velocity and hold the ambient state (they give the interior a complete
// kernel support at an opening).
enum Zone : PetscInt { kInterior = 0, kInletBuffer = 1, kOutflowBuffer = 2 };

// "buffers" (state group, after eq. 7): fluid particles in a buffer hold rho0, p_back and
// nu0 and a prescribed motion (du/dt = 0). Reads the zone field at every rebuild.
class BufferState : public Term {
 public:
  const char *Name() const override { return "buffers"; }
  TermGroup Group() const override {
    return TermGroup::kState;
  }  // not PositionsOnly: sets e.prescribed every evaluation
  int Priority() const override { return 10; }
  unsigned Writes() const override { return kFieldRho | kFieldP | kFieldNu; }
  PetscErrorCode Rebuild(const TermEnv &env, const Particles &particles) override;
  PetscErrorCode Apply(const TermEnv &env, Evaluation &e) override;
  const std::vector<PetscInt> &ZoneLocal() const { return zone_; }  // owned + ghost tail
  const std::vector<PetscInt> &ZoneSorted() const { return zone_sorted_; }

 private:
  std::vector<PetscInt> zone_, zone_sorted_;
};

// "outflow" (boundary group, before the walls): each outflow-buffer particle gets the
// Shepard means of velocity and pressure of its interior fluid neighbours; then either
// the impedance condition p = p_back + Z rho0 c u_n (-outflow_impedance Z) or, with
// -outflow_characteristic, p_back and the velocity of the outgoing invariant
// u_n = u_n,interior + (p_interior - p_back) / (rho0 c). The openings move the buffer with
// BufferVelocity() before each migration. n(x): outward unit normal of the outflow.
class OutflowBuffer : public Term {
 public:
  OutflowBuffer(const BufferState *zones, std::function<void(const Real *x, Real *n)> normal)
      : zones_(zones), normal_(std::move(normal)) {}
  const char *Name() const override { return "outflow"; }
  TermGroup Group() const override { return TermGroup::kBoundary; }
  unsigned Writes() const override { return characteristic_ ? 0u : (unsigned)kFieldP; }
  unsigned ReadsNeighbours() const override { return kFieldP | kFieldU; }
  PetscErrorCode SetFromOptions(const TermEnv &env) override;
  PetscErrorCode Apply(const TermEnv &env, Evaluation &e) override;
  // Per owned particle (dim each) at the last evaluation: the velocity an outflow-buffer
  // particle moves with (NaN when it has no interior neighbour or is not in the buffer).
  const std::vector<Real> &BufferVelocity() const { return buffer_u_; }
  Real Impedance() const { return impedance_; }

 private:
  const BufferState *zones_;
  std::function<void(const Real *, Real *)> normal_;
  Real impedance_ = 1;
  PetscBool characteristic_ = PETSC_FALSE;
  std::vector<Real> buffer_u_, buffer_p_;
  std::vector<unsigned char>
      interior_;  // per sorted slot: interior fluid (the Shepard means' neighbours)
};

// Where the openings are (lengths [m], about the z axis).
struct OpeningsLayout {
  Real dx = 0;  // spacing of the inlet layers
  // Inlet: the disc r < radius in the inlet plane z = plane (z_in), under the plug's buffer
  // plane <= z < top.
  struct Disc {
    Real plane = 0, radius = 0, top = 0;
  } inlet;
  // Outflow: the cylinder r = radius below z = below, the buffer beyond it; particles beyond
  // r = removal are removed.
  struct Cylinder {
    Real radius = 0, below = 0, removal = 0;
  } outflow;
  bool Removed(const Real x[3]) const {
    return x[0] * x[0] + x[1] * x[1] > outflow.removal * outflow.removal;
  }
};

class Openings {
 public:
  // inlet: in-plane points of a new layer [m]; top_z: z of the current top inlet layer [m];
  // first_id: first id for created particles; gas_mass [kg], gas_rho [kg/m^3].
  void Setup(const OpeningsLayout &layout, PetscInt gas_phase, Real gas_mass, Real gas_rho,
             const std::vector<std::array<Real, 2>> &inlet, Real top_z, GlobalId first_id);
  // Inlet speed w [m/s] (downward along -z) from time t [s] on.
  void SetInletSpeed(Real w, Real t);
  Real InletSpeed() const { return w_; }
  // Speed [m/s] along +x given to gas entering the tube through the inlet plane (the
  // tangential part of an oblique inflow; the plug itself moves along the tube axis).
  void SetInletTangentialSpeed(Real wt) { wt_ = wt; }
  // The zone field (before Particles::FinalizeFields).
  static PetscErrorCode RegisterFields(Particles &particles);
  // The scheme units of the openings: "buffers" and "outflow" (radial normal); PreMigration
  // reads the outflow's buffer velocities.
  void MakeUnits(std::unique_ptr<Term> *buffers, std::unique_ptr<Term> *outflow);
  // Particles removed at each migration: beyond the outflow buffer.
  bool Removed(const Real *x) const { return layout_.Removed(x); }
  // After a step, before migration, at time t [s]: zone transitions and new inlet layers
  // (created particles counted in book). Collective.
  PetscErrorCode PreMigration(Particles &particles, const Materials &materials, Real t,
                              MassBookkeeping *book);

  long long Created() const { return created_; }  // particles created in the inlet buffer
  long long Entered() const { return entered_; }  // buffer particles that crossed the inlet plane
  long long OutflowCrossings() const {
    return outflow_;
  }  // net gas crossings of the outflow cylinder into its buffer
  Real GasMass() const { return gas_mass_; }
  // Mass flux through the inlet plane [kg/s]: the net count of gas through it between the first
  // and the last step at which a layer of buffer particles crossed it (whole layers cross
  // together: at least half a layer in one step; gas drifting back up into the plug and
  // crossing again is counted, but its steps are no layer crossing); NaN before two layer
  // crossings (InletFluxMeasured false).
  Real MeasuredInletMassFlux() const {
    return InletFluxMeasured()
               ? (n_last_entry_ - n_first_entry_) * gas_mass_ / (t_last_entry_ - t_first_entry_)
               : NAN;
  }
  bool InletFluxMeasured() const { return t_last_entry_ > t_first_entry_; }
  GlobalId NextId() const { return next_id_; }
  // Checkpoint section (see Attach); Load replaces the state set by Setup/SetInletSpeed.
  PetscErrorCode Save(StateSection *s) const;
  PetscErrorCode Load(MPI_Comm comm, const StateSection &s);

 private:
  PetscErrorCode UpdateZones(Particles &particles, const Materials &materials, Real t);
  PetscErrorCode CreateInletLayers(Particles &particles, const Materials &materials, Real t,
                                   MassBookkeeping *book);
  OpeningsLayout layout_;
  PetscInt gas_ = 0;
  Real gas_mass_ = 0, gas_rho_ = 1;
  std::vector<std::array<Real, 2>> inlet_;
  Real w_ = 0, wt_ = 0, z_last_ = 0, t_last_ = 0;
  GlobalId next_id_ = 0;
  long long created_ = 0, entered_ = 0, outflow_ = 0;
  Real t_first_entry_ = -1, t_last_entry_ = -1;
  long long n_first_entry_ = 0, n_last_entry_ = 0;
  const OutflowBuffer *outflow_unit_ = nullptr;
};

}  // namespace impactsph
