#!/usr/bin/env bash
# check_values.sh <log> <name>:<min>:<max>... -- <command...>
# Runs the command, fails on a non-zero exit, then requires for every <name> a line
# "<name> <value> ..." in its output with min <= value <= max (numbers as awk reads them).
set -u
log="$1"; shift
checks=()
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do checks+=("$1"); shift; done
shift
"$@" > "$log" 2>&1
rc=$?
cat "$log"
if [ $rc -ne 0 ]; then echo "FAIL: exit code $rc"; exit 1; fi
status=0
for c in "${checks[@]}"; do
  IFS=: read -r name lo hi <<< "$c"
  value=$(awk -v n="$name" '$1 == n { print $2; exit }' "$log")
  if [ -z "$value" ]; then echo "FAIL: no line '$name <value>'"; status=1; continue; fi
  if awk -v v="$value" -v lo="$lo" -v hi="$hi" 'BEGIN { exit !(v == v + 0 && v >= lo && v <= hi) }'; then
    echo "PASS: $name = $value in [$lo, $hi]"
  else
    echo "FAIL: $name = $value not in [$lo, $hi]"; status=1
  fi
done
exit $status
