// SPDX-License-Identifier: BSD-2-Clause
// Least squares on logarithms for the power laws of eq. (18) and eqs. (20)-(21) (Eigen).
#pragma once

#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

namespace impactsph::fit {

// ln y = beta_0 + sum_j beta_j ln x_j. A column that never varies, or that is a linear
// combination of the intercept and earlier columns, is dropped (beta_j = 0, se_j = NaN, noted).
struct PowerLawFit {
  std::vector<std::string> names;  // the k variables
  Eigen::VectorXd beta;            // 1 + k: ln a, exponents (0 where dropped)
  Eigen::VectorXd se;  // standard errors of beta (NaN: dropped, or no degree of freedom)
  Eigen::MatrixXd
      cov;         // (1 + k) x (1 + k) covariance of beta, s^2 (A^T A)^-1 over the kept columns A;
                   // NaN in the row and column of a dropped variable, all NaN when dof = 0
  double s = NAN;  // residual standard deviation of ln y, sqrt(RSS / dof) (NaN when dof = 0)
  std::vector<bool> used;          // k: the variable took part in the fit
  std::vector<std::string> notes;  // why a variable was dropped
  int n = 0, dof = 0;              // rows, n - parameters
  double r2 = NAN;                 // on ln y
  double max_rel_dev = NAN;        // max |fit / y - 1| over the rows
  int within5 = 0;                 // rows with |fit / y - 1| <= 5%
  Eigen::VectorXd fitted;          // n: the fit at each row (not logarithmic)
  double a() const { return std::exp(beta[0]); }
  double se_a() const { return a() * se[0]; }  // delta method
};

// X: n x k values of the variables already divided by their normalisers (> 0); y: n values (> 0).
PowerLawFit FitPowerLaw(const Eigen::MatrixXd &X, const Eigen::VectorXd &y,
                        const std::vector<std::string> &names);

// A CSV table as the study runner, the application (impact.csv) and impactsph-fit write it: a
// header of names with the units in the sidecar PATH-metadata.json beside it (core/csv_table.hpp),
// or the earlier header "name[unit],..." (no sidecar needed). A sidecar that names other columns is
// an error.
struct Table {
  std::vector<std::string> columns;  // names without [unit]
  std::vector<std::string> units;    // "" where neither the header nor a sidecar gives one
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string &name) const;  // -1 if absent
  double Number(size_t row, int col) const;   // NaN if empty, "nan" or not a number
};
bool ReadTable(const std::string &path, Table *t, std::string *error);

}  // namespace impactsph::fit
