// BOWConnect on Dynobench's problems, and our bicycle reversing (issue 20): what it solves is accepted by their rules and by ours
// (exact replay, swept rectangles, the goal state within its tolerance). How often and how
// fast are the benchmark's to say (docs/MEASUREMENTS.md), not a unit test's.
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "io/dynobench_problem.hpp"
#include "io/json_text.hpp"
#include "io/problem.hpp"
#include "metrics/dynobench_rules.hpp"
#include "metrics/feasibility.hpp"
#include "model/steering.hpp"
#include "search/planner_params.hpp"
#include "support/plan_support.hpp"
#include "support/test_paths.hpp"

namespace bowc {
namespace {

// The systems that steer exactly to their goal states; BOWConnect and BOW alike.
TEST(DynobenchPlanning, TheSteeredSystemsSolveTheirProblemsWithAnswersBothRulesAccept) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const std::vector<std::pair<std::string, std::string>> problems = {
      {"unicycle1_v0", "bugtrap_0"}, {"unicycle1_v0", "kink_0"}, {"unicycle1_v0", "parallelpark_0"},
      {"unicycle2_v0", "bugtrap_0"}, {"unicycle2_v0", "kink_0"}, {"unicycle2_v0", "parallelpark_0"},
      {"unicycle1_v1", "kink_0"},    {"unicycle1_v2", "wall_0"},  {"car1_v0", "bugtrap_0"},  {"car1_v0", "kink_0"},
      {"car1_v0", "parallelpark_0"}, {"quad2d_v0", "quad_bugtrap"}, {"quad2d_v0", "quad_obs_column"}};
  for (const auto& [system, name] : problems) {
    const DynobenchProblem d = read_dynobench_problem(*root / "envs" / system / (name + ".yaml"));
    int solved = 0;
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const PlanResult r = test::plan_with(d.problem, seed == 1 ? "bowconnect" : "bow", seed, 10.0, {});
      if (!r.solved) continue;
      ++solved;
      const auto ours = check_feasibility(d.problem, r.trajectory);
      EXPECT_TRUE(ours.ok) << name << ": " << (ours.reasons.empty() ? "" : ours.reasons.front());
      const auto theirs = check_dynobench_rules(d.problem, d.scene, r.trajectory.states, r.trajectory.controls);
      EXPECT_TRUE(theirs.accepted) << name << ": " << (theirs.reasons.empty() ? "" : theirs.reasons.front());
      EXPECT_LE(theirs.goal_distance, 0.03);
      EXPECT_EQ(theirs.max_collision, 0.0) << name;  // ours sweep the rectangles: no contact at all
    }
    EXPECT_GE(solved, 1) << system << " " << name << ": no seed solved it, so nothing was checked";
  }
}

// unicycle1_v1's forward tree starts in a pocket it can leave only by a U-turn at full lock,
// facing north where the way out is south: it turns round by steering (turn_round.hpp) before
// its first window, and needs no lattice. Deterministic, so the same search every time.
TEST(DynobenchPlanning, AForwardTreeFacingIntoAPocketTurnsRoundBySteering) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const DynobenchProblem d = read_dynobench_problem(*root / "envs" / "unicycle1_v1" / "kink_0.yaml");
  const PlanResult r = test::plan_with(d.problem, "bowconnect", 1, 20.0, {{"deterministic", true}});
  ASSERT_TRUE(r.solved);
  EXPECT_TRUE(check_feasibility(d.problem, r.trajectory).ok);
  const auto& forward = r.stats["workers"][0];
  ASSERT_EQ(forward["direction"], "forward");
  EXPECT_EQ(forward["turned_round_at_window"].get<long>(), 0);
  EXPECT_EQ(forward["lattice_phases"].get<long>(), 0);
}

