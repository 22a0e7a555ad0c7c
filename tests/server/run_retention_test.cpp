// Finished runs are kept for --run-ttl after they finish, however often they are fetched, and
// past --max-finished-runs or --max-retained-bytes the oldest go first; /api/health counts
// what is kept.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "support/server_process.hpp"

namespace bowc {
namespace {

using test::http;
using test::ServerProcess;

// Solves in milliseconds; windows on so that its history has some weight.
std::string quick_run(int seed) {
  return nlohmann::json({{"map", "bugtrap"}, {"model", "unicycle"}, {"robot_radius", 0.3}, {"start", {2.0, 2.0, 0.0}},
                         {"goal", {6.0, 2.0}}, {"goal_radius", 0.5}, {"time_limit_s", 5.0}, {"seed", seed},
                         {"stream", {{"windows", true}, {"grid_size", 32}, {"windows_per_s", 1000}}}})
      .dump();
}

std::string start_and_finish(int port, int seed) {
  const auto c = http(port, "POST", "/api/runs", quick_run(seed));
  EXPECT_EQ(c.status, 201) << c.body;
  const std::string id = c.json().value("id", "");
  for (int i = 0; i < 500; ++i) {
    const auto st = http(port, "GET", "/api/runs/" + id).json();
    if (st["status"] != "running" && st["status"] != "queued") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return id;
}

int status_of(int port, const std::string& id) { return http(port, "GET", "/api/runs/" + id).status; }

TEST(RunRetention, AFinishedRunExpiresAfterItFinishedHoweverOftenItIsFetched) {
  ServerProcess s({"--run-ttl", "2"});
  const std::string id = start_and_finish(s.http_port(), 1);
  const auto finished = std::chrono::steady_clock::now();
  int last = 200;
  while (std::chrono::steady_clock::now() - finished < std::chrono::seconds(4)) {
    last = status_of(s.http_port(), id);  // each fetch used to restart the clock
    if (last == 404) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(last, 404);
  EXPECT_GE(std::chrono::steady_clock::now() - finished, std::chrono::milliseconds(1900));
  EXPECT_EQ(http(s.http_port(), "GET", "/api/health").json()["finished_runs"], 0);
}

TEST(RunRetention, PastTheCountCapTheOldestFinishedRunsGoFirst) {
  ServerProcess s({"--max-finished-runs", "2"});
  std::vector<std::string> ids;
  for (int seed = 1; seed <= 4; ++seed) ids.push_back(start_and_finish(s.http_port(), seed));
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // the janitor's turn
  EXPECT_EQ(status_of(s.http_port(), ids[0]), 404);
  EXPECT_EQ(status_of(s.http_port(), ids[1]), 404);
  EXPECT_EQ(status_of(s.http_port(), ids[2]), 200);
  EXPECT_EQ(status_of(s.http_port(), ids[3]), 200);
  EXPECT_EQ(http(s.http_port(), "GET", "/api/health").json()["finished_runs"], 2);
}

TEST(RunRetention, PastTheByteCapOnlyTheNewestFinishedRunIsKept) {
  ServerProcess s({"--max-retained-bytes", "1048576"});
  std::vector<std::string> ids;
  // GP maps of 32 x 32 make each run 0.05-1 MB (measured): runs are started until the cap
  // drops one (at most 40, over 1 MiB however small each is), however fast the machine.
  for (int seed = 1; seed <= 40; ++seed) {
    ids.push_back(start_and_finish(s.http_port(), seed));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the janitor's turn
    if (http(s.http_port(), "GET", "/api/health").json()["finished_runs"].get<std::size_t>() < ids.size()) break;
  }
  ASSERT_LT(ids.size(), 40u) << "40 runs never went past 1 MiB";
  EXPECT_EQ(status_of(s.http_port(), ids[0]), 404);
  const auto health = http(s.http_port(), "GET", "/api/health").json();
  ASSERT_GE(health["finished_runs"].get<int>(), 1);
  // Whatever else was dropped, what is kept fits the cap unless it is the newest run alone.
  if (health["finished_runs"].get<int>() > 1) {
    EXPECT_LE(health["retained_bytes"].get<std::size_t>(), 1048576u);
  }
  EXPECT_EQ(status_of(s.http_port(), ids.back()), 200);
  EXPECT_GT(health["rss_bytes"].get<long long>(), 0);
}

}  // namespace
}  // namespace bowc
