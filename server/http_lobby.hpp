#pragma once
// The HTTP server's front door. cpp-httplib 0.11 gives each connection a pool thread for as
// long as it stays open, so a handful of clients that trickle their headers (slowloris) or
// keep idle connections open hold every thread, and nobody else is answered. Here a
// connection waits in a lobby (one epoll thread, a buffer per connection) until its request
// has arrived whole (its headers, and a Content-Length body), and only then takes a thread,
// which answers it from the buffer and hands the connection back. A request must arrive
// within request_timeout_s of its first byte (else 408) and its headers within
// max_header_bytes (else 431); an idle keep-alive connection is closed after idle_timeout_s;
// past max_connections the longest-idle connection makes room, or the new one gets a 503.
// Responses are never Brotli-compressed (httplib's quality 11 cost seconds per studio load);
// gzip is offered instead.
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

namespace bowc::server {

struct ApiError;

struct LobbyLimits {
  std::size_t max_connections = 1024;
  std::size_t max_header_bytes = 64 * 1024;
  std::size_t max_body_bytes = 8 * 1024 * 1024;     // a Content-Length body up to this waits in the lobby
  std::size_t max_buffered_bytes = 256 * 1024 * 1024;  // over all connections; past it a request takes a thread once its headers are in
  double request_timeout_s = 10.0;  // from a request's first byte to its last
  double idle_timeout_s = 5.0;      // a keep-alive connection with no request under way
  double io_timeout_s = 5.0;        // one read or write of a thread that reads on (a chunked body) or writes
  int threads = 16;                 // requests answered at once
  int keep_alive_max = 100;         // requests per connection
};

class LobbyServer final : public httplib::Server {
 public:
  explicit LobbyServer(LobbyLimits limits);
  ~LobbyServer() override;
  LobbyServer(const LobbyServer&) = delete;
  LobbyServer& operator=(const LobbyServer&) = delete;

  // stop() (no new connections), then closes the waiting ones and joins the threads once the
  // requests under way are answered.
  void shutdown();

  struct Stats {
    std::size_t connections = 0;  // open
    std::size_t waiting = 0;      // in the lobby (idle or with a request arriving)
    long timed_out = 0, refused = 0;  // 408s, and 503s for want of a connection slot
  };
  Stats stats() const;

 private:
  using Clock = std::chrono::steady_clock;
  enum class State { Waiting, Queued, Serving };
  struct Connection {
    int fd = -1;
    State state = State::Waiting;
    std::string buf;          // received, from `at` on not yet consumed by a request
    std::size_t at = 0;
    std::size_t scanned = 0;  // of buf past `at`, searched for the headers' end without finding it
    Clock::time_point since;  // the pending request's first byte, or the start of the idle spell
    int served = 0;
  };
  class ConnectionStream;
  enum class Arrival { Incomplete, Complete, HeadersTooLarge };

  bool process_and_close_socket(socket_t sock) override;  // httplib's accept loop hands us each socket
  void lobby_loop();
  void pool_loop();
  void serve(Connection* c);
  Arrival arrival(Connection& c) const;  // under mutex_
  bool read_available(Connection& c);    // under mutex_; false when the peer closed or failed
  void to_lobby_locked(Connection* c);
  void queue_locked(Connection* c);
  void close_locked(Connection* c);
  void refuse_locked(Connection* c, const ApiError& e);
  void sweep_locked(Clock::time_point now);
  bool make_room_locked();

  LobbyLimits limits_;
  int epoll_fd_ = -1;
  mutable std::mutex mutex_;
  std::condition_variable work_;
  std::unordered_map<int, std::unique_ptr<Connection>> connections_;
  std::deque<Connection*> queue_;
  std::size_t buffered_ = 0;
  long timed_out_ = 0, refused_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread lobby_;
  std::vector<std::thread> pool_;
};

}  // namespace bowc::server
