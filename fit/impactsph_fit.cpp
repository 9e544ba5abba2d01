// SPDX-License-Identifier: BSD-2-Clause
// impactsph-fit: the fits of a collected study (scripts/study collect).
//   eq18      eq. (18) for the ten characteristic values of Section 4.2 (Table 4, Figure 10)
//   powerlaw  eqs. (20)-(21): q = A theta_i^B per group of an oblique study, with D*_end, L*_end
//   (eq. 19) spread    D* = C (t*)^a over the kinematic phase of each run's impact.csv
//   (Section 3.1) table     per-run D*_end, F_N*,max, p_N*,max and the mean final D* of a group
//   (Section 4.3) convergence  per group of a resolution study: observed order, Richardson value
//   and GCI of
//             every characteristic value (fit/convergence.hpp), beside eq. (18) with Table 4, and
//             with four or more resolutions the least-squares uncertainty of Eca & Hoekstra (2014)
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "convergence.hpp"
#include "fit.hpp"
#include "impactsph/core/csv_table.hpp"
#include "impactsph/model/impact_model.h"

using impactsph::CsvColumn;
using impactsph::fit::FitPowerLaw;
using impactsph::fit::PowerLawFit;
using impactsph::fit::ReadTable;
using impactsph::fit::Table;

namespace {

[[noreturn]] void Die(const std::string &msg) {
  std::fprintf(stderr, "impactsph-fit: error: %s\n", msg.c_str());
  std::exit(2);
}

struct Args {
  std::string mode;
  std::map<std::string, std::vector<std::string>> opt;
  std::string Get(const std::string &k, const std::string &def) const {
    auto it = opt.find(k);
    return it == opt.end() || it->second.empty() ? def : it->second[0];
  }
  static std::string Bound(double v) {  // %g: std::to_string prints 1e-30 as 0.000000
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }
  double Real(const std::string &k, double def, double lo, double hi) const {
    auto it = opt.find(k);
    if (it == opt.end()) return def;
    char *end;
    const double v = std::strtod(it->second.empty() ? "" : it->second[0].c_str(), &end);
    if (it->second.empty() || *end || !(v >= lo && v <= hi))
      Die("-" + k + " must be a number in [" + Bound(lo) + ", " + Bound(hi) + "], got '" +
          (it->second.empty() ? "" : it->second[0]) + "'");
    return v;
  }
};

const char *const kUsage =
    "usage: impactsph-fit eq18|powerlaw|spread|table|convergence -csv COLLECTED.csv -out DIR "
    "[options]\n"
    "  eq18:     -ref_U0 241 -ref_D0 24.7e-6 -ref_mu 11 -ref_rho 2665 -ref_sigma 0.4  normalisers "
    "[SI] (Table 4, Table 3)\n"
    "  powerlaw: (groups of the 'group' column; theta_i from the CSV)\n"
    "  spread:   -series NAME=impact.csv ... -t_min 0.02 -t_max 0.3   t* window after the impact "
    "[-]\n"
    "  table:    -group NAME -paper_mean 0.811   mean D*_end over the runs of that group; "
    "-reference RUN: changes from it\n"
    "  convergence: -assumed_order 1 -order_min 0.5 -order_max 2   order used without an observed "
    "one, bounds [-]\n";

Args Parse(int argc, char **argv) {
  Args a;
  if (argc < 2 || !std::strcmp(argv[1], "-help") || !std::strcmp(argv[1], "--help")) {
    std::fputs(kUsage, stdout);
    std::exit(argc < 2 ? 2 : 0);
  }
  a.mode = argv[1];
  std::string key;
  for (int i = 2; i < argc; ++i) {
    const char *s = argv[i];
    if (s[0] == '-' && (std::isalpha((unsigned char)s[1]) || s[1] == '_')) {
      key = s + 1;
      a.opt[key];
    } else {
      if (key.empty()) Die(std::string("unexpected argument '") + s + "'\n" + kUsage);
      a.opt[key].push_back(s);
    }
  }
  static const std::map<std::string, std::set<std::string>> allowed = {
      {"eq18", {"csv", "out", "ref_U0", "ref_D0", "ref_mu", "ref_rho", "ref_sigma"}},
      {"powerlaw", {"csv", "out"}},
      {"spread", {"csv", "out", "series", "t_min", "t_max"}},
      {"table", {"csv", "out", "group", "paper_mean", "reference"}},
      {"convergence", {"csv", "out", "assumed_order", "order_min", "order_max"}}};
  auto it = allowed.find(a.mode);
  if (it == allowed.end())
    Die("unknown mode '" + a.mode + "'; allowed: eq18, powerlaw, spread, table, convergence\n" +
        kUsage);
  for (auto &kv : a.opt)
    if (!it->second.count(kv.first))
      Die("mode " + a.mode + ": unknown option -" + kv.first + "\n" + kUsage);
  if (a.Get("out", "").empty()) Die("-out DIR is required");
  std::error_code ec;
  std::filesystem::create_directories(a.Get("out", ""), ec);
  if (ec) Die("cannot create -out " + a.Get("out", "") + ": " + ec.message());
  return a;
}

FILE *Open(const std::string &dir, const std::string &name) {
  const std::string p = (std::filesystem::path(dir) / name).string();
  FILE *f = std::fopen(p.c_str(), "w");
  if (!f) Die("cannot write " + p);
  return f;
}

// The tables' columns (core/csv_table.hpp): a header row of names, the units in the sidecar
// NAME.csv-metadata.json written once the table is complete (Sidecar).
CsvColumn Dbl(const char *name, const char *unit = "-") { return {name, unit, "double", ""}; }
CsvColumn Int(const char *name) { return {name, "-", "integer", ""}; }
CsvColumn Str(const char *name, const char *unit = "-") { return {name, unit, "string", ""}; }
void Header(FILE *f, const std::vector<CsvColumn> &columns) {
  std::fputs(impactsph::CsvHeader(columns).c_str(), f);
}
void Sidecar(const std::string &dir, const std::string &name, const std::vector<CsvColumn> &columns,
             const std::string &what) {
  std::string err;
  if (!impactsph::WriteCsvMetadata((std::filesystem::path(dir) / name).string(), columns, what,
                                   &err))
    Die(err);
}

Table Load(const Args &a) {
  const std::string csv = a.Get("csv", "");
  if (csv.empty()) Die("-csv FILE is required");
  Table t;
  std::string err;
  if (!ReadTable(csv, &t, &err)) Die(err);
  if (t.rows.empty()) Die(csv + " has no runs");
  return t;
}

int Need(const Table &t, const std::string &c, const std::string &csv) {
  const int j = t.Column(c);
  if (j < 0) Die(csv + ": no column '" + c + "' (a CSV of 'study collect'?)");
  return j;
}

std::string Fmt(double v, const char *f = "%.4g") {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string PM(double v, double se) {
  return Fmt(v, "%.3f") + (std::isfinite(se) ? " ± " + Fmt(se, "%.3f") : "");
}

std::string Resolutions(const Table &t) {
  std::set<std::string> r;
  const int j = t.Column("D0_over_dx");
  for (size_t i = 0; i < t.rows.size(); ++i) r.insert(Fmt(t.Number(i, j), "%.3g"));
  std::string s;
  for (auto &x : r) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// ---------------------------------------------------------------- eq. (18)
const char *const kLabels[IMPACTSPH_MODEL_NQ] = {"D*_end",    "T_95%,D*", "F_N*,mean", "F_N*,max",
                                                 "T_max,F_N", "T_5%,F_N", "p_N*,mean", "p_N*,max",
                                                 "T_max,p_N", "T_5%,p_N"};

int Eq18(const Args &a) {
  const Table t = Load(a);
  const std::string csv = a.Get("csv", "");
  // eq. (18) in the paper's own variables: ratios of the dimensional inputs u, D, mu, rho to the
  // normalisers of Table 4, not Re/We/Oh groups; sigma has no term there (Section 4.1: no
  // influence). When sigma varies we add (sigma/sigma0)^f, so its influence is measured.
  const char *vars[5] = {"U0", "D0", "mu", "rho", "sigma"};
  const char *vlabel[5] = {"b (U)", "c (D)", "d (mu)", "e (rho)", "f (sigma)"};
  const double ref[5] = {a.Real("ref_U0", 241, 1e-30, 1e30), a.Real("ref_D0", 24.7e-6, 1e-30, 1e30),
                         a.Real("ref_mu", 11, 1e-30, 1e30), a.Real("ref_rho", 2665, 1e-30, 1e30),
                         a.Real("ref_sigma", 0.4, 1e-30, 1e30)};
  int col[5];
  for (int j = 0; j < 5; ++j) col[j] = Need(t, vars[j], csv);
  const int crun = Need(t, "run", csv), cth = t.Column("theta_i");
  const size_t N = t.rows.size();
  for (size_t i = 0; i < N; ++i)
    for (int j = 0; j < 5; ++j)
      if (!(t.Number(i, col[j]) > 0 && std::isfinite(t.Number(i, col[j]))))
        Die(csv + ": run " + t.rows[i][crun] + " has no finite positive " + vars[j]);
  double t4ref[4];
  impactsph_model_table4_reference(t4ref);

  const std::string out = a.Get("out", "");
  FILE *md = Open(out, "table4.md"), *tc = Open(out, "table4.csv"),
       *pc = Open(out, "predictions.csv"), *cf = Open(out, "coefficients.txt");
  std::fprintf(md, "# Eq. (18) fitted to %zu runs (D0/dx = %s) beside Table 4\n\n", N,
               Resolutions(t).c_str());
  std::fprintf(
      md,
      "phi* = a (U/U0)^b (D/D0)^c (mu/mu0)^d (rho/rho0)^e (sigma/sigma0)^f, least squares on ln "
      "phi*;\n"
      "normalisers U0 = %g m/s, D0 = %g m, mu0 = %g Pa s, rho0 = %g kg/m^3, sigma0 = %g N/m "
      "(Table 4; sigma0 from Table 3). a ± its standard error (delta method), exponents ± standard "
      "error.\n"
      "R^2 on ln phi*; dev: largest |fit/sim - 1|; ±5%%: runs within 5%% of the fit. "
      "The Table 4 rows are the paper's coefficients, their R^2/dev/±5%% evaluated on these "
      "runs.\n\n",
      ref[0], ref[1], ref[2], ref[3], ref[4]);
  std::fprintf(md, "| quantity | source | a | %s | %s | %s | %s | %s | runs | R^2 | dev | ±5%% |\n",
               vlabel[0], vlabel[1], vlabel[2], vlabel[3], vlabel[4]);
  std::fprintf(md, "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const std::vector<CsvColumn> tc_columns = {
      Str("quantity"), Str("source"),      Dbl("a"),          Dbl("se_a"), Dbl("b"),
      Dbl("se_b"),     Dbl("c"),           Dbl("se_c"),       Dbl("d"),    Dbl("se_d"),
      Dbl("e"),        Dbl("se_e"),        Dbl("f"),          Dbl("se_f"), Int("runs"),
      Dbl("R2"),       Dbl("max_rel_dev"), Int("within_5pct")};
  const std::vector<CsvColumn> pc_columns = {
      Str("run"),        Str("quantity"),      Dbl("U0", "m/s"),    Dbl("D0", "m"),
      Dbl("mu", "Pa s"), Dbl("rho", "kg/m^3"), Dbl("sigma", "N/m"), Dbl("theta_i", "deg"),
      Dbl("simulated"),  Dbl("fitted"),        Dbl("table4")};
  Header(tc, tc_columns);
  Header(pc, pc_columns);
  std::fprintf(cf,
               "# impactsph-fit eq18 of %s (D0/dx = %s): phi* = a (U/U0)^b (D/D0)^c (mu/mu0)^d "
               "(rho/rho0)^e (sigma/sigma0)^f\n",
               std::filesystem::path(csv).filename().string().c_str(), Resolutions(t).c_str());
  std::fprintf(cf,
               "# cov18 NAME: covariance of (ln a, b, c, d, e, f), s^2 (X^T X)^-1, upper triangle "
               "row by row (21 numbers; nan:\n"
               "# variable not fitted; no line: no degree of freedom). resid18 NAME s dof: "
               "residual standard deviation of ln phi*\n");
  std::fprintf(cf, "ref U0 %.17g D0 %.17g mu %.17g rho %.17g sigma %.17g\n", ref[0], ref[1], ref[2],
               ref[3], ref[4]);
  for (int j = 0; j < 5; ++j) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < N; ++i)
      lo = std::min(lo, t.Number(i, col[j])), hi = std::max(hi, t.Number(i, col[j]));
    std::fprintf(cf, "range %s %.17g %.17g\n", vars[j], lo, hi);
  }
  std::vector<std::string> notes;
  int fitted = 0;
  for (int q = 0; q < IMPACTSPH_MODEL_NQ; ++q) {
    const char *name = impactsph_model_quantity_name(q);
    const int cq = t.Column(name);
    std::vector<size_t> rows;
    for (size_t i = 0; i < N; ++i)
      if (t.Number(i, cq) > 0 && std::isfinite(t.Number(i, cq))) rows.push_back(i);
    const size_t n = rows.size();
    Eigen::MatrixXd X(n, 5);
    Eigen::VectorXd y(n);
    for (size_t r = 0; r < n; ++r) {
      for (int j = 0; j < 5; ++j) X(r, j) = t.Number(rows[r], col[j]) / ref[j];
      y[r] = t.Number(rows[r], cq);
    }
    std::vector<std::string> vn(vars, vars + 5);
    PowerLawFit f;
    if (n > 0) f = FitPowerLaw(X, y, vn);
    if (n < N)
      notes.push_back(
          std::string(name) + ": " + std::to_string(N - n) + " of " + std::to_string(N) +
          " runs without a positive value (not reached before the end of the run), left out");
    for (auto &s : f.notes) notes.push_back(std::string(name) + ": " + s);
    if (n > 0 && f.dof == 0)
      notes.push_back(std::string(name) +
                      ": as many parameters as runs: exact fit, no standard errors");
    const bool ok = n > 0 && std::isfinite(f.beta[0]) && f.dof >= 0 &&
                    std::isfinite(f.fitted.size() ? f.fitted[0] : NAN);
    // Table 4 on these runs
    double t4[5];
    impactsph_model_table4(q, t4);
    int w5 = 0;
    double dev = 0;
    std::vector<double> t4v(n);
    for (size_t r = 0; r < n; ++r) {
      double v = t4[0];
      for (int j = 0; j < 4; ++j) v *= std::pow(X(r, j) * ref[j] / t4ref[j], t4[j + 1]);
      t4v[r] = v;
    }
    for (size_t r = 0; r < n; ++r) {
      const double d = std::fabs(t4v[r] / y[r] - 1);
      dev = std::max(dev, d);
      w5 += d <= 0.05;
    }
    if (ok) {
      ++fitted;
      std::fprintf(md, "| %s | fit | %s |", kLabels[q], PM(f.a(), f.se_a()).c_str());
      for (int j = 0; j < 5; ++j)
        std::fprintf(md, " %s |",
                     f.used[j] ? PM(f.beta[j + 1], f.se[j + 1]).c_str() : "(not fitted)");
      std::fprintf(md, " %zu | %s | %s | %d/%zu |\n", n, Fmt(f.r2, "%.4f").c_str(),
                   Fmt(100 * f.max_rel_dev, "%.1f%%").c_str(), f.within5, n);
      std::fprintf(tc, "%s,fit,%.10g,%.6g", name, f.a(), f.se_a());
      for (int j = 0; j < 5; ++j) std::fprintf(tc, ",%.10g,%.6g", f.beta[j + 1], f.se[j + 1]);
      std::fprintf(tc, ",%zu,%.8g,%.6g,%d\n", n, f.r2, f.max_rel_dev, f.within5);
      std::fprintf(cf, "eq18 %s %.17g %.17g %.17g %.17g %.17g %.17g\n", name, f.a(), f.beta[1],
                   f.beta[2], f.beta[3], f.beta[4], f.beta[5]);
      if (f.dof > 0) {
        std::fprintf(cf, "cov18 %s", name);
        for (int i = 0; i < 6; ++i)
          for (int j = i; j < 6; ++j) std::fprintf(cf, " %.17g", f.cov(i, j));
        std::fprintf(cf, "\n");
      }
      std::fprintf(cf, "resid18 %s %.17g %d\n", name, f.s, f.dof);
      for (size_t r = 0; r < n; ++r) {
        const size_t i = rows[r];
        std::fprintf(pc, "%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                     t.rows[i][crun].c_str(), name, t.Number(i, col[0]), t.Number(i, col[1]),
                     t.Number(i, col[2]), t.Number(i, col[3]), t.Number(i, col[4]),
                     cth >= 0 ? t.Number(i, cth) : 0.0, y[r], f.fitted[r], t4v[r]);
      }
    } else {
      std::fprintf(md, "| %s | fit | (%zu runs: no fit) | | | | | | %zu | | | |\n", kLabels[q], n,
                   n);
    }
    std::fprintf(
        md, "| | Table 4 | %.3f | %.3f | %.3f | %.3f | %.3f | - | %zu | - | %s | %d/%zu |\n", t4[0],
        t4[1], t4[2], t4[3], t4[4], n, n ? Fmt(100 * dev, "%.1f%%").c_str() : "-", w5, n);
    std::fprintf(
        tc, "%s,table4,%.10g,nan,%.10g,nan,%.10g,nan,%.10g,nan,%.10g,nan,0,nan,%zu,nan,%.6g,%d\n",
        name, t4[0], t4[1], t4[2], t4[3], t4[4], n, n ? dev : NAN, w5);
  }
  std::fprintf(md, "\nRuns: ");
  for (size_t i = 0; i < N; ++i) std::fprintf(md, "%s%s", i ? ", " : "", t.rows[i][crun].c_str());
  std::fprintf(md, ".\n");
  // a note that holds for every fitted quantity is printed once
  std::map<std::string, std::vector<std::string>> by_text;
  std::vector<std::string> order;
  for (auto &s : notes) {
    const size_t c = s.find(": ");
    const std::string q = s.substr(0, c), text = s.substr(c + 2);
    if (!by_text.count(text)) order.push_back(text);
    by_text[text].push_back(q);
  }
  notes.clear();
  for (auto &text : order) {
    const auto &qs = by_text[text];
    std::string who;
    for (auto &q : qs) who += (who.empty() ? "" : ", ") + q;
    notes.push_back(
        (qs.size() >= (size_t)fitted && fitted > 1 ? std::string("all fitted quantities") : who) +
        ": " + text);
  }
  if (!notes.empty()) {
    std::fprintf(md, "\nNotes:\n");
    for (auto &s : notes) std::fprintf(md, "- %s\n", s.c_str());
  }
  std::fclose(md), std::fclose(tc), std::fclose(pc), std::fclose(cf);
  Sidecar(out, "table4.csv", tc_columns,
          "impactsph-fit eq18: eq. (18) fitted per quantity, beside Table 4");
  Sidecar(out, "predictions.csv", pc_columns,
          "impactsph-fit eq18: per run and quantity the simulated value, the fit's and Table 4's");
  std::printf(
      "impactsph-fit eq18: %zu runs, %d of %d quantities fitted; %s/table4.md, table4.csv, "
      "predictions.csv, coefficients.txt\n",
      N, fitted, IMPACTSPH_MODEL_NQ, out.c_str());
  for (auto &s : notes) std::printf("  note: %s\n", s.c_str());
  return fitted > 0 ? 0 : 1;
}

// ---------------------------------------------------------------- eqs. (20)-(21)
struct PaperLaw {
  const char *group, *quantity, *eq;
  double A, B, lo, hi;
};
const PaperLaw kPaperLaws[] = {{"sphere", "tau_max", "(20)", 16.7, -0.391, 15, 75},
                               {"cube-face", "p_N_max", "(21)", 167, -0.686, 45, 75},
                               {"cube-face", "tau_max", "(21)", 2073, -1.68, 45, 75}};

int PowerLaws(const Args &a) {
  const Table t = Load(a);
  const std::string csv = a.Get("csv", ""), out = a.Get("out", "");
  const int crun = Need(t, "run", csv), cgrp = Need(t, "group", csv), cth = Need(t, "theta_i", csv);
  const char *qs[] = {
      "p_N_max",
      "tau_max"};  // eqs. (20)-(21); D*_end and L*_end are reported as means (Section 4.4)
  std::map<std::string, std::vector<size_t>> groups;
  for (size_t i = 0; i < t.rows.size(); ++i)
    groups[t.rows[i][cgrp].empty() ? t.rows[i][Need(t, "shape", csv)] : t.rows[i][cgrp]].push_back(
        i);
  FILE *md = Open(out, "oblique.md"), *pc = Open(out, "powerlaw.csv"),
       *cf = Open(out, "coefficients.txt");
  std::fprintf(md,
               "# Oblique impacts (D0/dx = %s): characteristic values per run and the power laws "
               "of eqs. (20)-(21)\n\n",
               Resolutions(t).c_str());
  std::fprintf(md,
               "| group | run | theta_i [deg] | D*_end | L*_end (19) | p_N*,max | tau*,max | roll "
               "angle [deg] | tips |\n"
               "|---|---|---|---|---|---|---|---|---|\n");
  for (auto &g : groups)
    for (size_t i : g.second)
      std::fprintf(md, "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", g.first.c_str(),
                   t.rows[i][crun].c_str(), Fmt(t.Number(i, cth), "%g").c_str(),
                   Fmt(t.Number(i, t.Column("D_star_end")), "%.3f").c_str(),
                   Fmt(t.Number(i, t.Column("L_star_end")), "%.3f").c_str(),
                   Fmt(t.Number(i, t.Column("p_N_max")), "%.2f").c_str(),
                   Fmt(t.Number(i, t.Column("tau_max")), "%.2f").c_str(),
                   Fmt(t.Number(i, t.Column("roll_angle_end_deg")), "%.0f").c_str(),
                   Fmt(t.Number(i, t.Column("tips")), "%.0f").c_str());
  // means of the paper's Section 4.4 statements
  std::fprintf(md,
               "\n| group | mean D*_end (theta <= 60) | mean L*_end (theta <= 45) | mean L*_end "
               "(theta >= 60) |\n|---|---|---|---|\n");
  for (auto &g : groups) {
    double s[3] = {0, 0, 0};
    int n[3] = {0, 0, 0};
    for (size_t i : g.second) {
      const double th = t.Number(i, cth), D = t.Number(i, t.Column("D_star_end")),
                   L = t.Number(i, t.Column("L_star_end"));
      if (th <= 60 && std::isfinite(D)) s[0] += D, ++n[0];
      if (th > 0 && th <= 45 && std::isfinite(L)) s[1] += L, ++n[1];
      if (th >= 60 && std::isfinite(L)) s[2] += L, ++n[2];
    }
    std::fprintf(md, "| %s | %s (%d runs) | %s (%d) | %s (%d) |\n", g.first.c_str(),
                 Fmt(n[0] ? s[0] / n[0] : NAN, "%.3f").c_str(), n[0],
                 Fmt(n[1] ? s[1] / n[1] : NAN, "%.3f").c_str(), n[1],
                 Fmt(n[2] ? s[2] / n[2] : NAN, "%.3f").c_str(), n[2]);
  }
  std::fprintf(
      md,
      "| paper, sphere | ~0.79 | ~0.6 | ~0.48 |\n| paper, cube corner | ~0.85 | ~0.60 | ~0.60 |\n");
  std::fprintf(md,
               "\nPower laws q = A theta_i^B (theta in deg), least squares on ln q over the "
               "paper's theta range where it gives one, "
               "else over all theta_i > 0:\n\n| group | quantity | A | B | theta range [deg] | "
               "runs | R^2 | dev | paper |\n"
               "|---|---|---|---|---|---|---|---|---|\n");
  const std::vector<CsvColumn> pc_columns = {Str("group"),
                                             Str("quantity"),
                                             Dbl("A"),
                                             Dbl("se_lnA"),
                                             Dbl("B"),
                                             Dbl("se_B"),
                                             Dbl("theta_min", "deg"),
                                             Dbl("theta_max", "deg"),
                                             Int("runs"),
                                             Dbl("R2"),
                                             Dbl("max_rel_dev"),
                                             Dbl("paper_A"),
                                             Dbl("paper_B")};
  Header(pc, pc_columns);
  std::fprintf(cf, "# impactsph-fit powerlaw of %s (D0/dx = %s): q = A theta_i^B, theta_i in deg\n",
               std::filesystem::path(csv).filename().string().c_str(), Resolutions(t).c_str());
  std::fprintf(cf,
               "# covpowerlaw GROUP Q: covariance of (ln A, B): var(ln A) cov(ln A, B) var(B) (no "
               "line: no degree of freedom);\n"
               "# residpowerlaw GROUP Q s dof: residual standard deviation of ln q\n");
  int nfit = 0;
  for (auto &g : groups)
    for (const char *q : qs) {
      const PaperLaw *pl = nullptr;
      for (auto &p : kPaperLaws)
        if (g.first == p.group && !std::strcmp(q, p.quantity)) pl = &p;
      const double lo = pl ? pl->lo : 1e-9, hi = pl ? pl->hi : 90;
      std::vector<size_t> rows;
      for (size_t i : g.second) {
        const double th = t.Number(i, cth), v = t.Number(i, t.Column(q));
        if (th > 0 && th >= lo && th <= hi && v > 0 && std::isfinite(v)) rows.push_back(i);
      }
      const std::string paper = pl ? Fmt(pl->A, "%g") + " theta^" + Fmt(pl->B, "%g") + " (" +
                                         pl->eq + ", " + Fmt(pl->lo, "%g") + "-" +
                                         Fmt(pl->hi, "%g") + " deg)"
                                   : "-";
      if (rows.size() < 2) {
        if (pl)
          std::fprintf(md, "| %s | %s | (%zu runs: no fit) | | | | | | %s |\n", g.first.c_str(), q,
                       rows.size(), paper.c_str());
        continue;
      }
      Eigen::MatrixXd X(rows.size(), 1);
      Eigen::VectorXd y(rows.size());
      double tlo = 90, thi = 0;
      for (size_t r = 0; r < rows.size(); ++r) {
        X(r, 0) = t.Number(rows[r], cth);
        y[r] = t.Number(rows[r], t.Column(q));
        tlo = std::min(tlo, X(r, 0)), thi = std::max(thi, X(r, 0));
      }
      const PowerLawFit f = FitPowerLaw(X, y, {"theta_i"});
      if (!f.used[0]) continue;
      ++nfit;
      std::fprintf(md, "| %s | %s | %s | %s | %g-%g | %zu | %s | %s | %s |\n", g.first.c_str(), q,
                   PM(f.a(), f.se_a()).c_str(), PM(f.beta[1], f.se[1]).c_str(), tlo, thi,
                   rows.size(), Fmt(f.r2, "%.4f").c_str(),
                   Fmt(100 * f.max_rel_dev, "%.1f%%").c_str(), paper.c_str());
      std::fprintf(pc, "%s,%s,%.10g,%.6g,%.10g,%.6g,%g,%g,%zu,%.8g,%.6g,%s,%s\n", g.first.c_str(),
                   q, f.a(), f.se[0], f.beta[1], f.se[1], tlo, thi, rows.size(), f.r2,
                   f.max_rel_dev, pl ? Fmt(pl->A, "%g").c_str() : "nan",
                   pl ? Fmt(pl->B, "%g").c_str() : "nan");
      std::fprintf(cf, "powerlaw %s %s %.17g %.17g %g %g\n", g.first.c_str(), q, f.a(), f.beta[1],
                   tlo, thi);
      if (f.dof > 0)
        std::fprintf(cf, "covpowerlaw %s %s %.17g %.17g %.17g\n", g.first.c_str(), q, f.cov(0, 0),
                     f.cov(0, 1), f.cov(1, 1));
      std::fprintf(cf, "residpowerlaw %s %s %.17g %d\n", g.first.c_str(), q, f.s, f.dof);
    }
  std::fclose(md), std::fclose(pc), std::fclose(cf);
  Sidecar(out, "powerlaw.csv", pc_columns,
          "impactsph-fit powerlaw: q = A theta_i^B per group and quantity (eqs. 20-21)");
  std::printf(
      "impactsph-fit powerlaw: %zu runs in %zu groups, %d power laws; %s/oblique.md, powerlaw.csv, "
      "coefficients.txt\n",
      t.rows.size(), groups.size(), nfit, out.c_str());
  return 0;
}

// ---------------------------------------------------------------- D* = C t*^a
int Spread(const Args &a) {
  const std::string out = a.Get("out", "");
  const double tmin = a.Real("t_min", 0.02, 0, 100), tmax = a.Real("t_max", 0.3, 0, 100);
  if (!(tmin < tmax)) Die("-t_min must be < -t_max");
  auto it = a.opt.find("series");
  if (it == a.opt.end() || it->second.empty()) Die("-series NAME=impact.csv ... is required");
  FILE *md = Open(out, "spread.md"), *pc = Open(out, "spread.csv");
  std::fprintf(
      md,
      "# D* = C (t*)^a over %g <= t* <= %g after the impact (Section 3.1: a close to 0.5)\n\n"
      "D* of Method 2 (eq. 12, whole contact particles) and, where the series has them, of Method "
      "3 (the\n"
      "hat-weighted contact layer) and Method 4 (its sections at dz and 2 dz extrapolated to the "
      "wall plane),\n"
      "which converge with dx. Standard errors from the residuals of the\n"
      "samples, which are correlated in time: read them as lower bounds.\n\n"
      "| run | D0/dx | method | C | a | samples | R^2 | D*(t* = %g) | t* reached "
      "|\n|---|---|---|---|---|---|---|---|---|\n",
      tmin, tmax, tmax);
  const std::vector<CsvColumn> pc_columns = {
      Str("run"),        Dbl("D0_over_dx"), Int("method"),  Dbl("C"),  Dbl("se_C"),
      Dbl("a"),          Dbl("se_a"),       Int("samples"), Dbl("R2"), Dbl("D_star_at_t_max"),
      Dbl("t_star_last")};
  Header(pc, pc_columns);
  std::map<int, std::vector<double>> at;  // per method: D* at t_max over the runs
  for (const std::string &s : it->second) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos) Die("-series takes NAME=impact.csv, got " + s);
    const std::string name = s.substr(0, eq), path = s.substr(eq + 1);
    Table t;
    std::string err;
    if (!ReadTable(path, &t, &err)) Die(err);
    std::string resol = "-";
    {  // D0/dx from the summary.json beside the series
      const std::filesystem::path sj = std::filesystem::path(path).parent_path() / "summary.json";
      if (FILE *fj = std::fopen(sj.string().c_str(), "r")) {
        char buf[65536];
        const size_t nread = std::fread(buf, 1, sizeof buf - 1, fj);
        buf[nread] = 0;
        std::fclose(fj);
        if (const char *p = std::strstr(buf, "\"D0_over_dx\":"))
          resol = Fmt(std::strtod(p + 13, nullptr), "%.3g");
      }
    }
    const int ct = Need(t, "t_star_impact", path);
    Need(t, "D_star", path);
    for (const auto &m : {std::make_pair(2, "D_star"), std::make_pair(3, "D_star3"),
                          std::make_pair(4, "D_star4")}) {
      const int cd = t.Column(m.second);
      if (cd < 0) continue;
      std::vector<double> T, D;
      double Dat = NAN, tlast = NAN, tp = NAN, dp = NAN;
      for (size_t i = 0; i < t.rows.size(); ++i) {
        const double ti = t.Number(i, ct), di = t.Number(i, cd);
        if (!std::isfinite(ti)) continue;
        if (ti >= tmax && std::isnan(Dat) && std::isfinite(tp) && tp <= tmax)
          Dat = dp + (di - dp) * (tmax - tp) / (ti - tp);
        tp = ti, dp = di, tlast = ti;
        if (ti >= tmin && ti <= tmax && di > 0) T.push_back(ti), D.push_back(di);
      }
      Eigen::MatrixXd X(T.size(), 1);
      Eigen::VectorXd y(T.size());
      for (size_t i = 0; i < T.size(); ++i) X(i, 0) = T[i], y[i] = D[i];
      PowerLawFit f;
      if (T.size() >= 3) f = FitPowerLaw(X, y, {"t*"});
      const bool ok = T.size() >= 3 && f.used[0];
      if (std::isfinite(Dat)) at[m.first].push_back(Dat);
      std::fprintf(md, "| %s | %s | %d | %s | %s | %zu | %s | %s | %s |\n", name.c_str(),
                   resol.c_str(), m.first, ok ? PM(f.a(), f.se_a()).c_str() : "-",
                   ok ? PM(f.beta[1], f.se[1]).c_str() : "-", T.size(),
                   ok ? Fmt(f.r2, "%.4f").c_str() : "-", Fmt(Dat, "%.3f").c_str(),
                   Fmt(tlast, "%.3f").c_str());
      std::fprintf(pc, "%s,%s,%d,%.10g,%.6g,%.10g,%.6g,%zu,%.10g,%.17g,%.10g\n", name.c_str(),
                   resol.c_str(), m.first, ok ? f.a() : NAN, ok ? f.se_a() : NAN,
                   ok ? f.beta[1] : NAN, ok ? f.se[1] : NAN, T.size(), ok ? f.r2 : NAN, Dat, tlast);
    }
  }
  for (const auto &m : at) {
    double lo = INFINITY, hi = -INFINITY, mean = 0;
    for (double v : m.second)
      lo = std::min(lo, v), hi = std::max(hi, v), mean += v / m.second.size();
    std::fprintf(md,
                 "\nSpread at t* = %g (Method %d): D* from %.3f to %.3f over %zu runs, (max - "
                 "min)/mean = %.1f%%.\n",
                 tmax, m.first, lo, hi, m.second.size(), 100 * (hi - lo) / mean);
  }
  std::fclose(md), std::fclose(pc);
  Sidecar(out, "spread.csv", pc_columns, "impactsph-fit spread: D* = C (t*)^a per run and method");
  std::printf("impactsph-fit spread: %zu runs; %s/spread.md, spread.csv\n", it->second.size(),
              out.c_str());
  return 0;
}

