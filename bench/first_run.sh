#!/usr/bin/env bash
# A newcomer's first minutes, measured on a fresh Debian 12 container with only a clone:
#   1. ./scripts/run, timed until the studio answers on the URL it printed, with the longest
#      silence between two of its output lines (is there progress all the way?);
#   2. then the build step of ./scripts/test in the same container, and which of the objects
#      the first command compiled it compiled again (expected: none).
# Needs a running Docker engine and an image IMAGE of plain Debian 12 (default
# debian:bookworm). Usage: bench/first_run.sh [IMAGE]   (from a clone; prints a summary)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
image="${1:-debian:bookworm}"
clone=$(mktemp -d)
trap 'rm -rf "$clone"' EXIT
git clone -q "$here" "$clone/src"
docker run --rm -v "$clone/src:/src" -w /src "$image" bash -c '
  set -euo pipefail
  stamp() { while IFS= read -r l; do printf "%s %s\n" "$(date +%s)" "$l"; done; }
  t0=$(date +%s)
  ./scripts/run > >(stamp > /tmp/run.out) 2> >(stamp > /tmp/run.err) &
  pid=$!
  until grep -q "^[0-9]* studio: " /tmp/run.err 2>/dev/null; do
    kill -0 $pid 2>/dev/null || { echo "scripts/run exited:"; tail -20 /tmp/run.err; exit 1; }
    sleep 1
  done
  url=$(sed -n "s/^[0-9]* studio: \([^ ]*\) .*/\1/p" /tmp/run.err)
  curl -fsS -o /dev/null "$url" && t1=$(date +%s)
  gap=$(sort -n -m /tmp/run.out /tmp/run.err | awk "NR>1 && \$1-p>g {g=\$1-p; at=\$0} {p=\$1} END {print g \" s, before: \" at}")
  echo "first run: $url answered $((t1 - t0)) s after ./scripts/run started"
  echo "longest silence: $gap"
  kill -INT $pid; wait $pid || true
  grep -o "Building CXX object .*" /tmp/run.out | sort > /tmp/first.objects
  t2=$(date +%s)
  ./scripts/install-deps runtime build test > /tmp/test-deps.log 2>&1
  t3=$(date +%s)
  ./scripts/build -DBOWC_REQUIRE_TESTS=ON > /tmp/test-build.out 2>&1
  t4=$(date +%s)
  grep -o "Building CXX object .*" /tmp/test-build.out | sort > /tmp/second.objects
  echo "test part of the packages: $((t3 - t2)) s; build of everything else: $((t4 - t3)) s"
  echo "objects compiled by scripts/run: $(wc -l < /tmp/first.objects); by the test build: $(wc -l < /tmp/second.objects); compiled by both: $(comm -12 /tmp/first.objects /tmp/second.objects | wc -l)"
  comm -12 /tmp/first.objects /tmp/second.objects | head -5
'
