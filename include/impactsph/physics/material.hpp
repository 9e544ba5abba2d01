// SPDX-License-Identifier: BSD-2-Clause
// Materials of the multiphase scheme: any number of phases (gas, liquid, wall, ...),
// each with rho0, mu, c, gamma under its own options prefix, a background pressure,
// surface tension per phase pair and gravity (Section 2.1, eqs. 5-9).
#pragma once
#include <string>
#include <vector>

#include "impactsph/core/types.hpp"

namespace impactsph {

enum class WallKind { None = 0, NoSlip = 1, Slip = 2 };

struct Phase {
  std::string name;
  Real rho0 = 1000;  // reference density [kg/m^3]
  Real mu = 1e-3;    // dynamic viscosity [Pa s]
  Real c = 10;       // artificial speed of sound [m/s]
  Real gamma = 7;    // polytropic ratio [-]
  WallKind wall = WallKind::None;
  bool IsWall() const { return wall != WallKind::None; }
  Real Nu() const { return mu / rho0; }
};

class Materials {
 public:
  // Reads -phases name1,name2,... then -<name>_rho0 [kg/m^3], -<name>_mu [Pa s],
  // -<name>_c [m/s], -<name>_gamma [-], -<name>_wall none|noslip|slip;
  // -p_back [Pa], -sigma_<a>_<b> [N/m], -gravity [m/s^2], -viscosity_eta_over_h [-].
  PetscErrorCode SetFromOptions(MPI_Comm comm, int dim);
  // Programmatic set-up (tests).
  void SetPhases(const std::vector<Phase> &phases, Real p_back, int dim);
  void SetSurfaceTension(int a, int b, Real sigma);

  int NumPhases() const { return (int)phases_.size(); }
  const Phase &Get(int i) const { return phases_[i]; }
  const std::vector<Phase> &Phases() const { return phases_; }
  int Find(const std::string &name) const;
  Real BackgroundPressure() const { return p_back_; }
  Real Sigma(int a, int b) const { return sigma_[a * phases_.size() + b]; }
  // Largest sigma of a pair involving phase a (for eq. 10) [N/m].
  Real SigmaMax(int a) const;
  bool AnySurfaceTension() const;
  const Real *Gravity() const { return gravity_; }
  // Changes g between steps (e.g. a case ramping gravity up from rest); the scheme and the
  // wall extrapolation read it at every evaluation [m/s^2].
  void SetGravity(const Real g[]) {
    for (int d = 0; d < 3; ++d) gravity_[d] = d < dim_ ? g[d] : 0;
  }
  Real EtaOverH() const { return eta_over_h_; }
  bool AnyWall() const;

  // Stability report of eqs. (8)-(9): rho_i c_i^2 ratios, Gamma_i = p_back / (rho_i c_i^2),
  // warnings when Gamma_i leaves [0.01, 0.2] or c < 10 u_max (u_max: expected max speed [m/s]).
  PetscErrorCode ReportStability(MPI_Comm comm, Real u_max) const;

 private:
  // -sigma_<a>_<b> of every phase pair, after the phases are read (SetFromOptions).
  PetscErrorCode ReadSurfaceTension(MPI_Comm comm);
  std::vector<Phase> phases_;
  std::vector<Real> sigma_;
  Real p_back_ = 0;
  Real gravity_[3] = {0, 0, 0};
  Real eta_over_h_ = 0.1;
  int dim_ = 3;
};

}  // namespace impactsph
