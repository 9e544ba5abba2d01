// SPDX-License-Identifier: BSD-2-Clause
/* impactsph_model_evaluate_uncertainty on a hand-made coefficient file with a known covariance:
 * u(ln phi) = sqrt(g^T Cov g) written out term by term (and as a number computed apart), the
 * residual scatter of a prediction and the resolution18 part in quadrature, the reference point
 * (g = (1, 0, ..., 0): u = sqrt(var ln a)), an exponent the fit did not vary, a power law in
 * theta_i, the built-in Table 4 and an old file without covariance (NaN: not given), bad arguments.
 * usage: test_model_uncertainty TMP_DIR */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "impactsph/model/impact_model.h"
#include "model_check.h"

static impactsph_model *load(const char *path, const char *text) {
  FILE *fp = fopen(path, "w");
  impactsph_model *m = NULL;
  fputs(text, fp);
  fclose(fp);
  if (impactsph_model_create(path, &m) != IMPACTSPH_MODEL_OK)
    printf("FAIL: %s: %s\n", path, impactsph_model_last_error()), ++failures;
  return m;
}

int main(int argc, char **argv) {
  const char *tmp = argc > 1 ? argv[1] : ".";
  char path[1024];
  /* Cov of (ln a, b, c, d, e, f) for F_N_max: diagonal v0 v1 - v3 v4 v5 (c: D not varied, nan),
   * off the diagonal only cov(ln a, b) = c01 and cov(d, e) = c34. */
  const double v0 = 4e-4, v1 = 9e-4, v3 = 1.6e-3, v4 = 2.5e-3, v5 = 1e-3, c01 = -2e-4, c34 = 5e-4;
  snprintf(path, sizeof path, "%s/known_covariance.txt", tmp);
  impactsph_model *m =
      load(path,
           "# a hand-made set: F_N_max and D_star_end with covariances, tau_max from a power law\n"
           "ref U0 250 D0 25e-6 mu 11 rho 2665 sigma 0.4\n"
           "range U0 125 375\nrange D0 25e-6 25e-6\nrange mu 5 17\nrange rho 1300 4000\nrange "
           "sigma 0.2 0.6\n"
           "eq18 F_N_max 4 -0.2 0 0.2 -0.1 0.05\n"
           "cov18 F_N_max 4e-4 -2e-4 nan 0 0 0  9e-4 nan 0 0 0  nan nan nan nan  1.6e-3 5e-4 0  "
           "2.5e-3 0  1e-3\n"
           "resid18 F_N_max 0.03 14\n"
           "resolution18 F_N_max 0.04\n"
           "eq18 D_star_end 0.9 0.3 0 0 0 0\n"
           "cov18 D_star_end 1e-4 0 nan 0 0 0 1e-4 nan 0 0 0 nan nan nan nan 1e-4 0 0 1e-4 0 1e-4\n"
           "eq18 p_N_max 18 -0.5 0 0.4 -0.5 0\n"
           "cov18 p_N_max 2.5e-3 0 nan 0 0 0 0 nan 0 0 0 nan nan nan nan 0 0 0 0 0 0\n"
           "powerlaw cube-face p_N_max 167 -0.686 45 75\n"
           "powerlaw sphere tau_max 10 -0.5 15 75\n"
           "covpowerlaw sphere tau_max 0.01 -0.002 0.0005\n"
           "residpowerlaw sphere tau_max 0.05 3\n");
  if (!m) return 1;
  impactsph_model_input in = {300, 25e-6, 13, 2000, 0.5, 0, IMPACTSPH_SHAPE_SPHERE};
  impactsph_model_output o;
  impactsph_model_uncertainty u;
  CHECK(impactsph_model_evaluate(m, &in, &o) == IMPACTSPH_MODEL_OK, "evaluate");

  /* 1. confidence: g = (1, ln 1.2, 0, ln(13/11), ln(2000/2665), ln 1.25) */
  const double g1 = log(300 / 250.0), g3 = log(13 / 11.0), g4 = log(2000 / 2665.0),
               g5 = log(0.5 / 0.4);
  const double u_fit = sqrt(v0 + v1 * g1 * g1 + v3 * g3 * g3 + v4 * g4 * g4 + v5 * g5 * g5 +
                            2 * c01 * g1 + 2 * c34 * g3 * g4);
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, 3, IMPACTSPH_UNCERTAINTY_CONFIDENCE, &u) ==
            IMPACTSPH_MODEL_OK,
        "F_N_max: %s", impactsph_model_last_error());
  CHECK(close_to(u.u_ln_fit, u_fit, 1e-13) && close_to(u.u_ln_fit, 0.024687706802915713, 1e-13),
        "u_fit %.17g, by hand %.17g", u.u_ln_fit, u_fit);
  CHECK(u.value == o.F_N_max && u.value_si == o.F_N_max_N, "value %.17g / %.17g", u.value,
        u.value_si);
  CHECK(close_to(u.u_rel, sqrt(u_fit * u_fit + 0.04 * 0.04), 1e-13) &&
            u.included == (IMPACTSPH_UNCERTAINTY_FIT | IMPACTSPH_UNCERTAINTY_RESOLUTION),
        "confidence: u_rel %.17g included %d", u.u_rel, u.included);
  CHECK(u.s_ln_residual == 0.03 && u.dof == 14 && u.u_rel_resolution == 0.04,
        "parts: s %g dof %d r %g", u.s_ln_residual, u.dof, u.u_rel_resolution);
  CHECK(close_to(u.u, u.u_rel * o.F_N_max, 1e-15) && close_to(u.u_si, u.u_rel * o.F_N_max_N, 1e-15),
        "u %.17g u_si %.17g", u.u, u.u_si);
  printf("F_N_max = %.6g +- %.3g (u_fit %.4g, resolution 0.04, relative %.4g)\n", u.value, u.u,
         u.u_ln_fit, u.u_rel);

  /* 2. prediction: + the residual scatter */
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, 3, IMPACTSPH_UNCERTAINTY_PREDICTION, &u) ==
            IMPACTSPH_MODEL_OK,
        "prediction");
  CHECK(
      close_to(u.u_rel, sqrt(u_fit * u_fit + 0.03 * 0.03 + 0.04 * 0.04), 1e-13) && u.included == 7,
      "prediction: u_rel %.17g included %d", u.u_rel, u.included);

  /* 3. the reference point: g = (1, 0, 0, 0, 0, 0), u = sqrt(var ln a) */
  const impactsph_model_input ref = {250, 25e-6, 11, 2665, 0.4, 0, IMPACTSPH_SHAPE_SPHERE};
  CHECK(impactsph_model_evaluate_uncertainty(m, &ref, 3, IMPACTSPH_UNCERTAINTY_CONFIDENCE, &u) ==
                IMPACTSPH_MODEL_OK &&
            u.u_ln_fit == sqrt(v0) && close_to(u.value, 4, 1e-15),
        "reference: u_fit %.17g, sqrt(v0) %.17g", u.u_ln_fit, sqrt(v0));

  /* 4. D was not varied (range 25e-6 .. 25e-6, c not fitted): known only at D = 25e-6 */
  impactsph_model_input far = in;
  far.D = 30e-6;
  CHECK(impactsph_model_evaluate_uncertainty(m, &far, 3, IMPACTSPH_UNCERTAINTY_CONFIDENCE, &u) ==
                IMPACTSPH_MODEL_OK &&
            isnan(u.u_ln_fit) && isnan(u.u_rel) && isnan(u.u) && isnan(u.u_si) && u.included == 0 &&
            isfinite(u.value) && u.u_rel_resolution == 0.04,
        "D away from the runs: u_fit %g u_rel %g included %d value %g", u.u_ln_fit, u.u_rel,
        u.included, u.value);

  /* 5. no resolution18, no resid18: confidence is u_fit alone; a prediction is not given */
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, 0, IMPACTSPH_UNCERTAINTY_CONFIDENCE, &u) ==
                IMPACTSPH_MODEL_OK &&
            close_to(u.u_ln_fit, sqrt(1e-4 * (1 + g1 * g1 + g3 * g3 + g4 * g4 + g5 * g5)), 1e-13) &&
            u.u_rel == u.u_ln_fit && u.included == IMPACTSPH_UNCERTAINTY_FIT &&
            isnan(u.u_rel_resolution) && u.dof == -1 && u.value_si == o.contact_diameter,
        "D_star_end: u_fit %.17g u_rel %.17g included %d", u.u_ln_fit, u.u_rel, u.included);
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, 0, IMPACTSPH_UNCERTAINTY_PREDICTION, &u) ==
                IMPACTSPH_MODEL_OK &&
            isnan(u.u_rel) && u.included == 0 && isfinite(u.u_ln_fit),
        "D_star_end prediction without resid18: u_rel %g", u.u_rel);

  /* 6. a quantity the set does not fit: value and uncertainty NaN */
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, 1, IMPACTSPH_UNCERTAINTY_CONFIDENCE, &u) ==
                IMPACTSPH_MODEL_OK &&
            isnan(u.value) && isnan(u.u_rel),
        "T95_D not in the set: value %g u %g", u.value, u.u_rel);

  /* 7. tau*,max = 10 theta^-0.5 at 30 deg: g = (1, ln 30) */
  in.theta_deg = 30;
  CHECK(impactsph_model_evaluate(m, &in, &o) == IMPACTSPH_MODEL_OK, "evaluate 30 deg");
  const double t = log(30.0), u_tau = sqrt(0.01 + 2 * t * -0.002 + t * t * 0.0005);
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, IMPACTSPH_MODEL_TAU_MAX,
                                             IMPACTSPH_UNCERTAINTY_CONFIDENCE,
                                             &u) == IMPACTSPH_MODEL_OK &&
            close_to(u.u_ln_fit, u_tau, 1e-13) && close_to(u_tau, 0.046682783634484894, 1e-13) &&
            u.u_rel == u.u_ln_fit && u.dof == 3 && u.value == o.tau_max &&
            u.value_si == o.tau_max_Pa,
        "tau_max: u_fit %.17g, by hand %.17g, dof %d", u.u_ln_fit, u_tau, u.dof);
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, IMPACTSPH_MODEL_TAU_MAX,
                                             IMPACTSPH_UNCERTAINTY_PREDICTION,
                                             &u) == IMPACTSPH_MODEL_OK &&
            close_to(u.u_rel, sqrt(u_tau * u_tau + 0.05 * 0.05), 1e-13),
        "tau_max prediction %.17g", u.u_rel);
  /* L*_end of a sphere at 30 deg: the paper's 0.6 (Section 4.4), no uncertainty */
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, IMPACTSPH_MODEL_L_STAR_END,
                                             IMPACTSPH_UNCERTAINTY_CONFIDENCE,
                                             &u) == IMPACTSPH_MODEL_OK &&
            u.value == 0.6 && isnan(u.u_rel) && u.value_si == o.slip,
        "L*_end: value %g u %g", u.value, u.u_rel);
  /* p_N*,max: eq. (18) with its covariance for a sphere (var ln a only: u = 0.05 anywhere); for a
   * cube face at 60 deg eq. (21) gives the value, and that law has no covariance */
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, 7, IMPACTSPH_UNCERTAINTY_CONFIDENCE, &u) ==
                IMPACTSPH_MODEL_OK &&
            close_to(u.u_ln_fit, 0.05, 1e-14),
        "p_N_max sphere: u %.17g", u.u_ln_fit);
  in.shape = IMPACTSPH_SHAPE_CUBE_FACE, in.theta_deg = 60;
  CHECK(impactsph_model_evaluate(m, &in, &o) == IMPACTSPH_MODEL_OK, "evaluate cube face");
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, 7, IMPACTSPH_UNCERTAINTY_CONFIDENCE, &u) ==
                IMPACTSPH_MODEL_OK &&
            close_to(u.value, 167 * pow(60, -0.686), 1e-14) && isnan(u.u_ln_fit) && isnan(u.u_rel),
        "p_N_max cube face from eq. (21): value %g u %g", u.value, u.u_ln_fit);
  /* at theta_i = 0 there is no tau*: NaN */
  in.shape = IMPACTSPH_SHAPE_SPHERE, in.theta_deg = 0;
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, IMPACTSPH_MODEL_TAU_MAX,
                                             IMPACTSPH_UNCERTAINTY_CONFIDENCE,
                                             &u) == IMPACTSPH_MODEL_OK &&
            isnan(u.value) && isnan(u.u_rel),
        "tau_max at 0 deg");

  /* 8. bad arguments */
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, IMPACTSPH_MODEL_NQ_ALL, 0, &u) ==
                IMPACTSPH_MODEL_ERR_INPUT &&
            strstr(impactsph_model_last_error(), "output index must be in [0, 12), got 12"),
        "k = 12: %s", impactsph_model_last_error());
  CHECK(impactsph_model_evaluate_uncertainty(m, &in, 0, 2, &u) == IMPACTSPH_MODEL_ERR_INPUT &&
            strstr(impactsph_model_last_error(),
                   "kind must be IMPACTSPH_UNCERTAINTY_CONFIDENCE (0) or"),
        "kind 2: %s", impactsph_model_last_error());
  far.U = -1;
  CHECK(impactsph_model_evaluate_uncertainty(m, &far, 0, 0, &u) == IMPACTSPH_MODEL_ERR_INPUT &&
            strstr(impactsph_model_last_error(), "U [m/s] must be > 0"),
        "U < 0: %s", impactsph_model_last_error());
  impactsph_model_destroy(m);

  /* 9. Table 4 and an old file without uncertainty lines: every output's uncertainty is NaN */
  impactsph_model *t4 = NULL;
  CHECK(impactsph_model_create(NULL, &t4) == IMPACTSPH_MODEL_OK, "Table 4");
  snprintf(path, sizeof path, "%s/old_format.txt", tmp);
  impactsph_model *old = load(path,
                              "ref U0 241 D0 2.47e-05 mu 11 rho 2665 sigma 0.4\nrange U0 125 375\n"
                              "eq18 D_star_end 0.867 0.307 0.308 -0.274 0.310 0\neq18 F_N_max 3.69 "
                              "-0.17 -0.136 0.194 -0.145 -0.006\n");
  const impactsph_model_input obl = {250, 25e-6, 11, 2665, 0.4, 45, IMPACTSPH_SHAPE_SPHERE};
  int given = 0, values = 0;
  for (int k = 0; k < IMPACTSPH_MODEL_NQ_ALL; ++k)
    for (int w = 0; w < 2; ++w) {
      impactsph_model *s = w ? old : t4;
      if (!s) continue;
      CHECK(impactsph_model_evaluate_uncertainty(s, &obl, k, IMPACTSPH_UNCERTAINTY_PREDICTION,
                                                 &u) == IMPACTSPH_MODEL_OK,
            "k %d", k);
      given += !isnan(u.u_ln_fit) || !isnan(u.u_rel) || !isnan(u.u) || !isnan(u.u_si) ||
               u.included || !isnan(u.s_ln_residual);
      values += isfinite(u.value);
    }
  CHECK(given == 0, "%d uncertainties given by sets without covariance", given);
  CHECK(values == 12 + 4,
        "finite values: %d (Table 4: 12 at 45 deg; the old file: D*, F_N*,max, tau* (eq. 20), L*)",
        values);
  impactsph_model_destroy(t4);
  impactsph_model_destroy(old);

  /* 10. units */
  CHECK(!strcmp(impactsph_model_quantity_unit(0), "m") &&
            !strcmp(impactsph_model_quantity_unit(3), "N") &&
            !strcmp(impactsph_model_quantity_unit(7), "Pa") &&
            !strcmp(impactsph_model_quantity_unit(9), "s") &&
            !strcmp(impactsph_model_quantity_unit(IMPACTSPH_MODEL_TAU_MAX), "Pa") &&
            !strcmp(impactsph_model_quantity_unit(IMPACTSPH_MODEL_L_STAR_END), "m") &&
            !impactsph_model_quantity_unit(12),
        "units");
  printf("%s (%d failures)\n", failures ? "FAILED" : "passed", failures);
  return failures ? 1 : 0;
}
