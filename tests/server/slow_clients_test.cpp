// Slow and idle HTTP clients against the real server: connections that trickle their headers
// (slowloris), that say nothing, or that send endless headers must not keep anyone else from
// an answer, and are closed by the documented deadlines and caps (server/http_lobby.hpp).
#include <gtest/gtest.h>

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "support/server_process.hpp"
#include "support/test_paths.hpp"

namespace bowc {
namespace {

using test::ServerProcess;

struct Held {
  std::vector<int> fds;
  ~Held() {
    for (int fd : fds) close(fd);
  }
};

void send_all(int fd, const std::string& s) {
  ASSERT_EQ(send(fd, s.data(), s.size(), MSG_NOSIGNAL), static_cast<ssize_t>(s.size()));
}

// What the server sent on fd within timeout_s (until it closed, or the time ran out).
std::string reply_on(int fd, double timeout_s) {
  std::string got;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_s) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 50) <= 0) continue;
    char buf[4096];
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    got.append(buf, static_cast<std::size_t>(n));
  }
  return got;
}

const std::string kHealth = "GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";

// More slow connections than the server has threads (4 here) must not starve anyone: under
// cpp-httplib's own model each held a thread, and the next request waited for one forever.
TEST(SlowClients, TricklingAndIdleConnectionsDoNotStarveOtherRequests) {
  ServerProcess server({"--http-threads", "4", "--request-timeout", "30", "--idle-timeout", "30"});
  Held held;
  for (int i = 0; i < 100; ++i) {
    const int fd = test::connect_to(server.http_port());
    ASSERT_GE(fd, 0);
    held.fds.push_back(fd);
    if (i % 2) send_all(fd, "GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: 1");  // headers begun, never ended
  }
  for (int round = 0; round < 3; ++round) {
    for (std::size_t i = 1; i < held.fds.size(); i += 2) send_all(held.fds[i], "1");  // still trickling
    for (int k = 0; k < 5; ++k) {
      // Within the test client's own timeout, far under the slow clients' 30 s.
      const auto r = test::raw_http(server.http_port(), kHealth, 10.0);
      ASSERT_EQ(r.status, 200) << r.body;
      const auto conns = r.json()["http_connections"];
      EXPECT_GE(conns["waiting"].get<int>(), 100) << conns.dump();
    }
  }
}

TEST(SlowClients, ARequestThatDoesNotArriveInTimeIsAnswered408AndClosed) {
  ServerProcess server({"--request-timeout", "0.5"});
  const int fd = test::connect_to(server.http_port());
  ASSERT_GE(fd, 0);
  send_all(fd, "GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n");
  const std::string reply = reply_on(fd, 10.0);  // returns when the server closes
  close(fd);
  EXPECT_EQ(reply.compare(0, 12, "HTTP/1.1 408"), 0) << reply;
  EXPECT_NE(reply.find("request_timeout"), std::string::npos) << reply;
  EXPECT_EQ(test::http(server.http_port(), "GET", "/api/health").json()["http_connections"]["timed_out"], 1);
}

TEST(SlowClients, EndlessHeadersAreRefused431WithoutBeingKept) {
  ServerProcess server({"--max-header-bytes", "16384"});
  const int fd = test::connect_to(server.http_port());
  ASSERT_GE(fd, 0);
  std::string head = "GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  // 10 MB offered; the server answers once it has seen more than its cap.
  std::string reply;
  for (int i = 0; i < 1000 && reply.empty(); ++i) {
    std::string chunk;
    for (int k = 0; k < 100; ++k) chunk += "X-Filler-" + std::to_string(i * 100 + k) + ": " + std::string(80, 'x') + "\r\n";
    if (send(fd, chunk.data(), chunk.size(), MSG_NOSIGNAL) <= 0) break;  // closed on us: read what it said
    reply = reply_on(fd, 0.01);
  }
  reply += reply_on(fd, 5.0);
  close(fd);
  EXPECT_EQ(reply.compare(0, 12, "HTTP/1.1 431"), 0) << reply.substr(0, 200);
  EXPECT_EQ(test::http(server.http_port(), "GET", "/api/health").status, 200);
}

TEST(SlowClients, PastTheConnectionCapTheLongestIdleConnectionMakesRoom) {
  ServerProcess server({"--max-connections", "20", "--idle-timeout", "60"});
  Held held;
  for (int i = 0; i < 30; ++i) {
    const int fd = test::connect_to(server.http_port());
    ASSERT_GE(fd, 0);
    held.fds.push_back(fd);
  }
  const auto r = test::raw_http(server.http_port(), kHealth, 10.0);
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_LE(r.json()["http_connections"]["open"].get<int>(), 20);
  // The first connections were the ones closed.
  EXPECT_TRUE(reply_on(held.fds.front(), 2.0).empty());
  char byte;
  EXPECT_EQ(recv(held.fds.front(), &byte, 1, MSG_DONTWAIT), 0) << "the oldest idle connection is still open";
}

TEST(SlowClients, KeepAliveAndPipelinedRequestsAreAnsweredInOrder) {
  ServerProcess server;
  const int fd = test::connect_to(server.http_port());
  ASSERT_GE(fd, 0);
  const std::string one = "GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  const std::string body = R"({"not": "a problem"})";
  const std::string post = "POST /api/plan HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: " +
                           std::to_string(body.size()) + "\r\n\r\n" + body;
  // Three requests in one write, the last split over two.
  send_all(fd, one + post + kHealth.substr(0, 20));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  send_all(fd, kHealth.substr(20));
  const std::string reply = reply_on(fd, 10.0);
  close(fd);
  const auto first = reply.find("HTTP/1.1 200"), second = reply.find("HTTP/1.1 4", first + 1),
             third = reply.find("HTTP/1.1 200", first + 1);
  ASSERT_NE(first, std::string::npos) << reply;
  ASSERT_NE(second, std::string::npos) << reply;
  ASSERT_NE(third, std::string::npos) << reply;
  EXPECT_LT(second, third);
}

// httplib would answer "br" at Brotli's top quality: seconds of a core per studio load.
TEST(SlowClients, ABrowsersAcceptEncodingGetsGzipNotBrotli) {
  ServerProcess server({"--web", test::source_dir().string() + "/web"});
  const std::string get = "GET /vendor/three.module.js HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n"
                          "Accept-Encoding: gzip, deflate, br\r\n\r\n";
  const auto r = test::raw_http(server.http_port(), get, 30.0);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 200);
  EXPECT_EQ(r.content_encoding, "gzip");
  const auto only_br = test::raw_http(server.http_port(), "GET /api/maps HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\nAccept-Encoding: br\r\n\r\n", 30.0);
  ASSERT_EQ(only_br.status, 200);
  EXPECT_EQ(only_br.content_encoding, "");
  EXPECT_NO_THROW(only_br.json());
}

}  // namespace
}  // namespace bowc
