#!/usr/bin/python3
# SPDX-License-Identifier: BSD-2-Clause
"""The layering of docs/architecture.md, checked on the code: reads every #include of src/ and
include/ that names a project header ("impactsph/..." or a private header beside the file),
maps each file to its folder (include/impactsph/X/... and src/X/... are the same folder X) and
derives the folder-level dependencies. The case package outside the source tree,
tests/case_package/ (issue 36: a case over the engine with no edit of it), is read too, as a
package of its own. Fails when

- two or more folders include each other, directly or through others (a folder-level cycle);
- a folder of the engine (every folder outside the packages and the application) includes a
  header of a package: the impact package (impact/...) or the verification package
  (verification/...);
- one package includes another (each sits on the engine only), tests/case_package/ included;
- anything but the application includes the application (app/).

usage: check_layering.py SOURCE_DIR          the check; prints the folder graph
       check_layering.py --self-test SOURCE_DIR
                                             on a scratch copy of src/ and include/: the copy
                                             passes, and fails once an engine header includes
                                             the impact package, once two folders include each
                                             other, once one package includes the other and
                                             once the case package includes one
"""
import os
import re
import shutil
import sys
import tempfile

PACKAGES = ("impact", "verification")  # first path component of a package's folders
# Packages outside src/ and include/ (a folder of the source tree each, one folder to the check).
OUTSIDE_PACKAGES = ("tests/case_package",)
APPLICATION = "app"
INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*"([^"]+)"', re.M)
SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".c", ".cc")


def folder_of(rel):
    """The folder of a file given relative to SOURCE_DIR, or None outside src/ and include/impactsph/."""
    parts = rel.split("/")
    for top in OUTSIDE_PACKAGES:
        if rel.startswith(top + "/"):
            return top
    if parts[0] == "src" and len(parts) > 2:
        return "/".join(parts[1:-1])
    if parts[:2] == ["include", "impactsph"] and len(parts) > 3:
        return "/".join(parts[2:-1])
    return None


def kind(folder):
    if folder in OUTSIDE_PACKAGES:
        return folder
    top = folder.split("/")[0]
    if top == APPLICATION:
        return "application"
    if top in PACKAGES:
        return top
    return "engine"


def read_edges(src):
    """{(from folder, to folder): [(file, line, included)]}, the folders of every file."""
    edges, folders = {}, set()
    for top in ("src", "include/impactsph") + OUTSIDE_PACKAGES:
        for root, _, files in os.walk(os.path.join(src, top)):
            for name in sorted(files):
                if not name.endswith(SOURCE_SUFFIXES):
                    continue
                path = os.path.join(root, name)
                rel = os.path.relpath(path, src).replace(os.sep, "/")
                here = folder_of(rel)
                if here is None:
                    continue
                folders.add(here)
                with open(path, encoding="utf-8", errors="replace") as f:
                    text = f.read()
                for m in INCLUDE.finditer(text):
                    inc = m.group(1)
                    line = text.count("\n", 0, m.start()) + 1
                    if inc.startswith("impactsph/"):
                        target = folder_of("include/" + inc)
                    else:  # a private header, relative to the including file
                        beside = os.path.normpath(os.path.join(os.path.dirname(rel), inc)).replace(os.sep, "/")
                        if not os.path.exists(os.path.join(src, beside)):
                            continue  # a generated or system header in quotes
                        target = folder_of(beside)
                    if target is None or target == here:
                        continue
                    edges.setdefault((here, target), []).append((rel, line, inc))
    return edges, folders


def cycles(folders, edges):
    """The strongly connected components of more than one folder (Tarjan), each sorted."""
    succ = {f: sorted({b for (a, b) in edges if a == f}) for f in folders | {b for (_, b) in edges}}
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in succ[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(succ):
        if v not in index:
            visit(v)
    return out


def where(edges, a, b):
    rel, line, inc = edges[(a, b)][0]
    more = len(edges[(a, b)]) - 1
    return f'{rel}:{line} includes "{inc}"' + (f" (and {more} more)" if more else "")


def check(src, verbose=True):
    """The list of errors of the tree at src (empty: the layering holds)."""
    edges, folders = read_edges(src)
    errors = []
    for comp in cycles(folders, edges):
        inside = [(a, b) for (a, b) in sorted(edges) if a in comp and b in comp]
        errors.append("folder-level cycle between " + ", ".join(comp) + ":\n" +
                      "\n".join(f"    {a} -> {b}: {where(edges, a, b)}" for a, b in inside))
    for (a, b) in sorted(edges):
        ka, kb = kind(a), kind(b)
        if kb == "application" and ka != "application":
            errors.append(f"{a} includes the application {b}: {where(edges, a, b)}")
        elif ka == "engine" and kb in PACKAGES + OUTSIDE_PACKAGES:
            errors.append(f"the engine folder {a} includes the {kb} package ({b}): {where(edges, a, b)}")
        elif ka in PACKAGES + OUTSIDE_PACKAGES and kb in PACKAGES + OUTSIDE_PACKAGES and ka != kb:
            errors.append(f"the {ka} package ({a}) includes the {kb} package ({b}): {where(edges, a, b)}")
    if verbose:
        for f in sorted(folders):
            deps = sorted({b for (a, b) in edges if a == f})
            print(f"{kind(f):12s} {f:24s} -> {' '.join(deps) if deps else '-'}")
    return errors


def inject(root, rel, line):
    path = os.path.join(root, rel)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    with open(path, "w", encoding="utf-8") as f:
        f.write(line + "\n" + text)


def self_test(src):
    """The check passes on a copy of the tree and fails on three copies with an injected include."""
    ok = True
    cases = [
        (None, None, None),
        ("the engine includes the impact package", "include/impactsph/boundary/walls.hpp",
         '#include "impactsph/impact/setup/geometry.hpp"'),
        ("a folder-level cycle in the engine", "include/impactsph/core/types.hpp",
         '#include "impactsph/time/integrator.hpp"'),
        ("one package includes the other", "src/impact/case/impact_case.cpp",
         '#include "impactsph/verification/verify.hpp"'),
        ("the case package includes a package", "tests/case_package/inclined_droplet.cpp",
         '#include "impactsph/verification/verify.hpp"'),
    ]
    for what, rel, line in cases:
        with tempfile.TemporaryDirectory() as tmp:
            for top in ("src", "include") + OUTSIDE_PACKAGES:
                shutil.copytree(os.path.join(src, top), os.path.join(tmp, top))
            if rel is not None:
                inject(tmp, rel, line)
            errors = check(tmp, verbose=False)
        if rel is None:
            print(f"unchanged copy: {len(errors)} error(s)")
            ok = ok and not errors
        else:
            print(f"{what} ({rel}: {line}): {len(errors)} error(s)")
            for e in errors:
                print("  " + e.replace("\n", "\n  "))
            ok = ok and bool(errors)
    print("PASS: the check fails on each injected include" if ok else "FAIL: the self-test")
    return 0 if ok else 1


def main(argv):
    if len(argv) == 3 and argv[1] == "--self-test":
        return self_test(argv[2])
    if len(argv) != 2:
        print(__doc__)
        return 2
    errors = check(argv[1])
    for e in errors:
        print("FAIL: " + e)
    if not errors:
        print("PASS: no folder-level cycle; the engine includes no package; the packages sit on the engine only")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
