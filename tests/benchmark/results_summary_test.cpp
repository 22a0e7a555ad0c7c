// The table generator, the speed-up table and the Planner Arena log on a small fixed result
// set whose numbers are worked out by hand here; and the sweep's enumeration.
#include <gtest/gtest.h>

#include "benchmark/bench_job.hpp"
#include "baselines/planner_arena_log.hpp"
#include "benchmark/results_summary.hpp"
#include "support/test_paths.hpp"
#include "util/input_error.hpp"

namespace bowc {
namespace {

nlohmann::json rec(const std::string& planner, int seed, bool solved, double t, double len = 10, double v = 0.5,
                   double jerk = 0.1, const std::string& env = "maze") {
  nlohmann::json r = {{"id", env + "|unicycle|" + planner + "|" + std::to_string(seed)},
                      {"environment", env},
                      {"model", "unicycle"},
                      {"planner", planner},
                      {"seed", seed},
                      {"time_limit_s", 30.0},
                      {"solved", solved},
                      {"time_s", t},
                      {"verified_feasible", solved}};
  if (solved) {
    r["first_solution_time_s"] = t / 2;
    r["length_m"] = len;
    r["avg_speed"] = v;
    r["avg_jerk"] = jerk;
    r["min_clearance_m"] = 0.1;
  }
  return r;
}

std::vector<nlohmann::json> fixture() {
  return {rec("bowconnect", 1, true, 0.1, 10, 0.6, 0.02), rec("bowconnect", 2, true, 0.3, 12, 0.8, 0.04),
          rec("bowconnect", 3, true, 0.2, 14, 0.7, 0.03), rec("rrt", 1, true, 2.0, 9, 0.4, 0.5),
          rec("rrt", 2, false, 30.0), rec("rrt", 3, true, 4.0, 11, 0.4, 0.7),
          rec("kpiece", 1, false, 30.0), rec("kpiece", 2, false, 30.0), rec("kpiece", 3, false, 30.0)};
}

TEST(ResultsSummary, MeansMediansAndSuccessByHand) {
  const auto s = summarise(fixture());
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].planners.size(), 3u);
  const auto& b = s[0].planners[0];
  EXPECT_EQ(b.planner, "bowconnect");
  EXPECT_EQ(b.solved, 3);
  EXPECT_NEAR(b.time.mean, 0.2, 1e-12);
  EXPECT_NEAR(b.time.std, 0.1, 1e-12);  // sample std of 0.1, 0.3, 0.2
  EXPECT_NEAR(b.length.mean, 12.0, 1e-12);
  EXPECT_NEAR(b.length.std, 2.0, 1e-12);
  EXPECT_NEAR(b.median_time, 0.2, 1e-12);
  EXPECT_NEAR(b.median_first_solution, 0.1, 1e-12);
  const auto& r = s[0].planners[1];
  EXPECT_EQ(r.solved, 2);
  EXPECT_NEAR(r.success_percent(), 200.0 / 3, 1e-9);
  EXPECT_NEAR(r.time.mean, 3.0, 1e-12);  // solved runs only
  EXPECT_NEAR(r.median_time, 3.0, 1e-12);
  EXPECT_NEAR(r.censored_median_time, 4.0, 1e-12);  // 2, 4, 30 (the failure at its limit)
  const auto& k = s[0].planners[2];
  EXPECT_EQ(k.solved, 0);
  EXPECT_EQ(k.time.n, 0);
}

