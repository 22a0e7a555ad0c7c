// Past --max-run-watchers streams of one run, a new client is told so and closed with 1013
// (try again later); the clients already watching get the whole run.
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/server_process.hpp"

namespace bowc {
namespace {

using test::http;
using test::read_stream;
using test::ServerProcess;

TEST(StreamClients, PastTheCapANewClientIsToldToTryAgainLater) {
  ServerProcess s({"--max-run-watchers", "2"});
  const auto c = http(s.http_port(), "POST", "/api/runs", test::walled_off_problem(3.0).dump());
  ASSERT_EQ(c.status, 201) << c.body;
  const std::string path = "/runs/" + c.json()["id"].get<std::string>();
  auto a = std::async(std::launch::async, [&] { return read_stream(s.ws_port(), path, 30.0); });
  auto b = std::async(std::launch::async, [&] { return read_stream(s.ws_port(), path, 30.0); });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto third = read_stream(s.ws_port(), path, 10.0);
  ASSERT_TRUE(third.upgraded);
  EXPECT_EQ(third.close_code, 1013);
  ASSERT_EQ(third.messages.size(), 1u);
  EXPECT_EQ(third.messages[0]["code"], "too_many_clients");
  for (auto* f : {&a, &b}) {
    const auto r = f->get();
    EXPECT_EQ(r.close_code, 1000);
    ASSERT_FALSE(r.messages.empty());
    EXPECT_EQ(r.messages.back()["type"], "done");
  }
  // Once they have gone, the run's stream is open to a new client again.
  EXPECT_EQ(read_stream(s.ws_port(), path, 10.0).close_code, 1000);
}

// A client that has read a run's stream to its done event and asks for the run at once finds
// its result there, on a busy machine too (two threads spinning beside the server), whether
// plans run in their own processes or on the server's threads: the done event is published
// only once the result is stored.
TEST(StreamClients, TheRunHoldsItsResultOnceItsStreamSaysDone) {
  // The sanitizer runs fix the isolation (BOWC_ISOLATION=thread: their allocators are not
  // fork-safe) and are slow enough without a second spinning thread.
  const char* fixed = std::getenv("BOWC_ISOLATION");
  std::vector<std::string> isolations = fixed ? std::vector<std::string>{fixed} : std::vector<std::string>{"process", "thread"};
  for (const std::string& isolation : isolations) {
    ServerProcess s({"--isolation", isolation});
    // Two threads spinning beside the server, stopped however the test ends.
    struct Burners {
      std::atomic<bool> spin{true};
      std::vector<std::thread> threads;
      explicit Burners(int n) {
        for (int i = 0; i < n; ++i)
          threads.emplace_back([this] {
            volatile double x = 0;
            while (spin) x = x + 1.0;
          });
      }
      ~Burners() {
        spin = false;
        for (auto& t : threads) t.join();
      }
    } burners(fixed ? 1 : 2);
    int checked = 0;
    for (int k = 0; k < 12; ++k) {
      const auto c = http(s.http_port(), "POST", "/api/runs", nlohmann::json{{"map", "forest"}, {"seed", k + 1}}.dump());
      ASSERT_EQ(c.status, 201) << c.body;
      const std::string id = c.json()["id"];
      // Asked the moment the done message arrives, as the studio does, not once the stream closes.
      nlohmann::json run;
      const auto r = read_stream(s.ws_port(), "/runs/" + id, 60.0, [&](const nlohmann::json& m) {
        if (m["type"] == "done") run = http(s.http_port(), "GET", "/api/runs/" + id).json();
      });
      EXPECT_FALSE(r.messages.empty()) << isolation << " " << k;
      if (r.messages.empty() || r.messages.back()["type"] != "done" || !r.messages.back()["solved"].get<bool>()) continue;
      EXPECT_EQ(run["status"], "done") << isolation << " " << k;
      EXPECT_TRUE(run["trajectory"].is_object()) << isolation << " " << k << ": the stream said solved, the run has no trajectory yet";
      ++checked;
    }
    EXPECT_GE(checked, 10) << isolation;
  }
}

}  // namespace
}  // namespace bowc
