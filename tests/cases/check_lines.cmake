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
string(REPLACE "|" ";" prefixes "${PASS_LINES}")
string(REPLACE ";" "," text "${out}")
string(REPLACE "\n" ";" lines "${text}")
foreach(p IN LISTS prefixes)
  set(found FALSE)
  foreach(line IN LISTS lines)
    string(FIND "${line}" "${p}" at)
    if(at EQUAL 0 AND line MATCHES " PASS$")
      set(found TRUE)
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "no line '${p} ... PASS' in the standard output:\n${out}\n${err}")
  endif()
  message(STATUS "PASS: ${p}")
endforeach()
