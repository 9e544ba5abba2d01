// SPDX-License-Identifier: BSD-2-Clause
// Low-order impact model: eq. (18) with Table 4 or fitted coefficients, eqs. (19)-(21).
#include "impactsph/model/impact_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <dirent.h>  // POSIX, not std::filesystem: a C or Fortran link of the static library needs no more
#include <sys/stat.h>

#if defined(IMPACTSPH_MODEL_SHARED) && (defined(__linux__) || defined(__APPLE__))
#include <dlfcn.h>
#define IMPACTSPH_MODEL_HAVE_DLADDR 1
#endif

// Where named coefficient sets are looked up (CMakeLists.txt defines these; a build without them,
// e.g. makefiles/, has the environment variable and the path relative to the binary only).
#ifndef IMPACTSPH_MODEL_COEFFICIENTS_REL  // from the directory of the binary holding this code
#define IMPACTSPH_MODEL_COEFFICIENTS_REL "../share/impactsph/coefficients"
#endif

namespace {

thread_local std::string g_error;

const char *const kNames[IMPACTSPH_MODEL_NQ] = {"D_star_end", "T95_D",   "F_N_mean", "F_N_max",
                                                "F_N_T_max",  "F_N_T_5", "p_N_mean", "p_N_max",
                                                "p_N_T_max",  "p_N_T_5"};
// Table 4 (a, b, c, d, e) in the order of kNames; normalisers U0 = 241 m/s, D0 = 24.7 um,
// mu0 = 11.0 Pa s, rho0 = 2665 kg/m^3.
const double kTable4[IMPACTSPH_MODEL_NQ][5] = {
    {0.807, 0.238, 0.072, -0.205, 0.160},   {0.319, 0.407, 0.094, -0.366, 0.240},
    {1.865, -0.184, 1.263, 0.848, -0.822},  {3.745, -0.379, 0.022, 0.278, -0.596},
    {0.139, 0.416, -0.195, -0.167, 0.468},  {0.520, 0.169, -1.284, -0.864, 0.691},
    {5.629, -0.594, 0.068, 0.560, -1.224},  {12.833, -0.715, 0.137, 0.416, -1.098},
    {0.056, -0.211, -0.716, 0.052, -0.018}, {0.447, 0.225, -0.027, -0.254, 0.486}};
const double kTable4Ref[4] = {241.0, 24.7e-6, 11.0, 2665.0};
const double kSigmaRef = 0.4;  // Table 3 (eq. 18 has no sigma term: Section 4.1 finds no influence)

const char *const kShapeNames[] = {"sphere", "cube-face", "cube-edge-perpendicular",
                                   "cube-edge-parallel", "cube-corner"};

struct PowerLaw {  // q = A theta^B, theta in [lo, hi] deg
  double A, B, lo, hi;
  bool has_cov = false;
  double cov[3] = {NAN, NAN, NAN};  // var(ln A), cov(ln A, B), var(B)
  double s = NAN;                   // residual standard deviation of ln q
  int dof = -1;                     // its degrees of freedom (-1: not given)
};

struct Range {
  double lo = -INFINITY, hi = INFINITY;
  bool single =
      false;  // the fitted runs all had one value (min = max): a dropped exponent holds there
};

}  // namespace

struct impactsph_model {
  double ref[5] = {kTable4Ref[0], kTable4Ref[1], kTable4Ref[2], kTable4Ref[3],
                   kSigmaRef};  // U, D, mu, rho, sigma
  bool has[IMPACTSPH_MODEL_NQ];
  double coef[IMPACTSPH_MODEL_NQ][6];  // a, b, c, d, e, f (f: sigma)
  Range range[5];
  // eq. (18) uncertainty (lines cov18, resid18): covariance of (ln a, b, c, d, e, f), NaN where not
  // fitted
  bool has_cov[IMPACTSPH_MODEL_NQ] = {};
  double cov[IMPACTSPH_MODEL_NQ][6][6];
  double resid_s[IMPACTSPH_MODEL_NQ];     // residual standard deviation of ln phi (NaN: not given)
  int resid_dof[IMPACTSPH_MODEL_NQ];      // -1: not given
  double resolution[IMPACTSPH_MODEL_NQ];  // relative discretisation uncertainty (resolution18; NaN:
                                          // not given)
  bool fitted_file = false;
  std::string source = "built-in";       // "built-in" (Table 4) or the coefficient file's path
  std::map<std::string, PowerLaw> laws;  // key "group/quantity"
};

