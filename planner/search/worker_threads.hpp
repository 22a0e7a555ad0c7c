#pragma once
// The threads a plan's workers run on (search/bowconnect.cpp). A plan lasts milliseconds, so
// how a thread starts matters as much as what it does: each is pinned to its own core from
// its first instruction (a thread that starts on its parent's core preempts it, then
// migrates), and one that has not started by the time the plan ends is not waited for (waking
// an idle core took 0.1 to 3.8 ms on our virtual machine; docs/MEASUREMENTS.md).
#include <pthread.h>
#include <sched.h>

#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace bowc {

// The calling thread's cores while a plan runs, the one it is on first: worker i is pinned to
// the i-th of them when there are at least as many as workers. The calling thread's own set is
// restored afterwards.
class CoreAffinity {
 public:
  explicit CoreAffinity(int workers);
  ~CoreAffinity();
  CoreAffinity(const CoreAffinity&) = delete;
  CoreAffinity& operator=(const CoreAffinity&) = delete;
  // Pins the calling thread (the one that made this) to worker i's core (nothing when
  // inactive); the destructor undoes it.
  void pin(int worker);
  // Worker i's core as a set, or nullptr when inactive.
  const cpu_set_t* core_of(int worker, cpu_set_t& out) const;

 private:
  cpu_set_t saved_;
  std::vector<int> cores_;
  bool active_ = false;
  bool pinned_ = false;
};

// A thread that runs `body` once it has started, unless the plan ended first. finish() joins
// it when it has begun, and otherwise lets it go (detached: it then returns at once, touching
// only state it shares with nobody).
class WorkerThread {
 public:
  // core: the set the thread starts on (nullptr: the caller's).
  WorkerThread(std::function<void()> body, const cpu_set_t* core);
  ~WorkerThread();  // finish()
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;
  void finish();
  // Whether the thread had begun when finish() was called (for the stats).
  bool began() const { return began_at_finish_; }

 private:
  struct Shared {
    std::mutex mutex;
    bool begun = false, cancelled = false;
    std::function<void()> body;
  };
  static void* run(void* arg);
  std::shared_ptr<Shared> shared_;
  pthread_t thread_{};
  bool joinable_ = false;
  bool began_at_finish_ = false;
};

}  // namespace bowc