TEST(ResultsSummary, MarkdownHasThePapersColumnsBoldBestAndDashesForFailures) {
  const std::string md = markdown_table(summarise(fixture()));
  EXPECT_NE(md.find("| Environment | Planner | Total Time (s) | Traj. Length | Succ. (%) | Avg. Velocity | Avg. Jerk |"),
            std::string::npos);
  EXPECT_NE(md.find("| maze (unicycle) | bowconnect | **0.200 ± 0.100** | 12.000 ± 2.000 | **100.0** | **0.700 ± 0.100** | "
                    "**0.0300 ± 0.0100** | **0.200** | 0.100 | 3/3 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("|  | rrt | 3.000 ± 1.414 | **10.000 ± 1.414** | 66.7 | 0.400 ± 0.000 | 0.6000 ± 0.1414 | 3.000 | 1.500 | 2/2 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("|  | kpiece | — | — | 0.0 | — | — | — | — | 0/0 |"), std::string::npos) << md;
}

TEST(ResultsSummary, SpeedupAgainstTheBestBaselineUsesCensoredMedians) {
  const std::string md = markdown_speedup(summarise(fixture()));
  EXPECT_NE(md.find("| maze (unicycle) | 0.200 | 3/3 | rrt | 4.000 | 2/3 | 20.0x |"), std::string::npos) << md;
  // No ratio where we solved nothing; a lower bound where no baseline solved anything.
  std::vector<nlohmann::json> r = {rec("bowconnect", 1, false, 30.0, 0, 0, 0, "hard"), rec("rrt", 1, true, 2.0, 9, 0.4, 0.5, "hard"),
                                   rec("bowconnect", 1, true, 1.0, 9, 0.4, 0.5, "open"), rec("rrt", 1, false, 30.0, 0, 0, 0, "open")};
  const std::string md2 = markdown_speedup(summarise(r));
  EXPECT_NE(md2.find("| hard (unicycle) | 30.000 | 0/1 | rrt | 2.000 | 1/1 | — |"), std::string::npos) << md2;
  EXPECT_NE(md2.find("| open (unicycle) | 1.000 | 1/1 | rrt | 30.000 | 0/1 | > 30.0x |"), std::string::npos) << md2;
}

TEST(ResultsSummary, PlannerArenaLogFollowsOmplsLayout) {
  const auto logs = planner_arena_logs(fixture(), "host", "2026-01-01T00:00:00");
  ASSERT_EQ(logs.size(), 1u);
  const std::string& t = logs[0].text;
  EXPECT_EQ(t.rfind("OMPL version 1.5", 0), 0u);
  EXPECT_NE(t.find("\n3 planners\nbowconnect\n0 common properties\n10 properties for each run\n"), std::string::npos);
  EXPECT_NE(t.find("\ntime REAL\n"), std::string::npos);
  EXPECT_NE(t.find("\n3 runs\n"), std::string::npos);
  // rrt's failed run: empty metric fields, solved 0, status Timeout (4).
  EXPECT_NE(t.find("; ; ; ; 2; ; 0; 4; 30; 0; \n"), std::string::npos) << t;
  EXPECT_EQ(std::count(t.begin(), t.end(), '.') > 0, true);
  EXPECT_NE(t.find("\n.\n"), std::string::npos);
}

TEST(BenchSweep, EnumeratesEveryProblemModelPlannerAndSeedWithBaselineLimits) {
  BenchSweep sw;
  sw.problem_files = {test::maps_dir() / "problems.json", test::maps_dir() / "no-such-file.json"};
  sw.planners = {"bowconnect", "rrt"};
  sw.models = {"unicycle", "quadrotor"};
  sw.trials = 2;
  const EnumeratedJobs e = enumerate_jobs(sw);
  // 6 planar problems with the unicycle + 5 quadrotor worlds, 2 planners, 2 seeds.
  EXPECT_EQ(e.jobs.size(), (6u + 5u) * 2u * 2u);
  bool skipped_missing = false;
  for (const auto& s : e.skipped) skipped_missing |= s.find("no-such-file.json") != std::string::npos;
  EXPECT_TRUE(skipped_missing);
  for (const auto& j : e.jobs) {
    EXPECT_GE(j.problem_index, 0);
    // Baselines get the problem's baseline budget, ours its own limit.
    if (j.environment == "bugtrap") {
      EXPECT_EQ(j.time_limit_s, j.planner == "rrt" ? 10.0 : 5.0) << j.id;
    }
    const auto back = bench_job_from_json(to_json(j));
    EXPECT_EQ(back.id, j.id);
    EXPECT_EQ(back.problem_index, j.problem_index);
  }
  EXPECT_THROW(enumerate_jobs({{test::maps_dir() / "problems.json"}, {"astar"}, {}, 1, {}, {}}), InputError);
}

}  // namespace
}  // namespace bowc