namespace {

void Builtin(impactsph_model *m) {
  for (int k = 0; k < IMPACTSPH_MODEL_NQ; ++k) {
    m->has[k] = true;
    m->has_cov[k] = false;  // the paper gives no uncertainty for Table 4
    m->resid_s[k] = NAN, m->resid_dof[k] = -1, m->resolution[k] = NAN;
    for (int j = 0; j < 5; ++j) m->coef[k][j] = kTable4[k][j];
    m->coef[k][5] = 0;
  }
  // The paper's fitted range: the sweep of Section 4.1, Table 3 values -50% .. +50%.
  const double t3[5] = {250, 25e-6, 11, 2665, 0.4};
  for (int j = 0; j < 5; ++j) m->range[j] = {0.5 * t3[j] * (1 - 1e-9), 1.5 * t3[j] * (1 + 1e-9)};
  m->laws["sphere/tau_max"] = {16.7, -0.391, 15, 75};    // eq. (20)
  m->laws["cube-face/p_N_max"] = {167, -0.686, 45, 75};  // eq. (21)
  m->laws["cube-face/tau_max"] = {2073, -1.68, 45, 75};  // eq. (21)
}

int Fail(int code, const std::string &msg) {
  g_error = msg;
  return code;
}

int Index(const std::string &q) {
  for (int k = 0; k < IMPACTSPH_MODEL_NQ; ++k)
    if (q == kNames[k]) return k;
  return -1;
}

// The n numbers left on the line, read as strtod reads them ("nan" is a number here); "" or why
// not.
std::string Numbers(std::istringstream &ss, int n, double *v) {
  std::string tok;
  int got = 0;
  while (ss >> tok) {
    char *end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end) return "'" + tok + "' is not a number";
    if (std::isinf(x)) return "'" + tok + "' is not finite";
    if (got < n) v[got] = x;
    ++got;
  }
  if (got != n)
    return "expected " + std::to_string(n) + (n == 1 ? " number" : " numbers") + ", got " +
           std::to_string(got);
  return "";
}

// A symmetric n x n covariance (NaN: a parameter not fitted, its whole row and column): the
// intercept given, variances >= 0, and positive semi-definite (LDL^T of the correlation matrix
// of the given parameters). "" or why not.
std::string CheckCovariance(const double *c, int n, const char *const *param) {
  auto at = [&](int i, int j) { return c[i * n + j]; };
  if (!std::isfinite(at(0, 0)))
    return std::string("the variance of ") + param[0] + " must be given";
  std::vector<int> idx;
  for (int i = 0; i < n; ++i) {
    const double d = at(i, i);
    if (std::isfinite(d) && d < 0)
      return std::string("the variance of ") + param[i] + " is negative";
    if (std::isfinite(d)) idx.push_back(i);
    for (int j = 0; j < n; ++j)
      if (j != i && std::isfinite(at(i, j)) != (std::isfinite(d) && std::isfinite(at(j, j))))
        return std::string("cov(") + param[i] + ", " + param[j] +
               ") must be nan exactly when a variance of the two is nan";
  }
  const int p = (int)idx.size();
  std::vector<double> R(p * p), L(p * p, 0.0), D(p, 0.0);
  for (int a = 0; a < p; ++a)
    for (int b = 0; b < p; ++b) {
      const double ca = at(idx[a], idx[a]), cb = at(idx[b], idx[b]), cab = at(idx[a], idx[b]);
      if (ca == 0 || cb == 0) {
        if (a != b && cab != 0)
          return std::string("cov(") + param[idx[a]] + ", " + param[idx[b]] +
                 ") is not 0 beside a zero variance";
        R[a * p + b] = a == b ? 1 : 0;
      } else {
        R[a * p + b] = cab / std::sqrt(ca * cb);
      }
    }
  for (int a = 0; a < p; ++a) {
    double d = R[a * p + a];
    for (int k = 0; k < a; ++k) d -= L[a * p + k] * L[a * p + k] * D[k];
    if (d < -1e-9) return "not positive semi-definite (not a covariance matrix)";
    D[a] = d;
    L[a * p + a] = 1;
    for (int b = a + 1; b < p; ++b) {
      double x = R[b * p + a];
      for (int k = 0; k < a; ++k) x -= L[b * p + k] * L[a * p + k] * D[k];
      L[b * p + a] = d > 1e-12 ? x / d : 0;
    }
  }
  return "";
}

