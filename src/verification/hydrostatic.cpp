// SPDX-License-Identifier: BSD-2-Clause
// Hydrostatic column (verification.md, the Adami et al. 2012 setting): fluid of depth H at
// rest in a tank of width W with no-slip walls (bottom and sides, >= 3h thick), free surface
// on top (p_back = 0 so that it is stress-free). Gravity is ramped up smoothly,
// g(t) = g (1 - cos(pi t / T)) / 2 for t < T, so that the column compresses without sloshing.
// Free surface: the volume of eq. (3), V = 1 / sum W, is too large where the kernel support
// leaves the fluid, so with the mass rho0 dx^2 the surface layer starts ~20% under-dense,
// i.e. at a tension of ~0.12 rho0 c^2 (12 rho0 g H at c = 10 sqrt(g H)) by eq. (7): it contracts.
// By default the fluid masses are rho0 V_a of the initial positions (-initial_volume_masses),
// so that rho = rho0 everywhere at rest; the column's weight is then that of the
// mass-equivalent depth H_m = M / (rho0 W) (H + 0.28 dx), and once settled
// p = p_s + rho0 g (H_m - y), p_s = p_back. Neglected: the liquid's own compression
// (<= g H / c^2 of H), which moves p by <= 0.5% of rho0 g H at c = 10 sqrt(g H).
// Checked: max over the fluid particles below the surface layer (y < H - 3h) of
// |p - p_exact| / (rho0 g H), and the mean of p - p_exact over the same particles.
// Experimental, not verified: -column_above NAME fills the tank above the column with a light
// phase up to a lid (p_s is then its mean pressure within 3h above y = H); at a density ratio
// of 1000 (c_light = c or 4 c) it blows up within 0.03 s, starting at the side walls.
#include <cmath>

#include "impactsph/cases/setup.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/kernel/quintic.hpp"
#include "impactsph/verification/cases.hpp"
#include "impactsph/verification/verify.hpp"

namespace impactsph {

namespace {
// dx^2 sum_b W_ab over the infinite square lattice (1 + 6.3e-5 at h = dx): with the mass
// rho0 dx^2 the lattice density of eq. (3) is rho0 / this, and eq. (7) turns the deficit into
// -rho0 c^2 6.3e-5, a pressure that differs between phases of different rho0 c^2 (5.7 Pa in
// the liquid, 0.09 Pa in the light phase here: an interface force that throws the light
// phase off at once) and biases p by 0.6% of rho0 g H.
Real LatticeUnity(Real dx, Real h) {
  const QuinticKernel k(2, h);
  const int n = (int)std::ceil(k.Support() / dx);
  Real sum = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) sum += k.W(dx * std::sqrt((Real)(i * i + j * j)));
  return sum * dx * dx;
}
}  // namespace

// The case in its steps: options, tank and particles, start (masses), run, check.
class Hydrostatic {
 public:
  explicit Hydrostatic(MPI_Comm c) : comm(c) {}
  PetscErrorCode Run();

 private:
  PetscErrorCode ReadOptions();
  PetscErrorCode Build();
  PetscErrorCode Start();
  PetscErrorCode MassEquivalentDepth();
  PetscErrorCode Check();
  Real Ramp(Real t) const { return T > 0 && t < T ? 0.5 * (1 - std::cos(M_PI * t / T)) : 1.0; }
  void SetGravity(Real t) {
    const Real gt[3] = {0, g_full[1] * Ramp(t), 0};
    sim.materials.SetGravity(gt);
  }
  MPI_Comm comm;
  Simulation sim;
  Real W = 2, H = 0.9, headroom = 0.3, T = 1, tol = 0.02, tol_mean = 0.01;
  char above[64] = "";
  PetscBool volume_masses = PETSC_TRUE;
  PetscInt wall_layers = 0;
  PetscInt fluid = -1, wall = -1, light = -1;
  Real g_full[3] = {0, 0, 0}, g = 0, Hm = 0;  // gravity [m/s^2], mass-equivalent depth [m]
};

