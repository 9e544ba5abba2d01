// SPDX-License-Identifier: BSD-2-Clause
/* Low-order impact model of a molten sand particle (or droplet) on a wall: the correlations of
 * Chaussonnet et al. (2020), eq. (18) with Table 4 (normal impact), eqs. (19)-(21) (oblique),
 * or coefficients fitted by impactsph-fit. C interface, callable from C, C++ and Fortran
 * (ISO_C_BINDING: see model/impactsph_model.f90). No PETSc, no MPI.
 *
 * Non-dimensionalisation (paper eqs. 12-17): t* = U0 t / D0 from the impact, F_N* = F_N D0 /
 * (m0 U_N0 U0), p_N* = F_N* D0^2 / S_c, tau* likewise with U_T0, m0 = rho pi D0^3 / 6,
 * D* = 2 sqrt(S_c / pi) / D0 (eq. 11), L* = L / D0 cot(theta_i) (eq. 19). */
#ifndef IMPACTSPH_MODEL_IMPACT_MODEL_H
#define IMPACTSPH_MODEL_IMPACT_MODEL_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Return codes. */
#define IMPACTSPH_MODEL_OK 0
#define IMPACTSPH_MODEL_ERR_FILE 1   /* coefficient file cannot be read */
#define IMPACTSPH_MODEL_ERR_FORMAT 2 /* coefficient file malformed */
#define IMPACTSPH_MODEL_ERR_INPUT 3  /* input out of its physical range (e.g. U <= 0) */
#define IMPACTSPH_MODEL_ERR_NAME \
  4 /* no coefficient set of that name (impactsph_model_create_named) */

/* Shapes (Figure 12): a cube is given by the diameter of the sphere of equal volume. */
#define IMPACTSPH_SHAPE_SPHERE 0
#define IMPACTSPH_SHAPE_CUBE_FACE 1
#define IMPACTSPH_SHAPE_CUBE_EDGE_PERPENDICULAR 2
#define IMPACTSPH_SHAPE_CUBE_EDGE_PARALLEL 3
#define IMPACTSPH_SHAPE_CUBE_CORNER 4

/* Bits of impactsph_model_output.out_of_range: an input outside the range of the fit. */
#define IMPACTSPH_RANGE_U 1
#define IMPACTSPH_RANGE_D 2
#define IMPACTSPH_RANGE_MU 4
#define IMPACTSPH_RANGE_RHO 8
#define IMPACTSPH_RANGE_SIGMA 16
#define IMPACTSPH_RANGE_THETA 32 /* outside the theta_i range of a power law used */
#define IMPACTSPH_RANGE_SHAPE 64 /* eq. (18) was fitted on spheres; applied to a cube */

/* Number and order of the characteristic values of Section 4.2 (eq. 18, Table 4). */
#define IMPACTSPH_MODEL_NQ 10

typedef struct impactsph_model impactsph_model; /* opaque */

typedef struct {
  double U;         /* impact speed U0 [m/s] */
  double D;         /* diameter D0 [m] (cube: of the sphere of equal volume) */
  double mu;        /* dynamic viscosity [Pa s] */
  double rho;       /* density [kg/m^3] */
  double sigma;     /* surface tension [N/m] */
  double theta_deg; /* impact angle from the wall normal, [0, 90) [deg] */
  int shape;        /* IMPACTSPH_SHAPE_* */
} impactsph_model_input;

typedef struct {
  /* non-dimensional, times in t* from the impact (Section 4.2) */
  double D_star_end, T95_D; /* final spread (eq. 11), time to 95% of it */
  double F_N_max, F_N_T_max, F_N_T_5,
      F_N_mean; /* normal force (eq. 13): peak, its time, back to 5%, mean */
  double p_N_max, p_N_T_max, p_N_T_5, p_N_mean; /* normal contact pressure (eq. 17) */
  double tau_max;    /* peak shear stress p_T* (eqs. 20-21); NaN: no correlation */
  double L_star_end; /* slip (eq. 19); NaN at theta_i = 0 */
  /* dimensional */
  double contact_diameter;                                        /* D*_end D0 [m] */
  double F_N_max_N, F_N_mean_N;                                   /* [N] */
  double p_N_max_Pa, p_N_mean_Pa;                                 /* [Pa] */
  double tau_max_Pa;                                              /* [Pa] */
  double slip;                                                    /* L = L* D0 tan(theta_i) [m] */
  double T95_D_s, F_N_T_max_s, F_N_T_5_s, p_N_T_max_s, p_N_T_5_s; /* [s] from the impact */
  int out_of_range;                                               /* IMPACTSPH_RANGE_* bits */
} impactsph_model_output;

/* file == NULL (or ""): the paper's Table 4 and eqs. (19)-(21). Otherwise a coefficient file of
 * impactsph-fit (lines "ref", "range", "eq18", "powerlaw"); returns IMPACTSPH_MODEL_OK or an
 * error code, with the message in impactsph_model_last_error(). */
int impactsph_model_create(const char *file, impactsph_model **model);

/* A coefficient set by name or file. NULL, "" or "table4": the built-in set (the paper's Table 4
 * and eqs. 19-21, as impactsph_model_create(NULL)); a string with a '/' or ending in ".txt": that
 * file; otherwise a name, the file NAME.txt in the first directory of
 * impactsph_model_coefficients_path() that has one (IMPACTSPH_MODEL_ERR_NAME if none: the message
 * names the directories searched and the sets available). */
int impactsph_model_create_named(const char *name_or_file, impactsph_model **model);
/* The directories searched for a named set, in order, one per line "DIR<TAB>ORIGIN": each entry of
 * the environment variable IMPACTSPH_COEFFICIENTS_PATH (colon-separated), the build tree's
 * share/impactsph/coefficients (or, for an installed binary, its prefix's), the configured install
 * prefix's share/impactsph/coefficients. The available sets, one per line "NAME<TAB>FILE" ("table4"
 * first, FILE "built-in"; a name found twice: the first). Both write at most n bytes with a
 * terminating NUL (as snprintf) and return the full length. */
