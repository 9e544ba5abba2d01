// SPDX-License-Identifier: BSD-2-Clause
// Surface tension (5c) on a static droplet: a regular lattice with 'liquid' inside radius R
// and 'gas' outside (sigma > 0 between them), one Scheme::Evaluate, then on the interface
// particles (InterfaceFlag): the curvature kappa = div n against (d-1)/r and (d-1)/R, the
// normal against the radial direction, and the integrated force (5c) against the Laplace
// jump. 2D (R/dx = 8, 16, 32) and 3D (8, 16), for both -surface_tension_curvature forms;
// at density ratio 1000 the same normals and curvature as at ratio 1; on more than one rank
// the per-particle curvature equals a one-rank run's bitwise.
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "check.hpp"
#include "impactsph/cases/lattice.hpp"
#include "impactsph/core/log.hpp"
#include "impactsph/parallel/migrate.hpp"
#include "impactsph/scheme/scheme.hpp"

using namespace impactsph;
using impactsph_test::CheckClose;
using impactsph_test::CheckTrue;

namespace {

struct DropletResult {
  long long flagged = 0;
  // Signed curvature s kappa (s = +1 liquid, -1 gas: both phases' normals point out of
  // their own phase, so the gas sees -(d-1)/r) relative to the exact div of the radial field.
  double local_mean = 0, local_rms = 0,
         local_max = 0;  // (s kappa r/(d-1) - 1) over flagged particles
  // Near-interface band | |r - c| - R | < dx: s kappa R/(d-1) - 1.
  long long band = 0;
  double band_mean = 0, band_std = 0, band_max = 0;
  double band_std_dx = 0;  // std of kappa in the band times dx: the lattice noise of the normals
  // |grad C|-weighted mean of s kappa over flagged particles, relative to (d-1)/R:
  // the curvature the force (5c) effectively applies.
  double weighted = 0;
  // Angle between n and the outward normal of the particle's phase [rad], band particles.
  double angle_mean = 0, angle_max = 0;
  // -sum_a V_a f_a . r_hat / (S_d R^{d-1}) relative to the Laplace jump sigma (d-1)/R.
  double force_jump = 0;
  std::map<GlobalId, double> kappa;  // per-particle curvature by id (filled on request)
};

PetscErrorCode RunDroplet(MPI_Comm comm, int dim, int R_over_dx, Real rho_gas, bool keep,
                          DropletResult *res, CurvatureMode mode = CurvatureMode::Corrected) {
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsSetValue(nullptr, "-surface_tension_curvature",
                                 mode == CurvatureMode::Adami ? "adami" : "corrected"));
  const Real dx = 1e-3, R = R_over_dx * dx, sigma = 0.07;
  const int ncell = 2 * R_over_dx + 12;  // box: droplet + 6 dx each side (> 3h + one kernel of gas)
  const Real L = ncell * dx;
  // Centre off the lattice symmetry points, so that the interface cuts the lattice generically.
  const Real off[3] = {0.21, 0.33, 0.12};
  Real c[3] = {0, 0, 0};
  for (int d = 0; d < dim; ++d) c[d] = 0.5 * L + off[d] * dx;

  SphConfig cfg;
  cfg.dim = dim;
  cfg.dx = dx;
  Domain domain;
  const Real lo[3] = {0, 0, 0}, hi[3] = {L, L, L};
  const BoundaryKind bc[3] = {BoundaryKind::Periodic, BoundaryKind::Periodic,
                              BoundaryKind::Periodic};
  PetscCall(domain.Setup(comm, dim, lo, hi, bc, cfg.Radius(), cfg.Skin()));
  Materials mat;
  Phase gas, liquid;
  gas.name = "gas";
  gas.rho0 = rho_gas;
  liquid.name = "liquid";
  liquid.rho0 = 1000;
  mat.SetPhases({gas, liquid}, 0.0, dim);
  mat.SetSurfaceTension(0, 1, sigma);

