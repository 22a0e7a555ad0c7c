#!/usr/bin/env python3
"""The server scaled out, for real on loopback: Redis, HAProxy and three replicas
(deploy/cluster), then

  1. a run created on one replica is polled, paused, stepped, resumed, its tree fetched and
     cancelled through the others, and its stream replayed whole and in order from every
     replica and through the balancer;
  2. a replica killed with SIGKILL mid-run leaves its run failed, with a status that says so,
     within a bounded time, while the others go on serving;
  3. Redis restarting fails requests that need it with 503 and Retry-After, plans need no
     Redis, and the service recovers by itself once Redis is back;

the faults ROUNDS times in a row (default 10). Everything started is stopped by PID. Exits 77
(skipped) only when redis-server or haproxy is not installed.

  cluster_test.py SERVER_BINARY [--rounds N]"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from ws_client import WsClient  # noqa: E402

CLUSTER = os.path.join(ROOT, "deploy", "cluster")
LEASE_S, REAP_EVERY_S = 3.0, 1.0  # run_cluster.hpp's kLeaseMs and kReapEveryMs
FAIL_WITHIN_S = LEASE_S + 2 * REAP_EVERY_S + 1.0  # the bound the test holds a lost run to


def request(port, method, path, body=None, timeout=20):
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=data, method=method)
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, json.loads(r.read() or b"null"), r.headers  # names in any case (HAProxy lowers them)
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read() or b"null"), e.headers


def ok(port, method, path, body=None, expect=200):
    status, j, _ = request(port, method, path, body)
    assert status == expect, f"{method} {path} on :{port}: {status} {j}"
    return j


def history(port, run_id):
    return WsClient("127.0.0.1", port, f"/runs/{run_id}").history()


def wait_until(what, check, timeout_s):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = check()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError(f"{what}: not within {timeout_s} s")


# A problem that takes a while: paused runs are stepped, so their length is ours to choose.
RUN = {"map": "forest", "paused": True, "time_limit_s": 30}


class Cluster:
    def __init__(self, server, folder, replicas=3, run_ttl_s=120):
        self.folder = folder
        subprocess.run([CLUSTER, "up", folder, "--replicas", str(replicas), "--server", server, "--",
                        "--quiet", "--max-run-watchers", "64", "--run-ttl", str(run_ttl_s)], check=True)
        self.reload()

    def reload(self):
        self.state = json.load(open(os.path.join(self.folder, "cluster.json")))
        self.lb, self.lb_ws = self.state["http"], self.state["ws"]
        self.replicas = self.state["replicas"]

    def save(self):
        with open(os.path.join(self.folder, "cluster.json"), "w") as f:
            json.dump(self.state, f, indent=1)

    def down(self):
        subprocess.run([CLUSTER, "down", self.folder], check=False)

    def kill_replica(self, r):
        argv = open(f"/proc/{r['pid']}/cmdline").read().split("\0")[:-1]
        os.kill(r["pid"], signal.SIGKILL)
        return argv

    def restart_replica(self, r, argv):
        log = open(os.path.join(self.folder, f"{r['id']}.log"), "ab")
        proc = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        r["pid"] = proc.pid
        self.save()
        wait_until(f"replica {r['id']} back", lambda: self.healthy(r["http"]), 30)

    def healthy(self, port):
        try:
            return request(port, "GET", "/api/health", timeout=2)[0] == 200
        except OSError:
            return False

    def kill_redis(self):
        argv = open(f"/proc/{self.state['redis_pid']}/cmdline").read().split("\0")[:-1]
        os.kill(self.state["redis_pid"], signal.SIGKILL)
        return argv

    def restart_redis(self):
        port = self.state["redis"]
        log = open(os.path.join(self.folder, "redis.log"), "ab")
        proc = subprocess.Popen(["redis-server", "--port", str(port), "--bind", "127.0.0.1", "--save", "",
                                 "--appendonly", "no", "--dir", self.folder],
                                stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        self.state["redis_pid"] = proc.pid
        self.save()


def cross_replica(c):
    a, b, d = c.replicas
    run = ok(a["http"], "POST", "/api/runs", RUN, 201)
    rid = run["id"]
    assert run["replica"] == "r1", run
    for r in (b, d):  # found at once everywhere: the record is written before the answer
        j = ok(r["http"], "GET", f"/api/runs/{rid}")
        assert j["status"] == "paused" and j["replica"] == "r1", j
    for _ in range(3):
        j = ok(b["http"], "POST", f"/api/runs/{rid}/step")
        assert j["status"] == "paused", j
    # Steps sent before the planner reaches its first window make one step; it comes soon after.
    tree = wait_until("a stepped run's tree", lambda: (lambda t: t if any(t["workers"]) else None)(
        ok(d["http"], "GET", f"/api/runs/{rid}/tree")), 10)
    assert tree["id"] == rid and tree["status"] == "paused", tree
    status, j, headers = request(d["http"], "POST", f"/api/runs/{rid}/nonsense")
    assert status == 404, (status, j)
    assert ok(d["http"], "POST", f"/api/runs/{rid}/resume")["status"] in ("running", "done"), "resume"
    j = ok(b["http"], "POST", f"/api/runs/{rid}/pause")
    # a run as fast as this one may have finished before the pause reached it, or (paused in
    # the middle of its last window, which it completes) before the cancel does
    assert j["status"] in ("paused", "done"), j
    if j["status"] == "paused":
        j = ok(d["http"], "POST", f"/api/runs/{rid}/cancel")
        assert j["status"] in ("cancelled", "paused", "running", "done"), ("cancel", j)
    final = wait_until("run finished", lambda: (lambda j: j if j["status"] in ("done", "cancelled") else None)(
        ok(b["http"], "GET", f"/api/runs/{rid}")), 30)
    status, j, _ = request(d["http"], "POST", f"/api/runs/{rid}/step")
    assert status == 409 and j["error"]["code"] == "finished", (status, j)
    # The same whole history from the owner, from the others and through the balancer.
    owner = history(a["ws"], rid)
    assert owner[0]["type"] == "run" and owner[-1]["type"] == "done", [e["type"] for e in owner]
    assert owner[-1]["status"] == final["status"], (owner[-1], final)
    for port in (b["ws"], d["ws"], c.lb_ws, c.lb_ws):
        assert history(port, rid) == owner, f"history through :{port} differs from the owner's"
    # Any replica answers through the balancer (round robin: three requests, three replicas).
    seen = {ok(c.lb, "GET", f"/api/runs/{rid}")["id"] for _ in range(3)}
    replicas = {ok(c.lb, "GET", "/api/health")["cluster"]["replica"] for _ in range(3)}
    assert seen == {rid} and replicas == {"r1", "r2", "r3"}, (seen, replicas)
    cfg = ok(c.lb, "GET", "/api/config")
    assert cfg["ws_url"] == f"ws://127.0.0.1:{c.lb_ws}", cfg
    status, j, _ = request(b["http"], "GET", "/api/runs/0123456789abcdef")
    assert status == 404 and j["error"]["code"] == "unknown_run", (status, j)
    print(f"cross-replica: run {rid} ({final['status']}, {len(owner)} events) through every replica and the balancer")


def replica_killed(c, round_):
    victim = c.replicas[round_ % 3]
    others = [r for r in c.replicas if r is not victim]
    run = ok(victim["http"], "POST", "/api/runs", RUN, 201)
    rid = run["id"]
    ok(others[0]["http"], "POST", f"/api/runs/{rid}/step")
    # Mid-run: its first events have reached Redis (what an owner never published dies with it).
    wait_until("the run's first events published", lambda: ok(others[1]["http"], "GET", f"/api/runs/{rid}")["events"] >= 2, 10)
    argv = c.kill_replica(victim)
    killed = time.monotonic()
    failed = wait_until("the lost replica's run failed", lambda: (lambda j: j if j["status"] == "failed" else None)(
        ok(others[1]["http"], "GET", f"/api/runs/{rid}")), FAIL_WITHIN_S)
    took = time.monotonic() - killed
    assert victim["id"] in failed["message"] and "stopped" in failed["message"], failed
    events = history(others[0]["ws"], rid)
    assert events[0]["type"] == "run" and events[-1]["type"] == "done" and events[-1]["status"] == "failed", events[-2:]
    assert events[-2]["type"] == "error", events[-2:]
    status, j, _ = request(others[1]["http"], "POST", f"/api/runs/{rid}/resume")
    assert status == 409, (status, j)
    status, j, _ = request(others[0]["http"], "GET", f"/api/runs/{rid}/tree")
    assert status == 409 and j["error"]["code"] == "tree_gone", (status, j)
    # The others go on: plans and new runs through the balancer, which has dropped the victim.
    for _ in range(4):
        assert ok(c.lb, "POST", "/api/plan", {"map": "forest"})["solved"]
    fresh = ok(c.lb, "POST", "/api/runs", {"map": "forest"}, 201)
    assert fresh["replica"] != victim["id"], fresh
    wait_until("a new run finishes", lambda: ok(others[0]["http"], "GET", f"/api/runs/{fresh['id']}")["status"] == "done", 30)
    c.restart_replica(victim, argv)
    return took


def redis_restarted(c):
    a, b, d = c.replicas
    before = ok(a["http"], "POST", "/api/runs", RUN, 201)["id"]
    c.kill_redis()
    time.sleep(0.2)
    status, j, headers = request(b["http"], "GET", f"/api/runs/{before}")
    assert status == 503 and j["error"]["code"] == "store_unavailable" and headers.get("Retry-After"), (status, j, headers)
    status, j, headers = request(c.lb, "POST", "/api/runs", {"map": "forest"})
    assert status == 503 and headers.get("Retry-After"), (status, j)
    assert ok(c.lb, "POST", "/api/plan", {"map": "forest"})["solved"], "a plan needs no Redis"
    assert ok(a["http"], "GET", f"/api/runs/{before}")["status"] == "paused", "the owner still answers for its run"
    health = ok(b["http"], "GET", "/api/health")
    assert health["cluster"]["redis"] == "unreachable", health
    down_for = time.monotonic()
    c.restart_redis()
    # Back by itself: the owner republishes its run, and new runs work through the balancer.
    j = wait_until("the run visible again from another replica",
                   lambda: (lambda s: s[1] if s[0] == 200 else None)(request(d["http"], "GET", f"/api/runs/{before}")), 10)
    back = time.monotonic() - down_for
    assert j["status"] == "paused", j
    ok(b["http"], "POST", f"/api/runs/{before}/resume")
    wait_until("the republished run finishes", lambda: ok(d["http"], "GET", f"/api/runs/{before}")["status"] == "done", 30)
    events = history(b["ws"], before)
    assert events[0]["type"] == "run" and events[-1]["type"] == "done", [e["type"] for e in events]
    run = ok(c.lb, "POST", "/api/runs", {"map": "forest"}, 201)
    wait_until("a run after the restart finishes", lambda: ok(c.lb, "GET", f"/api/runs/{run['id']}")["status"] == "done", 30)
    return back


def watched_elsewhere(server):
    """A paused run nobody touches for --run-ttl is cancelled by its owner; polled or
    streamed through another replica, it is touched as on its own."""
    folder = tempfile.mkdtemp(prefix="bowc-cluster-ttl-")
    c = Cluster(server, folder, replicas=2, run_ttl_s=4)
    try:
        a, b = c.replicas
        polled = ok(a["http"], "POST", "/api/runs", RUN, 201)["id"]
        watched = ok(a["http"], "POST", "/api/runs", RUN, 201)["id"]
        forgotten = ok(a["http"], "POST", "/api/runs", RUN, 201)["id"]
        start = time.monotonic()
        looked = -10.0
        while time.monotonic() - start < 6:
            assert ok(b["http"], "GET", f"/api/runs/{polled}")["status"] == "paused", "cancelled while polled"
            # Opening a stream is a look, as on the owner: one every 2 s.
            if time.monotonic() - looked > 2:
                looked = time.monotonic()
                WsClient("127.0.0.1", b["ws"], f"/runs/{watched}").message()
            time.sleep(0.5)
        # Read on the owner last (a read there is a look too). Cancelled after 4 s, the run is
        # dropped 4 s after that; on a slow machine it may be gone already, never still paused.
        status, j, _ = request(a["http"], "GET", f"/api/runs/{forgotten}")
        assert status == 404 or j["status"] == "cancelled", ("an untouched paused run stayed", status, j)
        assert ok(a["http"], "GET", f"/api/runs/{polled}")["status"] == "paused", "the polled run was cancelled"
        assert ok(a["http"], "GET", f"/api/runs/{watched}")["status"] == "paused", "the watched run was cancelled"
        print("paused runs polled or watched through another replica stay paused past --run-ttl; an untouched one is cancelled")
    finally:
        c.down()
        reports = sanitizer_reports(folder)
        shutil.rmtree(folder, ignore_errors=True)
        assert not reports, reports


def main(argv):
    if len(argv) < 1:
        print(__doc__, file=sys.stderr)
        return 2
    server = os.path.abspath(argv[0])
    rounds = int(argv[argv.index("--rounds") + 1]) if "--rounds" in argv else int(os.environ.get("BOWC_CLUSTER_ROUNDS", "10"))
    missing = [t for t in ("redis-server", "haproxy") if shutil.which(t) is None]
    if missing:
        print(f"SKIPPED: {' and '.join(missing)} not installed (Debian packages redis-server, haproxy; scripts/test installs them)")
        return 77
    folder = tempfile.mkdtemp(prefix="bowc-cluster-")
    c = Cluster(server, folder)
    try:
        cross_replica(c)
        watched_elsewhere(server)
        kill_times, back_times = [], []
        for i in range(rounds):
            kill_times.append(replica_killed(c, i))
            back_times.append(redis_restarted(c))
            print(f"round {i + 1}/{rounds}: killed replica's run failed after {kill_times[-1]:.1f} s, "
                  f"Redis back after {back_times[-1]:.1f} s", flush=True)
        print(f"PASSED: {rounds} rounds; a killed replica's run failed within {max(kill_times):.1f} s "
              f"(bound {FAIL_WITHIN_S:.0f} s), service back {max(back_times):.1f} s after Redis restarted")
        return 0
    finally:
        c.down()
        reports = sanitizer_reports(folder)
        shutil.rmtree(folder, ignore_errors=True)
        if reports:
            print("FAILED: sanitizer reports in the replicas' logs:\n" + "\n".join(reports))
            return 1


SANITIZER_MARKS = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:", "WARNING: ThreadSanitizer")


def sanitizer_reports(folder):
    """What a sanitized replica reported: its process is not ours to see exit, its log is."""
    found = []
    for name in sorted(os.listdir(folder)):
        if name.startswith("r") and name.endswith(".log"):
            for line in open(os.path.join(folder, name), errors="replace"):
                if any(m in line for m in SANITIZER_MARKS):
                    found.append(f"{name}: {line.rstrip()}")
    return found


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