// Without turning round (car_turn_round off) the same tree's windows stall
// (car_lattice_stall) and it turns to its best-first lattice, which finds the way out.
TEST(DynobenchPlanning, AStalledForwardTreeTurnsToItsLatticeAndLeavesThePocket) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const DynobenchProblem d = read_dynobench_problem(*root / "envs" / "unicycle1_v1" / "kink_0.yaml");
  const PlanResult r =
      test::plan_with(d.problem, "bowconnect", 1, 20.0, {{"deterministic", true}, {"car_turn_round", false}});
  ASSERT_TRUE(r.solved);
  EXPECT_TRUE(check_feasibility(d.problem, r.trajectory).ok);
  long phases = 0, lattice_nodes = 0;
  for (const auto& w : r.stats["workers"]) {
    phases += w["lattice_phases"].get<long>();
    lattice_nodes += w["lattice_nodes"].get<long>();
  }
  EXPECT_GE(phases, 1);
  EXPECT_GT(lattice_nodes, 0);
}

// The same pocket, without turning round: its forward tree never gets past its first window's
// reach, so it turns to its lattice after car_lattice_root_stall windows, not after the
// car_lattice_stall (200) a tree waits once it has progressed; with the root stall off it
// waits the 200.
TEST(DynobenchPlanning, ATreeThatNeverLeftItsRootTurnsToItsLatticeSooner) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const DynobenchProblem d = read_dynobench_problem(*root / "envs" / "unicycle1_v1" / "kink_0.yaml");
  for (const int root_stall : {50, 0}) {
    const PlanResult r = test::plan_with(d.problem, "bowconnect", 1, 20.0,
                                         {{"deterministic", true}, {"car_turn_round", false}, {"car_lattice_root_stall", root_stall}});
    ASSERT_TRUE(r.solved) << root_stall;
    EXPECT_TRUE(check_feasibility(d.problem, r.trajectory).ok) << root_stall;
    const auto& forward = r.stats["workers"][0];
    ASSERT_EQ(forward["direction"], "forward");
    const long first = forward["first_lattice_window"].get<long>();
    if (root_stall > 0) {
      EXPECT_GE(first, root_stall);
      EXPECT_LT(first, 200);
    } else {
      EXPECT_GE(first, 200);
    }
  }
}

// One worker facing a goal state grows a forward and a backward tree in turn on its one
// thread (lone_worker_backward_tree), and their bridge parks the car; off, one forward tree;
// and one forward tree where the steering reaches only states at rest.
TEST(DynobenchPlanning, ALoneWorkerGrowsABackwardTreeFromAGoalStateToo) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const DynobenchProblem d = read_dynobench_problem(*root / "envs" / "car1_v0" / "parallelpark_0.yaml");
  const PlanResult both = test::plan_with(d.problem, "bowconnect", 1, 10.0, {{"workers", 1}, {"deterministic", true}});
  ASSERT_TRUE(both.solved);
  EXPECT_TRUE(check_feasibility(d.problem, both.trajectory).ok);
  ASSERT_EQ(both.stats["workers"].size(), 2u) << both.stats.dump();
  EXPECT_EQ(both.stats["workers"][0]["direction"], "forward");
  EXPECT_EQ(both.stats["workers"][1]["direction"], "backward");
  EXPECT_GT(both.stats["workers"][1]["windows"].get<long>(), 0);
  const PlanResult one =
      test::plan_with(d.problem, "bowconnect", 1, 2.0, {{"workers", 1}, {"deterministic", true}, {"lone_worker_backward_tree", false}});
  EXPECT_EQ(one.stats["workers"].size(), 1u);
  // A split of two trees with no backward one (backward_share below 0.5) keeps one tree:
  // two forward trees in turn would only halve each other.
  const PlanResult racing =
      test::plan_with(d.problem, "bowconnect", 1, 2.0, {{"workers", 1}, {"deterministic", true}, {"backward_share", 0.3}});
  ASSERT_EQ(racing.stats["workers"].size(), 1u);
  EXPECT_EQ(racing.stats["workers"][0]["direction"], "forward");
  // The second-order unicycle steers only to states at rest: no backward tree could be joined.
  const DynobenchProblem rest = read_dynobench_problem(*root / "envs" / "unicycle2_v0" / "parallelpark_0.yaml");
  EXPECT_FALSE(rest.problem.model->steering()->reaches_moving_states());
  const PlanResult alone = test::plan_with(rest.problem, "bowconnect", 1, 10.0, {{"workers", 1}, {"deterministic", true}});
  ASSERT_TRUE(alone.solved);
  EXPECT_EQ(alone.stats["workers"].size(), 1u);
}

