#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# The shipped set sweep-d20-extrapolated is what scripts/extrapolate_coefficients.py writes today
# from sweep-d20 and the resolution study's convergence.csv (byte for byte), and impactsph-model
# evaluates it as sweep-d20 times f_0 / f_20 of the study (4 quantities, to the CSV's 10 digits), with
# u_resolution = resolution18 * value and the unconverged quantities absent (nan).
# usage: sweep_extrapolated.sh SOURCE_DIR IMPACTSPH_MODEL WORK_DIR
set -uo pipefail
src=$1 model=$2 work=$3
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
cd "$src" || fail "no $src"
/usr/bin/python3 scripts/extrapolate_coefficients.py model/coefficients/sweep-d20.txt \
  examples/studies/results/resolution/convergence.csv kdk-split 20 sweep-d20-extrapolated > "$work/set.txt" \
  || fail "extrapolate_coefficients.py failed"
cmp "$work/set.txt" model/coefficients/sweep-d20-extrapolated.txt \
  || { diff "$work/set.txt" model/coefficients/sweep-d20-extrapolated.txt | head; fail "the shipped set is not the script's output"; }
unset IMPACTSPH_COEFFICIENTS_PATH
ref=(-U 250 -D 25e-6 -mu 11 -rho 2665 -csv)
"$model" "${ref[@]}" -coefficients sweep-d20 > "$work/d20.csv" || fail "sweep-d20"
"$model" "${ref[@]}" -coefficients sweep-d20-extrapolated > "$work/x.csv" || fail "sweep-d20-extrapolated"
/usr/bin/python3 - "$work/d20.csv" "$work/x.csv" examples/studies/results/resolution/convergence.csv <<'PY' || exit 1
import csv, math, sys
def rows(p):  # the first row of a name: the non-dimensional value (a later one is in SI units)
    out = {}
    for r in csv.reader(open(p)):
        if len(r) > 1 and not r[0].startswith("#"):
            out.setdefault(r[0], r[1])
    return out
d20, x = rows(sys.argv[1]), rows(sys.argv[2])
conv = {}
for r in csv.DictReader(open(sys.argv[3])):
    r = {k.split("[")[0]: v for k, v in r.items()}
    if r["group"] == "kdk-split":
        conv[r["column"]] = r
for q in ("D_star_end", "F_N_max", "F_N_mean", "F_N_T_5"):
    c = conv[q]
    f20 = float(c["values"].split(";")[c["resolutions"].split(";").index("20")])
    want = float(d20[q]) * float(c["ls_f0"]) / f20
    got = float(x[q])
    if abs(got / want - 1) > 2e-10:  # the CSV prints 10 significant digits
        sys.exit("FAIL: %s %r, expected sweep-d20's %s * f0/f20 = %r" % (q, got, d20[q], want))
    ur = float(x["u_resolution_" + q])
    u18 = float(c["ls_uncertainty"]) / (2 * float(c["ls_f0"]))
    if abs(ur / (got * float("%.4g" % u18)) - 1) > 1e-9:
        sys.exit("FAIL: u_resolution_%s %r, expected %.4g of the value" % (q, ur, u18))
    print("PASS: %s %.6g = %.6g * %.6f, u_resolution %.3g%%" % (q, got, float(d20[q]), got / float(d20[q]), 100 * ur / got))
for q in ("T95_D", "F_N_T_max", "p_N_max"):
    if not math.isnan(float(x[q])):
        sys.exit("FAIL: %s = %s in the extrapolated set (it has no converged value)" % (q, x[q]))
print("PASS: the unconverged quantities are not in the set")
PY
echo "PASS: sweep-d20-extrapolated is reproduced and evaluated as sweep-d20 corrected to the extrapolated values"