int Load(impactsph_model *m, const char *file) {
  std::ifstream in(file);
  if (!in)
    return Fail(IMPACTSPH_MODEL_ERR_FILE, std::string("cannot read coefficient file ") + file);
  const char *vars[5] = {"U0", "D0", "mu", "rho", "sigma"};
  bool any_eq18 = false;
  std::string line;
  int lineno = 0;
  bool file_eq18[IMPACTSPH_MODEL_NQ] = {};
  std::map<std::string, int> seen;  // "key/quantity" of the uncertainty lines: line number
  std::map<std::string, bool> file_laws;
  std::map<std::string, PowerLaw> pending;  // covpowerlaw / residpowerlaw, attached at the end
  while (std::getline(in, line)) {
    ++lineno;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream ss(line);
    std::string key;
    if (!(ss >> key)) continue;
    auto bad = [&](const std::string &why) {
      return Fail(IMPACTSPH_MODEL_ERR_FORMAT,
                  std::string(file) + ":" + std::to_string(lineno) + ": " + why);
    };
    if (key == "ref") {
      std::string v;
      double x;
      while (ss >> v >> x) {
        int j = -1;
        for (int i = 0; i < 5; ++i)
          if (v == vars[i]) j = i;
        if (j < 0 || !(x > 0))
          return bad("ref: expected U0|D0|mu|rho|sigma and a value > 0, got " + v);
        m->ref[j] = x;
      }
    } else if (key == "range") {
      std::string v;
      double lo, hi;
      if (!(ss >> v >> lo >> hi)) return bad("range: expected <variable> <min> <max>");
      int j = -1;
      for (int i = 0; i < 5; ++i)
        if (v == vars[i]) j = i;
      if (j < 0 || !(lo <= hi)) return bad("range: unknown variable " + v + " or min > max");
      m->range[j] = {lo * (1 - 1e-9), hi * (1 + 1e-9), lo == hi};
    } else if (key == "eq18") {
      std::string q;
      double c[6];
      if (!(ss >> q >> c[0] >> c[1] >> c[2] >> c[3] >> c[4] >> c[5]))
        return bad("eq18: expected <quantity> a b c d e f");
      const int k = Index(q);
      if (k < 0) return bad("eq18: unknown quantity " + q);
      if (!any_eq18) {  // a fitted set replaces Table 4 as a whole
        for (int i = 0; i < IMPACTSPH_MODEL_NQ; ++i) m->has[i] = false;
        any_eq18 = true;
      }
      m->has[k] = true;
      file_eq18[k] = true;
      for (int j = 0; j < 6; ++j) m->coef[k][j] = c[j];
    } else if (key == "cov18" || key == "resid18" || key == "resolution18") {
      std::string q;
      if (!(ss >> q)) return bad(key + ": expected <quantity> and numbers");
      const int k = Index(q);
      if (k < 0) return bad(key + ": unknown quantity " + q);
      if (seen.count(key + "/" + q))
        return bad(key + ": a second line for " + q + " (the first at line " +
                   std::to_string(seen[key + "/" + q]) + ")");
      seen[key + "/" + q] = lineno;
      if (key == "cov18") {
        double t[21], c[36];
        std::string why = Numbers(ss, 21, t);
        if (!why.empty())
          return bad(
              "cov18 " + q + ": " + why +
              " (the upper triangle of the 6 x 6 covariance of ln a, b, c, d, e, f, row by row)");
        for (int i = 0, n = 0; i < 6; ++i)
          for (int j = i; j < 6; ++j, ++n) c[i * 6 + j] = c[j * 6 + i] = t[n];
        static const char *const param[6] = {"ln a", "b", "c", "d", "e", "f"};
        why = CheckCovariance(c, 6, param);
        if (!why.empty()) return bad("cov18 " + q + ": " + why);
        m->has_cov[k] = true;
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) m->cov[k][i][j] = c[i * 6 + j];
      } else if (key == "resolution18") {
        double r;
        const std::string why = Numbers(ss, 1, &r);
        if (!why.empty() || !(r >= 0))
          return bad("resolution18 " + q +
                     ": expected <quantity> u_rel (a relative standard uncertainty >= 0)" +
                     (why.empty() ? "" : ": " + why));
        m->resolution[k] = r;
      } else {
        double t[2];
        const std::string why = Numbers(ss, 2, t);
        if (!why.empty() || !(std::isnan(t[0]) || t[0] >= 0) ||
            !(t[1] >= 0 && t[1] == std::floor(t[1])))
          return bad("resid18 " + q +
                     ": expected <quantity> s dof (s >= 0 or nan, dof an integer >= 0)" +
                     (why.empty() ? "" : ": " + why));
        m->resid_s[k] = t[0], m->resid_dof[k] = (int)t[1];
      }
    } else if (key == "powerlaw") {
      std::string g, q;
      PowerLaw p;
      if (!(ss >> g >> q >> p.A >> p.B >> p.lo >> p.hi))
        return bad("powerlaw: expected <group> <quantity> A B theta_min theta_max");
      m->laws[g + "/" + q] = p;
      file_laws[g + "/" + q] = true;
    } else if (key == "covpowerlaw" || key == "residpowerlaw") {
      std::string g, q;
      if (!(ss >> g >> q)) return bad(key + ": expected <group> <quantity> and numbers");
      const std::string id = g + "/" + q;
      if (seen.count(key + "/" + id))
        return bad(key + ": a second line for " + g + " " + q + " (the first at line " +
                   std::to_string(seen[key + "/" + id]) + ")");
      seen[key + "/" + id] = lineno;
      PowerLaw &p = pending[id];
      if (key == "covpowerlaw") {
        double t[3];
        std::string why = Numbers(ss, 3, t);
        if (!why.empty())
          return bad("covpowerlaw " + g + " " + q + ": " + why +
                     " (var(ln A) cov(ln A, B) var(B))");
        const double c[4] = {t[0], t[1], t[1], t[2]};
        static const char *const param[2] = {"ln A", "B"};
        why = CheckCovariance(c, 2, param);
        if (!why.empty()) return bad("covpowerlaw " + g + " " + q + ": " + why);
        p.has_cov = true;
        for (int i = 0; i < 3; ++i) p.cov[i] = t[i];
      } else {
        double t[2];
        const std::string why = Numbers(ss, 2, t);
        if (!why.empty() || !(std::isnan(t[0]) || t[0] >= 0) ||
            !(t[1] >= 0 && t[1] == std::floor(t[1])))
          return bad("residpowerlaw " + g + " " + q +
                     ": expected <group> <quantity> s dof (s >= 0 or nan, dof an integer >= 0)" +
                     (why.empty() ? "" : ": " + why));
        p.s = t[0], p.dof = (int)t[1];
      }
    } else {
      return bad("unknown line '" + key +
                 "' (allowed: ref, range, eq18, cov18, resid18, resolution18, powerlaw, "
                 "covpowerlaw, residpowerlaw)");
    }
  }
  // an uncertainty belongs to the coefficients of the same file
  for (const auto &kv : seen) {
    const size_t slash = kv.first.find('/');
    const std::string key = kv.first.substr(0, slash), what = kv.first.substr(slash + 1);
    const bool eq18 = key == "cov18" || key == "resid18" || key == "resolution18";
    if (eq18 ? !file_eq18[Index(what)] : !file_laws.count(what)) {
      std::string shown = what;
      if (!eq18) shown[shown.find('/')] = ' ';
      return Fail(IMPACTSPH_MODEL_ERR_FORMAT,
                  std::string(file) + ":" + std::to_string(kv.second) + ": " + key + " " + shown +
                      ": no " + (eq18 ? "eq18" : "powerlaw") + " line for it in this file");
    }
  }
  for (const auto &kv : pending) {
    PowerLaw &p = m->laws[kv.first];
    p.has_cov = kv.second.has_cov, p.s = kv.second.s, p.dof = kv.second.dof;
    for (int i = 0; i < 3; ++i) p.cov[i] = kv.second.cov[i];
  }
  m->fitted_file = true;
  m->source = file;
  return IMPACTSPH_MODEL_OK;
}

