# SPDX-License-Identifier: BSD-2-Clause
# The impactsph executable rejects bad options: non-zero exit, and the error message names
# the option. One CTest entry per case: app_bad_<name> (plus app_good_* controls).
# One process: run the executable directly (MPI singleton), which halves the ~2 s that
# mpiexec start-up plus MPI_Abort take here; two processes: mpiexec.
set(IMPACTSPH_APP_LAUNCH1 "")
set(IMPACTSPH_APP_LAUNCH2 "${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${IMPACTSPH_MPI_FLAGS}")
string(REPLACE ";" " " IMPACTSPH_APP_LAUNCH2 "${IMPACTSPH_APP_LAUNCH2}")

# Each case runs in a folder of its own: the impact case writes into (and locks) its working
# directory by default, and the tests run in parallel.
function(impactsph_app_case name np expect args)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cases/${name})
  add_test(NAME app_bad_${name}
           COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_APP_LAUNCH${np}}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                   "-DARGS=${args}" "-DEXPECT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
  set_tests_properties(app_bad_${name} PROPERTIES PROCESSORS ${np} TIMEOUT 90 LABELS app
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cases/${name})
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
                 "-DARGS=-options_file ${PROJECT_SOURCE_DIR}/examples/sand-reference.opts -impact_resolution 6 -help -ts_max_steps 0 -diag_output_dir ${CMAKE_CURRENT_BINARY_DIR}/help -output_dir ${CMAKE_CURRENT_BINARY_DIR}/help"
                 "-DSUCCEED=-checkpoint_every" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_good_impact_help PROPERTIES TIMEOUT 90 LABELS app)

