// SPDX-License-Identifier: BSD-2-Clause
// The inclined droplet (inclined_droplet.hpp): a 2D disc of viscous liquid of diameter D, in
// vacuum (a free surface, p_back = 0), released a gap G above a no-slip plate inclined at alpha.
//
// The incline: the engine's walls are particles of a wall phase (Adami et al. 2012), placed here
// by its rectangular lattice (cases/lattice.hpp), so the plate lies along x with its surface at
// y = 0, and the inclination enters as the standard equivalent in the plate's frame: gravity
// tilted by the plate angle, g = |g| (sin alpha, -cos alpha) (eq. 5d), down-slope is +x. The
// plate is periodic along x (no ends); the box is closed in y.
//
// The known answers checked (lines "INCLINE ..."; each check is an error when it fails):
// - Free fall, while every liquid particle is farther than the kernel support R = 3h (eq. 2)
//   from the plate's particles: the pressure and viscous forces (5a, 5b) are pairwise
//   antisymmetric, so the droplet's momentum changes by M g alone and its centre of mass
//   follows v(t) = v(0) + g t, x(t) = x(0) + v(0) t + g t^2 / 2 componentwise, to round-off
//   (a Runge-Kutta or leapfrog step integrates a constant acceleration exactly). The droplet
//   starts with a straining flow u = s (x - x_c, y_c - y), so that these internal forces are not
//   zero: they take 93% of its internal kinetic energy before the contact.
// - Mass: every particle keeps its mass and none leaves the box: the order-independent exact
//   sum of the liquid's masses (diagnostics/exact_sum.hpp) has the same bits at every step.
// - After contact: the centre of mass moves down-slope (x grows, alpha > 0) and no liquid
//   particle crosses the plate's surface y = 0.
#include "inclined_droplet.hpp"

#include <algorithm>
#include <cmath>

#include "impactsph/cases/setup.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/diagnostics/exact_sum.hpp"
#include "impactsph/io/paths.hpp"

namespace incline {

using impactsph::Real;

namespace {

// The droplet's centre of mass at one time, summed exactly (the same bits on any number of
// ranks), and its lowest particle.
struct Sample {
  Real t = 0, mass = 0, x[2] = {0, 0}, u[2] = {0, 0}, min_y = 0, max_speed = 0;
  Real internal_ke = 0;  // sum m |u|^2 / 2 - M |u_com|^2 / 2 [J/m]: the motion within the drop
  long long count = 0;
  int ranks = 0;  // the ranks holding liquid
};

class InclinedDroplet {
 public:
  explicit InclinedDroplet(MPI_Comm c) : comm_(c) {}
  PetscErrorCode Run();
  bool Stopped() const { return sim_.integrator.StopRequested(); }

 private:
  PetscErrorCode ReadSizeOption();
  PetscErrorCode ReadOptions();
  PetscErrorCode Build();
  PetscErrorCode PlaceDroplet(long long first_id);
  PetscErrorCode Start();
  PetscErrorCode Measure(Real t, Sample *s);
  PetscErrorCode Watch(impactsph::Integrator &in);
  PetscErrorCode Check();

