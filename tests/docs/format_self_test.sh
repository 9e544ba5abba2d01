#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# scripts/format-check must fail on mis-formatted files, name only those, and pass once --fix has formatted it.
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/src"
cp "$src/.clang-format" "$tmp/"
printf 'int  f( int a ){return a+1;}\n' > "$tmp/src/a.cpp"
printf 'int g(int a) { return a - 1; }\n' > "$tmp/src/b.cpp"
printf 'int  h( ){return 2;}\n' > "$tmp/src/c.hpp"
set +e
"$src/scripts/format-check" "$tmp" 2> "$tmp/err"; rc=$?
set -e
[ $rc = 77 ] && { cat "$tmp/err"; exit 77; }
if [ $rc -ne 1 ] || ! grep -q "src/a.cpp" "$tmp/err" || ! grep -q "src/c.hpp" "$tmp/err" \
   || grep -q "src/b.cpp" "$tmp/err" || ! grep -q "2 of 3 files" "$tmp/err"; then
  echo "FAIL: two mis-formatted files of three gave rc $rc, or named the wrong files:"; cat "$tmp/err"; exit 1
fi
"$src/scripts/format-check" --fix "$tmp"
"$src/scripts/format-check" "$tmp" || { echo "FAIL: still not clean after --fix"; exit 1; }
grep -q '^int f(int a) { return a + 1; }$' "$tmp/src/a.cpp" || { echo "FAIL: unexpected format:"; cat "$tmp/src/a.cpp"; exit 1; }
echo "PASS: format-check rejects the two mis-formatted files and accepts them after --fix"