// ---------------------------------------------------------------- resolution study
// The characteristic values of Section 4.2 (Methods 1-2 and the Method 3 and 4 contact measures)
// and the eq. (18) column with Table 4 beside which each is reported.
struct ConvergenceQuantity {
  const char *column, *label, *paper;
};
const ConvergenceQuantity kConvergenceQuantities[] = {
    {"D_star_end", "D*_end", "table4_D_star_end"},
    {"T95_D", "T_95%,D*", "table4_T95_D"},
    {"F_N_mean", "F_N*,mean", "table4_F_N_mean"},
    {"F_N_max", "F_N*,max", "table4_F_N_max"},
    {"F_N_T_max", "T_max,F_N", "table4_T_max_F_N"},
    {"F_N_T_5", "T_5%,F_N", "table4_T_5_F_N"},
    {"p_N_mean", "p_N*,mean", "table4_p_N_mean"},
    {"p_N_max", "p_N*,max", "table4_p_N_max"},
    {"p_N_T_max", "T_max,p_N", "table4_T_max_p_N"},
    {"p_N_T_5", "T_5%,p_N", "table4_T_5_p_N"},
    {"D_star3_end", "D*_end (Method 3)", "table4_D_star_end"},
    {"T95_D3", "T_95%,D* (Method 3)", "table4_T95_D"},
    {"p_N3_mean", "p_N*,mean (Method 3)", "table4_p_N_mean"},
    {"p_N3_max", "p_N*,max (Method 3)", "table4_p_N_max"},
    {"p_N3_T_max", "T_max,p_N (Method 3)", "table4_T_max_p_N"},
    {"D_star4_end", "D*_end (Method 4)", "table4_D_star_end"},
    {"T95_D4", "T_95%,D* (Method 4)", "table4_T95_D"},
    {"p_N4_mean", "p_N*,mean (Method 4)", "table4_p_N_mean"},
    {"p_N4_max", "p_N*,max (Method 4)", "table4_p_N_max"},
    {"p_N4_T_max", "T_max,p_N (Method 4)", "table4_T_max_p_N"},
    {"p_Nf_max", "p_Nf*,max (fixed area)", "table4_p_N_max"},
    {"p_Nf_T_max", "T_max,p_Nf (fixed area)", "table4_T_max_p_N"},
    {"p_Nf_T_5", "T_5%,p_Nf (fixed area)", "table4_T_5_p_N"},
    {"p_Nf_mean", "p_Nf*,mean (fixed area)", "table4_p_N_mean"}};

