// bowc_server_load: the planning server under load, against a real server process.
//
//   sync plans per second and p50 / p99 latency on a small map at concurrency 1, 4 and 16;
//   the server's overhead: its latency minus the planning time it reports (the CLI's
//   planning time for the same problem, measured the same way, is the baseline);
//   20 browsers' worth of WebSocket clients on one run: all get the whole history;
//   the latency of GET /api/health alone, and while 200 slow clients hold connections (100
//   trickling their headers a byte a second, 100 idle).
//
// Usage: bowc_server_load [SECONDS_PER_LEVEL (5)]. Prints a Markdown report.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <future>
#include <thread>
#include <vector>

#include <sys/socket.h>
#include <unistd.h>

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

  // /api/health, one request at a time, with and without 200 slow clients holding connections.
  auto health = [&](int n) {
    std::vector<double> ms;
    int errors = 0;
    for (int i = 0; i < n; ++i) {
      const auto a = Clock::now();
      const auto r = bowc::test::http(port, "GET", "/api/health");
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - a).count());
      errors += r.status != 200;
    }
    return std::make_pair(ms, errors);
  };
  std::printf("\n| GET /api/health | p50 (ms) | p99 (ms) | max (ms) | errors |\n|---|---:|---:|---:|---:|\n");
  const auto [quiet, quiet_errors] = health(200);
  std::printf("| alone | %.2f | %.2f | %.2f | %d |\n", pct(quiet, 0.5), pct(quiet, 0.99), pct(quiet, 1.0), quiet_errors);
  std::vector<int> slow;
  for (int i = 0; i < 200; ++i) {
    const int fd = bowc::test::connect_to(port);
    if (fd < 0) continue;
    slow.push_back(fd);
    if (i % 2 == 0) {
      const std::string start = "GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ";
      send(fd, start.data(), start.size(), MSG_NOSIGNAL);
    }
  }
  std::atomic<bool> trickling{true};
  std::thread trickle([&] {
    while (trickling) {
      for (std::size_t i = 0; i < slow.size(); i += 2) send(slow[i], "x", 1, MSG_NOSIGNAL);
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto [busy, busy_errors] = health(200);
  std::printf("| with %zu slow clients | %.2f | %.2f | %.2f | %d |\n", slow.size(), pct(busy, 0.5), pct(busy, 0.99), pct(busy, 1.0),
              busy_errors);
  trickling = false;
  trickle.join();
  for (int fd : slow) close(fd);
  return 0;
}
