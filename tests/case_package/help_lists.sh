#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# -help lists every option of the package with its unit and takes no step (no INCLINE lines).
# usage: help_lists.sh COMMAND...
out=$("$@" 2>&1)
rc=$?
fail=0
[ $rc -eq 0 ] || { echo "$out" | tail -20; echo "FAIL -help exited with $rc"; fail=1; }
for o in angle:degrees gravity:m/s^2 diameter:m gap:m length:m strain_rate:1/s free_fall_tolerance:-; do
  name=${o%%:*} unit=${o#*:}
  line=$(echo "$out" | grep -e "^ *-incline_$name " | head -1)
  if [ -n "$line" ] && echo "$line" | grep -qF "[$unit]"; then
    echo "PASS -incline_$name listed [$unit]"
  else
    echo "FAIL -incline_$name not listed with [$unit]: $line"; fail=1
  fi
done
if echo "$out" | grep -q '^INCLINE'; then echo "FAIL -help took steps"; fail=1; fi
exit $fail
