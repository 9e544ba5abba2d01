// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/time/solver_options.hpp"

#include <cmath>

#include "impactsph/core/options.hpp"
#include "impactsph/core/types.hpp"

namespace impactsph {

PetscErrorCode CheckSolverOptions(MPI_Comm comm) {
  PetscFunctionBeginUser;
  PetscBool set;
  // PETSc's TS reads these without a word on a missing value or a wrapped integer.
  PetscCall(CheckOptionValue(comm, nullptr, nullptr, "-ts_max_time", OptionKind::kReal));
  PetscCall(CheckOptionValue(comm, nullptr, nullptr, "-ts_max_steps", OptionKind::kInt));
  PetscCall(CheckOptionValue(comm, nullptr, nullptr, "-ts_dt", OptionKind::kReal));
  PetscReal t_max = 0;
  PetscCall(PetscOptionsGetReal(nullptr, nullptr, "-ts_max_time", &t_max, &set));
  PetscCheck(!set || IsFinitePositive(t_max), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-ts_max_time must be finite and > 0 s (the end of the run), got %g", (double)t_max);
  PetscReal dt = 0;
  PetscCall(PetscOptionsGetReal(nullptr, nullptr, "-ts_dt", &dt, &set));
  PetscCheck(!set || IsFinitePositive(dt), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-ts_dt must be finite and > 0 s (the first step), got %g", (double)dt);
  PetscInt max_steps = 0;
  PetscCall(PetscOptionsGetInt(nullptr, nullptr, "-ts_max_steps", &max_steps, &set));
  PetscCheck(!set || max_steps >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-ts_max_steps must be >= 0, got %d", (int)max_steps);
  // PETSc's adaptor and linear solver take these without naming them in their errors (or wrap
  // an integer): numbers checked here, ranges as the solvers need them.
  struct Bounded {
    const char *name;
    OptionKind kind;
    double lo, hi;  // lo excluded where lo_open; hi included
    bool lo_open;
    const char *range, *what;
  };
  const Bounded bounded[] = {
      {"-ts_adapt_dt_max", OptionKind::kReal, 0, 1e300, true, "> 0", "the largest time step [s]"},
      {"-ts_adapt_dt_min", OptionKind::kReal, 0, 1e300, false, ">= 0",
       "the smallest time step [s]"},
      {"-ksp_rtol", OptionKind::kReal, 0, 1, true, "in (0, 1]",
       "the relative residual tolerance [-]"},
      {"-ksp_atol", OptionKind::kReal, 0, 1e300, false, ">= 0", "the absolute residual tolerance"},
      {"-ksp_max_it", OptionKind::kInt, 1, 1e300, false, ">= 1", "the iteration limit [-]"},
      {"-snes_rtol", OptionKind::kReal, 0, 1, true, "in (0, 1]", "the relative tolerance [-]"},
      {"-snes_max_it", OptionKind::kInt, 1, 1e300, false, ">= 1", "the iteration limit [-]"},
  };
  for (const auto &o : bounded) {
    PetscCall(CheckOptionValue(comm, nullptr, nullptr, o.name, o.kind));
    PetscReal v = 0;
    PetscCall(PetscOptionsGetReal(nullptr, nullptr, o.name, &v, &set));
    const bool ok = std::isfinite((double)v) && (o.lo_open ? v > o.lo : v >= o.lo) && v <= o.hi;
    PetscCheck(!set || ok, comm, PETSC_ERR_ARG_OUTOFRANGE, "%s (%s) must be %s, got %g", o.name,
               o.what, o.range, (double)v);
  }
  for (const char *vtk : {"-ts_monitor_solution_vtk", "-ts_monitor_solution_vtk_interval"}) {
    PetscCall(PetscOptionsHasName(nullptr, nullptr, vtk, &set));
    PetscCheck(!set, comm, PETSC_ERR_SUP,
               "%s is not supported: the TS solution is the particles' state without a mesh, so "
               "PETSc's VTK monitor writes nothing; use "
               "-output_every <N> or -output_interval <s> (HDF5 + XDMF snapshots for ParaView)",
               vtk);
  }
  PetscFunctionReturn(0);
}

}  // namespace impactsph
