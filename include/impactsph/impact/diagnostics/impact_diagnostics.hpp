// SPDX-License-Identifier: BSD-2-Clause
// Impact diagnostics of Sections 3.2 and 4.1-4.4: time of impact, spread factor D* (eq. 11,
// Methods 1 and 2), momentum q* (14-15), force F* (13, 16), contact pressure p* (17), slip L*
// (19), a roll-over indicator, the axisymmetric pressure field (Figure 4) and the
// characteristic values of Section 4.2. Sampled on the droplet phase after every step; the
// derivatives and characteristic values are computed at Finish() over the stored series.
// The plate surface is z = z_wall with normal +z (3D only).
//
// Use (the case):
//   PetscCall(sim.Begin(comm, RegisterImpactFields));   // optional per-particle "contact"
//   ... place particles ...  PetscCall(sim.Prepare(t_end, U0));
//   ImpactReference ref; ref.D0 = ...;  ImpactDiagnostics diag(ref);
//   PetscCall(diag.SetFromOptions(comm));
//   PetscCall(diag.Attach(sim.integrator));   // samples now (t0) and after every step
//   PetscCall(sim.integrator.Solve());
//   PetscCall(diag.Finish());                 // CSV, summary.json, printed summary
//
// Parallel: per-particle contributions are summed as fixed-point integers (ExactSums),
// counts as integers, R_i and z_min with MPI_MAX/MIN: every sampled value is bitwise the same
// on any number of ranks.
#pragma once
#include <string>
#include <vector>

#include "impactsph/core/types.hpp"
#include "impactsph/diagnostics/time_series.hpp"
#include "impactsph/particles/particles.hpp"

