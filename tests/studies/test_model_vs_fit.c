// SPDX-License-Identifier: BSD-2-Clause
/* The model library evaluated from the fit's coefficient file equals the fit's own values at
 * every fitted run (predictions.csv of impactsph-fit eq18), to round-off, each with a finite
 * uncertainty; at the reference point of the file (g = (1, 0, ..., 0)) the uncertainty
 * u(ln phi) = sqrt(g^T Cov g) is the standard error of ln a: sqrt(var ln a) of the cov18 line to
 * round-off, and se_a / a of table4.csv to its 6 digits.
 * With SET (a name or file for impactsph_model_create_named) the model is that set instead of
 * FIT_DIR/coefficients.txt (e.g. the shipped sweep-d10 against the committed sweep's fit).
 * usage: test_model_vs_fit FIT_DIR [MIN_ROWS [SET]] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impactsph/model/impact_model.h"

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_model_vs_fit FIT_DIR [MIN_ROWS [SET]]\n");
    return 2;
  }
  const int min_rows = argc > 2 ? atoi(argv[2]) : 1;
  char path[4096];
  snprintf(path, sizeof path, "%s/coefficients.txt", argv[1]);
  impactsph_model *m;
  if (impactsph_model_create_named(argc > 3 ? argv[3] : path, &m) != IMPACTSPH_MODEL_OK) {
    printf("FAIL: %s\n", impactsph_model_last_error());
    return 1;
  }
  printf("coefficients: %s\n", impactsph_model_source(m));
  snprintf(path, sizeof path, "%s/predictions.csv", argv[1]);
  FILE *fp = fopen(path, "r");
  if (!fp) {
    printf("FAIL: cannot read %s\n", path);
    return 1;
  }
  char line[4096];
  if (!fgets(line, sizeof line, fp)) return 1;
  int rows = 0, bad = 0;
  double worst = 0, worst_u = 0;
  while (fgets(line, sizeof line, fp)) {
    char run[256], q[64];
    double U, D, mu, rho, sigma, th, sim, fit, t4;
    if (sscanf(line, "%255[^,],%63[^,],%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", run, q, &U, &D, &mu,
               &rho, &sigma, &th, &sim, &fit, &t4) != 11) {
      printf("FAIL: cannot parse: %s", line);
      return 1;
    }
    impactsph_model_input in = {
        U, D, mu, rho, sigma, 0 /* eq. (18): normal impact */, IMPACTSPH_SHAPE_SPHERE};
    impactsph_model_output o;
    if (impactsph_model_evaluate(m, &in, &o) != IMPACTSPH_MODEL_OK) {
      printf("FAIL: %s: %s\n", run, impactsph_model_last_error());
      return 1;
    }
    int k = -1;
    for (int j = 0; j < IMPACTSPH_MODEL_NQ; ++j)
      if (!strcmp(q, impactsph_model_quantity_name(j))) k = j;
    const double v = impactsph_model_quantity_value(&o, k), rel = fabs(v / fit - 1);
    if (k < 0 || !(rel <= 1e-12) || o.out_of_range) {
      if (bad < 10)
        printf("FAIL: %s %s: model %.17g, fit %.17g (rel %.3g), out_of_range %d\n", run, q, v, fit,
               rel, o.out_of_range);
      ++bad;
    }
    if (rel > worst) worst = rel;
    impactsph_model_uncertainty u;
    if (k >= 0 && (impactsph_model_evaluate_uncertainty(m, &in, k, IMPACTSPH_UNCERTAINTY_CONFIDENCE,
                                                        &u) != IMPACTSPH_MODEL_OK ||
                   !isfinite(u.u_rel) || u.value != v)) {
      if (bad < 10) printf("FAIL: %s %s: uncertainty %g (value %.17g)\n", run, q, u.u_rel, u.value);
      ++bad;
    }
    if (k >= 0 && u.u_rel > worst_u) worst_u = u.u_rel;
    ++rows;
  }
  fclose(fp);

  /* the reference point of the file: the ref line;
     var(ln a): the first number of each cov18 line */
  snprintf(path, sizeof path, "%s/coefficients.txt", argv[1]);
  fp = fopen(path, "r");
  double ref[5] = {NAN, NAN, NAN, NAN, NAN}, var_lna[IMPACTSPH_MODEL_NQ];
  for (int k = 0; k < IMPACTSPH_MODEL_NQ; ++k) var_lna[k] = NAN;
  while (fp && fgets(line, sizeof line, fp)) {
    char q[64];
    double c00;
    if (!strncmp(line, "ref ", 4))
      sscanf(line, "ref U0 %lf D0 %lf mu %lf rho %lf sigma %lf", &ref[0], &ref[1], &ref[2], &ref[3],
             &ref[4]);
    else if (sscanf(line, "cov18 %63s %lf", q, &c00) == 2)
      for (int k = 0; k < IMPACTSPH_MODEL_NQ; ++k)
        if (!strcmp(q, impactsph_model_quantity_name(k))) var_lna[k] = c00;
  }
  if (fp) fclose(fp);
  /* se_a and a of table4.csv (rows "quantity,fit,a,se_a,...") */
  snprintf(path, sizeof path, "%s/table4.csv", argv[1]);
  fp = fopen(path, "r");
  int checked = 0;
  while (fp && fgets(line, sizeof line, fp)) {
    char q[64];
    double a, se_a;
    if (sscanf(line, "%63[^,],fit,%lf,%lf", q, &a, &se_a) != 3 || !isfinite(se_a)) continue;
    int k = -1;
    for (int j = 0; j < IMPACTSPH_MODEL_NQ; ++j)
      if (!strcmp(q, impactsph_model_quantity_name(j))) k = j;
    const impactsph_model_input at = {
        ref[0], ref[1], ref[2], ref[3], ref[4], 0, IMPACTSPH_SHAPE_SPHERE};
    impactsph_model_uncertainty u;
    if (k < 0 || impactsph_model_evaluate_uncertainty(m, &at, k, IMPACTSPH_UNCERTAINTY_CONFIDENCE,
                                                      &u) != IMPACTSPH_MODEL_OK) {
      printf("FAIL: reference point, %s: %s\n", q, impactsph_model_last_error());
      ++bad;
      continue;
    }
    const double se_ln_a = se_a / a;
    if (!(fabs(u.u_ln_fit / sqrt(var_lna[k]) - 1) <= 1e-15) ||
        !(fabs(u.u_ln_fit / se_ln_a - 1) <= 1e-5) || !(fabs(u.value / a - 1) <= 1e-9)) {
      printf(
          "FAIL: reference point, %s: u(ln phi) %.17g, sqrt(var ln a) %.17g, se_a / a of "
          "table4.csv %.17g; value %.17g, a %.17g\n",
          q, u.u_ln_fit, sqrt(var_lna[k]), se_ln_a, u.value, a);
      ++bad;
    }
    ++checked;
  }
  if (fp) fclose(fp);
  impactsph_model_destroy(m);
  printf(
      "model vs fit: %d (run, quantity) pairs, largest relative difference %.3g, largest relative "
      "uncertainty %.3g; "
      "at the reference point u(ln phi) = se(ln a) for %d quantities\n",
      rows, worst, worst_u, checked);
  if (bad) printf("FAIL: %d failures\n", bad);
  if (checked == 0) {
    printf(
        "FAIL: no quantity of table4.csv with a standard error to check at the reference point\n");
    return 1;
  }
  if (rows < min_rows) {
    printf("FAIL: %d pairs, expected at least %d\n", rows, min_rows);
    return 1;
  }
  return bad ? 1 : 0;
}
