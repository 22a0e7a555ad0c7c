// bowc_server_soak: the server under mixed load for a while, its memory sampled (issue 19).
//
//   two clients planning synchronously (the inline wall problem with BOWConnect, BOW and RRT,
//   the built-in bugtrap and office maps, a run of SST every tenth plan);
//   one client starting asynchronous runs with windows and GP maps, watching each on a
//   WebSocket, cancelling every third one a moment in, pausing and stepping every fifth;
//   every request checked: 2xx with a solution where one is due, a stream that ends in "done".
// Every 10 s it prints the server's resident memory (GET /api/health); after the load it waits
// for the finished runs to expire (the server runs with --run-ttl 20) and prints it again.
//
// Usage: bowc_server_soak [MINUTES (10)]. Exits 1 if any request failed.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/server_process.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct Tally {
  std::mutex mutex;
  long sync_plans = 0, runs = 0, cancelled = 0, stepped = 0, stream_messages = 0;
  std::vector<std::string> failures;
  void fail(std::string what) {
    std::lock_guard lock(mutex);
    if (failures.size() < 20) std::fprintf(stderr, "soak: %s\n", what.c_str());
    failures.push_back(std::move(what));
  }
};

std::string builtin(const std::string& map, const std::string& planner, int seed) {
  const json bugtrap = {{"map", "bugtrap"}, {"model", "unicycle"}, {"robot_radius", 0.3}, {"start", {10.5, 10, 0}},
                        {"goal", {17.5, 10}}, {"goal_radius", 0.3}};
  const json office = {{"map", "office"}, {"model", "unicycle"}, {"robot_radius", 0.25}, {"start", {3.0, 37.0, -1.570796}},
                       {"goal", {37.0, 3.0}}, {"goal_radius", 0.3}};
  json p = map == "bugtrap" ? bugtrap : office;
  p["planner"] = planner;
  p["seed"] = seed;
  p["time_limit_s"] = 10;
  return p.dump();
}

json health(int port) {
  const auto r = bowc::test::http(port, "GET", "/api/health");
  return r.status == 200 ? r.json() : json{{"rss_bytes", -1}};
}

}  // namespace

int main(int argc, char** argv) {
  const double minutes = argc > 1 ? std::atof(argv[1]) : 10.0;
  if (!(minutes > 0)) {
    std::fprintf(stderr, "usage: bowc_server_soak [MINUTES (10)]\n");
    return 2;
  }
  bowc::test::ServerProcess server({"--run-ttl", "20", "--quiet"});
  const int port = server.http_port(), ws = server.ws_port();
  Tally tally;
  std::atomic<bool> stop{false};

  auto planner_client = [&](int id) {
    const char* planners[] = {"bowconnect", "bow", "rrt"};
    for (int k = 0; !stop; ++k) {
      const int seed = 1000 * id + k;
      std::string body;
      if (k % 10 == 9) body = builtin("bugtrap", "sst", seed);
      else if (k % 4 == 1) body = builtin(k % 8 == 1 ? "bugtrap" : "office", "bowconnect", seed);
      else body = bowc::test::wall_problem(planners[k % 3], 10.0, seed);
      const auto r = bowc::test::http(port, "POST", "/api/plan", body);
      if (r.status != 200 || !r.json().value("solved", false))
        tally.fail("sync plan " + std::to_string(r.status) + ": " + r.body.substr(0, 200));
      std::lock_guard lock(tally.mutex);
      ++tally.sync_plans;
    }
  };

  auto run_client = [&] {
    for (int k = 0; !stop; ++k) {
      json body = json::parse(bowc::test::wall_problem(k % 2 ? "bow" : "bowconnect", 10.0, 5000 + k));
      body["stream"] = {{"windows", true}, {"grid_size", 12}};
      const bool cancel = k % 3 == 2, step = k % 5 == 4;
      if (step) body["paused"] = true;
      const auto c = bowc::test::http(port, "POST", "/api/runs", body.dump());
      if (c.status != 201) {
        tally.fail("run create " + std::to_string(c.status) + ": " + c.body.substr(0, 200));
        continue;
      }
      const std::string id = c.json()["id"];
      std::thread control([&, id] {
        if (step) {
          for (int s = 0; s < 3; ++s) bowc::test::http(port, "POST", "/api/runs/" + id + "/step");
          bowc::test::http(port, "POST", "/api/runs/" + id + "/resume");
        }
        if (cancel) {
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          bowc::test::http(port, "DELETE", "/api/runs/" + id);
        }
      });
      const auto s = bowc::test::read_stream(ws, "/runs/" + id, 60);
      control.join();
      if (s.messages.empty() || s.messages.back()["type"] != "done")
        tally.fail("run " + id + ": the stream did not end in done (close code " + std::to_string(s.close_code) + ")");
      else if (!cancel && !s.messages.back().value("solved", false))
        tally.fail("run " + id + " not solved: " + s.messages.back().dump().substr(0, 200));
      std::lock_guard lock(tally.mutex);
      ++tally.runs;
      tally.cancelled += cancel;
      tally.stepped += step;
      tally.stream_messages += static_cast<long>(s.messages.size());
    }
  };

  const auto t0 = Clock::now();
  auto since = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const long long rss0 = health(port)["rss_bytes"];
  std::printf("| t (s) | RSS (MB) | sync plans | runs | finished runs kept | retained (MB) |\n|---:|---:|---:|---:|---:|---:|\n");
  std::printf("| 0 | %.1f | 0 | 0 | 0 | 0 |\n", rss0 / 1e6);
  std::vector<std::thread> clients;
  clients.emplace_back(planner_client, 1);
  clients.emplace_back(planner_client, 2);
  clients.emplace_back(run_client);
  long long peak = rss0;
  auto sample = [&] {
    const json h = health(port);
    const long long rss = h["rss_bytes"];
    peak = std::max(peak, rss);
    std::lock_guard lock(tally.mutex);
    std::printf("| %.0f | %.1f | %ld | %ld | %d | %.1f |\n", since(), rss / 1e6, tally.sync_plans, tally.runs,
                h.value("finished_runs", 0), h.value("retained_bytes", 0.0) / 1e6);
    std::fflush(stdout);
    return rss;
  };
  while (since() < 60 * minutes) {
    std::this_thread::sleep_for(std::chrono::seconds(10));
    sample();
  }
  stop = true;
  for (auto& c : clients) c.join();
  const double load_end = since();
  // The finished runs expire --run-ttl after they finished; the janitor looks every second.
  while (since() < load_end + 25) std::this_thread::sleep_for(std::chrono::seconds(1));
  const long long rss_after = sample();
  const json h = health(port);
  std::printf("\n%.1f minutes: %ld sync plans, %ld runs (%ld cancelled, %ld stepped, %ld stream messages), %zu failures. "
              "RSS %.1f MB at the start, peak %.1f MB, %.1f MB once the runs expired (%d finished runs kept).\n",
              load_end / 60, tally.sync_plans, tally.runs, tally.cancelled, tally.stepped, tally.stream_messages,
              tally.failures.size(), rss0 / 1e6, peak / 1e6, rss_after / 1e6, h.value("finished_runs", -1));
  return tally.failures.empty() ? 0 : 1;
}
