// The benchmark's child-process pool: every child is reported once with how it ended, and a
// child past its limit is killed rather than waited for.
#include <csignal>
#include <map>

#include <gtest/gtest.h>

#include "run_pool.hpp"

namespace bowc::cli {
namespace {

TEST(RunPool, ReportsEveryChildAndKillsOnesPastTheirLimit) {
  const auto err = std::filesystem::temp_directory_path() / "bowc_run_pool_test.err";
  std::vector<ChildTask> tasks(3);
  tasks[0].argv = {"/bin/sleep", "30"};
  tasks[0].timeout_s = 0.5;
  tasks[1].argv = {"/bin/true"};
  tasks[2].argv = {"/bin/false"};
  for (auto& t : tasks) t.stderr_file = err;
  std::map<std::size_t, ChildOutcome> seen;
  run_pool(tasks, 2, [&](std::size_t i, const ChildOutcome& o) {
    EXPECT_EQ(seen.count(i), 0u) << "task " << i << " reported twice";
    seen[i] = o;
  });
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_TRUE(seen[0].timed_out);
  EXPECT_EQ(seen[0].signal, SIGKILL);
  EXPECT_LT(seen[0].wall_s, 20.0);  // killed near its 0.5 s limit, not after its 30 s sleep
  EXPECT_FALSE(seen[1].timed_out);
  EXPECT_EQ(seen[1].exit_code, 0);
  EXPECT_EQ(seen[2].exit_code, 1);
  std::filesystem::remove(err);
}

}  // namespace
}  // namespace bowc::cli
