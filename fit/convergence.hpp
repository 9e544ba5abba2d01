// SPDX-License-Identifier: BSD-2-Clause
// Discretisation uncertainty from a resolution study: observed order, Richardson
// extrapolation and the grid convergence index (GCI) of Roache, by the procedure of Celik et
// al. (2008, J. Fluids Eng. 130, 078001), the one ASME V&V 20 uses.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace impactsph::fit {

enum class Convergence {
  kMonotone,     // 0 < (f3 - f2) / (f2 - f1) < 1 after the ratios: p observed
  kOscillatory,  // the two differences change sign: p from their magnitudes (Celik's s = -1)
  kDiverging,    // the differences grow toward the fine grid, or p has no solution: assumed order
  kTwoGrids,     // two resolutions only: assumed order
  kConverged,    // the fine differences vanish: f is resolved (uncertainty 0 to round-off)
  kOneGrid       // a single resolution: no estimate
};
const char *ToString(Convergence c);

struct GridConvergence {
  Convergence kind = Convergence::kOneGrid;
  int grids = 0;                // resolutions used (the finest three at most)
  double p_observed = NAN;      // from the three finest (NaN: none)
  double p = NAN;               // order used for the extrapolation and the GCI
  double safety = NAN;          // Fs: 1.25 with an observed order inside the bounds, else 3
  double f_fine = NAN;          // value on the finest grid
  double f_extrapolated = NAN;  // Richardson: (r^p f1 - f2) / (r^p - 1)
  double gci = NAN;             // GCI_fine = Fs |(f1 - f2) / f1| / (r^p - 1) (relative)
  double uncertainty = NAN;     // GCI |f1|: the exact value lies in f1 +- uncertainty (~95%)
  std::string note;
};

// h: grid sizes (any order, > 0, distinct), f: values. p_assumed: the order used when none
// can be observed; p_min, p_max: an observed order outside [p_min, p_max] is clipped to the
// bound and the safety factor raised to 3 (Roache).
GridConvergence EstimateGridConvergence(std::vector<double> h, std::vector<double> f,
                                        double p_assumed, double p_min, double p_max);

