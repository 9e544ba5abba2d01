// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/io/run_identity.hpp"

#include <cstdio>

#include "impactsph/physics/term.hpp"

namespace impactsph {

const char *const kMaterialOptionSuffix[5] = {"rho0", "c", "mu", "gamma", "wall"};

const char *StateKindName(StateKind kind) {
  return kind == StateKind::Checkpoint ? "checkpoint" : "packed_state";
}

RunIdentity &CurrentRun() {
  static RunIdentity run;
  return run;
}

void SetRunCase(const std::string &name) { CurrentRun().case_name = name; }

std::vector<Real> MaterialRecord(const Phase &p) {
  return {p.rho0, p.c, p.mu, p.gamma, (Real)(int)p.wall};
}

void SetRunDiscretisation(int dim, Real dx, Real h_over_dx, const Materials &materials) {
  RunIdentity &r = CurrentRun();
  r.dim = dim;
  r.dx = dx;
  r.h_over_dx = h_over_dx;
  r.phases.clear();
  r.materials.clear();
  r.physics.clear();  // a new case: the scheme records its own (Simulation::Prepare)
  AddPhysicsOption("-viscosity_eta_over_h", ExactDecimal(materials.EtaOverH()));
  for (int i = 0; i < materials.NumPhases(); ++i) {
    r.phases.push_back(materials.Get(i).name);
    r.materials.push_back(MaterialRecord(materials.Get(i)));
  }
}

void AddGeometryOption(const std::string &option, Real value, bool domain,
                       const char *const *names) {
  for (auto &g : CurrentRun().geometry)
    if (g.option == option) {
      g.value = value;
      g.domain = domain;
      g.names = names;
      return;
    }
  CurrentRun().geometry.push_back({option, value, domain, names});
}

void AddPhysicsOption(const std::string &option, const std::string &text) {
  for (auto &t : CurrentRun().physics)
    if (t.option == option) {
      t.text = text;
      return;
    }
  CurrentRun().physics.push_back({option, text});
}

std::string GeometryValueText(Real value, const char *const *names) {
  int n = 0;
  if (names)
    while (names[n]) ++n;
  n -= 2;  // the names are followed by the type name and the prefix (then null)
  char buf[64];
  if (names && n > 0 && value >= 0 && value < n && value == (Real)(int)value)
    return names[(int)value];
  std::snprintf(buf, sizeof buf, "%g", (double)value);
  return buf;
}

}  // namespace impactsph
