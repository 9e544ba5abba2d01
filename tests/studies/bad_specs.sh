#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# Bad study specs are rejected before any run starts, with exit code 2 and a message naming the
# problem. usage: bad_specs.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -uo pipefail
src=$1 build=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
base=$src/examples/sand-reference.opts
n=0
expect() {  # expect NAME EXPECTED_FRAGMENT SPEC_JSON [command]
  local name=$1 frag=$2 json=$3 cmd=${4:-check}
  printf '%s\n' "$json" > "$work/$name.json"
  /usr/bin/python3 "$src/scripts/study" $cmd "$work/$name.json" -o "$work/out-$name" --build "$build" > "$work/$name.log" 2>&1
  local rc=$?
  if [ $rc -ne 2 ] || ! grep -qF -- "$frag" "$work/$name.log"; then
    echo "FAIL $name: exit $rc (expected 2), output:"; cat "$work/$name.log"; echo "expected fragment: $frag"; exit 1
  fi
  if [ -d "$work/out-$name" ] && [ -n "$(ls -A "$work/out-$name")" ]; then echo "FAIL $name: a run folder was created"; exit 1; fi
  echo "ok $name: $(cat "$work/$name.log")"
  n=$((n + 1))
}
expect unknown_option "run 'b': unknown option -impact_DO (not in the application's -help); similar: -impact_D0" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\"}, {\"name\": \"b\", \"options\": {\"-impact_DO\": 3e-5}}]}"
expect unknown_option_run "unknown option -sand_viscosity" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\", \"options\": {\"-sand_viscosity\": 5}}]}" run
expect missing_base "base options file no-such-file.opts not found" \
  "{\"base\": \"no-such-file.opts\", \"runs\": [{\"name\": \"a\"}]}"
expect missing_base_run "run 'b': base options file ../missing.opts not found" \
  "{\"runs\": [{\"name\": \"a\", \"base\": \"$base\"}, {\"name\": \"b\", \"base\": \"../missing.opts\"}]}"
expect duplicate_names "duplicate run name 'a' (runs 1 and 3)" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\"}, {\"name\": \"b\"}, {\"name\": \"a\"}]}" run
expect not_json "is not valid JSON" "{\"base\": \"$base\", \"runs\": [}"
expect runner_option "-checkpoint_file is set by the runner" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\", \"options\": {\"-checkpoint_file\": \"x.h5\"}}]}"
expect unknown_key "run 'a' has unknown key(s) option" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\", \"option\": {}}]}"
expect series_step "\"series\": step must be a number in (0, ...]" \
  "{\"base\": \"$base\", \"series\": {\"columns\": [\"D_star\"], \"step\": 0}, \"runs\": [{\"name\": \"a\"}]}"
expect series_span "t_star_impact must be [first, last] with first < last" \
  "{\"base\": \"$base\", \"series\": {\"columns\": [\"D_star\"], \"t_star_impact\": [0.3, 0.1]}, \"runs\": [{\"name\": \"a\"}]}"
expect series_columns "columns must be a non-empty list of impact.csv column names" \
  "{\"base\": \"$base\", \"series\": {\"columns\": [\"D_star[-]\"]}, \"runs\": [{\"name\": \"a\"}]}" run
expect no_runs "\"runs\" must be a non-empty list" "{\"base\": \"$base\", \"runs\": []}"
# "after" (dependencies between runs) and {run:NAME} (another run's folder in an option value)
expect after_unknown "run 'b': \"after\" names 'pakc', not a run of this spec; similar: pack" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"pack\"}, {\"name\": \"b\", \"after\": [\"pakc\"]}]}" run
expect after_self "run 'a': \"after\" lists the run itself" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\", \"after\": [\"a\"]}]}"
expect after_cycle "run 'a': \"after\" makes a cycle: a -> c -> b -> a" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\", \"after\": [\"c\"]}, {\"name\": \"b\", \"after\": [\"a\"]},
    {\"name\": \"c\", \"after\": [\"b\"]}, {\"name\": \"d\"}]}" run
expect after_not_list "run 'b': \"after\" must be a list of run names" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\"}, {\"name\": \"b\", \"after\": \"a\"}]}"
expect ref_not_after "run 'b': option -impact_packed_state refers to {run:a}, which is not in its \"after\" list" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\"}, {\"name\": \"b\", \"options\": {\"-impact_packed_state\": \"{run:a}/packed.h5\"}}]}" run
expect ref_unknown "run 'b': option -impact_packed_state refers to {run:x}, not a run of this spec" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\"}, {\"name\": \"b\", \"after\": [\"a\"], \"options\": {\"-impact_packed_state\": \"{run:x}/p.h5\"}}]}"
expect ref_malformed "run 'b': option -impact_packed_state: malformed placeholder in '{run:a/p.h5' (write {run:NAME})" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\"}, {\"name\": \"b\", \"after\": [\"a\"], \"options\": {\"-impact_packed_state\": \"{run:a/p.h5\"}}]}"
# option values: one value per option, numbers or strings in a list
expect value_list_null "a list holds numbers or strings only" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\", \"options\": {\"-impact_cube_angles\": [null, 1]}}]}"
expect value_white_space "empty or with white space (one option, one value)" \
  "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\", \"options\": {\"-impact_resolution\": \"4 -impact_D0 30e-6\"}}]}"
# "extends": another spec's runs under this spec's base and options
expect extends_missing "\"extends\": spec no-such-spec.json not found (paths are relative to the spec)" \
  "{\"extends\": \"no-such-spec.json\"}"
printf '%s\n' "{\"extends\": \"extends_cycle.json\", \"base\": \"$base\", \"runs\": [{\"name\": \"a\"}]}" > "$work/cycle_parent.json"
expect extends_cycle "\"extends\" makes a cycle: extends_cycle.json -> cycle_parent.json -> extends_cycle.json" \
  "{\"extends\": \"cycle_parent.json\"}"
printf '%s\n' "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\", \"group\": \"U0\"}, {\"name\": \"b\", \"group\": \"mu\"}]}" > "$work/parent.json"
expect extends_group "\"groups\" names 'rho', not a group of parent.json; its groups: U0, mu" \
  "{\"extends\": \"parent.json\", \"groups\": [\"rho\"]}"
expect groups_alone "\"groups\" needs \"extends\"" "{\"base\": \"$base\", \"groups\": [\"U0\"], \"runs\": [{\"name\": \"a\"}]}"
expect extends_duplicate "duplicate run name 'a' (runs 1 and 3)" \
  "{\"extends\": \"parent.json\", \"runs\": [{\"name\": \"a\"}]}"
# an output root that cannot be a folder, a collect from a root that does not exist
printf '%s\n' "{\"base\": \"$base\", \"runs\": [{\"name\": \"a\"}]}" > "$work/root.json"
for sub in "run $src/README.md/out:cannot create the output folder" "collect $work/no-such-root:no such output folder"; do
  cmd=${sub%%:*}; frag=${sub#*:}
  /usr/bin/python3 "$src/scripts/study" ${cmd% *} "$work/root.json" -o "${cmd#* }" --build "$build" > "$work/root.log" 2>&1
  rc=$?
  if [ $rc -ne 2 ] || ! grep -qF -- "$frag" "$work/root.log" || grep -q Traceback "$work/root.log"; then
    echo "FAIL root ${cmd% *}: exit $rc (expected 2), output:"; cat "$work/root.log"; exit 1
  fi
  echo "ok root ${cmd% *}: $(cat "$work/root.log")"
  n=$((n + 1))
done
echo "bad specs: $n rejected as expected"
