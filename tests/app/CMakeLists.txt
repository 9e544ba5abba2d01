# The impactsph executable rejects bad options: non-zero exit, and the error message names
# the option. One CTest entry per case: app_bad_<name> (plus app_good_* controls).
# One process: run the executable directly (MPI singleton), which halves the ~2 s that
# mpiexec start-up plus MPI_Abort take here; two processes: mpiexec.
set(IMPACTSPH_APP_LAUNCH1 "")
set(IMPACTSPH_APP_LAUNCH2 "${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${IMPACTSPH_MPI_FLAGS}")
string(REPLACE ";" " " IMPACTSPH_APP_LAUNCH2 "${IMPACTSPH_APP_LAUNCH2}")

function(impactsph_app_case name np expect args)
  add_test(NAME app_bad_${name}
           COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_APP_LAUNCH${np}}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                   "-DARGS=${args}" "-DEXPECT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
  set_tests_properties(app_bad_${name} PROPERTIES PROCESSORS ${np} TIMEOUT 90 LABELS app)
endfunction()

# Discretisation (SphConfigFromOptions).
impactsph_app_case(dx_zero 1 "-dx" "-dx 0")
impactsph_app_case(dx_negative 1 "-dx" "-dx -1")
impactsph_app_case(dx_nan 1 "-dx" "-dx nan")
impactsph_app_case(dx_zero_np2 2 "-dx" "-dx 0")
impactsph_app_case(dim_4 1 "-dim" "-dim 4")
impactsph_app_case(dim_1 1 "-dim" "-dim 1")
impactsph_app_case(h_over_dx 1 "-sph_h_over_dx" "-dx 0.1 -domain_upper 1,1,1 -sph_h_over_dx 9")
impactsph_app_case(skin_negative 1 "-halo_skin_over_h" "-dx 0.1 -domain_upper 1,1,1 -halo_skin_over_h -1")
# Case selection.
impactsph_app_case(case_unknown 1 "-case" "-case nosuchcase")
# Domain (Domain::SetFromOptions).
impactsph_app_case(periodic_smaller_than_radius 1 "-domain_upper" "-dx 0.1 -domain_upper 0.2,1,1")
impactsph_app_case(periodic_smaller_than_radius_np2 2 "-domain_upper" "-dx 0.1 -domain_upper 1,0.3,1")
impactsph_app_case(upper_below_lower 1 "-domain_upper" "-dx 0.1 -domain_lower 0,0,0 -domain_upper 1,-1,1")
impactsph_app_case(upper_equals_lower 1 "-domain_upper" "-dx 0.1 -domain_lower 0,0.5,0 -domain_upper 1,0.5,1")
impactsph_app_case(upper_count 1 "-domain_upper" "-dx 0.1 -domain_upper 1,1")
impactsph_app_case(lower_count 1 "-domain_lower" "-dx 0.1 -domain_upper 1,1,1 -domain_lower 0,0")
impactsph_app_case(bc_count 1 "-domain_bc" "-dx 0.1 -domain_upper 1,1,1 -domain_bc periodic,closed")
impactsph_app_case(bc_unknown 1 "-domain_bc" "-dx 0.1 -domain_upper 1,1,1 -domain_bc periodic,foo,periodic")
impactsph_app_case(cells_per_radius_0 1 "-neighbour_cells_per_radius" "-dx 0.1 -domain_upper 1,1,1 -neighbour_cells_per_radius 0")
impactsph_app_case(cells_per_radius_9 1 "-neighbour_cells_per_radius" "-dx 0.1 -domain_upper 1,1,1 -neighbour_cells_per_radius 9")
impactsph_app_case(da_grid 1 "-da_grid_x" "-dx 0.1 -domain_upper 1,1,1 -da_grid_x 10")
# The operator demonstration's own requirements.
impactsph_app_case(demo_not_multiple_of_dx 1 "-dx" "-dx 0.07 -domain_upper 1,1,1")
impactsph_app_case(demo_not_periodic 1 "-domain_bc" "-dx 0.1 -domain_upper 1,1,1 -domain_bc periodic,closed,periodic")

# Controls: good options run and report (so a failure above is about the option).
add_test(NAME app_good_operator_demo_2d
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_APP_LAUNCH2}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                 "-DARGS=-dim 2 -dx 0.05 -domain_upper 1,1" "-DSUCCEED=partition_of_unity_error"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_good_operator_demo_2d PROPERTIES PROCESSORS 2 TIMEOUT 90 LABELS app)

# No options: the default case (operator demonstration on a 1 m periodic box) runs.
add_test(NAME app_good_no_options
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=" "-DEXE=$<TARGET_FILE:impactsph-app>" "-DARGS=" "-DSUCCEED=partition_of_unity_error"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_good_no_options PROPERTIES TIMEOUT 90 LABELS app)
# -help with -ts_max_steps 0 lists a case's options (here the impact's, down to the
# checkpoint options read last) without running it.
add_test(NAME app_good_impact_help
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=" "-DEXE=$<TARGET_FILE:impactsph-app>"
                 "-DARGS=-options_file ${CMAKE_SOURCE_DIR}/examples/sand-reference.opts -impact_resolution 6 -help -ts_max_steps 0 -diag_output_dir ${CMAKE_CURRENT_BINARY_DIR}/help -output_dir ${CMAKE_CURRENT_BINARY_DIR}/help"
                 "-DSUCCEED=-checkpoint_every" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_good_impact_help PROPERTIES TIMEOUT 90 LABELS app)
