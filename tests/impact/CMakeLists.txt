# SPDX-License-Identifier: BSD-2-Clause
# The impact package (src/impact/): its set-up and diagnostics on their own (setup/,
# diagnostics/), then the case as the application runs it (below).
add_subdirectory(setup)
add_subdirectory(diagnostics)

# The coarse sand impact (D0/dx = 6) in the geometry of Figure 2 runs through first
# contact without blow-up; no fluid particle ends inside a wall; the mass balance by
# particle counts is exactly zero; the time series is bitwise equal on 1 and 2 ranks. One
# inlet layer crosses (t* 0.17; one every t* 1.67): the inlet flux is reported not measured
# (it printed nan; with gas crossing back and forth at the inlet plane, exactly 0).
set(IMPACT_BASE_ARGS -options_file ${PROJECT_SOURCE_DIR}/examples/sand-reference.opts -impact_resolution 6
    -impact_t_star_end 0.25 -sph_monitor 0 -output_interval 5e-9)
# -run_dir_overwrite: a second ctest in the same build tree starts the runs again (a run refuses
# a directory holding results without it; the reliability checks use the base arguments)
set(IMPACT_ARGS ${IMPACT_BASE_ARGS} -run_dir_overwrite)
foreach(np 1 2)
  add_test(NAME impact_sand_coarse_np${np}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${CMAKE_CURRENT_BINARY_DIR}/impact_np${np}.log
                   "^time_of_impact [0-9]" "^fluid_particles_in_walls 0 " "^gas_mass_balance 0 " "^droplet_mass_balance 0 "
                   "^gas_entered_through_inlet [1-9]"
                   "^inlet_mass_flux_measured - kg/s \\(not measured: fewer than two inlet layer crossings"
                   "^inlet_mass_flux_rel_error - - \\(not measured: fewer than two inlet layer crossings" --
                   ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${IMPACTSPH_MPI_FLAGS}
                   $<TARGET_FILE:impactsph-app> ${IMPACT_ARGS} -diag_output_dir ${CMAKE_CURRENT_BINARY_DIR}/np${np}
                   -output_dir ${CMAKE_CURRENT_BINARY_DIR}/np${np})
  set_tests_properties(impact_sand_coarse_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300 FIXTURES_SETUP impact_coarse)
endforeach()
add_test(NAME impact_sand_coarse_1_vs_2_ranks
         COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/np1/impact.csv
                 ${CMAKE_CURRENT_BINARY_DIR}/np2/impact.csv)
set_tests_properties(impact_sand_coarse_1_vs_2_ranks PROPERTIES FIXTURES_REQUIRED impact_coarse)

# Kick-drift-kick (-ts_type kdk: one evaluation per step) on the same coarse impact: the same
# checks, bitwise equal on 1 and 2 ranks, and interrupted at step 50 and restarted from the
# step-40 checkpoint on 2 and on 1 rank equal to the uninterrupted runs byte for byte (the
# step rates of the last evaluation travel in the checkpoint).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/kdk)
foreach(np 1 2)
  add_test(NAME impact_sand_coarse_kdk_np${np}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${CMAKE_CURRENT_BINARY_DIR}/kdk/impact_np${np}.log
                   "^time_of_impact [0-9]" "^fluid_particles_in_walls 0 " "^gas_mass_balance 0 " "^droplet_mass_balance 0 " --
                   ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${IMPACTSPH_MPI_FLAGS}
                   $<TARGET_FILE:impactsph-app> ${IMPACT_ARGS} -ts_type kdk -diag_output_dir ${CMAKE_CURRENT_BINARY_DIR}/kdk/np${np}
                   -output_dir ${CMAKE_CURRENT_BINARY_DIR}/kdk/np${np})
  set_tests_properties(impact_sand_coarse_kdk_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300 FIXTURES_SETUP impact_coarse_kdk LABELS time)
endforeach()
add_test(NAME impact_sand_coarse_kdk_1_vs_2_ranks
         COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/kdk/np1/impact.csv
                 ${CMAKE_CURRENT_BINARY_DIR}/kdk/np2/impact.csv)
