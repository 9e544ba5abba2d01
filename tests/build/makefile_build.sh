#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# Builds everything with makefiles/Makefile (PETSc's makefile system) out of tree: the core,
# impactsph, impactsph-bench, the model library and impactsph-model, the fits and impactsph-fit,
# the Fortran module and example (where gfortran exists). Then runs the operator demo on a tiny
# 2D lattice on 1 and 2 ranks and requires the same output, number for number, as the
# CMake-built impactsph; runs the makefile's `check` (the model, the fit, a few impact steps
# whose summary.json must record the git-described code version); installs with
# `install PREFIX=...` and builds a pkg-config consumer of the installed model.
# usage: makefile_build.sh <source dir> <work dir> <PETSC_DIR> <cmake impactsph> <cmake impactsph-model> <mpiexec> [mpiexec flags...]
set -euo pipefail
src=$1 work=$2 petsc_dir=$3 ref=$4 ref_model=$5 mpiexec=$6
shift 6
mpiflags=("$@")
rm -rf "$work"
mkdir -p "$work"
# A make that runs this test (ctest under make) must not lend us its jobserver or flags.
unset MAKEFLAGS MFLAGS MAKELEVEL
start=$(date +%s)
# -O0 -g0: this test checks the makefile system (sources, flags, links), not the optimiser or
# the debugger (-g0 undoes the -g of PETSc's CXX_FLAGS: 10% less compile time), and
# -O0 halves the suite's longest test; with -ffp-contract=off the numbers are the -O3 build's
# (the diff below checks that too).
if ! make -C "$src/makefiles" PETSC_DIR="$petsc_dir" OBJDIR="$work/obj" BINDIR="$work/bin" \
     IMPACTSPH_OPTFLAGS="-O0 -g0 -DNDEBUG" -j2 >"$work/make.log" 2>&1; then
  tail -n 60 "$work/make.log"
  echo "FAIL: make -C makefiles PETSC_DIR=$petsc_dir failed (log: $work/make.log)"
  exit 1
fi
echo "makefile build: $(( $(date +%s) - start )) s"
exes=(impactsph impactsph-bench impactsph-model impactsph-fit)
command -v gfortran > /dev/null && exes+=(impactsph-model-fortran)
for exe in "${exes[@]}"; do
  [[ -x "$work/bin/$exe" ]] || { echo "FAIL: $work/bin/$exe was not built"; exit 1; }
done
for lib in libimpactsph.a libimpactsph_model.a libimpactsph_fit.a; do
  [[ -f "$work/obj/$lib" ]] || { echo "FAIL: $work/obj/$lib was not built"; exit 1; }
done
# the model's command line links no MPI (it is built with the plain compilers)
if ldd "$work/bin/impactsph-model" | grep -q "libmpi"; then echo "FAIL: impactsph-model links MPI"; exit 1; fi
args=(-dim 2 -dx 0.1 -domain_upper 1,1)
failed=0
for np in 1 2; do
  "$mpiexec" -n "$np" "${mpiflags[@]}" "$work/bin/impactsph" "${args[@]}" >"$work/make_np$np.out"
  "$mpiexec" -n "$np" "${mpiflags[@]}" "$ref" "${args[@]}" >"$work/cmake_np$np.out"
  cat "$work/make_np$np.out"
  if ! grep -q '^particles 100 -$' "$work/make_np$np.out" || ! grep -q '^partition_of_unity_error ' "$work/make_np$np.out"; then
    echo "FAIL: np $np: the makefile-built impactsph did not print the operator demo of 100 particles"
    failed=1
  elif ! diff "$work/make_np$np.out" "$work/cmake_np$np.out"; then
    echo "FAIL: np $np: makefile and CMake builds print different numbers"
    failed=1
  else
    echo "PASS: np $np: makefile-built operator demo equals the CMake build's"
  fi
done
[[ $failed == 0 ]] || exit 1
# `check`: mpiexec as the tests run it (the flags include --allow-run-as-root as root)
if ! make -C "$src/makefiles" PETSC_DIR="$petsc_dir" OBJDIR="$work/obj" BINDIR="$work/bin" \
     IMPACTSPH_OPTFLAGS="-O0 -g0 -DNDEBUG" MPIEXEC="$mpiexec" MPIEXEC_FLAGS="${mpiflags[*]}" check >"$work/check.log" 2>&1; then
  cat "$work/check.log"
  echo "FAIL: make check"
  exit 1
fi
grep -v "^make" "$work/check.log"
# the recorded version is the one cmake/version.cmake writes: the project version + `git describe`
want=$(sed -n 's/^project(impactsph VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
if described=$(git -C "$src" describe --always --dirty --tags 2>/dev/null); then want="$want+git.$described"; fi
got=$(sed -n 's/^#define IMPACTSPH_VERSION "\(.*\)"$/\1/p' "$work/obj/generated/impactsph_version.h")
[[ -n "$got" && "$got" != unknown && "$got" == "$want" ]] || { echo "FAIL: makefile code version '$got', expected '$want'"; exit 1; }
echo "PASS: code version $got (project version + git describe)"
# install, then a pkg-config consumer of the installed model (tests/package/consumers/make-c)
prefix=$work/prefix
make -C "$src/makefiles" PETSC_DIR="$petsc_dir" OBJDIR="$work/obj" BINDIR="$work/bin" IMPACTSPH_OPTFLAGS="-O0 -g0 -DNDEBUG" \
  PREFIX="$prefix" install >"$work/install.log" 2>&1 || { cat "$work/install.log"; echo "FAIL: make install"; exit 1; }
for f in "${exes[@]/#/bin/}" lib/libimpactsph.a lib/libimpactsph_model.a lib/libimpactsph_fit.a lib/pkgconfig/impactsph.pc \
         lib/pkgconfig/impactsph-model.pc include/impactsph/model/impact_model.h include/impactsph/fit/fit.hpp \
         share/impactsph/examples/sand-reference.opts share/impactsph/scripts/study share/doc/impactsph/LICENSE \
         share/doc/impactsph/install.md; do
  [[ -e "$prefix/$f" ]] || { echo "FAIL: make install did not install $f"; exit 1; }
done
mkdir -p "$work/consumer"
PKG_CONFIG_PATH=$prefix/lib/pkgconfig make -C "$src/tests/package/consumers/make-c" OUT="$work/consumer" >"$work/consumer.log" 2>&1 \
  || { cat "$work/consumer.log"; echo "FAIL: the pkg-config consumer of the installed model"; exit 1; }
expected=$("$ref_model" -U 250 -D 25e-6 -mu 11 -rho 2665 -csv | grep '^D_star_end,' | cut -d, -f1,2)
got=$("$work/consumer/reference")
[[ "$expected" == D_star_end,0.* && "$got" == "$expected" ]] || { echo "FAIL: installed consumer printed '$got', impactsph-model '$expected'"; exit 1; }
echo "PASS: make install; a pkg-config consumer of the installed model prints $got"
echo "makefile build, check and install: $(( $(date +%s) - start )) s"
rm -rf "$work/obj" "$work/prefix"
exit 0
