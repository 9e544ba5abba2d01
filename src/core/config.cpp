// SPDX-License-Identifier: BSD-2-Clause
#include "impactsph/core/config.hpp"

#include <cmath>

#include "impactsph/core/options.hpp"

namespace impactsph {

PetscErrorCode SphConfigFromOptions(MPI_Comm comm, SphConfig *cfg) {
  PetscFunctionBeginUser;
  PetscInt dim = cfg->dim;
  PetscReal dx = cfg->dx, hdx = cfg->h_over_dx, skin = cfg->skin_over_h;
  PetscOptionsBegin(comm, nullptr, "SPH discretisation options", "impactsph");
  PetscCall(OptionsInt("-dim", "Spatial dimension [-] (2 or 3)", "SphConfig", dim, &dim, nullptr));
  PetscCall(OptionsReal("-dx", "Initial particle spacing dx [m]", "SphConfig", dx, &dx, nullptr));
  PetscCall(OptionsReal("-sph_h_over_dx", "Smoothing length h over dx [-] (paper: 1)", "SphConfig",
                        hdx, &hdx, nullptr));
  PetscCall(OptionsReal("-halo_skin_over_h", "Halo skin beyond R = 3h, in units of h [-]",
                        "SphConfig", skin, &skin, nullptr));
  PetscOptionsEnd();
  PetscCheck(dim == 2 || dim == 3, comm, PETSC_ERR_ARG_OUTOFRANGE, "-dim must be 2 or 3, got %d",
             (int)dim);
  PetscCheck(std::isfinite(dx) && dx > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-dx must be > 0 m, got %g", (double)dx);
  PetscCheck(std::isfinite(hdx) && hdx >= 0.5 && hdx <= 4, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-sph_h_over_dx must be in [0.5, 4], got %g", (double)hdx);
  PetscCheck(std::isfinite(skin) && skin >= 0 && skin <= 3, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-halo_skin_over_h must be in [0, 3], got %g", (double)skin);
  cfg->dim = (int)dim;
  cfg->dx = dx;
  cfg->h_over_dx = hdx;
  cfg->skin_over_h = skin;
  PetscFunctionReturn(0);
}

}  // namespace impactsph