// ---------------------------------------------------------------- four or more grids with scatter
// The least-squares procedure of Eca & Hoekstra (2014, J. Comput. Phys. 262, 104-130, "A procedure
// for the estimation of the numerical uncertainty of CFD calculations based on grid refinement
// studies"), made for n_g >= 4 grids whose values scatter. Its steps as implemented here:
//  1. Fits of the error expansion to all grids by least squares, each unweighted and weighted
//     (w_i = (1/h_i) / sum_j 1/h_j): phi_i = phi_0 + alpha h_i^p with p free, and the fixed forms
//     alpha h, alpha h^2, alpha_1 h + alpha_2 h^2. Standard deviation of a fit
//     U_s = sqrt(sum_i n_g w_i (phi_i - fit_i)^2 / (n_g - n_par)) (w_i = 1/n_g unweighted), n_par 3
//     for the free-order and the two-term forms, 2 for the one-term fixed forms. Of a weighted
//     and an unweighted fit of one form, the one with the smaller U_s is taken.
//  2. The observed order p is that of the free-order fit. 0.5 <= p < 2: the error comes from the
//     free-order fit; p >= 2: from the better (smaller U_s) of the first- and second-order fits
//     (four fits); p < 0.5, or no convergence: from the best of the first-, second- and
//     first+second-order fits (six fits).
//  3. Data range Delta_phi = (phi_max - phi_min) / (n_g - 1). Safety factor Fs = 1.25 when
//     0.5 <= p < 2.1 and U_s < Delta_phi, else 3.
//  4. Uncertainty of the finest value phi_1, with epsilon the chosen fit's error term at h_1 and
//     fit_1 its value there: U = Fs |epsilon| + U_s + |phi_1 - fit_1| when U_s < Delta_phi, else
//     U = 3 (U_s / Delta_phi) (|epsilon| + U_s + |phi_1 - fit_1|).
// Sources. The paper's text could not be consulted for this implementation: the steps above are
// the procedure as three open implementations of it read it (one, ORNL's cfd-verify, cites the
// paper's Appendix A, eqs. (19)-(21), and Appendix B.1 for the weights). The four forms, the
// weights, the choice by the smaller U_s, the free-order branch from p = 0.5, Delta_phi and the
// two formulas of step 4 are the same in all three. Where they differ, the choice here is named:
// the forms for p >= 2 (first and second order, as two of three read it; the third keeps the
// free-order fit); the free-order branch ending below 2 (two of three include p = 2); Fs's bound
// 2.1 (two of three; the third uses 1.05 times the formal order, 2.1 for a second-order method);
// weights entering the sum of squares once (two of three); U_s over n_g - n_par degrees of
// freedom (two of three).
// Choices of this implementation, not the paper's: p is searched in [0.005, 8] (a scan in steps
// of 0.005, then the root of dS/dp between the scan's neighbours of its least S); a least S at
// 0.005 (the values do not approach a limit as h^p does for any p > 0) is "no convergence" and
// takes the p < 0.5 branch; a least S at 8 takes the p >= 2 branch; ties keep the unweighted fit
// and the lower form; values equal to round-off give U = 0; f0_standard_error is the
// least-squares standard error of phi_0 at the chosen fit's order (p held fixed), a measure of
// how well the data fix phi_0, not an uncertainty the paper defines (its U is for the grid values).
enum class ErrorForm {
  kFreeOrder,    // alpha h^p, p fitted
  kFirstOrder,   // alpha h
  kSecondOrder,  // alpha h^2
  kFirstSecond,  // alpha_1 h + alpha_2 h^2
  kNone          // no fit (fewer than four grids, bad input, or equal values)
};
const char *ToString(ErrorForm f);

struct ErrorFit {
  ErrorForm form = ErrorForm::kNone;
  bool weighted = false;
  double p = NAN;   // the order of alpha's term: fitted, 1 or 2 (NaN for kFirstSecond)
  double f0 = NAN;  // phi_0
  double alpha1 = NAN,
         alpha2 = NAN;  // coefficients of h^p (h for kFirstSecond) and of h^2, in h's units
  double standard_deviation = NAN;  // U_s
  double fit_fine = NAN;            // the fit at the finest grid
  double error_fine = NAN;          // fit_fine - f0: the error estimate of the finest grid
  double f0_standard_error = NAN;   // see above (p held fixed)
};

struct LeastSquaresUncertainty {
  int grids = 0;
  std::vector<ErrorFit>
      fits;                 // every fit made: free order unweighted, weighted, then the fixed forms
  ErrorFit chosen;          // the fit that gives the error estimate (form, weighted or not)
  double p_observed = NAN;  // the free-order fit's order (the one with the smaller U_s)
  bool p_at_bound = false;  // the least squares lie at a bound of the search: 0.005 or 8
  double f_fine = NAN;      // phi_1, the finest grid's value
  double f0 = NAN;          // the chosen fit's phi_0
  double f0_standard_error = NAN;     // its least-squares standard error (see above)
  double standard_deviation = NAN;    // the chosen fit's U_s
  double data_range = NAN;            // Delta_phi
  double safety = NAN;                // Fs
  double error_fine = NAN;            // epsilon of the finest grid (signed: fit_1 - phi_0)
  double uncertainty = NAN;           // U_phi of phi_1: the exact value lies in phi_1 +- U (~95%)
  double uncertainty_relative = NAN;  // U / |phi_1|
  std::string note;
};

// h: grid sizes (any order, > 0, distinct), f: values; four or more. Fewer grids, a non-positive,
// non-finite or repeated h, or a non-finite value give NaN with a note.
LeastSquaresUncertainty EstimateLeastSquaresUncertainty(std::vector<double> h,
                                                        std::vector<double> f);

}  // namespace impactsph::fit
