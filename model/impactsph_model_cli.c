// SPDX-License-Identifier: BSD-2-Clause
/* impactsph-model: the low-order impact model from the command line (C, via the C interface). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impactsph/model/impact_model.h"

static const char *usage =
    "usage: impactsph-model -U m/s -D m -mu Pa.s -rho kg/m^3 [-sigma N/m] [-theta deg] [-shape "
    "NAME] [-coefficients NAME|FILE]\n"
    "                       [-uncertainty confidence|prediction] [-csv]\n"
    "       impactsph-model -list-coefficients\n"
    "  -U      impact speed U0 > 0 [m/s]\n"
    "  -D      diameter D0 > 0 (cube: of the sphere of equal volume) [m]\n"
    "  -mu     dynamic viscosity > 0 [Pa s]\n"
    "  -rho    density > 0 [kg/m^3]\n"
    "  -sigma  surface tension > 0 [N/m] (default 0.4, Table 3)\n"
    "  -theta  impact angle from the wall normal in [0, 90) [deg] (default 0)\n"
    "  -shape  sphere | cube-face | cube-edge-perpendicular | cube-edge-parallel | cube-corner "
    "(default sphere)\n"
    "  -coefficients NAME|FILE  a named coefficient set (-list-coefficients) or a file of "
    "impactsph-fit (a path with\n"
    "          a '/' or ending in .txt); default table4: the paper's Table 4 and eqs. 19-21\n"
    "  -list-coefficients  the named sets and the directories searched for them "
    "(IMPACTSPH_COEFFICIENTS_PATH first)\n"
    "  -uncertainty confidence  \xc2\xb1 u: standard uncertainty of the fitted mean, sqrt(g^T Cov "
    "g) (+ the set's resolution18)\n"
    "               prediction  ... of a new simulation at this input: the residual scatter s "
    "added (default confidence)\n"
    "  -csv    one line name,value,unit per output instead of the table, then u_NAME,u,unit per "
    "output (the same unit),\n"
    "          and u_fit_NAME, u_residual_NAME, u_resolution_NAME (the parts, [-]) per "
    "non-dimensional value; nan: not given\n";

static int die(const char *msg, const char *arg) {
  fprintf(stderr, "impactsph-model: error: %s%s\n%s", msg, arg ? arg : "", usage);
  return 2;
}

/* -list-coefficients: NAME<TAB>FILE lines of the library, then the directories searched */
static int list_coefficients(void) {
  size_t n = impactsph_model_list_coefficients(NULL, 0) + 1,
         k = impactsph_model_coefficients_path(NULL, 0) + 1;
  char *sets = malloc(n), *dirs = malloc(k), *line;
  if (!sets || !dirs) return 1;
  impactsph_model_list_coefficients(sets, n);
  impactsph_model_coefficients_path(dirs, k);
  printf(
      "# coefficient sets for -coefficients NAME (the first of a name in the directories "
      "below):\n");
  for (line = strtok(sets, "\n"); line; line = strtok(NULL, "\n")) {
    char *tab = strchr(line, '\t');
    if (!tab) continue;
    *tab = 0;
    printf("%-16s %s\n", line,
           !strcmp(tab + 1, "built-in")
               ? "built-in: the paper's Table 4 and eqs. (19)-(21), no uncertainty"
               : tab + 1);
  }
  printf("# searched, in order:\n");
  for (line = strtok(dirs, "\n"); line; line = strtok(NULL, "\n")) {
    char *tab = strchr(line, '\t');
    if (tab) *tab = 0;
    printf("#   %s (%s)\n", line, tab ? tab + 1 : "");
  }
  free(sets);
  free(dirs);
  return 0;
}

/* a relative uncertainty in percent, "-" when not given */
static void percent(char *buf, double rel) {
  if (isnan(rel))
    strcpy(buf, "-");
  else
    sprintf(buf, "%.2g%%", 100 * rel);
}

static int number(const char *opt, const char *s, double *v) {
  char *end;
  *v = strtod(s, &end);
  if (end == s || *end) {
    fprintf(stderr, "impactsph-model: error: %s expects a number, got '%s'\n", opt, s);
    return 0;
  }
  return 1;
}

