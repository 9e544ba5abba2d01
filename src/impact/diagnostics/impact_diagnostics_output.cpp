// SPDX-License-Identifier: BSD-2-Clause
// Post-processing and output of the impact diagnostics: eqs. (12), (13)/(16), (17), (19),
// the characteristic values of Section 4.2, the CSV time series and summary.json.
// Every rank holds the same samples, so the derived values are computed redundantly
// (identically) on every rank; rank 0 writes the files.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "impactsph/core/csv_table.hpp"
#include "impactsph/core/version.hpp"
#include "impactsph/impact/diagnostics/impact_diagnostics.hpp"
#include "impactsph/io/paths.hpp"

namespace impactsph {

namespace {

// Table 4: phi* = a (u/U0)^b (D/D0)^c (mu/mu0)^d (rho/rho0)^e with U0 = 241 m/s,
// D0 = 24.7 um, mu0 = 11 Pa s, rho0 = 2665 kg/m^3 (normal impact of a sphere).
struct Correlation {
  const char *name;
  Real a, b, c, d, e;
};
const Correlation kTable4[] = {
    {"D_star_end", 0.807, 0.238, 0.072, -0.205, 0.160},
    {"T95_D", 0.319, 0.407, 0.094, -0.366, 0.240},
    {"F_N_mean", 1.865, -0.184, 1.263, 0.848, -0.822},
    {"F_N_max", 3.745, -0.379, 0.022, 0.278, -0.596},
    {"T_max_F_N", 0.139, 0.416, -0.195, -0.167, 0.468},
    {"T_5_F_N", 0.520, 0.169, -1.284, -0.864, 0.691},
    {"p_N_mean", 5.629, -0.594, 0.068, 0.560, -1.224},
    {"p_N_max", 12.833, -0.715, 0.137, 0.416, -1.098},
    {"T_max_p_N", 0.056, -0.211, -0.716, 0.052, -0.018},
    {"T_5_p_N", 0.447, 0.225, -0.027, -0.254, 0.486},
};

// JSON number: finite values as %.10g, others as null.
std::string Num(Real v) {
  if (!std::isfinite(v)) return "null";
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", (double)v);
  return b;
}

std::string Quote(const std::string &s) { return CsvJsonString(s); }  // a JSON string

// "%.9e", or "nan" (read by numpy and pandas).
void Put(FILE *fp, Real v, bool last = false) {
  if (std::isfinite(v))
    std::fprintf(fp, "%.9e", (double)v);
  else
    std::fprintf(fp, "nan");
  std::fputc(last ? '\n' : ',', fp);
}

void PulseJSON(FILE *fp, const char *name, const PulseValues &v, bool last) {
  std::fprintf(fp, "    %s: {\"max\": %s, \"T_max\": %s, \"T_5\": %s, \"mean\": %s}%s\n",
               Quote(name).c_str(), Num(v.found ? v.peak : NAN).c_str(),
               Num(v.found ? v.t_peak : NAN).c_str(), Num(v.decayed ? v.t_5 : NAN).c_str(),
               Num(v.decayed ? v.mean : NAN).c_str(), last ? "" : ",");
}

// eq. (17) with a contact area S [m^2] of Method 3 or 4: counted from min_contact dx^2 on
// (false for NaN, a sample from before Method 4).
Real ContactPressure(Real S, Real F, Real D0, Real min_area) {
  return S >= min_area ? D0 * D0 / S * F : 0;
}

// D*_end, T_95% and the pulse of eq. (17) of a contact measure: D(sample) its D*, p its pressures.
template <typename DStar>
ContactMeasureSummary SummariseContact(const std::vector<ImpactSample> &samples,
                                       const std::vector<Real> &t_star_impact, DStar D,
                                       const std::vector<Real> &p) {
  ContactMeasureSummary m;
  std::vector<Real> d(samples.size());
  for (size_t k = 0; k < samples.size(); ++k) d[k] = D(samples[k]);
  m.D_star_end = d.back();
  m.T95_found = TimeToFractionOfFinal(t_star_impact, d, 0, 0.95, &m.T95_D);
  m.p_N = AnalysePulse(t_star_impact, p, 0);
  return m;
}

// "D_star<k>_end", "T95_D<k>" and the pulse "p_N<k>" of summary.json.
void ContactJSON(FILE *fp, int method, const ContactMeasureSummary &m) {
  std::fprintf(fp, "    \"D_star%d_end\": %s, \"T95_D%d\": %s,\n", method,
               Num(m.D_star_end).c_str(), method, Num(m.T95_found ? m.T95_D : NAN).c_str());
  PulseJSON(fp, ("p_N" + std::to_string(method)).c_str(), m.p_N, false);
}

// The columns of impact.csv in the order of WriteCSV's values: the header row and the sidecar
// impact.csv-metadata.json (core/csv_table.hpp). The descriptions are those of the column
// dictionary in docs/user-guide.md (tests/docs compares the two).
const std::vector<CsvColumn> &ImpactColumns() {
  static const std::vector<CsvColumn> columns = {
      {"step", "-", "integer", "time step number of the sample"},
      {"t", "s", "double", "simulated time from the start"},
      {"t_star", "-", "double", "t* = U0 t / D0 from t = 0, eq. (12)"},
      {"t_N_star", "-", "double", "t_N* = U_N0 t / D0 from t = 0, eq. (12)"},
      {"t_star_impact", "-", "double",
       "t* from the time of impact (-diag_impact_distance), eq. (12)"},
      {"t_N_star_impact", "-", "double", "t_N* from the time of impact, eq. (12)"},
      {"droplet_particles", "-", "integer", "particles of the droplet phase"},
      {"contact_particles", "-", "integer",
       "droplet particles in the contact layer z_wall <= z < z_wall + dz (Method 2)"},
      {"below_wall_particles", "-", "integer", "droplet particles below the plate surface z_wall"},
      {"z_min", "m", "double", "lowest droplet particle position"},
      {"V_c", "m^3", "double",
       "volume of the droplet particles in the contact layer (Method 2), eq. (11)"},
      {"S_c", "m^2", "double", "contact area S_c = V_c / dz (Method 2), eq. (11)"},
      {"D_star", "-", "double", "spreading factor D* from S_c, Method 2, eq. (11)"},
      {"D_star_m1", "-", "double",
       "spreading factor D* = 2 <R_i> / D0 over sectors, Method 1 (normal impacts), eq. (11)"},
      {"sectors_filled", "-", "integer",
       "sectors of Method 1 holding a droplet particle (of -diag_sectors)"},
      {"q_N_star", "-", "double",
       "normal momentum q_N* = <u>.(-n) / U_N0, mass-weighted, eqs. (14)-(15)"},
      {"q_T_star", "-", "double",
       "tangential momentum q_T* = <u>.t / U_T0 (nan for a normal impact), eqs. (14)-(15)"},
      {"F_N_star_raw", "-", "double",
       "normal force on the plate F_N* = -dq_N*/dt*, backward difference, eqs. (13), (16)"},
      {"F_N_star", "-", "double", "normal force F_N*, smoothed derivative, eqs. (13), (16)"},
      {"F_T_star_raw", "-", "double",
       "tangential force F_T* = -dq_T*/dt*, backward difference, eqs. (13), (16)"},
      {"F_T_star", "-", "double", "tangential force F_T*, smoothed, eqs. (13), (16)"},
      {"p_N_star_raw", "-", "double",
       "normal pressure p_N* = F_N* D0^2 / S_c from the raw force (0 below "
       "-diag_pressure_min_contact particles), eq. (17)"},
      {"p_N_star", "-", "double", "normal pressure p_N* from the smoothed force, eq. (17)"},
      {"p_T_star_raw", "-", "double", "tangential stress p_T* = tau* from the raw force, eq. (17)"},
      {"tau_star", "-", "double", "shear stress tau* = p_T* from the smoothed force, eq. (17)"},
      {"slip", "m", "double",
       "in-plane distance L from the impact point to the contact-layer centroid, eq. (19)"},
      {"L_star", "-", "double", "slip L* = L/D0 cot(theta_i) (nan for theta_i = 0), eq. (19)"},
      {"x_cm", "m", "double", "droplet centre of mass, x"},
      {"y_cm", "m", "double", "droplet centre of mass, y"},
      {"z_cm", "m", "double", "droplet centre of mass, z"},
      {"u_cm_x", "m/s", "double", "droplet centre-of-mass velocity, x"},
      {"u_cm_y", "m/s", "double", "droplet centre-of-mass velocity, y"},
      {"u_cm_z", "m/s", "double", "droplet centre-of-mass velocity, z"},
      {"contact_x", "m", "double",
       "contact-layer centroid in the plate plane (nan before the first contact), x"},
      {"contact_y", "m", "double",
       "contact-layer centroid in the plate plane (nan before the first contact), y"},
      {"omega_roll", "rad/s", "double",
       "angular velocity about the centre of mass along n x t (I^-1 H)"},
      {"roll_angle", "deg", "double",
       "time integral of omega_roll (90 deg per roll-over of a cube face)"},
      {"V_c3", "m^3", "double",
       "Method 3: hat-weighted volume sum V w of the droplet near the plate"},
      {"S_c3", "m^2", "double", "Method 3: cross-section dz above the wall, sum V w / dz"},
      {"D_star3", "-", "double", "Method 3: spreading factor from S_c3, eq. (11)"},
      {"p_N3_star", "-", "double", "Method 3: p_N3* = F_N* D0^2 / S_c3, eq. (17)"},
      {"V_c4", "m^3", "double", "Method 4: hat-weighted volume of the 2 dz layer"},
      {"S_c4", "m^2", "double",
       "Method 4: cross-section on the wall plane, max(0, 2 S_c3 - S(2 dz))"},
      {"D_star4", "-", "double", "Method 4: spreading factor from S_c4, eq. (11)"},
      {"p_N4_star", "-", "double", "Method 4: p_N4* = F_N* D0^2 / S_c4, eq. (17)"},
      {"p_Nf_star", "-", "double",
       "fixed-area pressure: F_N* D0^2 / max(S_c4, pi D_f^2/4), D_f from "
       "-diag_pressure_area_diameter, eq. (17)"}};
  return columns;
}

// summary.json's "units": the unit of every dimensional entry ("-": dimensionless; "t*": U0 t /
// D0 from the impact).
void UnitsJSON(FILE *fp) {
  std::fprintf(
      fp,
      "  \"units\": {\"inputs.D0\": \"m\", \"inputs.U0\": \"m/s\", \"inputs.theta_i\": \"deg\", "
      "\"inputs.U_N0\": \"m/s\", "
      "\"inputs.U_T0\": \"m/s\", \"inputs.tangent\": \"-\", \"inputs.rho\": \"kg/m^3\", "
      "\"inputs.mu\": \"Pa s\", "
      "\"inputs.sigma\": \"N/m\", \"inputs.rho_gas\": \"kg/m^3\", \"inputs.mu_gas\": \"Pa s\", "
      "\"inputs.dx\": \"m\", "
      "\"inputs.D0_over_dx\": \"-\", \"inputs.z_wall\": \"m\", \"inputs.droplet_particles\": "
      "\"-\", "
      "\"inputs.total_particles\": \"-\", \"inputs.Re\": \"-\", \"inputs.We\": \"-\", "
      "\"inputs.Oh\": \"-\", "
      "\"settings.smooth_window_t_star\": \"t*\", \"settings.impact_distance_dx\": \"dx\", "
      "\"settings.contact_layer_dx\": \"dx\", \"settings.sectors\": \"-\", "
      "\"settings.pressure_min_contact\": \"-\", \"settings.pressure_area_diameter_D0\": \"D0\", "
      "\"settings.tip_prominence\": \"-\", \"samples\": \"-\", \"t_last\": \"s\", "
      "\"characteristic.t_impact\": \"s\", "
      "\"characteristic.impact_point\": \"m\", \"characteristic.D_star_end\": \"-\", "
      "\"characteristic.D_star_m1_end\": \"-\", "
      "\"characteristic.T95_D\": \"t*\", \"characteristic.D_star3_end\": \"-\", "
      "\"characteristic.T95_D3\": \"t*\", "
      "\"characteristic.D_star4_end\": \"-\", \"characteristic.T95_D4\": \"t*\", "
      "\"characteristic.*.max\": \"-\", \"characteristic.*.T_max\": \"t*\", "
      "\"characteristic.*.T_5\": \"t*\", \"characteristic.*.mean\": \"-\", "
      "\"characteristic.L_star_end\": \"-\", "
      "\"characteristic.slip_end_over_D0\": \"-\", \"characteristic.roll_angle_end_deg\": \"deg\", "
      "\"characteristic.tips\": \"-\", "
      "\"characteristic.q_*\": \"-\", \"characteristic.impulse_*\": \"-\", "
      "\"table4_correlation.T_*\": \"t*\", "
      "\"table4_correlation.*\": \"-\", \"run.*\": \"see run_units\"},\n");
}

// summary.json's "inputs": the case's reference values and its numbers Re, We, Oh.
void InputsJSON(FILE *fp, const ImpactReference &r, int droplet_particles, int total_particles) {
  const Real Re = r.rho * r.U0 * r.D0 / r.mu, We = r.rho * r.U0 * r.U0 * r.D0 / r.sigma;
  const Real Oh = r.mu / std::sqrt(r.rho * r.sigma * r.D0);
  std::fprintf(fp, "  \"inputs\": {\n");
  std::fprintf(fp, "    \"label\": %s,\n", Quote(r.label).c_str());
  std::fprintf(fp, "    \"D0\": %s, \"D0_unit\": \"m\",\n", Num(r.D0).c_str());
  std::fprintf(fp, "    \"U0\": %s, \"U0_unit\": \"m/s\",\n", Num(r.U0).c_str());
  std::fprintf(fp, "    \"theta_i\": %s, \"theta_i_unit\": \"deg\",\n", Num(r.theta_deg).c_str());
  std::fprintf(fp, "    \"U_N0\": %s, \"U_T0\": %s,\n", Num(r.UN0()).c_str(), Num(r.UT0()).c_str());
  std::fprintf(fp, "    \"tangent\": [%s, %s],\n", Num(r.tangent[0]).c_str(),
               Num(r.tangent[1]).c_str());
  std::fprintf(fp, "    \"rho\": %s, \"mu\": %s, \"sigma\": %s, \"rho_gas\": %s, \"mu_gas\": %s,\n",
               Num(r.rho).c_str(), Num(r.mu).c_str(), Num(r.sigma).c_str(), Num(r.rho_gas).c_str(),
               Num(r.mu_gas).c_str());
  std::fprintf(fp, "    \"dx\": %s, \"D0_over_dx\": %s, \"z_wall\": %s,\n", Num(r.dx).c_str(),
               Num(r.D0 / r.dx).c_str(), Num(r.z_wall).c_str());
  std::fprintf(fp, "    \"droplet_particles\": %d, \"total_particles\": %d,\n", droplet_particles,
               total_particles);
  std::fprintf(fp, "    \"Re\": %s, \"We\": %s, \"Oh\": %s\n  },\n", Num(Re).c_str(),
               Num(We).c_str(), Num(Oh).c_str());
}

// summary.json's characteristic values (Section 4.2); a run that stopped early has them under
// another key, so that no reader takes them for results.
void CharacteristicJSON(FILE *fp, const ImpactSummary &R, bool final) {
  std::fprintf(fp, "  \"%s\": {\n    \"times_from\": \"impact, t* = U0 (t - t_impact) / D0\",\n",
               final ? "characteristic" : "characteristic_so_far");
  std::fprintf(fp, "    \"impacted\": %s, \"t_impact\": %s, \"impact_point\": [%s, %s],\n",
               R.impacted ? "true" : "false", Num(R.t_impact).c_str(),
               Num(R.impact_point[0]).c_str(), Num(R.impact_point[1]).c_str());
  std::fprintf(fp, "    \"D_star_end\": %s, \"D_star_m1_end\": %s, \"T95_D\": %s,\n",
               Num(R.D_star_end).c_str(), Num(R.D_star_m1_end).c_str(),
               Num(R.T95_found ? R.T95_D : NAN).c_str());
  PulseJSON(fp, "F_N", R.F_N, false);
  PulseJSON(fp, "p_N", R.p_N, false);
  PulseJSON(fp, "tau", R.tau, false);
  ContactJSON(fp, 3, R.m3);
  ContactJSON(fp, 4, R.m4);
  PulseJSON(fp, "p_Nf", R.p_Nf, false);
  std::fprintf(fp,
               "    \"L_star_end\": %s, \"slip_end_over_D0\": %s, \"roll_angle_end_deg\": %s, "
               "\"tips\": %d,\n",
               Num(R.L_star_end).c_str(), Num(R.slip_end_over_D0).c_str(),
               Num(R.roll_angle_end).c_str(), R.tips);
  std::fprintf(
      fp, "    \"q_N_start\": %s, \"q_N_end\": %s, \"impulse_N\": %s, \"impulse_N_raw\": %s,\n",
      Num(R.q_N_start).c_str(), Num(R.q_N_end).c_str(), Num(R.impulse_N).c_str(),
      Num(R.impulse_N_raw).c_str());
  std::fprintf(fp, "    \"q_T_start\": %s, \"q_T_end\": %s, \"impulse_T\": %s\n  },\n",
               Num(R.q_T_start).c_str(), Num(R.q_T_end).c_str(), Num(R.impulse_T).c_str());
}

// eq. (18) with Table 4 at this case's parameters (normal impact of a sphere).
void Table4JSON(FILE *fp, const ImpactReference &r) {
  std::fprintf(fp, "  \"table4_correlation\": {\n");
  const size_t nc = sizeof kTable4 / sizeof kTable4[0];
  for (size_t k = 0; k < nc; ++k) {
    const Correlation &c = kTable4[k];
    const Real v = c.a * std::pow(r.UN0() / 241.0, c.b) * std::pow(r.D0 / 24.7e-6, c.c) *
                   std::pow(r.mu / 11.0, c.d) * std::pow(r.rho / 2665.0, c.e);
    std::fprintf(fp, "    %s: %s%s\n", Quote(c.name).c_str(), Num(v).c_str(),
                 k + 1 < nc ? "," : "");
  }
  std::fprintf(fp, "  },\n");
}

// The run's results (also printed), one per line; run_units gives their units, run_notes why a
// null is not measured.
void RunJSON(FILE *fp, const std::vector<RunResult> &results) {
  std::fprintf(fp, "  \"run\": {\n");
  for (size_t k = 0; k < results.size(); ++k)
    std::fprintf(fp, "    %s: %s%s\n", Quote(results[k].name).c_str(),
                 Num(results[k].value).c_str(), k + 1 < results.size() ? "," : "");
  std::fprintf(fp, "  },\n  \"run_units\": {");
  for (size_t k = 0; k < results.size(); ++k)
    std::fprintf(fp, "%s: %s%s", Quote(results[k].name).c_str(), Quote(results[k].unit).c_str(),
                 k + 1 < results.size() ? ", " : "");
  std::fprintf(fp, "},\n  \"run_notes\": {");  // why a null of "run" is not measured
  const char *sep = "";
  for (const RunResult &r : results)
    if (!r.note.empty()) {
      std::fprintf(fp, "%s%s: %s", sep, Quote(r.name).c_str(), Quote(r.note).c_str());
      sep = ", ";
    }
  std::fprintf(fp, "},\n");
}

bool CloseAndRename(FILE *fp, const std::string &tmp, const std::string &path, const char *option,
                    std::string *error) {
  return CloseAndRenameFile(fp, tmp, path, std::string(" (") + option + ")", error);
}

}  // namespace

std::string ImpactDiagnostics::OutputPath(const std::string &name) const {
  return (std::filesystem::path(output_dir_) / name).string();
}

bool ImpactDiagnostics::MakeOutputDir(std::string *error) const {
  std::error_code ec;
  std::filesystem::create_directories(output_dir_, ec);
  if (ec) *error = "cannot create -diag_output_dir " + output_dir_ + ": " + ec.message();
  return !ec;
}

PetscErrorCode ImpactDiagnostics::RootCheck(int ok, const std::string &error) const {
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Bcast(&ok, 1, MPI_INT, 0, comm_));
  char msg[PETSC_MAX_PATH_LEN + 128] = "";
  std::snprintf(msg, sizeof msg, "%s", error.c_str());
  PetscCallMPI(MPI_Bcast(msg, (int)sizeof msg, MPI_CHAR, 0, comm_));
  PetscCheck(ok, comm_, PETSC_ERR_FILE_OPEN, "impact diagnostics: %s", msg);
  PetscFunctionReturn(0);
}

