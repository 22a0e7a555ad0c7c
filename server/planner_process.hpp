#pragma once
// A planner in a process of its own, so that a crash in it (a bug, a stray signal, the
// kernel's OOM killer) fails one plan and not the server. The server parses and validates a
// request as before, then fork()s: the child inherits the parsed problem, its map and the
// planner in memory (nothing is parsed or built twice, and a fork costs a few milliseconds),
// plans, and talks to the server over one socket in frames; the server reads them on the
// thread that waits for that plan. The child first closes every descriptor but stdio and that
// socket, so that a client connection the server closes is closed.
//
// fork() in a threaded process copies only the calling thread. The child therefore touches
// only what it inherited for its own plan and what the planner makes afresh (its workers,
// its caches), never a lock the server's threads take: the server's process itself never
// plans in this mode. A child that still hangs is killed at its deadline.
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

namespace bowc::server {

// Child to server.
enum class Frame : std::uint8_t {
  Event = 'e',   // a stream message, appended to the run's history as it is
  Tree = 't',    // GET /api/runs/{id}/tree's "workers", on request and once at the end
  Result = 'r',  // the plan's outcome (JSON); its absence at the end means the child died
  Error = 'x',   // instead of a result: the request's error ({"status", "code", "message", "field"})
};

// Server to child: one byte each.
enum class Command : char { Cancel = 'c', Pause = 'p', Resume = 'r', Step = 's', Tree = 't' };

// The child's end.
class ChildChannel {
 public:
  explicit ChildChannel(int fd) : fd_(fd) {}
  // Any thread. Returns false when the server is gone.
  bool send(Frame kind, std::string_view payload);
  // Waits for the next command: Cancel once the server has closed its end (or died), nothing
  // once `wake` (a descriptor) becomes readable.
  std::optional<Command> next_command(int wake);

 private:
  int fd_;
  std::mutex write_mutex_;
  bool server_gone_ = false;
};

// In the child: a thread handing each command to `handle` until Cancel (which it hands on
// too) or its destruction, which stops and joins it before what `handle` uses goes away.
class CommandThread {
 public:
  CommandThread(ChildChannel& channel, std::function<void(Command)> handle);
  ~CommandThread();

 private:
  int wake_[2] = {-1, -1};  // a pipe: the destructor writes to stop the thread at once
  std::thread thread_;
};

class PlannerProcess {
 public:
  using Clock = std::chrono::steady_clock;
  // The socket exists from here, so commands sent before start() reach the child in order.
  PlannerProcess();
  ~PlannerProcess();  // kills and reaps a child still running
  PlannerProcess(const PlannerProcess&) = delete;
  PlannerProcess& operator=(const PlannerProcess&) = delete;

  // Forks; the child runs `body` and exits (status 0, or 70 if body threw). Throws
  // std::system_error if the system refuses the fork.
  void start(const std::function<void(ChildChannel&)>& body);
  pid_t pid() const { return pid_.load(); }  // 0 before start and after the child is reaped

  // Any thread, before or after start. False once the child has gone.
  bool command(Command c);

  enum class Read { Frame, End, Timeout };
  // Only the thread that waits for the child. End: the child closed its socket (exited).
  // Timeout also when only part of a frame has come (a child stopped or killed half-way
  // through writing one must not hold the reader, whose watchdog would never run): the part
  // is kept for the next call.
  Read read(Frame& kind, std::string& payload, int timeout_ms);
  // Reaps the child (killing it first if `kill`); describes how it ended: "" for a clean exit,
  // else e.g. "was killed by signal 11 (Segmentation fault)". Same thread as read().
  std::string wait(bool kill = false);

 private:
  bool take_frame(Frame& kind, std::string& payload);  // from inbox_, when it holds a whole one
  std::string inbox_;  // bytes read but not yet returned as a frame
  bool broken_ = false;  // a length past kMaxPayload: the child is not one of ours any more
  int fd_ = -1, child_fd_ = -1;
  std::atomic<pid_t> pid_{0};
  std::mutex command_mutex_;
};

// How a child that ended without what it owed ended, from the Watchdog's word (`hung`, empty
// if it was in time) and wait()'s: e.g. "the planner process was killed by signal 9 (Killed)";
// `otherwise` for a clean exit ("ended without an answer").
std::string describe_failure(const std::string& hung, const std::string& ended, const std::string& otherwise);

// Reaps, on a thread of its own, a child that has sent all it will: waits for it to close its
// channel (killing it if that takes kCancelGraceS), so that its caller need not.
void reap_in_background(std::unique_ptr<PlannerProcess> process);

// How long a child may take past its time limit (and the time it spent paused) before it is
// killed as hung, and how long it has to stop once cancelled.
inline constexpr double kPlannerGraceS = 60.0;
inline constexpr double kCancelGraceS = 10.0;

// Whether a child counts as hung, asked whenever a read times out.
class Watchdog {
 public:
  explicit Watchdog(double time_limit_s) : limit_s_(time_limit_s) {}
  // "" while the child is in time, else what it failed to do ("did not stop within ...").
  std::string overdue(bool cancelled, double paused_s);

 private:
  using Clock = PlannerProcess::Clock;
  Clock::time_point started_ = Clock::now();
  std::optional<Clock::time_point> cancelled_at_;
  double limit_s_;
};

}  // namespace bowc::server