  MPI_Comm comm_;
  impactsph::Simulation sim_;
  // Options [SI units]; the gap and the plate length default to multiples of D.
  Real angle_deg_ = 30, g_ = 9.81, D_ = 0.01, gap_ = -1, length_ = -1, strain_ = 5, tol_ = 1e-13;
  PetscInt liquid_ = -1, plate_ = -1;
  Real g_vec_[2] = {0, 0}, xc_ = 0, yc_ = 0, dx_ = 0, reach_ = 0;
  Real m_unit_ = 1, u_unit_ = 1;  // units of the exact sums [kg], [m/s]
  Sample s0_, contact_, last_;
  bool touched_ = false;
  long long free_steps_ = 0;
  // The free fall: max of |v - v0 - g t| / (|g| t) over its steps, max |x - x0 - v0 t - g t^2/2|
  // [m] (relative to the whole fall's length |g| t_free^2 / 2, at least dx, in Check: the
  // positions carry a round-off of eps |x|, large against g t^2 / 2 in the first steps), its last
  // time [s]. The lowest liquid particle and the largest speed of the run.
  Real err_v_ = 0, err_x_ = 0, t_free_ = 0, min_y_ = INFINITY, max_speed_ = 0;
};

// -incline_diameter first: D sets the default particle spacing (-dx) read by BeginCase.
PetscErrorCode InclinedDroplet::ReadSizeOption() {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm_, nullptr, "Inclined droplet: size", "incline");
  PetscCall(OptionsReal("-incline_diameter",
                        "Droplet diameter D [m] (default -dx: D/16; every length below in m)",
                        "incline", D_, &D_, nullptr));
  PetscOptionsEnd();
  PetscCheck(impactsph::IsFinitePositive(D_) && D_ <= 1e3, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "-incline_diameter must be in (0, 1000] m, got %g", (double)D_);
  PetscFunctionReturn(0);
}

PetscErrorCode InclinedDroplet::ReadOptions() {
  PetscFunctionBeginUser;
  gap_ = 0.3125 * D_;  // 5 dx at the default D/16: 2.5 dx of free fall
  length_ = 4 * D_;
  // A title of its own: PETSc's -help lists a (prefix, title) only the first time.
  PetscOptionsBegin(comm_, nullptr, "Inclined droplet: plate, release, check", "incline");
  PetscCall(OptionsReal("-incline_angle",
                        "Plate inclination alpha in [0, 90) [degrees]; g = |g| (sin alpha, -cos "
                        "alpha) over the plate y = 0",
                        "incline", angle_deg_, &angle_deg_, nullptr));
  PetscCall(OptionsReal("-incline_gravity", "Magnitude |g| of gravity [m/s^2]", "incline", g_, &g_,
                        nullptr));
  PetscCall(OptionsReal("-incline_gap",
                        "Clearance G between the droplet's lowest point and the plate at t = 0 "
                        "[m] (default 0.3125 D)",
                        "incline", gap_, &gap_, nullptr));
  PetscCall(OptionsReal("-incline_length",
                        "Plate length L, the period along x [m] (default 4 D, a multiple of -dx)",
                        "incline", length_, &length_, nullptr));
  PetscCall(OptionsReal("-incline_strain_rate",
                        "Initial straining flow u = s (x - x_c, y_c - y) in the droplet [1/s]",
                        "incline", strain_, &strain_, nullptr));
  PetscCall(
      OptionsReal("-incline_free_fall_tolerance",
                  "Tolerance on the free fall's max |v - v0 - g t| / (|g| t) and max |x - x0 - v0 "
                  "t - g t^2/2| / max(|g| t_free^2/2, dx) [-]",
                  "incline", tol_, &tol_, nullptr));
  PetscOptionsEnd();
  PetscCheck(std::isfinite(angle_deg_) && angle_deg_ >= 0 && angle_deg_ < 90, comm_,
             PETSC_ERR_ARG_OUTOFRANGE, "-incline_angle must be in [0, 90) degrees, got %g",
             (double)angle_deg_);
  PetscCheck(impactsph::IsFinitePositive(g_) && g_ <= 1e7, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "-incline_gravity must be in (0, 1e7] m/s^2, got %g", (double)g_);
  PetscCheck(std::isfinite(strain_) && std::fabs(strain_) <= 1e6, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "-incline_strain_rate must be in [-1e6, 1e6] 1/s, got %g", (double)strain_);
  PetscCheck(impactsph::IsFinitePositive(tol_) && tol_ < 1, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "-incline_free_fall_tolerance must be in (0, 1), got %g", (double)tol_);
  PetscBool set = PETSC_FALSE;
  PetscCall(PetscOptionsHasName(nullptr, nullptr, "-gravity", &set));
  PetscCheck(!set, comm_, PETSC_ERR_ARG_WRONG,
             "-gravity: the inclined droplet sets g from -incline_gravity and -incline_angle");
  const Real alpha = angle_deg_ * M_PI / 180;
  g_vec_[0] = g_ * std::sin(alpha);
  g_vec_[1] = -g_ * std::cos(alpha);
  PetscFunctionReturn(0);
}

// The box, periodic in x over the plate length, from the plate's bottom to D/2 above the
// droplet; the plate: lattice rows y in [-t, 0), t >= R so that a liquid particle at the
// surface sees a full kernel support of wall particles.
PetscErrorCode InclinedDroplet::Build() {
  PetscFunctionBeginUser;
  PetscCall(sim_.BeginCase(comm_, "inclined-droplet", 2, D_ / 16,
                           {{"liquid", &liquid_}, {"plate", &plate_}}));
  PetscCall(ReadOptions());
  dx_ = sim_.cfg.dx;
  const Real R = sim_.cfg.Radius();
  reach_ = R - 0.5 * dx_;  // a liquid particle below this sees the plate's top row (y = -dx/2)
  const impactsph::Phase &pl = sim_.materials.Get((int)plate_);
  PetscCheck(pl.wall == impactsph::WallKind::NoSlip, comm_, PETSC_ERR_ARG_WRONG,
             "the inclined droplet needs a no-slip plate: -plate_wall noslip");
  PetscCheck(!sim_.materials.Get((int)liquid_).IsWall(), comm_, PETSC_ERR_ARG_WRONG,
             "-liquid_wall must be none: the droplet is a fluid");
  PetscCheck(D_ >= 4 * dx_, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "-incline_diameter %g m must be at least 4 -dx (%g m)", (double)D_, (double)(4 * dx_));
  PetscCheck(std::isfinite(gap_) && gap_ >= R + dx_ && gap_ <= 100 * D_, comm_,
             PETSC_ERR_ARG_OUTOFRANGE,
             "-incline_gap must be in [3h + dx, 100 D] = [%g, %g] m (a free fall before the "
             "droplet reaches the plate's kernel support), got %g",
             (double)(R + dx_), (double)(100 * D_), (double)gap_);
  const Real ncol = length_ / dx_;
  PetscCheck(std::isfinite(length_) && length_ >= 2 * D_ && length_ <= 1e4 * D_ &&
                 std::fabs(ncol - std::round(ncol)) < 1e-9 * ncol,
             comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "-incline_length must be a multiple of -dx %g m in [2 D, 1e4 D] = [%g, %g] m, got %g",
             (double)dx_, (double)(2 * D_), (double)(1e4 * D_), (double)length_);
  sim_.materials.SetGravity(g_vec_);  // read by the scheme and the walls at every evaluation
  const Real t = std::ceil(R / dx_ - 1e-9) * dx_;
  const Real lo[2] = {0, -t}, hi[2] = {length_, gap_ + 1.5 * D_};
  const impactsph::BoundaryKind bc[2] = {impactsph::BoundaryKind::Periodic,
                                         impactsph::BoundaryKind::Closed};
  PetscCall(sim_.domain.Setup(comm_, 2, lo, hi, bc, R, sim_.cfg.Skin()));
  impactsph::LatticeSpec plate;
  plate.dx = dx_;
  plate.lower[0] = 0;
  plate.upper[0] = length_;
  plate.lower[1] = -t;
  plate.upper[1] = 0;
  plate.density = pl.rho0;
  plate.phase = plate_;
  long long nplate = 0;
  PetscCall(impactsph::AddLattice(sim_.particles, sim_.domain, plate, &nplate));
  PetscCall(PlaceDroplet(nplate));
  PetscFunctionReturn(0);
}

// The disc: lattice points x_c + (i + 1/2, j + 1/2) dx within D/2 of its centre (symmetric
// about it), centred over the middle of the plate (a 2-rank cut along x splits it); ids from
// the lattice index, so that they do not depend on the decomposition.
PetscErrorCode InclinedDroplet::PlaceDroplet(long long first_id) {
  PetscFunctionBeginUser;
  xc_ = 0.5 * length_;
  yc_ = gap_ + 0.5 * D_;
  const Real r0 = 0.5 * D_, rho0 = sim_.materials.Get((int)liquid_).rho0;
  const long long n = (long long)std::ceil(r0 / dx_);
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  std::vector<Real> xs;
  std::vector<impactsph::GlobalId> ids;
  for (long long j = -n; j < n; ++j)
    for (long long i = -n; i < n; ++i) {
      const Real ox = (i + 0.5) * dx_, oy = (j + 0.5) * dx_;
      if (ox * ox + oy * oy > r0 * r0) continue;
      const Real x[2] = {xc_ + ox, yc_ + oy};
      if (sim_.domain.OwnerRank(x) != rank) continue;
      xs.insert(xs.end(), x, x + 2);
      ids.push_back(first_id + (i + n) + 2 * n * (j + n));
    }
  PetscInt first;
  const PetscInt add = (PetscInt)ids.size();
  PetscCall(sim_.particles.AppendZeroed(add, &first));
  impactsph::CoreFields f;
  PetscCall(sim_.particles.GetCoreFields(&f));
  for (PetscInt q = 0; q < add; ++q) {
    const PetscInt a = first + q;
    for (int d = 0; d < 2; ++d) f.x[2 * a + d] = xs[2 * q + d];
    f.u[2 * a] = strain_ * (xs[2 * q] - xc_);
    f.u[2 * a + 1] = strain_ * (yc_ - xs[2 * q + 1]);
    f.m[a] = rho0 * dx_ * dx_;  // replaced by rho0 V_a in Start
    f.V[a] = dx_ * dx_;
    f.rho[a] = rho0;
    f.phase[a] = liquid_;
    f.id[a] = ids[q];
  }
  PetscCall(sim_.particles.RestoreCoreFields(&f));
  sim_.particles.SetNextId(
      std::max<impactsph::GlobalId>(sim_.particles.NextId(), first_id + 4 * n * n));
  m_unit_ = rho0 * dx_ * dx_;
  u_unit_ = std::sqrt(g_ * D_);
  PetscFunctionReturn(0);
}

// Scheme and integrator; then the liquid's masses rho0 V_a of the initial kernel volumes
// (eq. 3), so that rho = rho0 and p = p_back up to the free surface at t = 0 (with rho0 dx^2 the
// surface layer starts under-dense, in tension, and the disc contracts).
PetscErrorCode InclinedDroplet::Start() {
  PetscFunctionBeginUser;
  const Real u_max = std::sqrt(2 * g_ * (gap_ + D_)) + std::fabs(strain_) * 0.5 * D_;
  PetscCall(sim_.Prepare(0.035, u_max));     // at the defaults 0.0125 s after the contact
  PetscCall(impactsph::AttachOutput(sim_));  // -output_*, -checkpoint_* (cases/setup.hpp)
  {
    PetscInt n;
    Real *m, *V;
    PetscInt *phase;
    const Real rho0 = sim_.materials.Get((int)liquid_).rho0;
    PetscCall(sim_.particles.LocalSize(&n));
    PetscCall(sim_.particles.GetField(impactsph::field::kMass, &m));
    PetscCall(sim_.particles.GetField(impactsph::field::kVolume, &V));
    PetscCall(sim_.particles.GetField(impactsph::field::kPhase, &phase));
    for (PetscInt i = 0; i < n; ++i)
      if (phase[i] == liquid_) m[i] = rho0 * V[i];
    PetscCall(sim_.particles.RestoreField(impactsph::field::kPhase, &phase));
    PetscCall(sim_.particles.RestoreField(impactsph::field::kVolume, &V));
    PetscCall(sim_.particles.RestoreField(impactsph::field::kMass, &m));
  }
  PetscCall(sim_.scheme.Rebuild(sim_.particles));  // the scheme caches the masses
  PetscCall(sim_.integrator.EvaluateSwarmState());
  PetscFunctionReturn(0);
}

// The liquid's mass, centre of mass (x unwrapped across the period next to the last sample's)
// and mean velocity, as exact sums; its lowest particle and largest speed (a min is exact too).
// Two reductions, since a step's collectives cost most of a run on a loaded machine. Collective.
PetscErrorCode InclinedDroplet::Measure(Real t, Sample *s) {
  PetscFunctionBeginUser;
  const Real x_ref = last_.count ? last_.x[0] : xc_;
  impactsph::ExactSums sums(8);  // the last two: the count and the ranks holding liquid
  PetscInt n;
  Real *x, *u, *m;
  PetscInt *phase;
  long long count = 0;
  Real mins[2] = {INFINITY, INFINITY}, gmins[2];  // min y, -max |u|
  PetscCall(sim_.particles.LocalSize(&n));
  PetscCall(sim_.particles.GetField(impactsph::field::kPosition, &x));
  PetscCall(sim_.particles.GetField(impactsph::field::kVelocity, &u));
  PetscCall(sim_.particles.GetField(impactsph::field::kMass, &m));
  PetscCall(sim_.particles.GetField(impactsph::field::kPhase, &phase));
  for (PetscInt i = 0; i < n; ++i) {
    if (phase[i] != liquid_) continue;
    const Real xu = x[2 * i] + std::round((x_ref - x[2 * i]) / length_) * length_;
    sums.Add(0, m[i], m_unit_);
    sums.Add(1, m[i] * xu, m_unit_ * dx_);
    sums.Add(2, m[i] * x[2 * i + 1], m_unit_ * dx_);
    sums.Add(3, m[i] * u[2 * i], m_unit_ * u_unit_);
    sums.Add(4, m[i] * u[2 * i + 1], m_unit_ * u_unit_);
    sums.Add(5, m[i] * (u[2 * i] * u[2 * i] + u[2 * i + 1] * u[2 * i + 1]),
             m_unit_ * u_unit_ * u_unit_);
    mins[0] = std::min(mins[0], x[2 * i + 1]);
    mins[1] = std::min(mins[1], -std::hypot(u[2 * i], u[2 * i + 1]));
    ++count;
  }
  sums.Add(6, (Real)count, 1);
  sums.Add(7, count > 0 ? 1 : 0, 1);
  PetscCall(sim_.particles.RestoreField(impactsph::field::kPhase, &phase));
  PetscCall(sim_.particles.RestoreField(impactsph::field::kMass, &m));
  PetscCall(sim_.particles.RestoreField(impactsph::field::kVelocity, &u));
  PetscCall(sim_.particles.RestoreField(impactsph::field::kPosition, &x));
  PetscCall(sums.Reduce(comm_));
  PetscCallMPI(MPI_Allreduce(mins, gmins, 2, MPIU_REAL, MPI_MIN, comm_));
  s->min_y = gmins[0];
  s->max_speed = -gmins[1];
  s->count = (long long)sums.Value(6, 1);
  s->ranks = (int)sums.Value(7, 1);
  s->t = t;
  s->mass = sums.Value(0, m_unit_);
  PetscCheck(s->count > 0 && s->mass > 0, comm_, PETSC_ERR_PLIB, "no liquid left in the box");
  for (int d = 0; d < 2; ++d) {
    s->x[d] = sums.Value(1 + d, m_unit_ * dx_) / s->mass;
    s->u[d] = sums.Value(3 + d, m_unit_ * u_unit_) / s->mass;
  }
  s->internal_ke = 0.5 * (sums.Value(5, m_unit_ * u_unit_ * u_unit_) -
                          s->mass * (s->u[0] * s->u[0] + s->u[1] * s->u[1]));
  PetscFunctionReturn(0);
}

// After each step: mass and count unchanged (bitwise); during the free fall the centre of mass
// against the exact motion; the first step within reach of the plate is the contact.
PetscErrorCode InclinedDroplet::Watch(impactsph::Integrator &in) {
  PetscFunctionBeginUser;
  Sample s;
  PetscCall(Measure(in.Time(), &s));
  PetscCheck(s.mass == s0_.mass && s.count == s0_.count, comm_, PETSC_ERR_PLIB,
             "the liquid's mass changed at step %d: %.17g kg (%lld particles), %.17g kg (%lld) at "
             "t = 0",
             (int)in.StepNumber(), (double)s.mass, s.count, (double)s0_.mass, s0_.count);
  min_y_ = std::min(min_y_, s.min_y);
  max_speed_ = std::max(max_speed_, s.max_speed);
  if (!touched_ && s.min_y < reach_) {
    touched_ = true;
    contact_ = s;
  }
  // Free: every particle at least dx/2 beyond the reach at the step's end, a margin for the
  // positions of the step's stages.
  if (!touched_ && s.min_y >= reach_ + 0.5 * dx_ && s.t > 0) {
    const Real t = s.t;
    for (int d = 0; d < 2; ++d) {
      err_v_ = std::max(err_v_, std::fabs(s.u[d] - s0_.u[d] - g_vec_[d] * t) / (g_ * t));
      err_x_ =
          std::max(err_x_, std::fabs(s.x[d] - s0_.x[d] - s0_.u[d] * t - 0.5 * g_vec_[d] * t * t));
    }
    t_free_ = t;
    ++free_steps_;
  }
  last_ = s;
  PetscFunctionReturn(0);
}

PetscErrorCode InclinedDroplet::Check() {
  PetscFunctionBeginUser;
  const Sample &e = last_;
  if (t_free_ > 0) err_x_ /= std::max(0.5 * g_ * t_free_ * t_free_, dx_);
  PetscCall(PetscPrintf(comm_,
                        "# inclined-droplet: alpha = %g deg, D = %g m (%g dx), gap = %g m, %lld "
                        "liquid particles (on %d rank(s) at t = 0), %d steps to t = %g s; contact "
                        "at t = %g s; max |u| = %g m/s\n",
                        (double)angle_deg_, (double)D_, (double)(D_ / dx_), (double)gap_, s0_.count,
                        s0_.ranks, (int)sim_.integrator.StepNumber(), (double)e.t,
                        (double)contact_.t, (double)max_speed_));
  PetscCall(PetscPrintf(comm_,
                        "INCLINE free_fall steps %lld t_contact %.17g velocity_error %.17g "
                        "displacement_error %.17g\n",
                        free_steps_, (double)contact_.t, (double)err_v_, (double)err_x_));
  // The internal forces at work in the free fall: the kinetic energy of the motion within the
  // droplet changes (the straining flow is turned back by the pressure) while the centre of
  // mass keeps to g t.
  PetscCall(PetscPrintf(comm_, "INCLINE internal_kinetic_energy start %.17g contact %.17g\n",
                        (double)s0_.internal_ke, (double)contact_.internal_ke));
  PetscCall(PetscPrintf(comm_, "INCLINE contact x %.17g y %.17g u %.17g v %.17g\n",
                        (double)contact_.x[0], (double)contact_.x[1], (double)contact_.u[0],
                        (double)contact_.u[1]));
  PetscCall(PetscPrintf(comm_, "INCLINE end t %.17g x %.17g y %.17g u %.17g v %.17g\n", (double)e.t,
                        (double)e.x[0], (double)e.x[1], (double)e.u[0], (double)e.u[1]));
  PetscCall(PetscPrintf(comm_, "INCLINE mass %.17g start %.17g particles %lld min_y %.17g\n",
                        (double)e.mass, (double)s0_.mass, e.count, (double)min_y_));
  PetscCheck(free_steps_ >= 10, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "only %lld steps of free fall before the contact: raise -incline_gap", free_steps_);
  PetscCheck(err_v_ <= tol_ && err_x_ <= tol_, comm_, PETSC_ERR_NOT_CONVERGED,
             "free fall: the centre of mass departs from v0 + g t by %.3e |g| t, from x0 + v0 t + "
             "g t^2/2 by %.3e of the fall's length (-incline_free_fall_tolerance %g)",
             (double)err_v_, (double)err_x_, (double)tol_);
  PetscCheck(touched_, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "the droplet did not reach the plate by t = %g s: raise -ts_max_time", (double)e.t);
  PetscCheck(min_y_ > 0, comm_, PETSC_ERR_NOT_CONVERGED,
             "a liquid particle crossed the plate's surface: min y = %g m", (double)min_y_);
  if (angle_deg_ > 0)
    PetscCheck(e.x[0] > contact_.x[0], comm_, PETSC_ERR_NOT_CONVERGED,
               "after the contact the centre of mass did not move down-slope: x %.6e -> %.6e m",
               (double)contact_.x[0], (double)e.x[0]);
  PetscCall(PetscPrintf(comm_,
                        "PASS inclined-droplet: free fall within %.1e of g t (%lld steps), mass "
                        "bitwise constant, down-slope %.4g D after the contact, min y %.3g dx\n",
                        (double)tol_, free_steps_, (double)((e.x[0] - contact_.x[0]) / D_),
                        (double)(min_y_ / dx_)));
  PetscFunctionReturn(0);
}

PetscErrorCode InclinedDroplet::Run() {
  PetscFunctionBeginUser;
  PetscCall(ReadSizeOption());
  PetscCall(Build());
  PetscCall(Start());
  PetscCall(Measure(0, &s0_));
  last_ = s0_;
  PetscCall(sim_.integrator.AddProcess(
      impactsph::StepStage::kAfterMigration, "incline_watch",
      [this](impactsph::Integrator &in) -> PetscErrorCode { return Watch(in); }));
  PetscCall(sim_.integrator.Solve());
  if (impactsph::ListingOnly()) PetscFunctionReturn(0);  // -help: no step taken, nothing to check
  if (sim_.integrator.StopRequested()) {  // a signal or -max_wall_time: not at the end time
    PetscCall(PetscPrintf(comm_, "# inclined-droplet: stopped at t = %g s (%s), not checked\n",
                          (double)sim_.integrator.Time(), sim_.integrator.StopReason().c_str()));
    PetscFunctionReturn(0);
  }
  PetscCall(Check());
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RunInclinedDroplet(MPI_Comm comm, impactsph::RunOutcome *outcome) {
  PetscFunctionBeginUser;
  InclinedDroplet c(comm);
  PetscCall(c.Run());
  if (outcome) outcome->stopped = c.Stopped();
  PetscFunctionReturn(0);
}

}  // namespace incline
