#!/bin/bash
# SPDX-License-Identifier: BSD-2-Clause
# Collects the -help output of the impact case and of every other case (their options files in
# examples/, and -case NAME for those without one), then checks every option name of README.md
# and docs/*.md against their union.
# Usage: options.sh SOURCE_DIR IMPACTSPH WORK
set -eu
src=$1 exe=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work"
n=0
# The listings run 4 at a time: each is mostly MPI start-up latency (0.7-0.8 s wall for 0.15 s
# of CPU), so in parallel the test takes a quarter of the time for the same CPU.
run_one() {  # NAME MAY_FAIL ARGS...: -help into NAME.txt, its exit status into NAME.rc
  local name=$1 may_fail=$2
  shift 2
  mkdir -p "$work/$name"
  ln -sfn "$src/examples" "$work/$name/examples"  # nested -options_file paths are relative to the project root
  local rc=0
  (cd "$work/$name" && "$exe" "$@" -help -ts_max_steps 0 > "$work/$name.txt" 2>&1) || rc=$?
  echo "$rc $may_fail $*" > "$work/$name.rc"
}
run_help() {  # [--may-fail] NAME ARGS...: a listing must exit 0 unless --may-fail
  local may_fail=0
  [ "$1" = --may-fail ] && { may_fail=1; shift; }
  while [ "$(jobs -rp | wc -l)" -ge 4 ]; do wait -n || true; done
  run_one "$1" $may_fail "${@:2}" &
  n=$((n + 1))
}
check_listings() {  # after all listings: a failed one fails the test (a case without an
  wait              # options file may need options its defaults lack: noted, its listing used)
  local f rc may_fail args
  for f in "$work"/*.rc; do
    read -r rc may_fail args < "$f"
    [ "$rc" = 0 ] && continue
    if [ "$may_fail" = 1 ]; then
      echo "note: $exe $args -help exited non-zero (no options file for it); its listing so far is used"
    else
      tail -5 "${f%.rc}.txt"
      echo "FAIL: $exe $args -help exited non-zero"
      exit 1
    fi
  done
}
for f in "$src"/examples/*.opts "$src"/examples/verification/*.opts; do
  run_help "$(basename "$f" .opts)" -options_file "$f"
done
# every case of the registry, also those without an options file
cases=$(sed -n 's/^ *{"\([a-z0-9-]*\)", ".*/\1/p' "$src/src/app/cases.cpp")
[ -n "$cases" ] || { echo "FAIL: no cases found in src/app/cases.cpp"; exit 1; }
for c in $cases; do
  case $c in
    operator-demo) run_help "case-$c" -case "$c" -dim 3 -dx 0.125 -domain_upper 1,1,1 ;;
    impact) run_help "case-$c" -options_file "$src/examples/sand-reference.opts" ;;
    *) f=$(grep -l -- "-case $c\b" "$src"/examples/verification/*.opts | head -1)
       if [ -n "$f" ]; then run_help "case-$c" -options_file "$f"; else run_help --may-fail "case-$c" -case "$c"; fi ;;
  esac
done
check_listings
echo "$n -help listings"
exec python3 "$src/tests/docs/check_options.py" "$src" "$work"/*.txt
