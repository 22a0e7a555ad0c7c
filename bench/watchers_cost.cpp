// bowc_watchers_cost: what many clients watching one run cost its planner, against a real
// server process. Each problem of maps/ (its default model) is run through POST /api/runs
// with the studio's stream settings over seeds, with no client, with one, and with N (20)
// WebSocket clients reading it whole. Each run starts paused and is resumed once its clients
// are attached; its planning time is the run's own less the time it was paused. The clients only count
// what they receive, at nice 19 (they stand for browsers, which parse in their own process,
// usually on another machine); the server's own cost of sending to each is what is measured.
// Prints, per problem, the median planning time of each and the ratios against one client.
//
// Usage: bowc_watchers_cost [--seeds N (10)] [--clients C (20)] [--deterministic] NAME...
//        (NAME: a map of maps/ with a default problem, e.g. bugtrap forest quad-1)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "median.hpp"
#include "support/server_process.hpp"
#include "support/test_paths.hpp"
#include "thread_priority.hpp"

namespace {

using bowc::bench::median;

struct Outcome {
  double planning_s = NAN;
  bool solved = false;
  int complete = 0;  // clients that received the run's done
  std::size_t bytes = 0;
};

Outcome run_once(const bowc::test::ServerProcess& server, nlohmann::json body, std::uint64_t seed, int clients) {
  body["seed"] = seed;
  body["paused"] = true;  // resumed once every client is attached: all of them watch it all
  const auto c = bowc::test::http(server.http_port(), "POST", "/api/runs", body.dump());
  Outcome out;
  if (c.status != 201 && c.status != 200) {
    std::fprintf(stderr, "POST /api/runs: %d %s\n", c.status, c.body.c_str());
    return out;
  }
  const std::string id = c.json()["id"];
  std::vector<std::future<bowc::test::StreamCount>> readers;
  std::atomic<int> attached{0};
  for (int i = 0; i < clients; ++i)
    readers.push_back(std::async(std::launch::async, [&] {
      // Stand-ins for browsers on other machines: on this one they take only what is spare.
      bowc::server::lower_this_thread(19);
      return bowc::test::count_stream(server.ws_port(), "/runs/" + id, 120, &attached);
    }));
  for (int waited = 0; attached < clients && waited < 10000; ++waited) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  bowc::test::http(server.http_port(), "POST", "/api/runs/" + id + "/resume");
  for (auto& r : readers) {
    const auto s = r.get();
    out.complete += s.done;
    out.bytes += s.bytes;
  }
  for (;;) {
    const nlohmann::json st = bowc::test::http(server.http_port(), "GET", "/api/runs/" + id).json();
    const std::string status = st.value("status", "");
    if (status == "done" || status == "failed" || status == "cancelled") {
      out.planning_s = st.value("planning_time_s", NAN) - st.value("paused_s", 0.0);
      out.solved = st.value("solved", false);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  bowc::test::http(server.http_port(), "DELETE", "/api/runs/" + id);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10, clients = 20;
  bool deterministic = false;
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc) seeds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--clients") && i + 1 < argc) clients = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--deterministic")) deterministic = true;
    else names.push_back(argv[i]);
  }
  if (names.empty() || seeds < 1 || clients < 2) {
    std::fprintf(stderr, "usage: bowc_watchers_cost [--seeds N] [--clients C >= 2] [--deterministic] NAME...\n");
    return 2;
  }
  bowc::test::ServerProcess server({"--max-run-watchers", std::to_string(clients), "--max-stream-clients", std::to_string(clients + 8)});
  std::printf("| problem | no client (ms) | 1 client (ms) | %d clients (ms) | %d / 1 | 1 / none | solved (0 / 1 / %d) | whole runs received | MB to %d clients |\n",
              clients, clients, clients, clients);
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  double log_many = 0.0, worst = 0.0;
  int problems = 0;
  for (const auto& name : names) {
    std::ifstream f(bowc::test::maps_dir() / (name + ".problem.json"));
    if (!f) {
      std::fprintf(stderr, "no default problem for map '%s' in maps/\n", name.c_str());
      return 2;
    }
    nlohmann::json body = nlohmann::json::parse(f);
    body["map"] = name;
    body.erase("name");
    body.erase("baseline_time_limit_s");
    body["params"]["deterministic"] = deterministic;
    std::vector<double> none, one, many;
    int solved[3] = {0, 0, 0}, complete = 0;
    double bytes = 0.0;
    for (int s = 1; s <= seeds; ++s) {
      // The three interleaved, in a rotating order, so that load changes hit all alike.
      for (int k = 0; k < 3; ++k) {
        const int which = (s + k) % 3;
        const Outcome o = run_once(server, body, static_cast<std::uint64_t>(s), which == 0 ? 0 : which == 1 ? 1 : clients);
        (which == 0 ? none : which == 1 ? one : many).push_back(o.planning_s);
        solved[which] += o.solved;
        if (which == 2) {
          complete += o.complete;
          bytes += static_cast<double>(o.bytes);
        }
      }
    }
    const double m0 = median(none), m1 = median(one), mn = median(many);
    log_many += std::log(mn / m1);
    worst = std::max(worst, mn / m1);
    ++problems;
    std::printf("| %s | %.1f | %.1f | %.1f | %.2f | %.2f | %d / %d / %d | %d of %d | %.1f |\n", name.c_str(), m0 * 1e3, m1 * 1e3,
                mn * 1e3, mn / m1, m1 / m0, solved[0], solved[1], solved[2], complete, clients * seeds, bytes / 1e6 / seeds);
    std::fflush(stdout);
  }
  std::printf("\n%d problems, %d seeds each%s: geometric mean %d clients / 1 client %.3f, worst %.2f\n", problems, seeds,
              deterministic ? ", deterministic" : "", clients, std::exp(log_many / std::max(1, problems)), worst);
  return 0;
}
