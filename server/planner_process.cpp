#include "planner_process.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace bowc::server {

namespace {

constexpr int kChildFd = 3;
constexpr std::size_t kHeader = 5;                    // kind, then the payload's length (4 bytes, little-endian)
constexpr std::uint32_t kMaxPayload = 1u << 31;       // a frame past this is a broken child

bool write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd, data, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// Every descriptor but stdin/out/err and the channel: a client socket, a listening socket or
// another run's channel the child kept open would outlive the server's close of it.
void close_inherited_descriptors() {
#ifdef SYS_close_range
  if (syscall(SYS_close_range, kChildFd + 1, ~0u, 0) == 0) return;
#endif
  if (DIR* d = opendir("/proc/self/fd")) {
    const int own = dirfd(d);
    while (dirent* e = readdir(d)) {
      const int fd = std::atoi(e->d_name);
      if (fd > kChildFd && fd != own) close(fd);
    }
    closedir(d);
  }
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    if (code == 0) return "";
    return code == 70 ? "stopped on an unexpected error (exit status 70)" : "exited with status " + std::to_string(code);
  }
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = strsignal(sig);
    return "was killed by signal " + std::to_string(sig) + " (" + (name ? name : "unknown") + ")";
  }
  return "ended with wait status " + std::to_string(status);
}

}  // namespace

// ---- child side --------------------------------------------------------------------------

bool ChildChannel::send(Frame kind, std::string_view payload) {
  std::lock_guard lock(write_mutex_);
  if (server_gone_) return false;
  char header[kHeader];
  header[0] = static_cast<char>(kind);
  const auto n = static_cast<std::uint32_t>(payload.size());
  for (int i = 0; i < 4; ++i) header[1 + i] = static_cast<char>((n >> (8 * i)) & 0xff);
  if (!write_all(fd_, header, kHeader) || !write_all(fd_, payload.data(), payload.size())) server_gone_ = true;
  return !server_gone_;
}

std::optional<Command> ChildChannel::next_command(int wake) {
  for (;;) {
    pollfd p[2] = {{fd_, POLLIN, 0}, {wake, POLLIN, 0}};
    const int r = ::poll(p, 2, -1);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 || p[1].revents != 0) return std::nullopt;
    char c = 0;
    const ssize_t got = ::recv(fd_, &c, 1, 0);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return Command::Cancel;  // the server is gone: stop planning
    switch (c) {
      case 'c': return Command::Cancel;
      case 'p': return Command::Pause;
      case 'r': return Command::Resume;
      case 's': return Command::Step;
      case 't': return Command::Tree;
      default: continue;
    }
  }
}

CommandThread::CommandThread(ChildChannel& channel, std::function<void(Command)> handle) {
  if (::pipe2(wake_, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "cannot make a pipe");
  thread_ = std::thread([this, &channel, handle = std::move(handle)] {
    while (auto c = channel.next_command(wake_[0])) {
      handle(*c);
      if (*c == Command::Cancel) return;
    }
  });
}

CommandThread::~CommandThread() {
  const char b = 0;
  if (::write(wake_[1], &b, 1) < 0) {}  // the thread may have stopped already (Cancel)
  thread_.join();
  close(wake_[0]);
  close(wake_[1]);
}

// ---- server side -------------------------------------------------------------------------

PlannerProcess::PlannerProcess() {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw std::system_error(errno, std::generic_category(), "cannot make a socket for a planner process");
  fd_ = fds[0];
  child_fd_ = fds[1];
}

PlannerProcess::~PlannerProcess() {
  if (pid_.load() > 0) wait(true);
  if (fd_ >= 0) close(fd_);
  if (child_fd_ >= 0) close(child_fd_);
}

void PlannerProcess::start(const std::function<void(ChildChannel&)>& body) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::system_error(errno, std::generic_category(), "cannot start a planner process");
  if (pid == 0) {
    // The child. _exit, never exit: the server's atexit handlers and static destructors are
    // the server's, and its unflushed stdout buffer must not be written twice.
    close(fd_);
    if (child_fd_ != kChildFd) {
      if (dup2(child_fd_, kChildFd) < 0) _exit(71);
      close(child_fd_);
    }
    close_inherited_descriptors();
    int status = 0;
    try {
      ChildChannel channel(kChildFd);
      body(channel);
    } catch (...) {
      status = 70;
    }
    _exit(status);
  }
  pid_ = pid;
  close(child_fd_);
  child_fd_ = -1;
}