// A goal state the first tree's jumps keep missing (the slot between the parked cars) calls
// the tree rooted there at once rather than after stagger_windows; off, it waits.
TEST(DynobenchPlanning, MissedJumpsToAGoalStateStartTheBackwardTreeAtOnce) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const DynobenchProblem d = read_dynobench_problem(*root / "envs" / "car1_v0" / "parallelpark_0.yaml");
  const nlohmann::json waits{{"workers", 1}, {"deterministic", true}, {"stagger_windows", 100000}};
  nlohmann::json calls = waits;
  calls["stagger_goal_misses"] = 4;
  const PlanResult r = test::plan_with(d.problem, "bowconnect", 1, 10.0, calls);
  ASSERT_TRUE(r.solved);
  EXPECT_TRUE(check_feasibility(d.problem, r.trajectory).ok);
  ASSERT_EQ(r.stats["workers"].size(), 2u);
  EXPECT_GE(r.stats["workers"][0]["goal_jumps_missed"].get<long>(), 4);
  EXPECT_GT(r.stats["workers"][1]["windows"].get<long>(), 0);
  nlohmann::json off = waits;
  off["stagger_goal_misses"] = 0;
  const PlanResult w = test::plan_with(d.problem, "bowconnect", 1, 0.5, off);
  ASSERT_EQ(w.stats["workers"].size(), 2u);
  EXPECT_GE(w.stats["workers"][0]["goal_jumps_missed"].get<long>(), 4);
  EXPECT_EQ(w.stats["workers"][1]["windows"].get<long>(), 0);
}

// Two workers facing a goal state that the steering bridges to start together: the tree rooted
// there is the way in. Off, the second waits out stagger_windows. Where the steering joins only
// states at rest (the second-order unicycle) nothing would bridge a backward tree: both race
// forward (race_when_unbridgeable), the second after the stagger.
TEST(DynobenchPlanning, TwoWorkersFacingAGoalStateStartTogetherOrRaceForward) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const DynobenchProblem d = read_dynobench_problem(*root / "envs" / "unicycle1_v0" / "kink_0.yaml");
  const nlohmann::json two{{"workers", 2}, {"deterministic", true}};
  const PlanResult together = test::plan_with(d.problem, "bowconnect", 1, 10.0, two);
  ASSERT_TRUE(together.solved);
  EXPECT_TRUE(check_feasibility(d.problem, together.trajectory).ok);
  ASSERT_EQ(together.stats["workers"].size(), 2u);
  const long forward = together.stats["workers"][0]["windows"].get<long>();
  EXPECT_GE(together.stats["workers"][1]["windows"].get<long>(), forward - 1) << together.stats.dump();
  nlohmann::json waits = two;
  waits["goal_state_trees_at_once"] = false;
  const PlanResult staggered = test::plan_with(d.problem, "bowconnect", 1, 10.0, waits);
  ASSERT_TRUE(staggered.solved);
  ASSERT_EQ(staggered.stats["workers"].size(), 2u);
  EXPECT_LE(staggered.stats["workers"][1]["windows"].get<long>(),
            staggered.stats["workers"][0]["windows"].get<long>() - 30);
  const DynobenchProblem rest = read_dynobench_problem(*root / "envs" / "unicycle2_v0" / "kink_0.yaml");
  const PlanResult racing = test::plan_with(rest.problem, "bowconnect", 1, 10.0, two);
  ASSERT_TRUE(racing.solved);
  EXPECT_TRUE(check_feasibility(rest.problem, racing.trajectory).ok);
  ASSERT_EQ(racing.stats["workers"].size(), 2u);
  EXPECT_EQ(racing.stats["workers"][1]["direction"], "forward");
  nlohmann::json split = two;
  split["race_when_unbridgeable"] = false;
  const PlanResult both_ways = test::plan_with(rest.problem, "bowconnect", 1, 10.0, split);
  ASSERT_TRUE(both_ways.solved);
  ASSERT_EQ(both_ways.stats["workers"].size(), 2u);
  EXPECT_EQ(both_ways.stats["workers"][1]["direction"], "backward");
}

