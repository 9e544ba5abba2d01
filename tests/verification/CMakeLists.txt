# SPDX-License-Identifier: BSD-2-Clause
# Verification cases (examples/verification/*.opts) run through the application at their
# test resolution; each test fails on a non-zero exit (a failed check, see VerifyReport::
# Finish), on a missing VERIFY line or on a FAIL line. One process: the executable is run
# directly (MPI singleton, no mpiexec start-up); two: mpiexec. Times: CPU per run, idle machine.
set(IMPACTSPH_VERIFY_LAUNCH2 "${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${IMPACTSPH_MPI_FLAGS}")
string(REPLACE ";" " " IMPACTSPH_VERIFY_LAUNCH2 "${IMPACTSPH_VERIFY_LAUNCH2}")
set(IMPACTSPH_VERIFY_LAUNCH1 "")

# impactsph_verify(<options file name without .opts> <np>...)
function(impactsph_verify name)
  foreach(np ${ARGN})
    add_test(NAME verify_${name}_np${np}
             COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_VERIFY_LAUNCH${np}}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                     "-DOPTS=${PROJECT_SOURCE_DIR}/examples/verification/${name}.opts" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_verify.cmake)
    set_tests_properties(verify_${name}_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300 LABELS verification
                         PASS_REGULAR_EXPRESSION "VERIFY" FAIL_REGULAR_EXPRESSION "VERIFY-RUN-FAILED")
  endforeach()
endfunction()

impactsph_verify(poiseuille-2d 1 2)             # ~1 s
impactsph_verify(couette-2d 1 2)                # ~1 s
impactsph_verify(two-phase-poiseuille-2d 1)     # ~3 s
impactsph_verify(hydrostatic-2d 1 2)            # ~2 s
impactsph_verify(taylor-green-2d 1)             # ~4 s, decay rate reported only
impactsph_verify(taylor-green-2d-shifting 1 2)  # ~6 s, particle shifting: decay rate asserted at 5%

# Kick-drift-kick (-ts_type kdk: one evaluation per step, the half-step velocity in the
# viscous and wall terms) with the step of eq. (10) and its default constants: the same
# tolerances as rk 3. Measured (rk 3 beside): Poiseuille profile 1.211e-3 (1.207e-3), Couette
# transient 2.07e-3 (1.44e-3), two-phase Poiseuille 1.754e-2 (1.754e-2), hydrostatic max
# 9.29e-3 (9.30e-3), square droplet Laplace jump 1.72e-2 (1.70e-2), Taylor-Green with
# shifting decay rate 3.6e-2 (1.3e-2).
function(impactsph_verify_kdk name np)
  add_test(NAME verify_${name}_kdk_np${np}
           COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_VERIFY_LAUNCH${np}}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                   "-DOPTS=${PROJECT_SOURCE_DIR}/examples/verification/${name}.opts" "-DEXTRA=-ts_type kdk"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_verify.cmake)
  set_tests_properties(verify_${name}_kdk_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300 LABELS "verification;time"
                       PASS_REGULAR_EXPRESSION "VERIFY" FAIL_REGULAR_EXPRESSION "VERIFY-RUN-FAILED")
endfunction()
impactsph_verify_kdk(poiseuille-2d 2)
impactsph_verify_kdk(couette-2d 1)
impactsph_verify_kdk(two-phase-poiseuille-2d 1)
impactsph_verify_kdk(hydrostatic-2d 2)
impactsph_verify_kdk(square-droplet-2d 1)
impactsph_verify_kdk(taylor-green-2d-shifting 2)

# Kick-drift-kick with the viscosity implicit (-ts_kdk_implicit_viscosity: backward Euler at
# the end of the step, first order in time for it) at fixed steps 10x and more above the
# explicit viscous limit (C2 h^2/nu = 3.125e-4 s; two-phase 7.8e-5 s): Poiseuille and
# two-phase Poiseuille at dt = 0.01 s (32x, 128x), Couette at 3.125e-3 s (10x: its transient
# error is first order in dt, measured 7.9e-3 / 1.29e-2 / 1.55e-2 / 2.75e-2 at dt = 1.25, 2.5,
# 3.125, 5 ms against the tolerance 2e-2); the split (only the upper phase implicit, eq. 10's
# step), hydrostatic and the square droplet with the step of eq. (10). Same tolerances.
function(impactsph_verify_kdk_implicit name np tag extra)
  add_test(NAME verify_${name}_${tag}_np${np}
           COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_VERIFY_LAUNCH${np}}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                   "-DOPTS=${PROJECT_SOURCE_DIR}/examples/verification/${name}.opts"
                   "-DEXTRA=-ts_type kdk -ts_kdk_implicit_viscosity ${extra}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_verify.cmake)
  set_tests_properties(verify_${name}_${tag}_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300 LABELS "verification;time;imex"
                       PASS_REGULAR_EXPRESSION "VERIFY" FAIL_REGULAR_EXPRESSION "VERIFY-RUN-FAILED")
