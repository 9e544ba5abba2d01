// SPDX-License-Identifier: BSD-2-Clause
// The application's table of cases (cases.cpp): the packages' cases by name, in the order -help
// lists them.
#pragma once
#include <vector>

#include "impactsph/cases/registry.hpp"

namespace impactsph {

const std::vector<CaseEntry> &Cases();

}  // namespace impactsph
