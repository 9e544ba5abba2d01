// SPDX-License-Identifier: BSD-2-Clause
/* Named coefficient sets (impactsph_model_create_named): the directories of
 * IMPACTSPH_COEFFICIENTS_PATH in order before the build tree's share/impactsph/coefficients (the
 * shipped sweep-d10), the built-in table4 that no file shadows, a path or a .txt name read as a
 * file, the list of sets and directories, and the error for an unknown name.
 * usage: test_model_named TMP_DIR */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "impactsph/model/impact_model.h"
#include "model_check.h"

static void write(const char *dir, const char *name, double a) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *fp = fopen(path, "w");
  fprintf(fp, "ref U0 250 D0 25e-6 mu 11 rho 2665 sigma 0.4\neq18 D_star_end %g 0 0 0 0 0\n", a);
  fclose(fp);
}

/* D*_end of a set at its reference point: its a */
static double d_star(const char *name) {
  impactsph_model *m = NULL;
  impactsph_model_output o;
  const impactsph_model_input in = {250, 25e-6, 11, 2665, 0.4, 0, IMPACTSPH_SHAPE_SPHERE};
  if (impactsph_model_create_named(name, &m) != IMPACTSPH_MODEL_OK) return -1;
  impactsph_model_evaluate(m, &in, &o);
  impactsph_model_destroy(m);
  return o.D_star_end;
}

int main(int argc, char **argv) {
  const char *tmp = argc > 1 ? argv[1] : ".";
  char a[1024], b[1024], env[2200], buf[8192];
  snprintf(a, sizeof a, "%s/sets_a", tmp);
  snprintf(b, sizeof b, "%s/sets_b", tmp);
  mkdir(a, 0755);
  mkdir(b, 0755);
  write(a, "mine.txt", 0.5);
  write(b, "mine.txt", 0.6); /* shadowed by a/mine.txt */
  write(b, "other.txt", 0.7);
  write(b, "sweep-d10.txt", 0.8);            /* before the build tree's sweep-d10 */
  write(a, "table4.txt", 0.9);               /* table4 stays the built-in set */
  write(a, "notes.dat", 1.0);                /* not a set: not .txt */
  snprintf(env, sizeof env, "%s::%s", a, b); /* an empty entry is skipped */
  setenv("IMPACTSPH_COEFFICIENTS_PATH", env, 1);

  CHECK(d_star("mine") == 0.5, "mine from the first directory: %g", d_star("mine"));
  CHECK(d_star("other") == 0.7, "other from the second: %g", d_star("other"));
  CHECK(d_star("sweep-d10") == 0.8, "IMPACTSPH_COEFFICIENTS_PATH before the build tree: %g",
        d_star("sweep-d10"));
  const double t4 = 0.807 * pow(250 / 241.0, 0.238) * pow(25 / 24.7, 0.072);
  CHECK(fabs(d_star("table4") / t4 - 1) < 1e-14 && fabs(d_star(NULL) / t4 - 1) < 1e-14 &&
            fabs(d_star("") / t4 - 1) < 1e-14,
        "table4 is Table 4: %.17g", d_star("table4"));
  snprintf(buf, sizeof buf, "%s/other.txt", b);
  CHECK(d_star(buf) == 0.7, "a path is a file");

  impactsph_model *m = NULL;
  CHECK(impactsph_model_create_named("mine", &m) == IMPACTSPH_MODEL_OK &&
            strstr(impactsph_model_source(m), "sets_a/mine.txt"),
        "source %s", m ? impactsph_model_source(m) : "-");
  impactsph_model_destroy(m);
  m = NULL;
  CHECK(impactsph_model_create_named("table4", &m) == IMPACTSPH_MODEL_OK &&
            !strcmp(impactsph_model_source(m), "built-in"),
        "table4 source");
  impactsph_model_destroy(m);
  m = NULL;
  /* "x.txt" is a file (here absent), not the name x */
  CHECK(impactsph_model_create_named("mine.txt", &m) == IMPACTSPH_MODEL_ERR_FILE && !m &&
            strstr(impactsph_model_last_error(), "cannot read coefficient file mine.txt"),
        "mine.txt: %s", impactsph_model_last_error());

  /* unknown name: the name, every directory with its origin, the sets available */
  CHECK(impactsph_model_create_named("sweep-d11", &m) == IMPACTSPH_MODEL_ERR_NAME && !m,
        "unknown name");
  const char *e = impactsph_model_last_error();
  printf("unknown name: %s\n", e);
  CHECK(strstr(e, "no coefficient set named 'sweep-d11': looked for sweep-d11.txt in "),
        "message start: %s", e);
  snprintf(buf, sizeof buf, "%s (IMPACTSPH_COEFFICIENTS_PATH), %s (IMPACTSPH_COEFFICIENTS_PATH), ",
           a, b);
  CHECK(strstr(e, buf) != NULL, "the environment's directories: %s", e);
  CHECK(strstr(e, "share/impactsph/coefficients (build tree)"), "the build tree: %s", e);
  CHECK(strstr(e, "available: table4, mine, notes") == NULL &&
            strstr(e, "available: table4, mine, other, sweep-d10"),
        "available: %s", e);

  /* the list: table4 first, each name once, in search order */
  impactsph_model_list_coefficients(buf, sizeof buf);
  printf("sets:\n%s", buf);
  snprintf(
      env, sizeof env,
      "table4\tbuilt-in\nmine\t%s/mine.txt\nother\t%s/other.txt\nsweep-d10\t%s/sweep-d10.txt\n", a,
      b, b);
  CHECK(!strncmp(buf, env, strlen(env)), "list:\n%s\nexpected it to start with\n%s", buf, env);
  const size_t need = impactsph_model_list_coefficients(NULL, 0);
  char small[8];
  CHECK(need == strlen(buf) && impactsph_model_list_coefficients(small, sizeof small) == need &&
            !strcmp(small, "table4\t"),
        "snprintf semantics: %zu %zu '%s'", need, strlen(buf), small);
  impactsph_model_coefficients_path(buf, sizeof buf);
  printf("directories:\n%s", buf);
  snprintf(env, sizeof env, "%s\tIMPACTSPH_COEFFICIENTS_PATH\n%s\tIMPACTSPH_COEFFICIENTS_PATH\n", a,
           b);
  CHECK(
      !strncmp(buf, env, strlen(env)) && strstr(buf, "share/impactsph/coefficients\tbuild tree\n"),
      "directories:\n%s", buf);

  /* without the variable: the shipped sweep-d10 of the build tree */
  unsetenv("IMPACTSPH_COEFFICIENTS_PATH");
  CHECK(impactsph_model_create_named("sweep-d10", &m) == IMPACTSPH_MODEL_OK &&
            strstr(impactsph_model_source(m), "share/impactsph/coefficients/sweep-d10.txt"),
        "shipped sweep-d10: %s", m ? impactsph_model_source(m) : impactsph_model_last_error());
  impactsph_model_destroy(m);
  CHECK(fabs(d_star("sweep-d10") - 0.86729076223801116 * pow(250 / 241.0, 0.30659045089384629) *
                                       pow(25 / 24.7, 0.3081509442707292)) < 1e-15,
        "sweep-d10 D*_end %.17g", d_star("sweep-d10"));
  printf("%s (%d failures)\n", failures ? "FAILED" : "passed", failures);
  return failures ? 1 : 0;
}