set_tests_properties(impact_sand_coarse_kdk_1_vs_2_ranks PROPERTIES FIXTURES_REQUIRED impact_coarse_kdk LABELS time)
add_test(NAME impact_restart_kdk
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_check.sh ${CMAKE_CURRENT_BINARY_DIR}/kdk/restart
                 ${CMAKE_CURRENT_BINARY_DIR}/kdk/np1 ${CMAKE_CURRENT_BINARY_DIR}/kdk/np2 --
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${IMPACTSPH_MPI_FLAGS} --
                 $<TARGET_FILE:impactsph-app> ${IMPACT_ARGS} -ts_type kdk)
set_tests_properties(impact_restart_kdk PROPERTIES PROCESSORS 2 TIMEOUT 300 FIXTURES_REQUIRED impact_coarse_kdk LABELS time)

# Kick-drift-kick with the sand's viscosity implicit (examples/kdk-split.opts) on the coarse
# impact, 2 ranks, through first contact: the usual checks, and the cost report's account of
# the kicks (bench/scaling-model reads it). The rows are the droplet (114 particles, all rows)
# and the gas within R = 3 dx of it: fewer than the 2,000 particles of a (D0 + 2R)^3 box
# (D0 = 25 um, D0 + 2R = 50 um); the most loaded of the 2 ranks holds between half and all
# of them; their box is about D0 + 2R across (measured 53 um), centred on the droplet's axis
# (domain centre + 1.04 um) within a dx (4.2 um).
add_test(NAME impact_sand_coarse_kdk_split_np2
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${CMAKE_CURRENT_BINARY_DIR}/kdk_split_np2.log
                 "^time_of_impact [0-9]" "^fluid_particles_in_walls 0 " "^gas_mass_balance 0 " "^droplet_mass_balance 0 "
                 =cost_implicit_kicks_per_step:1:1 =cost_implicit_rows_mean:114:2000 =cost_implicit_rows_imbalance:1:2
                 =cost_implicit_extent_x:25e-6:65e-6 =cost_implicit_extent_y:25e-6:65e-6
                 =cost_implicit_centre_x:86.0e-6:94.4e-6 =cost_implicit_centre_y:86.0e-6:94.4e-6
                 =cost_implicit_ksp_iterations_per_kick:1:100 --
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${IMPACTSPH_MPI_FLAGS}
                 $<TARGET_FILE:impactsph-app> ${IMPACT_ARGS} -options_file ${PROJECT_SOURCE_DIR}/examples/kdk-split.opts
                 -output_interval 0 -cost_report -diag_output_dir ${CMAKE_CURRENT_BINARY_DIR}/kdk_split_np2
                 -output_dir ${CMAKE_CURRENT_BINARY_DIR}/kdk_split_np2)
set_tests_properties(impact_sand_coarse_kdk_split_np2 PROPERTIES PROCESSORS 2 TIMEOUT 300 LABELS time)

# The process grid cut by the particles' weights (-domain_balance_every): rk 3 on 8 ranks
# equal to 1 rank byte for byte with its owned counts balanced; kdk-split on 3 ranks with
# its ranks' loads balanced and a restart that keeps the cuts (tests/impact/balance_check.sh).
add_test(NAME impact_balance
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/balance_check.sh ${CMAKE_CURRENT_BINARY_DIR}/balance ${CMAKE_CURRENT_BINARY_DIR}/np1
                 ${PROJECT_SOURCE_DIR}/examples/kdk-split.opts --
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${IMPACTSPH_MPI_FLAGS} --
                 $<TARGET_FILE:impactsph-app> ${IMPACT_ARGS})
set_tests_properties(impact_balance PROPERTIES PROCESSORS 2 TIMEOUT 300 FIXTURES_REQUIRED impact_coarse LABELS parallel)

