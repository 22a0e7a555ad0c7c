#!/usr/bin/env bash
# The README's run command as a newcomer uses it: ./scripts/run with --port (and with
# BOWC_PORT) prints the URL the server really listens on, the studio answers there, Ctrl-C
# stops it cleanly, and a build folder that scripts/test built is reused as it is (nothing
# compiled again: both commands configure it with the same flags).
# Usage: run_command_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src="$1" build="$2"
work=$(mktemp -d)
server_pid=""
cleanup() { [ -z "$server_pid" ] || kill -9 "$server_pid" 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$work"/*.err "$work"/*.out; do [ -f "$f" ] && { echo "--- $f" >&2; tail -30 "$f" >&2; }; done; exit 1; }
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }

# start NAME ENV... -- ARGS...: scripts/run in the background; waits for its "studio:" line.
start() {
  local name="$1"; shift
  local envs=()
  while [ "$1" != "--" ]; do envs+=("$1"); shift; done
  shift
  env BOWC_BUILD_DIR="$build" "${envs[@]}" "$src/scripts/run" "$@" >"$work/$name.out" 2>"$work/$name.err" &
  server_pid=$!
  for _ in $(seq 600); do
    grep -q '^studio: ' "$work/$name.err" && return 0
    kill -0 "$server_pid" 2>/dev/null || fail "$name: scripts/run exited before printing its URL"
    sleep 0.2
  done
  fail "$name: no 'studio:' line within 120 s"
}
stop() {
  local name="$1"
  kill -INT "$server_pid"
  local rc=0
  for _ in $(seq 100); do kill -0 "$server_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$server_pid" 2>/dev/null && fail "$name: still running 10 s after Ctrl-C"
  wait "$server_pid" || rc=$?
  server_pid=""
  [ "$rc" = 0 ] || fail "$name: exit code $rc after Ctrl-C (expected 0)"
  for _ in $(seq 50); do grep -q '"event":"shutdown"' "$work/$name.err" && return 0; sleep 0.1; done
  fail "$name: the server's shutdown line was not passed on"
}
expect_studio_at() {
  local name="$1" port="$2" ws="$3"
  local line
  line=$(grep '^studio: ' "$work/$name.err")
  [ "$line" = "studio: http://localhost:$port  (streams: ws://localhost:$ws; stop with Ctrl-C)" ] ||
    fail "$name: printed '$line', expected the URL on port $port (streams $ws)"
  curl -fsS -o "$work/$name.html" "http://localhost:$port/" || fail "$name: nothing at http://localhost:$port/"
  grep -q '<title>' "$work/$name.html" || fail "$name: http://localhost:$port/ is not the studio"
  curl -fsS "http://localhost:$port/api/health" | grep -q '"ok"' || fail "$name: /api/health did not answer ok"
}

p=$(free_port) w=$(free_port)
start flag -- --port "$p" --ws-port "$w"
expect_studio_at flag "$p" "$w"
# The build step's own lines are shown, and it compiled nothing: the folder is the test's own,
# configured with the same flags. (The one file made from the repository's commit,
# build_info.cpp, is compiled again after a commit, rightly: it is not counted.)
grep -q 'compiling bowconnect-server' "$work/flag.err" || fail "flag: the build step said nothing"
if grep -E 'Building (CXX|C) object' "$work/flag.out" | grep -v '/build_info\.cpp\.o$' >/dev/null; then
  fail "flag: scripts/run compiled again what the suite's build had compiled: $(grep -E 'Building' "$work/flag.out" | head -3)"
fi
stop flag

p=$(free_port) w=$(free_port)
start env BOWC_PORT="$p" BOWC_WS_PORT="$w" --
expect_studio_at env "$p" "$w"
stop env
# A port already taken: a message that says what to do, and a failing exit, not a URL.
p=$(free_port)
python3 -c 'import socket, sys, time
s = socket.socket(); s.bind(("127.0.0.1", int(sys.argv[1]))); s.listen(); time.sleep(60)' "$p" &
holder=$!
for _ in $(seq 50); do (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null && break; sleep 0.1; done
rc=0
BOWC_BUILD_DIR="$build" timeout 120 "$src/scripts/run" --port "$p" --ws-port "$(free_port)" >"$work/taken.out" 2>"$work/taken.err" || rc=$?
kill "$holder" 2>/dev/null || true
[ "$rc" = 1 ] || fail "taken port: exit code $rc (expected 1)"
grep -q "cannot listen on 127.0.0.1:$p (is another server on that port? choose one with --port" "$work/taken.err" ||
  fail "taken port: no message naming --port"
grep -q '^studio: ' "$work/taken.err" && fail "taken port: a URL was printed for a server that is not there"
echo "ok: scripts/run printed and served http://localhost:$p, stopped on Ctrl-C, compiled nothing"
