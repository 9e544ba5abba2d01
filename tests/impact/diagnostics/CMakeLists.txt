# SPDX-License-Identifier: BSD-2-Clause
# Impact diagnostics (Sections 3.2, 4.1-4.4) on hand-placed particles with known answers:
# D* by Methods 1 and 2, F* and p* of a uniform deceleration, impulse = change of q_N*,
# L*, roll rate, time of impact, (r, z) pressure map; bitwise equal on two distributions.
# Output in out/np<ranks>/<scenario>/ (impact.csv, summary.json, pressure_rz_*.csv).
impactsph_test(test_impact_diagnostics test_impact_diagnostics.cpp NP 1 2 LABELS diagnostics TIMEOUT 120
               ARGS -test_output_dir ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(test_impact_diagnostics_np1 PROPERTIES FIXTURES_SETUP impact_diag_csv)

# The same scenario (oblique pulse) on 1 and 2 ranks gives a byte-identical CSV.
add_test(NAME impact_diagnostics_csv_1_vs_2_ranks
         COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/out/np1/pulse/impact.csv
                 ${CMAKE_CURRENT_BINARY_DIR}/out/np2/pulse/impact.csv)
set_tests_properties(impact_diagnostics_csv_1_vs_2_ranks PROPERTIES LABELS diagnostics
                     DEPENDS "test_impact_diagnostics_np1;test_impact_diagnostics_np2")

# scripts/plot_impact.py on two of those series (one oblique): the PNG exists and is not blank,
# is written at 200 dpi or more with the case (U0, D0/dx of the summary.json) in its title, and
# has its SVG copy beside it.
# Needs /usr/bin/python3 with numpy and matplotlib (skipped with a message otherwise).
set(IMPACTSPH_PLOT_PYTHON /usr/bin/python3)
execute_process(COMMAND ${IMPACTSPH_PLOT_PYTHON} -c "import numpy, matplotlib" RESULT_VARIABLE _plot_py_rc
                OUTPUT_QUIET ERROR_QUIET)
if(_plot_py_rc EQUAL 0)
  add_test(NAME plot_impact_png
           COMMAND ${IMPACTSPH_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_plot.py ${PROJECT_SOURCE_DIR}/scripts/plot_impact.py
                   ${CMAKE_CURRENT_BINARY_DIR}/out/impact_panels.png ${CMAKE_CURRENT_BINARY_DIR}/out/np1/pulse/impact.csv
                   ${CMAKE_CURRENT_BINARY_DIR}/out/np1/deceleration/impact.csv)
  set_tests_properties(plot_impact_png PROPERTIES LABELS diagnostics TIMEOUT 120 FIXTURES_REQUIRED impact_diag_csv)
  # scripts/plot_contact.py on the decelerating truncated spheres (Method 4 columns).
  add_test(NAME plot_contact_png
           COMMAND ${IMPACTSPH_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_plot.py ${PROJECT_SOURCE_DIR}/scripts/plot_contact.py
                   ${CMAKE_CURRENT_BINARY_DIR}/out/contact_panels.png ${CMAKE_CURRENT_BINARY_DIR}/out/np1/truncated_sphere_10/impact.csv
                   ${CMAKE_CURRENT_BINARY_DIR}/out/np1/truncated_sphere_20/impact.csv)
  set_tests_properties(plot_contact_png PROPERTIES LABELS diagnostics TIMEOUT 120 FIXTURES_REQUIRED impact_diag_csv)
else()
  message(STATUS "plot_impact_png test skipped: ${IMPACTSPH_PLOT_PYTHON} lacks numpy or matplotlib")
endif()