PetscErrorCode Hydrostatic::ReadOptions() {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Hydrostatic column", "impactsph");
  PetscCall(
      OptionsReal("-tank_width", "Inner width W of the tank [m]", "hydrostatic", W, &W, nullptr));
  PetscCall(OptionsReal("-column_height", "Fluid depth H [m]", "hydrostatic", H, &H, nullptr));
  PetscCall(OptionsReal("-tank_headroom", "Height of the side walls above the fluid [m]",
                        "hydrostatic", headroom, &headroom, nullptr));
  PetscCall(OptionsString(
      "-column_above",
      "Phase filling the tank above the column up to a top wall (not given: a free surface)",
      "hydrostatic", above, above, sizeof above, nullptr));
  PetscCall(OptionsInt(
      "-wall_layers",
      "Wall thickness in particle layers [-] (0: the 3h of the kernel support, the minimum)",
      "hydrostatic", wall_layers, &wall_layers, nullptr));
  PetscCall(OptionsBool("-initial_volume_masses",
                        "Fluid masses rho0 V_a from the initial kernel volumes of eq. (3), so that "
                        "rho = rho0 at the free "
                        "surface too (false: rho0 times the lattice volume)",
                        "hydrostatic", volume_masses, &volume_masses, nullptr));
  PetscCall(OptionsReal("-gravity_ramp_time",
                        "Time T over which g rises as (1 - cos(pi t / T)) / 2 (0: at once) [s]",
                        "hydrostatic", T, &T, nullptr));
  PetscCall(OptionsReal("-verify_tolerance",
                        "Tolerance on max|p - p_exact| / (rho0 g H) below the surface layer [-]",
                        "hydrostatic", tol, &tol, nullptr));
  PetscCall(OptionsReal("-verify_mean_tolerance",
                        "Tolerance on |mean(p - p_exact)| / (rho0 g H) below the surface layer [-]",
                        "hydrostatic", tol_mean, &tol_mean, nullptr));
  PetscOptionsEnd();
  PetscCheck(wall_layers >= 0 && wall_layers <= 1000, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-wall_layers must be in [0, 1000] (0: the 3h of the kernel support), got %d",
             (int)wall_layers);
  PetscCall(CheckTolerance(comm, "-verify_tolerance", tol));
  PetscCall(CheckTolerance(comm, "-verify_mean_tolerance", tol_mean));
  PetscCheck(IsFinitePositive(W) && IsFinitePositive(H) && IsFiniteNonNegative(headroom), comm,
             PETSC_ERR_ARG_OUTOFRANGE,
             "-tank_width and -column_height must be finite and > 0 m and -tank_headroom finite "
             "and >= 0 m, got %g, %g, %g",
             (double)W, (double)H, (double)headroom);
  PetscCheck(T >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-gravity_ramp_time must be >= 0 s, got %g",
             (double)T);
  PetscFunctionReturn(0);
}

