// Impact of a viscous droplet (molten sand, Table 3; liquids of Table 2) on a no-slip
// plate with the surrounding gas as a second SPH phase: the set-up of Sections 2.2-2.3
// and 4 — the domain of Figure 2 with its inlet tube and side outflow, a sphere or a
// rotated cube (Section 4.3), normal or oblique impact (Section 4.4).
#include <cmath>
#include <cstdio>
#include <string>

#include "impactsph/cases/registry.hpp"
#include "impactsph/cases/setup.hpp"
#include "impactsph/diagnostics/impact.hpp"
#include "impactsph/impact/openings.hpp"
#include "impactsph/impact/placement.hpp"
#include "impactsph/impact/shape.hpp"
#include "impactsph/io/checkpoint.hpp"
#include "impactsph/io/output.hpp"
#include "impactsph/io/snapshot.hpp"
#include "impactsph/kernel/quintic.hpp"

namespace impactsph {

namespace {

const char *const kShapeNames[] = {"sphere", "cube", "none", "ShapeKind", "SHAPE_", nullptr};
const char *const kStageNames[] = {"run", "pack", "Stage", "STAGE_", nullptr};
constexpr PetscEnum kNoDroplet = (PetscEnum)2;

struct ImpactParams {
  Real D0 = 25e-6, U0 = 250, theta_deg = 0, resolution = 10, gap_over_dx = 1.0, t_star_end = 2.0;
  Real inlet_ratio = 0.1;  // inlet air speed / U0 (Section 2.2)
  PetscEnum shape = (PetscEnum)ShapeKind::Sphere;
  Real angles[2] = {0, 0};  // cube rotation about x then y [deg]
  PetscEnum lattice = (PetscEnum)LatticeKind::Cartesian;
  ImpactGeometry g;
  // Packing procedure of Section 2.3
  PetscEnum stage = (PetscEnum)0;
  Real pack_flush_ratio = 1.0, pack_flush_t = 2.0, pack_relax_t = 1.0;  // U_flush / U0, durations in D0/U0
  char packed[PETSC_MAX_PATH_LEN] = "";
  char pack_out[PETSC_MAX_PATH_LEN] = "packed.h5";
  char droplet_phase[64] = "sand";
};

PetscErrorCode ReadParams(MPI_Comm comm, ImpactParams *P) {
  PetscFunctionBeginUser;
  PetscInt na = 2;
  PetscOptionsBegin(comm, "impact_", "Droplet impact (Sections 2.2-2.3, 4)", "impactsph");
  PetscCall(PetscOptionsReal("-D0", "Droplet diameter D0 (cube: of the sphere of equal volume) [m]", "impact", P->D0, &P->D0, nullptr));
  PetscCall(PetscOptionsReal("-U0", "Impact velocity magnitude U0 [m/s]", "impact", P->U0, &P->U0, nullptr));
  PetscCall(PetscOptionsReal("-theta", "Impact angle theta_i from the wall normal [deg]", "impact", P->theta_deg, &P->theta_deg, nullptr));
  PetscCall(PetscOptionsReal("-resolution", "Particles per droplet diameter D0/dx [-]", "impact", P->resolution, &P->resolution, nullptr));
  PetscCall(PetscOptionsEnum("-shape", "Droplet shape", "impact", kShapeNames, P->shape, &P->shape, nullptr));
  PetscCall(PetscOptionsRealArray("-cube_angles", "Cube rotation about x, then y [deg]: 0,0 face; 45,0 edge; 45,45 corner", "impact",
                                  P->angles, &na, nullptr));
  PetscCall(PetscOptionsEnum("-lattice", "Initial arrangement (Section 2.3)", "impact", kLatticeKindNames, P->lattice, &P->lattice, nullptr));
  PetscCall(PetscOptionsReal("-gap", "Initial gap between the droplet's lowest point and the plate, in dx [-]", "impact", P->gap_over_dx, &P->gap_over_dx, nullptr));
  PetscCall(PetscOptionsReal("-t_star_end", "End of the run in t* = U0 t / D0 [-]", "impact", P->t_star_end, &P->t_star_end, nullptr));
  PetscCall(PetscOptionsReal("-inlet_ratio", "Inlet air speed along the tube / U0 [-] (paper: 0.1)", "impact", P->inlet_ratio, &P->inlet_ratio, nullptr));
  PetscCall(PetscOptionsReal("-D_in", "Inlet tube diameter D_in [m] (Table 1)", "impact", P->g.D_in, &P->g.D_in, nullptr));
  PetscCall(PetscOptionsReal("-D_w", "Plate diameter D_w [m] (Table 1)", "impact", P->g.D_w, &P->g.D_w, nullptr));
  PetscCall(PetscOptionsReal("-H_in", "Inlet tube length H_in [m] (Table 1)", "impact", P->g.H_in, &P->g.H_in, nullptr));
  PetscCall(PetscOptionsReal("-H_out", "Air layer thickness H_out [m] (Table 1)", "impact", P->g.H_out, &P->g.H_out, nullptr));
  PetscCall(PetscOptionsString("-droplet_phase", "Name of the droplet's phase in -phases", "impact", P->droplet_phase, P->droplet_phase,
                               sizeof P->droplet_phase, nullptr));
  PetscCall(PetscOptionsEnum("-stage", "run: the impact; pack: the packing procedure of Section 2.3 (gas only)", "impact", kStageNames,
                             P->stage, &P->stage, nullptr));
  PetscCall(PetscOptionsReal("-pack_flush_ratio", "Packing: flush speed at the inlet / U0 [-]", "impact", P->pack_flush_ratio, &P->pack_flush_ratio, nullptr));
  PetscCall(PetscOptionsReal("-pack_flush_time", "Packing: flush duration in D0/U0 [-]", "impact", P->pack_flush_t, &P->pack_flush_t, nullptr));
  PetscCall(PetscOptionsReal("-pack_relax_time", "Packing: relaxation with the inlet closed, in D0/U0 [-]", "impact", P->pack_relax_t, &P->pack_relax_t, nullptr));
  PetscCall(PetscOptionsString("-pack_output", "Packing: file of the packed gas state (HDF5)", "impact", P->pack_out, P->pack_out, sizeof P->pack_out, nullptr));
  PetscCall(PetscOptionsString("-packed_state", "Start from this packed gas state (from -impact_stage pack) instead of a lattice", "impact",
                               P->packed, P->packed, sizeof P->packed, nullptr));
  PetscOptionsEnd();
  PetscCheck(P->pack_flush_ratio >= 0 && P->pack_flush_t >= 0 && P->pack_relax_t >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-impact_pack_flush_ratio, -impact_pack_flush_time and -impact_pack_relax_time must be >= 0");
  PetscCheck(P->D0 > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-impact_D0 must be > 0 m, got %g", (double)P->D0);
  PetscCheck(P->U0 > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-impact_U0 must be > 0 m/s, got %g", (double)P->U0);
  PetscCheck(P->theta_deg >= 0 && P->theta_deg < 90, comm, PETSC_ERR_ARG_OUTOFRANGE, "-impact_theta must be in [0, 90) deg, got %g", (double)P->theta_deg);
  PetscCheck(P->resolution >= 4 && P->resolution <= 400, comm, PETSC_ERR_ARG_OUTOFRANGE, "-impact_resolution must be in [4, 400], got %g", (double)P->resolution);
  PetscCheck(P->t_star_end > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-impact_t_star_end must be > 0, got %g", (double)P->t_star_end);
  PetscCheck(P->gap_over_dx >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-impact_gap must be >= 0, got %g", (double)P->gap_over_dx);
  PetscCheck(P->inlet_ratio >= 0 && P->inlet_ratio <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "-impact_inlet_ratio must be in [0, 1], got %g", (double)P->inlet_ratio);
  PetscCheck(P->g.D_in > 0 && P->g.D_w > P->g.D_in && P->g.H_in > 0 && P->g.H_out > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "need -impact_D_w > -impact_D_in > 0 and -impact_H_in, -impact_H_out > 0 (got %g, %g, %g, %g m)", (double)P->g.D_w,
             (double)P->g.D_in, (double)P->g.H_in, (double)P->g.H_out);
  PetscFunctionReturn(0);
}

// Counts per phase over the swarm (exact mass bookkeeping).
PetscErrorCode CountPhases(const Particles &P, int nphase, std::vector<long long> *count) {
  PetscFunctionBeginUser;
  PetscInt n, *phase;
  std::vector<long long> loc(nphase, 0);
  PetscCall(P.LocalSize(&n));
  PetscCall(P.GetField(field::kPhase, &phase));
  for (PetscInt i = 0; i < n; ++i) loc[phase[i]]++;
  PetscCall(P.RestoreField(field::kPhase, &phase));
  count->assign(nphase, 0);
  PetscCallMPI(MPI_Allreduce(loc.data(), count->data(), nphase, MPI_LONG_LONG, MPI_SUM, P.Comm()));
  PetscFunctionReturn(0);
}


// Disorder of the gas (Section 2.3) over the interior gas, at the swarm's last evaluation
// (Integrator::Setup, or MeasureEndState after the run):
// relative spread of the particle volume (3) and of the pressure (7), and the lattice
// artefact itself, the cubic order of the nearest-neighbour directions n (pairs closer
// than 1.25 dx): S = (<n_x^4 + n_y^4 + n_z^4> - 3/5) / (2/5), 1 on the Cartesian lattice,
// 0 for directions without a preferred axis. Collective.
PetscErrorCode ReportDisorder(Simulation &sim, PetscInt gas, const char *label) {
  PetscFunctionBeginUser;
  Real order_loc[2] = {0, 0}, order_glob[2];     // sum of n_x^4 + n_y^4 + n_z^4, pairs
  {
    const CellList &cells = sim.scheme.GetNeighbourhood().Cells();
    const auto &order = cells.Order();
    PetscInt *phase, *zone;
    PetscCall(sim.particles.GetField(field::kPhase, &phase));
    PetscCall(sim.particles.GetField(field::kZone, &zone));
    NeighbourList nl;
    const Real rmax = 1.25 * sim.cfg.dx;
    for (PetscInt a : cells.OwnedSlots()) {
      const PetscInt i = order[a];
      if (phase[i] != gas || zone[i] != kInterior) continue;
      cells.Neighbours(a, rmax, nl);
      for (PetscInt j = 0; j < nl.n; ++j) {
        if (nl.r2[j] <= 0 || nl.r2[j] >= rmax * rmax) continue;
        const Real inv2 = 1 / nl.r2[j], x2 = nl.dx[j] * nl.dx[j] * inv2, y2 = nl.dy[j] * nl.dy[j] * inv2, z2 = nl.dz[j] * nl.dz[j] * inv2;
        order_loc[0] += x2 * x2 + y2 * y2 + z2 * z2;
        order_loc[1] += 1;
      }
    }
    PetscCall(sim.particles.RestoreField(field::kZone, &zone));
    PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
    PetscCallMPI(MPI_Allreduce(order_loc, order_glob, 2, MPIU_REAL, MPI_SUM, sim.particles.Comm()));
  }
  PetscInt n, *phase, *zone;
  Real *V, *p;
  PetscCall(sim.particles.LocalSize(&n));
  PetscCall(sim.particles.GetField(field::kVolume, &V));
  PetscCall(sim.particles.GetField(field::kPressure, &p));
  PetscCall(sim.particles.GetField(field::kPhase, &phase));
  PetscCall(sim.particles.GetField(field::kZone, &zone));
  const Phase &pg = sim.materials.Get((int)gas);
  const Real K = pg.rho0 * pg.c * pg.c, pb = sim.materials.BackgroundPressure();
  Real loc[5] = {0, 0, 0, 0, 0};  // n, sum V, sum V^2, sum dp, sum dp^2
  for (PetscInt i = 0; i < n; ++i) {
    if (phase[i] != gas || zone[i] != kInterior) continue;
    const Real dp = (p[i] - pb) / K;
    loc[0] += 1;
    loc[1] += V[i];
    loc[2] += V[i] * V[i];
    loc[3] += dp;
    loc[4] += dp * dp;
  }
  PetscCall(sim.particles.RestoreField(field::kZone, &zone));
  PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
  PetscCall(sim.particles.RestoreField(field::kPressure, &p));
  PetscCall(sim.particles.RestoreField(field::kVolume, &V));
  Real g[5];
  PetscCallMPI(MPI_Allreduce(loc, g, 5, MPIU_REAL, MPI_SUM, sim.particles.Comm()));
  const Real meanV = g[1] / g[0], sdV = std::sqrt(std::max<Real>(g[2] / g[0] - meanV * meanV, 0));
  const Real meanp = g[3] / g[0], sdp = std::sqrt(std::max<Real>(g[4] / g[0] - meanp * meanp, 0));
  PetscCall(PetscPrintf(sim.particles.Comm(), "%s_volume_spread %.4e -\n", label, (double)(sdV / meanV)));
  PetscCall(PetscPrintf(sim.particles.Comm(), "%s_pressure_spread %.4e (std of (p - p_back) / (rho0 c^2))\n", label, (double)sdp));
  PetscCall(PetscPrintf(sim.particles.Comm(), "%s_pressure_mean %.4e (mean of (p - p_back) / (rho0 c^2))\n", label, (double)meanp));
  const Real S = order_glob[1] > 0 ? (order_glob[0] / order_glob[1] - 0.6) / 0.4 : NAN;
  PetscCall(PetscPrintf(sim.particles.Comm(), "%s_cubic_order %.4e (1: Cartesian lattice, 0: no preferred axis; %.0f pairs < 1.25 dx)\n", label,
                        (double)S, (double)order_glob[1]));
  PetscFunctionReturn(0);
}

// The state at the end of a run, in one pass after one evaluation at the final positions:
// fluid particles past a wall's nominal surface (the plate z = 0; the top wall z = H_out or the
// tube wall r = D_in/2, whichever is nearer), the deepest, those past the first wall-particle
// layer (dx/2), and the interior gas density (an outflow that drains or dams shows as a drift).
struct EndState {
  long long in_walls = 0, past_layer = 0;
  Real depth = 0;                          // [m]
  Real rho_mean_dev = 0, rho_max_dev = 0;  // mean of rho/rho0 - 1, max |rho/rho0 - 1| [-]
};

PetscErrorCode MeasureEndState(Simulation &sim, const ImpactGeometry &g, PetscInt gas, EndState *e) {
  PetscFunctionBeginUser;
  PetscCall(sim.integrator.EvaluateSwarmState());  // V, rho, p and the cell list at the final positions
  PetscInt n, *phase, *zone;
  Real *x, *rho;
  PetscCall(sim.particles.LocalSize(&n));
  PetscCall(sim.particles.GetField(field::kPosition, &x));
  PetscCall(sim.particles.GetField(field::kDensity, &rho));
  PetscCall(sim.particles.GetField(field::kPhase, &phase));
  PetscCall(sim.particles.GetField(field::kZone, &zone));
  const Real rho_g = sim.materials.Get((int)gas).rho0;
  long long cnt[2] = {0, 0};           // in walls, past the first layer
  Real sum[2] = {0, 0}, mx[2] = {0, 0};  // sum of rho/rho0 - 1, gas count; depth, max deviation
  for (PetscInt i = 0; i < n; ++i) {
    if (sim.materials.Get((int)phase[i]).IsWall()) continue;
    const Real *xi = x + 3 * i;
    const Role role = g.Classify(xi);
    if (role == Role::Plate || role == Role::TopWall) {
      const Real d = role == Role::Plate ? -xi[2] : std::min(xi[2] - g.H_out, std::hypot(xi[0], xi[1]) - g.Rin());
      ++cnt[0];
      cnt[1] += d > 0.5 * g.dx;
      mx[0] = std::max(mx[0], d);
    }
    if (phase[i] == gas && zone[i] == kInterior) {
      const Real dev = rho[i] / rho_g - 1;
      sum[0] += dev;
      sum[1] += 1;
      mx[1] = std::max(mx[1], std::fabs(dev));
    }
  }
  PetscCall(sim.particles.RestoreField(field::kZone, &zone));
  PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
  PetscCall(sim.particles.RestoreField(field::kDensity, &rho));
  PetscCall(sim.particles.RestoreField(field::kPosition, &x));
  MPI_Comm comm = sim.particles.Comm();
  long long gcnt[2];
  Real gsum[2], gmx[2];
  PetscCallMPI(MPI_Allreduce(cnt, gcnt, 2, MPI_LONG_LONG, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(sum, gsum, 2, MPIU_REAL, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(mx, gmx, 2, MPIU_REAL, MPI_MAX, comm));
  e->in_walls = gcnt[0];
  e->past_layer = gcnt[1];
  e->depth = gmx[0];
  e->rho_mean_dev = gsum[1] > 0 ? gsum[0] / gsum[1] : NAN;
  e->rho_max_dev = gmx[1];
  PetscFunctionReturn(0);
}

// The gas of a packed state (from -impact_stage pack) instead of a lattice: particles
// from the file, gas at rest, the inlet buffer moving at the inlet speed.
PetscErrorCode LoadPackedState(const char *path, Simulation &sim, const ImpactGeometry &g, LatticeKind kind, PetscInt gas,
                               Real inlet_speed, Placement *pl) {
  PetscFunctionBeginUser;
  RestartState state;
  PetscCall(LoadCheckpoint(path, sim.particles, sim.domain, &state));
  PetscInt n, *phase, *zone;
  Real *x, *u;
  GlobalId *id;
  PetscCall(sim.particles.LocalSize(&n));
  PetscCall(sim.particles.GetField(field::kPosition, &x));
  PetscCall(sim.particles.GetField(field::kVelocity, &u));
  PetscCall(sim.particles.GetField(field::kPhase, &phase));
  PetscCall(sim.particles.GetField(field::kZone, &zone));
  PetscCall(sim.particles.GetField(field::kId, &id));
  Real ztop = -INFINITY, umax = 0;
  long long maxid = -1;
  for (PetscInt i = 0; i < n; ++i) {
    maxid = std::max<long long>(maxid, (long long)id[i]);
    if (phase[i] != gas) continue;
    umax = std::max(umax, std::sqrt(u[3 * i] * u[3 * i] + u[3 * i + 1] * u[3 * i + 1] + u[3 * i + 2] * u[3 * i + 2]));
    u[3 * i] = u[3 * i + 1] = u[3 * i + 2] = 0;
    if (zone[i] == kInletBuffer) {
      ztop = std::max(ztop, x[3 * i + 2]);
      u[3 * i + 2] = -inlet_speed;
    }
  }
  PetscCall(sim.particles.RestoreField(field::kId, &id));
  PetscCall(sim.particles.RestoreField(field::kZone, &zone));
  PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
  PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
  PetscCall(sim.particles.RestoreField(field::kPosition, &x));
  long long gmax;
  Real gtop, gumax;
  PetscCallMPI(MPI_Allreduce(&maxid, &gmax, 1, MPI_LONG_LONG, MPI_MAX, sim.particles.Comm()));
  PetscCallMPI(MPI_Allreduce(&ztop, &gtop, 1, MPIU_REAL, MPI_MAX, sim.particles.Comm()));
  PetscCallMPI(MPI_Allreduce(&umax, &gumax, 1, MPIU_REAL, MPI_MAX, sim.particles.Comm()));
  PetscCheck(std::isfinite(gtop), sim.particles.Comm(), PETSC_ERR_FILE_UNEXPECTED, "-impact_packed_state %s holds no inlet buffer", path);
  PetscCall(PetscPrintf(sim.particles.Comm(), "# packed state %s: residual gas speed %.3e m/s set to rest\n", path, (double)gumax));
  SetLayerPatterns(kind, g, pl);
  pl->top_inlet_z = gtop;
  pl->next_id = (GlobalId)(gmax + 1);
  sim.particles.SetNextId(pl->next_id);
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RunImpact(MPI_Comm comm) {
  PetscFunctionBeginUser;
  ImpactParams P;
  PetscCall(ReadParams(comm, &P));
  Simulation sim;
  sim.cfg.dim = 3;
  sim.cfg.dx = P.D0 / P.resolution;
  PetscCall(sim.Begin(comm, RegisterImpactFields));
  PetscCheck(sim.cfg.dim == 3, comm, PETSC_ERR_ARG_WRONG, "the impact case is three-dimensional: -dim 3");
  const Real dx = P.D0 / P.resolution;
  PetscCheck(std::fabs(sim.cfg.dx - dx) <= 1e-12 * dx, comm, PETSC_ERR_ARG_WRONG, "set the resolution with -impact_resolution (D0/dx), not -dx");
  PetscInt gas, drop, plate, top;
  PetscCall(RequirePhase(comm, sim.materials, "gas", &gas));
  PetscCall(RequirePhase(comm, sim.materials, P.droplet_phase, &drop));
  PetscCall(RequirePhase(comm, sim.materials, "plate", &plate));
  PetscCall(RequirePhase(comm, sim.materials, "top", &top));
  PetscCheck(sim.materials.Get((int)plate).wall == WallKind::NoSlip, comm, PETSC_ERR_ARG_WRONG, "-plate_wall must be noslip");
  PetscCheck(sim.materials.Get((int)top).wall == WallKind::Slip, comm, PETSC_ERR_ARG_WRONG, "-top_wall must be slip");
  ImpactGeometry &g = P.g;
  g.dx = dx;
  g.wall = std::ceil(sim.cfg.Radius() / dx) * dx;
  g.outflow = g.wall + dx;
  g.inlet = g.wall + dx;

  const bool packing = P.stage == (PetscEnum)1;
  if (packing) P.shape = kNoDroplet;  // Section 2.3: the domain holds gas only while packing
  const bool has_droplet = P.shape != kNoDroplet;
  DropletShape shape;
  shape.Set(has_droplet ? (ShapeKind)P.shape : ShapeKind::Sphere, P.D0, P.angles[0], P.angles[1]);
  const Real zc = P.gap_over_dx * dx - shape.LowestOffset();
  const Real centre[3] = {0, 0, zc};
  shape.SetCentre(centre);
  Real top_of_drop = 0;
  if (shape.Kind() == ShapeKind::Sphere) top_of_drop = zc + 0.5 * P.D0;
  else
    for (const auto &v : shape.Vertices()) top_of_drop = std::max(top_of_drop, v[2]);
  PetscCheck(top_of_drop + dx <= g.H_out + g.H_in, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "the droplet (top at %g m) does not fit below the inlet plane: allowed -impact_H_out + -impact_H_in >= %g m",
             (double)top_of_drop, (double)(top_of_drop + dx));

  Real lo[3], hi[3];
  g.Box(lo, hi);
  const BoundaryKind bc[3] = {BoundaryKind::Closed, BoundaryKind::Closed, BoundaryKind::Closed};
  PetscCall(sim.domain.Setup(comm, 3, lo, hi, bc, sim.cfg.Radius(), sim.cfg.Skin(), sim.domain.CellsPerRadius()));
  PhaseRoles roles;
  roles.gas = gas;
  roles.plate = plate;
  roles.top = top;
  roles.rho_gas = sim.materials.Get((int)gas).rho0;
  roles.rho_plate = sim.materials.Get((int)plate).rho0;
  roles.rho_top = sim.materials.Get((int)top).rho0;
  // Section 2.2: the inlet air moves at inlet_ratio U0 along the droplet's direction
  // (sin th_i, 0, -cos th_i): the plug slides down the tube at the normal part w, and the
  // tangential part w_t is given to the air as it enters through the inlet plane.
  const Real th_i = P.theta_deg * M_PI / 180;
  const Real w = P.inlet_ratio * P.U0 * std::cos(th_i), w_t = packing ? 0 : P.inlet_ratio * P.U0 * std::sin(th_i);
  const Real w_start = packing ? P.pack_flush_ratio * P.U0 : w;
  // eq. (3) volume of a lattice particle: masses rho0 V start every phase at rho0 exactly
  const Real vp = (LatticeKind)P.lattice == LatticeKind::Cartesian ? LatticeParticleVolume(3, sim.cfg.h_over_dx, dx) : dx * dx * dx;
  // -restart <checkpoint>: particles, time and the modules' state from the file; the
  // domain, materials and options must be those of the interrupted run.
  PetscBool restarted;
  PetscCall(RestartIfRequested(sim, &restarted));
  Placement pl;
  if (restarted) {
    SetLayerPatterns((LatticeKind)P.lattice, g, &pl);
  } else if (P.packed[0]) {
    PetscCall(LoadPackedState(P.packed, sim, g, (LatticeKind)P.lattice, gas, w_start, &pl));
  } else {
    PetscCall(FillImpactDomain(sim.particles, sim.domain, g, (LatticeKind)P.lattice, roles, w_start, vp, &pl));
  }

  // Section 2.3, last step: particles inside the droplet take its phase and velocity;
  // the mass keeps the particle's volume (m = rho_l V).
  const Phase &pd = sim.materials.Get((int)drop);
  const Real th = th_i;
  if (has_droplet && !restarted) {  // a centre shift of quarter dx that keeps the droplet volume nearest nominal
    PetscInt n, *phase, *zone;
    Real *x;
    std::vector<Real> pts;
    PetscCall(sim.particles.LocalSize(&n));
    PetscCall(sim.particles.GetField(field::kPosition, &x));
    PetscCall(sim.particles.GetField(field::kPhase, &phase));
    PetscCall(sim.particles.GetField(field::kZone, &zone));
    for (PetscInt i = 0; i < n; ++i)
      if (phase[i] == gas && zone[i] == kInterior)
        for (int d = 0; d < 3; ++d) pts.push_back(x[3 * i + d]);
    PetscCall(sim.particles.RestoreField(field::kZone, &zone));
    PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
    PetscCall(sim.particles.RestoreField(field::kPosition, &x));
    Real shift[3], err;
    PetscCall(shape.BestCentreShift(comm, pts.data(), (PetscInt)(pts.size() / 3), dx, dx * dx * dx, shift, &err));  // lattice cells
    const Real c2[3] = {centre[0] + shift[0], centre[1] + shift[1], centre[2] + shift[2]};
    shape.SetCentre(c2);
    PetscCall(PetscPrintf(comm, "# droplet centre (%g, %g, %g) m; lattice volume / nominal - 1 = %.3e\n", (double)c2[0],
                          (double)c2[1], (double)c2[2], (double)(err)));
  }
  {
    PetscInt n, *phase, *zone;
    Real *x, *u, *m, *rho, *V;
    PetscCall(sim.particles.LocalSize(&n));
    PetscCall(sim.particles.GetField(field::kPosition, &x));
    PetscCall(sim.particles.GetField(field::kVelocity, &u));
    PetscCall(sim.particles.GetField(field::kMass, &m));
    PetscCall(sim.particles.GetField(field::kDensity, &rho));
    PetscCall(sim.particles.GetField(field::kVolume, &V));
    PetscCall(sim.particles.GetField(field::kPhase, &phase));
    PetscCall(sim.particles.GetField(field::kZone, &zone));
    for (PetscInt i = 0; i < n; ++i) {
      if (restarted || !has_droplet || phase[i] != gas || zone[i] != kInterior || !shape.Contains(x + 3 * i)) continue;
      phase[i] = drop;
      m[i] = pd.rho0 * m[i] / rho[i];
      rho[i] = pd.rho0;
      u[3 * i] = P.U0 * std::sin(th);
      u[3 * i + 1] = 0;
      u[3 * i + 2] = -P.U0 * std::cos(th);
    }
    PetscCall(sim.particles.RestoreField(field::kZone, &zone));
    PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
    PetscCall(sim.particles.RestoreField(field::kVolume, &V));
    PetscCall(sim.particles.RestoreField(field::kDensity, &rho));
    PetscCall(sim.particles.RestoreField(field::kMass, &m));
    PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
    PetscCall(sim.particles.RestoreField(field::kPosition, &x));
  }
  Openings openings;
  openings.Setup(g, gas, roles.rho_gas * vp, roles.rho_gas, pl.inlet, pl.top_inlet_z, pl.next_id);
  openings.SetInletSpeed(w_start, 0);
  openings.SetInletTangentialSpeed(w_t);
  openings.Attach(sim.integrator, sim.scheme);
  StateSection saved_openings, saved_counts, saved_diag;
  if (restarted) {
    PetscBool f1, f2, f3;
    PetscCall(ReadCheckpointState(comm, sim.restart.file.c_str(), "openings", &saved_openings, &f1));
    PetscCall(ReadCheckpointState(comm, sim.restart.file.c_str(), "impact", &saved_counts, &f2));
    PetscCall(ReadCheckpointState(comm, sim.restart.file.c_str(), "impact_diagnostics", &saved_diag, &f3));
    PetscCheck(f1 && f2 && f3, comm, PETSC_ERR_FILE_UNEXPECTED, "-restart %s: not a checkpoint of the impact case (no /state/%s)",
               sim.restart.file.c_str(), !f1 ? "openings" : !f2 ? "impact" : "impact_diagnostics");
    PetscCall(openings.Load(comm, saved_openings));
  }

  const Real t_flush = P.pack_flush_t * P.D0 / P.U0;
  const Real t_end = packing ? (P.pack_flush_t + P.pack_relax_t) * P.D0 / P.U0 : P.t_star_end * P.D0 / P.U0;
  if (packing) {  // close the inlet after the flush (Section 2.3, second step)
    sim.integrator.AddPostStepHook([&openings, t_flush](Integrator &I) -> PetscErrorCode {
      if (openings.InletSpeed() > 0 && I.Time() >= t_flush) openings.SetInletSpeed(0, I.Time());
      return 0;
    });
  }
  PetscCall(PetscPrintf(comm,
                        "# impact: %s D0 = %g m, U0 = %g m/s, theta_i = %g deg, D0/dx = %g; D_in %g, D_w %g, H_in %g, H_out %g m;"
                        " t_end = %g s (t* = %g)\n",
                        kShapeNames[P.shape], (double)P.D0, (double)P.U0, (double)P.theta_deg, (double)P.resolution, (double)g.D_in,
                        (double)g.D_w, (double)g.H_in, (double)g.H_out, (double)t_end, (double)P.t_star_end));
  const Real Re = pd.rho0 * P.U0 * P.D0 / pd.mu;
  const Real sigma = sim.materials.Sigma((int)gas, (int)drop);
  const Real We = sigma > 0 ? pd.rho0 * P.U0 * P.U0 * P.D0 / sigma : INFINITY;
  PetscCall(PetscPrintf(comm, "# Re = %.4g, We = %.4g, Oh = %.4g\n", (double)Re, (double)We, (double)(std::sqrt(We) / Re)));
  PetscCall(sim.Prepare(t_end, P.U0));
  PetscCall(AttachSnapshots(sim.integrator));  // -output_interval / -output_every (io/snapshot.hpp)
  std::vector<long long> count0;  // the initial particles per phase, for the mass balance
  if (restarted) {
    count0 = saved_counts.ints;
    PetscCheck((PetscInt)count0.size() == sim.materials.NumPhases(), comm, PETSC_ERR_FILE_UNEXPECTED,
               "-restart %s: %d phases in the checkpoint, %d in -phases", sim.restart.file.c_str(), (int)count0.size(),
               (int)sim.materials.NumPhases());
  } else {
    PetscCall(CountPhases(sim.particles, sim.materials.NumPhases(), &count0));
    PetscCall(ReportDisorder(sim, gas, P.packed[0] ? "initial_packed" : "initial_lattice"));
  }
  sim.integrator.AddCheckpointState("impact", [&count0](StateSection *st) {
    st->reals.clear();
    st->ints = count0;
    return PetscErrorCode(0);
  });
  PetscCall(PetscPrintf(comm, "# particles: droplet %lld, gas %lld, plate %lld, top and tube walls %lld\n", count0[drop], count0[gas],
                        count0[plate], count0[top]));

  ImpactReference ref;
  ref.D0 = P.D0;
  ref.U0 = P.U0;
  ref.theta_deg = P.theta_deg;
  ref.tangent[0] = 1;  // u_T along +x, as set above
  ref.tangent[1] = 0;
  ref.dx = dx;
  ref.z_wall = 0;
  ref.droplet_phase = drop;
  ref.rho = pd.rho0;
  ref.mu = pd.mu;
  ref.sigma = sigma;
  ref.rho_gas = sim.materials.Get((int)gas).rho0;
  ref.mu_gas = sim.materials.Get((int)gas).mu;
  ref.t_end = t_end;
  ref.pressure_phases = {drop, gas};
  ref.label = std::string(kShapeNames[P.shape]) + (P.shape == (PetscEnum)ShapeKind::Cube
                                                       ? " (" + std::to_string(P.angles[0]) + "," + std::to_string(P.angles[1]) + ")"
                                                       : std::string());
  ImpactDiagnostics diag(ref);
  PetscCall(diag.SetFromOptions(comm));
  PetscCall(diag.Attach(sim.integrator, restarted ? &saved_diag : nullptr));
  // Fluxes over the second half of the run (steady once the start-up transient has passed):
  // net counts of gas through the inlet plane z_in and through the outflow radius D_w/2
  // (into the buffer: removal lags it by the buffer's transit time). Kept in the checkpoint.
  Real t_half = NAN;
  long long entered_half = 0, outflow_half = 0;
  if (restarted) {
    StateSection half;
    PetscBool found;
    PetscCall(ReadCheckpointState(comm, sim.restart.file.c_str(), "impact_half", &half, &found));
    PetscCheck(found && half.reals.size() == 1 && half.ints.size() == 2, comm, PETSC_ERR_FILE_UNEXPECTED,
               "-restart %s: no valid /state/impact_half", sim.restart.file.c_str());
    t_half = half.reals[0];
    entered_half = half.ints[0];
    outflow_half = half.ints[1];
  }
  sim.integrator.AddPostStepHook([&](Integrator &I) -> PetscErrorCode {
    if (std::isnan(t_half) && I.Time() >= 0.5 * t_end) {
      t_half = I.Time();
      entered_half = openings.Entered();
      outflow_half = openings.OutflowCrossings();
    }
    return PetscErrorCode(0);
  });
  sim.integrator.AddCheckpointState("impact_half", [&](StateSection *st) {
    st->reals = {t_half};
    st->ints = {entered_half, outflow_half};
    return PetscErrorCode(0);
  });
  PetscCall(AttachCheckpoints(sim.integrator));  // after the post-step hooks above: a checkpoint holds its step's state
  const double wall0 = MPI_Wtime();
  const Real t_start = sim.integrator.Time();
  PetscCall(sim.integrator.Solve());
  const double wall = MPI_Wtime() - wall0;
  PetscCall(diag.Finish());

  // Mass balance by counts (each phase has one particle mass): exact.
  std::vector<long long> count1;
  PetscCall(CountPhases(sim.particles, sim.materials.NumPhases(), &count1));
  const MassBookkeeping &book = sim.integrator.Book();
  auto at = [](const std::vector<long long> &v, PetscInt k) { return (size_t)k < v.size() ? v[k] : 0LL; };
  const long long balance = count1[gas] - count0[gas] - at(book.added_per_phase, gas) + at(book.removed_per_phase, gas);
  const long long balance_drop = count1[drop] - count0[drop] + at(book.removed_per_phase, drop);
  EndState end;
  PetscCall(MeasureEndState(sim, g, gas, &end));
  PetscCall(PetscPrintf(comm, "# run\n"));
  PetscCall(PetscPrintf(comm, "steps %d -\n", (int)sim.integrator.StepNumber()));
  PetscCall(PetscPrintf(comm, "t_end %.6e s\n", (double)sim.integrator.Time()));
  PetscCall(PetscPrintf(comm, "gas_created_at_inlet %lld -\n", openings.Created()));
  PetscCall(PetscPrintf(comm, "gas_entered_through_inlet %lld -\n", openings.Entered()));
  PetscCall(PetscPrintf(comm, "gas_removed_at_outflow %lld -\n", at(book.removed_per_phase, gas)));
  {  // Section 2.2: the inlet delivers rho_gas w pi (D_in/2)^2 (measured between layer crossings)
    const Real prescribed = roles.rho_gas * (packing ? w_start : w) * M_PI * g.Rin() * g.Rin(), measured = openings.MeasuredInletMassFlux();
    PetscCall(PetscPrintf(comm, "inlet_mass_flux_prescribed %.6e kg/s\n", (double)prescribed));
    PetscCall(PetscPrintf(comm, "inlet_mass_flux_measured %.6e kg/s\n", (double)measured));
    PetscCall(PetscPrintf(comm, "inlet_mass_flux_rel_error %.4e -\n", (double)(std::fabs(measured - prescribed) / prescribed)));
    const Real span = sim.integrator.Time() - t_half, m = openings.GasMass();
    const Real in2 = (openings.Entered() - entered_half) * m / span, out2 = (openings.OutflowCrossings() - outflow_half) * m / span;
    PetscCall(PetscPrintf(comm, "inlet_mass_flux_second_half %.6e kg/s\n", (double)in2));
    PetscCall(PetscPrintf(comm, "outflow_mass_flux_second_half %.6e kg/s\n", (double)out2));
    PetscCall(PetscPrintf(comm, "outflow_over_inflow_second_half %.4f -\n", (double)(out2 / in2)));
  }
  PetscCall(PetscPrintf(comm, "gas_density_mean_deviation %.4e - (interior gas, mean of rho/rho0 - 1)\n", (double)end.rho_mean_dev));
  PetscCall(PetscPrintf(comm, "gas_density_max_deviation %.4e - (max |rho/rho0 - 1|)\n", (double)end.rho_max_dev));
  PetscCall(PetscPrintf(comm, "gas_mass_balance %lld particles\n", balance));
  PetscCall(PetscPrintf(comm, "droplet_mass_balance %lld particles\n", balance_drop));
  PetscCall(PetscPrintf(comm, "fluid_particles_in_walls %lld -\n", end.in_walls));
  PetscCall(PetscPrintf(comm, "deepest_wall_penetration %.3e m (past the nominal wall surface)\n", (double)end.depth));
  PetscCall(PetscPrintf(comm, "fluid_particles_past_first_wall_layer %lld - (deeper than dx/2)\n", end.past_layer));
  if (packing) {
    PetscCall(ReportDisorder(sim, gas, "packed"));
    PetscCall(WriteCheckpoint(P.pack_out, sim.integrator));
    PetscCall(PetscPrintf(comm, "packed_state %s -\n", P.pack_out));
  }
  PetscCall(PetscPrintf(comm, "wall_time %.2f s\n", wall));
  const Real run_t_star = P.U0 * (sim.integrator.Time() - t_start) / P.D0;
  PetscCall(PetscPrintf(comm, "wall_time_per_t_star %.2f s\n", run_t_star > 0 ? wall / run_t_star : (double)NAN));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