# IMEX on the coarse impact, 12 steps before first contact: (i) an evaluation at the positions
# of the last one keeps the cell list, volumes and EOS (-sph_reuse_state, the IFunction at the
# previous stage's value): impact.csv byte-equal with it off, on 1 rank (full implicit
# viscosity) and on 2 ranks (-imex_implicit_phases sand: only the sand's viscosity implicit).
# (IMEX is not bitwise across rank counts: the Krylov dot products are MPI reductions.)
# (ii) the split (the gas's viscous force explicit) agrees with the full implicit viscosity:
# the droplet's lowest point within 1e-5 of its range (measured 1.5e-7), the raw normal force
# within 1e-3 (measured 3.1e-4: in these first steps F_N is the gas's pressure and viscous
# stress on the plate, where the two time discretisations differ; 5e-6 at D0/dx 10 after 30
# steps). The split itself against exact answers: verify_two-phase-poiseuille-2d_split.
set(IMPACT_IMEX_ARGS ${IMPACT_ARGS} -impact_t_star_end 0.5 -impact_gap 0.5 -ts_max_steps 12 -ts_type arkimex
    -snes_type ksponly -ksp_rtol 1e-8 -output_interval 0)
foreach(variant full_np1 full_np1_noreuse split_np2 split_np2_noreuse)
  string(REGEX MATCH "np([12])" _np "${variant}")
  set(np ${CMAKE_MATCH_1})
  set(extra "")
  if(variant MATCHES "split")
    list(APPEND extra -imex_implicit_phases sand)
  endif()
  if(variant MATCHES "noreuse")
    list(APPEND extra -sph_reuse_state 0)
  endif()
  add_test(NAME impact_imex_${variant}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${CMAKE_CURRENT_BINARY_DIR}/imex_${variant}.log
                   "^fluid_particles_in_walls 0 " "^droplet_mass_balance 0 " --
                   ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${IMPACTSPH_MPI_FLAGS}
                   $<TARGET_FILE:impactsph-app> ${IMPACT_IMEX_ARGS} ${extra}
                   -diag_output_dir ${CMAKE_CURRENT_BINARY_DIR}/imex_${variant} -output_dir ${CMAKE_CURRENT_BINARY_DIR}/imex_${variant})
  set_tests_properties(impact_imex_${variant} PROPERTIES PROCESSORS ${np} TIMEOUT 300 FIXTURES_SETUP impact_imex LABELS imex)
endforeach()
foreach(v full_np1 split_np2)
  add_test(NAME impact_imex_reuse_state_bitwise_${v}
           COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/imex_${v}/impact.csv
                   ${CMAKE_CURRENT_BINARY_DIR}/imex_${v}_noreuse/impact.csv)
  set_tests_properties(impact_imex_reuse_state_bitwise_${v} PROPERTIES FIXTURES_REQUIRED impact_imex LABELS imex)
endforeach()
add_test(NAME impact_imex_split_vs_full
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_columns.py ${CMAKE_CURRENT_BINARY_DIR}/imex_full_np1/impact.csv
                 ${CMAKE_CURRENT_BINARY_DIR}/imex_split_np2/impact.csv z_min:1e-5 F_N_star_raw:1e-3)
set_tests_properties(impact_imex_split_vs_full PROPERTIES FIXTURES_REQUIRED impact_imex LABELS imex)

# -impact_wall_penetration remove (the case of app_bad_wall_penetration_stop, depth 0.5 dx, on 2
# ranks): the particle leaves the run, counted; the mass balance stays exact, none is left past
# the first layer.
add_test(NAME impact_wall_penetration_remove_np2
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${CMAKE_CURRENT_BINARY_DIR}/penetration_remove.log
                 "^fluid_particles_removed_in_walls [1-9]" "^fluid_particles_past_first_wall_layer 0 " "^gas_mass_balance 0 "
                 "^droplet_mass_balance 0 " --
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${IMPACTSPH_MPI_FLAGS} $<TARGET_FILE:impactsph-app>
                 -options_file ${PROJECT_SOURCE_DIR}/examples/sand-reference.opts -impact_resolution 6 -impact_U0 1500
                 -impact_t_star_end 0.25 -output_interval 0 -sph_monitor 0 -diag_monitor 0 -impact_wall_penetration remove
                 -impact_wall_penetration_depth 0.5 -run_dir ${CMAKE_CURRENT_BINARY_DIR}/penetration_remove -run_dir_overwrite)
