! SPDX-License-Identifier: BSD-2-Clause
! The Fortran bindings of the named sets and the uncertainties (model/impactsph_model.f90): the
! shipped sweep-d10 by name; at its reference point u(ln phi) = sqrt(var ln a) of its cov18 line
! (D_star_end: 1.7568910333444824e-05) and the prediction adds its resid18 s (0.018885180741355569,
! 15 dof); Table 4 gives none (NaN); an unknown name is IMPACTSPH_MODEL_ERR_NAME with a message.
program test_model_fortran
  use, intrinsic :: ieee_arithmetic, only: ieee_is_nan
  use impactsph_model
  implicit none
  type(c_ptr) :: m
  type(impactsph_model_input) :: ref
  type(impactsph_model_uncertainty) :: u
  character(kind=c_char, len=8192) :: buf
  integer(c_size_t) :: n
  integer :: failures = 0
  real(c_double), parameter :: var_lna = 1.7568910333444824d-5, s = 0.018885180741355569d0

  ref = impactsph_model_input(241d0, 2.4700000000000001d-5, 11d0, 2665d0, 0.40000000000000002d0, 0d0, IMPACTSPH_SHAPE_SPHERE)
  call check(impactsph_model_create_named('sweep-d10'//c_null_char, m) == IMPACTSPH_MODEL_OK, 'create_named sweep-d10')
  print '(2a)', 'sweep-d10: ', impactsph_model_string(impactsph_model_source(m))
  call check(impactsph_model_evaluate_uncertainty(m, ref, 0_c_int, IMPACTSPH_UNCERTAINTY_CONFIDENCE, u) == IMPACTSPH_MODEL_OK, &
             'evaluate_uncertainty')
  print '(a, es24.16, a, es24.16)', 'reference D*: u(ln phi) = ', u%u_ln_fit, ', sqrt(var ln a) = ', sqrt(var_lna)
  call check(abs(u%u_ln_fit / sqrt(var_lna) - 1) <= 1d-15, 'u(ln phi) = sqrt(var ln a) at the reference point')
  call check(u%u_rel == u%u_ln_fit .and. u%included == IMPACTSPH_UNCERTAINTY_FIT .and. u%dof == 15, 'confidence: fit only')
  call check(abs(u%u - u%u_rel * u%value) <= 1d-16 * u%value, 'u = u_rel value')
  call check(impactsph_model_evaluate_uncertainty(m, ref, 0_c_int, IMPACTSPH_UNCERTAINTY_PREDICTION, u) == IMPACTSPH_MODEL_OK &
             .and. abs(u%u_rel / sqrt(var_lna + s * s) - 1) <= 1d-14 .and. u%included == 3, 'prediction: + residual s')
  call check(impactsph_model_evaluate_uncertainty(m, ref, 12_c_int, 0_c_int, u) == IMPACTSPH_MODEL_ERR_INPUT, 'k = 12 refused')
  call check(impactsph_model_string(impactsph_model_quantity_unit(3_c_int)) == 'N', 'unit of F_N_max')
  call check(impactsph_model_string(impactsph_model_quantity_name(7_c_int)) == 'p_N_max', 'name 7')
  call impactsph_model_destroy(m)

  call check(impactsph_model_create_named('table4'//c_null_char, m) == IMPACTSPH_MODEL_OK, 'table4')
  call check(impactsph_model_evaluate_uncertainty(m, ref, 3_c_int, IMPACTSPH_UNCERTAINTY_CONFIDENCE, u) == IMPACTSPH_MODEL_OK &
             .and. ieee_is_nan(u%u_rel) .and. ieee_is_nan(u%u_ln_fit) .and. .not. ieee_is_nan(u%value), 'Table 4: not given')
  call impactsph_model_destroy(m)

  call check(impactsph_model_create_named('sweep-d11'//c_null_char, m) == IMPACTSPH_MODEL_ERR_NAME, 'unknown name')
  print '(2a)', 'unknown name: ', impactsph_model_string(impactsph_model_last_error())
  call check(index(impactsph_model_string(impactsph_model_last_error()), "no coefficient set named 'sweep-d11'") == 1, 'message')
  n = impactsph_model_list_coefficients(buf, len(buf, kind=c_size_t))
  call check(n < len(buf) .and. index(buf(1:n), 'sweep-d10'//achar(9)) > 0 .and. index(buf(1:n), 'table4'//achar(9)) == 1, &
             'list of sets')
  n = impactsph_model_coefficients_path(buf, len(buf, kind=c_size_t))
  call check(n > 0 .and. index(buf(1:n), 'share/impactsph/coefficients') > 0, 'directories')

  if (failures > 0) then
    print '(a, i0, a)', 'FAILED (', failures, ' failures)'
    stop 1
  end if
  print '(a)', 'passed (0 failures)'
contains
  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      print '(2a)', 'FAIL: ', what
      failures = failures + 1
    end if
  end subroutine
end program