namespace {
// One value of every sample.
std::vector<Real> Column(const std::vector<ImpactSample> &samples, Real ImpactSample::*value) {
  std::vector<Real> v(samples.size());
  for (size_t k = 0; k < samples.size(); ++k) v[k] = samples[k].*value;
  return v;
}

// eq. (12) from t = 0 and from the time of impact t_imp; eq. (19): L* = L / D0 cot(theta_i),
// undefined for a normal impact.
void TimeAxes(const std::vector<ImpactSample> &samples, const ImpactReference &ref, Real t_imp,
              ImpactSeries *S) {
  const Real D0 = ref.D0, U0 = ref.U0, UN0 = ref.UN0(), UT0 = ref.UT0();
  for (const ImpactSample &s : samples) {
    S->t_star.push_back(U0 * s.t / D0);
    S->t_N_star.push_back(UN0 * s.t / D0);
    S->t_star_impact.push_back(U0 * (s.t - t_imp) / D0);
    S->t_N_star_impact.push_back(UN0 * (s.t - t_imp) / D0);
    S->L_star.push_back(UT0 > 0 ? s.slip / D0 * UN0 / UT0 : NAN);
  }
}

std::vector<Real> Negated(std::vector<Real> v) {
  for (Real &x : v) x = 0.0 - x;  // +0 rather than -0 in the CSV
  return v;
}

// eq. (13) with the sign of the force exerted on the plate, F* = -dq*/dt* (16): raw (backward
// differences) and smoothed over the half-width W; F_T* only for an oblique impact.
void Forces(const std::vector<ImpactSample> &samples, Real W, bool oblique, ImpactSeries *S) {
  const std::vector<Real> qN = Column(samples, &ImpactSample::q_N);
  S->F_N_raw = Negated(BackwardDerivative(S->t_star, qN));
  S->F_N = Negated(SmoothedDerivative(S->t_star, qN, W));
  if (oblique) {
    const std::vector<Real> qT = Column(samples, &ImpactSample::q_T);
    S->F_T_raw = Negated(BackwardDerivative(S->t_star, qT));
    S->F_T = Negated(SmoothedDerivative(S->t_star, qT, W));
  } else {
    S->F_T_raw.assign(samples.size(), NAN);
    S->F_T.assign(samples.size(), NAN);
  }
}

// eq. (17): p* = F* D0^2 / S_c, only when the contact layer holds >= min_contact particles;
// with the areas of Methods 3 and 4, and over at least the disc of diameter D_f (p_Nf*).
void Pressures(const std::vector<ImpactSample> &samples, PetscInt min_contact, Real D0, Real dx,
               Real D_f_over_D0, bool oblique, ImpactSeries *S) {
  const Real S_f = 0.25 * M_PI * std::pow(D_f_over_D0 * D0, 2);  // the disc of p_Nf* [m^2]
  for (size_t k = 0; k < samples.size(); ++k) {
    const bool ok = samples[k].contact >= min_contact && samples[k].S_c > 0;
    const Real f = ok ? D0 * D0 / samples[k].S_c : 0;
    S->p_N_raw.push_back(f * S->F_N_raw[k]);
    S->p_N.push_back(f * S->F_N[k]);
    S->p_T_raw.push_back(oblique ? f * S->F_T_raw[k] : NAN);
    S->p_T.push_back(oblique ? f * S->F_T[k] : NAN);
    // Methods 3 and 4: a contact area of at least min_contact particles' worth (min_contact dx^2)
    const Real min_area = min_contact * dx * dx;
    S->p_N3.push_back(ContactPressure(samples[k].S_c3, S->F_N[k], D0, min_area));
    S->p_N4.push_back(ContactPressure(samples[k].S_c4, S->F_N[k], D0, min_area));
    // the fixed-area pressure: Method 4's area, never below the disc of diameter D_f (NaN before
    // Method 4)
    const Real S_c4 = samples[k].S_c4;
    S->p_Nf.push_back(std::isnan(S_c4) ? NAN : D0 * D0 / std::max(S_c4, S_f) * S->F_N[k]);
  }
}

// The roll angle: trapezoid of omega_roll over t [deg].
std::vector<Real> RollAngle(const std::vector<ImpactSample> &samples) {
  std::vector<Real> angle(samples.size(), 0);
  for (size_t k = 1; k < samples.size(); ++k)
    angle[k] = angle[k - 1] + 0.5 * (samples[k].omega_roll + samples[k - 1].omega_roll) *
                                  (samples[k].t - samples[k - 1].t) * 180 / M_PI;
  return angle;
}

// The values of the whole record (at least one sample): q* at its ends, the impulses
// (trapezoid and the raw rule), the roll angle at the end, the tips of D*.
void SummariseRecord(const std::vector<ImpactSample> &samples, const ImpactSeries &S, bool oblique,
                     Real tip_prominence, ImpactSummary *R) {
  R->q_N_start = samples.front().q_N;
  R->q_N_end = samples.back().q_N;
  R->impulse_N = Trapezoid(S.t_star, S.F_N);
  Real raw = 0;  // the raw rule: F_raw_k is the derivative on (t*_{k-1}, t*_k]
  for (size_t k = 1; k < samples.size(); ++k) raw += S.F_N_raw[k] * (S.t_star[k] - S.t_star[k - 1]);
  R->impulse_N_raw = raw;
  if (oblique) {
    R->q_T_start = samples.front().q_T;
    R->q_T_end = samples.back().q_T;
    R->impulse_T = Trapezoid(S.t_star, S.F_T);
  }
  R->roll_angle_end = S.roll_angle.back();
  R->tips = CountDips(Column(samples, &ImpactSample::D_star), tip_prominence);
}

// The characteristic values of Section 4.2 after an impact at t_imp, (x, y) = xy.
void SummariseImpact(const std::vector<ImpactSample> &samples, const ImpactSeries &S, Real t_imp,
                     const Real xy[2], Real D0, bool oblique, ImpactSummary *R) {
  R->t_impact = t_imp;
  R->impact_point[0] = xy[0];
  R->impact_point[1] = xy[1];
  R->D_star_end = samples.back().D_star;
  R->D_star_m1_end = samples.back().D_star_m1;
  R->T95_found = TimeToFractionOfFinal(S.t_star_impact, Column(samples, &ImpactSample::D_star), 0,
                                       0.95, &R->T95_D);
  R->F_N = AnalysePulse(S.t_star_impact, S.F_N, 0);
  R->p_N = AnalysePulse(S.t_star_impact, S.p_N, 0);
  R->m3 = SummariseContact(
      samples, S.t_star_impact, [](const ImpactSample &q) { return q.D_star3; }, S.p_N3);
  R->m4 = SummariseContact(
      samples, S.t_star_impact, [](const ImpactSample &q) { return q.D_star4; }, S.p_N4);
  R->p_Nf = AnalysePulse(S.t_star_impact, S.p_Nf, 0);
  if (oblique) R->tau = AnalysePulse(S.t_star_impact, S.p_T, 0);
  R->slip_end_over_D0 = samples.back().slip / D0;
  R->L_star_end = S.L_star.back();
}

// A run that stopped before its end: no value that needs the end.
void DropEndValues(ImpactSummary *R) {
  R->D_star_end = R->D_star_m1_end = R->L_star_end = R->slip_end_over_D0 = R->q_N_end = R->q_T_end =
      NAN;
  R->T95_found = false;
  R->F_N.decayed = R->p_N.decayed = R->tau.decayed = R->p_Nf.decayed = false;
  for (ContactMeasureSummary *m : {&R->m3, &R->m4}) {
    m->D_star_end = NAN;
    m->T95_found = false;
    m->p_N.decayed = false;
  }
}
}  // namespace