bool PlannerProcess::command(Command c) {
  std::lock_guard lock(command_mutex_);
  const char b = static_cast<char>(c);
  return fd_ >= 0 && ::send(fd_, &b, 1, MSG_NOSIGNAL | MSG_DONTWAIT) == 1;
}

bool PlannerProcess::take_frame(Frame& kind, std::string& payload) {
  if (inbox_.size() < kHeader) return false;
  std::uint32_t n = 0;
  for (int i = 0; i < 4; ++i) n |= static_cast<std::uint32_t>(static_cast<unsigned char>(inbox_[1 + i])) << (8 * i);
  if (n > kMaxPayload) {
    broken_ = true;
    return false;
  }
  if (inbox_.size() < kHeader + n) return false;
  kind = static_cast<Frame>(inbox_[0]);
  payload.assign(inbox_, kHeader, n);
  inbox_.erase(0, kHeader + n);
  return true;
}

// One wait at most, then what has come: the caller's watchdog runs between calls, however
// the bytes trickle in.
PlannerProcess::Read PlannerProcess::read(Frame& kind, std::string& payload, int timeout_ms) {
  bool waited = false;
  for (;;) {
    if (take_frame(kind, payload)) return Read::Frame;
    if (broken_) return Read::End;
    if (!waited) {
      pollfd p{fd_, POLLIN, 0};
      int r;
      do r = ::poll(&p, 1, timeout_ms);
      while (r < 0 && errno == EINTR);
      if (r == 0) return Read::Timeout;
      if (r < 0) return Read::End;
      waited = true;
    }
    char buf[64 * 1024];
    ssize_t got;
    do got = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    while (got < 0 && errno == EINTR);
    if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return Read::Timeout;  // part of a frame, for now
    if (got <= 0) return Read::End;
    inbox_.append(buf, static_cast<std::size_t>(got));
  }
}

std::string PlannerProcess::wait(bool kill) {
  const pid_t pid = pid_.load();
  if (pid <= 0) return "";
  if (kill) ::kill(pid, SIGKILL);
  int status = 0;
  pid_t r;
  do r = ::waitpid(pid, &status, 0);
  while (r < 0 && errno == EINTR);
  pid_ = 0;
  return r == pid ? describe_status(status) : "could not be waited for";
}

std::string describe_failure(const std::string& hung, const std::string& ended, const std::string& otherwise) {
  return "the planner process " + (!hung.empty() ? hung + " and was killed" : ended.empty() ? otherwise : ended);
}

std::string Watchdog::overdue(bool cancelled, double paused_s) {
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  if (cancelled && !cancelled_at_) cancelled_at_ = Clock::now();
  if (cancelled_at_ && since(*cancelled_at_) > kCancelGraceS)
    return "did not stop within " + std::to_string(static_cast<int>(kCancelGraceS)) + " s of being cancelled";
  if (since(started_) - paused_s > limit_s_ + kPlannerGraceS)
    return "was still running " + std::to_string(static_cast<int>(kPlannerGraceS)) + " s past its time limit";
  return "";
}

void reap_in_background(std::unique_ptr<PlannerProcess> process) {
  std::thread([p = std::move(process)] {
    const auto t0 = PlannerProcess::Clock::now();
    Frame kind{};
    std::string payload;
    bool late = false;
    while (p->read(kind, payload, 250) != PlannerProcess::Read::End)
      if ((late = std::chrono::duration<double>(PlannerProcess::Clock::now() - t0).count() > kCancelGraceS)) break;
    p->wait(late);
  }).detach();
}

}  // namespace bowc::server
