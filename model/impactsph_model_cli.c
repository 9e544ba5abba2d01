// SPDX-License-Identifier: BSD-2-Clause
/* impactsph-model: the low-order impact model from the command line (C, through the C interface). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "impactsph/model/impact_model.h"

static const char *usage =
    "usage: impactsph-model -U m/s -D m -mu Pa.s -rho kg/m^3 [-sigma N/m] [-theta deg] [-shape NAME] [-coefficients NAME|FILE] [-csv]\n"
    "       impactsph-model -list-coefficients\n"
    "  -U      impact speed U0 > 0 [m/s]\n"
    "  -D      diameter D0 > 0 (cube: of the sphere of equal volume) [m]\n"
    "  -mu     dynamic viscosity > 0 [Pa s]\n"
    "  -rho    density > 0 [kg/m^3]\n"
    "  -sigma  surface tension > 0 [N/m] (default 0.4, Table 3)\n"
    "  -theta  impact angle from the wall normal in [0, 90) [deg] (default 0)\n"
    "  -shape  sphere | cube-face | cube-edge-perpendicular | cube-edge-parallel | cube-corner (default sphere)\n"
    "  -coefficients NAME|FILE  a named coefficient set (-list-coefficients) or a file of impactsph-fit (a path with\n"
    "          a '/' or ending in .txt); default table4: the paper's Table 4 and eqs. 19-21\n"
    "  -list-coefficients  the named sets and the directories searched for them (IMPACTSPH_COEFFICIENTS_PATH first)\n"
    "  -csv    one line name,value,unit per output instead of the table\n";

static int die(const char *msg, const char *arg) {
  fprintf(stderr, "impactsph-model: error: %s%s\n%s", msg, arg ? arg : "", usage);
  return 2;
}

/* -list-coefficients: NAME<TAB>FILE lines of the library, then the directories searched */
static int list_coefficients(void) {
  size_t n = impactsph_model_list_coefficients(NULL, 0) + 1, k = impactsph_model_coefficients_path(NULL, 0) + 1;
  char *sets = malloc(n), *dirs = malloc(k), *line;
  if (!sets || !dirs) return 1;
  impactsph_model_list_coefficients(sets, n);
  impactsph_model_coefficients_path(dirs, k);
  printf("# coefficient sets for -coefficients NAME (the first of a name in the directories below):\n");
  for (line = strtok(sets, "\n"); line; line = strtok(NULL, "\n")) {
    char *tab = strchr(line, '\t');
    if (!tab) continue;
    *tab = 0;
    printf("%-16s %s\n", line, !strcmp(tab + 1, "built-in") ? "built-in: the paper's Table 4 and eqs. (19)-(21), no uncertainty" : tab + 1);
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
  static const char *shapes[] = {"sphere", "cube-face", "cube-edge-perpendicular", "cube-edge-parallel", "cube-corner"};
  impactsph_model_input in = {NAN, NAN, NAN, NAN, 0.4, 0, IMPACTSPH_SHAPE_SPHERE};
  const char *coef = NULL;
  int csv = 0;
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
    double *t = !strcmp(o, "-U") ? &in.U : !strcmp(o, "-D") ? &in.D : !strcmp(o, "-mu") ? &in.mu : !strcmp(o, "-rho") ? &in.rho
              : !strcmp(o, "-sigma") ? &in.sigma : !strcmp(o, "-theta") ? &in.theta_deg : NULL;
    if (t) {
      if (!number(o, v, t)) return 2;
    } else if (!strcmp(o, "-shape")) {
      int k = -1;
      for (int s = 0; s < 5; ++s)
        if (!strcmp(v, shapes[s])) k = s;
      if (k < 0) return die("-shape must be sphere, cube-face, cube-edge-perpendicular, cube-edge-parallel or cube-corner, got ", v);
      in.shape = k;
    } else if (!strcmp(o, "-coefficients")) {
      coef = v;
    } else {
      return die("unknown option ", o);
    }
  }
  if (isnan(in.U) || isnan(in.D) || isnan(in.mu) || isnan(in.rho)) return die("-U, -D, -mu and -rho are required", NULL);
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
  if (impactsph_model_range_message(m, &in, warn, sizeof warn)) fprintf(stderr, "impactsph-model: warning: %s\n", warn);
  struct {
    const char *name;
    double v;
    const char *unit;
  } rows[] = {{"D_star_end", out.D_star_end, "-"},       {"T95_D", out.T95_D, "-"},
              {"F_N_max", out.F_N_max, "-"},             {"F_N_T_max", out.F_N_T_max, "-"},
              {"F_N_T_5", out.F_N_T_5, "-"},             {"F_N_mean", out.F_N_mean, "-"},
              {"p_N_max", out.p_N_max, "-"},             {"p_N_T_max", out.p_N_T_max, "-"},
              {"p_N_T_5", out.p_N_T_5, "-"},             {"p_N_mean", out.p_N_mean, "-"},
              {"tau_max", out.tau_max, "-"},             {"L_star_end", out.L_star_end, "-"},
              {"contact_diameter", out.contact_diameter, "m"}, {"F_N_max", out.F_N_max_N, "N"},
              {"F_N_mean", out.F_N_mean_N, "N"},         {"p_N_max", out.p_N_max_Pa, "Pa"},
              {"p_N_mean", out.p_N_mean_Pa, "Pa"},       {"tau_max", out.tau_max_Pa, "Pa"},
              {"slip", out.slip, "m"},                   {"T95_D", out.T95_D_s, "s"},
              {"F_N_T_max", out.F_N_T_max_s, "s"},       {"F_N_T_5", out.F_N_T_5_s, "s"},
              {"p_N_T_max", out.p_N_T_max_s, "s"},       {"p_N_T_5", out.p_N_T_5_s, "s"}};
  if (!csv)
    printf("# impactsph-model (coefficients %s: %s): U = %g m/s, D = %g m, mu = %g Pa s, rho = %g kg/m^3, sigma = %g N/m, theta_i = %g deg, %s\n"
           "# non-dimensional values: times t* = U0 t / D0 from the impact; F* eq. (16), p* eq. (17), L* eq. (19)\n",
           coef && *coef ? coef : "table4", impactsph_model_source(m), in.U, in.D, in.mu, in.rho, in.sigma, in.theta_deg, shapes[in.shape]);
  else
    printf("name,value,unit\n");
  for (size_t k = 0; k < sizeof rows / sizeof rows[0]; ++k)
    printf(csv ? "%s,%.10g,%s\n" : "%-18s %-14.6g %s\n", rows[k].name, rows[k].v, rows[k].unit);
  impactsph_model_destroy(m);
  return 0;
}
