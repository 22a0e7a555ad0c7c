#!/usr/bin/env python3
"""The scaled-out server, measured on this machine (deploy/cluster: Redis, HAProxy, N replicas):

  1. synchronous plans per second on a small map through the balancer with 1, 2 and 4
     replicas, against one server alone (no Redis, no balancer) under the same load;
  2. what Redis costs a request: GET /api/runs/ID and POST .../pause (on a paused run: a command, no planning) answered by the run's own
     replica (no Redis) and by another one (through Redis), p50 and p99, with one server
     alone as the baseline;
  3. one run streamed to 200 WebSocket clients through the balancer, every client checked to
     receive the whole history in order, equal to the owner's.

  bench/cluster_bench.py [--server build/server/bowconnect-server] [--seconds 10]
     [--clients 8] [--watchers 200] [--out results.json]
Needs redis-server and haproxy (scripts/test installs them). Prints a Markdown summary."""
import http.client
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "cluster"))
from ws_client import WsClient, events_of  # noqa: E402

CLUSTER = os.path.join(ROOT, "deploy", "cluster")
PLAN = {"map": "forest"}
SERVER_ARGS = ["--quiet", "--max-runs", "64", "--max-plans", "64", "--max-stream-clients", "256",
               "--max-run-watchers", "256", "--http-threads", "32"]


class Client:
    """One keep-alive HTTP connection."""

    def __init__(self, port):
        self.port = port
        self.conn = http.client.HTTPConnection("127.0.0.1", port, timeout=60)

    def call(self, method, path, body=None):
        data = json.dumps(body) if body is not None else None
        try:
            self.conn.request(method, path, body=data, headers={"Content-Type": "application/json"})
            r = self.conn.getresponse()
        except (http.client.HTTPException, OSError):
            self.conn.close()
            self.conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=60)
            self.conn.request(method, path, body=data, headers={"Content-Type": "application/json"})
            r = self.conn.getresponse()
        return r.status, json.loads(r.read() or b"null")


def percentile(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(p / 100 * (len(xs) - 1))))]


def plans_per_second(port, clients, seconds):
    done, errors = [0] * clients, [0] * clients
    stop = time.monotonic() + seconds

    def work(k):
        c = Client(port)
        while time.monotonic() < stop:
            status, j = c.call("POST", "/api/plan", PLAN)
            if status == 200 and j.get("solved"):
                done[k] += 1
            else:
                errors[k] += 1

    threads = [threading.Thread(target=work, args=(k,)) for k in range(clients)]
    t0 = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return sum(done) / (time.monotonic() - t0), sum(errors)


def latencies(port, method, path, n):
    c = Client(port)
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        status, j = c.call(method, path)
        out.append((time.perf_counter() - t0) * 1e3)
        assert status == 200, (status, j)
    return out


def summary_ms(xs):
    return {"p50_ms": round(percentile(xs, 50), 3), "p99_ms": round(percentile(xs, 99), 3), "n": len(xs)}


class Topology:
    def __init__(self, server, replicas):
        self.folder = tempfile.mkdtemp(prefix="bowc-cluster-bench-")
        subprocess.run([CLUSTER, "up", self.folder, "--replicas", str(replicas), "--server", server, "--"] + SERVER_ARGS,
                       check=True, stdout=subprocess.DEVNULL)
        self.state = json.load(open(os.path.join(self.folder, "cluster.json")))

    def close(self):
        subprocess.run([CLUSTER, "down", self.folder], check=False, stdout=subprocess.DEVNULL)
        shutil.rmtree(self.folder, ignore_errors=True)


class Alone:
    """One server, no Redis, no balancer: the baseline."""

    def __init__(self, server):
        self.proc = subprocess.Popen([server, "--port", "0", "--ws-port", "0", "--maps", os.path.join(ROOT, "maps"),
                                      "--web", os.path.join(ROOT, "web")] + SERVER_ARGS,
                                     stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True)
        line = json.loads(self.proc.stderr.readline())
        self.port = int(line["http"].rsplit(":", 1)[1])
        self.ws = int(line["ws"].rsplit(":", 1)[1])

    def close(self):
        self.proc.terminate()
        self.proc.wait()


def paused_run(port):
    status, j = Client(port).call("POST", "/api/runs", dict(PLAN, paused=True, time_limit_s=60))
    assert status == 201, (status, j)
    return j["id"]


def request_costs(server, n):
    out = {}
    alone = Alone(server)
    try:
        rid = paused_run(alone.port)
        out["alone_get"] = summary_ms(latencies(alone.port, "GET", f"/api/runs/{rid}", n))
        out["alone_pause"] = summary_ms(latencies(alone.port, "POST", f"/api/runs/{rid}/pause", n))
    finally:
        alone.close()
    topo = Topology(server, 2)
    try:
        owner, other = topo.state["replicas"]
        rid = paused_run(owner["http"])
        out["owner_get"] = summary_ms(latencies(owner["http"], "GET", f"/api/runs/{rid}", n))
        out["other_get"] = summary_ms(latencies(other["http"], "GET", f"/api/runs/{rid}", n))
        out["owner_pause"] = summary_ms(latencies(owner["http"], "POST", f"/api/runs/{rid}/pause", n))
        out["other_pause"] = summary_ms(latencies(other["http"], "POST", f"/api/runs/{rid}/pause", n))
    finally:
        topo.close()
    return out


