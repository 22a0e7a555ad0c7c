#include "http_lobby.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string_view>

#include "api_error.hpp"
#include "io/json_text.hpp"

namespace bowc::server {
namespace {

constexpr auto kSweepPeriod = std::chrono::milliseconds(100);

int timeout_ms(double s) { return static_cast<int>(std::clamp(s, 0.0, 3600.0) * 1000.0); }

bool wait_for(int fd, short events, double timeout_s) {
  pollfd p{fd, events, 0};
  for (;;) {
    const int r = poll(&p, 1, timeout_ms(timeout_s));
    if (r < 0 && errno == EINTR) continue;
    return r > 0 && (p.revents & (events | POLLHUP | POLLERR));
  }
}

// The value of a header in a block of headers, if it is there (names compare case-blind).
std::string_view header_value(std::string_view headers, std::string_view name) {
  std::size_t line = headers.find("\r\n");  // past the request line
  while (line != std::string_view::npos && line + 2 < headers.size()) {
    const std::size_t start = line + 2, end = headers.find("\r\n", start);
    const std::string_view l = headers.substr(start, (end == std::string_view::npos ? headers.size() : end) - start);
    if (l.size() > name.size() && l[name.size()] == ':' &&
        std::equal(name.begin(), name.end(), l.begin(), [](char a, char b) { return std::tolower(a) == std::tolower(b); })) {
      std::string_view v = l.substr(name.size() + 1);
      while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
      while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
      return v;
    }
    line = end;
  }
  return {};
}

// cpp-httplib compresses with Brotli at its highest quality whenever a client accepts it:
// 5.9 s of a core for three.js (1.3 MB), every time a browser loads the studio. gzip (80 ms
// for the same file, 20% larger) is left to be chosen.
void without_brotli(httplib::Request& req) {
  const auto [first, last] = req.headers.equal_range("Accept-Encoding");  // names compare case-blind
  for (auto it = first; it != last; ++it) {
    std::string kept;
    std::string_view v = it->second;
    while (!v.empty()) {
      const std::size_t comma = v.find(',');
      std::string_view token = v.substr(0, comma);
      v = comma == std::string_view::npos ? std::string_view() : v.substr(comma + 1);
      while (!token.empty() && token.front() == ' ') token.remove_prefix(1);
      const std::string_view name = token.substr(0, token.find(';'));
      if (name == "br" || name.empty()) continue;
      if (!kept.empty()) kept += ", ";
      kept += token;
    }
    it->second = kept.empty() ? "identity" : kept;
  }
}

}  // namespace

// What httplib reads a request from and writes its answer to: the lobby's buffer first, then
// the socket, each wait bounded by io_timeout_s.
class LobbyServer::ConnectionStream final : public httplib::Stream {
 public:
  // Reads from the socket also stop at the request's deadline, so that a body trickled in
  // (chunked, or after 100 Continue) holds a thread no longer than a request may take.
  ConnectionStream(Connection& c, double io_timeout_s, Clock::time_point deadline)
      : c_(c), timeout_(io_timeout_s), deadline_(deadline) {}
  bool is_readable() const override { return c_.at < c_.buf.size() || wait_for(c_.fd, POLLIN, timeout_); }
  bool is_writable() const override { return wait_for(c_.fd, POLLOUT, timeout_); }
  ssize_t read(char* ptr, size_t size) override {
    if (c_.at < c_.buf.size()) {
      const std::size_t n = std::min(size, c_.buf.size() - c_.at);
      std::memcpy(ptr, c_.buf.data() + c_.at, n);
      c_.at += n;
      return static_cast<ssize_t>(n);
    }
    // What the lobby did not wait for: a chunked body, or one past its buffer cap.
    for (;;) {
      const double left = std::chrono::duration<double>(deadline_ - Clock::now()).count();
      if (left <= 0 || !wait_for(c_.fd, POLLIN, std::min(timeout_, left))) return -1;
      const ssize_t r = recv(c_.fd, ptr, size, MSG_DONTWAIT);
      if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) continue;
      return r;
    }
  }
  ssize_t write(const char* ptr, size_t size) override {
    std::size_t done = 0;
    while (done < size) {
      if (!wait_for(c_.fd, POLLOUT, timeout_)) return -1;
      const ssize_t r = send(c_.fd, ptr + done, size - done, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) continue;
      if (r <= 0) return -1;
      done += static_cast<std::size_t>(r);
    }
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { address(getpeername, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { address(getsockname, ip, port); }
  socket_t socket() const override { return c_.fd; }

 private:
  template <class F>
  void address(F get, std::string& ip, int& port) const {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    ip.clear();
    port = 0;
    if (get(c_.fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) return;
    char text[INET6_ADDRSTRLEN] = {};
    if (a.ss_family == AF_INET) {
      const auto* v4 = reinterpret_cast<const sockaddr_in*>(&a);
      inet_ntop(AF_INET, &v4->sin_addr, text, sizeof text);
      port = ntohs(v4->sin_port);
    } else if (a.ss_family == AF_INET6) {
      const auto* v6 = reinterpret_cast<const sockaddr_in6*>(&a);
      inet_ntop(AF_INET6, &v6->sin6_addr, text, sizeof text);
      port = ntohs(v6->sin6_port);
    }
    ip = text;
  }

  Connection& c_;
  double timeout_;
  Clock::time_point deadline_;
};

LobbyServer::LobbyServer(LobbyLimits limits) : limits_(limits), epoll_fd_(epoll_create1(EPOLL_CLOEXEC)) {
  if (epoll_fd_ < 0) throw std::runtime_error(std::string("epoll_create1: ") + std::strerror(errno));
  // httplib's own pool only runs process_and_close_socket, which returns at once.
  new_task_queue = [] { return new httplib::ThreadPool(1); };
  lobby_ = std::thread([this] { lobby_loop(); });
  for (int i = 0; i < std::max(1, limits_.threads); ++i) pool_.emplace_back([this] { pool_loop(); });
}

LobbyServer::~LobbyServer() {
  shutdown();
  close(epoll_fd_);
}

void LobbyServer::shutdown() {
  if (stopping_.exchange(true)) return;
  stop();
  work_.notify_all();
  if (lobby_.joinable()) lobby_.join();
  for (auto& t : pool_)
    if (t.joinable()) t.join();
  std::lock_guard lock(mutex_);
  while (!connections_.empty()) close_locked(connections_.begin()->second.get());
}

LobbyServer::Stats LobbyServer::stats() const {
  std::lock_guard lock(mutex_);
  Stats s;
  s.connections = connections_.size();
  for (const auto& [fd, c] : connections_) s.waiting += c->state == State::Waiting;
  s.timed_out = timed_out_;
  s.refused = refused_;
  return s;
}

bool LobbyServer::process_and_close_socket(socket_t sock) {
  fcntl(sock, F_SETFL, fcntl(sock, F_GETFL) | O_NONBLOCK);
  // httplib writes an answer's headers and body apart; with Nagle's algorithm the body then
  // waits for the client's delayed ACK, 40 ms on every request after a connection's first.
  const int one = 1;
  setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  std::lock_guard lock(mutex_);
  auto owned = std::make_unique<Connection>();
  Connection* c = owned.get();
  c->fd = sock;
  c->since = Clock::now();
  connections_.emplace(sock, std::move(owned));
  if (stopping_) {
    close_locked(c);
  } else if (connections_.size() > limits_.max_connections && !make_room_locked()) {
    ++refused_;
    refuse_locked(c, ApiError(503, "too_many_connections", "the server has as many connections open as it takes; try again shortly",
                              "", 1));
  } else {
    to_lobby_locked(c);
  }
  return true;
}

// The longest-idle connection with no request under way goes, so that a new one can come in.
bool LobbyServer::make_room_locked() {
  Connection* idle = nullptr;
  for (const auto& [fd, c] : connections_)
    if (c->state == State::Waiting && c->at == c->buf.size() && (!idle || c->since < idle->since)) idle = c.get();
  if (!idle) return false;
  close_locked(idle);
  return true;
}

void LobbyServer::to_lobby_locked(Connection* c) {
  c->state = State::Waiting;
  epoll_event ev{};
  ev.events = EPOLLIN | EPOLLRDHUP | EPOLLET;  // edge-triggered: woken by new bytes, not by bytes waiting
  ev.data.ptr = c;
  // Bytes that came while a thread had it are reported at once (a ready fd is added ready).
  if (epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, c->fd, &ev) != 0) close_locked(c);
}

void LobbyServer::queue_locked(Connection* c) {
  epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c->fd, nullptr);
  c->state = State::Queued;
  queue_.push_back(c);
  work_.notify_one();
}

void LobbyServer::close_locked(Connection* c) {
  if (c->state == State::Waiting) epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c->fd, nullptr);
  buffered_ -= c->buf.size();
  ::close(c->fd);
  connections_.erase(c->fd);
}

// Written here rather than by httplib: no request exists yet. The API's error shape all the same.
void LobbyServer::refuse_locked(Connection* c, const ApiError& e) {
  const std::string body = dump_json(e.body());
  const char* reason = e.status == 408 ? "Request Timeout" : e.status == 431 ? "Request Header Fields Too Large" : "Service Unavailable";
  std::string reply = "HTTP/1.1 " + std::to_string(e.status) + " " + reason +
                      "\r\nContent-Type: application/json\r\nConnection: close\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
  if (e.retry_after_s > 0) reply += "Retry-After: " + std::to_string(e.retry_after_s) + "\r\n";
  reply += "\r\n" + body;
  // Best effort and never blocking: a client that does not read does not get it.
  [[maybe_unused]] const ssize_t n = send(c->fd, reply.data(), reply.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  close_locked(c);
}

bool LobbyServer::read_available(Connection& c) {
  const std::size_t cap = limits_.max_header_bytes + limits_.max_body_bytes;
  char tmp[65536];
  while (c.buf.size() - c.at <= cap) {
    const ssize_t n = recv(c.fd, tmp, sizeof tmp, MSG_DONTWAIT);
    if (n > 0) {
      if (c.at == c.buf.size()) c.since = Clock::now();  // a new request's first bytes
      c.buf.append(tmp, static_cast<std::size_t>(n));
      buffered_ += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
  }
  return true;  // as much as a request may be: a thread takes it from here
}

LobbyServer::Arrival LobbyServer::arrival(Connection& c) const {
  const std::string_view pending(c.buf.data() + c.at, c.buf.size() - c.at);
  if (pending.empty()) return Arrival::Incomplete;
  const std::size_t from = c.scanned >= 3 ? c.scanned - 3 : 0;
  const std::size_t end = pending.find("\r\n\r\n", from);
  if (end == std::string_view::npos) {
    c.scanned = pending.size();
    return pending.size() > limits_.max_header_bytes ? Arrival::HeadersTooLarge : Arrival::Incomplete;
  }
  const std::string_view headers = pending.substr(0, end + 2);
  // Read on by the thread: a chunked body, and one whose client waits for "100 Continue"
  // before sending it (curl, past 1 KiB), which httplib answers.
  if (!header_value(headers, "Transfer-Encoding").empty() || !header_value(headers, "Expect").empty()) return Arrival::Complete;
  const std::string_view length = header_value(headers, "Content-Length");
  if (length.empty()) return Arrival::Complete;
  std::size_t n = 0;
  for (char ch : length) {
    if (ch < '0' || ch > '9' || n > limits_.max_body_bytes) return Arrival::Complete;  // httplib answers it
    n = n * 10 + static_cast<std::size_t>(ch - '0');
  }
  if (n > limits_.max_body_bytes || buffered_ > limits_.max_buffered_bytes) return Arrival::Complete;
  return pending.size() >= end + 4 + n ? Arrival::Complete : Arrival::Incomplete;
}

void LobbyServer::lobby_loop() {
  std::vector<epoll_event> events(256);
  auto last_sweep = Clock::now();
  while (!stopping_) {
    const int n = epoll_wait(epoll_fd_, events.data(), static_cast<int>(events.size()), static_cast<int>(kSweepPeriod.count()));
    std::lock_guard lock(mutex_);
    for (int i = 0; i < n; ++i) {
      auto* c = static_cast<Connection*>(events[static_cast<std::size_t>(i)].data.ptr);
      if (c->state != State::Waiting) continue;
      const bool open = read_available(*c);
      const Arrival a = arrival(*c);
      if (a == Arrival::HeadersTooLarge)
        refuse_locked(c, ApiError(431, "headers_too_large", "the request's headers are larger than this server takes"));
      else if (a == Arrival::Complete)
        queue_locked(c);
      else if (!open)
        close_locked(c);
    }
    const auto now = Clock::now();
    if (now - last_sweep >= kSweepPeriod) {
      sweep_locked(now);
      last_sweep = now;
    }
  }
}

void LobbyServer::sweep_locked(Clock::time_point now) {
  std::vector<Connection*> late, idle;
  for (const auto& [fd, c] : connections_) {
    if (c->state != State::Waiting) continue;
    const double waited = std::chrono::duration<double>(now - c->since).count();
    if (c->at < c->buf.size() && waited > limits_.request_timeout_s) late.push_back(c.get());
    else if (c->at == c->buf.size() && waited > limits_.idle_timeout_s) idle.push_back(c.get());
  }
  for (Connection* c : late) {
    ++timed_out_;
    refuse_locked(c, ApiError(408, "request_timeout", "the request did not arrive in time"));
  }
  for (Connection* c : idle) close_locked(c);
}

void LobbyServer::pool_loop() {
  for (;;) {
    Connection* c = nullptr;
    {
      std::unique_lock lock(mutex_);
      work_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, and nothing left to answer
      c = queue_.front();
      queue_.pop_front();
      c->state = State::Serving;
    }
    serve(c);
  }
}

void LobbyServer::serve(Connection* c) {
  for (;;) {
    const auto deadline = c->since + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits_.request_timeout_s));
    ConnectionStream stream(*c, limits_.io_timeout_s, deadline);
    bool client_closes = false;
    const bool last = c->served + 1 >= limits_.keep_alive_max || stopping_;
    const bool ok = process_request(stream, last, client_closes, without_brotli);
    ++c->served;
    std::lock_guard lock(mutex_);
    const std::size_t consumed = c->at;
    c->buf.erase(0, consumed);
    buffered_ -= consumed;
    c->at = 0;
    c->scanned = 0;
    if (!ok || last || client_closes) {
      close_locked(c);
      return;
    }
    c->since = Clock::now();  // idle from now, or the next request's bytes are already here
    if (arrival(*c) != Arrival::Complete) {
      to_lobby_locked(c);
      return;
    }
  }
}

}  // namespace bowc::server