endfunction()
impactsph_verify_kdk_implicit(poiseuille-2d 2 kdk_implicit "-ts_adapt_type none -ts_dt 0.01")
impactsph_verify_kdk_implicit(couette-2d 1 kdk_implicit "-ts_adapt_type none -ts_dt 3.125e-3")
impactsph_verify_kdk_implicit(two-phase-poiseuille-2d 1 kdk_implicit "-ts_adapt_type none -ts_dt 0.01")
impactsph_verify_kdk_implicit(two-phase-poiseuille-2d 2 kdk_split "-imex_implicit_phases upper")
impactsph_verify_kdk_implicit(hydrostatic-2d 2 kdk_implicit "")
impactsph_verify_kdk_implicit(square-droplet-2d 1 kdk_implicit "-droplet_report_every 0")

# IMEX (-ts_type arkimex: eqs. 5b-6 implicit) at fixed steps far above the explicit viscous
# limit C2 h^2/nu (h^2/nu = 2.5e-3 s; two-phase: 6.25e-4 s for nu2): Poiseuille and
# two-phase Poiseuille at dt = 0.01 s (4 and 16 h^2/nu, 32x and 128x the C2 = 0.125 step),
# Couette at dt = 5e-3 s (2 h^2/nu, 16x). At these steps the explicit rk 3 blows up
# (blowup_fixed_dt_np2 in tests/time, couette_explicit_blowup_np1 below). Same tolerances.
function(impactsph_verify_imex name np extra)
  set(tag imex)
  if(ARGC GREATER 3)
    set(tag ${ARGV3})  # another test name for another IMEX variant of the case
  endif()
  add_test(NAME verify_${name}_${tag}_np${np}
           COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_VERIFY_LAUNCH${np}}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                   "-DOPTS=${PROJECT_SOURCE_DIR}/examples/verification/${name}.opts" "-DEXTRA=-ts_type arkimex ${extra}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_verify.cmake)
  set_tests_properties(verify_${name}_${tag}_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300 LABELS "verification;imex"
                       PASS_REGULAR_EXPRESSION "VERIFY" FAIL_REGULAR_EXPRESSION "VERIFY-RUN-FAILED")
endfunction()
impactsph_verify_imex(poiseuille-2d 2 "-ts_adapt_type none -ts_dt 0.01")            # 50 steps, ~1 s CPU
impactsph_verify_imex(couette-2d 1 "-ts_adapt_type none -ts_dt 5e-3")               # 100 steps, ~2 s
impactsph_verify_imex(two-phase-poiseuille-2d 1 "-ts_adapt_type none -ts_dt 0.01")  # 35 steps, ~1 s
# -imex_implicit_phases: only the upper phase's viscosity implicit, the lower's explicit (its
# C2 h^2/nu bounds dt): the same tolerances (measured 1.754e-2 / 1.230e-2, as fully implicit).
impactsph_verify_imex(two-phase-poiseuille-2d 2 "-imex_implicit_phases upper" split)  # ~3 s
# With the step of eq. (10) (no viscous bound under IMEX): these two are bound by the
# acoustic step, where IMEX only adds cost (hydrostatic ~34 s of CPU on 1 rank, several times
# the explicit run), so they are long tests: cmake -DIMPACTSPH_LONG_TESTS=ON registers them.
option(IMPACTSPH_LONG_TESTS "Also register the long tests (IMEX hydrostatic and square droplet)" OFF)
if(IMPACTSPH_LONG_TESTS)
  impactsph_verify_imex(hydrostatic-2d 2 "")
  impactsph_verify_imex(square-droplet-2d 1 "-droplet_report_every 0")
endif()
# The transport-velocity form (examples/transport-velocity.opts: -p_back 0, the background
# pressure in the particles' transport) with no-slip walls, whose pressure extrapolation
# (Adami 2012) takes p_back: the same tolerances as the paper's form. Measured at h = dx
# (paper's form beside): Poiseuille profile 1.226e-3 (1.207e-3), Couette transient 1.358e-3
# (1.439e-3), two-phase Poiseuille 1.761e-2 (1.754e-2). Not for a free surface: hydrostatic-2d's
# surface particles drift out along -grad C and the run stops with a non-finite position.
foreach(case poiseuille-2d:2 couette-2d:1 two-phase-poiseuille-2d:1)
  string(REPLACE ":" ";" case "${case}")
  list(GET case 0 name)
  list(GET case 1 np)
  add_test(NAME verify_${name}_transport_np${np}
           COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_VERIFY_LAUNCH${np}}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                   "-DOPTS=${PROJECT_SOURCE_DIR}/examples/verification/${name}.opts"
                   "-DEXTRA=-options_file ${PROJECT_SOURCE_DIR}/examples/transport-velocity.opts"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_verify.cmake)
  set_tests_properties(verify_${name}_transport_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 300 LABELS "verification;surface_tension"
                       PASS_REGULAR_EXPRESSION "VERIFY" FAIL_REGULAR_EXPRESSION "VERIFY-RUN-FAILED")
