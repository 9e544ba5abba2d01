# SPDX-License-Identifier: BSD-2-Clause
# Tests mirror src/: tests/<concern>/test_*.cpp. Each test is an MPI program that
# asserts its own errors against tolerances and exits non-zero on failure.
execute_process(COMMAND id -u OUTPUT_VARIABLE IMPACTSPH_UID OUTPUT_STRIP_TRAILING_WHITESPACE)
# Open MPI binds every 1-rank job to core 0: two tests at once (ctest -j) would share one
# core while the other idles, so the tests run unbound.
set(IMPACTSPH_MPI_FLAGS --oversubscribe --bind-to none)
if(IMPACTSPH_UID STREQUAL "0")
  list(APPEND IMPACTSPH_MPI_FLAGS --allow-run-as-root)
endif()

# impactsph_test(<name> <source> NP <n> [NP <m> ...] [ARGS ...] [TIMEOUT s])
# builds one executable and registers one CTest test per process count.
function(impactsph_test name source)
  cmake_parse_arguments(T "" "TIMEOUT" "NP;ARGS;LABELS" ${ARGN})
  if(NOT TARGET ${name})
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE impactsph ${IMPACTSPH_PACKAGES_TARGETS})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
    # The library's value-preserving FP flags (no fma contraction): a test that recomputes a
    # library expression, e.g. |r_a - r_b|^2 in a brute-force search, rounds it identically.
    target_compile_options(${name} PRIVATE ${IMPACTSPH_FP_FLAGS})
  endif()
  if(NOT T_NP)
    set(T_NP 1)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  foreach(np ${T_NP})
    add_test(NAME ${name}_np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${IMPACTSPH_MPI_FLAGS}
                     $<TARGET_FILE:${name}> ${T_ARGS})
    set_tests_properties(${name}_np${np} PROPERTIES PROCESSORS ${np} TIMEOUT ${T_TIMEOUT}
                         LABELS "${T_LABELS}")
  endforeach()
endfunction()

file(GLOB IMPACTSPH_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${IMPACTSPH_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
