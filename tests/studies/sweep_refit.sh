#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# The committed parametric sweep's fit is what impactsph-fit writes today: eq18 of
# examples/studies/results/parametric-sweep/collected.csv gives coefficients.txt, predictions.csv,
# table4.csv and table4.md byte-identical to the committed ones (the a..f values cannot drift),
# and the shipped set model/coefficients/sweep-d10.txt holds those coefficient lines unchanged.
# usage: sweep_refit.sh SOURCE_DIR IMPACTSPH_FIT WORK_DIR
set -uo pipefail
src=$1 fit=$2 work=$3
fail() { echo "FAIL: $*"; exit 1; }
res=$src/examples/studies/results/parametric-sweep
rm -rf "$work"
"$fit" eq18 -csv "$res/collected.csv" -out "$work" || fail "impactsph-fit eq18"
for f in coefficients.txt predictions.csv table4.csv table4.md; do
  cmp "$res/$f" "$work/$f" || { diff "$res/$f" "$work/$f" | head; fail "$f differs from the refit"; }
done
grep -c "^cov18 " "$work/coefficients.txt" | grep -qx 10 || fail "the refit has not 10 cov18 lines"
diff <(grep -v '^#' "$src/model/coefficients/sweep-d10.txt") <(grep -v '^#' "$res/coefficients.txt") \
  || fail "model/coefficients/sweep-d10.txt is not the sweep's coefficients.txt"
echo "PASS: the sweep's fit is reproduced byte for byte; sweep-d10 is it"