endforeach()
add_test(NAME couette_explicit_blowup_np1
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/time/check_blowup.sh ${CMAKE_CURRENT_BINARY_DIR}/couette_explicit_blowup_np1 1
                 ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 1 ${IMPACTSPH_MPI_FLAGS} $<TARGET_FILE:impactsph-app>
                 -options_file ${PROJECT_SOURCE_DIR}/examples/verification/couette-2d.opts -ts_adapt_type none -ts_dt 5e-3)
set_tests_properties(couette_explicit_blowup_np1 PROPERTIES PROCESSORS 1 TIMEOUT 60 LABELS "time;imex")

# The assembled implicit Jacobian (viscous term with the no-slip walls' mirrored velocity)
# against differences of a_I at fixed positions, on 2 ranks (ghosts across ranks and
# periodic images): two-phase Poiseuille (periodic x, no-slip walls, two phases). a_I is
# linear in u, so the differences are exact up to round-off (measured 5e-16); 1e-9 fails a
# missing or wrong term by orders of magnitude. Each also checks the system of kdk's implicit
# kick (the implicit rows assembled on their own) against MatCreateSubMatrix of J on those rows:
# MatEqual, bit for bit (one ulp changed in one entry fails it). The lines are read from
# standard output alone (check_lines.cmake): Open MPI's abort notice on standard error, at
# the verification's failure at step 0, came between them in the merged output.
set(IMPACTSPH_CASE_LAUNCH2 "${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${IMPACTSPH_MPI_FLAGS}")
string(REPLACE ";" " " IMPACTSPH_CASE_LAUNCH2 "${IMPACTSPH_CASE_LAUNCH2}")
add_test(NAME imex_jacobian_check_np2
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_CASE_LAUNCH2}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                 "-DARGS=-options_file ${PROJECT_SOURCE_DIR}/examples/verification/two-phase-poiseuille-2d.opts -ts_type arkimex -imex_check_jacobian -ts_max_steps 0 -sph_monitor 0"
                 "-DPASS_LINES=IMEX Jacobian check:|IMEX kick system check:" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_lines.cmake)
set_tests_properties(imex_jacobian_check_np2 PROPERTIES PROCESSORS 2 TIMEOUT 90 LABELS "physics;imex")
# The same with -imex_implicit_phases upper: the Jacobian of the implicit part of the split
# (upper phase's nu and the walls') against differences of that part (measured 5.5e-16).
add_test(NAME imex_jacobian_check_split_np2
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_CASE_LAUNCH2}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                 "-DARGS=-options_file ${PROJECT_SOURCE_DIR}/examples/verification/two-phase-poiseuille-2d.opts -ts_type arkimex -imex_implicit_phases upper -imex_check_jacobian -ts_max_steps 0 -sph_monitor 0"
                 "-DPASS_LINES=IMEX Jacobian check:|IMEX kick system check:" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_lines.cmake)
set_tests_properties(imex_jacobian_check_split_np2 PROPERTIES PROCESSORS 2 TIMEOUT 90 LABELS "physics;imex")
# The same split Jacobian stored as dim x dim blocks (-mat_type baij, as examples/imex-split.opts).
add_test(NAME imex_jacobian_check_split_baij_np2
         COMMAND ${CMAKE_COMMAND} "-DLAUNCH=${IMPACTSPH_CASE_LAUNCH2}" "-DEXE=$<TARGET_FILE:impactsph-app>"
                 "-DARGS=-options_file ${PROJECT_SOURCE_DIR}/examples/verification/two-phase-poiseuille-2d.opts -ts_type arkimex -imex_implicit_phases upper -mat_type baij -imex_check_jacobian -ts_max_steps 0 -sph_monitor 0"
                 "-DPASS_LINES=IMEX Jacobian check:|IMEX kick system check:" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_lines.cmake)
set_tests_properties(imex_jacobian_check_split_baij_np2 PROPERTIES PROCESSORS 2 TIMEOUT 90 LABELS "physics;imex")

# The linear theory the dynamic surface-tension cases are checked against (no simulation).
impactsph_test(test_capillary_theory test_capillary_theory.cpp NP 1 LABELS "surface_tension;verification" TIMEOUT 60)
