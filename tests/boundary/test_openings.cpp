// SPDX-License-Identifier: BSD-2-Clause
// Openings' measured inlet flux on hand-moved particles (no scheme): a layer of the inlet
// plug crosses z_in, then one interior gas particle drifts back above z_in (it rejoins the
// plug: -1) and crosses again (+1). Those steps are no layer crossing: the flux stays "not
// measured" (it was exactly 0 before: the re-crossing step became the last end point with
// the same count as the first). After a second layer crossing the flux is one layer per
// interval. On 2 ranks every rank holds the particles of half of each layer.
#include <petscsys.h>

#include <array>
#include <cmath>
#include <vector>

#include "check.hpp"
#include "impactsph/boundary/openings.hpp"
#include "impactsph/particles/particles.hpp"
#include "impactsph/physics/material.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

PetscErrorCode Run() {
  PetscFunctionBeginUser;
  MPI_Comm comm = PETSC_COMM_WORLD;
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  // the openings of a small tube (D_in 4 mm) over a plate (D_w 8 mm), H_in = H_out = 2 mm
  OpeningsLayout g;
  g.dx = 1e-3;
  g.inlet.plane = 2e-3 + 2e-3;  // H_out + H_in
  g.inlet.radius = 0.5 * 4e-3;
  g.inlet.top =
      g.inlet.plane +
      2e-3;  // z_in + 2 dx: the top layer (z_in + 1.5 dx) is renewed once the plug moved dx (at t2)
  g.outflow.radius = 0.5 * 8e-3;
  g.outflow.below = 2e-3;
  g.outflow.removal = g.outflow.radius + 1e-5;
  const Real zin = g.inlet.plane, dx = g.dx, w = 1.0, m = 1e-9;
  std::vector<std::array<Real, 2>> layer = {
      {{-0.5e-3, -0.5e-3}}, {{0.5e-3, -0.5e-3}}, {{-0.5e-3, 0.5e-3}}, {{0.5e-3, 0.5e-3}}};
  Materials mat;
  Phase gas;
  gas.name = "gas";
  gas.rho0 = 1;
  mat.SetPhases({gas}, 0, 3);
  Particles P;
  PetscCall(P.Create(comm, 3));
  PetscCall(Openings::RegisterFields(P));
  PetscCall(P.FinalizeFields());
  // local: my half of two plug layers (at zin + dx/2, zin + 3dx/2) and, on rank 0, one interior
  // particle
  std::vector<std::array<Real, 3>> mine;
  std::vector<PetscInt> zones;
  for (int k = 0; k < 2; ++k)
    for (size_t q = 0; q < layer.size(); ++q)
      if ((int)(q % size) == rank) {
        mine.push_back({layer[q][0], layer[q][1], zin + (k + 0.5) * dx});
        zones.push_back(kInletBuffer);
      }
  if (rank == 0) {
    mine.push_back({0, 0, zin - 0.1 * dx});
    zones.push_back(kInterior);
  }
  PetscInt first;
  PetscCall(P.AppendZeroed((PetscInt)mine.size(), &first));
  {
    CoreFields f;
    PetscCall(P.GetCoreFields(&f));
    FieldView<PetscInt> zv;
    PetscCall(zv.Get(P, field::kZone));
    for (size_t a = 0; a < mine.size(); ++a) {
      for (int d = 0; d < 3; ++d) f.x[3 * a + d] = mine[a][d];
      f.m[a] = m;
      f.phase[a] = 0;
      zv[a] = zones[a];
    }
    PetscCall(zv.Restore());
    PetscCall(P.RestoreCoreFields(&f));
  }
  Openings o;
  o.Setup(g, 0, m, 1, layer, zin + 1.5 * dx, 1000);
  o.SetInletSpeed(w, 0);
  std::unique_ptr<Term> buffers, outflow;
  o.MakeUnits(&buffers, &outflow);
  MassBookkeeping book;
  const PetscInt interior = rank == 0 ? (PetscInt)mine.size() - 1 : -1;
  // moves the plug by w (t - t_prev) and sets the interior particle's z (rank 0), then one step
  Real t_prev = 0;
  auto step = [&](Real t, Real z_interior) -> PetscErrorCode {
    PetscFunctionBeginUser;
    Real *x;
    PetscInt *zone;
    PetscCall(P.GetField(field::kPosition, &x));
    PetscCall(P.GetField(field::kZone, &zone));
    for (size_t a = 0; a < mine.size(); ++a)
      if ((PetscInt)a != interior && zone[a] == kInletBuffer) x[3 * a + 2] -= w * (t - t_prev);
    if (interior >= 0) x[3 * interior + 2] = z_interior;
    PetscCall(P.RestoreField(field::kZone, &zone));
    PetscCall(P.RestoreField(field::kPosition, &x));
    t_prev = t;
    PetscCall(o.PreMigration(P, mat, t, &book));
    PetscFunctionReturn(0);
  };
  const Real z_low = zin - 0.1 * dx, z_high = zin + 0.01 * dx;
  const Real t1 = 0.6 * dx / w;  // the first layer (zin + dx/2) has crossed
  PetscCall(step(t1, z_low));
  CheckTrue("openings: first layer crossed (4 entered)", o.Entered() == 4);
  PetscCall(step(t1 + 0.01 * dx / w, z_high));  // the interior particle drifts up: rejoins the plug
  CheckTrue("openings: drifted-up gas rejoins the plug (3 entered)", o.Entered() == 3);
  PetscCall(step(t1 + 0.02 * dx / w, z_low));  // and crosses again
  CheckTrue("openings: re-crossing counted (4 entered)", o.Entered() == 4);
  CheckTrue("openings: one layer crossing and a re-crossing: flux not measured",
            !o.InletFluxMeasured());
  CheckTrue("openings: not measured is NaN, not 0", std::isnan(o.MeasuredInletMassFlux()));
  const Real t2 = 1.6 * dx / w;  // the second layer (zin + 3dx/2) has crossed
  PetscCall(step(t2, z_low));
  CheckTrue("openings: second layer crossed (8 entered)", o.Entered() == 8);
  CheckTrue("openings: two layer crossings: flux measured", o.InletFluxMeasured());
  CheckClose("openings: one layer (4 m) per interval between the crossings [kg/s]",
             o.MeasuredInletMassFlux(), 4 * m / (t2 - t1), 1e-12 * 4 * m / (t2 - t1));
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscCall(Run());
  const int rc = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return rc;
}