set_tests_properties(impact_wall_penetration_remove_np2 PROPERTIES PROCESSORS 2 TIMEOUT 120)

# A run that stops on a failure all ranks see (here the wall watch's stop, on 2 ranks) still
# writes its time series up to the stop and a summary.json that says it stopped (9 samples).
add_test(NAME impact_stopped_run_keeps_results_np2
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/stopped_run_check.sh ${CMAKE_CURRENT_BINARY_DIR}/stopped_run 9 --
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${IMPACTSPH_MPI_FLAGS} $<TARGET_FILE:impactsph-app>
                 -options_file ${PROJECT_SOURCE_DIR}/examples/sand-reference.opts -impact_resolution 6 -impact_U0 1500
                 -impact_t_star_end 0.25 -output_interval 0 -sph_monitor 0 -diag_monitor 0 -impact_wall_penetration stop
                 -impact_wall_penetration_depth 0.5)
set_tests_properties(impact_stopped_run_keeps_results_np2 PROPERTIES PROCESSORS 2 TIMEOUT 120)

# Issue 5: interrupted (stopped at step 50, last checkpoint at step 40) and restarted on 2
# and on 1 rank equals the uninterrupted runs above: impact.csv and summary.json byte for
# byte, and on 2 ranks the snapshot file (h5diff) and its XDMF.
add_test(NAME impact_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart_check.sh ${CMAKE_CURRENT_BINARY_DIR}/restart
                 ${CMAKE_CURRENT_BINARY_DIR}/np1 ${CMAKE_CURRENT_BINARY_DIR}/np2 --
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${IMPACTSPH_MPI_FLAGS} --
                 $<TARGET_FILE:impactsph-app> ${IMPACT_ARGS})
set_tests_properties(impact_restart PROPERTIES PROCESSORS 2 TIMEOUT 300 FIXTURES_REQUIRED impact_coarse)

# Issue 4, inlet and outflow in a channel: the domain of Figure 2 with gas only, the inlet
# plug at U0 (250 m/s, Mach 0.05), to t* = 2. The inlet delivers its prescribed mass flux
# rho w pi (D_in/2)^2 within 2% (measured between the first and last layer crossings), the
# flow is steady in the second half (outflow = inflow within 5%), nothing enters a wall and
# the mass balance is exact.
add_test(NAME impact_inlet_flux_channel
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${CMAKE_CURRENT_BINARY_DIR}/inlet_flux.log
                 =inlet_mass_flux_rel_error:0:0.02 =outflow_over_inflow_second_half:0.95:1.05 =fluid_particles_in_walls:0:0
                 =gas_mass_balance:0:0 --
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${IMPACTSPH_MPI_FLAGS} $<TARGET_FILE:impactsph-app>
                 -options_file examples/verification/inlet-channel.opts -diag_output_dir ${CMAKE_CURRENT_BINARY_DIR}/inlet_flux -run_dir_overwrite)