namespace impactsph {

class ExactSums;
class Integrator;
struct StateSection;

namespace field {
constexpr const char *kContact =
    "contact";  // 1 for droplet particles in the contact layer (PetscInt)
}

// Registers the per-particle field "contact" (before Particles::FinalizeFields). Optional:
// ImpactDiagnostics fills it when present.
PetscErrorCode RegisterImpactFields(Particles &particles);

struct ImpactReference {
  Real D0 = 0;                    // droplet diameter before impact [m]
  Real U0 = 0;                    // impact speed |u_0| [m/s]
  Real theta_deg = 0;             // impact angle theta_i from the wall normal [deg], in [0, 90)
  Real tangent[2] = {1, 0};       // in-plane unit direction of the tangential velocity [-]
  Real dx = 0;                    // initial particle spacing [m]
  Real z_wall = 0;                // plate surface [m] (normal +z)
  bool has_impact_point = false;  // else the centroid of the first particles within 0.75 dx
  Real impact_point[2] = {0, 0};  // (x, y) [m]
  PetscInt droplet_phase = -1;    // material index of the droplet
  Real rho = 0, mu = 0,
       sigma = 0;                // liquid density [kg/m^3], viscosity [Pa s], surface tension [N/m]
  Real rho_gas = 0, mu_gas = 0;  // gas density [kg/m^3], viscosity [Pa s] (summary only)
  Real t_end = 0;                // planned end of the run [s], for the time-left estimate (0: none)
  std::vector<PetscInt>
      pressure_phases;  // phases averaged in the (r, z) pressure map (empty: droplet)
  std::string label;    // free text for summary.json (shape, orientation)
  Real UN0() const;     // U0 cos(theta_i) [m/s]
  Real UT0() const;     // U0 sin(theta_i) [m/s]
};

// One sample, as measured (all ranks hold the same values).
struct ImpactSample {
  PetscInt step = -1;
  Real t = 0;                // [s]
  PetscInt droplet = 0;      // droplet particles [-]
  Real mass = 0;             // droplet mass [kg]
  Real x_cm[3] = {0, 0, 0};  // centre of mass [m]
  Real u_cm[3] = {0, 0, 0};  // mass-weighted mean velocity [m/s]
  Real q_N = 0, q_T = 0;     // eq. (15): <u>.(-n) / U_N0, <u>.t / U_T0 (NaN when theta_i = 0) [-]
  Real z_min = 0;            // lowest droplet particle above the wall, z - z_wall [m]
  PetscInt contact = 0;      // droplet particles with z_wall <= z < z_wall + dz
  PetscInt below_wall = 0;   // droplet particles with z < z_wall
  Real V_c = 0, S_c = 0;     // contact volume [m^3], S_c = V_c / dz [m^2] (Method 2)
  Real D_star = 0;           // eq. (11) with S_c of Method 2 [-]
  Real D_star_m1 = 0;        // Method 1: 2 <R_i> / D0 over the filled sectors [-]
  // Method 3 (not in the paper): the contact layer of Method 2 with its box indicator in z
  // replaced by the hat w(s) = 1 - |s - 1|, s = (z - z_wall) / dz in [0, 2]: V_c3 = sum V w.
  // The hats of lattice layers dz apart sum to 1 (a resting column gives its cross-section
  // exactly, as Method 2), and a particle's weight goes to 0 at the wall and at 2 dz, so S_c3
  // changes continuously as particles move: no staircase in whole particles. S_c3 is the
  // cross-section dz above the wall, interpolated linearly between the particle layers on
  // either side (a single layer at dz/2 counts half).
  Real V_c3 = 0, S_c3 = 0;  // [m^3], S_c3 = V_c3 / dz [m^2]
  Real D_star3 = 0;         // eq. (11) with S_c3 [-]
  // Method 4 (not in the paper): the cross-section at the wall plane itself, extrapolated
  // linearly from the hat-weighted sections dz and 2 dz above it: S_c4 = 2 S_c3 - S(2 dz),
  // S(2 dz) = V_c4 / dz with V_c4 = sum V w(s - 1) (the hat on [1, 3]); clipped at 0. Where the
  // cross-section varies smoothly with height (the truncated sphere: exactly quadratic) the
  // extrapolation removes Method 3's O(dz) offset of the measuring height.
  Real V_c4 = 0, S_c4 = 0;          // [m^3], [m^2]
  Real D_star4 = 0;                 // eq. (11) with S_c4 [-]
  PetscInt sectors = 0;             // filled sectors of Method 1
  Real contact_xy[2] = {NAN, NAN};  // volume centroid of the contact layer [m]
  Real slip = 0;                    // L: in-plane distance impact point -> contact centroid [m]
  Real omega_roll = 0;              // angular velocity about the centre of mass along n x t [rad/s]
};

// Series derived at Finish(), one entry per sample.
struct ImpactSeries {
  std::vector<Real> t_star, t_N_star;                // eq. (12) from t = 0 [-]
  std::vector<Real> t_star_impact, t_N_star_impact;  // eq. (12) from the time of impact [-]
  std::vector<Real> F_N_raw, F_T_raw, F_N, F_T;      // eq. (13)/(16), raw and smoothed [-]
  std::vector<Real> p_N_raw, p_T_raw, p_N, p_T;      // eq. (17), p_T* = tau* [-]
  std::vector<Real> p_N3;                            // eq. (17) with S_c3 of Method 3 [-]
  std::vector<Real> p_N4;                            // eq. (17) with S_c4 of Method 4 [-]
  // eq. (17) over a contact area of at least a fixed physical disc: F_N* D0^2 / max(S_c4, pi D_f^2
  // / 4)
  // (-diag_pressure_area_diameter D_f / D0). Its maximum stays finite as dx -> 0 where p_N*'s
  // grows without bound (the contact area of the first particles goes to zero with dx) [-]
  std::vector<Real> p_Nf;
  std::vector<Real> L_star;      // eq. (19) [-]
  std::vector<Real> roll_angle;  // int omega_roll dt [deg]
};

// The characteristic values of a contact measure beside the paper's (Methods 3 and 4): its
// final D*, T_95% of D* and eq. (17) with its contact area.
struct ContactMeasureSummary {
  Real D_star_end = NAN;
  bool T95_found = false;
  Real T95_D = NAN;
  PulseValues p_N;
};

// Characteristic values (Section 4.2; times in t* from the impact).
struct ImpactSummary {
  bool impacted = false;
  Real t_impact = NAN;                // [s]
  Real impact_point[2] = {NAN, NAN};  // [m]
  Real D_star_end = NAN, D_star_m1_end = NAN;
  bool T95_found = false;
  Real T95_D = NAN;
  PulseValues F_N, p_N, tau;     // peak, T_max, T_5%, mean
  ContactMeasureSummary m3, m4;  // Methods 3 and 4
  PulseValues p_Nf;              // the fixed-area pressure (ImpactSeries::p_Nf)
  Real L_star_end = NAN, slip_end_over_D0 = NAN;
  Real roll_angle_end = 0;  // [deg]
  int tips = 0;             // dips of D* deeper than -diag_tip_prominence
  Real q_N_start = NAN, q_N_end = NAN;
  Real impulse_N = NAN,
       impulse_N_raw = NAN;  // int F_N* dt* over the record (trapezoid / exact raw rule)
  Real q_T_start = NAN, q_T_end = NAN, impulse_T = NAN;
};

// One result of the run printed as "<name> <value> <unit>" and recorded in summary.json
// ("run" block, with its unit): steps, mass balance, gas density drift, fluxes, wall time. A
// value that is not defined in the run (not finite) is printed "<name> - <unit> (not measured:
// <why>)" and written null, with "not measured: <why>" in "run_notes".
struct RunResult {
  std::string name;
  Real value;
  std::string unit;
  std::string note;  // empty, or why the value is not measured
};

class ImpactDiagnostics {
 public:
  explicit ImpactDiagnostics(const ImpactReference &ref) : ref_(ref) {}
  ImpactDiagnostics(const ImpactDiagnostics &) = delete;
  ImpactDiagnostics &operator=(const ImpactDiagnostics &) = delete;

