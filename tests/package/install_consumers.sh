#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# Issue 35: the installed package as other projects use it. Installs the build into a fresh
# prefix (cmake --install BUILD --prefix P), then builds and runs external consumers against
# P only (tests/package/consumers/):
#   cmake-c        a C project: find_package(impactsph) + impactsph::model
#   make-c         a plain makefile: pkg-config --cflags --libs impactsph-model
#   cmake-fortran  the installed Fortran example: impactsph::model_fortran (when Fortran was built)
#   cmake-core     a C++ project: find_package(impactsph COMPONENTS core fit)
#   make-core      a plain makefile: pkg-config --cflags --libs impactsph (PETSc, hdf5-openmpi)
# The model consumers print the reference point's D*_end, which must equal what impactsph-model
# prints for the same inputs; the core consumers print the code version, which must equal the
# build's. The model library and its .pc must stay free of PETSc and MPI.
# usage: install_consumers.sh SOURCE_DIR BUILD_DIR WORK_DIR IMPACTSPH_MODEL HAVE_FORTRAN VERSION_HEADER
set -uo pipefail
src=$1 build=$2 work=$3 model_cli=$4 have_fortran=$5 version_header=$6
fail() { echo "FAIL: $*"; exit 1; }
step() { echo "--- $*"; }
consumers=$src/tests/package/consumers
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
# A make that runs this test must not lend us its jobserver or flags.
unset MAKEFLAGS MFLAGS MAKELEVEL
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
# nothing from the build tree or the environment may leak into the consumers
unset CMAKE_PREFIX_PATH PKG_CONFIG_PATH IMPACTSPH_COEFFICIENTS_PATH

