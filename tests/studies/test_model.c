// SPDX-License-Identifier: BSD-2-Clause
/* The impact model through its C interface: Table 4 built in against eq. (18) written out by
 * hand, the dimensional values against eqs. (16)-(17) and (19), eqs. (20)-(21), the range
 * warnings, and the errors for bad inputs and coefficient files (with and without the
 * uncertainty lines cov18, resid18, resolution18, covpowerlaw, residpowerlaw). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "impactsph/model/impact_model.h"
#include "model_check.h"

int main(int argc, char **argv) {
  const char *tmp = argc > 1 ? argv[1] : ".";
  impactsph_model *m;
  CHECK(impactsph_model_create(NULL, &m) == IMPACTSPH_MODEL_OK, "create: %s",
        impactsph_model_last_error());
  /* Table 3 reference sphere */
  impactsph_model_input in = {250, 25e-6, 11, 2665, 0.4, 0, IMPACTSPH_SHAPE_SPHERE};
  impactsph_model_output o;
  CHECK(impactsph_model_evaluate(m, &in, &o) == IMPACTSPH_MODEL_OK, "evaluate");
  /* eq. (18), Table 4 rows D*, F_N*,max, p_N*,max, T_max,p_N, normalisers 241 m/s, 24.7 um, 11 Pa
   * s, 2665 kg/m^3 */
  const double u = 250 / 241.0, d = 25 / 24.7;
  CHECK(close_to(o.D_star_end, 0.807 * pow(u, 0.238) * pow(d, 0.072), 1e-14), "D* %.17g",
        o.D_star_end);
  CHECK(close_to(o.F_N_max, 3.745 * pow(u, -0.379) * pow(d, 0.022), 1e-14), "F_N,max %.17g",
        o.F_N_max);
  CHECK(close_to(o.p_N_max, 12.833 * pow(u, -0.715) * pow(d, 0.137), 1e-14), "p_N,max %.17g",
        o.p_N_max);
  CHECK(close_to(o.p_N_T_max, 0.056 * pow(u, -0.211) * pow(d, -0.716), 1e-14), "T_max,p_N %.17g",
        o.p_N_T_max);
  CHECK(o.out_of_range == 0, "reference flagged out of range: %d", o.out_of_range);
  CHECK(isnan(o.tau_max) && isnan(o.L_star_end) && o.slip == 0, "normal impact: no tau, no L*");
  /* dimensional: m0 = rho pi D^3 / 6; F = F* m0 U_N0 U0 / D0 (eq. 16); p = p* m0 U_N0 U0 / D0^3
   * (eq. 17) */
  const double m0 = 2665 * M_PI * pow(25e-6, 3) / 6;
  CHECK(close_to(o.F_N_max_N, o.F_N_max * m0 * 250 * 250 / 25e-6, 1e-14), "F_N,max %.17g N",
        o.F_N_max_N);
  CHECK(close_to(o.p_N_mean_Pa, o.p_N_mean * m0 * 250 * 250 / pow(25e-6, 3), 1e-14),
        "p_N,mean %.17g Pa", o.p_N_mean_Pa);
  CHECK(close_to(o.contact_diameter, o.D_star_end * 25e-6, 1e-15), "contact diameter");
  CHECK(close_to(o.p_N_T_max_s, o.p_N_T_max * 25e-6 / 250, 1e-15), "T_max,p_N [s]");

  /* oblique sphere at 45 deg: eq. (20) for tau*, slip from L* = 0.6 (eq. 19),
     tau in Pa with U_T0 */
  in.theta_deg = 45;
  CHECK(impactsph_model_evaluate(m, &in, &o) == IMPACTSPH_MODEL_OK, "evaluate 45");
  CHECK(close_to(o.tau_max, 16.7 * pow(45, -0.391), 1e-14), "tau* %.17g", o.tau_max);
  CHECK(close_to(o.slip, 0.6 * 25e-6 * tan(M_PI / 4), 1e-14), "slip %.17g", o.slip);
  CHECK(close_to(o.tau_max_Pa, o.tau_max * m0 * 250 * sin(M_PI / 4) * 250 / pow(25e-6, 3), 1e-14),
        "tau [Pa]");
  CHECK(close_to(o.F_N_max_N, o.F_N_max * m0 * 250 * cos(M_PI / 4) * 250 / 25e-6, 1e-14),
        "F_N with U_N0");
  /* cube face at 60 deg: eq. (21) */
  in.theta_deg = 60, in.shape = IMPACTSPH_SHAPE_CUBE_FACE;
  CHECK(impactsph_model_evaluate(m, &in, &o) == IMPACTSPH_MODEL_OK, "evaluate cube");
  CHECK(close_to(o.p_N_max, 167 * pow(60, -0.686), 1e-14) &&
            close_to(o.tau_max, 2073 * pow(60, -1.68), 1e-14),
        "eq. (21)");
  CHECK(o.out_of_range == IMPACTSPH_RANGE_SHAPE, "cube flagged %d", o.out_of_range);
  in.theta_deg = 30; /* eq. (21) holds for 45-75 deg */
  CHECK(impactsph_model_evaluate(m, &in, &o) == IMPACTSPH_MODEL_OK &&
            (o.out_of_range & IMPACTSPH_RANGE_THETA),
        "theta range %d", o.out_of_range);

  /* out of the fitted range (Table 3 +-50%): U = 1000 m/s, mu = 1 Pa s */
  impactsph_model_input far = {1000, 25e-6, 1, 2665, 0.4, 0, IMPACTSPH_SHAPE_SPHERE};
  CHECK(impactsph_model_evaluate(m, &far, &o) == IMPACTSPH_MODEL_OK &&
            o.out_of_range == (IMPACTSPH_RANGE_U | IMPACTSPH_RANGE_MU),
        "range bits %d", o.out_of_range);
  char msg[512];
  impactsph_model_range_message(m, &far, msg, sizeof msg);
  CHECK(strstr(msg, "U = 1000 m/s outside the fitted range [125, 375]") &&
            strstr(msg, "mu = 1 Pa s outside"),
        "message: %s", msg);

  /* bad inputs */
  impactsph_model_input bad = {-1, 25e-6, 11, 2665, 0.4, 0, 0};
  CHECK(impactsph_model_evaluate(m, &bad, &o) == IMPACTSPH_MODEL_ERR_INPUT &&
            strstr(impactsph_model_last_error(), "U [m/s] must be > 0"),
        "U < 0: %s", impactsph_model_last_error());
  bad.U = 250, bad.theta_deg = 90;
  CHECK(impactsph_model_evaluate(m, &bad, &o) == IMPACTSPH_MODEL_ERR_INPUT &&
            strstr(impactsph_model_last_error(), "theta_i must be in [0, 90)"),
        "theta 90: %s", impactsph_model_last_error());
  impactsph_model_destroy(m);

  /* coefficient files */
  impactsph_model *f = NULL;
  CHECK(
      impactsph_model_create("/nonexistent/coefficients.txt", &f) == IMPACTSPH_MODEL_ERR_FILE && !f,
      "missing file");
  char path[1024];
  snprintf(path, sizeof path, "%s/bad_coefficients.txt", tmp);
  FILE *fp = fopen(path, "w");
  fprintf(fp, "ref U0 241\neq18 D_star_end 0.8 0.2\n");
  fclose(fp);
  CHECK(impactsph_model_create(path, &f) == IMPACTSPH_MODEL_ERR_FORMAT &&
            strstr(impactsph_model_last_error(), ":2: eq18: expected"),
        "malformed: %s", impactsph_model_last_error());
  snprintf(path, sizeof path, "%s/coefficients.txt", tmp);
  fp = fopen(path, "w");
  fprintf(fp,
          "# two quantities only\nref U0 250 D0 25e-6 mu 11 rho 2665 sigma 0.4\nrange U0 200 300\n"
          "eq18 D_star_end 0.9 0.1 0 0 0 0.05\neq18 p_N_max 20 -0.5 0 0.5 0 0\npowerlaw sphere "
          "tau_max 10 -0.5 15 75\n");
  fclose(fp);
  CHECK(impactsph_model_create(path, &f) == IMPACTSPH_MODEL_OK, "load: %s",
        impactsph_model_last_error());
  impactsph_model_input x = {300, 25e-6, 11, 2665, 0.6, 30, IMPACTSPH_SHAPE_SPHERE};
  CHECK(impactsph_model_evaluate(f, &x, &o) == IMPACTSPH_MODEL_OK, "evaluate file");
  CHECK(close_to(o.D_star_end, 0.9 * pow(1.2, 0.1) * pow(1.5, 0.05), 1e-14), "file D* %.17g",
        o.D_star_end);
  CHECK(isnan(o.T95_D) && isnan(o.F_N_max), "quantities not in the file are NaN, not Table 4");
  CHECK(close_to(o.tau_max, 10 * pow(30, -0.5), 1e-14), "file power law");
  CHECK(!(o.out_of_range & IMPACTSPH_RANGE_U), "U = 300 inside [200, 300]");
  x.U = 301;
  CHECK(impactsph_model_evaluate(f, &x, &o) == IMPACTSPH_MODEL_OK &&
            (o.out_of_range & IMPACTSPH_RANGE_U),
        "U = 301 outside");
  impactsph_model_destroy(f);

  /* uncertainty lines (cov18, resid18, resolution18, covpowerlaw, residpowerlaw): a valid set loads
   * and gives the same values; malformed ones are refused with the line and the reason */
  snprintf(path, sizeof path, "%s/coefficients_cov.txt", tmp);
  fp = fopen(path, "w");
  fprintf(
      fp,
      "ref U0 250 D0 25e-6 mu 11 rho 2665 sigma 0.4\n"
      "eq18 D_star_end 0.9 0.1 0 0 0 0\n"
      "cov18 D_star_end 1e-4 1e-5 nan 0 0 0 4e-4 nan 0 0 0 nan nan nan nan 1e-3 0 0 1e-3 0 1e-3\n"
      "resid18 D_star_end 0.02 15\nresolution18 D_star_end 0.03\n"
      "residpowerlaw sphere tau_max 0.05 3\npowerlaw sphere tau_max 10 -0.5 15 75\ncovpowerlaw "
      "sphere tau_max 0.01 -0.002 0.0005\n");
  fclose(fp);
  CHECK(impactsph_model_create(path, &f) == IMPACTSPH_MODEL_OK, "load with uncertainty lines: %s",
        impactsph_model_last_error());
  if (f) {
    x.U = 300;
    CHECK(impactsph_model_evaluate(f, &x, &o) == IMPACTSPH_MODEL_OK &&
              close_to(o.D_star_end, 0.9 * pow(1.2, 0.1), 1e-14) &&
              close_to(o.tau_max, 10 * pow(30, -0.5), 1e-14),
          "values with uncertainty lines: D* %.17g", o.D_star_end);
    impactsph_model_destroy(f);
    f = NULL;
  }
  {
    static const char *const head =
        "ref U0 250 D0 25e-6 mu 11 rho 2665 sigma 0.4\neq18 D_star_end 0.9 0.1 0 0 0 0\n";
    static const struct {
      const char *text, *message;
    } cases[] = {
        {"cov18 D_star_end 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0\n",
         ":3: cov18 D_star_end: expected 21 numbers, got 20 (the upper triangle"},
        {"cov18 D_star_end 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1 7\n",
         ":3: cov18 D_star_end: expected 21 numbers, got 22"},
        {"cov18 D_star_end 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 x\n",
         ":3: cov18 D_star_end: 'x' is not a number"},
        {"cov18 D_star_end 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 inf\n",
         ":3: cov18 D_star_end: 'inf' is not finite"},
        {"cov18 D_star_end 1 0 0 0 0 0 -1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n",
         ":3: cov18 D_star_end: the variance of b is negative"},
        {"cov18 D_star_end 1 2 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n",
         ":3: cov18 D_star_end: not positive semi-definite"},
        {"cov18 D_star_end 1 0.9 0.9 0 0 0 1 -0.9 0 0 0 1 0 0 0 1 0 0 1 0 1\n",
         ":3: cov18 D_star_end: not positive semi-definite"},
        {"cov18 D_star_end 1 nan 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n",
         ":3: cov18 D_star_end: cov(ln a, b) must be nan exactly when"},
        {"cov18 D_star_end nan 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n",
         ":3: cov18 D_star_end: the variance of ln a must be given"},
        {"cov18 F_N_max 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n",
         ":3: cov18 F_N_max: no eq18 line for it in this file"},
        {"cov18 nonsense 1\n", ":3: cov18: unknown quantity nonsense"},
        {"resid18 D_star_end 0.1\n", ":3: resid18 D_star_end: expected <quantity> s dof"},
        {"resid18 D_star_end 0.1 2.5\n", ":3: resid18 D_star_end: expected <quantity> s dof"},
        {"resid18 D_star_end 0.1 2\nresid18 D_star_end 0.1 2\n",
         ":4: resid18: a second line for D_star_end (the first at line 3)"},
        {"covpowerlaw sphere tau_max 0.01 0 0.01\n",
         ":3: covpowerlaw sphere tau_max: no powerlaw line for it in this file"},
        {"powerlaw sphere tau_max 10 -0.5 15 75\ncovpowerlaw sphere tau_max 0.01 0.02 0.01\n",
         ":4: covpowerlaw sphere tau_max: not positive semi-definite"},
        {"resolution18 D_star_end -0.1\n",
         ":3: resolution18 D_star_end: expected <quantity> u_rel (a relative standard uncertainty "
         ">= 0)"},
        {"resolution18 D_star_end 0.1 0.2\n",
         ":3: resolution18 D_star_end: expected <quantity> u_rel (a relative standard uncertainty "
         ">= 0): expected 1 number, got 2"},
        {"covariance D_star_end 1\n",
         ":3: unknown line 'covariance' (allowed: ref, range, eq18, cov18, resid18, resolution18, "
         "powerlaw"}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
      snprintf(path, sizeof path, "%s/bad_cov_%d.txt", tmp, (int)c);
      fp = fopen(path, "w");
      fprintf(fp, "%s%s", head, cases[c].text);
      fclose(fp);
      f = NULL;
      const int rc = impactsph_model_create(path, &f);
      CHECK(rc == IMPACTSPH_MODEL_ERR_FORMAT && !f &&
                strstr(impactsph_model_last_error(), cases[c].message),
            "bad uncertainty line %d: rc %d, message '%s', expected '%s'", (int)c, rc,
            impactsph_model_last_error(), cases[c].message);
    }
  }
  printf("%s (%d failures)\n", failures ? "FAILED" : "passed", failures);
  return failures ? 1 : 0;
}