// The derived series in the order in which the later ones use the earlier, then the
// characteristic values.
PetscErrorCode ImpactDiagnostics::Derive() {
  PetscFunctionBeginUser;
  const Real t_imp = impact_index_ >= 0 ? samples_[impact_index_].t : NAN;
  const bool oblique = ref_.UT0() > 0;
  ImpactSeries &S = series_;
  S = ImpactSeries();
  TimeAxes(samples_, ref_, t_imp, &S);
  Forces(samples_, smooth_window_, oblique, &S);
  Pressures(samples_, min_contact_, ref_.D0, ref_.dx, area_diameter_, oblique, &S);
  S.roll_angle = RollAngle(samples_);
  ImpactSummary &R = summary_;
  R = ImpactSummary();
  R.impacted = impact_index_ >= 0;
  if (!samples_.empty()) SummariseRecord(samples_, S, oblique, tip_prominence_, &R);
  if (R.impacted) SummariseImpact(samples_, S, t_imp, impact_xy_, ref_.D0, oblique, &R);
  if (!final_) DropEndValues(&R);
  PetscFunctionReturn(0);
}

bool ImpactDiagnostics::WriteCSV(std::string *error) const {
  const std::string path = OutputPath(csv_name_),
                    tmp = path + ".tmp";  // written whole, then renamed
  FILE *fp = std::fopen(tmp.c_str(), "w");
  if (!fp) {
    *error = "cannot write " + tmp + " (-diag_output_dir, -diag_csv): " + std::strerror(errno);
    return false;
  }
  std::fputs(CsvHeader(ImpactColumns()).c_str(), fp);
  const ImpactSeries &S = series_;
  for (size_t k = 0; k < samples_.size(); ++k) {
    const ImpactSample &s = samples_[k];
    std::fprintf(fp, "%d,", (int)s.step);
    Put(fp, s.t);
    Put(fp, S.t_star[k]);
    Put(fp, S.t_N_star[k]);
    Put(fp, S.t_star_impact[k]);
    Put(fp, S.t_N_star_impact[k]);
    std::fprintf(fp, "%d,%d,%d,", (int)s.droplet, (int)s.contact, (int)s.below_wall);
    Put(fp, s.z_min);
    Put(fp, s.V_c);
    Put(fp, s.S_c);
    Put(fp, s.D_star);
    Put(fp, s.D_star_m1);
    std::fprintf(fp, "%d,", (int)s.sectors);
    Put(fp, s.q_N);
    Put(fp, s.q_T);
    Put(fp, S.F_N_raw[k]);
    Put(fp, S.F_N[k]);
    Put(fp, S.F_T_raw[k]);
    Put(fp, S.F_T[k]);
    Put(fp, S.p_N_raw[k]);
    Put(fp, S.p_N[k]);
    Put(fp, S.p_T_raw[k]);
    Put(fp, S.p_T[k]);
    Put(fp, s.slip);
    Put(fp, S.L_star[k]);
    for (int d = 0; d < 3; ++d) Put(fp, s.x_cm[d]);
    for (int d = 0; d < 3; ++d) Put(fp, s.u_cm[d]);
    Put(fp, s.contact_xy[0]);
    Put(fp, s.contact_xy[1]);
    Put(fp, s.omega_roll);
    Put(fp, S.roll_angle[k]);
    Put(fp, s.V_c3);
    Put(fp, s.S_c3);
    Put(fp, s.D_star3);
    Put(fp, S.p_N3[k]);
    Put(fp, s.V_c4);
    Put(fp, s.S_c4);
    Put(fp, s.D_star4);
    Put(fp, S.p_N4[k]);
    Put(fp, S.p_Nf[k], true);
  }
  // the units beside it, written as it is (whole, then renamed) after it
  return CloseAndRename(fp, tmp, path, "-diag_output_dir, -diag_csv", error) &&
         WriteCsvMetadata(path, ImpactColumns(),
                          "impactsph impact diagnostics: one row per sample (after every step)",
                          error);
}