step "install into $prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 || { tail -20 "$work/install.log"; fail "cmake --install failed"; }
libdir=$(cd "$prefix" && dirname "$(find . -name impactsph-model.pc | head -1)")
libdir=${libdir%/pkgconfig}
libdir=${libdir#./}
[ -n "$libdir" ] || fail "no impactsph-model.pc installed"
for f in bin/impactsph bin/impactsph-bench bin/impactsph-model bin/impactsph-fit \
         include/impactsph/model/impact_model.h include/impactsph/core/version.hpp include/impactsph/fit/fit.hpp \
         "$libdir/cmake/impactsph/impactsphConfig.cmake" "$libdir/cmake/impactsph/impactsphConfigVersion.cmake" \
         "$libdir/pkgconfig/impactsph-model.pc" "$libdir/pkgconfig/impactsph.pc" \
         share/impactsph/examples/sand-reference.opts share/impactsph/scripts/study share/impactsph/scripts/plot_impact.py \
         share/impactsph/python/impactsph/__init__.py share/doc/impactsph/LICENSE share/doc/impactsph/CITATION.cff \
         share/doc/impactsph/install.md share/impactsph/coefficients/sweep-d10.txt; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
[ -x "$prefix/share/impactsph/scripts/study" ] || fail "the installed scripts/study is not executable"
ls "$prefix/$libdir"/libimpactsph.* "$prefix/$libdir"/libimpactsph_model.* "$prefix/$libdir"/libimpactsph_fit.* > /dev/null \
  || fail "a library is missing in $prefix/$libdir"
if [ "$have_fortran" = ON ]; then
  fmoddir=$(PKG_CONFIG_PATH=$prefix/$libdir/pkgconfig pkg-config --variable=fmoddir impactsph-model)
  [ -f "$fmoddir/impactsph_model.mod" ] || fail "pkg-config --variable=fmoddir impactsph-model ($fmoddir) holds no impactsph_model.mod"
  for f in bin/impactsph-model-fortran include/impactsph/fortran/impactsph_model.mod share/impactsph/examples/model/example_fortran.f90; do
    [ -e "$prefix/$f" ] || fail "not installed: $f"
  done
fi
echo "installed $(find "$prefix" -type f | wc -l) files"

step "the named coefficient sets: found in the prefix the installed impactsph-model runs from"
sets=$("$prefix/bin/impactsph-model" -list-coefficients) || fail "the installed impactsph-model -list-coefficients failed"
echo "$sets"
echo "$sets" | grep -q "^sweep-d10 *$(realpath "$prefix")/share/impactsph/coefficients/sweep-d10.txt$" \
  || fail "the installed impactsph-model does not find sweep-d10 in $prefix/share/impactsph/coefficients"
echo "$sets" | grep -q "(build tree)" && fail "the installed impactsph-model searches the build tree"
"$prefix/bin/impactsph-model" -U 250 -D 25e-6 -mu 11 -rho 2665 -coefficients sweep-d10 -csv > /dev/null \
  || fail "the installed impactsph-model -coefficients sweep-d10 failed"

step "the model library has no PETSc or MPI"
model_lib=$(ls "$prefix/$libdir"/libimpactsph_model.* | head -1)
if nm -u "$model_lib" 2>/dev/null | grep -Eiq "petsc|\bmpi_|ompi_|H5"; then
  nm -u "$model_lib" | grep -Ei "petsc|mpi_|ompi_|H5" | head
  fail "$model_lib refers to PETSc, MPI or HDF5 symbols"
fi
export PKG_CONFIG_PATH=$prefix/$libdir/pkgconfig
model_flags=$(pkg-config --cflags --libs impactsph-model) || fail "pkg-config impactsph-model failed"
echo "impactsph-model: $model_flags"
echo "$model_flags $(pkg-config --print-requires impactsph-model)" | grep -Eiq "petsc|mpi|hdf5" && fail "impactsph-model.pc names PETSc, MPI or HDF5"
incdir=$(pkg-config --cflags-only-I impactsph-model | sed 's/^ *-I//; s/ *$//')
[ "$(realpath "$incdir")" = "$(realpath "$prefix/include")" ] || fail "impactsph-model.pc: -I$incdir is not $prefix/include (not relocated)"
core_req=$(pkg-config --print-requires impactsph) || fail "pkg-config impactsph failed"
echo "impactsph requires: $core_req"
echo "$core_req" | grep -q "^PETSc" || fail "impactsph.pc does not require PETSc"
echo "$core_req" | grep -q "^hdf5-openmpi" || fail "impactsph.pc does not require hdf5-openmpi"

# The reference: the build's impactsph-model, and the installed one must agree with it.
expected=$("$model_cli" -U 250 -D 25e-6 -mu 11 -rho 2665 -csv | grep '^D_star_end,' | cut -d, -f1,2)
installed=$("$prefix/bin/impactsph-model" -U 250 -D 25e-6 -mu 11 -rho 2665 -csv | grep '^D_star_end,' | cut -d, -f1,2)
echo "impactsph-model: $expected; installed: $installed"
[[ "$expected" == D_star_end,0.* ]] || fail "impactsph-model printed no D_star_end"
[ "$installed" = "$expected" ] || fail "the installed impactsph-model prints $installed"

check_reference() {  # name, output
  echo "$1: $2"
  [ "$2" = "$expected" ] || fail "$1 printed '$2', impactsph-model '$expected'"
}

step "(a) CMake C project, find_package(impactsph), impactsph::model"
cmake -S "$consumers/cmake-c" -B "$work/cmake-c" -DCMAKE_PREFIX_PATH="$prefix" > "$work/cmake-c.log" 2>&1 \
  || { cat "$work/cmake-c.log"; fail "(a) configure"; }
cmake --build "$work/cmake-c" >> "$work/cmake-c.log" 2>&1 || { cat "$work/cmake-c.log"; fail "(a) build"; }
grep "impactsph 0.1" "$work/cmake-c.log"
check_reference "(a) cmake-c" "$("$work/cmake-c/reference")"

step "(b) plain Makefile, pkg-config impactsph-model"
mkdir -p "$work/make-c"
make -C "$consumers/make-c" OUT="$work/make-c" > "$work/make-c.log" 2>&1 || { cat "$work/make-c.log"; fail "(b) make"; }
cat "$work/make-c.log"
# a shared build: pkg-config gives no run path (CMake consumers get one)
check_reference "(b) make-c" "$(LD_LIBRARY_PATH=$prefix/$libdir "$work/make-c/reference")"

if [ "$have_fortran" = ON ]; then
  step "(c) the Fortran example, find_package(impactsph COMPONENTS model_fortran)"
  cmake -S "$consumers/cmake-fortran" -B "$work/cmake-fortran" -DCMAKE_PREFIX_PATH="$prefix" > "$work/cmake-fortran.log" 2>&1 \
    || { cat "$work/cmake-fortran.log"; fail "(c) configure"; }
  cmake --build "$work/cmake-fortran" >> "$work/cmake-fortran.log" 2>&1 || { cat "$work/cmake-fortran.log"; fail "(c) build"; }
  out=$("$work/cmake-fortran/example_fortran") || fail "(c) the Fortran example failed"
  echo "$out"
  fd=$(echo "$out" | awk '/D\*_end/{print $3}' | tr -d ,)
  # the example prints f8.4: equal to 4 decimals
  /usr/bin/python3 -c "import sys; sys.exit(0 if abs(float('$fd') - float('${expected#D_star_end,}')) <= 5.001e-5 else 1)" \
    || fail "(c) Fortran D*_end $fd, impactsph-model ${expected#D_star_end,}"
else
  echo "--- (c) skipped: the build has no Fortran"
fi

want_version=$(sed -n 's/^#define IMPACTSPH_VERSION "\(.*\)"$/\1/p' "$version_header")
[ -n "$want_version" ] || fail "no IMPACTSPH_VERSION in $version_header"
check_core() {  # name, output
  echo "$2"
  echo "$2" | grep -qx "phases 4 sand_rho0 2665.0" || fail "$1: the core did not set up the materials"
  echo "$2" | grep -qx "code_version $want_version" || fail "$1: code version is not the build's $want_version"
}

step "(d) CMake C++ project, find_package(impactsph COMPONENTS core fit)"
cmake -S "$consumers/cmake-core" -B "$work/cmake-core" -DCMAKE_PREFIX_PATH="$prefix" > "$work/cmake-core.log" 2>&1 \
  || { cat "$work/cmake-core.log"; fail "(d) configure"; }
cmake --build "$work/cmake-core" >> "$work/cmake-core.log" 2>&1 || { cat "$work/cmake-core.log"; fail "(d) build"; }
out=$("$work/cmake-core/core_version") || fail "(d) core_version failed"
check_core "(d) cmake-core" "$out"
echo "$out" | grep -qx "fit a 2.000000 exponent 0.500000" || fail "(d) the fit of y = 2 x^0.5"

step "(e) plain Makefile, pkg-config impactsph"
mkdir -p "$work/make-core"
make -C "$consumers/make-core" OUT="$work/make-core" > "$work/make-core.log" 2>&1 || { cat "$work/make-core.log"; fail "(e) make"; }
out=$(LD_LIBRARY_PATH=$prefix/$libdir "$work/make-core/core_version") || fail "(e) core_version failed"
check_core "(e) make-core" "$out"

rm -rf "$work/prefix"
echo "PASS: the installed package builds and runs its consumers"