// ---------------------------------------------------------------- shapes table
// Every characteristic value per run (values.md): with -reference RUN the change of each run
// from that run [%]; per group of two or more runs, the mean, the standard deviation and
// (max - min) / |mean| (the spread of a start-up study).
void AllValues(const Args &a, const Table &t) {
  const std::string csv = a.Get("csv", ""), out = a.Get("out", ""), ref = a.Get("reference", "");
  const int crun = Need(t, "run", csv), cgrp = Need(t, "group", csv);
  int iref = -1;
  for (size_t i = 0; i < t.rows.size(); ++i)
    if (t.rows[i][crun] == ref) iref = (int)i;
  if (!ref.empty() && iref < 0) Die("-reference " + ref + ": no such run in " + csv);
  FILE *md = Open(out, "values.md");
  std::fprintf(md, "# Characteristic values per run (D0/dx = %s)%s\n\n| quantity |",
               Resolutions(t).c_str(),
               iref >= 0 ? (", change from run " + ref + " in %").c_str() : "");
  for (const auto &r : t.rows) std::fprintf(md, " %s |", r[crun].c_str());
  std::fprintf(md, "\n|---|");
  for (size_t i = 0; i < t.rows.size(); ++i) std::fprintf(md, "---|");
  std::fprintf(md, "\n");
  std::vector<std::string> groups;
  for (const auto &r : t.rows)
    if (std::find(groups.begin(), groups.end(), r[cgrp]) == groups.end()) groups.push_back(r[cgrp]);
  std::string stats;
  for (const ConvergenceQuantity &q : kConvergenceQuantities) {
    const int c = t.Column(q.column);
    if (c < 0) continue;
    std::fprintf(md, "| %s |", q.label);
    const double vref = iref >= 0 ? t.Number(iref, c) : NAN;
    for (size_t i = 0; i < t.rows.size(); ++i) {
      const double v = t.Number(i, c);
      std::string cell = Fmt(v, "%.4g");
      if (iref >= 0 && (int)i != iref && std::isfinite(v) && std::isfinite(vref) && vref != 0)
        cell += " (" + Fmt(100 * (v / vref - 1), "%+.1f") + "%)";
      std::fprintf(md, " %s |", cell.c_str());
    }
    std::fprintf(md, "\n");
    for (const std::string &g : groups) {
      double s = 0, s2 = 0, lo = INFINITY, hi = -INFINITY;
      int n = 0;
      for (size_t i = 0; i < t.rows.size(); ++i) {
        const double v = t.Number(i, c);
        if (t.rows[i][cgrp] != g || !std::isfinite(v)) continue;
        s += v, s2 += v * v, ++n, lo = std::min(lo, v), hi = std::max(hi, v);
      }
      if (n < 2) continue;
      const double m = s / n, sd = std::sqrt(std::max(0.0, (s2 - n * m * m) / (n - 1)));
      stats += "| " + g + " | " + q.label + " | " + std::to_string(n) + " | " + Fmt(m, "%.4g") +
               " | " + Fmt(sd, "%.2g") + " | " + Fmt(100 * (hi - lo) / std::fabs(m), "%.1f") +
               "% |\n";
    }
  }
  if (!stats.empty())
    std::fprintf(md,
                 "\n## Per group\n\n| group | quantity | runs | mean | standard deviation | (max - "
                 "min) / mean |\n|---|---|---|---|---|---|\n%s",
                 stats.c_str());
  std::fclose(md);
}

