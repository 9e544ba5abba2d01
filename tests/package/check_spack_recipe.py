#!/usr/bin/python3
# SPDX-License-Identifier: BSD-2-Clause
"""Issue 35: the Spack recipe (packaging/spack/impactsph/package.py) in step with the CMake build,
checked statically (Spack is not needed: the recipe is parsed with ast, never imported).

- every option(IMPACTSPH_...) of the project's CMake files is set by the recipe, through
  self.define_from_variant("IMPACTSPH_...", "variant") or self.define("IMPACTSPH_...", ...),
  unless EXCLUDED below says why not; and the recipe sets no IMPACTSPH_ option CMake lacks;
- every variant is used (a define_from_variant, or "+name"/"~name" in a method), and every
  define_from_variant names a declared variant;
- depends_on names petsc (+mpi +hdf5), hdf5 (+mpi), eigen, mpi, cmake and pkgconfig (the build
  uses pkg-config), with the minimum versions CMakeLists.txt asks for;
- the class is Impactsph(CMakePackage) with version("main", branch="main");
- each file the recipe's patch() rewrites with filter_file exists and still has what it rewrites,
  and no other file of the build (CMakeLists.txt, cmake/) has it.

usage: check_spack_recipe.py SOURCE_DIR
"""
import ast
import os
import re
import sys

RECIPE = "packaging/spack/impactsph/package.py"
# CMake options the recipe leaves alone, with the reason.
EXCLUDED = {
    # tests/verification: registers the hour-long tests, beside the suite spack install --test builds
    # (IMPACTSPH_BUILD_TESTS); a developer's switch, not a property of an installed package.
    "IMPACTSPH_LONG_TESTS",
}
REQUIRED_DEPENDENCIES = ("petsc", "hdf5", "eigen", "mpi", "cmake")

errors = []


def fail(msg):
    errors.append(msg)


def strip_cmake_comments(text):
    """The CMake text without its line comments (a # outside a quoted argument)."""
    out = []
    for line in text.splitlines():
        quoted, cut = False, len(line)
        for i, ch in enumerate(line):
            if ch == '"' and (i == 0 or line[i - 1] != "\\"):
                quoted = not quoted
            elif ch == "#" and not quoted:
                cut = i
                break
        out.append(line[:cut])
    return "\n".join(out)


def cmake_files(src):
    """The project's CMake files: CMakeLists.txt and *.cmake below SOURCE_DIR, without build
    trees (a folder with a CMakeCache.txt) and hidden folders."""
    for root, dirs, files in os.walk(src):
        if root != src and "CMakeCache.txt" in files:
            dirs[:] = []
            continue
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        for f in sorted(files):
            if f == "CMakeLists.txt" or f.endswith(".cmake"):
                yield os.path.join(root, f)


def cmake_options(src):
    options = {}
    for path in cmake_files(src):
        text = strip_cmake_comments(open(path, encoding="utf-8", errors="replace").read())
        for name in re.findall(r"\b(?:cmake_dependent_)?option\s*\(\s*(IMPACTSPH_\w+)", text, re.I):
            options.setdefault(name, os.path.relpath(path, src))
    return options


def const_str(node):
    return node.value if isinstance(node, ast.Constant) and isinstance(node.value, str) else None


def self_call(node, name):
    """node is self.<name>(...)."""
    return (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == name
            and isinstance(node.func.value, ast.Name) and node.func.value.id == "self")


def bare_call(node, name):
    return isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == name


def parse_recipe(path):
    tree = ast.parse(open(path, encoding="utf-8").read(), filename=path)
    classes = [n for n in tree.body if isinstance(n, ast.ClassDef)]
    cls = next((c for c in classes if c.name == "Impactsph"), None)
    if cls is None:
        fail(f"{RECIPE}: no class Impactsph")
        return None
    if not any(isinstance(b, ast.Name) and b.id == "CMakePackage" for b in cls.bases):
        fail(f"{RECIPE}: class Impactsph does not derive from CMakePackage")
    r = {"variants": {}, "depends": [], "versions": [], "from_variant": {}, "define": set(),
         "method_strings": [], "filters": []}
    for stmt in cls.body:  # the directives: calls in the class body
        call = stmt.value if isinstance(stmt, ast.Expr) else None
        if call is None or not isinstance(call, ast.Call) or not call.args:
            continue
        first = const_str(call.args[0])
        kw = {k.arg: const_str(k.value) for k in call.keywords}
        if bare_call(call, "variant") and first:
            r["variants"][first] = stmt.lineno
        elif bare_call(call, "depends_on") and first:
            r["depends"].append((first, kw.get("when"), stmt.lineno))
        elif bare_call(call, "version") and first:
            r["versions"].append((first, kw))
    for fn in (n for n in cls.body if isinstance(n, ast.FunctionDef)):
        for node in ast.walk(fn):
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                r["method_strings"].append(node.value)
            if not isinstance(node, ast.Call) or not node.args:
                continue
            opt = const_str(node.args[0])
            if self_call(node, "define_from_variant") and opt:
                var = const_str(node.args[1]) if len(node.args) > 1 else None
                r["from_variant"][opt] = (var or opt.lower(), node.lineno)  # Spack's default: the lower-case name
            elif self_call(node, "define") and opt:
                r["define"].add(opt)
            elif bare_call(node, "filter_file") and fn.name == "patch" and len(node.args) >= 3:
                files = [const_str(a) for a in node.args[2:]]
                r["filters"].append((opt, [f for f in files if f], node.lineno))
    return r