set_tests_properties(impact_inlet_flux_channel PROPERTIES PROCESSORS 2 TIMEOUT 300 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Issue 4, packing (Section 2.3): a packed gas state written on 2 ranks reloads bitwise
# (1 rank) and impacts from it agree on 1 and 2 ranks byte for byte.
add_test(NAME impact_packed_state
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packed_check.sh ${CMAKE_CURRENT_BINARY_DIR}/packed --
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${IMPACTSPH_MPI_FLAGS} --
                 $<TARGET_FILE:impactsph-app> ${IMPACT_ARGS} -output_interval 0 -diag_monitor 0)
set_tests_properties(impact_packed_state PROPERTIES PROCESSORS 2 TIMEOUT 300)

# Issue 4, outflow in the impact: the coarse sand impact (D0/dx 6) to t* = 2 keeps the mean
# interior gas density within 0.5% of rho0 (characteristic outflow of sand-reference.opts:
# 1.7e-4 measured; the impedance outflow drifts to -2.8e-2, the p = p_back outlet further).
add_test(NAME impact_gas_density_drift
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${CMAKE_CURRENT_BINARY_DIR}/gas_density.log
                 =gas_density_mean_deviation:-0.005:0.005 =fluid_particles_in_walls:0:0 =gas_mass_balance:0:0
                 =droplet_mass_balance:0:0 --
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${IMPACTSPH_MPI_FLAGS} $<TARGET_FILE:impactsph-app>
                 -options_file ${PROJECT_SOURCE_DIR}/examples/sand-reference.opts -impact_resolution 6 -impact_t_star_end 2
                 -output_interval 0 -diag_monitor 0 -diag_output_dir ${CMAKE_CURRENT_BINARY_DIR}/gas_density -run_dir_overwrite)
set_tests_properties(impact_gas_density_drift PROPERTIES PROCESSORS 2 TIMEOUT 300)

# Issue 13, fault: a 2-rank run killed in the middle of a checkpoint write continues with
# -restart latest from what is left (the previous checkpoint) to the uninterrupted run's
# impact.csv byte for byte.
add_test(NAME impact_checkpoint_kill_restart
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fault_check.sh ${CMAKE_CURRENT_BINARY_DIR}/fault ${CMAKE_CURRENT_BINARY_DIR}/np2 --
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${IMPACTSPH_MPI_FLAGS} --
                 $<TARGET_FILE:impactsph-app> ${IMPACT_ARGS})
set_tests_properties(impact_checkpoint_kill_restart PROPERTIES PROCESSORS 2 TIMEOUT 300 FIXTURES_REQUIRED impact_coarse)

# Issue 10: the benchmark driver of the impact (bench/impact-bench) parses its arguments and
# the run prints its cost lines and projection (D0/dx = 6, a few steps after first contact).
# A smoke test only: no figure is checked.
string(REPLACE ";" " " IMPACT_BENCH_MPIEXEC "${MPIEXEC_EXECUTABLE};${IMPACTSPH_MPI_FLAGS}")
add_test(NAME impact_bench_driver
         COMMAND ${CMAKE_COMMAND} -E env IMPACTSPH=$<TARGET_FILE:impactsph-app> "MPIEXEC=${IMPACT_BENCH_MPIEXEC}"
                 bash ${PROJECT_SOURCE_DIR}/bench/impact-bench -n 1 -r 6 -t 0.18 -- -sph_monitor 0)
set_tests_properties(impact_bench_driver PROPERTIES TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "cost_projected_core_hours_per_t_star [0-9]")

# Reliability of a run and its directory (tests/impact/reliability_check.sh, one mode per
# defect): a truncated run's status and exit code, a killed run's impact.csv up to its last
# flush, a restart with changed definitions refused, a changed run record refused, two runs in
# one directory, SIGTERM / -max_wall_time and restart byte-identical, a full disk. The
# uninterrupted run of the same arguments (impact_sand_coarse_np1) is the reference.
set(RELIABILITY_CASES truncated:1 truncated:2 killed:2 definitions:1 record:1 lock:1 signal:1 signal:2 diskfull:2)
foreach(c ${RELIABILITY_CASES})
  string(REPLACE ":" ";" parts ${c})
  list(GET parts 0 mode)
  list(GET parts 1 np)
  add_test(NAME impact_reliability_${mode}_np${np}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reliability_check.sh ${mode} ${CMAKE_CURRENT_BINARY_DIR}/reliability/${mode}_np${np}
                   ${CMAKE_CURRENT_BINARY_DIR}/np1/impact.csv --
                   ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${IMPACTSPH_MPI_FLAGS} --
                   $<TARGET_FILE:impactsph-app> ${IMPACT_BASE_ARGS})
  set_tests_properties(impact_reliability_${mode}_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300 FIXTURES_REQUIRED impact_coarse
                       SKIP_RETURN_CODE 77 LABELS reliability)
endforeach()
