// bowc_server_load: the planning server under load, against a real server process.
//
//   sync plans per second and p50 / p99 latency on a small map at concurrency 1, 4 and 16;
//   the server's overhead: its latency minus the planning time it reports (the CLI's
//   planning time for the same problem, measured the same way, is the baseline);
//   20 browsers' worth of WebSocket clients on one run: all get the whole history.
//
// Usage: bowc_server_load [SECONDS_PER_LEVEL (5)]. Prints a Markdown report.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <future>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/server_process.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::string problem() { return bowc::test::wall_problem("bowconnect", 10.0, 1, true); }

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  bowc::test::ServerProcess server({"--max-plans", "64", "--http-threads", "64", "--max-runs", "64"});
  const int port = server.http_port();
  const std::string body = problem();
  std::printf("| concurrency | plans/s | p50 latency (ms) | p99 latency (ms) | median planning time (ms) | median overhead (ms) | errors |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int conc : {1, 4, 16}) {
    std::atomic<bool> stop{false};
    std::vector<std::future<std::tuple<std::vector<double>, std::vector<double>, int>>> workers;
    const auto t0 = Clock::now();
    for (int w = 0; w < conc; ++w)
      workers.push_back(std::async(std::launch::async, [&] {
        std::vector<double> lat, plan;
        int errors = 0;
        while (!stop) {
          const auto a = Clock::now();
          const auto r = bowc::test::http(port, "POST", "/api/plan", body);
          const double ms = std::chrono::duration<double, std::milli>(Clock::now() - a).count();
          if (r.status != 200) {
            ++errors;
            continue;
          }
          lat.push_back(ms);
          plan.push_back(1000.0 * nlohmann::json::parse(r.body)["planning_time_s"].get<double>());
        }
        return std::make_tuple(lat, plan, errors);
      }));
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    stop = true;
    std::vector<double> lat, plan, over;
    int errors = 0;
    for (auto& f : workers) {
      auto [l, p, e] = f.get();
      for (std::size_t i = 0; i < l.size(); ++i) over.push_back(l[i] - p[i]);
      lat.insert(lat.end(), l.begin(), l.end());
      plan.insert(plan.end(), p.begin(), p.end());
      errors += e;
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("| %d | %.1f | %.2f | %.2f | %.2f | %.2f | %d |\n", conc, lat.size() / wall, pct(lat, 0.5), pct(lat, 0.99),
                pct(plan, 0.5), pct(over, 0.5), errors);
  }

  // 20 stream clients on one run (windows and GP maps on), all reading it whole.
  const auto c = bowc::test::http(port, "POST", "/api/runs", body);
  const std::string id = nlohmann::json::parse(c.body)["id"];
  const auto t0 = Clock::now();
  std::vector<std::future<bowc::test::StreamRead>> clients;
  for (int i = 0; i < 20; ++i)
    clients.push_back(std::async(std::launch::async, [&] { return bowc::test::read_stream(server.ws_port(), "/runs/" + id, 60); }));
  std::size_t messages = 0, frames = 0, complete = 0;
  for (auto& f : clients) {
    const auto s = f.get();
    messages += s.messages.size();
    frames += s.frames.size();
    complete += (!s.messages.empty() && s.messages.back()["type"] == "done") ? 1 : 0;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("\n20 WebSocket clients on one run: %zu of 20 received the whole run (%zu messages in %zu frames in all), "
              "last one done after %.2f s\n",
              complete, messages, frames, wall);
  return 0;
}