  // Checks the reference and reads the -diag_ options. Collective.
  PetscErrorCode SetFromOptions(MPI_Comm comm);
  // Measures the droplet now; fills the "contact" field when registered; writes a requested
  // (r, z) pressure map; prints a progress line every -diag_monitor samples. Collective.
  PetscErrorCode Sample(const Particles &particles, Real t, PetscInt step = -1);
  // Sample() at the integrator's current state and after every step (post-step hook);
  // registers the checkpoint section "impact_diagnostics" (every sample so far). On a
  // restart pass the section read from the checkpoint (ReadCheckpointState): the history
  // is restored instead of sampling now. Collective.
  PetscErrorCode Attach(Integrator &integrator, const StateSection *restored = nullptr);
  PetscErrorCode Save(StateSection *section) const;
  PetscErrorCode Load(const StateSection &section);
  // Derivatives, characteristic values; writes <dir>/<csv>, <dir>/summary.json; prints. Collective.
  PetscErrorCode Finish();
  // After Finish: rewrites summary.json with the run's results (block "run", each with its
  // unit) next to the diagnostics. Nothing under -help. Collective.
  PetscErrorCode WriteRunResults(const std::vector<RunResult> &results);
  // summary.json's "status" (default "complete"; a run that stopped early says why, and its
  // impact.csv and characteristic values cover the steps up to the stop).
  void SetStatus(const std::string &status) { status_ = status; }
  // A run that did not reach its end (final = false): summary.json says "final": false and
  // holds "characteristic_so_far" instead of "characteristic", without the values that need
  // the end (*_end, T_95%, T_5%, the pulse means: null); the printed summary says so.
  void SetFinal(bool final) { final_ = final; }
  // impact.csv and summary.json of the samples so far (status "running: ...", not final),
  // each written whole to a temporary file and renamed, so that a crash, a full disk or a
  // signal leaves the last complete pair: at every checkpoint, every -diag_flush_every
  // samples and on restart (which cuts the file back to the checkpoint's step). Collective.
  PetscErrorCode WritePartial(PetscInt step, Real t);
  // The settings that define the columns and the values (-diag_impact_distance,
  // -diag_contact_layer, -diag_sectors, -diag_pressure_min_contact), for the checkpoint
  // section "impact_diagnostics_settings"; CheckSettings refuses a restart that changes one.
  PetscErrorCode SaveSettings(StateSection *section) const;
  PetscErrorCode CheckSettings(const StateSection &section, const char *file) const;
  // Prints "<name> <value printed with fmt> <rest>" (rest: the unit and any comment) and
  // records the result with its unit for WriteRunResults. A value that is not finite is not
  // defined in this run: printed "<name> - <rest> (not measured: <why>)" (never nan or inf)
  // and recorded with that note. Collective.
  PetscErrorCode Report(std::vector<RunResult> *results, const char *name, const char *fmt,
                        double value, const char *rest, const char *unit,
                        const char *why = nullptr);