int ShapesTable(const Args &a) {
  const Table t = Load(a);
  const std::string csv = a.Get("csv", ""), out = a.Get("out", ""), group = a.Get("group", "");
  const double paper = a.Real("paper_mean", NAN, -1e30, 1e30);
  const int crun = Need(t, "run", csv), cgrp = Need(t, "group", csv),
            cang = Need(t, "cube_angles", csv);
  FILE *md = Open(out, "shapes.md"), *pc = Open(out, "shapes.csv");
  std::fprintf(
      md,
      "# Shapes (D0/dx = %s): characteristic values per run\n\n| run | group | cube angles [deg] | "
      "D*_end | T_95%%,D* | "
      "F_N*,max | T_max,F_N | p_N*,max | T_max,p_N |\n|---|---|---|---|---|---|---|---|---|\n",
      Resolutions(t).c_str());
  const std::vector<CsvColumn> pc_columns = {
      Str("run"),        Str("group"),   Str("cube_angles", "deg"),
      Dbl("D_star_end"), Dbl("T95_D"),   Dbl("F_N_max"),
      Dbl("F_N_T_max"),  Dbl("p_N_max"), Dbl("p_N_T_max")};
  Header(pc, pc_columns);
  const char *qs[] = {"D_star_end", "T95_D", "F_N_max", "F_N_T_max", "p_N_max", "p_N_T_max"};
  double s = 0, s2 = 0;
  int n = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    std::fprintf(md, "| %s | %s | %s |", t.rows[i][crun].c_str(), t.rows[i][cgrp].c_str(),
                 t.rows[i][cang].c_str());
    std::fprintf(pc, "%s,%s,%s", t.rows[i][crun].c_str(), t.rows[i][cgrp].c_str(),
                 t.rows[i][cang].c_str());
    for (const char *q : qs) {
      const double v = t.Number(i, t.Column(q));
      std::fprintf(md, " %s |", Fmt(v, "%.3f").c_str());
      std::fprintf(pc, ",%.10g", v);
    }
    std::fprintf(md, "\n");
    std::fprintf(pc, "\n");
    const double D = t.Number(i, t.Column("D_star_end"));
    if ((group.empty() || t.rows[i][cgrp] == group) && std::isfinite(D)) s += D, s2 += D * D, ++n;
  }
  const double mean = n ? s / n : NAN,
               sd = n > 1 ? std::sqrt(std::max(0.0, (s2 - n * mean * mean) / (n - 1))) : NAN;
  std::fprintf(md, "\nMean final D* over the %d runs%s%s: %s (standard deviation %s)%s.\n", n,
               group.empty() ? "" : " of group ", group.c_str(), Fmt(mean, "%.3f").c_str(),
               Fmt(sd, "%.3f").c_str(),
               std::isfinite(paper) ? (", paper " + Fmt(paper, "%.3f")).c_str() : "");
  std::fclose(md), std::fclose(pc);
  Sidecar(out, "shapes.csv", pc_columns, "impactsph-fit table: characteristic values per run");
  AllValues(a, t);
  std::printf(
      "impactsph-fit table: %zu runs, mean D*_end of %d runs = %s; %s/shapes.md, shapes.csv, "
      "values.md\n",
      t.rows.size(), n, Fmt(mean, "%.4f").c_str(), out.c_str());
  return 0;
}