int main(int argc, char **argv) {
  static const char *shapes[] = {"sphere", "cube-face", "cube-edge-perpendicular",
                                 "cube-edge-parallel", "cube-corner"};
  impactsph_model_input in = {NAN, NAN, NAN, NAN, 0.4, 0, IMPACTSPH_SHAPE_SPHERE};
  const char *coef = NULL;
  int csv = 0, kind = IMPACTSPH_UNCERTAINTY_CONFIDENCE;
  for (int i = 1; i < argc; ++i) {
    const char *o = argv[i];
    if (!strcmp(o, "-help") || !strcmp(o, "--help")) {
      fputs(usage, stdout);
      return 0;
    }
    if (!strcmp(o, "-csv")) {
      csv = 1;
      continue;
    }
    if (!strcmp(o, "-list-coefficients")) return list_coefficients();
    if (i + 1 >= argc) return die("missing value after ", o);
    const char *v = argv[++i];
    double *t = !strcmp(o, "-U")       ? &in.U
                : !strcmp(o, "-D")     ? &in.D
                : !strcmp(o, "-mu")    ? &in.mu
                : !strcmp(o, "-rho")   ? &in.rho
                : !strcmp(o, "-sigma") ? &in.sigma
                : !strcmp(o, "-theta") ? &in.theta_deg
                                       : NULL;
    if (t) {
      if (!number(o, v, t)) return 2;
    } else if (!strcmp(o, "-shape")) {
      int k = -1;
      for (int s = 0; s < 5; ++s)
        if (!strcmp(v, shapes[s])) k = s;
      if (k < 0)
        return die(
            "-shape must be sphere, cube-face, cube-edge-perpendicular, cube-edge-parallel or "
            "cube-corner, got ",
            v);
      in.shape = k;
    } else if (!strcmp(o, "-coefficients")) {
      coef = v;
    } else if (!strcmp(o, "-uncertainty")) {
      if (!strcmp(v, "confidence"))
        kind = IMPACTSPH_UNCERTAINTY_CONFIDENCE;
      else if (!strcmp(v, "prediction"))
        kind = IMPACTSPH_UNCERTAINTY_PREDICTION;
      else
        return die("-uncertainty must be confidence or prediction, got ", v);
    } else {
      return die("unknown option ", o);
    }
  }
  if (isnan(in.U) || isnan(in.D) || isnan(in.mu) || isnan(in.rho))
    return die("-U, -D, -mu and -rho are required", NULL);
  impactsph_model *m;
  if (impactsph_model_create_named(coef, &m) != IMPACTSPH_MODEL_OK) {
    char msg[8192];
    snprintf(msg, sizeof msg, "-coefficients %s: %s", coef, impactsph_model_last_error());
    return die(msg, NULL);
  }
  impactsph_model_output out;
  if (impactsph_model_evaluate(m, &in, &out) != IMPACTSPH_MODEL_OK) {
    int rc = die(impactsph_model_last_error(), NULL);
    impactsph_model_destroy(m);
    return rc;
  }
  char warn[1024];
  if (impactsph_model_range_message(m, &in, warn, sizeof warn))
    fprintf(stderr, "impactsph-model: warning: %s\n", warn);
  /* every output: name, value, unit, its index k of impactsph_model_evaluate_uncertainty,
   * dimensional? */
  struct {
    const char *name;
    double v;
    const char *unit;
    int k, si;
  } rows[] = {{"D_star_end", out.D_star_end, "-", 0, 0},
              {"T95_D", out.T95_D, "-", 1, 0},
              {"F_N_max", out.F_N_max, "-", 3, 0},
              {"F_N_T_max", out.F_N_T_max, "-", 4, 0},
              {"F_N_T_5", out.F_N_T_5, "-", 5, 0},
              {"F_N_mean", out.F_N_mean, "-", 2, 0},
              {"p_N_max", out.p_N_max, "-", 7, 0},
              {"p_N_T_max", out.p_N_T_max, "-", 8, 0},
              {"p_N_T_5", out.p_N_T_5, "-", 9, 0},
              {"p_N_mean", out.p_N_mean, "-", 6, 0},
              {"tau_max", out.tau_max, "-", 10, 0},
              {"L_star_end", out.L_star_end, "-", 11, 0},
              {"contact_diameter", out.contact_diameter, "m", 0, 1},
              {"F_N_max", out.F_N_max_N, "N", 3, 1},
              {"F_N_mean", out.F_N_mean_N, "N", 2, 1},
              {"p_N_max", out.p_N_max_Pa, "Pa", 7, 1},
              {"p_N_mean", out.p_N_mean_Pa, "Pa", 6, 1},
              {"tau_max", out.tau_max_Pa, "Pa", 10, 1},
              {"slip", out.slip, "m", 11, 1},
              {"T95_D", out.T95_D_s, "s", 1, 1},
              {"F_N_T_max", out.F_N_T_max_s, "s", 4, 1},
              {"F_N_T_5", out.F_N_T_5_s, "s", 5, 1},
              {"p_N_T_max", out.p_N_T_max_s, "s", 8, 1},
              {"p_N_T_5", out.p_N_T_5_s, "s", 9, 1}};
  const size_t nrows = sizeof rows / sizeof rows[0];
  impactsph_model_uncertainty u[IMPACTSPH_MODEL_NQ_ALL];
  size_t r;
  int k;
  for (k = 0; k < IMPACTSPH_MODEL_NQ_ALL; ++k)
    if (impactsph_model_evaluate_uncertainty(m, &in, k, kind, &u[k]) != IMPACTSPH_MODEL_OK) {
      int rc = die(impactsph_model_last_error(), NULL);
      impactsph_model_destroy(m);
      return rc;
    }
  if (!csv) {
    printf(
        "# impactsph-model (coefficients %s: %s): U = %g m/s, D = %g m, mu = %g Pa s, rho = %g "
        "kg/m^3, sigma = %g N/m, theta_i = %g deg, %s\n"
        "# non-dimensional values: times t* = U0 t / D0 from the impact; F* eq. (16), p* eq. (17), "
        "L* eq. (19)\n",
        coef && *coef ? coef : "table4", impactsph_model_source(m), in.U, in.D, in.mu, in.rho,
        in.sigma, in.theta_deg, shapes[in.shape]);
    printf(
        "# \xc2\xb1 u: standard uncertainty (one standard deviation) %s; 'not given': the set has "
        "none\n"
        "# u/value combines in quadrature: fit = sqrt(g^T Cov g) of the fitted mean%s, resolution "
        "(the set's resolution18) where given\n",
        kind == IMPACTSPH_UNCERTAINTY_CONFIDENCE
            ? "of the fitted mean (-uncertainty confidence)"
            : "of a new simulation at this input (-uncertainty prediction)",
        kind == IMPACTSPH_UNCERTAINTY_CONFIDENCE
            ? ""
            : ", s = the simulations' residual scatter about the fit");
    printf("# %-16s %-14s %-13s %-6s %-8s %-8s %-8s %s\n", "output", "value", "\xc2\xb1 u", "unit",
           "u/value", "fit", "s", "resolution");
  } else {
    printf("name,value,unit\n");
  }
  for (r = 0; r < nrows; ++r) {
    const impactsph_model_uncertainty *q = &u[rows[r].k];
    const double ur = rows[r].si ? q->u_si : q->u;
    char pm[40], rel[16], fit[16], res[16], sres[16];
    if (csv) {
      printf("%s,%.10g,%s\n", rows[r].name, rows[r].v, rows[r].unit);
      continue;
    }
    if (isnan(rows[r].v)) {
      printf("%-18s %-14.6g\n", rows[r].name, rows[r].v);
      continue;
    }
    /* "\xc2\xb1" (plus-minus) is two bytes, one column: pad by hand */
    if (isnan(ur)) {
      printf("%-18s %-14.6g \xc2\xb1 not given  %s\n", rows[r].name, rows[r].v, rows[r].unit);
      continue;
    }
    snprintf(pm, sizeof pm, "\xc2\xb1 %-10.2g", ur);
    percent(rel, q->u_rel);
    percent(fit, q->u_ln_fit);
    percent(sres, q->s_ln_residual);
    percent(res, q->u_rel_resolution);
    if (rows[r].si)
      printf("%-18s %-14.6g %s %-6s %s\n", rows[r].name, rows[r].v, pm, rows[r].unit, rel);
    else
      printf("%-18s %-14.6g %s %-6s %-8s %-8s %-8s %s\n", rows[r].name, rows[r].v, pm, rows[r].unit,
             rel, fit, sres, res);
  }
  if (csv) {
    /* the uncertainties: u_NAME in the unit of its row, then the parts of each non-dimensional
     * value */
    for (r = 0; r < nrows; ++r)
      printf("u_%s,%.10g,%s\n", rows[r].name, rows[r].si ? u[rows[r].k].u_si : u[rows[r].k].u,
             rows[r].unit);
    for (r = 0; r < nrows; ++r) {
      const impactsph_model_uncertainty *q = &u[rows[r].k];
      const double a = fabs(q->value);
      if (rows[r].si) continue;
      printf("u_fit_%s,%.10g,-\nu_residual_%s,%.10g,-\nu_resolution_%s,%.10g,-\n", rows[r].name,
             q->u_ln_fit * a, rows[r].name, q->s_ln_residual * a, rows[r].name,
             q->u_rel_resolution * a);
    }
  }
  impactsph_model_destroy(m);
  return 0;
}
