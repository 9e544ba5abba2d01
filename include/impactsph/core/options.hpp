// SPDX-License-Identifier: BSD-2-Clause
// Options read through PETSc with their value checked first. PETSc keeps the default without
// a word when a value is missing ("-impact_resolution" alone), wraps an integer beyond
// PetscInt's range, and names no option when a value is not a number; here each is an error
// that names the option. Use the Options* forms inside PetscOptionsBegin/End like PETSc's own.
#pragma once
#include <petscsys.h>

namespace impactsph {

enum class OptionKind { kReal, kInt, kString, kRealArray, kStringArray, kList, kChoice, kBool };

// The option `name` (under the block's prefix), if given, must carry a value of this kind:
// a number (kReal, each entry of kRealArray), an integer within PetscInt (kInt), a non-empty
// string (kString, kChoice), comma-separated names, none empty or repeated (kStringArray, and kList
// for a list read as one string), nothing or a logical word (kBool: true, no, on, 0, ...).
// Collective on the block's communicator.
PetscErrorCode CheckOptionValue(const PetscOptionItems *items, const char *name, OptionKind kind);

// The same check for an option read with PetscOptionsGet* (no block): options database and
// prefix as given to that call.
PetscErrorCode CheckOptionValue(MPI_Comm comm, PetscOptions options, const char *prefix,
                                const char *name, OptionKind kind);

template <typename Read>
inline PetscErrorCode CheckedOption(PetscErrorCode check, Read read) {
  return check ? check : read();
}

}  // namespace impactsph

#define IMPACTSPH_CHECKED_OPTION(kind, name, call)                                          \
  ::impactsph::CheckedOption(::impactsph::CheckOptionValue(PetscOptionsObject, name, kind), \
                             [&]() -> PetscErrorCode { return call; })
#define OptionsReal(name, ...)                                   \
  IMPACTSPH_CHECKED_OPTION(::impactsph::OptionKind::kReal, name, \
                           PetscOptionsReal(name, __VA_ARGS__))
#define OptionsInt(name, ...) \
  IMPACTSPH_CHECKED_OPTION(::impactsph::OptionKind::kInt, name, PetscOptionsInt(name, __VA_ARGS__))
#define OptionsString(name, ...)                                   \
  IMPACTSPH_CHECKED_OPTION(::impactsph::OptionKind::kString, name, \
                           PetscOptionsString(name, __VA_ARGS__))
#define OptionsRealArray(name, ...)                                   \
  IMPACTSPH_CHECKED_OPTION(::impactsph::OptionKind::kRealArray, name, \
                           PetscOptionsRealArray(name, __VA_ARGS__))
#define OptionsStringArray(name, ...)                                   \
  IMPACTSPH_CHECKED_OPTION(::impactsph::OptionKind::kStringArray, name, \
                           PetscOptionsStringArray(name, __VA_ARGS__))
#define OptionsList(name, ...)                                   \
  IMPACTSPH_CHECKED_OPTION(::impactsph::OptionKind::kList, name, \
                           PetscOptionsString(name, __VA_ARGS__))
#define OptionsEList(name, ...)                                    \
  IMPACTSPH_CHECKED_OPTION(::impactsph::OptionKind::kChoice, name, \
                           PetscOptionsEList(name, __VA_ARGS__))
#define OptionsBool(name, ...)                                   \
  IMPACTSPH_CHECKED_OPTION(::impactsph::OptionKind::kBool, name, \
                           PetscOptionsBool(name, __VA_ARGS__))
#define OptionsEnum(name, ...)                                     \
  IMPACTSPH_CHECKED_OPTION(::impactsph::OptionKind::kChoice, name, \
                           PetscOptionsEnum(name, __VA_ARGS__))
