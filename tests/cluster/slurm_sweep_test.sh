#!/usr/bin/env bash
# A benchmark sweep on a real scheduler: a private single-node Slurm (deploy/slurm/slurm-up:
# munged, slurmctld and slurmd, started here and stopped by PID) runs the sweep as a job array
# (deploy/slurm/sweep), and its merged records and tables must equal a local `bench --out` of
# the same runs (deterministic planners, so the answers are equal, not only the rows).
# Exits 77 (skipped) only when Slurm or munge is not installed, or this is not root (Slurm
# runs as root here: SlurmUser=root).
# Usage: slurm_sweep_test.sh BOWCONNECT_CLI REPO_ROOT
set -euo pipefail
cli=$(realpath "$1")
root=$(realpath "$2")
for tool in slurmctld slurmd sbatch munged; do
  command -v "$tool" >/dev/null || { echo "SKIPPED: $tool not installed (Debian packages slurm-wlm, munge; scripts/test installs them)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "SKIPPED: the private Slurm of deploy/slurm/slurm-up runs as root"; exit 77; }
work=$(mktemp -d /tmp/bowc-slurm-XXXXXX)
cleanup() {
  "$root/deploy/slurm/slurm-down" "$work/slurm" >/dev/null || echo "slurm_sweep_test: slurm-down left processes" >&2
  rm -rf "$work"
}
trap cleanup EXIT
chmod 755 "$work"  # munged wants every folder above its socket open to all
env_line=$("$root/deploy/slurm/slurm-up" "$work/slurm" 2>"$work/slurm-up.log") || { cat "$work/slurm-up.log"; exit 1; }
eval "$env_line"
args=(--problem "$root/maps/forest.problem.json" "$root/maps/bugtrap.problem.json" "$root/maps/nonconvex.problem.json"
      --model unicycle --planner bowconnect rrt --trials 2 --param deterministic=true)
BOWC_CLI="$cli" "$root/deploy/slurm/sweep" "$work/array" "${args[@]}"
"$cli" bench "${args[@]}" --out "$work/local" > /dev/null
python3 - "$work/array" "$work/local" <<'PY'
import json, sys
array_dir, local_dir = sys.argv[1:]
def runs(d):
    return {r["id"]: r for r in map(json.loads, open(f"{d}/runs.jsonl"))}
a, l = runs(array_dir), runs(local_dir)
assert set(a) == set(l) and len(a) == 12, (sorted(a), sorted(l))
for k in a:
    assert a[k]["solved"] == l[k]["solved"] and a[k]["length_m"] == l[k]["length_m"], (k, a[k], l[k])
    assert a[k]["verified_feasible"] == l[k]["verified_feasible"], k
# The same table: every row's runs, successes and lengths (times are the machine's).
def rows(d):
    out = {}
    for env in json.load(open(f"{d}/summary.json")):
        for p in env["planners"]:
            out[(env["environment"], env["model"], p["planner"])] = (p["runs"], p["solved"], p["verified_feasible"], p["length_m"])
    return out
assert rows(array_dir) == rows(local_dir), (rows(array_dir), rows(local_dir))
table = [line.split("|")[1:3] for line in open(f"{array_dir}/table.md") if line.startswith("| ") and "---" not in line]
assert len(table) == 1 + 6, table  # the header and three environments of two planners
print(f"PASSED: 12 runs as a Slurm job array, merged into the same records and table as a local run")
PY