size_t impactsph_model_coefficients_path(char *buf, size_t n);
size_t impactsph_model_list_coefficients(char *buf, size_t n);
/* Where the model's coefficients came from: "built-in" or the file read. */
const char *impactsph_model_source(const impactsph_model *model);
void impactsph_model_destroy(impactsph_model *model);
int impactsph_model_evaluate(const impactsph_model *model, const impactsph_model_input *in,
                             impactsph_model_output *out);

/* The k-th characteristic value of eq. (18) (0 <= k < IMPACTSPH_MODEL_NQ): its name as in
 * summary.json / the collected CSV (e.g. "F_N_max") and its value in out. NULL / NaN if k is out of
 * range. */
const char *impactsph_model_quantity_name(int k);
double impactsph_model_quantity_value(const impactsph_model_output *out, int k);

/* Text of the last error (this thread) and of the range warnings of one evaluation. */
const char *impactsph_model_last_error(void);
size_t impactsph_model_range_message(const impactsph_model *model, const impactsph_model_input *in,
                                     char *buf, size_t n);

/* The paper's Table 4 row k: a, b, c, d, e; the normalising values U0, D0, mu0, rho0. */
int impactsph_model_table4(int k, double coef[5]);
void impactsph_model_table4_reference(double ref[4]);

/* ---- Uncertainty of the outputs (coefficient lines cov18, resid18, resolution18, covpowerlaw,
 * residpowerlaw; docs/model.md). For eq. (18), ln phi = ln a + b ln(U/U0) + c ln(D/D0) +
 * d ln(mu/mu0) + e ln(rho/rho0) + f ln(sigma/sigma0) = g^T beta, and the standard uncertainty of
 * the fitted mean is u_fit = sqrt(g^T Cov g), g = (1, ln(U/U0), ..., ln(sigma/sigma0)), Cov the
 * covariance of beta of the least squares (s^2 (X^T X)^-1); a power law q = A theta^B likewise
 * with g = (1, ln theta). All are standard uncertainties (one standard deviation, coverage
 * factor 1), on ln phi, i.e. relative to phi to first order. NaN: the set gives none (Table 4
 * and eqs. (19)-(21) of the paper give none). */

/* Output indices beyond the ten of eq. (18) (0 .. IMPACTSPH_MODEL_NQ - 1,
 * impactsph_model_quantity_name). */
#define IMPACTSPH_MODEL_TAU_MAX 10    /* tau*,max (eqs. 20-21); dimensional tau_max_Pa */
#define IMPACTSPH_MODEL_L_STAR_END 11 /* L*_end (eq. 19); dimensional slip */
#define IMPACTSPH_MODEL_NQ_ALL 12

/* kind: what the combined u_rel describes. */
#define IMPACTSPH_UNCERTAINTY_CONFIDENCE 0 /* the fitted mean: u_fit (+ resolution) */
#define IMPACTSPH_UNCERTAINTY_PREDICTION \
  1 /* a new simulation at this input: u_fit, the residual scatter s (+ resolution) */

/* Bits of impactsph_model_uncertainty.included: the parts combined in quadrature in u_rel. */
#define IMPACTSPH_UNCERTAINTY_FIT 1
#define IMPACTSPH_UNCERTAINTY_RESIDUAL 2
#define IMPACTSPH_UNCERTAINTY_RESOLUTION 4

typedef struct {
  /* the output, non-dimensional (as in impactsph_model_output) */
  double value;
  /* its dimensional counterpart, unit impactsph_model_quantity_unit(k) */
  double value_si;
  /* sqrt(g^T Cov g): standard uncertainty of ln of the fitted mean; NaN: no covariance */
  double u_ln_fit;
  /* residual standard deviation of ln phi about the fit (resid18); NaN: not given */
  double s_ln_residual;
  /* the set's relative discretisation uncertainty (resolution18); NaN: not given */
  double u_rel_resolution;
  /* combined relative standard uncertainty of kind (u_fit, [s,] [resolution] in quadrature);
     NaN: not given */
  double u_rel;
  /* u_rel |value| [-] */
  double u;
  /* u_rel |value_si| [impactsph_model_quantity_unit(k)] */
  double u_si;
  /* degrees of freedom of the fit's residuals; -1: not given */
  int dof;
  /* IMPACTSPH_UNCERTAINTY_* bits in u_rel (0 when u_rel is NaN) */
  int included;
} impactsph_model_uncertainty;

/* The uncertainty of output k (0 <= k < IMPACTSPH_MODEL_NQ_ALL) at input in: for kind
 * CONFIDENCE u_rel = sqrt(u_fit^2 + r^2), for PREDICTION sqrt(u_fit^2 + s^2 + r^2), r the
 * resolution18 value when the set gives one (else left out, and `included` says so). u_rel is
 * NaN when u_fit is (no covariance, or an input away from the reference in a variable the fit
 * did not vary) or, for PREDICTION, s is. Returns IMPACTSPH_MODEL_OK or the error of
 * impactsph_model_evaluate (or IMPACTSPH_MODEL_ERR_INPUT for a bad k or kind). */
int impactsph_model_evaluate_uncertainty(const impactsph_model *model,
                                         const impactsph_model_input *in, int k, int kind,
                                         impactsph_model_uncertainty *u);

/* The unit of value_si of output k: "m", "s", "N" or "Pa"; NULL if k is out of range. */
const char *impactsph_model_quantity_unit(int k);

#ifdef __cplusplus
}
#endif
#endif