# ---- Issue 13: bad inputs that used to pass silently, each rejected with a message naming
# the option or file (exit status non-zero), on the coarse impact (D0/dx = 6), set-up only.
# -run_dir_overwrite: a second ctest in the same build tree starts the runs again (a run refuses a
# directory holding results without it)
set(IMPACT_OPTS "-options_file ${PROJECT_SOURCE_DIR}/examples/sand-reference.opts -impact_resolution 6 -sph_monitor 0 -diag_monitor 0 -output_interval 0 -run_dir_overwrite")
set(NOT_DIR ${PROJECT_SOURCE_DIR}/README.md/sub)  # a directory that cannot be created, also as root
impactsph_app_case(phases_duplicate 1 "-phases names 'gas' twice" "${IMPACT_OPTS} -phases gas,sand,plate,top,gas -ts_max_steps 0")
impactsph_app_case(cube_angles_count 1 "-impact_cube_angles takes 2 values (about x, then y [deg]), got 4" "${IMPACT_OPTS} -impact_shape cube -impact_cube_angles 45,0,10,20 -ts_max_steps 0")
impactsph_app_case(centre_shift_count 1 "-impact_centre_shift takes 3 values (x,y,z in dx), got 2" "${IMPACT_OPTS} -impact_centre_shift 0.5,0.5 -ts_max_steps 0")
impactsph_app_case(centre_search_value 1 "-impact_centre_search" "${IMPACT_OPTS} -impact_centre_search xz -ts_max_steps 0")
# The default centre offset searched in x, y holds -impact_gap: at D0/dx 12 the lowest point
# is 1 dx above the plate (centre 2.0833e-6 + 12.5e-6 m); the xyz search lifts it by 0.5 dx.
foreach(axes xy xyz)
  if(axes STREQUAL "xy")
    set(shifted "# droplet centre (1.04167e-06, 5.20833e-07, 1.45833e-05) m; lattice volume / nominal - 1 = 5.282e-03\n# droplet centre shifted by (0.5, 0.25, 0) dx")
  else()
    set(shifted "# droplet centre (1.04167e-06, 1.04167e-06, 1.5625e-05) m; lattice volume / nominal - 1 = 8.606e-04\n# droplet centre shifted by (0.5, 0.5, 0.5) dx")
  endif()
  add_test(NAME app_good_centre_search_${axes}
           COMMAND ${CMAKE_COMMAND} "-DLAUNCH=" "-DEXE=$<TARGET_FILE:impactsph-app>"
                   "-DARGS=${IMPACT_OPTS} -impact_resolution 12 -impact_centre_search ${axes} -ts_max_steps 0 -run_dir ${CMAKE_CURRENT_BINARY_DIR}/centre_search_${axes}"
                   "-DSUCCEED=${shifted}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
  set_tests_properties(app_good_centre_search_${axes} PROPERTIES TIMEOUT 90 LABELS app)
endforeach()
impactsph_app_case(centre_shift_range 1 "-impact_centre_shift: each offset must be in [0, 1) dx, got 0.5,1,0" "${IMPACT_OPTS} -impact_centre_shift 0.5,1,0 -ts_max_steps 0")
impactsph_app_case(plate_smaller_than_droplet 1 "-impact_D_w" "${IMPACT_OPTS} -impact_D_w 20e-6 -impact_D_in 10e-6 -ts_max_steps 0")
impactsph_app_case(droplet_wider_than_tube 1 "-impact_D_in" "${IMPACT_OPTS} -impact_H_out 10e-6 -impact_H_in 60e-6 -impact_D_in 20e-6 -ts_max_steps 0")
impactsph_app_case(ts_max_time_negative 1 "-ts_max_time must be finite and > 0" "${IMPACT_OPTS} -ts_max_time -1")
impactsph_app_case(ts_max_time_zero 1 "-ts_max_time must be finite and > 0" "${IMPACT_OPTS} -ts_max_time 0")
impactsph_app_case(ts_monitor_solution_vtk 1 "-ts_monitor_solution_vtk is not supported" "${IMPACT_OPTS} -ts_monitor_solution_vtk out-%03d.vts -ts_max_steps 0")
impactsph_app_case(unused_option_strict 1 "-impact_U00 250" "${IMPACT_OPTS} -impact_U00 250 -unused_options error -ts_max_steps 1")
impactsph_app_case(restart_verification_case 1 "-restart: this case does not continue from checkpoints" "-options_file ${PROJECT_SOURCE_DIR}/examples/verification/poiseuille-2d.opts -restart checkpoint.h5")
impactsph_app_case(diag_output_dir_uncreatable 1 "-diag_output_dir: cannot create the directory" "${IMPACT_OPTS} -diag_output_dir ${NOT_DIR} -ts_max_steps 1")
impactsph_app_case(diag_output_dir_uncreatable_np2 2 "-diag_output_dir: cannot create the directory" "${IMPACT_OPTS} -diag_output_dir ${NOT_DIR} -ts_max_steps 1")
impactsph_app_case(run_dir_uncreatable 1 "-run_dir: cannot create the directory" "${IMPACT_OPTS} -run_dir ${NOT_DIR}")
impactsph_app_case(run_dir_uncreatable_np2 2 "-run_dir: cannot create the directory" "${IMPACT_OPTS} -run_dir ${NOT_DIR}")
impactsph_app_case(checkpoint_dir_uncreatable 1 "-checkpoint_file: cannot create the directory" "${IMPACT_OPTS} -checkpoint_every 1 -checkpoint_file ${NOT_DIR}/ck.h5 -ts_max_steps 1")
string(REPEAT "n" 260 LONG_NAME)
impactsph_app_case(checkpoint_name_too_long 1 "NAME_MAX" "${IMPACT_OPTS} -checkpoint_every 1 -checkpoint_file ${CMAKE_CURRENT_BINARY_DIR}/${LONG_NAME}.h5 -ts_max_steps 1")
string(REPEAT "p/" 2100 LONG_PATH)
impactsph_app_case(run_dir_too_long 1 "PATH_MAX" "${IMPACT_OPTS} -run_dir ${CMAKE_CURRENT_BINARY_DIR}/${LONG_PATH}")
impactsph_app_case(shifting_A_negative 1 "-shifting_A must be in [0, 20], got -1" "-options_file ${PROJECT_SOURCE_DIR}/examples/verification/poiseuille-2d.opts -sph_terms_add shifting -shifting_A -1")
impactsph_app_case(shifting_speed_twice 1 "-shifting_speed_of_sound and -shifting_speed 2 m/s both set the reference speed U: give one" "-options_file ${PROJECT_SOURCE_DIR}/examples/verification/poiseuille-2d.opts -sph_terms_add shifting -shifting_speed_of_sound -shifting_speed 2")
impactsph_app_case(shifting_phases_wall 1 "-shifting_phases: plate is not a fluid phase of -phases" "${IMPACT_OPTS} -sph_terms_add shifting -shifting_phases sand,plate -ts_max_steps 0")
impactsph_app_case(imex_implicit_phases_wall 1 "-imex_implicit_phases: 'plate' is not a fluid phase (fluid phases: gas, sand)" "${IMPACT_OPTS} -ts_type arkimex -imex_implicit_phases sand,plate -ts_max_steps 0")
# Kick-drift-kick: its implicit viscosity without -ts_type kdk; an unknown TS type names the option.
impactsph_app_case(kdk_implicit_without_kdk 1 "-ts_kdk_implicit_viscosity needs -ts_type kdk (got -ts_type rk, the default)" "${IMPACT_OPTS} -ts_kdk_implicit_viscosity -ts_max_steps 0")
impactsph_app_case(kdk_implicit_with_arkimex 1 "-ts_kdk_implicit_viscosity needs -ts_type kdk (got -ts_type arkimex)" "${IMPACT_OPTS} -ts_type arkimex -ts_kdk_implicit_viscosity -ts_max_steps 0")
impactsph_app_case(ts_type_unknown 1 "Unknown TS type: kdkk" "${IMPACT_OPTS} -ts_type kdkk -ts_max_steps 0")
impactsph_app_case(explicit_part_without_split 1 "unit pressure_viscous_explicit is the explicit part of the IMEX split" "${IMPACT_OPTS} -sph_terms volume,eos,walls,pressure_viscous_explicit -ts_max_steps 0")
# At U0 = 1500 m/s (D0/dx = 6) a gas particle trapped under the droplet is driven 0.54 dx into
# the plate at step 9 (the failure seen at D0/dx = 20 at U0 = 250 m/s; step 11 with the former
# -impact_centre_search xyz, which lifted the droplet 0.25 dx at D0/dx 6):
# -impact_wall_penetration stop with the depth at 0.5 dx ends the run naming the particle.
impactsph_app_case(wall_penetration_stop 1 "wall penetration at step 9" "-options_file ${PROJECT_SOURCE_DIR}/examples/sand-reference.opts -impact_resolution 6 -impact_U0 1500 -impact_t_star_end 0.25 -output_interval 0 -sph_monitor 0 -diag_monitor 0 -impact_wall_penetration stop -impact_wall_penetration_depth 0.5 -run_dir ${CMAKE_CURRENT_BINARY_DIR}/penetration_stop -run_dir_overwrite")
impactsph_app_case(wall_penetration_depth_zero 1 "-impact_wall_penetration_depth must be > 0 and <= 10 dx, got 0" "${IMPACT_OPTS} -impact_wall_penetration_depth 0 -ts_max_steps 0")
# inf passes a bare x > 0: before the finite checks, -impact_U0 inf ran zero steps with t* nan and
# exit 0, a packing with -impact_pack_relax_time inf never ended, -viscosity_K nan or -1 was ignored.
impactsph_app_case(U0_inf 1 "-impact_U0 must be in (0, 1e5] m/s, got inf" "${IMPACT_OPTS} -impact_U0 inf -ts_max_steps 0")
impactsph_app_case(t_star_end_inf 1 "-impact_t_star_end must be finite and > 0, got inf" "${IMPACT_OPTS} -impact_t_star_end inf -ts_max_steps 0")
impactsph_app_case(pack_relax_time_inf 1 "-impact_pack_relax_time must be finite and >= 0, got 1., 2., inf" "${IMPACT_OPTS} -impact_stage pack -impact_pack_relax_time inf -ts_max_steps 0")
impactsph_app_case(viscosity_K_nan 1 "-viscosity_K must be finite and > 0, got nan" "${IMPACT_OPTS} -viscosity_K nan -ts_max_steps 0")
impactsph_app_case(viscosity_K_negative 1 "-viscosity_K must be finite and > 0, got -1" "${IMPACT_OPTS} -viscosity_K -1 -ts_max_steps 0")
impactsph_app_case(blowup_speed_inf 1 "-blowup_speed_over_c must be in (0, 1000]" "${IMPACT_OPTS} -blowup_speed_over_c inf -ts_max_steps 0")
impactsph_app_case(cost_from_t_star_nan 1 "-cost_from_t_star must be finite and >= 0, got nan" "${IMPACT_OPTS} -cost_report -cost_from_t_star nan -ts_max_steps 0")
impactsph_app_case(ts_max_time_inf 1 "-ts_max_time must be finite and > 0 s" "${IMPACT_OPTS} -ts_max_time inf")
# A file that is not HDF5 (here an options file) given as a state: HDF5's own error named neither.
impactsph_app_case(restart_not_hdf5 1 "-restart ${PROJECT_SOURCE_DIR}/examples/sand-reference.opts is not an HDF5 file" "${IMPACT_OPTS} -restart ${PROJECT_SOURCE_DIR}/examples/sand-reference.opts")
impactsph_app_case(packed_state_not_hdf5 1 "is not an HDF5 file" "${IMPACT_OPTS} -impact_packed_state ${PROJECT_SOURCE_DIR}/README.md -ts_max_steps 0")
impactsph_app_case(checkpoint_keep_zero 1 "-checkpoint_keep must be in [1, 1000]" "${IMPACT_OPTS} -checkpoint_every 1 -checkpoint_keep 0 -ts_max_steps 1")
# A misspelt option is reported as unused before the first step (and the run goes on).
add_test(NAME app_good_unused_option_warning
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=" "-DEXE=$<TARGET_FILE:impactsph-app>" "-DARGS=${IMPACT_OPTS} -impact_U00 250 -ts_max_steps 0 -run_dir ${CMAKE_CURRENT_BINARY_DIR}/unused"
                 "-DSUCCEED=option -impact_U00 was given but is not used" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_good_unused_option_warning PROPERTIES TIMEOUT 90 LABELS app)
# Blow-up with a dump that cannot be written: the message must not claim a dump.
add_test(NAME app_bad_blowup_dump_unwritable
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=" "-DEXE=$<TARGET_FILE:impactsph-app>"
                 "-DARGS=${IMPACT_OPTS} -blowup_speed_over_c 1e-3 -blowup_dump ${NOT_DIR}/blowup -run_dir ${CMAKE_CURRENT_BINARY_DIR}/blowup"
                 "-DEXPECT=numerical blow-up" "-DOUTPUT=no state dump: cannot write" "-DFORBID=state dumped to"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_bad_blowup_dump_unwritable PROPERTIES TIMEOUT 90 LABELS app)
add_test(NAME app_good_blowup_dump_written
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=" "-DEXE=$<TARGET_FILE:impactsph-app>"
                 "-DARGS=${IMPACT_OPTS} -blowup_speed_over_c 1e-3 -run_dir ${CMAKE_CURRENT_BINARY_DIR}/blowup_ok"
                 "-DEXPECT=numerical blow-up" "-DOUTPUT=state dumped to ${CMAKE_CURRENT_BINARY_DIR}/blowup_ok/blowup-rank0.csv"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_good_blowup_dump_written PROPERTIES TIMEOUT 90 LABELS app)

# Files given to -restart and -impact_packed_state must be what the run expects.
set(STATE_DIR ${CMAKE_CURRENT_BINARY_DIR}/state_files)
add_test(NAME app_state_files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/state_files.sh ${STATE_DIR} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${IMPACTSPH_MPI_FLAGS}
                 -- $<TARGET_FILE:impactsph-app> -options_file ${PROJECT_SOURCE_DIR}/examples/sand-reference.opts -impact_resolution 6
                 -sph_monitor 0 -diag_monitor 0 -output_interval 0)
set_tests_properties(app_state_files PROPERTIES PROCESSORS 2 TIMEOUT 120 LABELS app FIXTURES_SETUP app_state_files)
function(impactsph_state_case name np expect args)
  impactsph_app_case(${name} ${np} "${expect}" "${args}")
  set_tests_properties(app_bad_${name} PROPERTIES FIXTURES_REQUIRED app_state_files)
endfunction()
impactsph_state_case(restart_phases_reordered 1 "give -phases gas,sand,plate,top" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -phases sand,gas,plate,top")
impactsph_state_case(restart_phases_reordered_np2 2 "give -phases gas,sand,plate,top" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -phases sand,gas,plate,top")
impactsph_state_case(restart_packed_state 1 "is a packed state" "${IMPACT_OPTS} -restart ${STATE_DIR}/packed.h5")
impactsph_state_case(restart_packed_state_np2 2 "is a packed state" "${IMPACT_OPTS} -restart ${STATE_DIR}/packed.h5")
impactsph_state_case(packed_state_is_checkpoint 1 "is a checkpoint (step 4" "${IMPACT_OPTS} -impact_packed_state ${STATE_DIR}/ck.h5 -ts_max_steps 0")
impactsph_state_case(restart_other_resolution 1 "-impact_resolution 7" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck7.h5")
impactsph_state_case(restart_other_material 1 "-sand_mu 5" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -sand_mu 5")
impactsph_state_case(restart_other_geometry 1 "-impact_D_w" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -impact_D_w 0.13e-3")
impactsph_state_case(restart_nothing_left 1 "nothing left to run" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -ts_max_steps 3")
impactsph_state_case(restart_latest_none 1 "-restart latest: no valid checkpoint" "${IMPACT_OPTS} -restart latest -run_dir ${STATE_DIR}/empty")
impactsph_state_case(restart_latest_none_np2 2 "-restart latest: no valid checkpoint" "${IMPACT_OPTS} -restart latest -run_dir ${STATE_DIR}/empty")

# The README's listing (-help, with or without -ts_max_steps 0) leaves a finished run's
# directory byte for byte (checksums before and after) and creates nothing.
add_test(NAME app_help_writes_nothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/help_writes_nothing.sh ${CMAKE_CURRENT_BINARY_DIR}/help_nothing ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:impactsph-app>)
set_tests_properties(app_help_writes_nothing PROPERTIES TIMEOUT 120 LABELS app)
# Array options with a value too many (PETSc dropped the extra values silently).
impactsph_app_case(upper_count_extra 1 "-domain_upper needs 3 values (one per axis), got 4" "-dx 0.1 -domain_upper 1,1,1,1")
impactsph_app_case(diag_impact_point_count 1 "-diag_impact_point takes x,y (2 values), got 3" "${IMPACT_OPTS} -diag_impact_point 0,0,0 -ts_max_steps 0")
# -help of a verification case lists its options and exits 0 (its checks need steps; the
# README's -help -ts_max_steps 0 used to end in "check(s) failed").
add_test(NAME app_good_verification_help
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=" "-DEXE=$<TARGET_FILE:impactsph-app>"
                 "-DARGS=-options_file ${PROJECT_SOURCE_DIR}/examples/verification/poiseuille-2d.opts -help -ts_max_steps 0"
                 "-DSUCCEED=-ts_max_time" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_good_verification_help PROPERTIES TIMEOUT 90 LABELS app)

# Values PETSc would take without a word (core/options.hpp): an option without its value
# (PETSc keeps the default), a word for a number, an integer beyond PetscInt (PETSc wraps it).
impactsph_app_case(value_missing 1 "-impact_resolution needs a value" "${IMPACT_OPTS} -ts_max_steps 0 -impact_resolution")
impactsph_app_case(value_missing_np2 2 "-impact_resolution needs a value" "${IMPACT_OPTS} -ts_max_steps 0 -impact_resolution")
impactsph_app_case(value_not_a_number 1 "-impact_U0 needs a number, got 'fast'" "${IMPACT_OPTS} -impact_U0 fast -ts_max_steps 0")
impactsph_app_case(value_not_an_integer 1 "-dim needs an integer, got 'abc'" "-dim abc")
impactsph_app_case(integer_beyond_range 1 "-checkpoint_every 4294967297 is beyond the integers" "${IMPACT_OPTS} -checkpoint_every 4294967297 -ts_max_steps 1")
impactsph_app_case(ts_max_steps_beyond_range 1 "-ts_max_steps 4294967297 is beyond the integers" "${IMPACT_OPTS} -ts_max_steps 4294967297")
impactsph_app_case(restart_without_file 1 "-restart needs a value" "${IMPACT_OPTS} -restart")
impactsph_app_case(array_not_finite 1 "-impact_cube_angles needs finite values" "${IMPACT_OPTS} -impact_shape cube -impact_cube_angles nan,0 -ts_max_steps 0")
impactsph_app_case(gravity_not_finite 1 "-gravity needs finite values" "${IMPACT_OPTS} -gravity 0,0,nan -ts_max_steps 0")
# A step too small to advance the time (here from a finite, absurd gravity) is a blow-up, not
# an endless loop or a diagnostics error.
impactsph_app_case(gravity_huge 1 "-gravity components must be in [-1e7, 1e7] m/s^2" "${IMPACT_OPTS} -gravity 0,0,-1e300 -ts_max_steps 2")
# The scheme's units: an empty list, a force without the state units it reads.
impactsph_app_case(sph_terms_empty 1 "-sph_terms needs comma-separated names, got an empty entry" "${IMPACT_OPTS} -sph_terms , -ts_max_steps 1")
impactsph_app_case(sph_terms_without_state 1 "which no unit of the list computes" "${IMPACT_OPTS} -sph_terms pressure_viscous,walls -ts_max_steps 1")
# Values far outside any material or run, refused by name (they ended as a blow-up at step 0 or a run that cannot end).
impactsph_app_case(density_huge 1 "-sand_rho0 must be in (0, 1e+06] kg/m^3, got 1e+308" "${IMPACT_OPTS} -sand_rho0 1e308 -ts_max_steps 0")
impactsph_app_case(viscosity_huge 1 "-gas_mu must be in [0, 1e+15] Pa s" "${IMPACT_OPTS} -gas_mu 1e308 -ts_max_steps 0")
impactsph_app_case(sound_speed_huge 1 "-sand_c must be in (0, 1e+08] m/s" "${IMPACT_OPTS} -sand_c 1e308 -ts_max_steps 0")
impactsph_app_case(sigma_huge 1 "-sigma_gas_sand must be in [0, 1000" "${IMPACT_OPTS} -sigma_gas_sand 1e308 -ts_max_steps 0")
impactsph_app_case(p_back_huge 1 "-p_back must be in [0, 1e+12] Pa" "${IMPACT_OPTS} -p_back 1e308 -ts_max_steps 0")
impactsph_app_case(impact_speed_huge 1 "-impact_U0 must be in (0, 1e5] m/s" "${IMPACT_OPTS} -impact_U0 1e308 -ts_max_steps 0")
impactsph_app_case(droplet_huge 1 "-impact_D0 must be in (0, 1] m" "${IMPACT_OPTS} -impact_D0 1e308 -ts_max_steps 0")
impactsph_app_case(impact_cells_per_radius 1 "-neighbour_cells_per_radius must be in [1, 8], got 99" "${IMPACT_OPTS} -neighbour_cells_per_radius 99 -ts_max_steps 0")
impactsph_app_case(run_without_end 1 "steps away at this step's dt" "${IMPACT_OPTS} -impact_t_star_end 1e308")
impactsph_app_case(run_without_end_speed 1 "steps away at this step's dt" "${IMPACT_OPTS} -impact_U0 1e-300")
impactsph_app_case(run_without_end_max_time 1 "steps away at this step's dt" "-options_file ${PROJECT_SOURCE_DIR}/examples/verification/poiseuille-2d.opts -ts_max_time 1e308")
impactsph_app_case(couette_supersonic 1 "-couette_velocity must be below -fluid_c" "-options_file ${PROJECT_SOURCE_DIR}/examples/verification/couette-2d.opts -couette_velocity 1e308")
impactsph_app_case(interface_height_negative 1 "-interface_height must be in (0, 0.001) m, got -1" "-options_file ${PROJECT_SOURCE_DIR}/examples/verification/two-phase-poiseuille-2d.opts -interface_height -1")
# A case beyond the node's memory (below PETSc's index range), refused before any allocation.
impactsph_app_case(impact_beyond_memory 1 "the case holds about 1.86e+08 particles (-impact_resolution" "${IMPACT_OPTS} -impact_resolution 200 -ts_max_steps 0")
# PETSc's adaptor, solver and process-grid options, checked before PETSc reads them.
impactsph_app_case(ts_adapt_dt_max_negative 1 "-ts_adapt_dt_max (the largest time step [s]) must be > 0" "${IMPACT_OPTS} -ts_adapt_dt_max -1 -ts_max_steps 0")
impactsph_app_case(ksp_rtol_negative 1 "-ksp_rtol (the relative residual tolerance [-]) must be in (0, 1]" "${IMPACT_OPTS} -options_file ${PROJECT_SOURCE_DIR}/examples/kdk-split.opts -ksp_rtol -1 -ts_max_steps 0")
impactsph_app_case(processors_not_dividing_np2 2 "-da_processors_x must be a whole number in [1, 2] that divides the 2 ranks, got 3" "${IMPACT_OPTS} -da_processors_x 3 -ts_max_steps 0")
impactsph_app_case(processors_wrapped 1 "-da_processors_x 99999999999 is beyond the integers" "${IMPACT_OPTS} -da_processors_x 99999999999 -ts_max_steps 0")
# Lists: an empty entry or one named twice.
impactsph_app_case(phases_empty_entry 1 "-phases needs comma-separated names, got an empty entry as entry 2" "${IMPACT_OPTS} -phases gas,,sand,plate,top -ts_max_steps 0")
impactsph_app_case(output_fields_twice 1 "-output_fields names 'velocity' twice" "${IMPACT_OPTS} -output_fields velocity,velocity -ts_max_steps 0")
impactsph_app_case(units_twice 1 "-sph_terms_add names 'shifting' twice" "${IMPACT_OPTS} -sph_terms_add shifting,shifting -ts_max_steps 0")
impactsph_app_case(droplet_phase_wall 1 "-impact_droplet_phase plate names a wall phase (-plate_wall noslip): the droplet must be a fluid" "${IMPACT_OPTS} -impact_droplet_phase plate -ts_max_steps 0")
# Output files checked before the first step (the packed state is written only at the end).
impactsph_app_case(pack_output_uncreatable 1 "-impact_pack_output: cannot create the directory" "${IMPACT_OPTS} -impact_stage pack -impact_pack_output ${NOT_DIR}/p.h5 -ts_max_steps 1")
impactsph_app_case(checkpoint_file_directory 1 "is a directory, not a file" "${IMPACT_OPTS} -checkpoint_every 1 -checkpoint_file ${CMAKE_CURRENT_BINARY_DIR} -ts_max_steps 1")
# Verification cases: a tolerance that passes anything, sizes outside their range.
impactsph_app_case(verify_tolerance_inf 1 "-verify_tolerance must be in (0, 1]" "-options_file ${PROJECT_SOURCE_DIR}/examples/verification/poiseuille-2d.opts -verify_tolerance inf")
impactsph_app_case(channel_columns_huge 1 "-channel_columns must be at most 100000" "-options_file ${PROJECT_SOURCE_DIR}/examples/verification/poiseuille-2d.opts -channel_columns 100000000")
impactsph_app_case(wall_layers_negative 1 "-wall_layers must be in [0, 1000]" "-options_file ${PROJECT_SOURCE_DIR}/examples/verification/hydrostatic-2d.opts -wall_layers -2")
# A restart that changes the physics, a damaged state file.
impactsph_state_case(restart_other_U0 1 "was written with -impact_U0 250" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -impact_U0 300")
impactsph_state_case(restart_other_shape 1 "was written with -impact_shape sphere, this run has -impact_shape cube" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -impact_shape cube")
impactsph_state_case(restart_as_packing 1 "was written with -impact_stage run, this run has -impact_stage pack" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -impact_stage pack")
# The scheme's units and their options are part of the physics a restart continues.
impactsph_state_case(restart_other_units 1 "was written with -sph_terms volume,eos,walls,pressure_viscous,surface_tension,gravity, this run has -sph_terms volume,eos,walls,pressure_viscous,surface_tension,gravity,shifting" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -sph_terms_add shifting")
impactsph_state_case(restart_other_K_mode 1 "was written with -viscosity_K_mode lattice, this run has -viscosity_K_mode continuum" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -viscosity_K_mode continuum")
impactsph_state_case(restart_K_given 1 "this run has -viscosity_K 20 (a restart continues" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -viscosity_K 20")
impactsph_state_case(restart_other_eta 1 "was written with -viscosity_eta_over_h 0.1, this run has -viscosity_eta_over_h 0.05" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -viscosity_eta_over_h 0.05")
impactsph_state_case(restart_other_impedance_np2 2 "was written with -outflow_impedance 1, this run has -outflow_impedance 0.5" "${IMPACT_OPTS} -restart ${STATE_DIR}/ck.h5 -outflow_impedance 0.5")
impactsph_state_case(restart_truncated 1 "is a damaged HDF5 file" "${IMPACT_OPTS} -restart ${STATE_DIR}/truncated.h5")
impactsph_state_case(restart_altered 1 "altered.h5 is damaged: its particle field /particles/velocity differs from the checksum" "${IMPACT_OPTS} -restart ${STATE_DIR}/altered.h5")
# A checkpoint whose last eighth is zeroed opens but its objects do not: named as damaged,
# without HDF5's own error stack.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cases/restart_zeroed_tail)
add_test(NAME app_bad_restart_zeroed_tail
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=" "-DEXE=$<TARGET_FILE:impactsph-app>" "-DARGS=${IMPACT_OPTS} -restart ${STATE_DIR}/zeroed.h5"
                 "-DEXPECT=zeroed.h5 is a damaged HDF5 file (truncated, or its end overwritten): it opens but its datasets cannot be read"
                 "-DFORBID=HDF5-DIAG" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_bad_restart_zeroed_tail PROPERTIES TIMEOUT 90 LABELS app FIXTURES_REQUIRED app_state_files
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cases/restart_zeroed_tail)
# A droplet lighter than the gas (a typo such as -sand_rho0 5) is refused unless asked for.
impactsph_app_case(droplet_lighter_than_gas 1 "-sand_rho0 5 kg/m^3 is not above the gas's -gas_rho0 10 kg/m^3" "${IMPACT_OPTS} -sand_rho0 5 -ts_max_steps 0")
# An option given twice with different values on the command line is warned about.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cases/option_twice)
add_test(NAME app_good_option_twice_warning
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=" "-DEXE=$<TARGET_FILE:impactsph-app>" "-DARGS=${IMPACT_OPTS} -impact_U0 200 -impact_U0 250 -ts_max_steps 0"
                 "-DSUCCEED=WARNING: option -impact_U0 is given twice on the command line with different values (200, then 250): the last one is used"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_good_option_twice_warning PROPERTIES TIMEOUT 90 LABELS app WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cases/option_twice)
impactsph_state_case(restart_altered_np2 2 "altered.h5 is damaged: its particle field /particles/velocity differs from the checksum" "${IMPACT_OPTS} -restart ${STATE_DIR}/altered.h5")
impactsph_state_case(restart_state_altered 1 "altered_state.h5 is damaged: its dataset /state/impact_diagnostics.reals differs from the checksum" "${IMPACT_OPTS} -restart ${STATE_DIR}/altered_state.h5")
# -restart latest passes over a newest checkpoint damaged in place to the valid one before it.
foreach(np 1 2)
  add_test(NAME app_good_restart_latest_damaged_np${np}
           COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_APP_LAUNCH${np}}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                   "-DARGS=${IMPACT_OPTS} -run_dir ${CMAKE_CURRENT_BINARY_DIR}/latest_damaged_np${np} -checkpoint_file ${STATE_DIR}/damaged/ck.h5 -restart latest -ts_max_steps 3"
                   "-DSUCCEED=# restart: continuing at step 2"
                   "-DOUTPUT=# restart latest: skipping ${STATE_DIR}/damaged/ck.h5 (step 4): damaged, its dataset /particles/velocity differs"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
  set_tests_properties(app_good_restart_latest_damaged_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 90 LABELS app
                       FIXTURES_REQUIRED app_state_files)
endforeach()
# An options file that includes itself (PETSc recursed until the stack overflowed).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/self.opts "-options_file ${CMAKE_CURRENT_BINARY_DIR}/self.opts\n")
add_test(NAME app_bad_options_file_cycle
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=" "-DEXE=$<TARGET_FILE:impactsph-app>" "-DARGS=-options_file ${CMAKE_CURRENT_BINARY_DIR}/self.opts"
                 "-DEXPECT_PLAIN=includes itself" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_app.cmake)
set_tests_properties(app_bad_options_file_cycle PROPERTIES TIMEOUT 90 LABELS app)

# ---- Outputs that would overwrite one another or a non-file, TS and matrix types the scheme
# cannot serve, switches with a wrong word, a force listed twice, a domain beyond 32-bit counts.
set(OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/outputs)
execute_process(COMMAND mkfifo ${CMAKE_CURRENT_BINARY_DIR}/not_regular_fifo ERROR_QUIET)  # a path that exists and is no regular file
impactsph_app_case(output_csv_is_summary 1 "-diag_output_dir (summary.json) ${OUT_DIR}/a/summary.json is also the output file of -diag_output_dir, -diag_csv"
                   "${IMPACT_OPTS} -run_dir ${OUT_DIR}/a -diag_csv summary.json -ts_max_steps 1")
impactsph_app_case(output_snapshot_is_checkpoint 1 "is also the output file of -output_dir, -output_basename"
                   "${IMPACT_OPTS} -run_dir ${OUT_DIR}/b -output_interval 0 -output_every 1 -output_basename checkpoint -checkpoint_every 1 -ts_max_steps 1")
impactsph_app_case(output_csv_is_snapshot_xmf 1 "-diag_csv ${OUT_DIR}/c/particles.xmf is also the output file of -output_dir, -output_basename"
                   "${IMPACT_OPTS} -run_dir ${OUT_DIR}/c -output_interval 0 -output_every 1 -diag_csv particles.xmf -ts_max_steps 1")
impactsph_app_case(checkpoint_not_regular 1 "-checkpoint_file ${CMAKE_CURRENT_BINARY_DIR}/not_regular_fifo exists and is not a regular file"
                   "${IMPACT_OPTS} -run_dir ${OUT_DIR}/d -checkpoint_every 1 -checkpoint_file ${CMAKE_CURRENT_BINARY_DIR}/not_regular_fifo -ts_max_steps 1")
impactsph_app_case(checkpoint_not_regular_np2 2 "-checkpoint_file ${CMAKE_CURRENT_BINARY_DIR}/not_regular_fifo exists and is not a regular file"
                   "${IMPACT_OPTS} -run_dir ${OUT_DIR}/e -checkpoint_every 1 -checkpoint_file ${CMAKE_CURRENT_BINARY_DIR}/not_regular_fifo -ts_max_steps 1")
impactsph_app_case(pressure_map_bins 1 "at most 1e7 bins are allowed"
                   "${IMPACT_OPTS} -run_dir ${OUT_DIR}/f -diag_axisymmetric_pressure_times 0.01 -diag_axisymmetric_dr 1e-300 -ts_max_steps 1")
impactsph_app_case(terms_pressure_twice 1 "'pressure' adds a force that 'pressure_viscous' already adds" "${IMPACT_OPTS} -sph_terms_add pressure -ts_max_steps 0")
impactsph_app_case(terms_viscosity_twice 1 "'viscosity' adds a force that 'pressure_viscous' already adds" "${IMPACT_OPTS} -sph_terms_add viscosity -ts_max_steps 0")
impactsph_app_case(ts_type_implicit 1 "-ts_type beuler is not supported" "${IMPACT_OPTS} -ts_type beuler -ts_max_steps 1")
impactsph_app_case(ts_max_steps_negative 1 "-ts_max_steps must be >= 0, got -1" "${IMPACT_OPTS} -ts_max_steps -1")
impactsph_app_case(ts_dt_negative 1 "-ts_dt must be finite and > 0 s" "${IMPACT_OPTS} -ts_dt -1 -ts_max_steps 1")
impactsph_app_case(mat_type_dense 1 "-mat_type seqdense is not supported for the implicit viscosity's Jacobian" "${IMPACT_OPTS} -ts_type arkimex -mat_type dense -ts_max_steps 1")
impactsph_app_case(switch_word 1 "-cost_report is a switch: give it alone or with true/false" "${IMPACT_OPTS} -cost_report maybe -ts_max_steps 0")
impactsph_app_case(domain_sites 1 "lattice sites at dx" "${IMPACT_OPTS} -impact_D_w 1 -ts_max_steps 0")
impactsph_app_case(domain_sites_tiny_dx 1 "lattice sites at dx = 1.66667e-21 m" "${IMPACT_OPTS} -impact_D0 1e-20 -ts_max_steps 0")
impactsph_app_case(impact_point_far 1 "m must lie within 10 D0" "${IMPACT_OPTS} -diag_impact_point 1,1 -ts_max_steps 0")
impactsph_app_case(impact_distance_huge 1 "-diag_impact_distance must be in (0, 10]" "${IMPACT_OPTS} -diag_impact_distance 1e308 -ts_max_steps 0")
impactsph_app_case(contact_layer_huge 1 "-diag_contact_layer must be in (0, 10]" "${IMPACT_OPTS} -diag_contact_layer 1e308 -ts_max_steps 0")
impactsph_app_case(blowup_speed_huge 1 "-blowup_speed_over_c must be in (0, 1000]" "${IMPACT_OPTS} -blowup_speed_over_c 1e308 -ts_max_steps 0")
impactsph_app_case(cost_projection_huge 1 "-cost_project_resolution must be in (0, 1000]" "${IMPACT_OPTS} -cost_report -cost_project_resolution 1e308 -ts_max_steps 0")
impactsph_app_case(cost_kick_weight_negative 1 "-cost_kick_weight must be in [0, 1000], got -1" "${IMPACT_OPTS} -cost_report -cost_kick_weight -1 -ts_max_steps 0")
# The load balance's options (parallel/balance.hpp), checked before any cut.
impactsph_app_case(balance_every_negative 2 "-domain_balance_every must be in [0, 1e9] (steps), got -1" "${IMPACT_OPTS} -domain_balance_every -1 -ts_max_steps 0")
impactsph_app_case(balance_weight_nan 1 "-domain_balance_implicit_weight must be in [0, 1000], got nan" "${IMPACT_OPTS} -domain_balance_every 5 -domain_balance_implicit_weight nan -ts_max_steps 0")
impactsph_app_case(verify_tolerance_huge 1 "-verify_tolerance must be in (0, 1]" "-options_file ${PROJECT_SOURCE_DIR}/examples/verification/poiseuille-2d.opts -verify_tolerance 1e308 -ts_max_steps 0")

# The dynamic surface-tension cases (capillary-wave-2d, oscillating-droplet-2d): their own
# options, checked before any particle is placed.
impactsph_app_case(wave_length_negative 1 "-wave_length" "-case capillary-wave-2d -dim 2 -phases liquid,gas -sigma_liquid_gas 1 -wave_length -1")
impactsph_app_case(wave_amplitude_zero 1 "-wave_amplitude" "-case capillary-wave-2d -dim 2 -phases liquid,gas -sigma_liquid_gas 1 -wave_amplitude 0")
impactsph_app_case(wave_box_too_low 1 "-wave_box_height" "-case capillary-wave-2d -dim 2 -phases liquid,gas -sigma_liquid_gas 1 -wave_box_height 0.1")
impactsph_app_case(wave_rows_off_lattice 1 "-wave_box_height" "-case capillary-wave-2d -dim 2 -phases liquid,gas -sigma_liquid_gas 1 -dx 0.0125 -wave_box_height 0.5125")
impactsph_app_case(wave_no_sigma 1 "-sigma_liquid_gas" "-case capillary-wave-2d -dim 2 -phases liquid,gas")
impactsph_app_case(droplet_damping_tolerance 1 "-verify_damping_tolerance" "-case oscillating-droplet-2d -dim 2 -phases liquid,gas -sigma_liquid_gas 1 -verify_damping_tolerance 2")
