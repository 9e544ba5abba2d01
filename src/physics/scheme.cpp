#include "impactsph/physics/scheme.hpp"

#include <cmath>

#include "impactsph/operators/sums.hpp"
#include "impactsph/physics/eos.hpp"
#include "impactsph/physics/momentum.hpp"
#include "impactsph/physics/viscosity.hpp"
#include "impactsph/physics/walls.hpp"

namespace impactsph {

PetscErrorCode Scheme::Setup(const SphConfig &cfg, const Domain &domain, const Materials &materials) {
  PetscFunctionBeginUser;
  cfg_ = cfg;
  domain_ = &domain;
  materials_ = &materials;
  kernel_.Set(domain.Dim(), cfg.H());
  s_.dim = domain.Dim();
  const char *const curvatures[] = {"corrected", "adami", "CurvatureMode", "", nullptr};
  PetscEnum curvature = (PetscEnum)CurvatureMode::Corrected;
  PetscOptionsBegin(domain.Comm(), nullptr, "Surface tension (5c)", "impactsph");
  PetscCall(PetscOptionsEnum("-surface_tension_curvature",
                             "Curvature div n: corrected (full renormalisation matrix) or adami (Adami et al. 2010, scalar)",
                             "Scheme", curvatures, curvature, &curvature, nullptr));
  PetscOptionsEnd();
  surface_tension_.Setup(materials, kernel_, 0.01, (CurvatureMode)curvature);
  const char *const modes[] = {"lattice", "continuum", "ViscosityK", "", nullptr};
  PetscEnum mode = (PetscEnum)0;
  Real K = -1;
  PetscOptionsBegin(domain.Comm(), nullptr, "Viscous term (5b)", "impactsph");
  PetscCall(PetscOptionsEnum("-viscosity_K_mode", "K of eq. (5b): lattice (exact shear on the initial lattice) or continuum (2(d+2))",
                             "Scheme", modes, mode, &mode, nullptr));
  PetscCall(PetscOptionsReal("-viscosity_K", "Override K of eq. (5b) [-]", "Scheme", K, &K, nullptr));
  PetscOptionsEnd();
  PetscOptionsBegin(domain.Comm(), nullptr, "Openings", "impactsph");
  PetscCall(PetscOptionsReal("-outflow_impedance",
                             "Outflow buffer pressure p_back + Z rho0 c u_n: Z in units of rho0 c [-] (1: non-reflecting for "
                             "normal plane waves; 0: p = p_back, which reflects them)",
                             "Scheme", outflow_impedance_, &outflow_impedance_, nullptr));
  PetscCall(PetscOptionsBool("-outflow_characteristic",
                              "Outflow buffer at p_back moving with the outgoing invariant: u_n = u_n,interior + (p_interior - p_back) / (rho0 c) "
                              "(instead of the impedance pressure)", "Scheme", outflow_characteristic_, &outflow_characteristic_, nullptr));
  PetscOptionsEnd();
  PetscCheck(std::isfinite(outflow_impedance_) && outflow_impedance_ >= 0 && outflow_impedance_ <= 10, domain.Comm(),
             PETSC_ERR_ARG_OUTOFRANGE, "-outflow_impedance must be in [0, 10] (units of rho0 c), got %g", (double)outflow_impedance_);
  cleary_K_ = mode == 0 ? ClearyFactorLattice(domain.Dim(), cfg.h_over_dx, materials.EtaOverH()) : ClearyFactorContinuum(domain.Dim());
  if (K > 0) cleary_K_ = K;
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::Rebuild(const Particles &particles) {
  PetscFunctionBeginUser;
  PetscCall(nb_.Rebuild(particles, *domain_));
  const PetscInt n = nb_.NumOwned(), nt = nb_.NumTotal();
  PetscInt *phase, *zone;
  Real *m;
  phase_local_.resize(nt);
  mass_local_.resize(nt);
  zone_owned_.resize(nt);
  PetscCall(particles.GetField(field::kPhase, &phase));
  PetscCall(particles.GetField(field::kMass, &m));
  PetscCall(particles.GetField(field::kZone, &zone));
  for (PetscInt i = 0; i < n; ++i) zone_owned_[i] = zone[i];
  PetscCall(particles.RestoreField(field::kZone, &zone));
  for (PetscInt i = 0; i < n; ++i) {
    PetscCheck(phase[i] >= 0 && phase[i] < materials_->NumPhases(), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
               "particle %d has phase %d; -phases defines %d phases", (int)i, (int)phase[i], materials_->NumPhases());
    phase_local_[i] = phase[i];
    mass_local_[i] = m[i];
  }
  PetscCall(particles.RestoreField(field::kMass, &m));
  PetscCall(particles.RestoreField(field::kPhase, &phase));
  PetscCall(nb_.FillGhosts(phase_local_.data()));
  PetscCall(nb_.FillGhosts(zone_owned_.data()));  // ghosted too: outflow buffers read their neighbours' zones
  PetscCall(nb_.FillGhosts(mass_local_.data()));
  PetscFunctionReturn(0);
}

// Packs the owned fields (bs components each), refreshes ghosts in one broadcast and
// unpacks them in sorted order.
PetscErrorCode Scheme::Ghost(const std::vector<Real *> &owned, const std::vector<int> &bs,
                             const std::vector<std::vector<Real> *> &sorted) {
  PetscFunctionBeginUser;
  const PetscInt n = nb_.NumOwned(), nt = nb_.NumTotal();
  int width = 0;
  for (int b : bs) width += b;
  pack_.resize((size_t)n * width);
  for (PetscInt i = 0; i < n; ++i) {
    int off = 0;
    for (size_t f = 0; f < owned.size(); ++f) {
      for (int c = 0; c < bs[f]; ++c) pack_[(size_t)i * width + off + c] = owned[f][(size_t)i * bs[f] + c];
      off += bs[f];
    }
  }
  PetscCall(nb_.GhostedSorted(pack_.data(), packed_sorted_, width));
  for (size_t f = 0; f < owned.size(); ++f) sorted[f]->resize((size_t)nt * bs[f]);
  for (PetscInt k = 0; k < nt; ++k) {
    int off = 0;
    for (size_t f = 0; f < owned.size(); ++f) {
      for (int c = 0; c < bs[f]; ++c) (*sorted[f])[(size_t)k * bs[f] + c] = packed_sorted_[(size_t)k * width + off + c];
      off += bs[f];
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::Evaluate(const Real *x, const Real *u, Real *dudt) {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  const Materials &mat = *materials_;
  PetscCall(nb_.Update(x));
  const CellList &cells = nb_.Cells();
  const PetscInt n = nb_.NumOwned(), nt = nb_.NumTotal();
  s_.phase.resize(nt);
  zone_sorted_.resize(nt);
  cells.Gather(zone_owned_.data(), zone_sorted_.data());
  s_.m.resize(nt);
  cells.Gather(phase_local_.data(), s_.phase.data());
  cells.Gather(mass_local_.data(), s_.m.data());

  // eq. (3): volume and density; eq. (7): pressure.
  V_.resize(n);
  rho_.resize(n);
  p_.resize(n);
  nu_.resize(n);
  PetscCall(ComputeVolumes(cells, kernel_, V_.data()));
  for (PetscInt i = 0; i < n; ++i) {
    const Phase &ph = mat.Get((int)phase_local_[i]);
    rho_[i] = mass_local_[i] / V_[i];
    p_[i] = ph.IsWall() ? mat.BackgroundPressure() : EquationOfState(ph, mat.BackgroundPressure(), rho_[i]);
    nu_[i] = ph.IsWall() ? 0.0 : ph.mu / rho_[i];
    if (zone_owned_[i] != kInterior && !ph.IsWall()) {  // buffer at an opening: ambient state
      rho_[i] = ph.rho0;
      p_[i] = mat.BackgroundPressure();
      nu_[i] = ph.Nu();
    }
  }
  PetscCall(Ghost({V_.data(), rho_.data(), p_.data(), nu_.data(), const_cast<Real *>(u)}, {1, 1, 1, 1, dim},
                  {&s_.V, &s_.rho, &s_.p, &s_.nu, &s_.u}));
  PetscCall(BufferVelocities());
  if (outflow_normal_) {  // outflow condition (impedance or characteristic): outgoing acoustic waves leave
    for (PetscInt i = 0; i < n; ++i) {
      if (zone_owned_[i] != kOutflowBuffer || !std::isfinite(buffer_u_[dim * i])) continue;
      Real nrm[3] = {0, 0, 0}, un = 0;
      outflow_normal_(x + dim * i, nrm);
      for (int d = 0; d < dim; ++d) un += buffer_u_[dim * i + d] * nrm[d];
      const Phase &ph = mat.Get((int)phase_local_[i]);
      if (outflow_characteristic_) {  // p_back, and the velocity of the outgoing invariant p + rho0 c u_n
        const Real du = (buffer_p_[i] - mat.BackgroundPressure()) / (ph.rho0 * ph.c);
        for (int d = 0; d < dim; ++d) buffer_u_[dim * i + d] += du * nrm[d];
      } else {
        p_[i] = mat.BackgroundPressure() + outflow_impedance_ * ph.rho0 * ph.c * un;
      }
    }
    if (!outflow_characteristic_) PetscCall(Ghost({p_.data()}, {1}, {&s_.p}));  // only the impedance pressure changed p
  }
  s_.visc.resize(nt);
  for (PetscInt k = 0; k < nt; ++k) s_.visc[k] = mat.Get((int)s_.phase[k]).wall == WallKind::Slip ? 0.0 : 1.0;

  if (mat.AnyWall()) {
    ueff_.assign(u, u + (size_t)n * dim);
    PetscCall(ExtrapolateWalls(cells, kernel_, mat, s_, u, p_.data(), rho_.data(), nu_.data(), ueff_.data()));
    PetscCall(Ghost({rho_.data(), p_.data(), nu_.data(), ueff_.data()}, {1, 1, 1, dim}, {&s_.rho, &s_.p, &s_.nu, &s_.u}));
  }

  // eq. (4): rho du/dt = f_p + f_v + f_st + rho g.
  force_.assign((size_t)n * dim, 0.0);
  const Real eta = mat.EtaOverH() * kernel_.H();
  PetscCall(AddPressureViscousForces(cells, kernel_, mat, s_, eta * eta, cleary_K_, force_.data()));
  PetscCall(surface_tension_.AddForce(nb_, s_, force_.data()));
  amag_.resize(n);
  const Real *g = mat.Gravity();
  for (PetscInt i = 0; i < n; ++i) {
    const bool wall = mat.Get((int)phase_local_[i]).IsWall() || zone_owned_[i] != kInterior;
    Real a2 = 0;
    for (int d = 0; d < dim; ++d) {
      const Real a = wall ? 0.0 : force_[dim * i + d] / rho_[i] + g[d];  // eq. (5d): gravity per unit mass
      dudt[dim * i + d] = a;
      a2 += a * a;
    }
    amag_[i] = std::sqrt(a2);
  }
  PetscFunctionReturn(0);
}

// Outflow buffers: the Shepard mean velocity of their interior fluid neighbours (ghosted
// velocities s_.u), which the openings give them between steps so the buffer drains with
// the flow.
PetscErrorCode Scheme::BufferVelocities() {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  const Materials &mat = *materials_;
  const CellList &cells = nb_.Cells();
  buffer_u_.assign((size_t)nb_.NumOwned() * dim, NAN);
  buffer_p_.assign((size_t)nb_.NumOwned(), NAN);
  NeighbourList nl;
  const auto &order = cells.Order();
  for (PetscInt a : cells.OwnedSlots()) {
    const PetscInt i = order[a];
    if (zone_owned_[i] != kOutflowBuffer) continue;
    cells.Neighbours(a, kernel_.Support(), nl);
    Real sw = 0, sp = 0, su[3] = {0, 0, 0};
    for (PetscInt j = 0; j < nl.n; ++j) {
      const PetscInt b = nl.b[j];
      if (zone_sorted_[b] != kInterior || mat.Get((int)s_.phase[b]).IsWall()) continue;
      const Real wj = kernel_.W(std::sqrt(nl.r2[j]));
      sw += wj;
      sp += wj * s_.p[b];
      for (int d = 0; d < dim; ++d) su[d] += wj * s_.u[dim * b + d];
    }
    if (sw > 0) {
      for (int d = 0; d < dim; ++d) buffer_u_[dim * i + d] = su[d] / sw;
      buffer_p_[i] = sp / sw;
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::StoreFields(Particles &particles) const {
  PetscFunctionBeginUser;
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  PetscCheck(n == (PetscInt)V_.size(), PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ, "StoreFields: %d particles, %d evaluated", (int)n, (int)V_.size());
  Real *V, *rho, *p;
  PetscCall(particles.GetField(field::kVolume, &V));
  PetscCall(particles.GetField(field::kDensity, &rho));
  PetscCall(particles.GetField(field::kPressure, &p));
  for (PetscInt i = 0; i < n; ++i) {
    V[i] = V_[i];
    rho[i] = rho_[i];
    p[i] = p_[i];
  }
  PetscCall(particles.RestoreField(field::kPressure, &p));
  PetscCall(particles.RestoreField(field::kDensity, &rho));
  PetscCall(particles.RestoreField(field::kVolume, &V));
  PetscFunctionReturn(0);
}

PetscErrorCode Scheme::StableTimeStep(const Real *u, const TimeStepConstants &k, TimeStepLimit *limit) const {
  PetscFunctionBeginUser;
  const int dim = domain_->Dim();
  const Materials &mat = *materials_;
  TimeStepLimit lim;
  for (PetscInt i = 0; i < nb_.NumOwned(); ++i) {
    const Phase &ph = mat.Get((int)phase_local_[i]);
    if (ph.IsWall()) continue;  // buffers move at a prescribed velocity but still bound dt (convection)
    Real s2 = 0;
    for (int d = 0; d < dim; ++d) s2 += u[dim * i + d] * u[dim * i + d];
    const TimeStepLimit l = ParticleTimeStep(k, kernel_.H(), std::sqrt(s2), ph.c, ph.mu / rho_[i], rho_[i],
                                             mat.SigmaMax((int)phase_local_[i]), amag_[i]);
    lim.Min(l.dt, l.binding);
  }
  // Global minimum, keeping which term bound it.
  struct {
    double dt;
    int term;
  } in{(double)lim.dt, lim.binding}, out;
  PetscCallMPI(MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MINLOC, domain_->Comm()));
  limit->dt = out.dt;
  limit->binding = out.term;
  PetscFunctionReturn(0);
}

}  // namespace impactsph
