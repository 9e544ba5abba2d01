#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-2-Clause
"""Checks that every option name written in README.md and docs/*.md exists in the application's
-help output (the union over the impact case and every other case). Options that PETSc owns,
mpiexec's flags and the command-line flags of the scripts and tools are not the application's
and are left out (the lists below).
Usage: check_options.py SOURCE_DIR HELP_FILE..."""
import glob
import re
import sys

# PETSc's own option families and generic options (PETSc documents them), mpiexec's flags.
PETSC_PREFIXES = ("-ts_", "-ksp_", "-pc_", "-snes_", "-mat_", "-da_", "-log_", "-malloc", "-info", "-options_")
PETSC_GENERIC = {"-help", "-log_view", "-options_file", "-version", "-on_error_abort", "-start_in_debugger",
                 "-fp_trap", "-check_pointer_intensity", "-use_gpu_aware_mpi", "-options_left"}
MPIEXEC = {"-n", "-np"}
# Command-line flags of tools that are not the application: scripts/study (-o, -n, -j),
# impactsph-model (-U -D -mu -rho -sigma -theta -shape -coefficients -list-coefficients (read as
# -list) -uncertainty -csv), pip/python/cmake/make/ctest.
TOOLS = {"-o", "-j", "-U", "-D", "-mu", "-rho", "-sigma", "-theta", "-shape", "-coefficients", "-list", "-uncertainty", "-csv",
         "-c", "-m", "-R", "-S", "-B", "-C", "-e", "-f", "-q", "-x", "-u", "-l", "-L", "-I", "-p", "-h", "-k",
         "-limpactsph_model", "-lstdc", "-lm", "-march", "-O", "-g", "-std", "-DCMAKE_BUILD_TYPE",
         "-r", "-t",  # bench/impact-bench
         "-reference", "-assumed_order", "-order_min", "-order_max"}  # impactsph-fit
# Named in the docs as a misspelling on purpose (the unused-options warning).
MISSPELT = {"-impact_U00"}
# An option name, or a family ending in * (`-output_*`), which must match some option.
TOKEN = re.compile(r"(?<![\w\-./+*=<>])-[A-Za-z][A-Za-z0-9_]*\*?")


def doc_options(src):
    files = [f"{src}/README.md"] + sorted(glob.glob(f"{src}/docs/*.md"))
    found = {}
    for path in files:
        for no, line in enumerate(open(path, encoding="utf-8"), 1):
            for code in re.findall(r"`([^`]*)`", line) + ([line] if line.startswith(("    ", "mpiexec", "build/")) else []):
                for tok in TOKEN.findall(code):
                    found.setdefault(tok, []).append(f"{path[len(src) + 1:]}:{no}")
    return found, files


def ignored(tok):
    return tok in MISSPELT or tok in PETSC_GENERIC or tok in MPIEXEC or tok in TOOLS or tok.startswith(PETSC_PREFIXES)


def main():
    src, helps = sys.argv[1], sys.argv[2:]
    known = set()
    for h in helps:
        text = open(h, encoding="utf-8", errors="replace").read()
        opts = set(re.findall(r"^\s+(-[A-Za-z][A-Za-z0-9_]*)", text, re.M))
        if len(opts) < 5:
            print(f"FAIL {h}: only {len(opts)} options in the -help output")
            return 1
        known |= opts
    found, files = doc_options(src)
    checked = {t: w for t, w in found.items() if not ignored(t)}
    def exists(t):
        return any(k.startswith(t[:-1]) for k in known) if t.endswith("*") else t in known

    missing = {t: w for t, w in checked.items() if not exists(t)}
    print(f"{len(files)} files, {len(found)} option names, {len(checked)} checked against {len(known)} options of -help")
    for t, where in sorted(missing.items()):
        print(f"FAIL {t} is not an option of impactsph (-help): {', '.join(where[:5])}")
    if not checked:
        print("FAIL no option names found in the docs")
        return 1
    print("PASS" if not missing else f"FAIL: {len(missing)} unknown option(s)")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