  Particles particles;
  PetscCall(particles.Create(comm, dim));
  PetscCall(particles.FinalizeFields());
  LatticeSpec spec;
  for (int d = 0; d < dim; ++d) spec.upper[d] = L;
  spec.dx = dx;
  spec.density = rho_gas;
  spec.phase = 0;
  PetscCall(AddLattice(particles, domain, spec, nullptr));
  {  // liquid inside R: phase and mass (rho0 dx^dim) of the liquid
    PetscInt n;
    Real *x, *m;
    PetscInt *ph;
    PetscCall(particles.LocalSize(&n));
    PetscCall(particles.GetField(field::kPosition, &x));
    PetscCall(particles.GetField(field::kMass, &m));
    PetscCall(particles.GetField(field::kPhase, &ph));
    for (PetscInt i = 0; i < n; ++i) {
      Real r2 = 0;
      for (int d = 0; d < dim; ++d) r2 += (x[dim * i + d] - c[d]) * (x[dim * i + d] - c[d]);
      if (r2 < R * R) {
        ph[i] = 1;
        m[i] = liquid.rho0 * std::pow(dx, dim);
      }
    }
    PetscCall(particles.RestoreField(field::kPhase, &ph));
    PetscCall(particles.RestoreField(field::kMass, &m));
    PetscCall(particles.RestoreField(field::kPosition, &x));
  }
  PetscCall(Migrate(particles, domain, nullptr));
  Scheme scheme;
  PetscCall(scheme.Setup(cfg, domain, mat, SchemeNeeds{}));  // no time integration: explicit units
  PetscCall(scheme.Rebuild(particles));
  PetscInt n;
  PetscCall(particles.LocalSize(&n));
  std::vector<Real> x(n * dim), u(n * dim, 0.0), dudt(n * dim);
  std::vector<GlobalId> ids(n);
  {
    Real *px;
    GlobalId *pid;
    PetscCall(particles.GetField(field::kPosition, &px));
    PetscCall(particles.GetField(field::kId, &pid));
    std::copy(px, px + n * dim, x.begin());
    std::copy(pid, pid + n, ids.begin());
    PetscCall(particles.RestoreField(field::kId, &pid));
    PetscCall(particles.RestoreField(field::kPosition, &px));
  }
  PetscCall(scheme.Evaluate(x.data(), u.data(), dudt.data()));
  const SurfaceTension &st = scheme.Find<SurfaceTensionTerm>()->Model();
  const auto &flag = st.InterfaceFlag();
  const auto &kappa = st.Curvature();
  const auto &gradC = st.ColourGradient();
  const auto &phase = scheme.PhaseOwned();
  const auto &V = scheme.Volume();
  // The force (5c) alone, from the scheme's state (with unequal densities the lattice's
  // uniform pressures differ between the phases, so rho du/dt holds a pressure force too).
  SurfaceTension alone;
  alone.Setup(mat, scheme.Kernel(), 0.01, mode);
  std::vector<Real> fst(n * dim, 0.0);
  PetscCall(alone.AddForce(scheme.GetNeighbourhood(), scheme.State(), fst.data()));

