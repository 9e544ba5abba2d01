#!/usr/bin/env bash
# Builds impactsph with makefiles/Makefile (PETSc's makefile system) out of tree, then runs
# its operator demo on a tiny 2D lattice on 1 and 2 ranks and requires the same output,
# number for number, as the CMake-built impactsph.
# usage: makefile_build.sh <source dir> <work dir> <PETSC_DIR> <cmake impactsph> <mpiexec> [mpiexec flags...]
set -euo pipefail
src=$1 work=$2 petsc_dir=$3 ref=$4 mpiexec=$5
shift 5
mpiflags=("$@")
rm -rf "$work"
mkdir -p "$work"
# A make that runs this test (ctest under make) must not lend us its jobserver or flags.
unset MAKEFLAGS MFLAGS MAKELEVEL
start=$(date +%s)
# -O0: this test checks the makefile system (sources, flags, links), not the optimiser, and
# -O0 halves the suite's longest test; with -ffp-contract=off the numbers are the -O3 build's
# (the diff below checks that too).
if ! make -C "$src/makefiles" PETSC_DIR="$petsc_dir" OBJDIR="$work/obj" BINDIR="$work/bin" \
     IMPACTSPH_OPTFLAGS="-O0 -DNDEBUG" -j2 >"$work/make.log" 2>&1; then
  tail -n 60 "$work/make.log"
  echo "FAIL: make -C makefiles PETSC_DIR=$petsc_dir failed (log: $work/make.log)"
  exit 1
fi
echo "makefile build: $(( $(date +%s) - start )) s"
for exe in impactsph impactsph-bench; do
  [[ -x "$work/bin/$exe" ]] || { echo "FAIL: $work/bin/$exe was not built"; exit 1; }
done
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
[[ $failed == 0 ]] && rm -rf "$work/obj"
exit $failed
