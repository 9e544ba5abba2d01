// SPDX-License-Identifier: BSD-2-Clause
#include "fit.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

namespace impactsph::fit {

PowerLawFit FitPowerLaw(const Eigen::MatrixXd &X, const Eigen::VectorXd &y,
                        const std::vector<std::string> &names) {
  PowerLawFit f;
  const int n = (int)X.rows(), k = (int)X.cols();
  f.names = names;
  f.n = n;
  f.beta = Eigen::VectorXd::Zero(k + 1);
  f.se = Eigen::VectorXd::Constant(k + 1, NAN);
  f.cov = Eigen::MatrixXd::Constant(k + 1, k + 1, NAN);
  f.used.assign(k, false);
  Eigen::VectorXd ly = y.array().log().matrix();
  Eigen::MatrixXd L = X.array().log().matrix();
  // Columns one at a time: keep a column only if it raises the rank of [1, kept columns].
  std::vector<int> keep;
  Eigen::MatrixXd A = Eigen::MatrixXd::Ones(n, 1);
  for (int j = 0; j < k; ++j) {
    const double spread = n ? L.col(j).maxCoeff() - L.col(j).minCoeff() : 0;
    if (!(spread > 1e-12)) {
      f.notes.push_back(names[j] + " not varied: exponent dropped");
      continue;
    }
    Eigen::MatrixXd B(n, A.cols() + 1);
    B << A, L.col(j);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(B);
    qr.setThreshold(1e-10);
    if (qr.rank() < B.cols()) {
      f.notes.push_back(names[j] + " varies together with other variables: exponent dropped");
      continue;
    }
    A = B;
    keep.push_back(j);
    f.used[j] = true;
  }
  const int p = (int)A.cols();
  f.dof = n - p;
  if (n < p) {
    f.notes.push_back("fewer rows than parameters: no fit");
    f.fitted = Eigen::VectorXd::Constant(n, NAN);
    return f;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::VectorXd b = qr.solve(ly);
  const Eigen::VectorXd res = ly - A * b;
  const double rss = res.squaredNorm(), tss = (ly.array() - ly.mean()).square().sum();
  f.r2 = tss > 0 ? 1 - rss / tss : (rss == 0 ? 1.0 : NAN);
  Eigen::VectorXd se = Eigen::VectorXd::Constant(p, NAN);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(p, p, NAN);
  if (f.dof > 0) {  // cov = s^2 (A^T A)^-1, s^2 = RSS / (n - p)
    const Eigen::MatrixXd inv = (A.transpose() * A).inverse();
    const double s2 = rss / f.dof;
    for (int i = 0; i < p; ++i) se[i] = std::sqrt(s2 * inv(i, i));
    for (int i = 0; i < p; ++i)
      for (int j = i; j < p; ++j) cov(i, j) = cov(j, i) = s2 * inv(i, j);  // symmetric to the bit
    f.s = std::sqrt(s2);
  }
  // parameter i of A (0: intercept, i > 0: the variable keep[i - 1]) is parameter full[i] of beta
  std::vector<int> full(1, 0);
  for (int j : keep) full.push_back(j + 1);
  for (int i = 0; i < p; ++i) {
    f.beta[full[i]] = b[i];
    f.se[full[i]] = se[i];
    for (int j = 0; j < p; ++j) f.cov(full[i], full[j]) = cov(i, j);
  }
  f.fitted = (A * b).array().exp().matrix();
  f.max_rel_dev = 0;
  f.within5 = 0;
  for (int i = 0; i < n; ++i) {
    const double d = std::fabs(f.fitted[i] / y[i] - 1);
    f.max_rel_dev = std::max(f.max_rel_dev, d);
    if (d <= 0.05) ++f.within5;
  }
  return f;
}

namespace {
std::vector<std::string> SplitCSV(const std::string &line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.push_back(cur), cur.clear();
    else if (c != '\r')
      cur += c;
  }
  out.push_back(cur);
  return out;
}

// The names and units ("schema:unitText") of the columns of a table's sidecar PATH-metadata.json
// (core/csv_table.hpp), in order; false when there is no sidecar. A minimal reading of its JSON:
// the strings and punctuation in order, a string followed by ':' a key, a "name" key a new column.
bool ReadSidecar(const std::string &meta, std::vector<std::string> *names,
                 std::vector<std::string> *units, std::string *error) {
  std::ifstream in(meta);
  if (!in) return false;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::pair<char, std::string>> tok;  // ('"', string) or (punctuation, "")
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      std::string v;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\' && i + 1 < text.size()) {
          const char e = text[++i];
          if (e == 'u') {  // \uXXXX: ASCII as itself (the writer escapes only control characters)
            const unsigned code =
                i + 4 < text.size()
                    ? (unsigned)std::strtoul(text.substr(i + 1, 4).c_str(), nullptr, 16)
                    : 0;
            v += code < 0x80 ? (char)code : '?';
            i += 4;
          } else {
            v += e == 'n'   ? '\n'
                 : e == 't' ? '\t'
                 : e == 'r' ? '\r'
                 : e == 'b' ? '\b'
                 : e == 'f' ? '\f'
                            : e;
          }
        } else {
          v += text[i];
        }
      }
      tok.push_back({'"', v});
    } else if (c && std::strchr("{}[]:,", c)) {
      tok.push_back({c, ""});
    }
  }
  for (size_t k = 0; k + 2 < tok.size(); ++k) {
    if (tok[k].first != '"' || tok[k + 1].first != ':' || tok[k + 2].first != '"') continue;
    if (tok[k].second == "name") {
      names->push_back(tok[k + 2].second);
      units->push_back("");
    } else if (tok[k].second == "schema:unitText" && !units->empty()) {
      units->back() = tok[k + 2].second;
    }
  }
  if (names->empty()) {
    *error = meta + ": no column names (not the CSV on the Web metadata of a table)";
    return false;
  }
  return true;
}
}  // namespace

