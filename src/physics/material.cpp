// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/physics/material.hpp"

#include <cmath>

#include "impactsph/core/options.hpp"

namespace impactsph {

namespace {
const char *const kWallKindNames[] = {"none", "noslip", "slip", "WallKind", "WALL_", nullptr};
// Upper ends of the material options, far beyond any material (osmium 2.26e4 kg/m^3, glass near
// its transition 1e12 Pa s, liquid metals ~2 N/m) but below the values whose products in eqs.
// (4)-(7) and (10) overflow: such an input is refused by name instead of ending as a blow-up at
// step 0.
constexpr double kMaxDensity = 1e6, kMaxViscosity = 1e15, kMaxSoundSpeed = 1e8,
                 kMaxSurfaceTension = 1e3, kMaxPressure = 1e12;

// -<name>_rho0, _mu, _c, _gamma and _wall of one phase (its name set), each checked.
PetscErrorCode ReadPhase(MPI_Comm comm, Phase *phase) {
  PetscFunctionBeginUser;
  Phase &ph = *phase;
  const std::string pre = ph.name + "_";
  PetscInt wall = 0;
  PetscOptionsBegin(comm, pre.c_str(), ("Phase " + ph.name).c_str(), "impactsph");
  PetscCall(OptionsReal("-rho0", "Reference density rho0 of eq. (7) [kg/m^3]", "Materials", ph.rho0,
                        &ph.rho0, nullptr));
  PetscCall(OptionsReal("-mu", "Dynamic viscosity mu [Pa s]", "Materials", ph.mu, &ph.mu, nullptr));
  PetscCall(OptionsReal("-c", "Artificial speed of sound c of eq. (7) [m/s]", "Materials", ph.c,
                        &ph.c, nullptr));
  PetscCall(OptionsReal("-gamma", "Polytropic ratio gamma of eq. (7) [-]", "Materials", ph.gamma,
                        &ph.gamma, nullptr));
  PetscCall(OptionsEList("-wall", "Wall kind: none (fluid), noslip or slip wall particles",
                         "Materials", kWallKindNames, 3, kWallKindNames[0], &wall, nullptr));
  PetscOptionsEnd();
  ph.wall = static_cast<WallKind>(wall);
  PetscCheck(std::isfinite(ph.rho0) && ph.rho0 > 0 && ph.rho0 <= kMaxDensity, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-%srho0 must be in (0, %g] kg/m^3, got %g", pre.c_str(),
             kMaxDensity, (double)ph.rho0);
  PetscCheck(std::isfinite(ph.mu) && ph.mu >= 0 && ph.mu <= kMaxViscosity, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-%smu must be in [0, %g] Pa s, got %g", pre.c_str(),
             kMaxViscosity, (double)ph.mu);
  PetscCheck(std::isfinite(ph.c) && ph.c > 0 && ph.c <= kMaxSoundSpeed, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-%sc must be in (0, %g] m/s, got %g", pre.c_str(),
             kMaxSoundSpeed, (double)ph.c);
  PetscCheck(std::isfinite(ph.gamma) && ph.gamma >= 1 && ph.gamma <= 10, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-%sgamma must be in [1, 10], got %g", pre.c_str(),
             (double)ph.gamma);
  PetscFunctionReturn(0);
}
}  // namespace

PetscErrorCode Materials::SetFromOptions(MPI_Comm comm, int dim) {
  PetscFunctionBeginUser;
  dim_ = dim;
  char *names[16];
  PetscInt nphase = 16;
  PetscBool set = PETSC_FALSE;
  Real g[3] = {0, 0, 0};
  PetscInt ng = 3;  // read up to 3 so that extra components are reported, not dropped
  PetscBool gset = PETSC_FALSE;
  Real p_back = p_back_, eta = eta_over_h_;
  PetscOptionsBegin(comm, nullptr, "Materials", "impactsph");
  PetscCall(OptionsStringArray("-phases",
                               "Comma-separated phase names (each configured by -<name>_rho0 etc.)",
                               "Materials", names, &nphase, &set));
  PetscCall(OptionsReal("-p_back", "Background pressure p_back of eq. (7) [Pa]", "Materials",
                        p_back, &p_back, nullptr));
  PetscCall(OptionsRealArray("-gravity", "Gravity vector g of eq. (5d) [m/s^2]", "Materials", g,
                             &ng, &gset));
  PetscCall(OptionsReal("-viscosity_eta_over_h", "eta / h in the viscous term (5b) [-]",
                        "Materials", eta, &eta, nullptr));
  PetscOptionsEnd();
  PetscCheck(set && nphase >= 1, comm, PETSC_ERR_ARG_WRONG,
             "-phases must name at least one phase, e.g. -phases gas,liquid,wall");
  PetscCheck(std::isfinite(p_back) && p_back >= 0 && p_back <= kMaxPressure, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-p_back must be in [0, %g] Pa, got %g", kMaxPressure,
             (double)p_back);
  PetscCheck(std::isfinite(eta) && eta > 0 && eta <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-viscosity_eta_over_h must be in (0, 1], got %g", (double)eta);
  if (gset)
    PetscCheck(ng == dim, comm, PETSC_ERR_ARG_SIZ, "-gravity needs %d components, got %d", dim,
               (int)ng);
  for (int d = 0; d < dim; ++d)
    PetscCheck(
        std::isfinite(g[d]) && std::fabs(g[d]) <= 1e7, comm, PETSC_ERR_ARG_OUTOFRANGE,
        "-gravity components must be in [-1e7, 1e7] m/s^2 (a million g), got %g as component %d",
        (double)g[d], d + 1);
  p_back_ = p_back;
  eta_over_h_ = eta;
  for (int d = 0; d < 3; ++d) gravity_[d] = d < dim ? g[d] : 0;
  phases_.assign(nphase, Phase());
  for (PetscInt i = 0; i < nphase; ++i) {
    phases_[i].name = names[i];
    PetscCall(PetscFree(names[i]));
    PetscCall(ReadPhase(comm, &phases_[i]));
  }
  PetscCall(ReadSurfaceTension(comm));
  PetscFunctionReturn(0);
}

// -sigma_<a>_<b> (or -sigma_<b>_<a>) of every pair of phases [N/m], for eq. (5c).
PetscErrorCode Materials::ReadSurfaceTension(MPI_Comm comm) {
  PetscFunctionBeginUser;
  const PetscInt nphase = NumPhases();
  sigma_.assign(nphase * nphase, 0.0);
  PetscOptionsBegin(comm, nullptr, "Surface tension", "impactsph");
  for (PetscInt a = 0; a < nphase; ++a)
    for (PetscInt b = a + 1; b < nphase; ++b) {
      const std::string opt = "-sigma_" + phases_[a].name + "_" + phases_[b].name;
      Real s = 0;
      PetscBool sset = PETSC_FALSE;
      PetscCall(OptionsReal(opt.c_str(), "Surface tension coefficient of the phase pair [N/m]",
                            "Materials", s, &s, &sset));
      if (!sset) {  // either order is accepted
        const std::string opt2 = "-sigma_" + phases_[b].name + "_" + phases_[a].name;
        PetscCall(OptionsReal(opt2.c_str(), "Surface tension coefficient of the phase pair [N/m]",
                              "Materials", s, &s, &sset));
      }
      PetscCheck(std::isfinite(s) && s >= 0 && s <= kMaxSurfaceTension, comm,
                 PETSC_ERR_ARG_OUTOFRANGE, "%s must be in [0, %g] N/m, got %g", opt.c_str(),
                 kMaxSurfaceTension, (double)s);
      SetSurfaceTension((int)a, (int)b, s);
    }
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

void Materials::SetPhases(const std::vector<Phase> &phases, Real p_back, int dim) {
  phases_ = phases;
  p_back_ = p_back;
  dim_ = dim;
  sigma_.assign(phases.size() * phases.size(), 0.0);
}

void Materials::SetSurfaceTension(int a, int b, Real sigma) {
  const size_t n = phases_.size();
  sigma_[a * n + b] = sigma;
  sigma_[b * n + a] = sigma;
}

int Materials::Find(const std::string &name) const {
  for (size_t i = 0; i < phases_.size(); ++i)
    if (phases_[i].name == name) return (int)i;
  return -1;
}

Real Materials::SigmaMax(int a) const {
  Real s = 0;
  for (int b = 0; b < NumPhases(); ++b) s = std::max(s, Sigma(a, b));
  return s;
}

bool Materials::AnySurfaceTension() const {
  for (Real s : sigma_)
    if (s > 0) return true;
  return false;
}

bool Materials::AnyWall() const {
  for (const auto &p : phases_)
    if (p.IsWall()) return true;
  return false;
}

PetscErrorCode Materials::ReportStability(MPI_Comm comm, Real u_max) const {
  PetscFunctionBeginUser;
  PetscCall(PetscPrintf(comm, "# stability (eqs. 8-9): p_back = %g Pa\n", (double)p_back_));
  PetscCall(PetscPrintf(comm, "# %-10s %12s %12s %12s %12s\n", "phase", "rho0c^2[Pa]",
                        "ratio_to_1st", "Gamma[-]", "c/u_max[-]"));
  int first = -1;
  for (int i = 0; i < NumPhases(); ++i)
    if (!phases_[i].IsWall()) {
      first = i;
      break;
    }
  for (int i = 0; i < NumPhases(); ++i) {
    const Phase &p = phases_[i];
    if (p.IsWall()) continue;
    const Real K = p.rho0 * p.c * p.c,
               K1 = phases_[first].rho0 * phases_[first].c * phases_[first].c;
    const Real Gamma = p_back_ / K;
    const Real cu = u_max > 0 ? p.c / u_max : INFINITY;
    PetscCall(PetscPrintf(comm, "# %-10s %12.4e %12.4e %12.4e %12.4e\n", p.name.c_str(), (double)K,
                          (double)(K / K1), (double)Gamma, (double)cu));
    if (Gamma < 0.01 || Gamma > 0.2)
      PetscCall(PetscPrintf(comm, "# WARNING: Gamma_%s = %g is outside [0.01, 0.2] (eq. 9)\n",
                            p.name.c_str(), (double)Gamma));
    if (u_max > 0 && p.c < 10 * u_max)
      PetscCall(PetscPrintf(comm,
                            "# WARNING: c_%s = %g m/s < 10 u_max = %g m/s (weak compressibility)\n",
                            p.name.c_str(), (double)p.c, (double)(10 * u_max)));
  }
  PetscFunctionReturn(0);
}

}  // namespace impactsph
