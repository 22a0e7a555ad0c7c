#!/usr/bin/env bash
# bowconnect bench as a user meets it: a small sweep writes its records, tables, Planner
# Arena log and plots; a benchmark killed mid-way resumes without re-running finished runs;
# --list / --run execute a job alone (the cluster recipe); bad input exits 2.
set -uo pipefail
bin="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
bad() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
py=/usr/bin/python3

cat >"$tmp/wall.json" <<'JSON'
{"name": "wall", "map": {"dimension": 2, "bounds": {"min": [-6, -6], "max": [6, 6]},
 "obstacles": [{"type": "rect", "min": [-0.5, -6], "max": [0.5, -1.5]}, {"type": "rect", "min": [-0.5, 1.5], "max": [0.5, 6]}]},
 "robot_radius": 0.3, "start": [-4, 0, 0], "goal": [4, 0], "goal_radius": 0.5, "time_limit_s": 5,
 "baseline_time_limit_s": 1}
JSON

# 1. A small sweep: two models, three planners, two seeds, one missing problem file.
"$bin" bench --problem "$tmp/wall.json" "$tmp/missing.json" --planner bowconnect rrt sst --trials 2 \
  --jobs 2 --out "$tmp/b1" 2>"$tmp/err1" || bad "sweep exited $?: $(cat "$tmp/err1")"
grep -q "skipped .*missing.json" "$tmp/err1" || bad "missing problem file not reported as skipped"
n=$(wc -l <"$tmp/b1/runs.jsonl")
[ "$n" -eq 12 ] || bad "expected 12 records (2 models x 3 planners x 2 seeds), got $n"
for f in table.md speedup.md summary.json time.png length.png; do
  [ -s "$tmp/b1/$f" ] || bad "no $f"
done
ls "$tmp/b1/planner-arena/"*.log >/dev/null 2>&1 || bad "no Planner Arena log"
grep -q "| wall (unicycle) | bowconnect |" "$tmp/b1/table.md" || bad "table lacks the unicycle bowconnect row"
grep -q "| wall (bicycle) |" "$tmp/b1/table.md" || bad "table lacks the bicycle rows"
$py - "$tmp/b1/runs.jsonl" <<'PY' || bad "records are incomplete or infeasible"
import json, sys
recs = [json.loads(l) for l in open(sys.argv[1])]
for r in recs:
    for k in ["planner", "environment", "model", "seed", "solved", "time_s", "first_solution_time_s", "length_m",
              "duration_s", "avg_speed", "avg_jerk", "min_clearance_m", "verified_feasible", "stats"]:
        assert k in r, (k, r["id"])
    if r["solved"]:
        assert r["verified_feasible"], r["id"]
    if r["planner"] == "sst" and r["solved"]:
        # SST runs to its (baseline) limit of 1 s and records its first solution earlier.
        assert r["time_limit_s"] == 1 and r["time_s"] >= 1.0 and r["first_solution_time_s"] < r["time_s"], r
solved = sum(r["solved"] for r in recs if r["planner"] in ("bowconnect", "rrt"))
assert solved >= 6, solved
PY

# 2. Kill a benchmark mid-way (SST takes its whole 1 s per run), then resume it.
"$bin" bench --problem "$tmp/wall.json" --model unicycle --planner sst --trials 4 --out "$tmp/b2" 2>/dev/null &
pid=$!
for _ in $(seq 1 200); do
  [ -s "$tmp/b2/runs.jsonl" ] && break
  sleep 0.05
done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
before=$(wc -l <"$tmp/b2/runs.jsonl" 2>/dev/null || echo 0)
[ "$before" -ge 1 ] && [ "$before" -lt 4 ] || bad "the killed bench left $before records (expected 1..3)"
"$bin" bench --problem "$tmp/wall.json" --model unicycle --planner sst --trials 4 --out "$tmp/b2" 2>"$tmp/err2" ||
  bad "resume exited $?"
grep -q "$before already in" "$tmp/err2" || bad "resume did not skip the $before finished runs: $(head -2 "$tmp/err2")"
after=$(wc -l <"$tmp/b2/runs.jsonl")
uniq=$($py -c "import json,sys; print(len({json.loads(l)['id'] for l in open(sys.argv[1])}))" "$tmp/b2/runs.jsonl")
[ "$after" -eq 4 ] && [ "$uniq" -eq 4 ] || bad "after resuming: $after records, $uniq distinct (expected 4 and 4)"

# 3. The cluster recipe: list the jobs, run one alone, rebuild the reports.
"$bin" bench --problem "$tmp/wall.json" --model unicycle --planner rrt --trials 3 --list >"$tmp/jobs.jsonl" ||
  bad "--list exited $?"
[ "$(wc -l <"$tmp/jobs.jsonl")" -eq 3 ] || bad "--list printed $(wc -l <"$tmp/jobs.jsonl") jobs, expected 3"
sed -n 2p "$tmp/jobs.jsonl" | "$bin" bench --run - --out "$tmp/b3" >"$tmp/one.json" 2>/dev/null || bad "--run - exited $?"
grep -q '"seed":2' "$tmp/one.json" || bad "--run did not run the second job"
"$bin" bench --report --out "$tmp/b3" 2>/dev/null && [ -s "$tmp/b3/table.md" ] || bad "--report did not write table.md"

# 4. Bad input: exit 2 with a message.
expect2() {
  local what="$1"; shift
  "$bin" bench "$@" >/dev/null 2>"$tmp/e"; local rc=$?
  [ $rc -eq 2 ] && [ -s "$tmp/e" ] || bad "$what: exit $rc, stderr '$(cat "$tmp/e")'"
}
expect2 "unknown planner" --problem "$tmp/wall.json" --planner astar --out "$tmp/x"
expect2 "no problem" --planner rrt --out "$tmp/x"
expect2 "bad trials" --problem "$tmp/wall.json" --planner rrt --trials 0 --out "$tmp/x"
expect2 "bad jobs" --problem "$tmp/wall.json" --planner rrt --jobs 0 --out "$tmp/x"
expect2 "malformed job" --run '{"id": 3'
expect2 "incomplete job" --run '{"id": "x"}'
expect2 "model that fits nothing" --problem "$tmp/wall.json" --planner rrt --model quadrotor --out "$tmp/x"
# A value a planner refuses fails before any run, not once per run (nor in --list's job lines).
expect2 "refused parameter value" --problem "$tmp/wall.json" --planner bowconnect --param deterministic=1 --out "$tmp/badparam"
grep -q "params.deterministic must be true or false" "$tmp/e" || bad "refused parameter value: stderr '$(cat "$tmp/e")'"
[ ! -e "$tmp/badparam/runs.jsonl" ] || bad "refused parameter value: runs were recorded"
expect2 "refused parameter in --list" --problem "$tmp/wall.json" --planner bowconnect --param windw_s=1 --list

if [ $fails -ne 0 ]; then echo "$fails bench check(s) failed" >&2; exit 1; fi
echo "bench end-to-end: all checks passed"
