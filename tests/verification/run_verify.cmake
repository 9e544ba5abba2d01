# SPDX-License-Identifier: BSD-2-Clause
# Runs one verification case and fails unless it exits with 0 AND printed at least one
# VERIFY line AND no asserted check printed FAIL (report-only lines end "(report only)");
# on failure it prints VERIFY-RUN-FAILED, the FAIL_REGULAR_EXPRESSION of the tests (with a
# PASS_REGULAR_EXPRESSION set, CTest ignores the exit code).
# -DLAUNCH="mpiexec -n 2 ..." (empty: run the executable directly) -DEXE=... -DOPTS=file
# [-DEXTRA="further options"]
separate_arguments(launch UNIX_COMMAND "${LAUNCH}")
separate_arguments(extra UNIX_COMMAND "${EXTRA}")
execute_process(COMMAND ${launch} ${EXE} -options_file ${OPTS} -sph_monitor 0 ${extra}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(err)
  message("stderr:\n${err}")
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "VERIFY-RUN-FAILED: exit code ${rc}")
endif()
if(NOT out MATCHES "(^|\n)VERIFY [^\n]*")
  message(FATAL_ERROR "VERIFY-RUN-FAILED: no VERIFY line")
endif()
if(out MATCHES "(^|\n)VERIFY [^\n]* FAIL(\n|$)")
  message(FATAL_ERROR "VERIFY-RUN-FAILED: a VERIFY check failed")
endif()
