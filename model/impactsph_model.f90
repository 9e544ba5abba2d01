! SPDX-License-Identifier: BSD-2-Clause
! Fortran interface (ISO_C_BINDING) to the impact model of include/impactsph/model/impact_model.h.
! The derived types match the C structs field by field; link with the impactsph_model library.
module impactsph_model
  use, intrinsic :: iso_c_binding
  implicit none
  integer(c_int), parameter :: IMPACTSPH_MODEL_OK = 0, IMPACTSPH_MODEL_ERR_FILE = 1, IMPACTSPH_MODEL_ERR_FORMAT = 2, &
       IMPACTSPH_MODEL_ERR_INPUT = 3, IMPACTSPH_MODEL_ERR_NAME = 4
  ! output indices k (0-based, as in C) of impactsph_model_evaluate_uncertainty: 0-9 eq. (18), then tau*, L*
  integer(c_int), parameter :: IMPACTSPH_MODEL_NQ = 10, IMPACTSPH_MODEL_TAU_MAX = 10, IMPACTSPH_MODEL_L_STAR_END = 11, &
       IMPACTSPH_MODEL_NQ_ALL = 12
  integer(c_int), parameter :: IMPACTSPH_UNCERTAINTY_CONFIDENCE = 0, IMPACTSPH_UNCERTAINTY_PREDICTION = 1
  integer(c_int), parameter :: IMPACTSPH_UNCERTAINTY_FIT = 1, IMPACTSPH_UNCERTAINTY_RESIDUAL = 2, &
       IMPACTSPH_UNCERTAINTY_RESOLUTION = 4
  integer(c_int), parameter :: IMPACTSPH_SHAPE_SPHERE = 0, IMPACTSPH_SHAPE_CUBE_FACE = 1, &
       IMPACTSPH_SHAPE_CUBE_EDGE_PERPENDICULAR = 2, IMPACTSPH_SHAPE_CUBE_EDGE_PARALLEL = 3, IMPACTSPH_SHAPE_CUBE_CORNER = 4

  type, bind(C) :: impactsph_model_input
    real(c_double) :: U, D, mu, rho, sigma, theta_deg   ! [m/s], [m], [Pa s], [kg/m^3], [N/m], [deg]
    integer(c_int) :: shape
  end type

  type, bind(C) :: impactsph_model_output
    real(c_double) :: D_star_end, T95_D
    real(c_double) :: F_N_max, F_N_T_max, F_N_T_5, F_N_mean
    real(c_double) :: p_N_max, p_N_T_max, p_N_T_5, p_N_mean
    real(c_double) :: tau_max, L_star_end
    real(c_double) :: contact_diameter, F_N_max_N, F_N_mean_N, p_N_max_Pa, p_N_mean_Pa, tau_max_Pa, slip
    real(c_double) :: T95_D_s, F_N_T_max_s, F_N_T_5_s, p_N_T_max_s, p_N_T_5_s
    integer(c_int) :: out_of_range
  end type

  ! standard uncertainties of one output (docs/model.md); NaN: not given
  type, bind(C) :: impactsph_model_uncertainty
    real(c_double) :: value, value_si            ! the output, non-dimensional and dimensional
    real(c_double) :: u_ln_fit, s_ln_residual, u_rel_resolution  ! sqrt(g^T Cov g), residual s, resolution18
    real(c_double) :: u_rel, u, u_si             ! combined (by kind): relative, [-], [impactsph_model_quantity_unit(k)]
    integer(c_int) :: dof, included              ! residual degrees of freedom; IMPACTSPH_UNCERTAINTY_* bits in u_rel
  end type

  interface
    ! file: a NUL-terminated coefficient file name, or c_null_char alone for the paper's Table 4
    integer(c_int) function impactsph_model_create(file, model) bind(C, name="impactsph_model_create")
      import :: c_char, c_int, c_ptr
      character(kind=c_char), dimension(*), intent(in) :: file
      type(c_ptr), intent(out) :: model
    end function
    subroutine impactsph_model_destroy(model) bind(C, name="impactsph_model_destroy")
      import :: c_ptr
      type(c_ptr), value :: model
    end subroutine
    integer(c_int) function impactsph_model_evaluate(model, in, out) bind(C, name="impactsph_model_evaluate")
      import :: c_int, c_ptr, impactsph_model_input, impactsph_model_output
      type(c_ptr), value :: model
      type(impactsph_model_input), intent(in) :: in
      type(impactsph_model_output), intent(out) :: out
    end function
    ! name: a NUL-terminated set name ('sweep-d10', 'table4') or file (with a '/' or ending in .txt)
    integer(c_int) function impactsph_model_create_named(name, model) bind(C, name="impactsph_model_create_named")
      import :: c_char, c_int, c_ptr
      character(kind=c_char), dimension(*), intent(in) :: name
      type(c_ptr), intent(out) :: model
    end function
    ! k: 0 .. IMPACTSPH_MODEL_NQ_ALL - 1; kind: IMPACTSPH_UNCERTAINTY_CONFIDENCE or _PREDICTION
    integer(c_int) function impactsph_model_evaluate_uncertainty(model, in, k, kind, u) &
         bind(C, name="impactsph_model_evaluate_uncertainty")
      import :: c_int, c_ptr, impactsph_model_input, impactsph_model_uncertainty
      type(c_ptr), value :: model
      type(impactsph_model_input), intent(in) :: in
      integer(c_int), value :: k, kind
      type(impactsph_model_uncertainty), intent(out) :: u
    end function
    ! the sets ("NAME<TAB>FILE" lines) and the directories searched ("DIR<TAB>ORIGIN" lines) into
    ! buf(1:n), NUL-terminated; the result is the full length (call with a larger buf if >= n)
    integer(c_size_t) function impactsph_model_list_coefficients(buf, n) bind(C, name="impactsph_model_list_coefficients")
      import :: c_char, c_size_t
      character(kind=c_char), dimension(*), intent(out) :: buf
      integer(c_size_t), value :: n
    end function
    integer(c_size_t) function impactsph_model_coefficients_path(buf, n) bind(C, name="impactsph_model_coefficients_path")
      import :: c_char, c_size_t
      character(kind=c_char), dimension(*), intent(out) :: buf
      integer(c_size_t), value :: n
    end function
    ! C strings (read them with impactsph_model_string)
    type(c_ptr) function impactsph_model_last_error() bind(C, name="impactsph_model_last_error")
      import :: c_ptr
    end function
    type(c_ptr) function impactsph_model_source(model) bind(C, name="impactsph_model_source")
      import :: c_ptr
      type(c_ptr), value :: model
    end function
    type(c_ptr) function impactsph_model_quantity_name(k) bind(C, name="impactsph_model_quantity_name")
      import :: c_int, c_ptr
      integer(c_int), value :: k
    end function
    type(c_ptr) function impactsph_model_quantity_unit(k) bind(C, name="impactsph_model_quantity_unit")
      import :: c_int, c_ptr
      integer(c_int), value :: k
    end function
  end interface

contains

  ! A NUL-terminated C string as a Fortran string ('' for a null pointer).
  function impactsph_model_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: c(:)
    integer :: i, n
    interface
      integer(c_size_t) function c_strlen(str) bind(C, name="strlen")
        import :: c_ptr, c_size_t
        type(c_ptr), value :: str
      end function
    end interface
    if (.not. c_associated(p)) then
      s = ''
      return
    end if
    n = int(c_strlen(p))
    call c_f_pointer(p, c, [n])
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = c(i)
    end do
  end function
end module impactsph_model
