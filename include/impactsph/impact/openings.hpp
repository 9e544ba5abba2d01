// The inlet and the outflow of Figure 2 (Section 2.2).
// Inlet: a buffer of gas particles above the tube moves down at the inlet speed (a plug);
// a buffer particle crossing the inlet plane z_in joins the interior; whenever the top
// layer has moved down by dx a new layer is created above it, so the inflow is steady and
// gap-free. Outflow: a gas particle crossing r = D_w/2 enters the outflow buffer, where it
// keeps its velocity and the ambient state; it is removed at r = D_w/2 + buffer.
// Counts per phase make the mass balance exact: inside(t) = inside(0) + created - removed.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include "impactsph/impact/geometry.hpp"
#include "impactsph/time/integrator.hpp"

namespace impactsph {

class Openings {
 public:
  // inlet: in-plane points of a new layer [m]; top_z: z of the current top inlet layer [m];
  // first_id: first id for created particles; gas_mass [kg], gas_rho [kg/m^3].
  void Setup(const ImpactGeometry &g, PetscInt gas_phase, Real gas_mass, Real gas_rho,
             const std::vector<std::array<Real, 2>> &inlet, Real top_z, GlobalId first_id);
  // Inlet speed w [m/s] (downward along -z) from time t [s] on.
  void SetInletSpeed(Real w, Real t);
  Real InletSpeed() const { return w_; }
  // Speed [m/s] along +x given to gas entering the tube through the inlet plane (the
  // tangential part of an oblique inflow; the plug itself moves along the tube axis).
  void SetInletTangentialSpeed(Real wt) { wt_ = wt; }
  // Registers the removal region, the pre-migration hook and the checkpoint section
  // "openings" (inlet speed, top layer, ids and counts) with the integrator, and the
  // outflow normal (radial) with the scheme.
  void Attach(Integrator &integrator, Scheme &scheme);
  // The hook: zone transitions and new inlet layers (collective).
  PetscErrorCode PreMigration(Integrator &integrator);

  long long Created() const { return created_; }    // particles created in the inlet buffer
  long long Entered() const { return entered_; }    // buffer particles that crossed z_in
  long long OutflowCrossings() const { return outflow_; }  // net gas crossings of r = D_w/2 into the outflow buffer
  Real GasMass() const { return gas_mass_; }
  // Mass flux through the inlet plane [kg/s] measured between the first and the last step at
  // which buffer particles crossed it (whole layers cross together); NaN before two crossings.
  Real MeasuredInletMassFlux() const {
    return t_last_entry_ > t_first_entry_ ? (n_last_entry_ - n_first_entry_) * gas_mass_ / (t_last_entry_ - t_first_entry_) : NAN;
  }
  GlobalId NextId() const { return next_id_; }
  // Checkpoint section (see Attach); Load replaces the state set by Setup/SetInletSpeed.
  PetscErrorCode Save(StateSection *s) const;
  PetscErrorCode Load(MPI_Comm comm, const StateSection &s);

 private:
  ImpactGeometry g_;
  PetscInt gas_ = 0;
  Real gas_mass_ = 0, gas_rho_ = 1;
  std::vector<std::array<Real, 2>> inlet_;
  Real w_ = 0, wt_ = 0, z_last_ = 0, t_last_ = 0;
  GlobalId next_id_ = 0;
  long long created_ = 0, entered_ = 0, outflow_ = 0;
  Real t_first_entry_ = -1, t_last_entry_ = -1;
  long long n_first_entry_ = 0, n_last_entry_ = 0;
};

}  // namespace impactsph