bool ImpactDiagnostics::WriteJSON(const std::string &options, const std::vector<RunResult> &results,
                                  std::string *error) const {
  const std::string path = OutputPath("summary.json"),
                    tmp = path + ".tmp";  // written whole, then renamed
  FILE *fp = std::fopen(tmp.c_str(), "w");
  if (!fp) {
    *error = "cannot write " + tmp + " (-diag_output_dir): " + std::strerror(errno);
    return false;
  }
  std::fprintf(fp, "{\n  \"code_version\": %s, \"ranks\": %d, \"status\": %s, \"final\": %s,\n",
               Quote(CodeVersion()).c_str(), ranks_, Quote(status_).c_str(),
               final_ ? "true" : "false");
  UnitsJSON(fp);
  InputsJSON(fp, ref_, samples_.empty() ? 0 : (int)samples_.front().droplet, (int)total_particles_);
  std::fprintf(fp,
               "  \"settings\": {\"smooth_window_t_star\": %s, \"impact_distance_dx\": %s, "
               "\"contact_layer_dx\": %s, "
               "\"sectors\": %d, \"pressure_min_contact\": %d, \"pressure_area_diameter_D0\": %s, "
               "\"tip_prominence\": %s},\n",
               Num(smooth_window_).c_str(), Num(impact_distance_).c_str(),
               Num(contact_layer_).c_str(), (int)sectors_, (int)min_contact_,
               Num(area_diameter_).c_str(), Num(tip_prominence_).c_str());
  std::fprintf(fp, "  \"samples\": %d, \"t_last\": %s,\n", (int)samples_.size(),
               Num(samples_.empty() ? NAN : samples_.back().t).c_str());
  CharacteristicJSON(fp, summary_, final_);
  Table4JSON(fp, ref_);
  if (!results.empty()) RunJSON(fp, results);
  std::fprintf(fp, "  \"petsc_options\": %s\n}\n", Quote(options).c_str());
  return CloseAndRename(fp, tmp, path, "-diag_output_dir", error);
}