int Convergence(const Args &a) {
  using impactsph::fit::ErrorForm;
  using impactsph::fit::EstimateGridConvergence;
  using impactsph::fit::EstimateLeastSquaresUncertainty;
  using impactsph::fit::GridConvergence;
  using impactsph::fit::LeastSquaresUncertainty;
  const Table t = Load(a);
  const std::string csv = a.Get("csv", ""), out = a.Get("out", "");
  const double p_assumed = a.Real("assumed_order", 1, 0.1, 10),
               p_min = a.Real("order_min", 0.5, 0.01, 10), p_max = a.Real("order_max", 2, 0.01, 10);
  if (p_min > p_max) Die("-order_min must not exceed -order_max");
  const int crun = Need(t, "run", csv), cgrp = Need(t, "group", csv),
            cres = Need(t, "D0_over_dx", csv);
  std::vector<std::string> groups;
  for (size_t i = 0; i < t.rows.size(); ++i)
    if (std::find(groups.begin(), groups.end(), t.rows[i][cgrp]) == groups.end())
      groups.push_back(t.rows[i][cgrp]);
  FILE *md = Open(out, "convergence.md"), *cc = Open(out, "convergence.csv");
  std::fprintf(md,
               "# Resolution study: discretisation uncertainty of the characteristic values\n\n"
               "Per group, the three finest resolutions give the observed order p (Celik et al. "
               "2008, the procedure of\n"
               "ASME V&V 20), the Richardson value f_ext and the grid convergence index GCI = Fs "
               "|f1 - f2| / |f1| / (r^p - 1)\n"
               "of the finest run (Fs = 1.25; 3 with two resolutions, without an observed order "
               "(assumed p = %g) or with\n"
               "p outside [%g, %g], clipped). The exact value lies in f1 ± U, U = GCI |f1| (about "
               "95%%). 'eq. (18)' is the\n"
               "paper's correlation with Table 4 at the finest run's parameters; 'within' says "
               "whether it lies in f1 ± U.\n\n"
               "The LS columns (four or more resolutions; '-' with fewer): the least-squares "
               "procedure of Eca & Hoekstra\n"
               "(2014, J. Comput. Phys. 262) on all resolutions of the group, made for values that "
               "scatter. f = f0 + a h^p\n"
               "(p free), a h, a h^2 and a1 h + a2 h^2 are fitted to all grids (h = dx/D0), each "
               "unweighted and weighted by\n"
               "1/h ('(w)'); the free order's p (LS p; 'none': the least squares lie at p -> 0, "
               "the values do not\n"
               "converge) picks the form: 0.5 <= p < 2 the free order, p >= 2 the better of first "
               "and second order,\n"
               "below 0.5 the best of the three fixed forms, the better being the one of smaller "
               "standard deviation U_s.\n"
               "LS f0 is that fit's limit h -> 0. Fs = 1.25 when 0.5 <= p < 2.1 and U_s is below "
               "the data range\n"
               "D = (f_max - f_min) / (n - 1), else 3; U = Fs |e| + U_s + |f1 - fit1| (e: the "
               "fit's error at the finest\n"
               "grid), or 3 (U_s / D) (|e| + U_s + |f1 - fit1|) when U_s / D >= 1 (the scatter "
               "hides the trend).\n"
               "'within (LS)' says whether eq. (18) lies in f1 ± U of the LS procedure.\n",
               p_assumed, p_min, p_max);
  const std::vector<CsvColumn> cc_columns = {Str("group"),
                                             Str("quantity"),
                                             Str("column"),
                                             Str("resolutions"),
                                             Str("values"),
                                             Str("kind"),
                                             Dbl("p_observed"),
                                             Dbl("p_used"),
                                             Dbl("Fs"),
                                             Dbl("f_fine"),
                                             Dbl("f_extrapolated"),
                                             Dbl("GCI"),
                                             Dbl("uncertainty"),
                                             Dbl("eq18_table4"),
                                             Str("within"),
                                             Int("ls_grids"),
                                             Str("ls_fit"),
                                             Str("ls_weighted"),
                                             Dbl("ls_p"),
                                             Dbl("ls_Fs"),
                                             Dbl("ls_f0"),
                                             Dbl("ls_Us"),
                                             Dbl("ls_data_range"),
                                             Dbl("ls_error_fine"),
                                             Dbl("ls_uncertainty"),
                                             Dbl("ls_uncertainty_relative"),
                                             Str("ls_within"),
                                             Str("ls_note")};
  Header(cc, cc_columns);
  int written = 0;
  for (const std::string &g : groups) {
    std::vector<size_t> rows;
    for (size_t i = 0; i < t.rows.size(); ++i)
      if (t.rows[i][cgrp] == g && t.Number(i, cres) > 0) rows.push_back(i);
    std::sort(rows.begin(), rows.end(),
              [&](size_t x, size_t y) { return t.Number(x, cres) < t.Number(y, cres); });
    std::string runs;
    for (size_t i : rows)
      runs += (runs.empty() ? "" : ", ") + t.rows[i][crun] + " (D0/dx " +
              Fmt(t.Number(i, cres), "%.3g") + ")";
    std::fprintf(md,
                 "\n## %s: %s\n\n| quantity | values (coarse to fine) | kind | p obs. | p used | "
                 "f_ext | f1 ± U | GCI | eq. (18) | within "
                 "| LS fit | LS p | LS f0 | f1 ± U (LS) | U_s / D | within (LS) |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
                 g.c_str(), runs.c_str());
    for (const ConvergenceQuantity &q : kConvergenceQuantities) {
      const int cq = t.Column(q.column);
      if (cq < 0) continue;
      std::vector<double> h, f;
      std::string res, vals;
      for (size_t i : rows) {
        const double v = t.Number(i, cq);
        if (!std::isfinite(v)) continue;
        h.push_back(1.0 / t.Number(i, cres));  // dx / D0
        f.push_back(v);
        res += (res.empty() ? "" : ";") + Fmt(t.Number(i, cres), "%.4g");
        vals += (vals.empty() ? "" : ";") + Fmt(v, "%.6g");
      }
      if (f.empty()) continue;
      const GridConvergence c = EstimateGridConvergence(h, f, p_assumed, p_min, p_max);
      const double paper = rows.empty() ? NAN : t.Number(rows.back(), t.Column(q.paper));
      const bool has_u = std::isfinite(c.uncertainty);
      const char *within = !(has_u && std::isfinite(paper))               ? "-"
                           : std::fabs(paper - c.f_fine) <= c.uncertainty ? "yes"
                                                                          : "no";
      const LeastSquaresUncertainty ls = EstimateLeastSquaresUncertainty(h, f);
      const bool has_ls = std::isfinite(ls.uncertainty),
                 fitted = ls.chosen.form != ErrorForm::kNone;
      const char *ls_within = !(has_ls && std::isfinite(paper))                ? "-"
                              : std::fabs(paper - ls.f_fine) <= ls.uncertainty ? "yes"
                                                                               : "no";
      const std::string ls_p = !fitted             ? "-"
                               : !ls.p_at_bound    ? Fmt(ls.p_observed, "%.2f")
                               : ls.p_observed < 1 ? "none"
                                                   : ">= 8";
      std::string shown;
      for (size_t k = 0; k < f.size(); ++k) shown += (k ? ", " : "") + Fmt(f[k], "%.4g");
      std::fprintf(
          md, "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
          q.label, shown.c_str(), ToString(c.kind), Fmt(c.p_observed, "%.2f").c_str(),
          Fmt(c.p, "%.2f").c_str(), Fmt(c.f_extrapolated, "%.4g").c_str(),
          (Fmt(c.f_fine, "%.4g") + (has_u ? " ± " + Fmt(c.uncertainty, "%.2g") : "")).c_str(),
          has_u ? (Fmt(100 * c.gci, "%.1f") + "%").c_str() : "-", Fmt(paper, "%.4g").c_str(),
          within,
          fitted
              ? (std::string(ToString(ls.chosen.form)) + (ls.chosen.weighted ? " (w)" : "")).c_str()
              : "-",
          ls_p.c_str(), fitted ? Fmt(ls.f0, "%.4g").c_str() : "-",
          has_ls ? (Fmt(ls.f_fine, "%.4g") + " ± " + Fmt(ls.uncertainty, "%.2g") + " (" +
                    Fmt(100 * ls.uncertainty_relative, "%.1f") + "%)")
                       .c_str()
                 : "-",
          fitted ? Fmt(ls.standard_deviation / ls.data_range, "%.2f").c_str() : "-", ls_within);
      std::fprintf(cc, "%s,\"%s\",%s,%s,%s,%s,%.10g,%.10g,%.4g,%.10g,%.10g,%.10g,%.10g,%.10g,%s",
                   g.c_str(), q.label, q.column, res.c_str(), vals.c_str(), ToString(c.kind),
                   c.p_observed, c.p, c.safety, c.f_fine, c.f_extrapolated, c.gci, c.uncertainty,
                   paper, within);
      std::fprintf(cc, ",%d,%s,%s,%.10g,%.4g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%s,\"%s\"\n",
                   ls.grids, fitted ? ToString(ls.chosen.form) : "-",
                   fitted ? (ls.chosen.weighted ? "yes" : "no") : "-", ls.p_observed, ls.safety,
                   ls.f0, ls.standard_deviation, ls.data_range, ls.error_fine, ls.uncertainty,
                   ls.uncertainty_relative, ls_within, ls.note.c_str());
      ++written;
    }
  }
  std::fclose(md), std::fclose(cc);
  Sidecar(out, "convergence.csv", cc_columns,
          "impactsph-fit convergence: per group and quantity the discretisation uncertainty");
  if (!written) Die(csv + ": no characteristic value with a D0_over_dx in any run");
  std::printf(
      "impactsph-fit convergence: %zu groups, %d quantities; %s/convergence.md, convergence.csv\n",
      groups.size(), written, out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  const Args a = Parse(argc, argv);
  if (a.mode == "eq18") return Eq18(a);
  if (a.mode == "powerlaw") return PowerLaws(a);
  if (a.mode == "spread") return Spread(a);
  if (a.mode == "convergence") return Convergence(a);
  return ShapesTable(a);
}
