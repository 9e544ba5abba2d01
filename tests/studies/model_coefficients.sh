#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# impactsph-model -coefficients NAME|FILE and -list-coefficients: the shipped set sweep-d10 by name,
# table4, a set of IMPACTSPH_COEFFICIENTS_PATH, and the errors (unknown name, malformed cov18 line):
# the message names the option, the name or line, the directories and the sets; exit 2.
# usage: model_coefficients.sh IMPACTSPH_MODEL WORK_DIR
set -uo pipefail
model=$1 work=$2
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work"
mkdir -p "$work/sets"
unset IMPACTSPH_COEFFICIENTS_PATH
ref=(-U 250 -D 25e-6 -mu 11 -rho 2665)

list=$("$model" -list-coefficients) || fail "-list-coefficients failed"
echo "$list"
echo "$list" | grep -q "^table4 .*built-in" || fail "-list-coefficients: no table4"
echo "$list" | grep -Eq "^sweep-d10 +/.*/share/impactsph/coefficients/sweep-d10.txt$" || fail "-list-coefficients: no sweep-d10"
echo "$list" | grep -q "^#   .*/share/impactsph/coefficients (build tree)$" || fail "-list-coefficients: no build tree directory"

# by name: sweep-d10 at Table 3 is the refit, D* = a (250/241)^b (25/24.7)^c
out=$("$model" "${ref[@]}" -coefficients sweep-d10 -csv) || fail "-coefficients sweep-d10 failed"
d=$(echo "$out" | awk -F, '$1=="D_star_end"{print $2}')
python3 -c "import sys; v=0.86729076223801116*(250/241)**0.30659045089384629*(25/24.7)**0.3081509442707292; sys.exit(0 if abs($d/v-1)<1e-9 else 1)" \
  || fail "sweep-d10 D_star_end $d"
"$model" "${ref[@]}" -coefficients sweep-d10 | head -1 | grep -q "coefficients sweep-d10: /.*sweep-d10.txt" || fail "table header names the set"
t4=$("$model" "${ref[@]}" -coefficients table4 -csv | awk -F, '$1=="D_star_end"{print $2}')
dflt=$("$model" "${ref[@]}" -csv | awk -F, '$1=="D_star_end"{print $2}')
[ "$t4" = "$dflt" ] || fail "table4 ($t4) is not the default ($dflt)"

# a directory of IMPACTSPH_COEFFICIENTS_PATH comes first
printf 'ref U0 250 D0 25e-6 mu 11 rho 2665 sigma 0.4\neq18 D_star_end 0.5 0 0 0 0 0\n' > "$work/sets/sweep-d10.txt"
v=$(IMPACTSPH_COEFFICIENTS_PATH=$work/sets "$model" "${ref[@]}" -coefficients sweep-d10 -csv | awk -F, '$1=="D_star_end"{print $2}')
[ "$v" = "0.5" ] || fail "IMPACTSPH_COEFFICIENTS_PATH not searched first: D* $v"
IMPACTSPH_COEFFICIENTS_PATH=$work/sets "$model" -list-coefficients | grep -q "^sweep-d10 *$work/sets/sweep-d10.txt$" \
  || fail "-list-coefficients: the environment's sweep-d10 must win"

# unknown name: exit 2, the option, the name, the directories, the sets available
"$model" "${ref[@]}" -coefficients sweep-d11 > /dev/null 2> "$work/e.log"; rc=$?
cat "$work/e.log" | head -1
[ $rc -eq 2 ] || fail "unknown name: exit $rc"
grep -q "error: -coefficients sweep-d11: no coefficient set named 'sweep-d11': looked for sweep-d11.txt in " "$work/e.log" || fail "unknown name message"
grep -q "share/impactsph/coefficients (build tree)" "$work/e.log" || fail "unknown name: directories not named"
grep -q "available: table4, sweep-d10" "$work/e.log" || fail "unknown name: sets not named"

# malformed cov18 line: exit 2, file and line, what is wrong
printf 'ref U0 250 D0 25e-6 mu 11 rho 2665 sigma 0.4\neq18 D_star_end 0.9 0 0 0 0 0\ncov18 D_star_end 1 0 0\n' > "$work/sets/bad.txt"
"$model" "${ref[@]}" -coefficients "$work/sets/bad.txt" > /dev/null 2> "$work/e.log"; rc=$?
head -1 "$work/e.log"
[ $rc -eq 2 ] || fail "malformed cov18: exit $rc"
grep -q "error: -coefficients $work/sets/bad.txt: $work/sets/bad.txt:3: cov18 D_star_end: expected 21 numbers, got 3" "$work/e.log" \
  || fail "malformed cov18 message"
# ... the same file by name
IMPACTSPH_COEFFICIENTS_PATH=$work/sets "$model" "${ref[@]}" -coefficients bad > /dev/null 2> "$work/e.log"; rc=$?
[ $rc -eq 2 ] && grep -q "error: -coefficients bad: $work/sets/bad.txt:3: cov18 D_star_end: expected 21 numbers" "$work/e.log" \
  || fail "malformed set by name: exit $rc, $(head -1 "$work/e.log")"
echo "model coefficient sets passed"
