#include "support/server_process.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "support/test_paths.hpp"

namespace bowc::test {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

ServerProcess::ServerProcess(std::vector<std::string> args) {
  const std::string bin = std::string(BOWC_BINARY_DIR) + "/server/bowconnect-server";
  std::vector<std::string> argv = {bin, "--port", "0", "--ws-port", "0", "--maps", maps_dir().string(), "--quiet"};
  argv.insert(argv.end(), args.begin(), args.end());
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ == 0) {
    dup2(fds[1], 2);
    close(fds[0]);
    std::vector<char*> a;
    for (auto& s : argv) a.push_back(s.data());
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(127);
  }
  close(fds[1]);
  stderr_fd_ = fds[0];
  // The first stderr line is {"event": "listening", "http": "http://host:port", "ws": ...}.
  std::string line;
  const auto t0 = Clock::now();
  while (since(t0) < 30.0) {
    pollfd p{stderr_fd_, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    char c;
    if (read(stderr_fd_, &c, 1) != 1) break;
    if (c != '\n') {
      line += c;
      continue;
    }
    try {
      const auto j = nlohmann::json::parse(line);
      if (j.value("event", "") == "listening") {
        const std::string h = j["http"], w = j["ws"];
        http_port_ = std::stoi(h.substr(h.rfind(':') + 1));
        ws_port_ = std::stoi(w.substr(w.rfind(':') + 1));
        return;
      }
    } catch (const std::exception&) {
    }
    line.clear();
  }
  throw std::runtime_error("the server did not start: " + line);
}

int ServerProcess::terminate(double timeout_s) {
  if (pid_ <= 0) return -1;
  kill(pid_, SIGTERM);
  const auto t0 = Clock::now();
  int status = 0;
  while (since(t0) < timeout_s) {
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid_, SIGKILL);
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return -1;
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) terminate(10.0);
  if (stderr_fd_ >= 0) close(stderr_fd_);
}

std::string wall_problem(const std::string& planner, double limit, int seed, bool deterministic) {
  return nlohmann::json({{"map",
                          {{"dimension", 2},
                           {"bounds", {{"min", {-6, -6}}, {"max", {6, 6}}}},
                           {"obstacles", {{{"type", "rect"}, {"min", {-0.5, -6}}, {"max", {0.5, -1.5}}},
                                          {{"type", "rect"}, {"min", {-0.5, 1.5}}, {"max", {0.5, 6}}}}}}},
                         {"model", "unicycle"}, {"robot_radius", 0.3}, {"start", {-4, 0, 0}}, {"goal", {4, 0}},
                         {"goal_radius", 0.5}, {"time_limit_s", limit}, {"planner", planner}, {"seed", seed},
                         {"params", {{"deterministic", deterministic}}}})
      .dump();
}

nlohmann::json walled_off_problem(double limit, bool deterministic) {
  return {{"map",
           {{"dimension", 2},
            {"bounds", {{"min", {0, 0}}, {"max", {10, 10}}}},
            {"obstacles", {{{"type", "rect"}, {"min", {6, 3}}, {"max", {10, 3.5}}},
                           {{"type", "rect"}, {"min", {6, 6.5}}, {"max", {10, 7}}},
                           {{"type", "rect"}, {"min", {6, 3}}, {"max", {6.5, 7}}}}}}},
          {"model", "unicycle"}, {"robot_radius", 0.3}, {"start", {2, 5, 0}}, {"goal", {8, 5}},
          {"goal_radius", 0.3}, {"time_limit_s", limit}, {"params", {{"deterministic", deterministic}}}};
}

namespace {
int connect_loopback(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}
}  // namespace

int connect_to(int port) { return connect_loopback(port); }

HttpReply raw_http(int port, const std::string& req, double timeout_s) {
  HttpReply out;
  const int fd = connect_loopback(port);
  if (fd < 0) {
    out.body = "no reply: cannot connect";
    return out;
  }
  std::size_t sent = 0;
  while (sent < req.size()) {
    const ssize_t n = send(fd, req.data() + sent, req.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may answer (413) before reading everything
    sent += static_cast<std::size_t>(n);
  }
  std::string resp;
  const auto t0 = Clock::now();
  while (since(t0) < timeout_s) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 200) <= 0) continue;
    char buf[65536];
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n <= 0) break;
    resp.append(buf, static_cast<std::size_t>(n));
  }
  close(fd);
  const auto head_end = resp.find("\r\n\r\n");
  if (resp.compare(0, 5, "HTTP/") != 0 || head_end == std::string::npos) {
    out.body = "no reply: " + resp.substr(0, 200);
    return out;
  }
  out.status = std::stoi(resp.substr(9, 3));
  const std::string head = resp.substr(0, head_end);
  auto header = [&](const std::string& name) {
    std::string lower = head;
    for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto k = lower.find("\r\n" + name + ":");
    if (k == std::string::npos) return std::string();
    auto v0 = k + 3 + name.size();
    const auto v1 = head.find("\r\n", v0);
    while (v0 < head.size() && head[v0] == ' ') ++v0;
    return head.substr(v0, v1 == std::string::npos ? std::string::npos : v1 - v0);
  };
  out.content_type = header("content-type");
  out.retry_after = header("retry-after");
  out.content_encoding = header("content-encoding");
  out.body = resp.substr(head_end + 4);
  return out;
}