// The car parks by its backward tree; the forward tree's jumps to the goal state, forwards
// into the slot, sweep the neighbours, and their Dubins previews say so before Newton runs.
TEST(DynobenchPlanning, BridgePreviewsTurnDownPairsThatSweepAWall) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const DynobenchProblem d = read_dynobench_problem(*root / "envs" / "car1_v0" / "parallelpark_0.yaml");
  const PlanResult r = test::plan_with(d.problem, "bowconnect", 1, 10.0, {{"deterministic", true}});
  ASSERT_TRUE(r.solved);
  long rejected = 0;
  for (const auto& w : r.stats["workers"]) rejected += w["bridge_previews_rejected"].get<long>();
  EXPECT_GT(rejected, 0);
}

// goal_shortcut: the same deterministic search, its answer never longer with the shortcut and
// shorter on some seed, every answer still accepted by both rules.
TEST(DynobenchPlanning, TheGoalShortcutNeverLengthensAnAnswer) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  int shorter = 0;
  for (const char* system : {"unicycle1_v0", "unicycle2_v0"}) {
    const DynobenchProblem d = read_dynobench_problem(*root / "envs" / system / "bugtrap_0.yaml");
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const PlanResult on = test::plan_with(d.problem, "bow", seed, 10.0, {{"deterministic", true}});
      const PlanResult off = test::plan_with(d.problem, "bow", seed, 10.0, {{"deterministic", true}, {"goal_shortcut", false}});
      ASSERT_TRUE(on.solved && off.solved) << system << " seed " << seed;
      EXPECT_LE(on.trajectory.controls.size(), off.trajectory.controls.size()) << system << " seed " << seed;
      EXPECT_EQ(off.trajectory.controls.size() - on.trajectory.controls.size(), on.stats["goal_shortcut_steps"].get<std::size_t>());
      shorter += on.trajectory.controls.size() < off.trajectory.controls.size();
      for (const PlanResult* r : {&on, &off}) {
        EXPECT_TRUE(check_feasibility(d.problem, r->trajectory).ok);
        EXPECT_TRUE(check_dynobench_rules(d.problem, d.scene, r->trajectory.states, r->trajectory.controls).accepted);
      }
    }
  }
  EXPECT_GT(shorter, 0);
}

}  // namespace
}  // namespace bowc

namespace bowc {
namespace {

// The paper's narrow passages, whose goals lie behind a car that starts facing away in a
// corridor too narrow to turn in: unsolvable forward only, solved once v_min lets it reverse.
TEST(ReversingBicycle, SolvesThePaperNarrowPassages) {
  const auto paper = test::paper_maps_dir();
  if (!paper) GTEST_SKIP() << "../shared/paper-maps is absent";
  const nlohmann::json set = read_json_file(*paper / "problems.json");
  for (const char* name : {"narrow-passage-1", "narrow-passage-2"}) {
    nlohmann::json p;
    for (const auto& q : set["problems"])
      if (q["name"] == name) p = q;
    ASSERT_FALSE(p.is_null()) << name;
    p["model"] = "bicycle";
    p["limits"]["bicycle"]["v_min"] = -0.5;
    p["time_limit_s"] = 10.0;
    WorldCache cache;
    const Problem problem = parse_problem(p, *paper, {}, cache, name);
    const PlanResult r = test::plan_with(problem, "bowconnect", 1, 10.0, {});
    ASSERT_TRUE(r.solved) << name << ": " << r.message;
    EXPECT_TRUE(check_feasibility(problem, r.trajectory).ok) << name;
    double slowest = 0.0;
    for (const State& s : r.trajectory.states) slowest = std::min(slowest, s[3]);
    EXPECT_LT(slowest, -0.05) << name << ": it should have reversed";
  }
}

}  // namespace
}  // namespace bowc