// The tank: fluid column, bottom and side walls >= 3h thick (with -column_above a light
// phase and a lid); the fluid masses give rho0 exactly on the lattice.
PetscErrorCode Hydrostatic::Build() {
  PetscFunctionBeginUser;
  PetscCall(sim.BeginCase(comm, "hydrostatic-2d", 2, H / 18, {{"fluid", &fluid}, {"wall", &wall}}));
  const Real dx = sim.cfg.dx;
  for (Real len : {W, H, headroom})
    PetscCheck(std::fabs(len / dx - std::round(len / dx)) < 1e-9 * std::max<Real>(len / dx, 1),
               comm, PETSC_ERR_ARG_WRONG,
               "-tank_width %g m, -column_height %g m and -tank_headroom %g m must be multiples of "
               "-dx %g m",
               (double)W, (double)H, (double)headroom, (double)dx);
  const Real min_layers = std::ceil(sim.cfg.Radius() / dx);
  PetscCheck(wall_layers == 0 || wall_layers >= min_layers, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-wall_layers %d is thinner than the kernel support 3h: at least %d layers (or 0 for "
             "that minimum)",
             (int)wall_layers, (int)min_layers);
  const Real t3 = std::max<Real>(wall_layers, min_layers) * dx;  // wall thickness >= 3h
  if (above[0]) PetscCall(RequirePhase(comm, sim.materials, above, &light));
  PetscCheck(light < 0 || (!sim.materials.Get((int)light).IsWall() && light != fluid), comm,
             PETSC_ERR_ARG_WRONG, "-column_above %s must name a fluid phase other than 'fluid'",
             above);
  PetscCheck(sim.materials.Get((int)wall).IsWall(), comm, PETSC_ERR_ARG_WRONG,
             "hydrostatic-2d needs -wall_wall noslip (or slip)");
  for (int d = 0; d < 2; ++d) g_full[d] = sim.materials.Gravity()[d];
  PetscCheck(g_full[0] == 0 && g_full[1] < 0, comm, PETSC_ERR_ARG_WRONG,
             "hydrostatic-2d needs -gravity 0,-g with g > 0");
  g = -g_full[1];
  const Real top = H + headroom;
  const Real lo[2] = {-t3, -t3}, hi[2] = {W + t3, light >= 0 ? top + t3 : top};
  const BoundaryKind bc[2] = {BoundaryKind::Closed, BoundaryKind::Closed};
  PetscCall(sim.domain.Setup(comm, 2, lo, hi, bc, sim.cfg.Radius(), sim.cfg.Skin()));
  const Phase &pf = sim.materials.Get((int)fluid);
  LatticeSpec s;
  s.dx = dx;
  long long count, next = 0;
  auto add = [&](Real x0, Real x1, Real y0, Real y1, PetscInt phase, Real rho) -> PetscErrorCode {
    PetscFunctionBeginUser;
    s.lower[0] = x0;
    s.upper[0] = x1;
    s.lower[1] = y0;
    s.upper[1] = y1;
    s.phase = phase;
    s.density = rho;
    s.first_id = next;
    PetscCall(AddLattice(sim.particles, sim.domain, s, &count));
    next += count;
    PetscFunctionReturn(0);
  };
  const Real rw = sim.materials.Get((int)wall).rho0, unity = LatticeUnity(dx, sim.cfg.H());
  PetscCall(
      add(0, W, 0, H, fluid, pf.rho0 / unity));   // masses that give rho0 exactly on the lattice
  PetscCall(add(-t3, W + t3, -t3, 0, wall, rw));  // bottom, with the corners
  PetscCall(add(-t3, 0, 0, top, wall, rw));       // left
  PetscCall(add(W, W + t3, 0, top, wall, rw));    // right
  if (light >= 0) {
    PetscCheck(headroom > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
               "-column_above needs -tank_headroom > 0");
    PetscCall(add(0, W, H, top, light, sim.materials.Get((int)light).rho0 / unity));
    PetscCall(add(-t3, W + t3, top, top + t3, wall, rw));  // lid
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Hydrostatic::Start() {
  PetscFunctionBeginUser;
  SetGravity(0);
  PetscCall(sim.Prepare(T + 2, std::sqrt(2 * g * H)));  // u_max: free-fall speed over H, a bound
  PetscCall(AttachOutput(sim));  // -output_*, -checkpoint_* (cases/setup.hpp)
  if (volume_masses) {  // the set-up evaluated V (eq. 3) of the initial positions into the swarm
    PetscInt n;
    Real *m, *V;
    PetscInt *phase;
    PetscCall(sim.particles.LocalSize(&n));
    PetscCall(sim.particles.GetField(field::kMass, &m));
    PetscCall(sim.particles.GetField(field::kVolume, &V));
    PetscCall(sim.particles.GetField(field::kPhase, &phase));
    for (PetscInt i = 0; i < n; ++i)
      if (!sim.materials.Get((int)phase[i]).IsWall())
        m[i] = sim.materials.Get((int)phase[i]).rho0 * V[i];
    PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
    PetscCall(sim.particles.RestoreField(field::kVolume, &V));
    PetscCall(sim.particles.RestoreField(field::kMass, &m));
    PetscCall(sim.scheme.Rebuild(sim.particles));  // the scheme caches the masses
    PetscCall(sim.integrator.EvaluateSwarmState());
  }
  PetscFunctionReturn(0);
}

// Mass-equivalent depth: the static column's weight sets p at the bottom, p(0) = rho0 g H_m.
PetscErrorCode Hydrostatic::MassEquivalentDepth() {
  PetscFunctionBeginUser;
  const Phase &pf = sim.materials.Get((int)fluid);
  {
    PetscInt n;
    Real *m, lm = 0;
    PetscInt *phase;
    PetscCall(sim.particles.LocalSize(&n));
    PetscCall(sim.particles.GetField(field::kMass, &m));
    PetscCall(sim.particles.GetField(field::kPhase, &phase));
    for (PetscInt i = 0; i < n; ++i)
      if (phase[i] == fluid) lm += m[i];
    PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
    PetscCall(sim.particles.RestoreField(field::kMass, &m));
    PetscCallMPI(MPI_Allreduce(&lm, &Hm, 1, MPIU_REAL, MPI_SUM, comm));
    Hm /= pf.rho0 * W;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Hydrostatic::Run() {
  PetscFunctionBeginUser;
  PetscCall(ReadOptions());
  PetscCall(Build());
  PetscCall(Start());
  PetscCall(MassEquivalentDepth());
  sim.integrator.AddPostStepHook([this](Integrator &in) -> PetscErrorCode {
    SetGravity(in.Time());  // g for the next step, constant within it
    return 0;
  });
  if (!ListingOnly()) {  // the checks need the full gravity: refuse a run that would end before the
                         // ramp does
    PetscReal t_max;
    PetscCall(TSGetMaxTime(sim.integrator.GetTS(), &t_max));
    PetscCheck(Ramp(t_max) == 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
               "-ts_max_time %g s must exceed -gravity_ramp_time %g s", (double)t_max, (double)T);
  }
  PetscCall(sim.integrator.Solve());
  if (ListingOnly())
    PetscFunctionReturn(0);  // -help: set up for the listing, no step taken, nothing to check
  const Real t = sim.integrator.Time();
  PetscCheck(Ramp(t) == 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "the run stopped at t = %g s, before the gravity ramp (-gravity_ramp_time %g s) "
             "ended: raise -ts_max_steps",
             (double)t, (double)T);
  PetscCall(Check());
  PetscFunctionReturn(0);
}

// max |p - p_exact| / (rho0 g H) and its mean below the surface layer.
PetscErrorCode Hydrostatic::Check() {
  PetscFunctionBeginUser;
  const Real t = sim.integrator.Time(), dx = sim.cfg.dx;
  const Phase &pf = sim.materials.Get((int)fluid);
  // Solve() re-evaluated the final state: the swarm's pressure is that of the particles' positions.
  PetscInt n;
  Real *x, *u, *p;
  PetscInt *phase;
  PetscCall(sim.particles.LocalSize(&n));
  PetscCall(sim.particles.GetField(field::kPosition, &x));
  PetscCall(sim.particles.GetField(field::kVelocity, &u));
  PetscCall(sim.particles.GetField(field::kPressure, &p));
  PetscCall(sim.particles.GetField(field::kPhase, &phase));
  const Real pb = sim.materials.BackgroundPressure(), pscale = pf.rho0 * g * H,
             ysurf = H - sim.cfg.Radius();
  Real ps = pb;
  {  // pressure of the light phase at the interface
    Real l[2] = {0, 0}, gl[2];
    for (PetscInt i = 0; i < n; ++i)
      if (light >= 0 && phase[i] == light && x[2 * i + 1] < H + sim.cfg.Radius()) {
        l[0] += p[i];
        l[1] += 1;
      }
    PetscCallMPI(MPI_Allreduce(l, gl, 2, MPIU_REAL, MPI_SUM, comm));
    if (gl[1] > 0) ps = gl[0] / gl[1];
  }
  Real mx[3] = {0, 0, 0},
       sm[2] = {0, 0};  // max |p - p_exact|, max |u|, max surface height; sum(p - p_exact), count
  for (PetscInt i = 0; i < n; ++i) {
    if (phase[i] != fluid && phase[i] != light) continue;
    mx[1] = std::max(mx[1],
                     std::sqrt(u[2 * i] * u[2 * i] + u[2 * i + 1] * u[2 * i + 1]));  // both fluids
    if (phase[i] != fluid) continue;
    const Real y = x[2 * i + 1];
    mx[2] = std::max(mx[2], y);
    if (y >= ysurf) continue;
    const Real e = p[i] - (ps + pf.rho0 * g * (Hm - y));
    mx[0] = std::max(mx[0], std::fabs(e));
    sm[0] += e;
    sm[1] += 1;
  }
  PetscCall(sim.particles.RestoreField(field::kPhase, &phase));
  PetscCall(sim.particles.RestoreField(field::kPressure, &p));
  PetscCall(sim.particles.RestoreField(field::kVelocity, &u));
  PetscCall(sim.particles.RestoreField(field::kPosition, &x));
  Real gmx[3], gsm[2];
  PetscCallMPI(MPI_Allreduce(mx, gmx, 3, MPIU_REAL, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(sm, gsm, 2, MPIU_REAL, MPI_SUM, comm));
  PetscCheck(gsm[1] > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "no fluid particle below y = H - 3h: -column_height too small for -dx");
  PetscCall(PetscPrintf(comm,
                        "# hydrostatic-2d: t = %.4e s, %d steps, dx = %.3e m, H/dx = %g, %d "
                        "particles checked (y < %.4g m), "
                        "max|u| = %.3e m/s = %.3e sqrt(gH), top particle at y = %.5g m, H_m - H = "
                        "%.4g dx, p_s - p_back = %.4g Pa = %.3e rho0 g H\n",
                        (double)t, (int)sim.integrator.StepNumber(), (double)dx, (double)(H / dx),
                        (int)gsm[1], (double)ysurf, (double)gmx[1],
                        (double)(gmx[1] / std::sqrt(g * H)), (double)gmx[2],
                        (double)((Hm - H) / dx), (double)(ps - pb), (double)((ps - pb) / pscale)));
  VerifyReport report(comm, "hydrostatic-2d");
  PetscCall(report.Check("pressure_max_error_over_rho_g_H", gmx[0], 0, tol, pscale));
  PetscCall(report.Check("pressure_mean_error_over_rho_g_H", gsm[0] / gsm[1], 0, tol_mean, pscale));
  PetscCall(report.Finish());
  PetscFunctionReturn(0);
}

PetscErrorCode RunHydrostatic2D(MPI_Comm comm, RunOutcome *) {
  PetscFunctionBeginUser;
  Hydrostatic c(comm);
  PetscCall(c.Run());
  PetscFunctionReturn(0);
}

}  // namespace impactsph
