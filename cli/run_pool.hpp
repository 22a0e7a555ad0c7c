#pragma once
// Runs commands as child processes, at most `jobs` at a time, each with a wall-clock limit
// after which it is killed. Isolation is the point: a planner that crashes or hangs costs
// that run only. Children die with the parent (PR_SET_PDEATHSIG), so an interrupted
// benchmark leaves no orphans behind.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace bowc::cli {

struct ChildTask {
  std::vector<std::string> argv;  // argv[0] is the executable path
  double timeout_s = 60.0;
  std::filesystem::path stderr_file;  // the child's stderr (its stdout is discarded)
};

struct ChildOutcome {
  int exit_code = -1;     // when it exited
  int signal = 0;         // when a signal ended it
  bool timed_out = false; // killed by us at its limit
  double wall_s = 0.0;
};

// Runs every task; `done(i, outcome)` is called as each finishes, in completion order.
void run_pool(const std::vector<ChildTask>& tasks, int jobs,
              const std::function<void(std::size_t, const ChildOutcome&)>& done);

// The path of the running executable (/proc/self/exe).
std::string self_executable();

}  // namespace bowc::cli
