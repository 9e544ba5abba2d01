// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/physics/term.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "impactsph/physics/terms.hpp"

namespace impactsph {

void Term::RecordChoice(const std::string &option, const std::string &text) {
  for (auto &c : choices_)
    if (c.first == option) {
      c.second = text;
      return;
    }
  choices_.emplace_back(option, text);
}

std::string ExactDecimal(Real value) {
  char buf[64];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, (double)value);
    if (std::strtod(buf, nullptr) == (double)value) break;
  }
  return buf;
}

void Term::RecordChoice(const std::string &option, Real value) {
  RecordChoice(option, ExactDecimal(value));
}

std::map<std::string, TermRegistry::Factory> &TermRegistry::Table() {
  static std::map<std::string, Factory> table;
  return table;
}

PetscErrorCode TermRegistry::Register(const std::string &name, Factory factory) {
  PetscFunctionBeginUser;
  PetscCheck(!name.empty() && name.find(',') == std::string::npos, PETSC_COMM_SELF,
             PETSC_ERR_ARG_WRONG, "scheme unit name '%s': non-empty, without commas", name.c_str());
  Table()[name] = std::move(factory);
  PetscFunctionReturn(0);
}

std::map<std::string, TermRegistry::Split> &TermRegistry::Splits() {
  static std::map<std::string, Split> splits;
  return splits;
}

PetscErrorCode TermRegistry::RegisterSplit(const std::string &fused, std::vector<std::string> parts,
                                           std::vector<std::string> by_phase) {
  PetscFunctionBeginUser;
  Splits()[fused] = Split{std::move(parts), std::move(by_phase)};
  PetscFunctionReturn(0);
}

std::vector<std::string> TermRegistry::SplitOf(const std::string &name, bool by_phase) {
  auto it = Splits().find(name);
  if (it == Splits().end()) return {};
  return by_phase ? it->second.by_phase : it->second.parts;
}

std::vector<std::string> TermRegistry::Names() {
  std::vector<std::string> names;
  for (const auto &kv : Table()) names.push_back(kv.first);
  return names;
}

PetscErrorCode TermRegistry::Create(MPI_Comm comm, const std::string &name,
                                    std::unique_ptr<Term> *term) {
  PetscFunctionBeginUser;
  auto it = Table().find(name);
  if (it == Table().end()) {
    std::string known;
    for (const auto &n : Names()) known += (known.empty() ? "" : ", ") + n;
    SETERRQ(comm, PETSC_ERR_ARG_UNKNOWN_TYPE,
            "-sph_terms / -sph_terms_add: unknown unit '%s' (registered: %s)", name.c_str(),
            known.c_str());
  }
  *term = it->second();
  PetscFunctionReturn(0);
}

PetscErrorCode RegisterBuiltinTerms() {
  static bool done = false;
  PetscFunctionBeginUser;
  if (done) PetscFunctionReturn(0);
  PetscCall(TermRegistry::Register("volume", [] { return std::unique_ptr<Term>(new VolumeTerm); }));
  PetscCall(
      TermRegistry::Register("eos", [] { return std::unique_ptr<Term>(new EquationOfStateTerm); }));
  PetscCall(TermRegistry::Register("pressure_viscous", [] {
    return std::unique_ptr<Term>(new MomentumTerm(MomentumParts::kPressureViscous));
  }));
  PetscCall(TermRegistry::Register("pressure", [] {
    return std::unique_ptr<Term>(new MomentumTerm(MomentumParts::kPressure));
  }));
  PetscCall(TermRegistry::Register("viscosity", [] {
    return std::unique_ptr<Term>(new MomentumTerm(MomentumParts::kViscous));
  }));
  PetscCall(TermRegistry::Register("pressure_viscous_explicit", [] {
    return std::unique_ptr<Term>(new MomentumTerm(MomentumParts::kPressureViscous, true));
  }));
  PetscCall(TermRegistry::RegisterSplit("pressure_viscous", {"pressure", "viscosity"},
                                        {"pressure_viscous_explicit", "viscosity"}));
  PetscCall(TermRegistry::Register("surface_tension",
                                   [] { return std::unique_ptr<Term>(new SurfaceTensionTerm); }));
  PetscCall(
      TermRegistry::Register("gravity", [] { return std::unique_ptr<Term>(new GravityTerm); }));
  PetscCall(
      TermRegistry::Register("shifting", [] { return std::unique_ptr<Term>(new ShiftingTerm); }));
  done = true;
  PetscFunctionReturn(0);
}

}  // namespace impactsph
