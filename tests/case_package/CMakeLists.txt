# SPDX-License-Identifier: BSD-2-Clause
# Issue 36: a case package over the engine with no edit of it. The inclined droplet is a library
# of its own (inclined_droplet.hpp/.cpp) and a program of its own (inclined_droplet_main.cpp),
# both linking impactsph::core only: nothing of the impact or verification packages, nothing
# added to the application's table of cases.
add_library(incline_droplet STATIC ${CMAKE_CURRENT_SOURCE_DIR}/inclined_droplet.cpp)
target_include_directories(incline_droplet PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(incline_droplet PUBLIC impactsph::core)
target_compile_options(incline_droplet PRIVATE -Wall -Wextra -Wno-unused-parameter ${IMPACTSPH_FP_FLAGS})
add_executable(inclined-droplet ${CMAKE_CURRENT_SOURCE_DIR}/inclined_droplet_main.cpp)
target_link_libraries(inclined-droplet PRIVATE incline_droplet)

set(_incline_run ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG})
set(_incline_opts -options_file ${CMAKE_CURRENT_SOURCE_DIR}/inclined-droplet.opts)
# The known answers on 1 rank and on 2 (each run asserts them and exits non-zero on a failure);
# the 2-rank run's INCLINE lines (%.17g) must be those of the 1-rank run: the same bits.
# 700 steps: 0.7 s on 1 and on 2 ranks on an idle machine; at a load of 10 on 2 cores the 2-rank
# run waits at each of a step's collectives, 70 s to over 300 s of wall time (hence the timeout).
foreach(np 1 2)
  add_test(NAME case_package_inclined_droplet_np${np}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh ${CMAKE_CURRENT_BINARY_DIR}/runs ${np}
                   $<TARGET_FILE:inclined-droplet> ${_incline_run} ${IMPACTSPH_MPI_FLAGS} -- ${_incline_opts})
  set_tests_properties(case_package_inclined_droplet_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT 600
                       LABELS case_package)
endforeach()
set_tests_properties(case_package_inclined_droplet_np1 PROPERTIES FIXTURES_SETUP incline_np1)
set_tests_properties(case_package_inclined_droplet_np2 PROPERTIES FIXTURES_REQUIRED incline_np1)
# A bad input: an angle outside [0, 90) stops the program with a non-zero exit and a message
# naming -incline_angle and its range.
add_test(NAME case_package_bad_angle
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh "-incline_angle must be in \\[0, 90) degrees"
                 ${_incline_run} 1 ${IMPACTSPH_MPI_FLAGS} $<TARGET_FILE:inclined-droplet>
                 ${_incline_opts} -incline_angle 90)
set_tests_properties(case_package_bad_angle PROPERTIES PROCESSORS 1 TIMEOUT 60 LABELS case_package)
# -help lists the package's options with their units and takes no step.
add_test(NAME case_package_help
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/help_lists.sh
                 ${_incline_run} 1 ${IMPACTSPH_MPI_FLAGS} $<TARGET_FILE:inclined-droplet>
                 ${_incline_opts} -help)
set_tests_properties(case_package_help PROPERTIES PROCESSORS 1 TIMEOUT 60 LABELS case_package)
