# SPDX-License-Identifier: BSD-2-Clause
# Runs impactsph once (CMake -P script) and checks lines of its standard output alone, so
# that text on standard error (Open MPI's abort notice) cannot come between them.
#   -DLAUNCH="<mpiexec -n N flags>"  -DEXE=<path>  -DARGS="<options>"
#   -DPASS_LINES="<prefix>|<prefix>..."  each prefix starts a line of stdout that ends in " PASS"
# The exit status is not checked (a verification case stopped at step 0 fails its own checks);
# a line "...check: ... FAIL" fails the test.
separate_arguments(launch UNIX_COMMAND "${LAUNCH}")
separate_arguments(args UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${launch} ${EXE} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(rc MATCHES "timeout")
  message(FATAL_ERROR "timed out:\n${out}\n${err}")
endif()
if(out MATCHES "check: [^\n]* FAIL")
  message(FATAL_ERROR "a check failed:\n${out}")
endif()
# Lines are found with string(FIND) on the whole text, not by splitting it into a CMake list
# (an unmatched '[' or a ';' in the output would merge list items).
string(REPLACE "|" ";" prefixes "${PASS_LINES}")
foreach(p IN LISTS prefixes)
  set(rest "\n${out}")
  set(found FALSE)
  while(NOT found)
    string(FIND "${rest}" "\n${p}" at)
    if(at LESS 0)
      break()
    endif()
    math(EXPR at "${at} + 1")
    string(SUBSTRING "${rest}" ${at} -1 rest)
    string(FIND "${rest}" "\n" eol)
    string(SUBSTRING "${rest}" 0 ${eol} line)
    string(REGEX REPLACE "\r$" "" line "${line}")
    string(LENGTH "${line}" n)
    if(n GREATER 5)
      math(EXPR from "${n} - 5")
      string(SUBSTRING "${line}" ${from} 5 tail)
      if(tail STREQUAL " PASS")
        set(found TRUE)
      endif()
    endif()
  endwhile()
  if(NOT found)
    message(FATAL_ERROR "no line '${p} ... PASS' in the standard output:\n${out}\n${err}")
  endif()
  message(STATUS "PASS: ${p}")
endforeach()