// ---- named coefficient sets
const char *const kBuiltinName = "table4";
const char *const kEnvPath = "IMPACTSPH_COEFFICIENTS_PATH";

struct SearchDir {
  std::string path, origin;
};

bool IsDir(const std::string &p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool IsFile(const std::string &p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string RealPath(const std::string &p) {  // "" if it does not exist
  char *r = realpath(p.c_str(), nullptr);
  const std::string s = r ? r : "";
  std::free(r);
  return s;
}

// The file of the binary (executable or shared library) that holds this code; "" if unknown.
std::string CodePath() {
#ifdef IMPACTSPH_MODEL_HAVE_DLADDR
  static const int anchor = 0;
  Dl_info info;
  if (dladdr(&anchor, &info) && info.dli_fname && std::strchr(info.dli_fname, '/')) {
    const std::string p = RealPath(info.dli_fname);
    if (!p.empty()) return p;
  }
#endif
#ifdef __linux__
  return RealPath("/proc/self/exe");
#else
  return "";
#endif
}

// In order: each entry of IMPACTSPH_COEFFICIENTS_PATH; then, for an installed binary (its
// ../share/impactsph/coefficients exists), that directory, else the build tree's
// share/impactsph/coefficients; last the configured install prefix's. Duplicates once.
std::vector<SearchDir> SearchDirs() {
  std::vector<SearchDir> dirs;
  if (const char *env = std::getenv(kEnvPath)) {
    std::stringstream ss(env);
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty()) dirs.push_back({d, kEnvPath});
  }
  const std::string code = CodePath();
  bool installed = false;
  if (!code.empty()) {
    const std::string rel =
        RealPath(code.substr(0, code.rfind('/') + 1) + IMPACTSPH_MODEL_COEFFICIENTS_REL);
    if (!rel.empty() && IsDir(rel)) {
      dirs.push_back({rel, "install prefix of " + code});
      installed = true;
    }
  }
#ifdef IMPACTSPH_MODEL_BUILD_COEFFICIENTS
  if (!installed) dirs.push_back({IMPACTSPH_MODEL_BUILD_COEFFICIENTS, "build tree"});
#else
  (void)installed;
#endif
#ifdef IMPACTSPH_MODEL_INSTALL_COEFFICIENTS
  dirs.push_back({IMPACTSPH_MODEL_INSTALL_COEFFICIENTS, "install prefix"});
#endif
  std::vector<SearchDir> unique;
  std::set<std::string> seen;
  for (auto &d : dirs) {
    const std::string real = RealPath(d.path);
    if (seen.insert(real.empty() ? d.path : real).second) unique.push_back(d);
  }
  return unique;
}

// NAME -> file of the available sets, in search order (the first of a name wins; "table4" is
// the built-in set and cannot be shadowed).
std::vector<std::pair<std::string, std::string>> AvailableSets(const std::vector<SearchDir> &dirs) {
  std::vector<std::pair<std::string, std::string>> sets = {{kBuiltinName, "built-in"}};
  std::set<std::string> names = {kBuiltinName};
  for (const SearchDir &d : dirs) {
    std::vector<std::pair<std::string, std::string>> here;
    if (DIR *dp = opendir(d.path.c_str())) {
      while (const dirent *e = readdir(dp)) {
        const std::string f = e->d_name, path = d.path + "/" + f;
        if (f.size() > 4 && f.compare(f.size() - 4, 4, ".txt") == 0 && IsFile(path))
          here.push_back({f.substr(0, f.size() - 4), path});
      }
      closedir(dp);
    }
    std::sort(here.begin(), here.end());
    for (auto &h : here)
      if (names.insert(h.first).second) sets.push_back(h);
  }
  return sets;
}

bool IsFileName(const std::string &s) {
  return s.find('/') != std::string::npos ||
         (s.size() >= 4 && s.compare(s.size() - 4, 4, ".txt") == 0);
}

size_t Copy(const std::string &s, char *buf, size_t n) {
  if (buf && n) std::snprintf(buf, n, "%s", s.c_str());
  return s.size();
}

const PowerLaw *Law(const impactsph_model *m, int shape, const char *q) {
  auto it = m->laws.find(std::string(kShapeNames[shape]) + "/" + q);
  return it == m->laws.end() ? nullptr : &it->second;
}

}  // namespace

