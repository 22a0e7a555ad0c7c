// Past --max-run-watchers streams of one run, a new client is told so and closed with 1013
// (try again later); the clients already watching get the whole run.
#include <chrono>
#include <future>
#include <thread>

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

}  // namespace
}  // namespace bowc