def cmake_min_versions(src):
    text = strip_cmake_comments(open(os.path.join(src, "CMakeLists.txt"), encoding="utf-8").read())
    found = {}
    m = re.search(r"cmake_minimum_required\s*\(\s*VERSION\s+([0-9.]+)", text, re.I)
    if m:
        found["cmake"] = m.group(1)
    m = re.search(r"\bPETSc\s*>=\s*([0-9.]+)", text)
    if m:
        found["petsc"] = m.group(1)
    m = re.search(r"find_package\s*\(\s*Eigen3\s+([0-9.]+)", text, re.I)
    if m:
        found["eigen"] = m.group(1)
    found["pkgconfig"] = bool(re.search(r"find_package\s*\(\s*PkgConfig\b", text, re.I))
    return found


def main():
    src = sys.argv[1]
    path = os.path.join(src, RECIPE)
    if not os.path.isfile(path):
        print(f"FAIL {RECIPE} does not exist")
        return 1
    options = cmake_options(src)
    r = parse_recipe(path)
    if r is None:
        for e in errors:
            print("FAIL", e)
        return 1

    # The CMake options and the recipe's, both ways.
    if not options:
        fail("no option(IMPACTSPH_...) found in the CMake files")
    set_by_recipe = {o for o in list(r["from_variant"]) + list(r["define"]) if o.startswith("IMPACTSPH_")}
    for name, where in sorted(options.items()):
        if name in EXCLUDED:
            if name in set_by_recipe:
                fail(f"{name} is in EXCLUDED but the recipe sets it: drop it from EXCLUDED")
        elif name not in set_by_recipe:
            fail(f"CMake option {name} ({where}) is not set by the recipe: add a variant and "
                 f"self.define_from_variant(\"{name}\", ...) (or self.define), or exclude it with the reason")
    for name in sorted(set_by_recipe - set(options)):
        fail(f"the recipe sets {name}, which no CMake file declares with option()")
    for name in sorted(EXCLUDED - set(options)):
        fail(f"EXCLUDED names {name}, which no CMake file declares: drop it")

    # Variants: declared ones used, used ones declared.
    for opt, (var, line) in sorted(r["from_variant"].items()):
        if var not in r["variants"]:
            fail(f"{RECIPE}:{line}: define_from_variant(\"{opt}\", \"{var}\") names no declared variant")
    used = {v for v, _ in r["from_variant"].values()}
    for var, line in sorted(r["variants"].items()):
        mentioned = any(re.search(rf"[+~]{re.escape(var)}\b", s) for s in r["method_strings"])
        if var not in used and not mentioned:
            fail(f"{RECIPE}:{line}: variant \"{var}\" changes nothing (no define_from_variant, no +{var}/~{var} in a method)")

    # Dependencies.
    specs = {}
    for spec, when, line in r["depends"]:
        m = re.match(r"[A-Za-z0-9_-]+", spec)
        if m and when is None:
            specs.setdefault(m.group(0), []).append(spec)
    for name in REQUIRED_DEPENDENCIES:
        if name not in specs:
            fail(f"the recipe does not depend_on(\"{name}\") (unconditionally)")
    mins = cmake_min_versions(src)
    if mins["pkgconfig"] and "pkgconfig" not in specs:
        fail("CMakeLists.txt uses pkg-config (find_package(PkgConfig)) but the recipe has no depends_on(\"pkgconfig\")")
    for name in ("cmake", "petsc", "eigen"):
        if name not in mins:
            fail(f"no minimum version of {name} found in CMakeLists.txt")
        elif name in specs and not any(re.match(rf"{name}@{re.escape(mins[name])}:", s) for s in specs[name]):
            fail(f"CMakeLists.txt asks for {name} {mins[name]} or later, the recipe for {specs[name]}: "
                 f"use {name}@{mins[name]}:")
    for name, needed in (("petsc", ("+mpi", "+hdf5")), ("hdf5", ("+mpi",))):
        for v in needed:
            if name in specs and not any(re.search(rf"\{v}\b", s) for s in specs[name]):
                fail(f"depends_on(\"{name}...\") lacks {v} (the core needs PETSc and HDF5 built with MPI)")

    if not any(v == "main" and kw.get("branch") == "main" for v, kw in r["versions"]):
        fail("no version(\"main\", branch=\"main\")")

    # patch(): what filter_file rewrites is still there, and only there.
    for pattern, files, line in r["filters"]:
        try:
            rx = re.compile(pattern or "")
        except re.error as e:
            fail(f"{RECIPE}:{line}: filter_file pattern {pattern!r}: {e}")
            continue
        for f in files:
            p = os.path.join(src, f)
            if not os.path.isfile(p):
                fail(f"{RECIPE}:{line}: patch() rewrites {f}, which does not exist")
            elif not rx.search(open(p, encoding="utf-8").read()):
                fail(f"{RECIPE}:{line}: patch() rewrites {pattern!r} in {f}, which no longer has it: drop it")
        build = ["CMakeLists.txt"] + sorted(os.path.join("cmake", f) for f in os.listdir(os.path.join(src, "cmake")))
        for f in build:
            if f not in files and rx.search(open(os.path.join(src, f), encoding="utf-8", errors="replace").read()):
                fail(f"{RECIPE}:{line}: {f} has {pattern!r} too, which patch() does not rewrite")

    print(f"{len(options)} CMake options ({', '.join(sorted(options))}); recipe: variants "
          f"{sorted(r['variants'])}, sets {sorted(set_by_recipe)}; excluded {sorted(EXCLUDED)}; "
          f"depends on {sorted(specs)}")
    for e in errors:
        print("FAIL", e)
    print("PASS" if not errors else f"FAIL: {len(errors)} problem(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