  const ImpactReference &Reference() const { return ref_; }
  const std::vector<ImpactSample> &Samples() const { return samples_; }
  const ImpactSeries &Series() const { return series_; }
  const ImpactSummary &Summary() const { return summary_; }
  bool Impacted() const { return impact_index_ >= 0; }
  std::string OutputPath(const std::string &name) const;

 private:
  struct ArrayOptions;  // impact_diagnostics.cpp
  // SetFromOptions' option groups (inside its PetscOptionsBegin/End) and checks, in its order
  PetscErrorCode ReadSeriesOptions(PetscOptionItems *PetscOptionsObject, ArrayOptions *a);
  PetscErrorCode ReadPressureMapOptions(PetscOptionItems *PetscOptionsObject, ArrayOptions *a);
  PetscErrorCode TakeOutputOptions(const ArrayOptions &a);
  PetscErrorCode CheckOptionRanges(const ArrayOptions &a) const;
  void FindImpact(const ExactSums &sums, long long n_trig);
  PetscErrorCode WriteDueMaps(const Particles &particles, Real t);
  PetscErrorCode PressureMap(const Particles &particles, Real t_star_impact, int request);
  PetscErrorCode Monitor(const Particles &particles);
  PetscErrorCode Derive();
  PetscErrorCode WriteFiles();  // CSV and JSON from the derived series (rank 0), collective check
  // rank 0 only: false with a message on failure; RootCheck makes it a collective error
  bool MakeOutputDir(std::string *error) const;
  bool WriteCSV(std::string *error) const;
  bool WriteJSON(const std::string &options, const std::vector<RunResult> &results,
                 std::string *error) const;
  PetscErrorCode RootCheck(int ok, const std::string &error) const;
  PetscErrorCode Print() const;

  ImpactReference ref_;
  MPI_Comm comm_ = MPI_COMM_NULL;
  // options
  std::string output_dir_ = ".", csv_name_ = "impact.csv";
  PetscInt monitor_every_ = 0, sectors_ = 360, min_contact_ = 4;
  Real smooth_window_ = 0.02;     // half-width W in t* [-]
  Real impact_distance_ = 0.75;   // [dx], Section 3.2
  Real contact_layer_ = 1.0;      // dz [dx]
  Real tip_prominence_ = 0.15;    // [-] (D*): above the particle-count noise of D* at D0/dx ~ 6-10
  Real area_diameter_ = 0.5;      // D_f of the fixed-area pressure p_Nf* [D0]
  std::string options_;           // PetscOptionsGetAll at SetFromOptions
  int ranks_ = 1;                 // MPI ranks of the run
  std::vector<Real> map_times_;   // t* from the impact
  Real map_dr_ = 1, map_dz_ = 1;  // [dx]
  Real map_rmax_ = 1, map_zmax_ = 1.5;  // [D0]
  size_t next_map_ = 0;
  // state
  std::vector<ImpactSample> samples_;
  long impact_index_ = -1;
  Real impact_xy_[2] = {0, 0};
  PetscInt total_particles_ = 0;
  double wall_start_ = 0;  // wall clock at the first sample of this process [s]
  Real wall_start_t_ = 0;  // simulated time then [s]
  ImpactSeries series_;
  ImpactSummary summary_;
  bool finished_ = false;
  std::string status_ = "complete";  // summary.json "status"
  bool final_ = true;                // the run reached its end
  PetscInt flush_every_ = 100;       // -diag_flush_every [samples]
};

}  // namespace impactsph