  // Local sums: [flagged, sum e, sum e^2, band, sum eb, sum eb^2, sum |g| s kappa, sum |g|,
  // sum angle, force . r_hat V]; maxima: [local, band, angle].
  double sum[10] = {0}, mx[3] = {0};
  const double km = dim - 1.0;
  for (PetscInt i = 0; i < n; ++i) {
    Real r = 0, rh[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) {
      rh[d] = x[dim * i + d] - c[d];
      r += rh[d] * rh[d];
    }
    r = std::sqrt(r);
    for (int d = 0; d < dim; ++d) rh[d] /= r;
    double fr = 0;
    for (int d = 0; d < dim; ++d) fr += fst[dim * i + d] * rh[d];
    sum[9] += V[i] * fr;
    if (!flag[i]) continue;
    const double s = phase[i] == 1 ? 1.0 : -1.0;
    const double sk = s * kappa[i];
    const double e = sk * r / km - 1.0;
    sum[0] += 1;
    sum[1] += e;
    sum[2] += e * e;
    mx[0] = std::max(mx[0], std::fabs(e));
    double g2 = 0, gn = 0;
    for (int d = 0; d < dim; ++d) {
      g2 += gradC[dim * i + d] * gradC[dim * i + d];
      gn += gradC[dim * i + d] * rh[d] * s;
    }
    const double g = std::sqrt(g2);
    sum[6] += g * sk;
    sum[7] += g;
    if (std::fabs(r - R) < dx) {
      const double eb = sk * R / km - 1.0;
      const double ang = std::acos(std::min(1.0, std::max(-1.0, gn / g)));
      sum[3] += 1;
      sum[4] += eb;
      sum[5] += eb * eb;
      sum[8] += ang;
      mx[1] = std::max(mx[1], std::fabs(eb));
      mx[2] = std::max(mx[2], ang);
    }
    if (keep) res->kappa[ids[i]] = kappa[i];
  }
  double gsum[10], gmx[3];
  PetscCallMPI(MPI_Allreduce(sum, gsum, 10, MPI_DOUBLE, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(mx, gmx, 3, MPI_DOUBLE, MPI_MAX, comm));
  res->flagged = (long long)gsum[0];
  res->local_mean = gsum[1] / gsum[0];
  res->local_rms = std::sqrt(gsum[2] / gsum[0]);
  res->local_max = gmx[0];
  res->band = (long long)gsum[3];
  res->band_mean = gsum[4] / gsum[3];
  res->band_std = std::sqrt(std::max(0.0, gsum[5] / gsum[3] - res->band_mean * res->band_mean));
  res->band_max = gmx[1];
  res->band_std_dx = res->band_std * km / R * dx;
  res->weighted = gsum[6] / gsum[7] * R / km - 1.0;
  res->angle_mean = gsum[8] / gsum[3];
  res->angle_max = gmx[2];
  const double area = dim == 2 ? 2 * M_PI * R : 4 * M_PI * R * R;
  res->force_jump = -gsum[9] / area / (sigma * km / R) - 1.0;
  PetscFunctionReturn(0);
}

// Curvature study over R/dx, equal densities. Tolerances are bounds on the errors, set from
// the measured values with a margin (the lattice is deterministic). Per-particle curvature
// noise comes from the lattice normals (about 8 degrees on average) and is a fixed multiple of
// 1/dx at h = dx; the mean curvature converges with the corrected divergence, while Adami's
// scalar normalisation keeps a bias from the thin band of interface particles (+7% in 2D,
// +4% in 3D at every R/dx).
struct Tolerances {
  double weighted, weighted_order;  // |weighted error| <= weighted (8 / R_over_dx)^weighted_order
  double force, force_order;        // same for the integrated force
  double band_mean, band_std_dx, angle_mean, angle_max;
};

PetscErrorCode Study(int dim, const std::vector<int> &Rs, const Tolerances &t, CurvatureMode mode) {
  PetscFunctionBeginUser;
  MPI_Comm comm = PETSC_COMM_WORLD;
  const char *mname = mode == CurvatureMode::Adami ? "adami" : "corrected";
  PetscCall(
      PetscPrintf(comm,
                  "# %dD, -surface_tension_curvature %s, rho_gas = rho_liq. Relative curvature "
                  "errors e = s kappa / exact - 1 "
                  "(s = +1 liquid, -1 gas):\n"
                  "#   flagged: e vs (d-1)/r over all InterfaceFlag particles (mean rms max);\n"
                  "#   band |r - R| < dx: e vs (d-1)/R (mean std max) and std(kappa) dx;\n"
                  "#   weighted: |grad C|-weighted mean of e vs (d-1)/R; normal angle vs radial "
                  "(mean max) [deg];\n"
                  "#   force: -sum V f_st . r_hat / (S_d R^(d-1)) vs sigma (d-1)/R - 1\n"
                  "# %dD R/dx | flagged mean rms max | band mean std max std*dx | weighted | angle "
                  "| force | s\n",
                  dim, mname, dim));
  char what[256];
  for (int R : Rs) {
    DropletResult r;
    const double t0 = MPI_Wtime();
    PetscCall(RunDroplet(PETSC_COMM_WORLD, dim, R, 1000, false, &r, mode));
    const double t1 = MPI_Wtime();
    PetscCall(PetscPrintf(comm,
                          "%dD %3d | %6lld %+.4f %.4f %.4f | %5lld %+.4f %.4f %.4f %.4f | %+.4f | "
                          "%.2f %.2f | %+.4f | %.2f\n",
                          dim, R, r.flagged, r.local_mean, r.local_rms, r.local_max, r.band,
                          r.band_mean, r.band_std, r.band_max, r.band_std_dx, r.weighted,
                          r.angle_mean * 180 / M_PI, r.angle_max * 180 / M_PI, r.force_jump,
                          t1 - t0));
    const double scale = 8.0 / R;
    std::snprintf(what, sizeof what, "%dD %s R/dx=%d: |grad C|-weighted curvature / ((d-1)/R) - 1",
                  dim, mname, R);
    CheckClose(what, r.weighted, 0.0, t.weighted * std::pow(scale, t.weighted_order));
    std::snprintf(what, sizeof what, "%dD %s R/dx=%d: integrated force (5c) / Laplace jump - 1",
                  dim, mname, R);
    CheckClose(what, r.force_jump, 0.0, t.force * std::pow(scale, t.force_order));
    std::snprintf(what, sizeof what, "%dD %s R/dx=%d: band |r-R|<dx mean curvature / ((d-1)/R) - 1",
                  dim, mname, R);
    CheckClose(what, r.band_mean, 0.0, t.band_mean);
    std::snprintf(what, sizeof what, "%dD %s R/dx=%d: band curvature noise std(kappa) dx", dim,
                  mname, R);
    CheckClose(what, r.band_std_dx, 0.0, t.band_std_dx);
    std::snprintf(what, sizeof what, "%dD %s R/dx=%d: mean normal angle error in the band [rad]",
                  dim, mname, R);
    CheckClose(what, r.angle_mean, 0.0, t.angle_mean);
    std::snprintf(what, sizeof what, "%dD %s R/dx=%d: max normal angle error in the band [rad]",
                  dim, mname, R);
    CheckClose(what, r.angle_max, 0.0, t.angle_max);
  }
  PetscFunctionReturn(0);
}

// Density ratio 1000: normals, flags and curvature are those of equal densities (they come
// from the colour gradient with C_ab = 1/2), bitwise; the force goes to the liquid side
// (C_ab = rho_a / (rho_a + rho_b)), and its integral is printed.
PetscErrorCode DensityIndependence(int dim, int R_over_dx) {
  PetscFunctionBeginUser;
  DropletResult eq, ratio;
  PetscCall(RunDroplet(PETSC_COMM_WORLD, dim, R_over_dx, 1000, true, &eq));
  PetscCall(RunDroplet(PETSC_COMM_WORLD, dim, R_over_dx, 1, true, &ratio));
  int same = eq.kappa.size() == ratio.kappa.size(), gsame;
  double maxdiff = 0, gmax;
  for (const auto &kv : eq.kappa) {
    auto it = ratio.kappa.find(kv.first);
    if (it == ratio.kappa.end()) {
      same = 0;
      break;
    }
    maxdiff = std::max(maxdiff, std::fabs(kv.second - it->second));
  }
  PetscCallMPI(MPI_Allreduce(&same, &gsame, 1, MPI_INT, MPI_MIN, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(&maxdiff, &gmax, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD));
  PetscCall(PetscPrintf(
      PETSC_COMM_WORLD,
      "# %dD R/dx=%d rho_gas/rho_liq = 1e-3: %lld flagged (equal densities: %lld), weighted "
      "curvature "
      "%+.4f, integrated force / Laplace jump - 1 = %+.4f (equal densities %+.4f)\n",
      dim, R_over_dx, ratio.flagged, eq.flagged, ratio.weighted, ratio.force_jump, eq.force_jump));
  char what[200];
  std::snprintf(what, sizeof what,
                "%dD R/dx=%d: same interface particles at density ratio 1000 and 1", dim,
                R_over_dx);
  CheckTrue(what, gsame == 1 && ratio.flagged == eq.flagged);
  std::snprintf(what, sizeof what, "%dD R/dx=%d: max |kappa(ratio 1000) - kappa(ratio 1)| [1/m]",
                dim, R_over_dx);
  CheckClose(what, gmax, 0.0, 0.0);
  PetscFunctionReturn(0);
}

// On more than one rank: the per-particle curvature equals that of a one-rank run, bitwise
// (the cell list fixes the summation order).
PetscErrorCode RankIndependence(int dim, int R_over_dx) {
  PetscFunctionBeginUser;
  PetscMPIInt size, rank;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  if (size == 1) PetscFunctionReturn(0);
  DropletResult par, ser;
  PetscCall(RunDroplet(PETSC_COMM_WORLD, dim, R_over_dx, 1000, true, &par));
  std::vector<long long> ids;
  std::vector<double> vals;
  for (const auto &kv : par.kappa) {
    ids.push_back(kv.first);
    vals.push_back(kv.second);
  }
  int ln = (int)ids.size();
  std::vector<int> counts(size), displs(size, 0);
  PetscCallMPI(MPI_Gather(&ln, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, PETSC_COMM_WORLD));
  for (int r = 1; r < size; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  const int total = rank == 0 ? displs[size - 1] + counts[size - 1] : 0;
  std::vector<long long> aid(total);
  std::vector<double> aval(total);
  PetscCallMPI(MPI_Gatherv(ids.data(), ln, MPI_LONG_LONG, aid.data(), counts.data(), displs.data(),
                           MPI_LONG_LONG, 0, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Gatherv(vals.data(), ln, MPI_DOUBLE, aval.data(), counts.data(), displs.data(),
                           MPI_DOUBLE, 0, PETSC_COMM_WORLD));
  int same = 1;
  long long nser = 0;
  double maxdiff = 0;
  if (rank == 0) {
    PetscCall(RunDroplet(PETSC_COMM_SELF, dim, R_over_dx, 1000, true, &ser));
    nser = (long long)ser.kappa.size();
    same = nser == total;
    for (int k = 0; k < total && same; ++k) {
      auto it = ser.kappa.find(aid[k]);
      if (it == ser.kappa.end()) {
        same = 0;
        break;
      }
      maxdiff = std::max(maxdiff, std::fabs(it->second - aval[k]));
    }
  }
  PetscCallMPI(MPI_Bcast(&same, 1, MPI_INT, 0, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Bcast(&maxdiff, 1, MPI_DOUBLE, 0, PETSC_COMM_WORLD));
  char what[200];
  std::snprintf(what, sizeof what, "%dD R/dx=%d: same interface particles on %d ranks and on 1",
                dim, R_over_dx, (int)size);
  CheckTrue(what, same == 1);
  std::snprintf(what, sizeof what, "%dD R/dx=%d: max |kappa(%d ranks) - kappa(1 rank)| [1/m]", dim,
                R_over_dx, (int)size);
  CheckClose(what, maxdiff, 0.0, 0.0);
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscCall(RegisterLogEvents());
  const double deg = M_PI / 180;
  const CurvatureMode corrected = CurvatureMode::Corrected, adami = CurvatureMode::Adami;
  // Corrected (default): measured 2D weighted +0.99%, +0.21%, +0.11% and force +0.41%, +0.32%,
  // +0.09% at R/dx = 8, 16, 32; 3D -0.22%, -0.58% and -1.14%, -0.89% at R/dx = 8, 16.
  PetscCall(
      Study(2, {8, 16, 32}, {0.012, 1, 0.008, 1, 0.04, 0.16, 9.5 * deg, 34 * deg}, corrected));
  PetscCall(Study(3, {8, 16}, {0.01, 0, 0.015, 0, 0.02, 0.13, 8.5 * deg, 34 * deg}, corrected));
  // Adami's scalar form: the band bias, 2D +7.2%, +6.5% and 3D +3.9%, +3.7% (weighted).
  PetscCall(Study(2, {8, 16}, {0.085, 0, 0.08, 0, 0.09, 0.17, 9.5 * deg, 34 * deg}, adami));
  PetscCall(Study(3, {8}, {0.05, 0, 0.045, 0, 0.045, 0.14, 8.5 * deg, 34 * deg}, adami));
  PetscCall(DensityIndependence(2, 16));
  PetscCall(DensityIndependence(3, 8));
  PetscCall(RankIndependence(2, 8));
  PetscCall(RankIndependence(3, 8));
  const int verdict = impactsph_test::Verdict();
  PetscCall(PetscFinalize());
  return verdict;
}