def fan_out(server, watchers):
    topo = Topology(server, 3)
    try:
        r1 = topo.state["replicas"][0]
        # A run with a longer history than a forest plan: the bicycle through a narrow passage.
        status, j = Client(r1["http"]).call("POST", "/api/runs", {"map": "narrow-passage-2", "model": "bicycle",
                                                                  "paused": True, "time_limit_s": 60})
        assert status == 201, (status, j)
        rid = j["id"]
        frames, finished, errors = [None] * watchers, [0.0] * watchers, []
        clients = [WsClient("127.0.0.1", topo.state["ws"], f"/runs/{rid}", timeout=120) for _ in range(watchers)]

        # Raw frames while timing (parsing 200 histories would time this script's JSON), checked after.
        def read(k):
            try:
                frames[k] = clients[k].frames()
                finished[k] = time.monotonic()
            except Exception as e:  # noqa: BLE001 - reported below
                errors.append(repr(e))

        threads = [threading.Thread(target=read, args=(k,)) for k in range(watchers)]
        for t in threads:
            t.start()
        t0 = time.monotonic()
        Client(r1["http"]).call("POST", f"/api/runs/{rid}/resume")
        for t in threads:
            t.join()
        took = sorted(t - t0 for t in finished if t)
        owner = WsClient("127.0.0.1", r1["ws"], f"/runs/{rid}").history()
        whole = 0
        for f in frames:
            try:
                whole += f is not None and events_of(f) == owner
            except AssertionError as e:
                errors.append(str(e))
        megabytes = sum(len(x) for f in frames if f for x in f) / 1e6
        return {"watchers": watchers, "events": len(owner), "whole_and_ordered": whole, "errors": errors[:5],
                "seconds_to_median": round(took[len(took) // 2], 2) if took else None,
                "seconds_to_last": round(took[-1], 2) if took else None, "megabytes": round(megabytes, 1),
                "ends_with": owner[-1]["type"]}
    finally:
        topo.close()


def main(argv):
    opts = {"--server": os.path.join(ROOT, "build", "server", "bowconnect-server"), "--seconds": "10", "--clients": "8",
            "--watchers": "200", "--out": "", "--requests": "2000"}
    while argv:
        flag = argv.pop(0)
        if flag not in opts or not argv:
            print(__doc__, file=sys.stderr)
            return 2
        opts[flag] = argv.pop(0)
    for tool in ("redis-server", "haproxy"):
        if shutil.which(tool) is None:
            print(f"cluster_bench: {tool} is not installed", file=sys.stderr)
            return 2
    server, seconds, clients = os.path.abspath(opts["--server"]), float(opts["--seconds"]), int(opts["--clients"])
    results = {"machine": {"cpus": os.cpu_count(), "load_before": os.getloadavg()}, "clients": clients, "seconds": seconds}
    alone = Alone(server)
    try:
        results["plans_alone"] = plans_per_second(alone.port, clients, seconds)
    finally:
        alone.close()
    results["plans_balanced"] = {}
    for n in (1, 2, 4):
        topo = Topology(server, n)
        try:
            results["plans_balanced"][n] = plans_per_second(topo.state["http"], clients, seconds)
        finally:
            topo.close()
    results["requests"] = request_costs(server, int(opts["--requests"]))
    results["fan_out"] = fan_out(server, int(opts["--watchers"]))
    results["machine"]["load_after"] = os.getloadavg()
    if opts["--out"]:
        json.dump(results, open(opts["--out"], "w"), indent=1)
    base = results["plans_alone"][0]
    print(f"| setup | sync plans/s ({clients} clients, {seconds:.0f} s) | vs one server alone |\n|---|---:|---:|")
    print(f"| one server, no Redis, no balancer | {base:.1f} | 1.00 |")
    for n, (rate, errors) in results["plans_balanced"].items():
        print(f"| HAProxy + {n} replica{'s' if n > 1 else ''} + Redis | {rate:.1f} | {rate / base:.2f} |"
              + (f" ({errors} errors)" if errors else ""))
    r = results["requests"]
    print("\n| request | alone p50 / p99 (ms) | owner replica | other replica (Redis) |\n|---|---:|---:|---:|")
    for kind in ("get", "pause"):
        cells = [f"{r[k]['p50_ms']:.2f} / {r[k]['p99_ms']:.2f}" for k in (f"alone_{kind}", f"owner_{kind}", f"other_{kind}")]
        print(f"| {'GET /api/runs/ID' if kind == 'get' else 'POST /api/runs/ID/pause (paused already)'} | " + " | ".join(cells) + " |")
    f = results["fan_out"]
    print(f"\nfan-out: {f['whole_and_ordered']}/{f['watchers']} clients through the balancer received the whole, "
          f"ordered history ({f['events']} events, {f['megabytes']} MB in all, ending in {f['ends_with']}), the median "
          f"{f['seconds_to_median']} s and the last {f['seconds_to_last']} s after the run was resumed; errors: {f['errors'] or 'none'}")
    print(f"\nload average before {results['machine']['load_before'][0]:.2f}, after {results['machine']['load_after'][0]:.2f}")
    return 0 if f["whole_and_ordered"] == f["watchers"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