PetscErrorCode ImpactDiagnostics::Report(std::vector<RunResult> *results, const char *name,
                                         const char *fmt, double value, const char *rest,
                                         const char *unit, const char *why) {
  PetscFunctionBeginUser;
  if (!std::isfinite(value)) {  // not defined in this run: said so, with the reason (summary.json:
                                // null and the note)
    const std::string note =
        std::string("not measured: ") + (why ? why : "not defined in this run");
    PetscCall(PetscPrintf(comm_, "%s - %s (%s)\n", name, rest, note.c_str()));
    results->push_back({name, (Real)NAN, unit, note});
    PetscFunctionReturn(0);
  }
  const std::string format = std::string("%s ") + fmt + " %s\n";
  PetscCall(PetscPrintf(comm_, format.c_str(), name, value, rest));
  results->push_back({name, (Real)value, unit, ""});
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::WriteRunResults(const std::vector<RunResult> &results) {
  PetscFunctionBeginUser;
  PetscCheck(finished_, comm_, PETSC_ERR_ORDER,
             "ImpactDiagnostics::WriteRunResults needs Finish first");
  if (ListingOnly()) PetscFunctionReturn(0);
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  std::string error;
  int ok = 1;
  if (rank == 0) ok = WriteJSON(options_, results, &error);
  PetscCall(RootCheck(ok, error));
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::Print() const {
  PetscFunctionBeginUser;
  const ImpactSummary &R = summary_;
  const ImpactReference &r = ref_;
  auto line = [&](const char *name, Real v, const char *unit) -> PetscErrorCode {
    return PetscPrintf(comm_, "%s %s %s\n", name, std::isfinite(v) ? Num(v).c_str() : "nan", unit);
  };
  PetscCall(PetscPrintf(comm_, "# impact diagnostics (times in t* after the impact; files in %s)\n",
                        output_dir_.c_str()));
  if (!final_)
    PetscCall(PetscPrintf(comm_,
                          "# NOT FINAL: %s; the values below cover the run so far, those that need "
                          "its end (*_end, T95, T_5, "
                          "the means) are nan\n",
                          status_.c_str()));
  PetscCall(line("samples", (Real)samples_.size(), "-"));
  PetscCall(line("Re", r.rho * r.U0 * r.D0 / r.mu, "-"));
  PetscCall(line("We", r.rho * r.U0 * r.U0 * r.D0 / r.sigma, "-"));
  PetscCall(line("Oh", r.mu / std::sqrt(r.rho * r.sigma * r.D0), "-"));
  PetscCall(line("time_of_impact", R.impacted ? R.t_impact : -1, "s"));
  PetscCall(line("D_star_end", R.D_star_end, "-"));
  PetscCall(line("D_star_m1_end", R.D_star_m1_end, "-"));
  PetscCall(line("T95_D_star", R.T95_found ? R.T95_D : NAN, "-"));
  PetscCall(line("F_N_star_max", R.F_N.found ? R.F_N.peak : NAN, "-"));
  PetscCall(line("T_max_F_N", R.F_N.found ? R.F_N.t_peak : NAN, "-"));
  PetscCall(line("T_5_F_N", R.F_N.decayed ? R.F_N.t_5 : NAN, "-"));
  PetscCall(line("F_N_star_mean", R.F_N.decayed ? R.F_N.mean : NAN, "-"));
  PetscCall(line("p_N_star_max", R.p_N.found ? R.p_N.peak : NAN, "-"));
  PetscCall(line("T_max_p_N", R.p_N.found ? R.p_N.t_peak : NAN, "-"));
  PetscCall(line("T_5_p_N", R.p_N.decayed ? R.p_N.t_5 : NAN, "-"));
  PetscCall(line("p_N_star_mean", R.p_N.decayed ? R.p_N.mean : NAN, "-"));
  for (const auto &cm : {std::make_pair(3, &R.m3), std::make_pair(4, &R.m4)}) {
    const int k = cm.first;
    const ContactMeasureSummary &m = *cm.second;
    const std::string unit = "- (Method " + std::to_string(k) + ")", K = std::to_string(k);
    PetscCall(line(("D_star" + K + "_end").c_str(), m.D_star_end, unit.c_str()));
    PetscCall(line(("T95_D_star" + K).c_str(), m.T95_found ? m.T95_D : NAN, unit.c_str()));
    PetscCall(
        line(("p_N" + K + "_star_max").c_str(), m.p_N.found ? m.p_N.peak : NAN, unit.c_str()));
    PetscCall(line(("T_max_p_N" + K).c_str(), m.p_N.found ? m.p_N.t_peak : NAN, unit.c_str()));
    PetscCall(
        line(("p_N" + K + "_star_mean").c_str(), m.p_N.decayed ? m.p_N.mean : NAN, unit.c_str()));
  }
  PetscCall(line("p_Nf_star_max", R.p_Nf.found ? R.p_Nf.peak : NAN,
                 "- (fixed area, -diag_pressure_area_diameter)"));
  PetscCall(line("T_max_p_Nf", R.p_Nf.found ? R.p_Nf.t_peak : NAN, "-"));
  PetscCall(line("T_5_p_Nf", R.p_Nf.decayed ? R.p_Nf.t_5 : NAN, "-"));
  PetscCall(line("p_Nf_star_mean", R.p_Nf.decayed ? R.p_Nf.mean : NAN, "-"));
  PetscCall(line("tau_star_max", R.tau.found ? R.tau.peak : NAN, "-"));
  PetscCall(line("T_max_tau", R.tau.found ? R.tau.t_peak : NAN, "-"));
  PetscCall(line("L_star_end", R.L_star_end, "-"));
  PetscCall(line("slip_end_over_D0", R.slip_end_over_D0, "-"));
  PetscCall(line("roll_angle_end", R.roll_angle_end, "deg"));
  PetscCall(line("tips", (Real)R.tips, "-"));
  PetscCall(line("q_N_star_start", R.q_N_start, "-"));
  PetscCall(line("q_N_star_end", R.q_N_end, "-"));
  PetscCall(line("impulse_F_N_star", R.impulse_N, "-"));
  PetscCall(
      line("wall_time_diag_span", samples_.empty() ? 0 : (Real)(MPI_Wtime() - wall_start_), "s"));
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::Finish() {
  PetscFunctionBeginUser;
  PetscCheck(comm_ != MPI_COMM_NULL, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "ImpactDiagnostics::SetFromOptions must come before Finish");
  PetscCheck(!finished_, comm_, PETSC_ERR_ORDER, "ImpactDiagnostics::Finish called twice");
  PetscCall(Derive());
  PetscCall(WriteFiles());
  PetscCall(Print());
  finished_ = true;
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::WriteFiles() {
  PetscFunctionBeginUser;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  std::string error;
  int ok = 1;
  if (rank == 0 && !ListingOnly())
    ok = MakeOutputDir(&error) && WriteCSV(&error) &&
         WriteJSON(options_, {}, &error);  // -help: nothing
  PetscCall(RootCheck(ok, error));
  PetscFunctionReturn(0);
}

PetscErrorCode ImpactDiagnostics::WritePartial(PetscInt step, Real t) {
  PetscFunctionBeginUser;
  if (finished_ || ListingOnly() || samples_.empty()) PetscFunctionReturn(0);
  const std::string status = status_;
  const bool final = final_;
  char text[160];
  PetscCall(PetscSNPrintf(text, sizeof text,
                          "running: written at step %d, t = %.9e s of t_end = %.9e s", (int)step,
                          (double)t, (double)ref_.t_end));
  status_ = text;
  final_ = false;
  const PetscErrorCode ierr = Derive();
  const PetscErrorCode werr = ierr ? ierr : WriteFiles();
  status_ = status;
  final_ = final;
  PetscCall(werr);
  PetscFunctionReturn(0);
}

}  // namespace impactsph
