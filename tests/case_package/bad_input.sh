#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# A bad option value stops the program with a non-zero exit and an error that names the option
# and its allowed range. usage: bad_input.sh MESSAGE_REGEX COMMAND...
msg=$1
shift
out=$("$@" 2>&1)
rc=$?
echo "$out" | grep -e "PETSC ERROR: -" | head -3
fail=0
if [ $rc -ne 0 ]; then echo "PASS exit code is non-zero ($rc)"; else echo "FAIL exit code is 0"; fail=1; fi
if echo "$out" | grep -q -e "PETSC ERROR: $msg"; then
  echo "PASS the error message matches: $msg"
else
  echo "$out" | tail -20
  echo "FAIL no error message matching: $msg"; fail=1
fi
if echo "$out" | grep -q '^INCLINE'; then echo "FAIL the run went on to step"; fail=1; fi
exit $fail
