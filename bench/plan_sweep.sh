#!/usr/bin/env bash
# The first session's sweep, kept to reproduce the tables of docs/MEASUREMENTS.md that cite
# it; `bowconnect bench` (isolated runs, resume, baselines, tables) supersedes it. It plans every problem of a problem set with
# each model that fits, for N seeds, checks every trajectory with the independent checker,
# and prints a Markdown table of success, verified count and median planning time (the
# planner's own planning_time_s, without process start-up and map loading).
#
#   bench/plan_sweep.sh PROBLEM_SET.json SEEDS [bowconnect plan flags...]
#   e.g. bench/plan_sweep.sh ../shared/paper-maps/problems.json 10 --planner bowconnect
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="${BOWC_BIN:-${BOWC_BUILD_DIR:-$here/build}/cli/bowconnect}"
verify="$here/../shared/tools/verify_traj.py"
set_file=$(readlink -f "$1"); seeds="$2"; shift 2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# Split the set into one problem file per (problem, model), maps made absolute.
/usr/bin/python3 - "$set_file" "$tmp" <<'PY'
import json, os, sys
src, out = sys.argv[1], sys.argv[2]
base = os.path.dirname(src)
for p in json.load(open(src))["problems"]:
    models = [p["model"]] if "model" in p else p.get("models") or (["unicycle", "bicycle"])
    for m in models:
        q = dict(p, model=m)
        q.pop("models", None)
        if isinstance(q["map"], str): q["map"] = os.path.join(base, q["map"])
        json.dump(q, open(os.path.join(out, f"{p['name']}--{m}.json"), "w"))
PY
echo "| problem | model | solved | verified | median time (s) | max time (s) |"
echo "| --- | --- | --- | --- | --- | --- |"
for f in "$tmp"/*.json; do
  n=$(basename "$f" .json); times=(); solved=0; verified=0
  for s in $(seq 1 "$seeds"); do
    if "$bin" plan "$f" --seed "$s" --out "$tmp/t.out" "$@" 2>/dev/null; then
      solved=$((solved + 1))
      if [ -x "$verify" ] && "$verify" "$f" "$tmp/t.out" >/dev/null 2>&1; then verified=$((verified + 1)); fi
    fi
    times+=("$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["planning_time_s"])' "$tmp/t.out")")
  done
  stats=$(printf '%s\n' "${times[@]}" | sort -g | /usr/bin/python3 -c 'import sys; v=[float(x) for x in sys.stdin]; print("%.3f %.3f" % (v[len(v)//2] if len(v)%2 else (v[len(v)//2-1]+v[len(v)//2])/2, v[-1]))')
  echo "| ${n%%--*} | ${n##*--} | $solved/$seeds | $verified/$solved | ${stats% *} | ${stats#* } |"
done
