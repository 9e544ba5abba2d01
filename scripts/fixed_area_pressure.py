#!/usr/bin/python3
# SPDX-License-Identifier: BSD-2-Clause
"""The fixed-area pressure p_Nf* = F_N* D0^2 / max(S_c4, pi D_f^2 / 4) and its pulse (max, T_max,
T_5%, mean from the impact), recomputed from an impact.csv, for runs made before the
application wrote the column p_Nf_star (-diag_pressure_area_diameter, summary "p_Nf"). The
rules are those of the application (AnalysePulse, src/diagnostics/time_series.cpp); from the
CSV's 10 significant digits the values agree with the application's to about 1e-9.

usage: fixed_area_pressure.py RUN_DIR_OR_IMPACT_CSV... [--diameter 0.5] [--csv [--group NAME]]
D0 is read from the summary.json beside each impact.csv."""
import argparse
import csv
import json
import math
import os
import sys


def pulse(t, phi, fraction=0.05):
    i0 = next((i for i, x in enumerate(t) if x >= 0), len(t))
    ipk = None
    for k in range(i0, len(phi)):
        if math.isfinite(phi[k]) and phi[k] > 0 and (ipk is None or phi[k] > phi[ipk]):
            ipk = k
    if ipk is None:
        return None
    out = {"max": phi[ipk], "T_max": t[ipk], "T_5": math.nan, "mean": math.nan}
    level = fraction * phi[ipk]
    for k in range(ipk + 1, len(phi)):
        if phi[k] <= level:
            a, b = phi[k - 1], phi[k]
            f = (a - level) / (a - b) if a > b else 1
            t5 = t[k - 1] + f * (t[k] - t[k - 1])
            integral = sum(0.5 * (phi[j] + phi[j - 1]) * (t[j] - t[j - 1]) for j in range(i0 + 1, k))
            integral += 0.5 * (a + level) * (t5 - t[k - 1])
            span = t5 - t[i0]
            out["T_5"], out["mean"] = t5, integral / span if span > 0 else 0
            break
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--diameter", type=float, default=0.5, help="D_f / D0 [-] (default 0.5)")
    ap.add_argument("--csv", action="store_true", help="one CSV row per run (the columns impactsph-fit convergence reads)")
    ap.add_argument("--group", default="", help="the group column of the CSV rows")
    a = ap.parse_args()
    if not (a.diameter > 0 and a.diameter <= 10):
        sys.exit("fixed_area_pressure.py: error: --diameter must be in (0, 10] (D0), got %g" % a.diameter)
    if a.csv:
        print("run[-],group[-],D0_over_dx[-],p_Nf_max[-],p_Nf_T_max[-],p_Nf_T_5[-],p_Nf_mean[-],final[-],source[-]")
    for r in a.runs:
        path = os.path.join(r, "impact.csv") if os.path.isdir(r) else r
        summary = os.path.join(os.path.dirname(path), "summary.json")
        try:
            s = json.load(open(summary))
            rows = list(csv.reader(open(path)))
        except (OSError, ValueError) as e:
            sys.exit("fixed_area_pressure.py: error: %s: %s" % (path, e))
        D0, res = s["inputs"]["D0"], s["inputs"]["D0_over_dx"]
        names = [h.split("[")[0] for h in rows[0]]
        for need in ("t_star_impact", "F_N_star", "S_c4"):
            if need not in names:
                sys.exit("fixed_area_pressure.py: error: %s has no column %s" % (path, need))
        it, iF, iS = names.index("t_star_impact"), names.index("F_N_star"), names.index("S_c4")
        S_f = 0.25 * math.pi * (a.diameter * D0) ** 2
        t = [float(x[it]) for x in rows[1:]]
        p = [D0 * D0 / max(float(x[iS]), S_f) * float(x[iF]) for x in rows[1:]]
        v = pulse(t, p)
        if v is None:
            sys.exit("fixed_area_pressure.py: error: %s: no positive pressure after the impact" % path)
        if not s.get("final", False):  # a run that stopped early: no value that needs the end
            v["T_5"] = v["mean"] = math.nan
        name = os.path.basename(os.path.dirname(os.path.abspath(path)))
        if a.csv:
            source = "summary" if "p_Nf" in (s.get("characteristic") or {}) else "impact.csv"
            print("%s,%s,%s,%.10g,%.10g,%.10g,%.10g,%d,%s" % (name, a.group, res, v["max"], v["T_max"], v["T_5"], v["mean"],
                                                       1 if s.get("final") else 0, source))
        else:
            print("%s (D0/dx %s%s): p_Nf* max %.6g at t* %.4g, T_5%% %.4g, mean %.6g" %
                  (name, res, "" if s.get("final") else ", NOT FINAL", v["max"], v["T_max"], v["T_5"], v["mean"]))


if __name__ == "__main__":
    main()