bool ReadTable(const std::string &path, Table *t, std::string *error) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    *error = path + " is a directory, not a CSV file";
    return false;
  }
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read " + path;
    return false;
  }
  std::string line;
  if (!std::getline(in, line)) {
    *error = path + " is empty";
    return false;
  }
  bool bracketed = false;  // the earlier form name[unit]
  for (const std::string &h : SplitCSV(line)) {
    const size_t b = h.find('[');
    bracketed = bracketed || b != std::string::npos;
    t->columns.push_back(b == std::string::npos ? h : h.substr(0, b));
    t->units.push_back(b == std::string::npos ? "" : h.substr(b + 1, h.size() - b - 2));
  }
  // a header of names: the units from the sidecar, when there is one, which must describe these
  // columns
  std::vector<std::string> names, units;
  std::string sidecar_error;
  const std::string meta = path + "-metadata.json";
  if (ReadSidecar(meta, &names, &units, &sidecar_error)) {
    if (names != t->columns) {
      std::string a, b;
      for (const std::string &n : names) a += (a.empty() ? "" : ",") + n;
      for (const std::string &n : t->columns) b += (b.empty() ? "" : ",") + n;
      *error = meta + " describes the columns " + a + "; " + path + " has " + b;
      return false;
    }
    if (!bracketed) t->units = units;
  } else if (!sidecar_error.empty()) {
    *error = sidecar_error;
    return false;
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto r = SplitCSV(line);
    if (r.size() != t->columns.size()) {
      *error = path + ": a row has " + std::to_string(r.size()) + " fields, the header " +
               std::to_string(t->columns.size());
      return false;
    }
    t->rows.push_back(r);
  }
  return true;
}

int Table::Column(const std::string &name) const {
  for (size_t j = 0; j < columns.size(); ++j)
    if (columns[j] == name) return (int)j;
  return -1;
}

double Table::Number(size_t row, int col) const {
  if (col < 0) return NAN;
  const std::string &s = rows[row][col];
  char *end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return (end == s.c_str() || *end) ? NAN : v;
}

}  // namespace impactsph::fit
