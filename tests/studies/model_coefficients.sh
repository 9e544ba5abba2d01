#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# impactsph-model -coefficients NAME|FILE and -list-coefficients: the shipped set sweep-d10 by name,
# table4, a set of IMPACTSPH_COEFFICIENTS_PATH, and the errors (unknown name, malformed cov18 line):
# the message names the option, the name or line, the directories and the sets; exit 2. Each output
# with its uncertainty: the table's "± u" ("± not given" for table4), the CSV's u_NAME rows in the
# row's unit and the parts u_fit_, u_residual_, u_resolution_, against sqrt(g^T Cov g) computed
# here from the set's cov18 line, for -uncertainty confidence and prediction and a resolution18 set.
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
# sweep-d20 (D0/dx 20) by name: its resolution18 line enters as u_resolution = 0.03536 D*
echo "$list" | grep -Eq "^sweep-d20 +/.*/share/impactsph/coefficients/sweep-d20.txt$" || fail "-list-coefficients: no sweep-d20"
out=$("$model" "${ref[@]}" -coefficients sweep-d20 -csv) || fail "-coefficients sweep-d20 failed"
d=$(echo "$out" | awk -F, '$1=="D_star_end"{print $2}')
ur=$(echo "$out" | awk -F, '$1=="u_resolution_D_star_end"{print $2}')
python3 -c "import sys; sys.exit(0 if abs($ur/($d*0.03536)-1)<1e-9 else 1)" \
  || fail "sweep-d20 u_resolution_D_star_end $ur for D_star_end $d (resolution18 0.03536)"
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
# ---- uncertainties: sweep-d10 away from the reference, against g^T Cov g of its cov18 line
set_file=$(echo "$list" | awk '$1=="sweep-d10"{print $2}')
at=(-U 300 -D 30e-6 -mu 12 -rho 2500 -sigma 0.5)
"$model" "${at[@]}" -coefficients sweep-d10 -csv > "$work/conf.csv" || fail "sweep-d10 -csv"
"$model" "${at[@]}" -coefficients sweep-d10 -csv -uncertainty prediction > "$work/pred.csv" || fail "-uncertainty prediction"
python3 - "$set_file" "$work/conf.csv" "$work/pred.csv" <<'PY' || fail "uncertainties of the CSV"
import math, sys
cov, s = {}, {}
for line in open(sys.argv[1]):
    f = line.split()
    if f and f[0] == "cov18":
        c = [float(x) for x in f[2:]]
        C = [[0.0] * 6 for _ in range(6)]
        n = 0
        for i in range(6):
            for j in range(i, 6):
                C[i][j] = C[j][i] = c[n]; n += 1
        cov[f[1]] = C
    if f and f[0] == "resid18":
        s[f[1]] = float(f[2])
g = [1, math.log(300 / 241), math.log(30e-6 / 24.7e-6), math.log(12 / 11), math.log(2500 / 2665), math.log(0.5 / 0.4)]
def rows(path):
    out = {}
    for line in open(path).read().splitlines()[1:]:
        name, value, unit = line.split(",")
        out[(name, unit)] = float(value)
    return out
conf, pred = rows(sys.argv[2]), rows(sys.argv[3])
bad = 0
dim = {"D_star_end": ("contact_diameter", "m"), "F_N_max": ("F_N_max", "N"), "p_N_mean": ("p_N_mean", "Pa"), "T95_D": ("T95_D", "s")}
for q, C in cov.items():
    u = math.sqrt(sum(g[i] * g[j] * C[i][j] for i in range(6) for j in range(6)))
    v = conf[(q, "-")]
    checks = [("u_fit", conf[("u_fit_" + q, "-")], u * v), ("u confidence", conf[("u_" + q, "-")], u * v),
              ("u_residual", conf[("u_residual_" + q, "-")], s[q] * v),
              ("u prediction", pred[("u_" + q, "-")], math.sqrt(u * u + s[q] ** 2) * v)]
    if q in dim:
        name, unit = dim[q]
        checks.append(("u [%s]" % unit, conf[("u_" + name, unit)], u * conf[(name, unit)]))
    for what, got, want in checks:
        if not abs(got / want - 1) < 1e-8:
            print("FAIL %s %s: %.10g, expected %.10g" % (q, what, got, want)); bad += 1
    if not math.isnan(conf[("u_resolution_" + q, "-")]):
        print("FAIL %s: a resolution part without a resolution18 line" % q); bad += 1
print("%d quantities: u = sqrt(g^T Cov g) |value|, prediction with s, dimensional rows: %s" % (len(cov), "FAILED" if bad else "ok"))
sys.exit(1 if bad or len(cov) != 10 else 0)
PY
tab=$("$model" "${at[@]}" -coefficients sweep-d10) || fail "sweep-d10 table"
echo "$tab" | head -8
echo "$tab" | grep -q "^# ± u: standard uncertainty (one standard deviation) of the fitted mean (-uncertainty confidence)" \
  || fail "the table does not say which uncertainty it reports"
[ "$(echo "$tab" | grep -c "^[A-Za-z0-9_]* .* ± [0-9]")" -eq 20 ] || fail "the table has not 20 outputs with ± u (all but tau*, L*, slip at theta_i = 0)"
# table4 gives none: "± not given", nan in the CSV
tab=$("$model" "${at[@]}" -coefficients table4 -theta 30) || fail "table4 table"
[ "$(echo "$tab" | grep -c "± not given")" -eq 24 ] || fail "table4: not every output '± not given'"
echo "$tab" | grep -q "± [0-9]" && fail "table4: an uncertainty was made up"
"$model" "${at[@]}" -csv | grep "^u_" | grep -v ",nan," && fail "table4: a CSV uncertainty that is not nan"
# resolution18: combined in quadrature, reported on its own
{ grep -v "^resolution18" "$set_file"; echo "resolution18 F_N_max 0.05"; } > "$work/sets/with-resolution.txt"
python3 - "$model" "$work/sets/with-resolution.txt" <<'PY' || fail "resolution18 in the CLI"
import subprocess, sys, math
def csv(*extra):
    out = subprocess.run([sys.argv[1], "-U", "300", "-D", "30e-6", "-mu", "12", "-rho", "2500", "-sigma", "0.5", "-csv",
                          "-coefficients", sys.argv[2]] + list(extra), stdout=subprocess.PIPE, universal_newlines=True, check=True).stdout
    return {(l.split(",")[0], l.split(",")[2]): float(l.split(",")[1]) for l in out.splitlines()[1:]}
c = csv()
v, fit, res, u = c[("F_N_max", "-")], c[("u_fit_F_N_max", "-")], c[("u_resolution_F_N_max", "-")], c[("u_F_N_max", "-")]
ok = abs(res / (0.05 * v) - 1) < 1e-8 and abs(u / math.hypot(fit, res) - 1) < 1e-8 and abs(c[("u_F_N_max", "N")] / c[("F_N_max", "N")] - u / v) < 1e-8
print("F_N_max = %.5g: fit %.3g, resolution %.3g, combined %.3g: %s" % (v, fit, res, u, "ok" if ok else "FAILED"))
sys.exit(0 if ok else 1)
PY
"$model" "${ref[@]}" -uncertainty interval > /dev/null 2> "$work/e.log"; rc=$?
[ $rc -eq 2 ] && grep -q "error: -uncertainty must be confidence or prediction, got interval" "$work/e.log" || fail "bad -uncertainty: exit $rc"
echo "model coefficient sets passed"
