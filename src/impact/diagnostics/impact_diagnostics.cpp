// SPDX-License-Identifier: BSD-2-Clause
// Sampling of the impact diagnostics (Sections 3.2, 4.1, 4.4): one pass over the droplet's
// particles for the order-independent sums, a second one over the contact layer for the
// sectors of Method 1. Post-processing and output: impact_output.cpp.
#include "impactsph/impact/diagnostics/impact_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "impactsph/core/csv_table.hpp"
#include "impactsph/core/options.hpp"
#include "impactsph/diagnostics/exact_sum.hpp"
#include "impactsph/io/paths.hpp"
#include "impactsph/time/integrator.hpp"

namespace impactsph {

PetscErrorCode RegisterImpactFields(Particles &particles) {
  PetscFunctionBeginUser;
  PetscCall(particles.RegisterField(field::kContact, PETSC_INT, 1));
  PetscFunctionReturn(0);
}

Real ImpactReference::UN0() const { return U0 * std::cos(theta_deg * M_PI / 180); }
Real ImpactReference::UT0() const { return U0 * std::sin(theta_deg * M_PI / 180); }

namespace {
// The case's reference values, checked before any option is read. Collective.
PetscErrorCode CheckReference(MPI_Comm comm, const ImpactReference &r) {
  PetscFunctionBeginUser;
  PetscCheck(r.D0 > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "impact diagnostics: D0 must be > 0 m, got %g", (double)r.D0);
  PetscCheck(r.U0 > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "impact diagnostics: U0 must be > 0 m/s, got %g", (double)r.U0);
  PetscCheck(r.dx > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "impact diagnostics: dx must be > 0 m, got %g", (double)r.dx);
  PetscCheck(r.rho > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "impact diagnostics: liquid rho must be > 0 kg/m^3, got %g", (double)r.rho);
  PetscCheck(r.theta_deg >= 0 && r.theta_deg < 90, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "impact diagnostics: theta_i must be in [0, 90) deg, got %g", (double)r.theta_deg);
  PetscCheck(r.droplet_phase >= 0, comm, PETSC_ERR_ARG_WRONG,
             "impact diagnostics: droplet phase index not set");
  const Real tn = std::hypot(r.tangent[0], r.tangent[1]);
  PetscCheck(std::fabs(tn - 1) < 1e-12, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "impact diagnostics: tangent must be a unit vector, |t| = %g", (double)tn);
  PetscFunctionReturn(0);
}
}  // namespace

// The options read as arrays and as strings, checked once the block is read.
struct ImpactDiagnostics::ArrayOptions {
  char dir[PETSC_MAX_PATH_LEN], csv[PETSC_MAX_PATH_LEN];
  Real point[8] = {};                // room beyond 2: extra values are seen, not dropped
  PetscInt npoint = 8, ntimes = 65;  // at most 64 times; the 65th slot shows one too many
  PetscBool point_set = PETSC_FALSE;
  std::vector<Real> times = std::vector<Real>(65);
};

PetscErrorCode ImpactDiagnostics::SetFromOptions(MPI_Comm comm) {
  PetscFunctionBeginUser;
  comm_ = comm;
  PetscCall(CheckReference(comm, ref_));
  ArrayOptions a;
  PetscCall(PetscStrncpy(a.dir, output_dir_.c_str(), sizeof a.dir));
  PetscCall(PetscStrncpy(a.csv, csv_name_.c_str(), sizeof a.csv));
  a.point[0] = ref_.impact_point[0];
  a.point[1] = ref_.impact_point[1];
  PetscOptionsBegin(comm, "diag_", "Impact diagnostics (Sections 3.2, 4.1-4.4)", "impactsph");
  PetscCall(ReadSeriesOptions(PetscOptionsObject, &a));
  PetscCall(ReadPressureMapOptions(PetscOptionsObject, &a));
  PetscOptionsEnd();
  PetscCall(TakeOutputOptions(a));
  PetscCall(CheckOptionRanges(a));
  if (a.point_set) {
    ref_.has_impact_point = true;
    ref_.impact_point[0] = a.point[0];
    ref_.impact_point[1] = a.point[1];
  }
  char *opts = nullptr;  // the options of the run, for summary.json
  PetscCall(PetscOptionsGetAll(nullptr, &opts));
  options_ = opts ? opts : "";
  PetscCall(PetscFree(opts));
  map_times_.assign(a.times.begin(), a.times.begin() + a.ntimes);
  std::sort(map_times_.begin(), map_times_.end());
  next_map_ = 0;
  PetscFunctionReturn(0);
}

// The time series: its file, its progress line, its measures (Sections 3.2, 4.1-4.4) and
// when it is written.
PetscErrorCode ImpactDiagnostics::ReadSeriesOptions(PetscOptionItems *PetscOptionsObject,
                                                    ArrayOptions *a) {
  PetscFunctionBeginUser;
  PetscCall(OptionsString("-output_dir",
                          "Directory of the time series, summary.json and pressure maps", "impact",
                          a->dir, a->dir, sizeof a->dir, nullptr));
  PetscCall(OptionsString("-csv", "Time series file name inside -diag_output_dir", "impact", a->csv,
                          a->csv, sizeof a->csv, nullptr));
  PetscCall(OptionsInt("-monitor", "Progress line every N samples (0: none) [-]", "impact",
                       monitor_every_, &monitor_every_, nullptr));
  PetscCall(OptionsReal(
      "-smooth_window",
      "Half-width W of the least-squares slope window for F* and p*, in t* (0: raw) [-]", "impact",
      smooth_window_, &smooth_window_, nullptr));
  PetscCall(
      OptionsReal("-impact_distance",
                  "Time of impact: first droplet particle closer than this to the wall, in dx [-]",
                  "impact", impact_distance_, &impact_distance_, nullptr));
  PetscCall(OptionsReal("-contact_layer", "Contact layer thickness dz of Method 2, in dx [-]",
                        "impact", contact_layer_, &contact_layer_, nullptr));
  PetscCall(OptionsInt("-sectors", "Azimuthal sectors of Method 1 [-]", "impact", sectors_,
                       &sectors_, nullptr));
  PetscCall(OptionsInt(
      "-flush_every",
      "Write impact.csv and summary.json (status running) every N samples as well as at each "
      "checkpoint [-] (0: at checkpoints only)",
      "impact", flush_every_, &flush_every_, nullptr));
  PetscCall(OptionsInt("-pressure_min_contact",
                       "p* only when the contact layer holds at least this many particles [-]",
                       "impact", min_contact_, &min_contact_, nullptr));
  PetscCall(OptionsReal("-pressure_area_diameter",
                        "Fixed-area pressure p_Nf* = F_N* D0^2 / max(S_c4, pi D_f^2/4): "
                        "the diameter D_f of the smallest contact area, in D0 [-]",
                        "impact", area_diameter_, &area_diameter_, nullptr));
  PetscCall(OptionsRealArray(
      "-impact_point", "Impact point x,y [m] (default: centroid of the first particles in contact)",
      "impact", a->point, &a->npoint, &a->point_set));
  PetscCall(OptionsReal("-tip_prominence",
                        "Depth of a dip of D* counted as a tip of a rolling cube [-]", "impact",
                        tip_prominence_, &tip_prominence_, nullptr));
  PetscFunctionReturn(0);
}

// The (r, z) mean pressure maps of Figure 4: when, and their bins.
PetscErrorCode ImpactDiagnostics::ReadPressureMapOptions(PetscOptionItems *PetscOptionsObject,
                                                         ArrayOptions *a) {
  PetscFunctionBeginUser;
  PetscCall(OptionsRealArray("-axisymmetric_pressure_times",
                             "t* after the impact at which to write the (r, z) mean pressure [-]",
                             "impact", a->times.data(), &a->ntimes, nullptr));
  PetscCall(OptionsReal("-axisymmetric_dr", "Radial bin of the pressure map, in dx [-]", "impact",
                        map_dr_, &map_dr_, nullptr));
  PetscCall(OptionsReal("-axisymmetric_dz", "Axial bin of the pressure map, in dx [-]", "impact",
                        map_dz_, &map_dz_, nullptr));
  PetscCall(OptionsReal("-axisymmetric_rmax", "Radial extent of the pressure map, in D0 [-]",
                        "impact", map_rmax_, &map_rmax_, nullptr));
  PetscCall(OptionsReal("-axisymmetric_zmax",
                        "Height of the pressure map above the wall, in D0 [-]", "impact", map_zmax_,
                        &map_zmax_, nullptr));
  PetscFunctionReturn(0);
}

// -diag_output_dir and -diag_csv checked and the directory made, before the first step rather
// than after the run.
PetscErrorCode ImpactDiagnostics::TakeOutputOptions(const ArrayOptions &a) {
  PetscFunctionBeginUser;
  output_dir_ = a.dir;
  csv_name_ = a.csv;
  PetscCheck(a.csv[0] && !std::strchr(a.csv, '/'), comm_, PETSC_ERR_ARG_WRONG,
             "-diag_csv must be a file name without '/', got '%s' (use -diag_output_dir for the "
             "directory)",
             a.csv);
  PetscCall(CheckPathLength(comm_, "-diag_output_dir, -diag_csv", OutputPath(csv_name_)));
  PetscCall(CheckPathLength(comm_, "-diag_output_dir, -diag_csv (its units: FILE-metadata.json)",
                            CsvMetadataPath(OutputPath(csv_name_))));
  PetscCall(PrepareOutputDir(comm_, "-diag_output_dir", output_dir_));
  PetscCallMPI(MPI_Comm_size(comm_, &ranks_));
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::CheckOptionRanges(const ArrayOptions &a) const {
  PetscFunctionBeginUser;
  MPI_Comm comm = comm_;
  PetscCheck(monitor_every_ >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-diag_monitor must be >= 0, got %d", (int)monitor_every_);
  PetscCheck(smooth_window_ >= 0 && std::isfinite(smooth_window_), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-diag_smooth_window must be >= 0 (t*), got %g", (double)smooth_window_);
  PetscCheck(IsFinitePositive(impact_distance_) && impact_distance_ <= 10, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-diag_impact_distance must be in (0, 10] (dx), got %g",
             (double)impact_distance_);
  PetscCheck(IsFinitePositive(contact_layer_) && contact_layer_ <= 10, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-diag_contact_layer must be in (0, 10] (dx), got %g",
             (double)contact_layer_);
  PetscCheck(sectors_ >= 1 && sectors_ <= 100000, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-diag_sectors must be in [1, 100000], got %d", (int)sectors_);
  PetscCheck(min_contact_ >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-diag_pressure_min_contact must be >= 1, got %d", (int)min_contact_);
  PetscCheck(
      IsFinitePositive(area_diameter_) && area_diameter_ <= 10, comm, PETSC_ERR_ARG_OUTOFRANGE,
      "-diag_pressure_area_diameter must be in (0, 10] (D0), got %g", (double)area_diameter_);
  PetscCheck(flush_every_ >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-diag_flush_every must be >= 0 samples (0: at checkpoints only), got %d",
             (int)flush_every_);
  PetscCheck(a.ntimes <= 64, comm, PETSC_ERR_ARG_SIZ,
             "-diag_axisymmetric_pressure_times takes at most 64 times");
  for (PetscInt k = 0; k < a.ntimes; ++k)
    PetscCheck(a.times[k] >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
               "-diag_axisymmetric_pressure_times must be >= 0 (t* after the impact), got %g",
               (double)a.times[k]);
  PetscCheck(!a.point_set || a.npoint == 2, comm, PETSC_ERR_ARG_WRONG,
             "-diag_impact_point takes x,y (2 values), got %d", (int)a.npoint);
  PetscCheck(!a.point_set || std::hypot(a.point[0], a.point[1]) <= 10 * ref_.D0, comm,
             PETSC_ERR_ARG_OUTOFRANGE,
             "-diag_impact_point (%g, %g) m must lie within 10 D0 = %g m of the droplet's axis (x "
             "= y = 0)",
             (double)a.point[0], (double)a.point[1], (double)(10 * ref_.D0));
  PetscCheck(IsFinitePositive(tip_prominence_), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-diag_tip_prominence must be finite and > 0, got %g", (double)tip_prominence_);
  PetscCheck(IsFinitePositive(map_dr_) && IsFinitePositive(map_dz_) &&
                 IsFinitePositive(map_rmax_) && IsFinitePositive(map_zmax_),
             comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-diag_axisymmetric_dr, _dz (dx), _rmax, _zmax (D0) must be finite and > 0, got %g, "
             "%g, %g, %g",
             (double)map_dr_, (double)map_dz_, (double)map_rmax_, (double)map_zmax_);
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::Attach(Integrator &integrator, const StateSection *restored) {
  PetscFunctionBeginUser;
  if (!map_times_.empty()) {  // the maps' bins, before the first step rather than at the first map
    const double nr = std::ceil(map_rmax_ * ref_.D0 / (map_dr_ * ref_.dx)),
                 nz = std::ceil(map_zmax_ * ref_.D0 / (map_dz_ * ref_.dx));
    PetscCheck(nr * nz <= 1e7, comm_, PETSC_ERR_ARG_OUTOFRANGE,
               "-diag_axisymmetric_rmax / -diag_axisymmetric_dr and -diag_axisymmetric_zmax / "
               "-diag_axisymmetric_dz give %.3g x %.3g bins "
               "for the pressure maps (D0/dx = %.4g); at most 1e7 bins are allowed",
               nr, nz, (double)(ref_.D0 / ref_.dx));
    for (size_t k = 0; k < map_times_.size(); ++k) {
      char name[64];
      std::snprintf(name, sizeof name, "pressure_rz_%02d.csv", (int)k);
      PetscCall(ClaimOutputFile(
          comm_, "-diag_axisymmetric_pressure_times (pressure_rz_NN.csv in -diag_output_dir)",
          OutputPath(name)));
      PetscCall(ClaimOutputFile(
          comm_, "-diag_axisymmetric_pressure_times (pressure_rz_NN.csv in -diag_output_dir)",
          CsvMetadataPath(OutputPath(name))));
    }
  }
  PetscCall(ClaimOutputFile(comm_, "-diag_output_dir, -diag_csv", OutputPath(csv_name_)));
  PetscCall(ClaimOutputFile(comm_, "-diag_output_dir, -diag_csv",
                            CsvMetadataPath(OutputPath(csv_name_))));
  PetscCall(ClaimOutputFile(comm_, "-diag_output_dir (summary.json)", OutputPath("summary.json")));
  if (restored) {  // the checkpoint holds every sample up to and including the restart step
    PetscCall(Load(*restored));
    PetscCheck(!samples_.empty() && samples_.back().step == integrator.StepNumber(), comm_,
               PETSC_ERR_FILE_UNEXPECTED,
               "restart: the impact diagnostics of the checkpoint end at step %d, the run restarts "
               "at step %d",
               samples_.empty() ? -1 : (int)samples_.back().step, (int)integrator.StepNumber());
    wall_start_ = MPI_Wtime();
    wall_start_t_ = integrator.Time();
  } else {
    PetscCall(Sample(integrator.GetParticles(), integrator.Time(), integrator.StepNumber()));
  }
  PetscCall(integrator.AddProcess(
      StepStage::kAfterMigration, "impact_diagnostics", [this](Integrator &I) -> PetscErrorCode {
        PetscFunctionBeginUser;
        PetscCall(Sample(I.GetParticles(), I.Time(), I.StepNumber()));
        if (flush_every_ > 0 && samples_.size() % (size_t)flush_every_ == 0)
          PetscCall(WritePartial(I.StepNumber(), I.Time()));
        PetscFunctionReturn(0);
      }));
  integrator.AddCheckpointState("impact_diagnostics",
                                [this](StateSection *st) { return Save(st); });
  integrator.AddCheckpointState("impact_diagnostics_settings",
                                [this](StateSection *st) { return SaveSettings(st); });
  // the series on disk always matches a checkpoint or a later flush; on restart it is cut back to
  // the checkpoint's step
  integrator.AddCheckpointListener(
      [this](Integrator &I) { return WritePartial(I.StepNumber(), I.Time()); });
  if (restored) PetscCall(WritePartial(integrator.StepNumber(), integrator.Time()));
  PetscFunctionReturn(0);
}

namespace {
// Checkpoint layout of one sample: its reals, then its integers, in this order.
constexpr size_t kSampleReals = 25, kSampleInts = 5, kHeadReals = 2, kHeadInts = 3;
constexpr size_t kSampleRealsV1 =
    22;  // checkpoints written before Method 4: its values read as NaN

void PackSample(const ImpactSample &s, std::vector<Real> *r, std::vector<long long> *n) {
  const Real v[kSampleReals] = {
      s.t,         s.mass,          s.x_cm[0],       s.x_cm[1], s.x_cm[2],    s.u_cm[0], s.u_cm[1],
      s.u_cm[2],   s.q_N,           s.q_T,           s.z_min,   s.V_c,        s.S_c,     s.D_star,
      s.D_star_m1, s.contact_xy[0], s.contact_xy[1], s.slip,    s.omega_roll, s.V_c3,    s.S_c3,
      s.D_star3,   s.V_c4,          s.S_c4,          s.D_star4};
  r->insert(r->end(), v, v + kSampleReals);
  const long long c[kSampleInts] = {s.step, s.droplet, s.contact, s.below_wall, s.sectors};
  n->insert(n->end(), c, c + kSampleInts);
}

ImpactSample UnpackSample(const Real *v, const long long *c, size_t nreals) {
  ImpactSample s;
  s.t = v[0];
  s.mass = v[1];
  for (int d = 0; d < 3; ++d) {
    s.x_cm[d] = v[2 + d];
    s.u_cm[d] = v[5 + d];
  }
  s.q_N = v[8];
  s.q_T = v[9];
  s.z_min = v[10];
  s.V_c = v[11];
  s.S_c = v[12];
  s.D_star = v[13];
  s.D_star_m1 = v[14];
  s.contact_xy[0] = v[15];
  s.contact_xy[1] = v[16];
  s.slip = v[17];
  s.omega_roll = v[18];
  s.V_c3 = v[19];
  s.S_c3 = v[20];
  s.D_star3 = v[21];
  s.V_c4 = nreals > 22 ? v[22] : NAN;
  s.S_c4 = nreals > 23 ? v[23] : NAN;
  s.D_star4 = nreals > 24 ? v[24] : NAN;
  s.step = (PetscInt)c[0];
  s.droplet = (PetscInt)c[1];
  s.contact = (PetscInt)c[2];
  s.below_wall = (PetscInt)c[3];
  s.sectors = (PetscInt)c[4];
  return s;
}
}  // namespace

PetscErrorCode ImpactDiagnostics::Save(StateSection *st) const {
  PetscFunctionBeginUser;
  st->reals = {impact_xy_[0], impact_xy_[1]};
  st->ints = {(long long)impact_index_, (long long)next_map_, (long long)total_particles_};
  for (const ImpactSample &s : samples_) PackSample(s, &st->reals, &st->ints);
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::SaveSettings(StateSection *st) const {
  PetscFunctionBeginUser;
  st->reals = {impact_distance_, contact_layer_};
  st->ints = {(long long)sectors_, (long long)min_contact_};
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::CheckSettings(const StateSection &st, const char *file) const {
  PetscFunctionBeginUser;
  PetscCheck(st.reals.size() == 2 && st.ints.size() == 2, comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart %s: checkpoint section impact_diagnostics_settings holds %d reals and %d "
             "integers, not 2 and 2",
             file, (int)st.reals.size(), (int)st.ints.size());
  const char *const real_names[] = {"-diag_impact_distance", "-diag_contact_layer"};
  const Real mine_r[] = {impact_distance_, contact_layer_};
  for (int k = 0; k < 2; ++k)
    PetscCheck(st.reals[k] == mine_r[k], comm_, PETSC_ERR_ARG_WRONG,
               "-restart %s was written with %s %.17g; this run has %s %.17g: the columns of "
               "impact.csv before and after the restart "
               "would mean different things (start a new run to change it)",
               file, real_names[k], (double)st.reals[k], real_names[k], (double)mine_r[k]);
  const char *const int_names[] = {"-diag_sectors", "-diag_pressure_min_contact"};
  const long long mine_i[] = {(long long)sectors_, (long long)min_contact_};
  for (int k = 0; k < 2; ++k)
    PetscCheck(st.ints[k] == mine_i[k], comm_, PETSC_ERR_ARG_WRONG,
               "-restart %s was written with %s %lld; this run has %s %lld: the columns of "
               "impact.csv before and after the restart "
               "would mean different things (start a new run to change it)",
               file, int_names[k], st.ints[k], int_names[k], mine_i[k]);
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::Load(const StateSection &st) {
  PetscFunctionBeginUser;
  const size_t ns = st.ints.size() >= kHeadInts ? (st.ints.size() - kHeadInts) / kSampleInts : 0;
  const bool ints_whole = st.ints.size() == kHeadInts + ns * kSampleInts;
  const size_t per =
      st.reals.size() == kHeadReals + ns * kSampleRealsV1 ? kSampleRealsV1 : kSampleReals;
  PetscCheck(
      ints_whole && st.reals.size() == kHeadReals + ns * per, comm_, PETSC_ERR_FILE_UNEXPECTED,
      "checkpoint section impact_diagnostics: %d reals and %d integers do not make whole samples",
      (int)st.reals.size(), (int)st.ints.size());
  impact_xy_[0] = st.reals[0];
  impact_xy_[1] = st.reals[1];
  impact_index_ = (long)st.ints[0];
  next_map_ = (size_t)st.ints[1];
  total_particles_ = (PetscInt)st.ints[2];
  samples_.clear();
  for (size_t k = 0; k < ns; ++k)
    samples_.push_back(
        UnpackSample(&st.reals[kHeadReals + k * per], &st.ints[kHeadInts + k * kSampleInts], per));
  PetscFunctionReturn(0);
}

namespace {
// Slots of the exact sums; positions are taken relative to o = (0, 0, z_wall).
enum Slot {
  kM = 0,      // sum m                       [m_u]
  kMU = 1,     // sum m u (3)                 [m_u U0]
  kMR = 4,     // sum m r (3)                 [m_u dx]
  kMRxU = 7,   // sum m r x u (3)             [m_u dx U0]
  kMRR = 10,   // sum m r_i r_j: xx yy zz xy xz yz [m_u dx^2]
  kVc = 16,    // sum V over the contact layer [dx^3]
  kVcR = 17,   // sum V x, V y (2)            [dx^4]
  kTrig = 19,  // sum x, y of particles within impact_distance (2) [dx]
  kVc3 = 21,   // sum V w of Method 3 (hat-weighted layer) [dx^3]
  kVc4 = 22,   // sum V w(s - 1) of Method 4 (the hat one layer higher) [dx^3]
  kNumSlots = 23
};
enum Count { kNDrop = 0, kNContact, kNBelow, kNTrig, kNumCounts };

bool HasField(const Particles &p, const char *name) {
  for (const auto &f : p.Fields())
    if (f.name == name) return true;
  return false;
}

// Solves the symmetric 3x3 system A w = b by Cramer's rule; w = 0 when singular.
void Solve3(const Real A[3][3], const Real b[3], Real w[3]) {
  auto det3 = [](const Real M[3][3]) {
    return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
           M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
           M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  };
  const Real d = det3(A);
  const Real scale = std::fabs(A[0][0] * A[1][1] * A[2][2]);
  if (!(std::fabs(d) > 1e-12 * scale) || !std::isfinite(d)) {
    w[0] = w[1] = w[2] = 0;
    return;
  }
  for (int c = 0; c < 3; ++c) {
    Real M[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M[i][j] = j == c ? b[i] : A[i][j];
    w[c] = det3(M) / d;
  }
}

// One pass over the local droplet particles: the fixed-point sums of mass, momentum, first and
// second moments, angular momentum, the particles closer than trig to the wall and the
// contact layer [0, dz) (listed in in_layer; the contact field set when registered).
void AccumulateDroplet(PetscInt n, const Real *x, const Real *u, const Real *m, const Real *V,
                       const PetscInt *phase, PetscInt *contact, PetscInt drop, Real zw, Real dx,
                       Real dz, Real trig, Real mu_, Real U0, ExactSums &S, long long *cnt,
                       Real *zmin, std::vector<PetscInt> *in_layer) {
  const Real dx3 = dx * dx * dx, dx4 = dx3 * dx;
  for (PetscInt i = 0; i < n; ++i) {
    if (contact) contact[i] = 0;
    if (phase[i] != drop) continue;
    const Real r[3] = {x[3 * i], x[3 * i + 1], x[3 * i + 2] - zw}, *v = &u[3 * i], mi = m[i];
    ++cnt[kNDrop];
    S.Add(kM, mi, mu_);
    for (int d = 0; d < 3; ++d) {
      S.Add(kMU + d, mi * v[d], mu_ * U0);
      S.Add(kMR + d, mi * r[d], mu_ * dx);
    }
    S.Add(kMRxU + 0, mi * (r[1] * v[2] - r[2] * v[1]), mu_ * dx * U0);
    S.Add(kMRxU + 1, mi * (r[2] * v[0] - r[0] * v[2]), mu_ * dx * U0);
    S.Add(kMRxU + 2, mi * (r[0] * v[1] - r[1] * v[0]), mu_ * dx * U0);
    S.Add(kMRR + 0, mi * r[0] * r[0], mu_ * dx * dx);
    S.Add(kMRR + 1, mi * r[1] * r[1], mu_ * dx * dx);
    S.Add(kMRR + 2, mi * r[2] * r[2], mu_ * dx * dx);
    S.Add(kMRR + 3, mi * r[0] * r[1], mu_ * dx * dx);
    S.Add(kMRR + 4, mi * r[0] * r[2], mu_ * dx * dx);
    S.Add(kMRR + 5, mi * r[1] * r[2], mu_ * dx * dx);
    *zmin = std::min(*zmin, r[2]);
    if (r[2] < 0) ++cnt[kNBelow];
    if (r[2] < trig) {  // Section 3.2: closer than 0.75 dx to the wall
      ++cnt[kNTrig];
      S.Add(kTrig + 0, r[0], dx);
      S.Add(kTrig + 1, r[1], dx);
    }
    const Real sh =
        r[2] / dz;  // Method 3: the hat 1 - |s - 1| on s = z / dz in [0, 2], of unit area in s
    if (sh > 0 && sh < 2) S.Add(kVc3, V[i] * (1 - std::fabs(sh - 1)), dx3);
    if (sh > 1 && sh < 3)
      S.Add(kVc4, V[i] * (1 - std::fabs(sh - 2)), dx3);  // Method 4's second section
    if (r[2] >= 0 && r[2] < dz) {                        // contact layer of Method 2
      ++cnt[kNContact];
      S.Add(kVc, V[i], dx3);
      S.Add(kVcR + 0, V[i] * r[0], dx4);
      S.Add(kVcR + 1, V[i] * r[1], dx4);
      in_layer->push_back(i);
      if (contact) contact[i] = 1;
    }
  }
}

// Centre of mass, velocity, roll-over rate about n x t (angular momentum and inertia about
// the centre of mass) and q_N, q_T of eq. (15), from the droplet's fixed-point sums.
void RigidBodyMotion(const ExactSums &S, const ImpactReference &ref_, Real mu_, Real zw,
                     ImpactSample *sp) {
  ImpactSample &s = *sp;
  const Real dx = ref_.dx, U0 = ref_.U0;
  const Real M = S.Value(kM, mu_);
  s.mass = M;
  Real c[3] = {0, 0, 0};  // centre of mass relative to o
  if (s.droplet > 0 && M > 0) {
    for (int d = 0; d < 3; ++d) {
      s.u_cm[d] = S.Value(kMU + d, mu_ * U0) / M;
      c[d] = S.Value(kMR + d, mu_ * dx) / M;
    }
    s.x_cm[0] = c[0];
    s.x_cm[1] = c[1];
    s.x_cm[2] = c[2] + zw;
    // angular momentum and inertia about the centre of mass (parallel-axis shift)
    const Real Lo[3] = {S.Value(kMRxU, mu_ * dx * U0), S.Value(kMRxU + 1, mu_ * dx * U0),
                        S.Value(kMRxU + 2, mu_ * dx * U0)};
    const Real H[3] = {Lo[0] - M * (c[1] * s.u_cm[2] - c[2] * s.u_cm[1]),
                       Lo[1] - M * (c[2] * s.u_cm[0] - c[0] * s.u_cm[2]),
                       Lo[2] - M * (c[0] * s.u_cm[1] - c[1] * s.u_cm[0])};
    const Real u2 = mu_ * dx * dx;
    Real P[3][3];  // sum m r_i r_j about the centre of mass
    P[0][0] = S.Value(kMRR + 0, u2) - M * c[0] * c[0];
    P[1][1] = S.Value(kMRR + 1, u2) - M * c[1] * c[1];
    P[2][2] = S.Value(kMRR + 2, u2) - M * c[2] * c[2];
    P[0][1] = P[1][0] = S.Value(kMRR + 3, u2) - M * c[0] * c[1];
    P[0][2] = P[2][0] = S.Value(kMRR + 4, u2) - M * c[0] * c[2];
    P[1][2] = P[2][1] = S.Value(kMRR + 5, u2) - M * c[1] * c[2];
    const Real tr = P[0][0] + P[1][1] + P[2][2];
    Real I[3][3], w[3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) I[i][j] = (i == j ? tr : 0) - P[i][j];
    Solve3(I, H, w);
    const Real a[3] = {-ref_.tangent[1], ref_.tangent[0], 0};  // roll axis n x t
    s.omega_roll = w[0] * a[0] + w[1] * a[1] + w[2] * a[2];
    s.q_N = -s.u_cm[2] / ref_.UN0();  // eq. (15), normal component towards the plate
    s.q_T = ref_.UT0() > 0
                ? (s.u_cm[0] * ref_.tangent[0] + s.u_cm[1] * ref_.tangent[1]) / ref_.UT0()
                : NAN;
  } else {
    for (int d = 0; d < 3; ++d) s.x_cm[d] = s.u_cm[d] = NAN;
    s.q_N = s.q_T = NAN;
  }
}

// The contact area and spread factor of Methods 2, 3 and 4 (eq. 11) and the contact layer's
// centroid, from the droplet's fixed-point sums; dz the layer's thickness [m].
void ContactMeasures(const ExactSums &S, Real D0, Real dx, Real dz, ImpactSample *sp) {
  ImpactSample &s = *sp;
  const Real dx3 = dx * dx * dx, dx4 = dx3 * dx;
  s.V_c = S.Value(kVc, dx3);
  s.S_c = s.V_c / dz;                             // Method 2
  s.D_star = 2.0 / D0 * std::sqrt(s.S_c / M_PI);  // eq. (11)
  s.V_c3 = S.Value(kVc3, dx3);
  s.S_c3 = s.V_c3 / dz;  // Method 3
  s.D_star3 = 2.0 / D0 * std::sqrt(s.S_c3 / M_PI);
  s.V_c4 = S.Value(kVc4, dx3);
  s.S_c4 =
      std::max<Real>(2 * s.S_c3 - s.V_c4 / dz, 0.0);  // Method 4: extrapolated to the wall plane
  s.D_star4 = 2.0 / D0 * std::sqrt(s.S_c4 / M_PI);
  if (s.V_c > 0) {
    s.contact_xy[0] = S.Value(kVcR, dx4) / s.V_c;
    s.contact_xy[1] = S.Value(kVcR + 1, dx4) / s.V_c;
  }
}

// Method 1 (Section 3.2): cylindrical coordinates about (cx, cy), the largest radius per
// sector of the contact-layer particles; empty sectors are left out of the mean. Collective.
PetscErrorCode ContactDiameterMethod1(MPI_Comm comm_, const Real *x,
                                      const std::vector<PetscInt> &in_layer, Real cx, Real cy,
                                      PetscInt sectors_, Real D0, ImpactSample *sp) {
  PetscFunctionBeginUser;
  ImpactSample &s = *sp;
  std::vector<Real> R(sectors_, -1.0), gR(sectors_);
  for (PetscInt i : in_layer) {
    const Real ex = x[3 * i] - cx, ey = x[3 * i + 1] - cy;
    const Real phi = std::atan2(ey, ex);  // [-pi, pi]
    PetscInt k = (PetscInt)std::floor((phi + M_PI) / (2 * M_PI) * (Real)sectors_);
    k = std::min<PetscInt>(std::max<PetscInt>(k, 0), sectors_ - 1);
    R[k] = std::max(R[k], std::hypot(ex, ey));
  }
  PetscCallMPI(MPI_Allreduce(R.data(), gR.data(), (int)sectors_, MPIU_REAL, MPI_MAX, comm_));
  Real sum = 0;
  PetscInt filled = 0;
  for (PetscInt k = 0; k < sectors_; ++k)
    if (gR[k] >= 0) {
      sum += gR[k];
      ++filled;
    }
  s.sectors = filled;
  s.D_star_m1 = filled > 0 ? 2.0 * (sum / filled) / D0 : 0;
  PetscFunctionReturn(0);
}

}  // namespace

// The time of impact and the impact point (Section 3.2): the first sample with n_trig > 0
// droplet particles within -diag_impact_distance of the wall; the point given, or their
// centroid.
void ImpactDiagnostics::FindImpact(const ExactSums &S, long long n_trig) {
  if (impact_index_ >= 0 || n_trig <= 0) return;
  const Real dx = ref_.dx;
  impact_index_ = (long)samples_.size();
  if (ref_.has_impact_point) {
    impact_xy_[0] = ref_.impact_point[0];
    impact_xy_[1] = ref_.impact_point[1];
  } else {
    impact_xy_[0] = S.Value(kTrig, dx) / (Real)n_trig;
    impact_xy_[1] = S.Value(kTrig + 1, dx) / (Real)n_trig;
  }
}

// Figure 4: the (r, z) mean pressure maps whose t* after the impact the sample at t has reached.
PetscErrorCode ImpactDiagnostics::WriteDueMaps(const Particles &particles, Real t) {
  PetscFunctionBeginUser;
  if (impact_index_ < 0) PetscFunctionReturn(0);
  const Real ts = ref_.U0 * (t - samples_[impact_index_].t) / ref_.D0;
  while (next_map_ < map_times_.size() && ts >= map_times_[next_map_]) {
    PetscCall(PressureMap(particles, ts, (int)next_map_));
    ++next_map_;
  }
  PetscFunctionReturn(0);
}

// One check-out of the fields and one collective reduction, then the sample's values in order.
PetscErrorCode ImpactDiagnostics::Sample(const Particles &particles, Real t, PetscInt step) {
  PetscFunctionBeginUser;
  PetscCheck(comm_ != MPI_COMM_NULL, particles.Comm(), PETSC_ERR_ORDER,
             "ImpactDiagnostics::SetFromOptions must come before Sample");
  PetscCheck(particles.Dim() == 3, comm_, PETSC_ERR_ARG_WRONG,
             "impact diagnostics are three-dimensional, got dim %d", particles.Dim());
  PetscCheck(!finished_, comm_, PETSC_ERR_ORDER, "ImpactDiagnostics::Sample after Finish");
  PetscCheck(samples_.empty() || t > samples_.back().t, comm_, PETSC_ERR_ARG_WRONG,
             "impact diagnostics: sample times must increase (t = %g s after %g s)", (double)t,
             (double)samples_.back().t);
  if (samples_.empty()) {
    wall_start_ = MPI_Wtime();
    wall_start_t_ = t;
  }
  const Real dx = ref_.dx, zw = ref_.z_wall, dz = contact_layer_ * dx, trig = impact_distance_ * dx;
  const Real mu_ = ref_.rho * dx * dx * dx, U0 = ref_.U0;  // units of the fixed-point sums
  const bool flag = HasField(particles, field::kContact);

  PetscInt n;
  Real *x, *u, *m, *V;
  PetscInt *phase, *contact = nullptr;
  PetscCall(particles.LocalSize(&n));
  PetscCall(particles.GetField(field::kPosition, &x));
  PetscCall(particles.GetField(field::kVelocity, &u));
  PetscCall(particles.GetField(field::kMass, &m));
  PetscCall(particles.GetField(field::kVolume, &V));
  PetscCall(particles.GetField(field::kPhase, &phase));
  if (flag) PetscCall(particles.GetField(field::kContact, &contact));
  ExactSums S(kNumSlots);
  long long cnt[kNumCounts] = {0, 0, 0, 0}, gcnt[kNumCounts];
  Real zmin = INFINITY;
  std::vector<PetscInt> in_layer;
  AccumulateDroplet(n, x, u, m, V, phase, contact, ref_.droplet_phase, zw, dx, dz, trig, mu_, U0, S,
                    cnt, &zmin, &in_layer);
  PetscCall(S.Reduce(comm_));
  PetscCallMPI(MPI_Allreduce(cnt, gcnt, kNumCounts, MPI_LONG_LONG, MPI_SUM, comm_));
  Real gzmin;
  PetscCallMPI(MPI_Allreduce(&zmin, &gzmin, 1, MPIU_REAL, MPI_MIN, comm_));

  ImpactSample s;
  s.step = step;
  s.t = t;
  s.droplet = (PetscInt)gcnt[kNDrop];
  s.contact = (PetscInt)gcnt[kNContact];
  s.below_wall = (PetscInt)gcnt[kNBelow];
  s.z_min = gzmin;
  RigidBodyMotion(S, ref_, mu_, zw, &s);
  ContactMeasures(S, ref_.D0, dx, dz, &s);
  FindImpact(S, gcnt[kNTrig]);
  // slip L: from the impact point to the contact centroid, in the plane of the wall
  if (impact_index_ < 0)
    s.slip = 0;
  else
    s.slip = s.V_c > 0
                 ? std::hypot(s.contact_xy[0] - impact_xy_[0], s.contact_xy[1] - impact_xy_[1])
                 : NAN;

  {  // Method 1 about the impact point (before it is known: about the contact centroid)
    const Real cx =
        impact_index_ >= 0 ? impact_xy_[0] : (s.V_c > 0 ? s.contact_xy[0] : ref_.impact_point[0]);
    const Real cy =
        impact_index_ >= 0 ? impact_xy_[1] : (s.V_c > 0 ? s.contact_xy[1] : ref_.impact_point[1]);
    PetscCall(ContactDiameterMethod1(comm_, x, in_layer, cx, cy, sectors_, ref_.D0, &s));
  }
  if (flag) PetscCall(particles.RestoreField(field::kContact, &contact));
  PetscCall(particles.RestoreField(field::kPhase, &phase));
  PetscCall(particles.RestoreField(field::kVolume, &V));
  PetscCall(particles.RestoreField(field::kMass, &m));
  PetscCall(particles.RestoreField(field::kVelocity, &u));
  PetscCall(particles.RestoreField(field::kPosition, &x));
  samples_.push_back(s);
  if (samples_.size() == 1) PetscCall(particles.GlobalSize(&total_particles_));

  PetscCall(WriteDueMaps(particles, t));
  if (monitor_every_ > 0 && (samples_.size() - 1) % monitor_every_ == 0)
    PetscCall(Monitor(particles));
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::Monitor(const Particles &particles) {
  PetscFunctionBeginUser;
  const ImpactSample &s = samples_.back();
  const size_t k = samples_.size() - 1;
  const Real dt = k > 0 ? s.t - samples_[k - 1].t : 0;
  const Real F =
      k > 0 ? -(s.q_N - samples_[k - 1].q_N) / (ref_.U0 * dt / ref_.D0) : 0;  // raw eq. (13)
  PetscInt N;
  PetscCall(particles.GlobalSize(&N));
  char left[64] = "-";
  const double elapsed = MPI_Wtime() - wall_start_;
  if (ref_.t_end > 0 && s.t > wall_start_t_ && elapsed > 0) {
    const double rate =
        elapsed / (double)(s.t - wall_start_t_);  // wall seconds per simulated second
    const double rem = std::max(0.0, (double)(ref_.t_end - s.t)) * rate;
    std::snprintf(left, sizeof left, "%.0f s", rem);
  }
  char F_raw[32] = "-";  // a packing run has no droplet: no momentum, no force
  if (std::isfinite((double)F)) std::snprintf(F_raw, sizeof F_raw, "%.3f", (double)F);
  char ts_imp[32] = "-";
  if (impact_index_ >= 0)
    std::snprintf(ts_imp, sizeof ts_imp, "%.4f",
                  (double)(ref_.U0 * (s.t - samples_[impact_index_].t) / ref_.D0));
  PetscCall(PetscPrintf(comm_,
                        "impact step %d t=%.6e s t*=%.4f t*_imp=%s dt=%.3e s D*=%.4f F_N*raw=%s "
                        "droplet=%d contact=%d particles=%d "
                        "left=%s\n",
                        (int)s.step, (double)s.t, (double)(ref_.U0 * s.t / ref_.D0), ts_imp,
                        (double)dt, (double)s.D_star, F_raw, (int)s.droplet, (int)s.contact, (int)N,
                        left));
  PetscFunctionReturn(0);
}

namespace {
// The (r, z) bins of a pressure map (Figure 4) about the impact point, above the plate.
struct MapBins {
  int nr, nz;
  Real dr, dz, rmax, zmax;  // [m]
};

// The particle sums of p [unit punit] and the particle counts per bin (ir nz + iz) of the
// map's phases, centre the impact point. Collective.
PetscErrorCode BinPressure(MPI_Comm comm, const Particles &particles, const MapBins &b,
                           const std::vector<PetscInt> &phases, const Real centre[2], Real z_wall,
                           Real punit, ExactSums *S, std::vector<long long> *gcnt) {
  PetscFunctionBeginUser;
  const int nr = b.nr, nz = b.nz;
  std::vector<long long> cnt((size_t)nr * nz, 0);
  gcnt->resize((size_t)nr * nz);
  PetscInt n;
  Real *x, *p;
  PetscInt *phase;
  PetscCall(particles.LocalSize(&n));
  PetscCall(particles.GetField(field::kPosition, &x));
  PetscCall(particles.GetField(field::kPressure, &p));
  PetscCall(particles.GetField(field::kPhase, &phase));
  for (PetscInt i = 0; i < n; ++i) {
    if (std::find(phases.begin(), phases.end(), phase[i]) == phases.end()) continue;
    const Real r = std::hypot(x[3 * i] - centre[0], x[3 * i + 1] - centre[1]),
               z = x[3 * i + 2] - z_wall;
    if (r >= b.rmax || z < 0 || z >= b.zmax) continue;
    const int ir = std::min(nr - 1, (int)(r / b.dr)), iz = std::min(nz - 1, (int)(z / b.dz));
    S->Add(ir * nz + iz, p[i], punit);
    ++cnt[(size_t)ir * nz + iz];
  }
  PetscCall(particles.RestoreField(field::kPhase, &phase));
  PetscCall(particles.RestoreField(field::kPressure, &p));
  PetscCall(particles.RestoreField(field::kPosition, &x));
  PetscCall(S->Reduce(comm));
  PetscCallMPI(MPI_Allreduce(cnt.data(), gcnt->data(), nr * nz, MPI_LONG_LONG, MPI_SUM, comm));
  PetscFunctionReturn(0);
}

// Writes the map taken at t* after the impact (t_requested asked for) to path and its units
// beside it (rank 0); false with a message on failure.
bool WriteMapFile(const std::string &path, const MapBins &b, const ExactSums &S,
                  const std::vector<long long> &gcnt, Real punit, Real t_star_impact,
                  Real t_requested, std::string *error) {
  FILE *fp = std::fopen(path.c_str(), "w");
  if (!fp) {
    *error = "cannot write " + path + " (-diag_output_dir)";
    return false;
  }
  // axisymmetric mean: particle average of p over the annulus [r, r + dr) x [z, z + dz)
  // the header of names, the units in the sidecar pressure_rz_NN.csv-metadata.json
  // (core/csv_table.hpp)
  static const std::vector<CsvColumn> columns = {
      {"t_star_impact", "-", "double", "t* after the impact of the sample the map is taken at"},
      {"t_star_requested", "-", "double",
       "the t* after the impact asked for (-diag_axisymmetric_pressure_times)"},
      {"r", "m", "double", "radius of the annulus' centre from the impact point"},
      {"z", "m", "double", "height of the bin's centre above the plate surface z_wall"},
      {"particles", "-", "integer", "particles of the map's phases in the bin"},
      {"p_mean", "Pa", "double",
       "particle mean of the pressure p over the bin (nan: no particle)"}};
  std::fputs(CsvHeader(columns).c_str(), fp);
  const int nr = b.nr, nz = b.nz;
  for (int ir = 0; ir < nr; ++ir)
    for (int iz = 0; iz < nz; ++iz) {
      const long long c = gcnt[(size_t)ir * nz + iz];
      const double pm = c > 0 ? (double)(S.Value(ir * nz + iz, punit) / (Real)c) : NAN;
      std::fprintf(fp, "%.6e,%.6e,%.6e,%.6e,%lld,%.9e\n", (double)t_star_impact,
                   (double)t_requested, (double)((ir + 0.5) * b.dr), (double)((iz + 0.5) * b.dz), c,
                   pm);
    }
  if (std::fclose(fp) != 0) {
    *error = "cannot write " + path + " (-diag_output_dir): " + std::strerror(errno);
    return false;
  }
  return WriteCsvMetadata(
      path, columns,
      "impactsph axisymmetric pressure map: one row per (r, z) bin about the impact point", error);
}
}  // namespace

PetscErrorCode ImpactDiagnostics::PressureMap(const Particles &particles, Real t_star_impact,
                                              int request) {
  PetscFunctionBeginUser;
  MapBins b;
  b.dr = map_dr_ * ref_.dx;
  b.dz = map_dz_ * ref_.dx;
  b.rmax = map_rmax_ * ref_.D0;
  b.zmax = map_zmax_ * ref_.D0;
  b.nr = (int)std::ceil(b.rmax / b.dr - 1e-9);
  b.nz = (int)std::ceil(b.zmax / b.dz - 1e-9);
  const Real punit = ref_.rho * ref_.U0 * ref_.U0;
  std::vector<PetscInt> phases = ref_.pressure_phases;
  if (phases.empty()) phases.push_back(ref_.droplet_phase);
  ExactSums S(b.nr * b.nz);
  std::vector<long long> gcnt;
  PetscCall(BinPressure(comm_, particles, b, phases, impact_xy_, ref_.z_wall, punit, &S, &gcnt));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  char name[64];
  std::snprintf(name, sizeof name, "pressure_rz_%02d.csv", request);
  const std::string path = OutputPath(name);
  std::string error;
  int ok = 1;
  if (rank == 0)
    ok = MakeOutputDir(&error) &&
         WriteMapFile(path, b, S, gcnt, punit, t_star_impact, map_times_[request], &error);
  PetscCall(RootCheck(ok, error));
  PetscCall(PetscPrintf(comm_, "impact: wrote %s (t* after impact %.4f)\n", path.c_str(),
                        (double)t_star_impact));
  PetscFunctionReturn(0);
}

}  // namespace impactsph
