# SPDX-License-Identifier: BSD-2-Clause
# Issue 11: the study pipeline, the eq. (18) fit and the impact model.
add_executable(test_fit_synthetic test_fit_synthetic.cpp)
target_link_libraries(test_fit_synthetic PRIVATE impactsph_fit)
add_test(NAME studies_fit_synthetic COMMAND test_fit_synthetic)

add_executable(test_model test_model.c)
target_link_libraries(test_model PRIVATE impactsph_model m)
add_test(NAME studies_model COMMAND test_model ${CMAKE_CURRENT_BINARY_DIR})

# the uncertainty of the outputs on a hand-made coefficient file with a known covariance
add_executable(test_model_uncertainty test_model_uncertainty.c)
target_link_libraries(test_model_uncertainty PRIVATE impactsph_model m)
add_test(NAME studies_model_uncertainty COMMAND test_model_uncertainty ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME studies_bad_specs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_specs.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                                        ${CMAKE_CURRENT_BINARY_DIR}/bad_specs)
set_tests_properties(studies_bad_specs PROPERTIES TIMEOUT 120)

# three runs at D0/dx = 6 to t* = 0.3 on 2 cores (the fourth, uninterrupted copy checks the resume)
add_test(NAME studies_pipeline COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                                       ${CMAKE_CURRENT_BINARY_DIR}/pipeline)
set_tests_properties(studies_pipeline PROPERTIES TIMEOUT 400 PROCESSORS 2 FIXTURES_SETUP studies_pipeline)

add_executable(test_model_vs_fit test_model_vs_fit.c)
target_link_libraries(test_model_vs_fit PRIVATE impactsph_model m)
# every fitted (run, quantity) pair of the pipeline: 3 runs x 6 quantities reached by t* = 0.3
add_test(NAME studies_model_vs_fit COMMAND test_model_vs_fit ${CMAKE_CURRENT_BINARY_DIR}/pipeline/out/fit 18)
set_tests_properties(studies_model_vs_fit PROPERTIES FIXTURES_REQUIRED studies_pipeline)

# the shipped set sweep-d10, by name, at the committed sweep's 21 runs: the fit's own predictions to
# 1e-12 and, at the reference point, u(ln phi) = se(ln a) of its table4.csv
add_test(NAME studies_model_sweep_d10 COMMAND test_model_vs_fit ${PROJECT_SOURCE_DIR}/examples/studies/results/parametric-sweep 210 sweep-d10)
set_tests_properties(studies_model_sweep_d10 PROPERTIES ENVIRONMENT IMPACTSPH_COEFFICIENTS_PATH=)
# the same for sweep-d20 (the sweep at D0/dx 20), whose resolution18 lines leave u_ln_fit alone
add_test(NAME studies_model_sweep_d20 COMMAND test_model_vs_fit ${PROJECT_SOURCE_DIR}/examples/studies/results/parametric-sweep-20 210 sweep-d20)
set_tests_properties(studies_model_sweep_d20 PROPERTIES ENVIRONMENT IMPACTSPH_COEFFICIENTS_PATH=)
# named coefficient sets: the search path, the list, unknown names (library and command line)
add_executable(test_model_named test_model_named.c)
target_link_libraries(test_model_named PRIVATE impactsph_model m)
add_test(NAME studies_model_named COMMAND test_model_named ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME studies_model_coefficients COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/model_coefficients.sh $<TARGET_FILE:impactsph-model>
                                                 ${CMAKE_CURRENT_BINARY_DIR}/model_coefficients)
if(TARGET impactsph_model_fortran)  # the Fortran bindings of the named sets and uncertainties
  add_executable(test_model_fortran test_model_fortran.f90)
  target_link_libraries(test_model_fortran PRIVATE impactsph_model_fortran)
  add_test(NAME studies_model_fortran COMMAND test_model_fortran)
  set_tests_properties(studies_model_fortran PROPERTIES ENVIRONMENT IMPACTSPH_COEFFICIENTS_PATH=)
endif()
# the committed sweep's fit and the shipped sweep-d10 are what impactsph-fit writes today
add_test(NAME studies_sweep_refit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_refit.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:impactsph-fit>
                                          ${CMAKE_CURRENT_BINARY_DIR}/sweep_refit)
add_test(NAME studies_sweep_refit_d20 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_refit.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:impactsph-fit>
                                              ${CMAKE_CURRENT_BINARY_DIR}/sweep_refit_d20 parametric-sweep-20 sweep-d20)
# sweep-d20 corrected to the resolution study's extrapolated values (issue 33, item 6)
add_test(NAME studies_sweep_extrapolated COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_extrapolated.sh ${PROJECT_SOURCE_DIR}
                                                 $<TARGET_FILE:impactsph-model> ${CMAKE_CURRENT_BINARY_DIR}/sweep_extrapolated)

add_test(NAME studies_model_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/model_cli.sh $<TARGET_FILE:impactsph-model>
                                        $<$<TARGET_EXISTS:impactsph-model-fortran>:$<TARGET_FILE:impactsph-model-fortran>>)

add_test(NAME studies_fit_modes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fit_modes.py $<TARGET_FILE:impactsph-fit>
                                        $<TARGET_FILE:impactsph-model> ${CMAKE_CURRENT_BINARY_DIR}/fit_modes)

add_test(NAME studies_failed_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/failed_run.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                                         ${CMAKE_CURRENT_BINARY_DIR}/failed_run)
set_tests_properties(studies_failed_run PROPERTIES TIMEOUT 120)

# "after" and {run:NAME}: a packing at D0/dx = 6 (interrupted, continued), an impact from its packed
# state, a failed packing blocking its impact beside an independent run (about 35 s on 2 busy cores)
add_test(NAME studies_deps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deps.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                                   ${CMAKE_CURRENT_BINARY_DIR}/deps)
set_tests_properties(studies_deps PROPERTIES TIMEOUT 180 PROCESSORS 2 LABELS studies)

# every shipped spec (examples/studies/*.json) passes `study check` against this build
add_test(NAME studies_shipped_specs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shipped_specs.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(studies_shipped_specs PROPERTIES TIMEOUT 180 LABELS studies)

# A run stopped by -max_wall_time (exit 3) is continued by the next `study run` until done,
# byte-identical to an uninterrupted run; -max_wall_time is not part of its identity.
add_test(NAME studies_stopped_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stopped_run.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                                          ${CMAKE_CURRENT_BINARY_DIR}/stopped_run)
set_tests_properties(studies_stopped_run PROPERTIES TIMEOUT 200)

# `study collect --keep`: rows of runs finished elsewhere, kept only under the same identity.
add_test(NAME studies_collect_keep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/collect_keep.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                                           ${CMAKE_CURRENT_BINARY_DIR}/collect_keep)
set_tests_properties(studies_collect_keep PROPERTIES TIMEOUT 60 LABELS studies)
