#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# The inclined droplet on NP ranks: the run checks its known answers itself (exit 0); its INCLINE
# lines (%.17g) go to WORK/npNP.values. With NP > 1 they must be identical to those of the
# 1-rank run (WORK/np1.values, the CTest fixture): the same bits on any number of ranks.
# usage: run_case.sh WORK NP EXE MPIEXEC NUMPROC_FLAG [MPI_FLAG...] -- [OPTION...]
work=$1 np=$2 exe=$3 mpiexec=$4 npflag=$5
shift 5
flags=
while [ $# -gt 0 ] && [ "$1" != -- ]; do flags="$flags $1"; shift; done
[ "$1" = -- ] && shift
mkdir -p "$work" || exit 1
out=$work/np$np.txt values=$work/np$np.values
rm -f "$out" "$values"
# shellcheck disable=SC2086
"$mpiexec" $npflag "$np" $flags "$exe" "$@" > "$out" 2>&1
rc=$?
grep -e '^INCLINE' -e '^PASS' -e '^# inclined' "$out"
if [ $rc -ne 0 ]; then
  tail -15 "$out"
  echo "FAIL the run on $np rank(s) exited with $rc"
  exit 1
fi
grep '^INCLINE' "$out" > "$values"
if [ "$(wc -l < "$values")" -lt 5 ]; then echo "FAIL too few INCLINE lines"; exit 1; fi
[ "$np" = 1 ] && exit 0
if [ ! -s "$work/np1.values" ]; then echo "FAIL no values of the 1-rank run in $work"; exit 1; fi
if cmp -s "$work/np1.values" "$values"; then
  echo "PASS the INCLINE values of 1 and $np ranks are the same bits ($(wc -l < "$values") lines)"
else
  diff "$work/np1.values" "$values"
  echo "FAIL the INCLINE values of 1 and $np ranks differ"
  exit 1
fi
