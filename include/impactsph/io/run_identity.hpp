// SPDX-License-Identifier: BSD-2-Clause
// What a checkpoint or packed state records about the run that wrote it, so that a run
// loading it can check that the file belongs to it (io/checkpoint.hpp): the kind of file, the
// case, dim, dx, h/dx, the phases by name with their materials, the options that shape the
// geometry and the code version. The application (case name), Simulation::Begin (dim, dx,
// phases, materials), the case (geometry, AddGeometryOption) and the scheme's units (their
// options, AddPhysicsOption) fill the current run's record;
// WriteCheckpoint stores it and LoadCheckpoint compares the file's with it, stopping with a
// message that names the mismatch. Parts the current run has not filled (e.g. in a unit test
// without a case) are not compared.
#pragma once
#include <string>
#include <vector>

#include "impactsph/physics/material.hpp"

namespace impactsph {

enum class StateKind { Checkpoint = 0, PackedState = 1 };
const char *StateKindName(StateKind kind);  // "checkpoint", "packed_state"

struct GeometryOption {
  std::string option;  // the option's name, e.g. -impact_D_w
  Real value;          // in the option's unit
  bool domain;         // shapes the domain (also checked for a packed state), else only the droplet
  const char *const *names = nullptr;  // an enumeration's value names (a PETSc list), for messages
};

// An option whose value is a text, e.g. the units of -sph_terms (checked on a restart only).
struct TextOption {
  std::string option, text;
};

struct RunIdentity {
  std::string case_name;
  int dim = 0;
  Real dx = 0, h_over_dx = 0;  // [m], [-]
  std::vector<std::string> phases;
  // per phase: rho0 [kg/m^3], c [m/s], mu [Pa s], gamma [-], wall kind (0 none, 1 no-slip, 2 slip)
  std::vector<std::vector<Real>> materials;
  std::vector<GeometryOption> geometry;
  std::vector<TextOption> physics;  // the scheme's own choices: its units, their modes
};

// The record of this process's run.
RunIdentity &CurrentRun();
void SetRunCase(const std::string &name);
void SetRunDiscretisation(int dim, Real dx, Real h_over_dx, const Materials &materials);
// Records an option that shapes the geometry (replaces an earlier value of the same option);
// names: the value names of an enumeration option (PETSc's list: names, type, prefix, null).
void AddGeometryOption(const std::string &option, Real value, bool domain,
                       const char *const *names = nullptr);
// Records an option of the scheme (a restart must keep it; a packed state does not record it):
// the text as the option reads it, or a number's shortest exact decimal (ExactDecimal).
void AddPhysicsOption(const std::string &option, const std::string &text);
// The value as an error message shows it: the enumeration's name where names lists one.
std::string GeometryValueText(Real value, const char *const *names);

// The material properties of a phase in RunIdentity::materials order, and their option names.
std::vector<Real> MaterialRecord(const Phase &p);
extern const char *const kMaterialOptionSuffix[5];  // "rho0", "c", "mu", "gamma", "wall"

}  // namespace impactsph
