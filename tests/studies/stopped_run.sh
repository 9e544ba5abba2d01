#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# A run stopped before its end by its wall-clock budget (-max_wall_time: exit 3, checkpoint and
# partial outputs written) is reported as stopped, shown as partial, and continued by the next
# `study run` until it is done; its impact.csv is then byte-identical to an uninterrupted run's.
# -max_wall_time is not part of the run's identity. usage: stopped_run.sh SOURCE_DIR BUILD_DIR WORK_DIR
source "$(dirname "$0")/common.sh"
cat > "$work/spec.json" <<JSON
{"base": "$src/examples/sand-reference.opts",
 "options": {"-impact_resolution": 6, "-output_interval": 0, "-impact_t_star_end": 0.25},
 "runs": [{"name": "budget", "options": {"-max_wall_time": 1.5}}]}
JSON
cat > "$work/plain.json" <<JSON
{"base": "$src/examples/sand-reference.opts",
 "options": {"-impact_resolution": 6, "-output_interval": 0, "-impact_t_star_end": 0.25},
 "runs": [{"name": "budget"}]}
JSON
study run "$work/spec.json" -o "$work/out" --build "$build" > "$work/run1.log" 2>&1
rc=$?
cat "$work/run1.log"
[ $rc -eq 1 ] || fail "first attempt: runner exit $rc, expected 1 (the run stopped)"
grep -q "budget: stopped before its end with a checkpoint (exit 3)" "$work/run1.log" || fail "no stopped report"
study status "$work/spec.json" -o "$work/out" > "$work/status.log"; cat "$work/status.log"
grep -Eq "^budget +partial" "$work/status.log" || fail "status does not show the stopped run as partial"
done_=0
for attempt in 2 3 4 5 6 7 8; do
  study run "$work/spec.json" -o "$work/out" --build "$build" > "$work/run$attempt.log" 2>&1
  grep -q "budget: continuing from checkpoint" "$work/run$attempt.log" || { cat "$work/run$attempt.log"; fail "attempt $attempt did not continue"; }
  if grep -q "budget: done" "$work/run$attempt.log"; then done_=$attempt; break; fi
done
[ $done_ -gt 0 ] || fail "not done after 8 attempts"
echo "done at attempt $done_"
[ "$(/usr/bin/python3 -c "import json; print(json.load(open('$work/out/budget/summary.json'))['status'])")" = "complete" ] || fail "not complete"
"$build/impactsph" -options_file "$src/examples/sand-reference.opts" -impact_resolution 6 -output_interval 0 -impact_t_star_end 0.25 \
  -run_dir "$work/direct" > "$work/direct.log" 2>&1 || fail "direct run failed"
cmp "$work/out/budget/impact.csv" "$work/direct/impact.csv" || fail "impact.csv differs from the uninterrupted run's"
# the same run without the budget has the same identity: already done, not run again
study run "$work/plain.json" -o "$work/out" --build "$build" > "$work/plain.log" 2>&1 || { cat "$work/plain.log"; fail "plain spec failed"; }
grep -q "budget: done already (same options), skipped" "$work/plain.log" || fail "the run without -max_wall_time was not recognised as done"
# a stop that lands on the final step: the app finished (summary.json final and complete) but the
# launcher exited non-zero, so run.json says interrupted and the final checkpoint is left. The
# run is done: status says so, run skips it (a continuation would have nothing left to run)
/usr/bin/python3 - "$work/out/budget/run.json" <<'PY'
import json, sys
p = sys.argv[1]; st = json.load(open(p)); st["status"] = "interrupted"; st["exit_code"] = 143; json.dump(st, open(p, "w"))
PY
cp "$work/direct/impact.csv" "$work/out/budget/checkpoint.h5"  # any file: the runner only sees that one is there
study status "$work/plain.json" -o "$work/out" > "$work/status2.log"; cat "$work/status2.log"
grep -Eq "^budget +done" "$work/status2.log" || fail "a run whose summary is final and complete is not shown done"
study run "$work/plain.json" -o "$work/out" --build "$build" > "$work/final.log" 2>&1 || { cat "$work/final.log"; fail "run after a stop at the end failed"; }
grep -q "budget: done already (same options), skipped" "$work/final.log" || { cat "$work/final.log"; fail "the run finished at the stop was started again"; }
echo "stopped run passed (done at attempt $done_, impact.csv byte-identical; a stop at the final step counts as done)"
