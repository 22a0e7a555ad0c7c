// The threads a plan's workers run on: a thread that has begun is joined, one that has not
// never runs its body once finish() has returned, and a pinned thread runs on its core.
#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "search/worker_threads.hpp"

namespace bowc {
namespace {

TEST(WorkerThread, ABegunThreadIsJoined) {
  std::atomic<bool> started{false}, done{false};
  WorkerThread t(
      [&] {
        started = true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        done = true;
      },
      nullptr);
  while (!started) std::this_thread::yield();
  t.finish();
  EXPECT_TRUE(done);
  EXPECT_TRUE(t.began());
}

// Whether the thread began before finish() is up to the scheduler; either way its body has
// run to the end or never runs.
TEST(WorkerThread, ABodyNeverRunsAfterFinishReturns) {
  for (int i = 0; i < 200; ++i) {
    auto ran = std::make_shared<std::atomic<int>>(0);
    bool began;
    {
      WorkerThread t([ran] { ++*ran; }, nullptr);
      t.finish();
      began = t.began();
      EXPECT_EQ(ran->load(), began ? 1 : 0);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    EXPECT_EQ(ran->load(), began ? 1 : 0) << i;
  }
}

TEST(WorkerThread, StartsOnTheCoreItIsGiven) {
  CoreAffinity cores(2);
  cpu_set_t one;
  const cpu_set_t* core = cores.core_of(1, one);
  if (!core) GTEST_SKIP() << "fewer than two cores";
  std::atomic<int> cpu{-1};
  cpu_set_t seen;
  CPU_ZERO(&seen);
  WorkerThread t(
      [&] {
        pthread_getaffinity_np(pthread_self(), sizeof seen, &seen);
        cpu = sched_getcpu();
      },
      core);
  while (cpu.load() < 0) std::this_thread::yield();
  t.finish();
  EXPECT_TRUE(CPU_EQUAL(&seen, core));
  EXPECT_TRUE(CPU_ISSET(cpu.load(), core));
}

}  // namespace
}  // namespace bowc
