// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/core/options.hpp"

#include "impactsph/core/help.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <strings.h>
#include <string>
#include <vector>

namespace impactsph {

namespace {

// PETSc's named values (PetscOptionsStringToInt/Real), left to PETSc to convert.
bool PetscNamedValue(const std::string &v) {
  static const char *names[] = {"PETSC_DEFAULT", "DEFAULT",         "PETSC_DECIDE",
                                "DECIDE",        "PETSC_DETERMINE", "DETERMINE"};
  for (const char *n : names)
    if (v.size() == std::strlen(n) && strncasecmp(v.c_str(), n, v.size()) == 0) return true;
  return false;
}

bool IsNumber(const std::string &v) {
  if (v.empty()) return false;
  char *end = nullptr;
  (void)std::strtod(v.c_str(), &end);
  return end && *end == '\0';
}

// 0: an integer within PetscInt, 1: not an integer, 2: beyond PetscInt's range.
int IntegerStatus(const std::string &v) {
  if (v.empty()) return 1;
  char *end = nullptr;
  errno = 0;
  const long long x = std::strtoll(v.c_str(), &end, 10);
  if (!end || *end != '\0') return 1;
  if (errno == ERANGE || x < (long long)PETSC_MIN_INT || x > (long long)PETSC_MAX_INT) return 2;
  return 0;
}

// The comma-separated entries of v, empty ones included ("a,,b": a, "", b).
std::vector<std::string> CommaItems(const std::string &v) {
  std::vector<std::string> items;
  size_t start = 0;
  while (true) {
    const size_t comma = v.find(',', start);
    items.push_back(
        v.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

// A switch: alone it means true; else PETSc's logical words, any case.
PetscErrorCode CheckSwitch(MPI_Comm comm, const std::string &full, const char *value) {
  PetscFunctionBeginUser;
  static const char *words[] = {"true", "false", "yes", "no", "on", "off", "1", "0"};
  bool ok = !value || !value[0];
  for (const char *w : words) ok = ok || strcasecmp(value, w) == 0;
  PetscCheck(ok, comm, PETSC_ERR_USER_INPUT,
             "%s is a switch: give it alone or with true/false (yes/no, on/off, 1/0), got '%s'",
             full.c_str(), value);
  PetscFunctionReturn(0);
}

PetscErrorCode CheckInteger(MPI_Comm comm, const std::string &full, const char *value) {
  PetscFunctionBeginUser;
  const std::string v = value;
  if (PetscNamedValue(v)) PetscFunctionReturn(0);
  const int status = IntegerStatus(v);
  PetscCheck(status != 1, comm, PETSC_ERR_USER_INPUT, "%s needs an integer, got '%s'", full.c_str(),
             value);
  PetscCheck(status != 2, comm, PETSC_ERR_USER_INPUT,
             "%s %s is beyond the integers of this build ([%lld, %lld])", full.c_str(), value,
             (long long)PETSC_MIN_INT, (long long)PETSC_MAX_INT);
  PetscFunctionReturn(0);
}

// Comma-separated finite numbers.
PetscErrorCode CheckRealArray(MPI_Comm comm, const std::string &full, const char *value) {
  PetscFunctionBeginUser;
  const std::vector<std::string> items = CommaItems(value);
  for (size_t k = 0; k < items.size(); ++k) {
    const std::string &item = items[k];
    PetscCheck(IsNumber(item), comm, PETSC_ERR_USER_INPUT,
               "%s needs comma-separated numbers, got '%s' as value %d of '%s'", full.c_str(),
               item.c_str(), (int)k + 1, value);
    PetscCheck(std::isfinite(std::strtod(item.c_str(), nullptr)), comm, PETSC_ERR_USER_INPUT,
               "%s needs finite values, got '%s' as value %d of '%s'", full.c_str(), item.c_str(),
               (int)k + 1, value);
  }
  PetscFunctionReturn(0);
}

// Comma-separated names: none empty, none twice (a phase, unit or field counted twice).
PetscErrorCode CheckNameList(MPI_Comm comm, const std::string &full, const char *value) {
  PetscFunctionBeginUser;
  std::vector<std::string> seen;
  for (const std::string &item : CommaItems(value)) {
    PetscCheck(!item.empty() && item.find_first_not_of(" \t") != std::string::npos, comm,
               PETSC_ERR_USER_INPUT,
               "%s needs comma-separated names, got an empty entry as entry %d of '%s'",
               full.c_str(), (int)seen.size() + 1, value);
    PetscCheck(std::find(seen.begin(), seen.end(), item) == seen.end(), comm, PETSC_ERR_USER_INPUT,
               "%s names '%s' twice ('%s'): each entry may appear once", full.c_str(), item.c_str(),
               value);
    seen.push_back(item);
  }
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode CheckOptionValue(MPI_Comm comm, PetscOptions options, const char *prefix,
                                const char *name, OptionKind kind) {
  PetscFunctionBeginUser;
  const char *value = nullptr;
  PetscBool found = PETSC_FALSE;
  PetscCall(PetscOptionsFindPair(options, prefix, name, &value, &found));
  if (!found) PetscFunctionReturn(0);
  const std::string full =
      prefix && prefix[0] ? std::string("-") + prefix + (name + 1) : std::string(name);
  if (kind == OptionKind::kBool) {
    PetscCall(CheckSwitch(comm, full, value));
    PetscFunctionReturn(0);
  }
  PetscCheck(value && value[0], comm, PETSC_ERR_USER_INPUT,
             "%s needs a value (given without one; see -help for its range and unit)",
             full.c_str());
  switch (kind) {
    case OptionKind::kReal:
      PetscCheck(IsNumber(value) || PetscNamedValue(value), comm, PETSC_ERR_USER_INPUT,
                 "%s needs a number, got '%s'", full.c_str(), value);
      break;
    case OptionKind::kInt:
      PetscCall(CheckInteger(comm, full, value));
      break;
    case OptionKind::kRealArray:
      PetscCall(CheckRealArray(comm, full, value));
      break;
    case OptionKind::kStringArray:
    case OptionKind::kList:
      PetscCall(CheckNameList(comm, full, value));
      break;
    case OptionKind::kString:
    case OptionKind::kChoice:
    case OptionKind::kBool:
      break;  // non-empty, checked above
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CheckOptionValue(const PetscOptionItems *items, const char *name, OptionKind kind) {
  PetscFunctionBeginUser;
  NoteApplicationOption(items->prefix, name);  // -help lists the application's groups first
  PetscCall(CheckOptionValue(items->comm, items->options, items->prefix, name, kind));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
