// Planner processes (server/planner_process.hpp): a planner that dies, killed from outside as
// the OOM killer or an abort would, fails its own run or plan and nothing else; the child
// holds no descriptor of the server's; and both isolations give the same deterministic plans.
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "support/server_process.hpp"

namespace bowc {
namespace {

using test::http;
using test::ServerProcess;

// The server's children (every thread's), from /proc.
std::vector<int> children_of(int pid) {
  std::vector<int> out;
  const std::string tasks = "/proc/" + std::to_string(pid) + "/task";
  std::error_code ec;
  for (const auto& t : std::filesystem::directory_iterator(tasks, ec)) {
    std::ifstream f(t.path() / "children");
    for (int c; f >> c;) out.push_back(c);
  }
  return out;
}

int wait_for_child(int server_pid) {
  for (int i = 0; i < 200; ++i) {
    const auto c = children_of(server_pid);
    if (!c.empty()) return c.front();
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  return -1;
}

nlohmann::json wait_for_status(int port, const std::string& id, const std::string& status, double timeout_s = 10.0) {
  nlohmann::json st;
  const auto t0 = std::chrono::steady_clock::now();
  do {
    st = http(port, "GET", "/api/runs/" + id).json();
    if (st["status"] == status) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  } while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_s);
  return st;
}

void expect_plans_on(int port) {
  const auto r = http(port, "POST", "/api/plan", test::wall_problem("bowconnect", 10.0, 2));
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_TRUE(r.json()["solved"].get<bool>());
  EXPECT_EQ(http(port, "GET", "/api/health").json()["status"], "ok");
}

TEST(PlannerIsolation, AKilledRunFailsNamingTheSignalAndTheServerPlansOn) {
  ServerProcess s({"--isolation", "process"});
  nlohmann::json j = test::walled_off_problem(30.0);
  j["paused"] = true;
  const auto c = http(s.http_port(), "POST", "/api/runs", j.dump());
  ASSERT_EQ(c.status, 201) << c.body;
  const std::string id = c.json()["id"];
  nlohmann::json st;
  for (int i = 0; i < 200 && (st = http(s.http_port(), "GET", "/api/runs/" + id).json())["planner_pid"].is_null(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_TRUE(st["planner_pid"].is_number()) << st.dump();
  const int pid = st["planner_pid"];
  EXPECT_NE(pid, s.pid());
  // Once its first event (the run's header) is in: a child killed sooner leaves a history of
  // the error and done alone.
  for (int i = 0; i < 200 && http(s.http_port(), "GET", "/api/runs/" + id).json()["events"] == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  // As the OOM killer would (a segfault the sanitizers would catch and report, and exit).
  ASSERT_EQ(kill(pid, SIGKILL), 0);

  st = wait_for_status(s.http_port(), id, "failed");
  EXPECT_EQ(st["status"], "failed");
  EXPECT_NE(st["message"].get<std::string>().find("signal 9"), std::string::npos) << st["message"];
  EXPECT_TRUE(st["planner_pid"].is_null());
  // Its history ends as every run's does: an error, then done.
  const auto stream = test::read_stream(s.ws_port(), "/runs/" + id, 10.0);
  ASSERT_GE(stream.messages.size(), 3u) << nlohmann::json(stream.messages).dump();
  EXPECT_EQ(stream.messages.front()["type"], "run");
  EXPECT_EQ(stream.messages[stream.messages.size() - 2]["type"], "error");
  EXPECT_EQ(stream.messages.back()["type"], "done");
  EXPECT_EQ(stream.messages.back()["status"], "failed");
  EXPECT_EQ(stream.close_code, 1000);
  EXPECT_TRUE(http(s.http_port(), "GET", "/api/runs/" + id + "/tree").json()["workers"].is_array());
  expect_plans_on(s.http_port());
  EXPECT_EQ(http(s.http_port(), "GET", "/api/health").json()["active_runs"], 0);
}

TEST(PlannerIsolation, AKilledSyncPlanAnswers500NamingTheSignalAndTheNextIsAnswered) {
  ServerProcess s({"--isolation", "process"});
  auto answer = std::async(std::launch::async, [&] {
    return http(s.http_port(), "POST", "/api/plan", test::walled_off_problem(30.0).dump());
  });
  const int child = wait_for_child(s.pid());
  ASSERT_GT(child, 0);
  ASSERT_EQ(kill(child, SIGABRT), 0);
  ASSERT_EQ(answer.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  const auto r = answer.get();
  EXPECT_EQ(r.status, 500) << r.body;
  EXPECT_EQ(r.json()["error"]["code"], "planner_failed");
  EXPECT_NE(r.json()["error"]["message"].get<std::string>().find("signal 6"), std::string::npos) << r.body;
  expect_plans_on(s.http_port());
}

// A planner that hangs (here: stopped) is killed once it has had its grace to stop.
TEST(PlannerIsolation, AHungPlannerIsKilledAfterItsCancelGrace) {
  ServerProcess s({"--isolation", "process"});
  const auto c = http(s.http_port(), "POST", "/api/runs", test::walled_off_problem(60.0).dump());
  ASSERT_EQ(c.status, 201) << c.body;
  const std::string id = c.json()["id"];
  const int child = wait_for_child(s.pid());
  ASSERT_GT(child, 0);
  ASSERT_EQ(kill(child, SIGSTOP), 0);
  EXPECT_EQ(http(s.http_port(), "DELETE", "/api/runs/" + id).status, 200);
  const auto st = wait_for_status(s.http_port(), id, "failed", 20.0);
  EXPECT_EQ(st["status"], "failed");
  EXPECT_NE(st["message"].get<std::string>().find("did not stop within 10 s of being cancelled"), std::string::npos)
      << st["message"];
  EXPECT_TRUE(children_of(s.pid()).empty());  // killed and reaped
  expect_plans_on(s.http_port());
}

TEST(PlannerIsolation, APlannerProcessHoldsNoneOfTheServersConnections) {
  ServerProcess s({"--isolation", "process"});
  // Connections of the server's that a child could inherit: an idle keep-alive one and a stream.
  const int idle = test::connect_to(s.http_port());
  ASSERT_GE(idle, 0);
  nlohmann::json j = test::walled_off_problem(30.0);
  j["paused"] = true;
  const auto c = http(s.http_port(), "POST", "/api/runs", j.dump());
  ASSERT_EQ(c.status, 201) << c.body;
  const std::string id = c.json()["id"];
  // Its first event means the child is past closing what it inherited.
  for (int i = 0; i < 200 && http(s.http_port(), "GET", "/api/runs/" + id).json()["events"] == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  const int child = wait_for_child(s.pid());
  ASSERT_GT(child, 0);
  std::set<int> sockets;
  const std::string dir = "/proc/" + std::to_string(child) + "/fd";
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string target = std::filesystem::read_symlink(e.path(), ec).string();
    if (target.rfind("socket:", 0) == 0) sockets.insert(std::stoi(e.path().filename().string()));
  }
  EXPECT_EQ(sockets, (std::set<int>{3}));  // its channel, and no connection of the server's
  close(idle);
  EXPECT_EQ(http(s.http_port(), "DELETE", "/api/runs/" + id).status, 200);
  EXPECT_EQ(wait_for_status(s.http_port(), id, "cancelled")["status"], "cancelled");
}

// The same seed gives the same trajectory in a planner process and on the server's threads.
TEST(PlannerIsolation, DeterministicPlansAreTheSameInEitherIsolation) {
  ServerProcess isolated({"--isolation", "process"});
  ServerProcess threaded({"--isolation", "thread"});
  const std::string body = test::wall_problem("bowconnect", 10.0, 7, true);
  const auto a = http(isolated.http_port(), "POST", "/api/plan", body);
  const auto b = http(threaded.http_port(), "POST", "/api/plan", body);
  ASSERT_EQ(a.status, 200) << a.body;
  ASSERT_EQ(b.status, 200) << b.body;
  EXPECT_TRUE(a.json()["solved"].get<bool>());
  EXPECT_EQ(a.json()["states"], b.json()["states"]);
  EXPECT_EQ(a.json()["controls"], b.json()["controls"]);
  EXPECT_TRUE(children_of(threaded.pid()).empty());
  EXPECT_EQ(http(isolated.http_port(), "GET", "/api/config").json()["isolation"], "process");
  EXPECT_EQ(http(threaded.http_port(), "GET", "/api/config").json()["isolation"], "thread");
  // A run in thread isolation has no planner process.
  const auto run = http(threaded.http_port(), "POST", "/api/runs", body);
  ASSERT_EQ(run.status, 201) << run.body;
  EXPECT_TRUE(run.json()["planner_pid"].is_null());
  EXPECT_EQ(wait_for_status(threaded.http_port(), run.json()["id"], "done")["status"], "done");
}

TEST(PlannerIsolation, TheFlagRefusesWhatItDoesNotKnow) {
  // parse_server_config's message reaches the user with exit status 2.
  const std::string cmd = std::string(BOWC_BINARY_DIR) + "/server/bowconnect-server --isolation fork 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[512] = {};
  const std::size_t n = fread(buf, 1, sizeof buf - 1, p);
  const int status = pclose(p);
  EXPECT_NE(std::string(buf, n).find("--isolation must be process or thread"), std::string::npos) << buf;
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

}  // namespace
}  // namespace bowc
