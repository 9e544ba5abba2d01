#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# The committed parametric sweep's fit is what impactsph-fit writes today: eq18 of
# examples/studies/results/parametric-sweep/collected.csv gives coefficients.txt, table4.md and the
# data lines of predictions.csv and table4.csv byte-identical to the committed ones (the a..f
# values cannot drift; the tables' names and units the same in either header form), and the
# shipped set model/coefficients/SET.txt holds those coefficient lines unchanged (its own
# resolution18 lines, written by hand from a resolution study, aside).
# usage: sweep_refit.sh SOURCE_DIR IMPACTSPH_FIT WORK_DIR [RESULTS SET]
#   RESULTS: the folder under examples/studies/results/ (default parametric-sweep), SET the
#   shipped set that repeats its fit (default sweep-d10)
set -uo pipefail
src=$1 fit=$2 work=$3 results=${4:-parametric-sweep} set=${5:-sweep-d10}
fail() { echo "FAIL: $*"; exit 1; }
res=$src/examples/studies/results/$results
rm -rf "$work"
"$fit" eq18 -csv "$res/collected.csv" -out "$work" || fail "impactsph-fit eq18"
for f in coefficients.txt table4.md; do
  cmp "$res/$f" "$work/$f" || { diff "$res/$f" "$work/$f" | head; fail "$f differs from the refit"; }
done
# the tables: the committed ones have header cells name[unit], the refit a header of names and
# the units in its sidecars; the same names, units and data lines byte for byte
for f in predictions.csv table4.csv; do
  /usr/bin/python3 "$src/tests/support/same_table.py" "$src/python" "$work/$f" "$res/$f" || fail "$f differs from the refit"
done
grep -c "^cov18 " "$work/coefficients.txt" | grep -qx 10 || fail "the refit has not 10 cov18 lines"
shipped=$src/model/coefficients/$set.txt
diff <(grep -v -e '^#' -e '^resolution18 ' "$shipped") <(grep -v '^#' "$res/coefficients.txt") \
  || fail "model/coefficients/$set.txt is not the coefficients.txt of results/$results"
echo "PASS: the fit of results/$results is reproduced byte for byte; $set is it"
