// The lobby's sockets, seen from inside the process that serves them.
#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "http_lobby.hpp"

namespace bowc {
namespace {

bool same_address(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_family == b.sin_family && a.sin_port == b.sin_port && a.sin_addr.s_addr == b.sin_addr.s_addr;
}

// The descriptor of this process whose peer is `peer`: the server's end of a connection.
int socket_with_peer(const sockaddr_in& peer) {
  DIR* d = opendir("/proc/self/fd");
  if (!d) return -1;
  int found = -1;
  while (dirent* e = readdir(d)) {
    const int fd = std::atoi(e->d_name);
    sockaddr_in a{};
    socklen_t n = sizeof a;
    if (fd > 2 && getpeername(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0 && same_address(a, peer)) found = fd;
  }
  closedir(d);
  return found;
}

// httplib writes an answer's headers and its body apart; with Nagle's algorithm on, every
// request after a keep-alive connection's first waited 40 ms for the client's delayed ACK.
TEST(HttpLobby, AnswersWithoutNaglesDelay) {
  server::LobbyServer lobby(server::LobbyLimits{});
  lobby.Get("/x", [](const httplib::Request&, httplib::Response& res) { res.set_content("ok", "text/plain"); });
  const int port = lobby.bind_to_any_port("127.0.0.1");
  ASSERT_GT(port, 0);
  std::thread serving([&] { lobby.listen_after_bind(); });

  const int c = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<uint16_t>(port));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(connect(c, reinterpret_cast<sockaddr*>(&to), sizeof to), 0);
  const std::string request = "GET /x HTTP/1.1\r\nHost: x\r\n\r\n";
  ASSERT_EQ(send(c, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  char buf[512];
  ASSERT_GT(recv(c, buf, sizeof buf, 0), 0);  // answered: the lobby has the connection

  sockaddr_in mine{};
  socklen_t n = sizeof mine;
  ASSERT_EQ(getsockname(c, reinterpret_cast<sockaddr*>(&mine), &n), 0);
  const int served = socket_with_peer(mine);
  ASSERT_GE(served, 0);
  int nodelay = 0;
  socklen_t len = sizeof nodelay;
  ASSERT_EQ(getsockopt(served, IPPROTO_TCP, TCP_NODELAY, &nodelay, &len), 0);
  EXPECT_NE(nodelay, 0);

  close(c);
  lobby.shutdown();
  serving.join();
}

}  // namespace
}  // namespace bowc
