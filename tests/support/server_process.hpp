#pragma once
// The real server as a child process on loopback ports chosen by the OS, for API tests; and
// a minimal WebSocket client (RFC 6455 client side: handshake, unmasked server frames) so the
// tests need nothing beyond the sockets API.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bowc::test {

class ServerProcess {
 public:
  // Starts build/server/bowconnect-server with --port 0 --ws-port 0 --maps <maps> plus
  // `args`, and waits for its "listening" line.
  explicit ServerProcess(std::vector<std::string> args = {});
  ~ServerProcess();
  int http_port() const { return http_port_; }
  int ws_port() const { return ws_port_; }
  int pid() const { return pid_; }
  // Sends SIGTERM and waits up to timeout_s; returns the exit status (-1: had to be killed).
  int terminate(double timeout_s = 10.0);

 private:
  int pid_ = -1;
  int http_port_ = 0, ws_port_ = 0;
  int stderr_fd_ = -1;
};

// A problem that plans in milliseconds (a wall with a gap, inline map), as a request body.
std::string wall_problem(const std::string& planner = "bowconnect", double limit = 10.0, int seed = 1,
                         bool deterministic = false);
// A goal in a pocket open only toward the map's edge: every run uses its whole time limit.
nlohmann::json walled_off_problem(double limit, bool deterministic = false);

struct HttpReply {
  int status = 0;
  std::string body;
  std::string content_type;
  std::string retry_after;
  std::string content_encoding;
  nlohmann::json json() const { return nlohmann::json::parse(body); }
};

HttpReply http(int port, const std::string& method, const std::string& path, const std::string& body = "");
// Sends `request` as it is (any bytes, any framing) and parses whatever comes back; status 0
// when the server closed without answering or sent no HTTP reply within timeout_s.
HttpReply raw_http(int port, const std::string& request, double timeout_s = 30.0);
// A TCP connection to 127.0.0.1:port, for tests that hold connections open (-1 on failure).
int connect_to(int port);

// Reads a stream until the server closes it (or timeout_s passes); returns the messages of
// every batch frame, in order, and the close code.
struct StreamRead {
  std::vector<nlohmann::json> frames;    // each {"type": "batch", "first", "messages"}
  std::vector<nlohmann::json> messages;  // all messages, flattened
  int close_code = 0;
  bool upgraded = false;
};
// bytes_per_s > 0: a slow reader, taking at most that many bytes a second.
StreamRead read_stream(int port, const std::string& path, double timeout_s = 30.0, double bytes_per_s = 0.0);
// The same, calling on_message for each message as its frame arrives (before the stream ends).
StreamRead read_stream(int port, const std::string& path, double timeout_s,
                       const std::function<void(const nlohmann::json&)>& on_message);

// A reader that only counts, as cheaply as a client can (a browser parses in its own process,
// usually on another machine): frames and bytes, and whether the run's "done" came.
struct StreamCount {
  std::size_t frames = 0, bytes = 0;
  bool done = false;
  int close_code = 0;
};
// first_frames, when given, is incremented once the first frame arrives (the client is
// attached to the run).
StreamCount count_stream(int port, const std::string& path, double timeout_s, std::atomic<int>* first_frames = nullptr);

}  // namespace bowc::test
