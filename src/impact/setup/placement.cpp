// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/impact/setup/placement.hpp"

#include "impactsph/boundary/openings.hpp"

#include <cmath>

namespace impactsph {

const char *const kLatticeKindNames[] = {"cartesian", "cylindrical", "LatticeKind", "LATTICE_",
                                         nullptr};

std::vector<std::array<Real, 2>> LayerPattern(LatticeKind kind, Real dx, Real radius) {
  std::vector<std::array<Real, 2>> pts;
  if (kind == LatticeKind::Cartesian) {
    const long long M = (long long)std::ceil(radius / dx) + 1;
    for (long long j = -M; j < M; ++j)
      for (long long i = -M; i < M; ++i) {
        const Real x = (i + 0.5) * dx, y = (j + 0.5) * dx;
        if (x * x + y * y < radius * radius) pts.push_back({x, y});
      }
  } else {  // rings r_k = k dx with round(2 pi k) points each (Section 2.3)
    pts.push_back({0, 0});
    for (long long k = 1; k * dx < radius; ++k) {
      const long long n = std::llround(2 * M_PI * k);
      for (long long j = 0; j < n; ++j) {
        const Real th = 2 * M_PI * j / n;
        pts.push_back({k * dx * std::cos(th), k * dx * std::sin(th)});
      }
    }
  }
  return pts;
}

void SetLayerPatterns(LatticeKind kind, const ImpactGeometry &g, Placement *pl) {
  pl->layer = LayerPattern(kind, g.dx, g.Rout());
  pl->inlet.clear();
  for (const auto &p : pl->layer)
    if (p[0] * p[0] + p[1] * p[1] < g.Rin() * g.Rin()) pl->inlet.push_back(p);
}

PetscErrorCode FillImpactDomain(Particles &particles, const Domain &domain, const ImpactGeometry &g,
                                LatticeKind kind, const PhaseRoles &roles, Real inlet_speed,
                                Real particle_volume, Placement *pl) {
  PetscFunctionBeginUser;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(particles.Comm(), &rank));
  const Real dx = g.dx;
  SetLayerPatterns(kind, g, pl);
  const long long P = (long long)pl->layer.size();
  const long long nz = std::llround((g.ZtopBuffer() + g.wall) / dx);
  struct NewParticle {
    Real x[3];
    Role role;
    GlobalId id;
  };
  std::vector<NewParticle> mine;
  pl->top_inlet_z = -INFINITY;
  for (long long k = 0; k < nz; ++k) {
    const Real z = -g.wall + (k + 0.5) * dx;
    for (long long j = 0; j < P; ++j) {
      const Real x[3] = {pl->layer[j][0], pl->layer[j][1], z};
      const Role role = g.Classify(x);
      if (role == Role::None) continue;
      if (role == Role::InletBuffer) pl->top_inlet_z = std::max(pl->top_inlet_z, z);
      if (domain.OwnerRank(x) != rank) continue;
      mine.push_back({{x[0], x[1], x[2]}, role, (GlobalId)(k * P + j)});
    }
  }
  pl->next_id = (GlobalId)(nz * P);
  PetscInt first;
  PetscCall(particles.AppendZeroed((PetscInt)mine.size(), &first));
  CoreFields f;
  PetscCall(particles.GetCoreFields(&f));
  FieldView<PetscInt> zone;
  PetscCall(zone.Get(particles, field::kZone));
  const Real vol = particle_volume;
  for (size_t q = 0; q < mine.size(); ++q) {
    const PetscInt a = first + (PetscInt)q;
    const NewParticle &np = mine[q];
    for (int d = 0; d < 3; ++d) f.x[3 * a + d] = np.x[d];
    Real density = roles.rho_gas;
    f.phase[a] = roles.gas;
    zone[a] = kInterior;
    switch (np.role) {
      case Role::Plate:
        f.phase[a] = roles.plate;
        density = roles.rho_plate;
        break;
      case Role::TopWall:
        f.phase[a] = roles.top;
        density = roles.rho_top;
        break;
      case Role::InletBuffer:
        zone[a] = kInletBuffer;
        f.u[3 * a + 2] = -inlet_speed;
        break;
      case Role::OutflowBuffer:
        zone[a] = kOutflowBuffer;
        break;
      default:
        break;
    }
    f.m[a] = density * vol;
    f.V[a] = vol;
    f.rho[a] = density;
    f.p[a] = 0;
    f.id[a] = np.id;
  }
  PetscCall(zone.Restore());
  PetscCall(particles.RestoreCoreFields(&f));
  particles.SetNextId(pl->next_id);
  PetscFunctionReturn(0);
}

PetscErrorCode PlaceDroplet(Particles &particles, DropletShape &shape, PetscInt gas, PetscInt drop,
                            Real rho_d, const Real u0[3], Real dx, const Real *given_shift,
                            bool search_z, Real shift_dx[3], Real *volume_error) {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  FieldView<Real> x, u, m, rho;
  FieldView<PetscInt> phase, zone;
  PetscCall(x.Get(particles, field::kPosition));
  PetscCall(phase.Get(particles, field::kPhase));
  PetscCall(zone.Get(particles, field::kZone));
  std::vector<Real> pts;
  for (PetscInt i = 0; i < n; ++i)
    if (phase[i] == gas && zone[i] == kInterior)
      for (int d = 0; d < 3; ++d) pts.push_back(x[3 * i + d]);
  Real shift[3];
  if (given_shift) {  // a placement of a study: its lattice volume is counted, not chosen
    for (int d = 0; d < 3; ++d) shift[d] = given_shift[d] * dx;
    PetscCall(shape.LatticeVolumeError(particles.Comm(), pts.data(), (PetscInt)(pts.size() / 3),
                                       dx * dx * dx, shift, volume_error));
  } else
    PetscCall(shape.BestCentreShift(particles.Comm(), pts.data(), (PetscInt)(pts.size() / 3), dx,
                                    dx * dx * dx, search_z, shift, volume_error));
  for (int d = 0; d < 3; ++d) shift_dx[d] = shift[d] / dx;
  const Real *c = shape.Centre();
  const Real c2[3] = {c[0] + shift[0], c[1] + shift[1], c[2] + shift[2]};
  shape.SetCentre(c2);
  PetscCall(u.Get(particles, field::kVelocity));
  PetscCall(m.Get(particles, field::kMass));
  PetscCall(rho.Get(particles, field::kDensity));
  for (PetscInt i = 0; i < n; ++i) {
    if (phase[i] != gas || zone[i] != kInterior || !shape.Contains(x.Data() + 3 * i)) continue;
    phase[i] = drop;
    m[i] = rho_d * m[i] / rho[i];
    rho[i] = rho_d;
    for (int d = 0; d < 3; ++d) u[3 * i + d] = u0[d];
  }
  PetscFunctionReturn(0);
}

}  // namespace impactsph
