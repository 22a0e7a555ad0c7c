#include "run_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace bowc::cli {

namespace {

using Clock = std::chrono::steady_clock;

pid_t start(const ChildTask& t) {
  std::vector<char*> argv;
  for (const auto& a : t.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
    const int null = open("/dev/null", O_RDWR);
    dup2(null, 0);
    dup2(null, 1);
    const int err = open(t.stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(err >= 0 ? err : null, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

std::string self_executable() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot find this executable (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

void run_pool(const std::vector<ChildTask>& tasks, int jobs,
              const std::function<void(std::size_t, const ChildOutcome&)>& done) {
  // Each child gets a thread blocked in waitpid, and this loop sleeps until a child exits or
  // the earliest limit passes. It used to poll waitpid every 5 ms, and those wake-ups cost
  // the children's multithreaded planners about a third of their speed on the 2-core VM
  // (quad-4, 30 runs each: median 0.086 s run by `bench --run` alone, 0.132 s under `bench`).
  struct Running {
    std::size_t index;
    Clock::time_point started;
    bool killed = false;
    std::thread waiter;
  };
  std::mutex mu;
  std::condition_variable cv;
  std::vector<std::pair<pid_t, int>> exited;  // (pid, wait status or -1), guarded by mu
  std::map<pid_t, Running> running;
  auto limit = [&](const Running& r) {
    return r.started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(tasks[r.index].timeout_s));
  };
  std::size_t next = 0;
  std::unique_lock lock(mu);
  while (next < tasks.size() || !running.empty()) {
    while (next < tasks.size() && static_cast<int>(running.size()) < std::max(1, jobs)) {
      pid_t pid = -1;
      try {
        pid = start(tasks[next]);
      } catch (...) {
        // No orphans and no joinable threads left behind when fork fails.
        for (auto& [p, r] : running) kill(p, SIGKILL);
        lock.unlock();
        for (auto& [p, r] : running) r.waiter.join();
        throw;
      }
      Running& r = running[pid];
      r.index = next;
      r.started = Clock::now();
      r.waiter = std::thread([pid, &mu, &cv, &exited] {
        int status = 0;
        const bool ok = waitpid(pid, &status, 0) == pid;
        std::lock_guard g(mu);
        exited.emplace_back(pid, ok ? status : -1);
        cv.notify_all();
      });
      ++next;
    }
    auto deadline = Clock::time_point::max();
    for (const auto& [p, r] : running)
      if (!r.killed) deadline = std::min(deadline, limit(r));
    if (deadline == Clock::time_point::max())
      cv.wait(lock, [&] { return !exited.empty(); });
    else
      cv.wait_until(lock, deadline, [&] { return !exited.empty(); });
    std::vector<std::pair<pid_t, int>> now_exited;
    now_exited.swap(exited);
    for (const auto& [pid, status] : now_exited) {
      auto it = running.find(pid);
      if (it == running.end()) continue;
      Running r = std::move(it->second);
      running.erase(it);
      lock.unlock();
      r.waiter.join();
      ChildOutcome o;
      o.wall_s = std::chrono::duration<double>(Clock::now() - r.started).count();
      o.timed_out = r.killed;
      if (status != -1 && WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
      if (status != -1 && WIFSIGNALED(status)) o.signal = WTERMSIG(status);
      done(r.index, o);
      lock.lock();
    }
    for (auto& [p, r] : running)
      if (!r.killed && Clock::now() >= limit(r)) {
        kill(p, SIGKILL);
        r.killed = true;
      }
  }
}

}  // namespace bowc::cli
