// SPDX-License-Identifier: BSD-2-Clause
// The options of the impact case (-impact_*), checked against their ranges.
#include "impact_case.hpp"

#include <cmath>
#include <cstdio>

#include "impactsph/core/options.hpp"

namespace impactsph {

const char *const kImpactShapeNames[] = {"sphere", "cube", "none", "ShapeKind", "SHAPE_", nullptr};

const char *const kStageNames[] = {"run", "pack", "Stage", "STAGE_", nullptr};

const char *const kCentreSearchNames[] = {"xy", "xyz", "CentreSearch", "CENTRE_SEARCH_", nullptr};

const char *const kWallPenetrationNames[] = {
    "stop", "remove", "warn", "WallPenetration", "WALL_PENETRATION_", nullptr};

namespace {
// -impact_cube_angles and -impact_centre_shift, read into arrays with room beyond their values:
// PETSc drops values past the array's end, extra ones must be seen.
struct PlacementArrays {
  PetscInt n_angles = 8, n_shift = 8;
  Real angles[8] = {}, shift[8] = {};
  PetscBool angles_set = PETSC_FALSE, shift_set = PETSC_FALSE;
};

// The droplet (Sections 2.2-2.3): size, speed, angle, resolution, shape, its place on the
// lattice, the lattice, the gap to the plate, the end of the run.
PetscErrorCode ReadDropletOptions(PetscOptionItems *PetscOptionsObject, ImpactParams *P,
                                  PlacementArrays *a) {
  PetscFunctionBeginUser;
  PetscCall(OptionsReal("-D0", "Droplet diameter D0 (cube: of the sphere of equal volume) [m]",
                        "impact", P->D0, &P->D0, nullptr));
  PetscCall(
      OptionsReal("-U0", "Impact velocity magnitude U0 [m/s]", "impact", P->U0, &P->U0, nullptr));
  PetscCall(OptionsReal("-theta", "Impact angle theta_i from the wall normal [deg]", "impact",
                        P->theta_deg, &P->theta_deg, nullptr));
  PetscCall(OptionsReal("-resolution", "Particles per droplet diameter D0/dx [-]", "impact",
                        P->resolution, &P->resolution, nullptr));
  PetscCall(OptionsEnum("-shape", "Droplet shape", "impact", kImpactShapeNames, P->shape, &P->shape,
                        nullptr));
  PetscCall(OptionsRealArray(
      "-cube_angles", "Cube rotation about x, then y [deg]: 0,0 face; 45,0 edge; 45,45 corner",
      "impact", a->angles, &a->n_angles, &a->angles_set));
  PetscCall(OptionsRealArray("-centre_shift",
                             "Offset of the droplet centre on the lattice, x,y,z in dx, each in "
                             "[0, 1) [-] (default: of the offsets k/4 dx "
                             "along the axes of -impact_centre_search, the first whose lattice "
                             "volume is nearest pi D0^3 / 6; a "
                             "placement study gives others)",
                             "impact", a->shift, &a->n_shift, &a->shift_set));
  PetscCall(OptionsEnum("-centre_search",
                        "Axes of the default centre offset's search: xy holds the droplet's "
                        "height, so its lowest point is "
                        "-impact_gap above the plate and over the lattice's layers alike at every "
                        "D0/dx; xyz (the rule before) also "
                        "moves it up by 0, 1/4, 1/2 or 3/4 dx for the volume",
                        "impact", kCentreSearchNames, P->centre_search, &P->centre_search,
                        nullptr));
  PetscCall(OptionsEnum("-lattice", "Initial arrangement (Section 2.3)", "impact",
                        kLatticeKindNames, P->lattice, &P->lattice, nullptr));
  PetscCall(OptionsReal("-gap",
                        "Initial gap between the droplet's lowest point and the plate, in dx [-]",
                        "impact", P->gap_over_dx, &P->gap_over_dx, nullptr));
  PetscCall(OptionsReal("-t_star_end", "End of the run in t* = U0 t / D0 [-]", "impact",
                        P->t_star_end, &P->t_star_end, nullptr));
  PetscFunctionReturn(0);
}

// The domain (Table 1): the inlet's air speed, the tube and the plate, and the droplet's phase.
PetscErrorCode ReadDomainOptions(PetscOptionItems *PetscOptionsObject, ImpactParams *P) {
  PetscFunctionBeginUser;
  PetscCall(OptionsReal("-inlet_ratio", "Inlet air speed along the tube / U0 [-] (paper: 0.1)",
                        "impact", P->inlet_ratio, &P->inlet_ratio, nullptr));
  PetscCall(OptionsReal("-D_in", "Inlet tube diameter D_in [m] (Table 1)", "impact", P->g.D_in,
                        &P->g.D_in, nullptr));
  PetscCall(OptionsReal("-D_w", "Plate diameter D_w [m] (Table 1)", "impact", P->g.D_w, &P->g.D_w,
                        nullptr));
  PetscCall(OptionsReal("-H_in", "Inlet tube length H_in [m] (Table 1)", "impact", P->g.H_in,
                        &P->g.H_in, nullptr));
  PetscCall(OptionsReal("-H_out", "Air layer thickness H_out [m] (Table 1)", "impact", P->g.H_out,
                        &P->g.H_out, nullptr));
  PetscCall(OptionsString("-droplet_phase", "Name of the droplet's phase in -phases", "impact",
                          P->droplet_phase, P->droplet_phase, sizeof P->droplet_phase, nullptr));
  PetscFunctionReturn(0);
}

// The stage (the impact or the packing procedure of Section 2.3), the wall penetration watch
// and the packed state to start from.
PetscErrorCode ReadStageOptions(PetscOptionItems *PetscOptionsObject, ImpactParams *P) {
  PetscFunctionBeginUser;
  PetscCall(OptionsEnum("-stage",
                        "run: the impact; pack: the packing procedure of Section 2.3 (gas only)",
                        "impact", kStageNames, P->stage, &P->stage, nullptr));
  PetscCall(OptionsReal("-pack_flush_ratio", "Packing: flush speed at the inlet / U0 [-]", "impact",
                        P->pack_flush_ratio, &P->pack_flush_ratio, nullptr));
  PetscCall(OptionsReal("-pack_flush_time", "Packing: flush duration in D0/U0 [-]", "impact",
                        P->pack_flush_t, &P->pack_flush_t, nullptr));
  PetscCall(OptionsReal("-pack_relax_time",
                        "Packing: relaxation with the inlet closed, in D0/U0 [-]", "impact",
                        P->pack_relax_t, &P->pack_relax_t, nullptr));
  PetscCall(OptionsString("-pack_output", "Packing: file of the packed gas state (HDF5)", "impact",
                          P->pack_out, P->pack_out, sizeof P->pack_out, nullptr));
  PetscCall(OptionsEnum("-wall_penetration",
                        "A fluid particle deeper in a wall than -impact_wall_penetration_depth, "
                        "checked every step: warn (counted), "
                        "remove it (counted in the mass balance and reported) or stop the run",
                        "impact", kWallPenetrationNames, P->wall_penetration, &P->wall_penetration,
                        nullptr));
  PetscCall(OptionsReal("-wall_penetration_depth",
                        "Depth below a wall's surface, in dx, that -impact_wall_penetration acts "
                        "on (the wall's particle layers sit at 0.5, 1.5, ... dx) [-]",
                        "impact", P->wall_penetration_depth, &P->wall_penetration_depth, nullptr));
  PetscCall(OptionsString(
      "-packed_state",
      "Start from this packed gas state (from -impact_stage pack) instead of a lattice", "impact",
      P->packed, P->packed, sizeof P->packed, nullptr));
  PetscFunctionReturn(0);
}

// The arrays' lengths and ranges checked, then taken.
PetscErrorCode TakePlacementArrays(MPI_Comm comm, const PlacementArrays &a, ImpactParams *P) {
  PetscFunctionBeginUser;
  PetscCheck(!a.angles_set || a.n_angles == 2, comm, PETSC_ERR_ARG_SIZ,
             "-impact_cube_angles takes 2 values (about x, then y [deg]), got %d", (int)a.n_angles);
  P->angles[0] = a.angles[0];
  P->angles[1] = a.angles[1];
  PetscCheck(!a.shift_set || a.n_shift == 3, comm, PETSC_ERR_ARG_SIZ,
             "-impact_centre_shift takes 3 values (x,y,z in dx), got %d", (int)a.n_shift);
  for (int d = 0; a.shift_set && d < 3; ++d) {
    char given[96];  // PETSc's %g prints 0 as "0."
    std::snprintf(given, sizeof given, "%g,%g,%g", (double)a.shift[0], (double)a.shift[1],
                  (double)a.shift[2]);
    PetscCheck(std::isfinite(a.shift[d]) && a.shift[d] >= 0 && a.shift[d] < 1, comm,
               PETSC_ERR_ARG_OUTOFRANGE,
               "-impact_centre_shift: each offset must be in [0, 1) dx, got %s", given);
  }
  P->centre_shift_given = a.shift_set;
  for (int d = 0; d < 3; ++d) P->centre_shift[d] = a.shift_set ? a.shift[d] : 0;
  PetscFunctionReturn(0);
}

PetscErrorCode CheckImpactRanges(MPI_Comm comm, const ImpactParams *P) {
  PetscFunctionBeginUser;
  PetscCheck(IsFiniteNonNegative(P->pack_flush_ratio) && IsFiniteNonNegative(P->pack_flush_t) &&
                 IsFiniteNonNegative(P->pack_relax_t),
             comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-impact_pack_flush_ratio, -impact_pack_flush_time and -impact_pack_relax_time must "
             "be finite and >= 0, got %g, %g, %g",
             (double)P->pack_flush_ratio, (double)P->pack_flush_t, (double)P->pack_relax_t);
  // upper ends: a droplet or particle (the domain is set in m by -impact_D_w, -impact_H_*), and
  // speeds below any weakly compressible c >= 10 U0 (-<phase>_c <= 1e8 m/s)
  PetscCheck(IsFinitePositive(P->D0) && P->D0 <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-impact_D0 must be in (0, 1] m, got %g", (double)P->D0);
  PetscCheck(IsFinitePositive(P->U0) && P->U0 <= 1e5, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-impact_U0 must be in (0, 1e5] m/s, got %g", (double)P->U0);
  PetscCheck(P->theta_deg >= 0 && P->theta_deg < 90, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-impact_theta must be in [0, 90) deg, got %g", (double)P->theta_deg);
  PetscCheck(P->resolution >= 4 && P->resolution <= 400, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-impact_resolution must be in [4, 400], got %g", (double)P->resolution);
  PetscCheck(IsFinitePositive(P->t_star_end), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-impact_t_star_end must be finite and > 0, got %g", (double)P->t_star_end);
  PetscCheck(P->wall_penetration_depth > 0 && P->wall_penetration_depth <= 10, comm,
             PETSC_ERR_ARG_OUTOFRANGE,
             "-impact_wall_penetration_depth must be > 0 and <= 10 dx, got %g",
             (double)P->wall_penetration_depth);
  PetscCheck(IsFiniteNonNegative(P->gap_over_dx), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-impact_gap must be finite and >= 0 (dx), got %g", (double)P->gap_over_dx);
  PetscCheck(P->inlet_ratio >= 0 && P->inlet_ratio <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-impact_inlet_ratio must be in [0, 1], got %g", (double)P->inlet_ratio);
  PetscCheck(IsFinitePositive(P->g.D_in) && std::isfinite(P->g.D_w) && P->g.D_w > P->g.D_in &&
                 IsFinitePositive(P->g.H_in) && IsFinitePositive(P->g.H_out),
             comm, PETSC_ERR_ARG_OUTOFRANGE,
             "need finite -impact_D_w > -impact_D_in > 0 and -impact_H_in, -impact_H_out > 0 (got "
             "%g, %g, %g, %g m)",
             (double)P->g.D_w, (double)P->g.D_in, (double)P->g.H_in, (double)P->g.H_out);
  PetscFunctionReturn(0);
}
}  // namespace

PetscErrorCode ReadImpactParams(MPI_Comm comm, ImpactParams *P) {
  PetscFunctionBeginUser;
  PlacementArrays a;
  a.angles[0] = P->angles[0];
  a.angles[1] = P->angles[1];
  PetscOptionsBegin(comm, "impact_", "Droplet impact (Sections 2.2-2.3, 4)", "impactsph");
  PetscCall(ReadDropletOptions(PetscOptionsObject, P, &a));
  PetscCall(ReadDomainOptions(PetscOptionsObject, P));
  PetscCall(ReadStageOptions(PetscOptionsObject, P));
  PetscOptionsEnd();
  PetscCall(TakePlacementArrays(comm, a, P));
  PetscCall(CheckImpactRanges(comm, P));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
