// SPDX-License-Identifier: BSD-2-Clause
// The options of the operator split (physics/operator_split.hpp).
#include "impactsph/physics/operator_split.hpp"

#include <string>

#include "impactsph/core/options.hpp"

namespace impactsph {

PetscErrorCode ReadImplicitPhases(MPI_Comm comm, const Materials &materials,
                                  std::vector<char> *implicit, bool *some_explicit) {
  PetscFunctionBeginUser;
  const int np = materials.NumPhases();
  char *names[16];
  PetscInt count = 16;
  PetscBool set = PETSC_FALSE;
  PetscOptionsBegin(comm, nullptr, "IMEX split of the viscous term (5b)", "impactsph");
  PetscCall(OptionsStringArray("-imex_implicit_phases",
                               "IMEX: fluid phases whose viscosity (5b) is implicit (default: "
                               "all); the others stay explicit and bound dt by C2 h^2/nu",
                               "MomentumTerm", names, &count, &set));
  PetscOptionsEnd();
  implicit->assign(np, 0);
  std::string fluids;
  for (int k = 0; k < np; ++k)
    if (!materials.Get(k).IsWall()) fluids += (fluids.empty() ? "" : ", ") + materials.Get(k).name;
  if (!set) {
    for (int k = 0; k < np; ++k) (*implicit)[k] = !materials.Get(k).IsWall();
    *some_explicit = false;
    PetscFunctionReturn(0);
  }
  std::string unknown;
  for (PetscInt c = 0; c < count; ++c) {
    int found = -1;
    for (int k = 0; k < np; ++k)
      if (materials.Get(k).name == names[c] && !materials.Get(k).IsWall()) found = k;
    if (found < 0 && unknown.empty())
      unknown = names[c];
    else if (found >= 0)
      (*implicit)[found] = 1;
    PetscCall(PetscFree(names[c]));
  }
  PetscCheck(unknown.empty(), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-imex_implicit_phases: '%s' is not a fluid phase (fluid phases: %s)", unknown.c_str(),
             fluids.c_str());
  PetscCheck(count > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-imex_implicit_phases: give at least one of the fluid phases %s", fluids.c_str());
  *some_explicit = false;
  for (int k = 0; k < np; ++k)
    if (!materials.Get(k).IsWall() && !(*implicit)[k]) *some_explicit = true;
  PetscFunctionReturn(0);
}

}  // namespace impactsph