extern "C" {

int impactsph_model_create(const char *file, impactsph_model **model) {
  *model = nullptr;
  auto *m = new impactsph_model;
  Builtin(m);
  if (file && *file) {
    const int rc = Load(m, file);
    if (rc != IMPACTSPH_MODEL_OK) {
      delete m;
      return rc;
    }
  }
  *model = m;
  return IMPACTSPH_MODEL_OK;
}

int impactsph_model_create_named(const char *name_or_file, impactsph_model **model) {
  *model = nullptr;
  const std::string s = name_or_file ? name_or_file : "";
  if (s.empty() || s == kBuiltinName) return impactsph_model_create(nullptr, model);
  if (IsFileName(s)) return impactsph_model_create(s.c_str(), model);
  const std::vector<SearchDir> dirs = SearchDirs();
  for (const SearchDir &d : dirs) {
    const std::string p = d.path + "/" + s + ".txt";
    if (IsFile(p)) return impactsph_model_create(p.c_str(), model);
  }
  std::string searched, available;
  for (const SearchDir &d : dirs)
    searched += (searched.empty() ? "" : ", ") + d.path + " (" + d.origin +
                (IsDir(d.path) ? "" : ", absent") + ")";
  for (auto &a : AvailableSets(dirs)) available += (available.empty() ? "" : ", ") + a.first;
  return Fail(IMPACTSPH_MODEL_ERR_NAME,
              "no coefficient set named '" + s + "': looked for " + s + ".txt in " +
                  (searched.empty() ? std::string("no directory") : searched) +
                  "; available: " + available +
                  " (a file is named by a path with a '/' or ending in .txt; more directories: " +
                  kEnvPath + ", colon-separated)");
}

size_t impactsph_model_coefficients_path(char *buf, size_t n) {
  std::string s;
  for (const SearchDir &d : SearchDirs())
    s += d.path + "\t" + d.origin + (IsDir(d.path) ? "" : ", absent") + "\n";
  return Copy(s, buf, n);
}

size_t impactsph_model_list_coefficients(char *buf, size_t n) {
  std::string s;
  for (auto &a : AvailableSets(SearchDirs())) s += a.first + "\t" + a.second + "\n";
  return Copy(s, buf, n);
}

const char *impactsph_model_source(const impactsph_model *model) {
  return model ? model->source.c_str() : nullptr;
}

void impactsph_model_destroy(impactsph_model *model) { delete model; }

int impactsph_model_evaluate(const impactsph_model *m, const impactsph_model_input *in,
                             impactsph_model_output *o) {
  if (!m || !in || !o)
    return Fail(IMPACTSPH_MODEL_ERR_INPUT, "impactsph_model_evaluate: null argument");
  const double x[5] = {in->U, in->D, in->mu, in->rho, in->sigma};
  const char *what[5] = {"U [m/s]", "D [m]", "mu [Pa s]", "rho [kg/m^3]", "sigma [N/m]"};
  for (int j = 0; j < 5; ++j)
    if (!(x[j] > 0) || !std::isfinite(x[j]))
      return Fail(IMPACTSPH_MODEL_ERR_INPUT,
                  std::string(what[j]) + " must be > 0 and finite, got " + std::to_string(x[j]));
  if (!(in->theta_deg >= 0 && in->theta_deg < 90))
    return Fail(IMPACTSPH_MODEL_ERR_INPUT,
                "theta_i must be in [0, 90) deg, got " + std::to_string(in->theta_deg));
  if (in->shape < 0 || in->shape > 4)
    return Fail(IMPACTSPH_MODEL_ERR_INPUT,
                "shape must be 0 (sphere) .. 4 (cube corner), got " + std::to_string(in->shape));
  std::memset(o, 0, sizeof *o);
  for (int j = 0; j < 5; ++j)
    if (x[j] < m->range[j].lo || x[j] > m->range[j].hi) o->out_of_range |= 1 << j;
  if (in->shape != IMPACTSPH_SHAPE_SPHERE) o->out_of_range |= IMPACTSPH_RANGE_SHAPE;

  // eq. (18) with u = U0, the total speed: Section 4.4 finds D*_end and p_N*,max (scaled with
  // U_N0 U0, eq. 17) nearly independent of theta_i at fixed U0.
  double v[IMPACTSPH_MODEL_NQ];
  for (int k = 0; k < IMPACTSPH_MODEL_NQ; ++k) {
    if (!m->has[k]) {
      v[k] = NAN;
      continue;
    }
    const double *c = m->coef[k];
    double p = c[0];
    for (int j = 0; j < 5; ++j)
      if (c[j + 1] != 0) p *= std::pow(x[j] / m->ref[j], c[j + 1]);
    v[k] = p;
  }
  const double th = in->theta_deg;
  auto apply =
      [&](const char *q,
          double *val) {  // a power law in theta_i (eqs. 20-21) replaces the value in its range
        const PowerLaw *L = Law(m, in->shape, q);
        if (!L || th <= 0) return false;
        if (th < L->lo * (1 - 1e-9) || th > L->hi * (1 + 1e-9))
          o->out_of_range |= IMPACTSPH_RANGE_THETA;
        *val = L->A * std::pow(th, L->B);
        return true;
      };
  apply("p_N_max", &v[7]);
  apply("D_star_end", &v[0]);
  o->D_star_end = v[0], o->T95_D = v[1], o->F_N_mean = v[2], o->F_N_max = v[3], o->F_N_T_max = v[4],
  o->F_N_T_5 = v[5];
  o->p_N_mean = v[6], o->p_N_max = v[7], o->p_N_T_max = v[8], o->p_N_T_5 = v[9];
  o->tau_max = NAN;
  if (th > 0) apply("tau_max", &o->tau_max);
  o->L_star_end = NAN;
  if (th > 0 && !apply("L_star_end", &o->L_star_end)) {
    // Section 4.4: sphere ~0.6 for theta <= 45, ~0.48 for theta >= 60 (linear in between);
    // corner ~0.60; edges and face between 0.4 and 0.7 (no value given).
    if (in->shape == IMPACTSPH_SHAPE_SPHERE)
      o->L_star_end = th <= 45 ? 0.6 : th >= 60 ? 0.48 : 0.6 + (0.48 - 0.6) * (th - 45) / 15;
    else if (in->shape == IMPACTSPH_SHAPE_CUBE_CORNER)
      o->L_star_end = 0.60;
  }

  // dimensional: m0 = rho pi D^3/6, F = F* m0 U_N0 U0 / D0 (eq. 16), p = p* m0 U_N0 U0 / D0^3 (eq.
  // 17)
  const double U = in->U, D = in->D, t = th * M_PI / 180;
  const double UN = U * std::cos(t), UT = U * std::sin(t), m0 = in->rho * M_PI * D * D * D / 6;
  const double Fs = m0 * UN * U / D, ps = m0 * UN * U / (D * D * D),
               tau_s = m0 * UT * U / (D * D * D), ts = D / U;
  o->contact_diameter = o->D_star_end * D;
  o->F_N_max_N = o->F_N_max * Fs, o->F_N_mean_N = o->F_N_mean * Fs;
  o->p_N_max_Pa = o->p_N_max * ps, o->p_N_mean_Pa = o->p_N_mean * ps;
  o->tau_max_Pa = o->tau_max * tau_s;
  o->slip = th > 0 ? o->L_star_end * D * std::tan(t) : 0;  // eq. (19)
  o->T95_D_s = o->T95_D * ts, o->F_N_T_max_s = o->F_N_T_max * ts, o->F_N_T_5_s = o->F_N_T_5 * ts;
  o->p_N_T_max_s = o->p_N_T_max * ts, o->p_N_T_5_s = o->p_N_T_5 * ts;
  return IMPACTSPH_MODEL_OK;
}

const char *impactsph_model_quantity_name(int k) {
  return k >= 0 && k < IMPACTSPH_MODEL_NQ ? kNames[k] : nullptr;
}

double impactsph_model_quantity_value(const impactsph_model_output *o, int k) {
  const double v[IMPACTSPH_MODEL_NQ] = {o->D_star_end, o->T95_D,   o->F_N_mean, o->F_N_max,
                                        o->F_N_T_max,  o->F_N_T_5, o->p_N_mean, o->p_N_max,
                                        o->p_N_T_max,  o->p_N_T_5};
  return k >= 0 && k < IMPACTSPH_MODEL_NQ ? v[k] : NAN;
}

const char *impactsph_model_last_error(void) { return g_error.c_str(); }

size_t impactsph_model_range_message(const impactsph_model *m, const impactsph_model_input *in,
                                     char *buf, size_t n) {
  impactsph_model_output o;
  std::string s;
  if (impactsph_model_evaluate(m, in, &o) != IMPACTSPH_MODEL_OK) {
    s = g_error;
  } else {
    const char *names[5] = {"U", "D", "mu", "rho", "sigma"},
               *units[5] = {"m/s", "m", "Pa s", "kg/m^3", "N/m"};
    const double x[5] = {in->U, in->D, in->mu, in->rho, in->sigma};
    char line[256];
    for (int j = 0; j < 5; ++j)
      if (o.out_of_range & (1 << j)) {
        std::snprintf(line, sizeof line, "%s = %g %s outside the fitted range [%g, %g]; ", names[j],
                      x[j], units[j], m->range[j].lo / (1 - 1e-9), m->range[j].hi / (1 + 1e-9));
        s += line;
      }
    if (o.out_of_range & IMPACTSPH_RANGE_THETA)
      s += "theta_i outside the range of a power law in theta_i (eqs. 20-21); ";
    if (o.out_of_range & IMPACTSPH_RANGE_SHAPE)
      s += "eq. (18) was fitted on spheres, applied here to a cube; ";
  }
  if (buf && n) std::snprintf(buf, n, "%s", s.c_str());
  return s.size();
}

int impactsph_model_table4(int k, double coef[5]) {
  if (k < 0 || k >= IMPACTSPH_MODEL_NQ) return IMPACTSPH_MODEL_ERR_INPUT;
  for (int j = 0; j < 5; ++j) coef[j] = kTable4[k][j];
  return IMPACTSPH_MODEL_OK;
}

void impactsph_model_table4_reference(double ref[4]) {
  for (int j = 0; j < 4; ++j) ref[j] = kTable4Ref[j];
}

const char *impactsph_model_quantity_unit(int k) {
  static const char *const units[IMPACTSPH_MODEL_NQ_ALL] = {"m",  "s",  "N", "N", "s",  "s",
                                                            "Pa", "Pa", "s", "s", "Pa", "m"};
  return k >= 0 && k < IMPACTSPH_MODEL_NQ_ALL ? units[k] : nullptr;
}

int impactsph_model_evaluate_uncertainty(const impactsph_model *m, const impactsph_model_input *in,
                                         int k, int kind, impactsph_model_uncertainty *u) {
  if (!m || !in || !u)
    return Fail(IMPACTSPH_MODEL_ERR_INPUT, "impactsph_model_evaluate_uncertainty: null argument");
  if (k < 0 || k >= IMPACTSPH_MODEL_NQ_ALL)
    return Fail(IMPACTSPH_MODEL_ERR_INPUT,
                "impactsph_model_evaluate_uncertainty: output index must be in [0, 12), got " +
                    std::to_string(k));
  if (kind != IMPACTSPH_UNCERTAINTY_CONFIDENCE && kind != IMPACTSPH_UNCERTAINTY_PREDICTION)
    return Fail(IMPACTSPH_MODEL_ERR_INPUT,
                "impactsph_model_evaluate_uncertainty: kind must be "
                "IMPACTSPH_UNCERTAINTY_CONFIDENCE (0) or "
                "IMPACTSPH_UNCERTAINTY_PREDICTION (1), got " +
                    std::to_string(kind));
  impactsph_model_output o;
  const int rc = impactsph_model_evaluate(m, in, &o);
  if (rc != IMPACTSPH_MODEL_OK) return rc;
  const double si[IMPACTSPH_MODEL_NQ_ALL] = {
      o.contact_diameter, o.T95_D_s,    o.F_N_mean_N,  o.F_N_max_N, o.F_N_T_max_s, o.F_N_T_5_s,
      o.p_N_mean_Pa,      o.p_N_max_Pa, o.p_N_T_max_s, o.p_N_T_5_s, o.tau_max_Pa,  o.slip};
  u->value = k == IMPACTSPH_MODEL_TAU_MAX      ? o.tau_max
             : k == IMPACTSPH_MODEL_L_STAR_END ? o.L_star_end
                                               : impactsph_model_quantity_value(&o, k);
  u->value_si = si[k];
  u->u_ln_fit = u->s_ln_residual = u->u_rel_resolution = u->u_rel = u->u = u->u_si = NAN;
  u->dof = -1;
  u->included = 0;
  // the law that gave the value, as impactsph_model_evaluate chose it
  static const char *const law_name[IMPACTSPH_MODEL_NQ_ALL] = {
      "D_star_end", nullptr,   nullptr, nullptr, nullptr,   nullptr,
      nullptr,      "p_N_max", nullptr, nullptr, "tau_max", "L_star_end"};
  const double th = in->theta_deg;
  const PowerLaw *L = law_name[k] && th > 0 ? Law(m, in->shape, law_name[k]) : nullptr;
  if (L) {  // q = A theta^B: g = (1, ln theta)
    if (L->has_cov) {
      const double t = std::log(th), v = L->cov[0] + 2 * t * L->cov[1] + t * t * L->cov[2];
      u->u_ln_fit = std::sqrt(std::max(v, 0.0));
    }
    u->s_ln_residual = L->s, u->dof = L->dof;
  } else if (k < IMPACTSPH_MODEL_NQ && m->has[k]) {  // eq. (18): g = (1, ln(x_j / x0_j))
    const double x[5] = {in->U, in->D, in->mu, in->rho, in->sigma};
    double g[6] = {1, 0, 0, 0, 0, 0};
    for (int j = 0; j < 5; ++j) g[j + 1] = std::log(x[j] / m->ref[j]);
    if (m->has_cov[k]) {
      bool known = true;
      for (int j = 1; j < 6; ++j)  // an exponent not fitted: known only where the runs were (one
                                   // value, the input there)
        if (std::isnan(m->cov[k][j][j]) && g[j] != 0) {
          const Range &r = m->range[j - 1];
          if (r.single && x[j - 1] >= r.lo && x[j - 1] <= r.hi)
            g[j] = 0;
          else
            known = false;
        }
      double v = 0;
      for (int i = 0; i < 6 && known; ++i)
        for (int j = 0; j < 6; ++j)
          if (g[i] != 0 && g[j] != 0) v += g[i] * g[j] * m->cov[k][i][j];
      if (known) u->u_ln_fit = std::sqrt(std::max(v, 0.0));
    }
    u->s_ln_residual = m->resid_s[k], u->dof = m->resid_dof[k];
    u->u_rel_resolution = m->resolution[k];
  }
  if (std::isfinite(u->u_ln_fit) && std::isfinite(u->value) &&
      (kind == IMPACTSPH_UNCERTAINTY_CONFIDENCE || std::isfinite(u->s_ln_residual))) {
    double v = u->u_ln_fit * u->u_ln_fit;
    u->included = IMPACTSPH_UNCERTAINTY_FIT;
    if (kind == IMPACTSPH_UNCERTAINTY_PREDICTION)
      v += u->s_ln_residual * u->s_ln_residual, u->included |= IMPACTSPH_UNCERTAINTY_RESIDUAL;
    if (std::isfinite(u->u_rel_resolution))
      v += u->u_rel_resolution * u->u_rel_resolution,
          u->included |= IMPACTSPH_UNCERTAINTY_RESOLUTION;
    u->u_rel = std::sqrt(v);
    u->u = u->u_rel * std::fabs(u->value);
    u->u_si = u->u_rel * std::fabs(u->value_si);
  }
  return IMPACTSPH_MODEL_OK;
}

}  // extern "C"