// HTTP/1.1 with Connection: close, over a plain socket: what any client does, nothing more.
HttpReply http(int port, const std::string& method, const std::string& path, const std::string& body) {
  std::string req = method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                    "\r\nConnection: close\r\n";
  if (method == "POST") req += "Content-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
  req += "\r\n";
  if (method == "POST") req += body;
  return raw_http(port, req, 180.0);
}

namespace {
// A WebSocket client of the stream server: the upgrade, then each frame's opcode and payload
// to on_frame until the server closes (or timeout_s passes). Returns whether it upgraded.
template <class OnFrame>
bool websocket_frames(int port, const std::string& path, double timeout_s, double bytes_per_s, OnFrame on_frame) {
  const int fd = connect_loopback(port);
  if (fd < 0) return false;
  const std::string hello = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                            "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                            "Sec-WebSocket-Version: 13\r\n\r\n";
  if (write(fd, hello.data(), hello.size()) != static_cast<ssize_t>(hello.size())) {
    close(fd);
    return false;
  }
  std::string buf;
  std::size_t at = 0;  // where the next frame starts in buf
  const auto t0 = Clock::now();
  auto fill = [&](std::size_t need) {
    while (buf.size() - at < need && since(t0) < timeout_s) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 100) <= 0) continue;
      char tmp[65536];
      const std::size_t want = bytes_per_s > 0 ? 8192 : sizeof tmp;
      const ssize_t n = read(fd, tmp, want);
      if (n <= 0) return false;
      if (at > (1u << 20)) {  // forget what was read, now and then rather than every frame
        buf.erase(0, at);
        at = 0;
      }
      buf.append(tmp, static_cast<std::size_t>(n));
      if (bytes_per_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(static_cast<double>(n) / bytes_per_s));
    }
    return buf.size() - at >= need;
  };
  std::size_t header_end;
  while ((header_end = buf.find("\r\n\r\n")) == std::string::npos)
    if (!fill(buf.size() + 1)) {
      close(fd);
      return false;
    }
  const bool upgraded = buf.compare(0, 12, "HTTP/1.1 101") == 0;
  at = header_end + 4;
  while (upgraded) {
    if (!fill(2)) break;
    const unsigned char b0 = static_cast<unsigned char>(buf[at]), b1 = static_cast<unsigned char>(buf[at + 1]);
    std::size_t len = b1 & 0x7f, head = 2;
    if (len == 126) {
      if (!fill(4)) break;
      len = (static_cast<unsigned char>(buf[at + 2]) << 8) | static_cast<unsigned char>(buf[at + 3]);
      head = 4;
    } else if (len == 127) {
      if (!fill(10)) break;
      len = 0;
      for (int i = 0; i < 8; ++i) len = (len << 8) | static_cast<unsigned char>(buf[at + 2 + i]);
      head = 10;
    }
    if (!fill(head + len)) break;
    const std::string_view payload(buf.data() + at + head, len);
    const int opcode = b0 & 0x0f;
    on_frame(opcode, payload);
    at += head + len;
    if (opcode == 8) break;
  }
  close(fd);
  return upgraded;
}

int close_code_of(std::string_view payload) {
  return payload.size() >= 2 ? (static_cast<unsigned char>(payload[0]) << 8) | static_cast<unsigned char>(payload[1]) : 1005;
}
}  // namespace

StreamRead read_stream(int port, const std::string& path, double timeout_s, double bytes_per_s) {
  StreamRead out;
  out.upgraded = websocket_frames(port, path, timeout_s, bytes_per_s, [&](int opcode, std::string_view payload) {
    if (opcode == 1) {
      auto frame = nlohmann::json::parse(payload);
      for (const auto& m : frame["messages"]) out.messages.push_back(m);
      out.frames.push_back(std::move(frame));
    } else if (opcode == 8) {
      out.close_code = close_code_of(payload);
    }
  });
  return out;
}

StreamRead read_stream(int port, const std::string& path, double timeout_s,
                       const std::function<void(const nlohmann::json&)>& on_message) {
  StreamRead out;
  out.upgraded = websocket_frames(port, path, timeout_s, 0.0, [&](int opcode, std::string_view payload) {
    if (opcode == 1) {
      auto frame = nlohmann::json::parse(payload);
      for (const auto& m : frame["messages"]) {
        on_message(m);
        out.messages.push_back(m);
      }
      out.frames.push_back(std::move(frame));
    } else if (opcode == 8) {
      out.close_code = close_code_of(payload);
    }
  });
  return out;
}

StreamCount count_stream(int port, const std::string& path, double timeout_s, std::atomic<int>* first_frames) {
  StreamCount out;
  websocket_frames(port, path, timeout_s, 0.0, [&](int opcode, std::string_view payload) {
    if (opcode == 1) {
      if (out.frames++ == 0 && first_frames) ++*first_frames;
      out.bytes += payload.size();
      out.done = out.done || payload.find("\"type\":\"done\"") != std::string_view::npos;
    } else if (opcode == 8) {
      out.close_code = close_code_of(payload);
    }
  });
  return out;
}

}  // namespace bowc::test
