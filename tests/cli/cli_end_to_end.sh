#!/usr/bin/env bash
# The bowconnect CLI as a user meets it: check accepts every shipped and paper problem,
# rejects each kind of bad input with exit 2 and a message naming what is wrong, and
# render writes a PNG.
set -uo pipefail
bin=$(realpath "$1"); src=$(realpath "$2")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
ok() { passes=$((passes + 1)); }
bad() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# expect_reject NAME FILE NEEDLE: exit code 2 and NEEDLE on stderr.
expect_reject() {
  local name="$1" file="$2" needle="$3"
  "$bin" check "$file" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  if [ $rc -ne 2 ]; then bad "$name: exit $rc, expected 2"; return; fi
  if ! grep -qF -- "$needle" "$tmp/err"; then bad "$name: stderr lacks '$needle': $(cat "$tmp/err")"; return; fi
  ok
}

for p in "$src"/maps/*.problem.json "$src/maps/problems.json"; do
  if "$bin" check "$p" >"$tmp/out" 2>"$tmp/err" && grep -q '"valid": true' "$tmp/out"; then ok
  else bad "check $(basename "$p"): $(cat "$tmp/err")"; fi
done
paper="$src/../shared/paper-maps"
if [ -f "$paper/problems.json" ]; then
  for m in unicycle bicycle; do
    if "$bin" check "$paper/problems.json" --model $m >"$tmp/out" 2>"$tmp/err"; then ok
    else bad "paper problems with $m: $(cat "$tmp/err")"; fi
  done
else
  echo "skipping paper problems: $paper is absent"
fi

cat >"$tmp/map.json" <<'J'
{"dimension": 2, "bounds": {"min": [0, 0], "max": [10, 10]},
 "obstacles": [{"type": "rect", "min": [4, 4], "max": [6, 6]}]}
J
mk() { # mk NAME START GOAL MODEL MAP
  printf '{"map": %s, "model": "%s", "robot_radius": 0.3, "start": %s, "goal": %s, "goal_radius": 0.3}\n' \
    "${5:-\"map.json\"}" "${4:-unicycle}" "$2" "$3" >"$tmp/$1.json"
}
mk good '[1, 1, 0]' '[9, 9]'
if "$bin" check "$tmp/good.json" >/dev/null 2>&1; then ok; else bad "a valid problem was rejected"; fi
printf '{"map": "map.json", "start": [1, 1,\n' >"$tmp/malformed.json"
expect_reject "malformed JSON" "$tmp/malformed.json" "malformed JSON"
# Nesting a million deep (in a field nobody reads) is refused before anything recursive
# touches it: it used to overflow the stack (exit 139).
python3 -c "import sys; sys.stdout.write('{\"map\": \"map.json\", \"note\": ' + '[' * 1000000 + ']' * 1000000 + '}')" >"$tmp/deep.json"
expect_reject "deep nesting" "$tmp/deep.json" "note[0][0][0][0][0]: JSON nested deeper than 64 levels"
mk nan '[1, 1, NaN]' '[9, 9]'
expect_reject "NaN" "$tmp/nan.json" "start[2] must be a finite number"
mk collide '[5, 5, 0]' '[9, 9]'
expect_reject "start in collision" "$tmp/collide.json" "start is inside an obstacle (clearance"
mk offmap '[1, 1, 0]' '[19, 9]'
expect_reject "goal off the map" "$tmp/offmap.json" "goal is off the map"
mk tank '[1, 1, 0]' '[9, 9]' tank
expect_reject "unknown model" "$tmp/tank.json" "unknown model 'tank': expected unicycle, bicycle, quadrotor, unicycle1_v0, unicycle1_v1, unicycle1_v2, unicycle2_v0, car1_v0 or quad2d_v0"
printf 'image: missing.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' >"$tmp/ros.yaml"
mk noimage '[1, 1, 0]' '[2, 2]' unicycle '"ros.yaml"'
expect_reject "missing image" "$tmp/noimage.json" "missing.png"
expect_reject "missing file" "$tmp/does-not-exist.json" "no such file"
# Named by a bare file name from its own folder: the folder in the message is the working one
# (it was an internal error, exit 3).
cat >"$tmp/nomesh.json" <<'J'
{"map": {"dimension": 3, "bounds": {"min": [0, 0, 0], "max": [10, 10, 5]},
         "obstacles": [{"type": "mesh", "path": "missing.stl"}]},
 "model": "quadrotor", "robot_radius": 0.3, "start": [1, 1, 1, 0], "goal": [8, 8, 2], "goal_radius": 0.5}
J
cd "$tmp"
expect_reject "missing image, bare name" noimage.json "map image 'missing.png' not found (looked in $tmp"
expect_reject "missing mesh, bare name" nomesh.json "mesh file 'missing.stl' not found (looked in $tmp"
cd - >/dev/null

# render: a problem, a bare map, a problem with a trajectory overlay.
cat >"$tmp/traj.json" <<'J'
{"solved": true, "model": "unicycle", "dt": 0.1,
 "states": [[1, 1, 0, 0, 0], [1.5, 1.2, 0, 0.5, 0], [2, 1.5, 0, 1.0, 0]], "controls": [[1, 0], [1, 0]]}
J
for args in "$tmp/good.json" "$tmp/map.json" "$tmp/good.json --trajectory $tmp/traj.json" "$src/maps/quad-1.problem.json"; do
  rm -f "$tmp/out.png"
  # shellcheck disable=SC2086
  if "$bin" render $args --out "$tmp/out.png" 2>"$tmp/err" && [ "$(head -c 4 "$tmp/out.png" | tail -c 3)" = "PNG" ]; then ok
  else bad "render $args: $(cat "$tmp/err")"; fi
done

# plan: exit 0 and a checked trajectory when solved, 1 when not, 2 for bad input.
expect_plan_rc() { # expect_plan_rc NAME RC ARGS...
  local name="$1" want="$2"; shift 2
  "$bin" plan "$@" >"$tmp/plan.out" 2>"$tmp/plan.err"; local rc=$?
  if [ $rc -eq "$want" ]; then ok; else bad "plan $name: exit $rc, expected $want: $(cat "$tmp/plan.err")"; fi
}
expect_plan_rc "solvable" 0 "$tmp/good.json" --seed 3 --out "$tmp/good.traj.json"
verify="$src/../shared/tools/verify_traj.py"
if [ -x "$verify" ] && /usr/bin/python3 -c 'import numpy, yaml, PIL' 2>/dev/null; then
  if "$verify" "$tmp/good.json" "$tmp/good.traj.json" >/dev/null; then ok; else bad "verify_traj.py rejected the CLI's plan"; fi
fi
cat >"$tmp/sealed.json" <<'J'
{"map": {"dimension": 2, "bounds": {"min": [0, 0], "max": [10, 10]},
  "obstacles": [{"type": "rect", "min": [6, 6], "max": [9, 6.4]}, {"type": "rect", "min": [6, 8.6], "max": [9, 9]},
                {"type": "rect", "min": [6, 6], "max": [6.4, 9]}, {"type": "rect", "min": [8.6, 6], "max": [9, 9]}]},
 "model": "unicycle", "robot_radius": 0.3, "start": [1, 1, 0], "goal": [7.5, 7.5], "goal_radius": 0.3}
J
expect_plan_rc "unsolvable" 1 "$tmp/sealed.json" --time-limit 0.5
expect_plan_rc "unknown planner" 2 "$tmp/good.json" --planner nope
expect_plan_rc "zero workers" 2 "$tmp/good.json" --workers 0
expect_plan_rc "a year" 2 "$tmp/good.json" --time-limit 31536000
expect_plan_rc "bad param" 2 "$tmp/good.json" --param window_s=100
# A misspelt parameter is refused with the planner's own names (it used to be ignored).
expect_plan_rc "misspelt param" 2 "$tmp/good.json" --param windw_s=2
if grep -qF "params.windw_s is not a parameter of bowconnect" "$tmp/plan.err" && grep -qF "window_s" "$tmp/plan.err"; then ok
else bad "misspelt param: $(cat "$tmp/plan.err")"; fi
# Another planner's parameter is not a typo: bench sweeps pass one --param to every planner.
expect_plan_rc "another planner's param" 0 "$tmp/good.json" --seed 3 --param sst_pruning_radius=0.2

# problems: random problems that check accepts, the same for the same seed.
if "$bin" problems "$src/maps/forest.problem.json" --random 3 --seed 4 --out "$tmp/random.json" 2>"$tmp/err" &&
   "$bin" problems "$src/maps/forest.problem.json" --random 3 --seed 4 --out "$tmp/random2.json" 2>>"$tmp/err" &&
   cmp -s "$tmp/random.json" "$tmp/random2.json" &&
   "$bin" check "$tmp/random.json" >"$tmp/out" 2>>"$tmp/err" && grep -q '"valid": true' "$tmp/out"; then ok
else bad "problems: $(cat "$tmp/err")"; fi
"$bin" problems "$src/maps/forest.problem.json" --random 0 >/dev/null 2>"$tmp/err"
if [ $? -eq 2 ] && grep -qF -- "--random must be between" "$tmp/err"; then ok; else bad "problems --random 0: $(cat "$tmp/err")"; fi

# Dynobench: plan one of their problems into their format, judge it by both rules, refuse a
# tampered copy and a bad --rules, and bench it (each run judged by their rules).
dyno="$src/../shared/dynobench"
if [ -d "$dyno/envs" ]; then
  park="$dyno/envs/unicycle1_v0/parallelpark_0.yaml"
  if "$bin" plan "$park" --seed 2 --out "$tmp/park.yaml" 2>"$tmp/err" && grep -q '^actions:' "$tmp/park.yaml"; then ok
  else bad "plan a Dynobench problem: $(cat "$tmp/err")"; fi
  for rules in dynobench ours; do
    if "$bin" verify "$park" "$tmp/park.yaml" --rules $rules >"$tmp/out" 2>"$tmp/err" && grep -q '"accepted": true' "$tmp/out"; then ok
    else bad "verify --rules $rules: $(cat "$tmp/out" "$tmp/err")"; fi
  done
  # A state nudged 5 cm off its Euler step (the 11th state's x).
  awk '/^  - \[/ && ++n == 11 { sub(/\[[^,]*/, "[9") } { print }' "$tmp/park.yaml" >"$tmp/nudged.yaml"
  "$bin" verify "$park" "$tmp/nudged.yaml" --rules dynobench >"$tmp/out" 2>"$tmp/err"
  if [ $? -eq 1 ] && grep -q '"accepted": false' "$tmp/out"; then ok; else bad "tampered solution: $(cat "$tmp/out" "$tmp/err")"; fi
  "$bin" verify "$park" "$tmp/park.yaml" --rules theirs >/dev/null 2>"$tmp/err"
  if [ $? -eq 2 ] && grep -qF -- "--rules must be ours or dynobench" "$tmp/err"; then ok; else bad "verify --rules theirs: $(cat "$tmp/err")"; fi
  "$bin" verify "$src/maps/forest.problem.json" "$tmp/park.yaml" --rules dynobench >/dev/null 2>"$tmp/err"
  if [ $? -eq 2 ]; then ok; else bad "dynobench rules on our problem: $(cat "$tmp/err")"; fi
  if "$bin" bench --problem "$park" --planner bowconnect --trials 2 --out "$tmp/dbench" >/dev/null 2>"$tmp/err" &&
     [ "$(grep -c '"dynobench_rules_ok":true' "$tmp/dbench/runs.jsonl")" = 2 ]; then ok
  else bad "bench a Dynobench problem: $(cat "$tmp/err")"; fi
  # render draws their problem and our trajectory (a model with no speed in its state once crashed it)
  "$bin" plan "$park" --seed 2 --out "$tmp/park.json" 2>/dev/null
  if "$bin" render "$park" --trajectory "$tmp/park.json" --out "$tmp/park.png" >/dev/null 2>"$tmp/err" && [ -s "$tmp/park.png" ]; then ok
  else bad "render a Dynobench problem: $(cat "$tmp/err")"; fi
  printf 'image: room.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n' >"$tmp/room.yaml"  # a ROS map's YAML, given to plan
  "$bin" plan "$tmp/room.yaml" >/dev/null 2>"$tmp/err"; rc=$?
  if [ $rc -eq 2 ] && grep -qF "is YAML but not a Dynobench problem" "$tmp/err"; then ok
  else bad "plan a ROS map: $(cat "$tmp/err")"; fi
  # the planar quadrotor steps at 0.01 s: its answer says so, and both rules accept it
  column="$dyno/envs/quad2d_v0/quad_obs_column.yaml"
  if "$bin" plan "$column" --seed 1 --out "$tmp/column.yaml" >/dev/null 2>"$tmp/err" &&
     "$bin" plan "$column" --seed 1 --out "$tmp/column.json" 2>/dev/null && grep -q '"dt": 0.01' "$tmp/column.json" &&
     "$bin" verify "$column" "$tmp/column.yaml" --rules dynobench >/dev/null 2>>"$tmp/err" &&
     "$bin" verify "$column" "$tmp/column.yaml" >/dev/null 2>>"$tmp/err"; then ok
  else bad "plan and verify quad2d: $(cat "$tmp/err")"; fi
else
  echo "skipping Dynobench: $dyno is absent"
fi

echo "$passes passed, $fails failed"
[ $fails -eq 0 ]
