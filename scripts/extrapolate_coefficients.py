#!/usr/bin/python3
# SPDX-License-Identifier: BSD-2-Clause
"""A coefficient set corrected to the grid-converged value (issue 33, item 6).

  extrapolate_coefficients.py SET.txt CONVERGENCE.csv GROUP RESOLUTION NAME > NEW.txt

SET.txt is a coefficient set fitted at one resolution (e.g. model/coefficients/sweep-d20.txt, eq. 18
at D0/dx 20). CONVERGENCE.csv is a resolution study's table (impactsph-fit convergence), whose
group GROUP contains the set's reference run at RESOLUTION. For every quantity of the set whose
least-squares uncertainty (Eca & Hoekstra 2014) is below MAX_U of its value, the new set has
  a' = a f_0 / f_RES   (exponents, covariance and residual unchanged: ln a is shifted only),
with f_0 the extrapolated value and f_RES the group's value at RESOLUTION, and
  resolution18 = U / (2 f_0),
the five-grid band (about 95 %) as two standard deviations. The other quantities have no
converged value to correct to (their bands exceed MAX_U) and are left out of the new set. This
assumes that the resolution moves every run of the sweep by the reference run's factor.
"""
import csv
import sys

MAX_U = 0.05  # relative: the "below 5 % of the value"


def main(argv):
    if len(argv) != 6:
        sys.exit(__doc__.strip().split("\n\n")[1])
    set_path, conv_path, group, resolution, name = argv[1:]
    rows = {}
    with open(conv_path, newline="") as f:
        for r in csv.DictReader(f):
            r = {k.split("[")[0]: v for k, v in r.items()}
            if r["group"] == group:
                rows[r["column"]] = r
    if not rows:
        sys.exit("extrapolate_coefficients: no group '%s' in %s" % (group, conv_path))
    lines = open(set_path).read().splitlines()
    data = [ln for ln in lines if ln and not ln.startswith("#")]
    kept, notes = {}, []
    for ln in data:
        w = ln.split()
        if w[0] != "eq18":
            continue
        q = w[1]
        r = rows.get(q)
        if r is None:
            notes.append("%s: not in the resolution study" % q)
            continue
        res = r["resolutions"].split(";")
        if resolution not in res:
            sys.exit("extrapolate_coefficients: %s: resolution %s not among %s" % (q, resolution, res))
        f_res = float(r["values"].split(";")[res.index(resolution)])
        f0, u = float(r["ls_f0"]), float(r["ls_uncertainty"])
        u_rel = float(r["ls_uncertainty_relative"])
        if not u_rel < MAX_U:
            notes.append("%s: left out, U/f1 = %.3g (no converged value)" % (q, u_rel))
            continue
        kept[q] = (f0 / f_res, u / (2 * f0), f_res, f0, u_rel)
    if not kept:
        sys.exit("extrapolate_coefficients: no quantity of %s has U/f1 < %g" % (set_path, MAX_U))
    out = ["# impactsph-model coefficient set \"%s\" (impactsph-model -coefficients %s): the set of" % (name, name),
           "# %s corrected to the grid-converged value, written by" % set_path.split("/")[-1],
           "#   scripts/extrapolate_coefficients.py %s %s %s %s %s" % (set_path, conv_path, group, resolution, name),
           "# a' = a f_0 / f_%s, with f_%s the resolution study's group '%s' at D0/dx %s and f_0 its" % (resolution, resolution, group, resolution),
           "# least-squares extrapolation; exponents, covariance and residual as in the source set.",
           "# resolution18 = U / (2 f_0), the five-grid band as two standard deviations. It assumes that",
           "# the resolution moves every run of the sweep by the reference run's factor.",
           "# quantity: f_%s -> f_0 (factor), U/f1" % resolution]
    for q, (fac, _, f_res, f0, u_rel) in kept.items():
        out.append("#   %s: %.6g -> %.6g (%.4f), %.4f" % (q, f_res, f0, fac, u_rel))
    for n in notes:
        out.append("#   " + n)
    for ln in data:
        w = ln.split()
        if w[0] in ("ref", "range"):
            out.append(ln)
        elif w[0] == "eq18" and w[1] in kept:
            w[2] = repr(float(w[2]) * kept[w[1]][0])
            out.append(" ".join(w))
        elif w[0] in ("cov18", "resid18") and w[1] in kept:
            out.append(ln)
    for q, (_, u18, _, _, _) in kept.items():
        out.append("resolution18 %s %.4g" % (q, u18))
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv)
