! SPDX-License-Identifier: BSD-2-Clause
! The reference sand particle of Table 3 through the impact model, from Fortran.
program example_fortran
  use impactsph_model
  implicit none
  type(c_ptr) :: m
  type(impactsph_model_input) :: in
  type(impactsph_model_output) :: out
  type(impactsph_model_uncertainty) :: u
  if (impactsph_model_create(c_null_char, m) /= IMPACTSPH_MODEL_OK) stop 1
  in = impactsph_model_input(250d0, 25d-6, 11d0, 2665d0, 0.4d0, 0d0, IMPACTSPH_SHAPE_SPHERE)
  if (impactsph_model_evaluate(m, in, out) /= IMPACTSPH_MODEL_OK) stop 2
  print '(a, f8.4, a, es11.4, a)', 'D*_end = ', out%D_star_end, ', contact diameter = ', out%contact_diameter, ' m'
  print '(a, f8.4, a, es11.4, a)', 'F_N*,max = ', out%F_N_max, ', F_N,max = ', out%F_N_max_N, ' N'
  print '(a, f8.4, a, es11.4, a)', 'p_N*,max = ', out%p_N_max, ', p_N,max = ', out%p_N_max_Pa, ' Pa'
  ! the standard uncertainty of the fitted mean: Table 4 gives none (NaN)
  if (impactsph_model_evaluate_uncertainty(m, in, 0_c_int, IMPACTSPH_UNCERTAINTY_CONFIDENCE, u) /= IMPACTSPH_MODEL_OK) stop 3
  if (u%u_rel /= u%u_rel) print '(a)', 'Table 4: uncertainty of D* not given'
  call impactsph_model_destroy(m)
  ! a named set with covariances, where it is found (impactsph-model -list-coefficients)
  if (impactsph_model_create_named('sweep-d10'//c_null_char, m) == IMPACTSPH_MODEL_OK) then
    if (impactsph_model_evaluate_uncertainty(m, in, 0_c_int, IMPACTSPH_UNCERTAINTY_CONFIDENCE, u) /= IMPACTSPH_MODEL_OK) stop 4
    print '(a, f8.4, a, f7.4, a, f5.2, a)', 'sweep-d10: D* = ', u%value, ' +- ', u%u, ' (', 100 * u%u_rel, '%, fitted mean)'
    call impactsph_model_destroy(m)
  else
    print '(a)', 'sweep-d10: ' // impactsph_model_string(impactsph_model_last_error())
  end if
end program
