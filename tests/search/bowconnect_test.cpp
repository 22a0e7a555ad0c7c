// BOW and BOWConnect on the shipped maps: every answer feasible (our checker), seeds
// reproducible in deterministic mode, cancellation honoured, lone failing workers harmless.
#include <algorithm>
#include <atomic>
#include <mutex>
#include <cstdlib>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "core/trajectory.hpp"
#include "io/trajectory_json.hpp"
#include "metrics/feasibility.hpp"
#include "io/json_text.hpp"
#include "io/problem.hpp"
#include "support/plan_support.hpp"
#include "support/problem_builder.hpp"
#include "support/test_paths.hpp"
#include "util/input_error.hpp"

namespace bowc {
namespace {

Problem load(const std::string& name, const std::string& model = "") {
  ProblemOptions o;
  if (!model.empty()) o.model = model;
  return load_problems(test::maps_dir() / (name + ".problem.json"), o).problems.front();
}

PlanResult run(const Problem& p, const std::string& planner, std::uint64_t seed, nlohmann::json params = {},
               double limit = 0) {
  return test::plan_with(p, planner, seed, limit, params);
}

TEST(BowConnect, SolvesOpenProblemsWithFeasibleTrajectories) {
  const Problem p = test::make_problem({{"goal", {8, 3}}, {"time_limit_s", 10.0}});
  for (const std::string planner : {"bowconnect", "bow"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const PlanResult r = run(p, planner, seed);
      ASSERT_TRUE(r.solved) << planner << " seed " << seed << ": " << r.message;
      const auto rep = check_feasibility(p, r.trajectory);
      EXPECT_TRUE(rep.ok) << (rep.reasons.empty() ? "" : rep.reasons.front());
    }
  }
}

// Every answer on every shipped map, with every model that fits it, is feasible by our
// checker, and (where Debian's python3 can run it) by ../shared/tools/verify_traj.py. Solve
// rates and times are targets for bench/, not for a unit test; but every map must yield
// at least one checked solution, so that no map goes untested.
TEST(BowConnect, EveryShippedMapGivesOnlyFeasibleTrajectories) {
  const auto verifier = test::verifier();
  for (const auto& e : std::filesystem::directory_iterator(test::maps_dir())) {
    const auto fname = e.path().filename().string();
    if (fname.size() < 13 || fname.substr(fname.size() - 13) != ".problem.json") continue;
    const int dim = load_problems(e.path(), {}).problems.front().world->dimension();
    const nlohmann::json problem_json = read_json_file(e.path());
    int solved_here = 0;
    for (const auto& model : candidate_models(nlohmann::json::object(), dim)) {
      ProblemOptions o;
      o.model = model;
      const Problem p = load_problems(e.path(), o).problems.front();
      int solved = 0;
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const PlanResult r = run(p, "bowconnect", seed, {{"deterministic", true}, {"workers", 2}});
        if (!r.solved) continue;
        ++solved;
        const auto rep = check_feasibility(p, r.trajectory);
        EXPECT_TRUE(rep.ok) << fname << " " << model << ": " << (rep.reasons.empty() ? "" : rep.reasons.front());
        if (verifier && solved == 1) {
          const auto dir = test::temp_dir("maps");
          std::ofstream(dir / "p.json") << standalone_problem_json(problem_json, e.path().parent_path(), model).dump();
          std::ofstream(dir / "t.json") << to_json(r.trajectory).dump();
          const std::string cmd = verifier->string() + " " + (dir / "p.json").string() + " " +
                                  (dir / "t.json").string() + " > /dev/null";
          EXPECT_EQ(std::system(cmd.c_str()), 0) << fname << " " << model << " seed " << seed;
          std::filesystem::remove_all(dir);
        }
      }
      solved_here += solved;
      std::printf("[ maps ] %s %s: %d/3 solved\n", fname.c_str(), model.c_str(), solved);
      std::fflush(stdout);
    }
    EXPECT_GE(solved_here, 1) << fname << ": no model solved it, so nothing was checked";
  }
}

TEST(BowConnect, DeterministicModeReproducesBitForBit) {
  const Problem p = load("bugtrap");
  const nlohmann::json params = {{"deterministic", true}, {"workers", 4}};
  const PlanResult a = run(p, "bowconnect", 7, params, 30.0);
  const PlanResult b = run(p, "bowconnect", 7, params, 30.0);
  ASSERT_TRUE(a.solved) << a.message;
  ASSERT_TRUE(b.solved);
  ASSERT_EQ(a.trajectory.controls.size(), b.trajectory.controls.size());
  for (std::size_t k = 0; k < a.trajectory.controls.size(); ++k)
    ASSERT_EQ((a.trajectory.controls[k] - b.trajectory.controls[k]).cwiseAbs().maxCoeff(), 0.0) << k;
  const PlanResult c = run(p, "bowconnect", 8, params, 30.0);
  ASSERT_TRUE(c.solved);
  bool same = c.trajectory.controls.size() == a.trajectory.controls.size();
  for (std::size_t k = 0; same && k < a.trajectory.controls.size(); ++k)
    same = (c.trajectory.controls[k] - a.trajectory.controls[k]).cwiseAbs().maxCoeff() == 0.0;
  EXPECT_FALSE(same) << "a different seed should give a different plan";
}

// The bicycle's trees are joined by the stop-and-go steering function (model/stop_and_go_steering.hpp): before
// it, no bicycle bridge had ever succeeded (0 of thousands of attempts on bugtrap). On our
// bugtrap, where the start is inside the trap and the backward tree fills the outside,
// bridges must succeed and the answers stay feasible; deterministic mode stays bit-for-bit.
// (As the paper's planner connects: every worker looks up its own new states, and all start
// at once. By default the forward tree grows as BOW's and mostly arrives first here.)
TEST(BowConnect, BicycleTreesAreJoinedByBridges) {
  const Problem p = load("bugtrap", "bicycle");
  const nlohmann::json params = {{"deterministic", true}, {"workers", 2}, {"backward_connects", false}, {"stagger_windows", 0}};
  int solved = 0, by_bridge = 0;
  long bridges = 0, bridge_steps = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const PlanResult r = run(p, "bowconnect", seed, params, 15.0);
    for (const auto& w : r.stats["workers"]) {
      bridges += w["bridges_solved"].get<long>();
      bridge_steps += w["bridge_steps"].get<long>();
    }
    if (!r.solved) continue;
    ++solved;
    by_bridge += r.stats.value("solution", "") == "bridge";
    const auto rep = check_feasibility(p, r.trajectory);
    EXPECT_TRUE(rep.ok) << (rep.reasons.empty() ? "" : rep.reasons.front());
  }
  EXPECT_GE(solved, 2);
  EXPECT_GE(by_bridge, 1);
  EXPECT_GT(bridges, 0);
  EXPECT_GT(bridge_steps, bridges);  // a bridge is steps long, and the stats count them
  const PlanResult a = run(p, "bowconnect", 2, params, 15.0), b = run(p, "bowconnect", 2, params, 15.0);
  ASSERT_EQ(a.solved, b.solved);
  ASSERT_EQ(a.trajectory.controls.size(), b.trajectory.controls.size());
  for (std::size_t k = 0; k < a.trajectory.controls.size(); ++k)
    ASSERT_EQ((a.trajectory.controls[k] - b.trajectory.controls[k]).cwiseAbs().maxCoeff(), 0.0) << k;
}

TEST(BowConnect, CancellationStopsPromptly) {
  // An unsolvable problem: the goal sits in a sealed box.
  const Problem p = test::make_problem(
      {{"map",
        {{"obstacles",
          {{{"type", "rect"}, {"min", {6, -2}}, {"max", {10, -1.6}}}, {{"type", "rect"}, {"min", {6, 1.6}}, {"max", {10, 2}}},
           {{"type", "rect"}, {"min", {6, -2}}, {"max", {6.4, 2}}}, {{"type", "rect"}, {"min", {9.6, -2}}, {"max", {10, 2}}}}}}},
       {"goal", {8, 0}},
       {"time_limit_s", 600.0}});
  std::atomic<bool> cancel{false};
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancel = true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult res = test::plan_with(p, "bowconnect", 1, 600, {}, {.cancel = &cancel});
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.join();
  EXPECT_FALSE(res.solved);
  EXPECT_EQ(res.message, "cancelled");
  EXPECT_LT(took, 5.0) << "cancellation is checked once per window";
}

TEST(BowConnect, AWorkerThatFindsNothingDoesNotStopTheOthers) {
  // The goal region is a pocket where backward trees cannot move (walls a hair beyond the
  // robot): backward workers fail every window, and the forward tree must still solve it.
  const Problem p = test::make_problem(
      {{"map", {{"obstacles", {{{"type", "rect"}, {"min", {4.6, -1}}, {"max", {6, -0.36}}},
                               {{"type", "rect"}, {"min", {4.6, 0.36}}, {"max", {6, 1}}},
                               {{"type", "rect"}, {"min", {5.36, -1}}, {"max", {6, 1}}}}}}},
       {"goal", {5, 0}},
       {"goal_radius", 0.3},
       {"time_limit_s", 20.0}});
  const PlanResult r = run(p, "bowconnect", 3, {{"workers", 4}, {"deterministic", true}}, 20.0);
  ASSERT_TRUE(r.solved) << r.message;
  EXPECT_TRUE(check_feasibility(p, r.trajectory).ok);
}

// A car at rest in a dead end facing its closed end (the shape of intel's start pocket):
// only a half turn at full lock gets it out. BOW's random candidates rarely draw the lock,
// the forward tree's window starts all retire, and it grows on by its lattice
// (lattice_frontier.hpp) instead of from its root alone. The defaults' per-heading room in
// full cells sometimes lets BOW find the turn before the tree stalls; without that room the
// tree always stalls, and the lattice must be what leaves.
TEST(BowConnect, AStalledCarTreeLeavesADeadEndByItsLattice) {
  const Problem p = test::make_problem(test::car_dead_end());
  // Without guidance, which leads a car out of this dead end by itself (its best-first
  // windows turn it round): the lattice is what is under test here.
  for (const nlohmann::json& extra : {nlohmann::json::object(), nlohmann::json{{"car_cell_cap_per_heading", 0}}}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      nlohmann::json params = {{"deterministic", true}, {"guidance", false}};
      params.update(extra);
      const PlanResult r = run(p, "bowconnect", seed, params, 20.0);
      ASSERT_TRUE(r.solved) << "seed " << seed << " " << extra.dump() << ": " << r.message;
      EXPECT_TRUE(check_feasibility(p, r.trajectory).ok) << seed;
      if (!extra.empty()) {
        EXPECT_GT(r.stats.at("workers").at(0).at("lattice_nodes").get<long>(), 0) << seed;
      }
    }
  }
}

// backward_share sets how many workers grow from the goal; at least one grows from the start.
TEST(BowConnect, BackwardShareSplitsTheWorkers) {
  const Problem p = test::make_problem({{"goal", {8, 3}}, {"time_limit_s", 10.0}});
  auto directions = [](const PlanResult& r) {
    std::vector<std::string> d;
    for (const auto& w : r.stats.at("workers")) d.push_back(w.at("direction").get<std::string>());
    return d;
  };
  const PlanResult race = run(p, "bowconnect", 2, {{"workers", 2}, {"backward_share", 0.0}, {"deterministic", true}, {"adaptive_split", false}});
  ASSERT_TRUE(race.solved) << race.message;
  EXPECT_TRUE(check_feasibility(p, race.trajectory).ok);
  EXPECT_EQ(directions(race), (std::vector<std::string>{"forward", "forward"}));
  const PlanResult paper = run(p, "bowconnect", 2, {{"workers", 3}, {"deterministic", true}, {"adaptive_split", false}});
  EXPECT_EQ(directions(paper), (std::vector<std::string>{"forward", "forward", "backward"}));
  const PlanResult all = run(p, "bowconnect", 2, {{"workers", 3}, {"backward_share", 1.0}, {"deterministic", true}, {"adaptive_split", false}});
  EXPECT_EQ(directions(all), (std::vector<std::string>{"forward", "backward", "backward"}));
  EXPECT_THROW(run(p, "bowconnect", 1, {{"backward_share", 1.5}}), InputError);
}

// The split found during the run (adaptive_split): on the same zigzag, the unicycle's trees
// meet but no pair is worth a bridge, and its backward worker turns forward; the bicycle's
// steering function joins pairs, and its backward tree stays and supplies the answer.
TEST(BowConnect, FindsOutDuringTheRunWhetherItsBackwardTreePays) {
  auto turned = [](const PlanResult& r) {
    int n = 0;
    for (const auto& w : r.stats.at("workers")) n += w.at("turned_forward_at_window").get<long>() >= 0;
    return n;
  };
  const nlohmann::json params = {{"deterministic", true}, {"workers", 2}, {"stagger_windows", 0}};
  // The unicycle's bridges never close, and on most seeds its backward worker turns forward
  // (on others its plan ends first, or pairs that pass the gate but not the sight check keep
  // it backward; which seeds depends on the build's floating point: seeds 1-5 turn 4 times in
  // Release, 3 times with the sanitizers).
  int uni_turned = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const PlanResult uni = run(load("narrow-passage-2", "unicycle"), "bowconnect", seed, params);
    ASSERT_TRUE(uni.solved) << uni.message;
    EXPECT_EQ(uni.stats.at("bridges_joined"), 0) << seed;
    EXPECT_LE(turned(uni), 1) << uni.stats.dump();
    uni_turned += turned(uni);
  }
  EXPECT_GE(uni_turned, 2);
  // The car's bridges close, its backward worker stays backward, and some answers go
  // through a bridge (others the forward tree finds first).
  int bridged = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const PlanResult car = run(load("narrow-passage-2", "bicycle"), "bowconnect", seed, params);
    ASSERT_TRUE(car.solved) << car.message;
    EXPECT_GT(car.stats.at("bridges_joined").get<long>(), 0) << seed;
    EXPECT_EQ(turned(car), 0) << seed;
    bridged += car.stats.at("solution") == "bridge";
  }
  EXPECT_GT(bridged, 0);
  // The turned worker races from the forward tree's best node (split_from_frontier): its tree
  // starts with that node's controls as a prefix, and an answer through it replays from the
  // start. Off, it starts at the start.
  const Problem np2 = load("narrow-passage-2", "unicycle");
  for (const bool frontier : {true, false}) {
    nlohmann::json split = params;
    split["split_from_frontier"] = frontier;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const PlanResult r = run(np2, "bowconnect", seed, split);
      ASSERT_TRUE(r.solved) << r.message;
      EXPECT_TRUE(check_feasibility(np2, r.trajectory).ok);
      for (const auto& w : r.stats.at("workers")) {
        if (w.at("turned_forward_at_window").get<long>() >= 0) {
          EXPECT_EQ(w.at("prefix_steps").get<long>() > 0, frontier) << seed;
        }
      }
    }
  }
  // Switched off, the unicycle's backward worker stays backward.
  nlohmann::json fixed = params;
  fixed["adaptive_split"] = false;
  EXPECT_EQ(turned(run(load("narrow-passage-2", "unicycle"), "bowconnect", 1, fixed)), 0);
}

// backward_connects: BOWConnect's forward tree is BOW's one tree, window for window. With the
// other workers held back for good (stagger_windows), a deterministic BOWConnect plan is BOW's
// plan, control for control; let them start and the backward worker does all the
// connecting, the forward one none.
TEST(BowConnect, ItsForwardTreeGrowsAsBowsOneTree) {
  auto same = [](const PlanResult& a, const PlanResult& b) {
    if (a.trajectory.controls.size() != b.trajectory.controls.size()) return false;
    for (std::size_t k = 0; k < a.trajectory.controls.size(); ++k)
      if ((a.trajectory.controls[k] - b.trajectory.controls[k]).cwiseAbs().maxCoeff() != 0.0) return false;
    return true;
  };
  for (const std::string model : {"unicycle", "bicycle"}) {
    const Problem p = load("bugtrap", model);
    const PlanResult bow = run(p, "bow", 3, {{"deterministic", true}}, 30.0);
    const PlanResult alone = run(p, "bowconnect", 3, {{"deterministic", true}, {"stagger_windows", 100000}}, 30.0);
    ASSERT_TRUE(bow.solved) << bow.message;
    ASSERT_TRUE(alone.solved) << alone.message;
    EXPECT_TRUE(same(bow, alone)) << model;
    EXPECT_EQ(alone.stats["workers"][1]["windows"], 0) << model;
  }
  const Problem car = load("bugtrap", "bicycle");
  const PlanResult both = run(car, "bowconnect", 1, {{"deterministic", true}, {"stagger_windows", 0}}, 30.0);
  ASSERT_TRUE(both.solved) << both.message;
  const auto& workers = both.stats["workers"];
  EXPECT_EQ(workers[0]["direction"], "forward");
  EXPECT_EQ(workers[0]["connection_attempts"], 0);
  EXPECT_GT(workers[1]["connection_attempts"].get<long>(), 0) << both.stats.dump();
  EXPECT_TRUE(check_feasibility(car, both.trajectory).ok);
  // Off, the forward worker looks up its own new states (the paper's way).
  const PlanResult paper = run(car, "bowconnect", 1, {{"deterministic", true}, {"backward_connects", false}, {"stagger_windows", 0}}, 30.0);
  ASSERT_TRUE(paper.solved) << paper.message;
  EXPECT_GT(paper.stats["workers"][0]["connection_attempts"].get<long>() + paper.stats["workers"][0]["gate_rejections"].get<long>(), 0)
      << paper.stats.dump();
}

// stagger_windows: the other workers start once worker 0 has run that many windows, in
// deterministic mode as in threads; a problem solved sooner never makes them (no tree, no
// root: the plan costs what BOW's does), and its stats still list them.
TEST(BowConnect, OtherWorkersStartAfterTheStagger) {
  struct FirstWindows : PlanObserver {
    std::mutex m;
    std::vector<int> order;  // worker of each window, in order
    bool wants_windows() const override { return true; }
    void on_window(const WindowEvent& e) override {
      std::lock_guard lock(m);
      order.push_back(e.worker);
    }
  };
  const Problem p = load("bugtrap", "unicycle");
  for (const int stagger : {0, 12}) {
    FirstWindows seen;
    const PlanResult r = test::plan_with(p, "bowconnect", 4, 30.0,
                                         // stagger 0 starts every worker at once, whatever stagger_stall says
                                         {{"deterministic", true}, {"stagger_windows", stagger}, {"stagger_stall", stagger == 0 ? 10 : 0}},
                                         test::Watch{&seen});
    ASSERT_TRUE(r.solved) << r.message;
    const auto first_other = std::find_if(seen.order.begin(), seen.order.end(), [](int w) { return w != 0; });
    ASSERT_NE(first_other, seen.order.end());
    EXPECT_EQ(first_other - seen.order.begin(), stagger == 0 ? 1 : stagger) << stagger;
  }
  const PlanResult threads = run(p, "bowconnect", 4, {{"stagger_windows", 100000}}, 30.0);
  ASSERT_TRUE(threads.solved) << threads.message;
  ASSERT_EQ(threads.stats["workers"].size(), 2u);
  EXPECT_EQ(threads.stats["workers"][1]["windows"], 0);
  EXPECT_EQ(threads.stats["workers"][1]["tree_size"], 0);
  EXPECT_EQ(threads.stats["workers"][1]["direction"], "backward");
  EXPECT_TRUE(check_feasibility(p, threads.trajectory).ok);
}

// stagger_stall: past the stagger the others join only once worker 0 stops progressing on the
// field. Through the forest it does not stop, so they are never made; before office's doors it
// does (seeds 1-4; asked of most seeds, not each, since the sanitizers' build rounds otherwise).
// Without guided_streak, which makes the first tree stall less (so the others join less).
TEST(BowConnect, OtherWorkersWaitForTheFirstToStall) {
  auto joined = [](const std::string& map, int stall) {
    const Problem p = load(map, "unicycle");
    int n = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const PlanResult r = run(p, "bowconnect", seed,
                               {{"deterministic", true}, {"stagger_windows", 1}, {"stagger_stall", stall}, {"guided_streak", 0.0}}, 30.0);
      EXPECT_TRUE(r.solved) << r.message;
      EXPECT_TRUE(check_feasibility(p, r.trajectory).ok);
      n += r.stats["workers"][1]["windows"].get<long>() > 0 ? 1 : 0;
    }
    return n;
  };
  EXPECT_EQ(joined("forest", 0), 4);
  EXPECT_LE(joined("forest", 10), 1);
  EXPECT_GE(joined("office", 10), 3);
}

// guided_streak: a guided window that advanced the tree's front is followed by another, so
// where the field's way is open (the forest) fewer windows explore; and the streak ends where
// the front stops, even when each window gains on its own node: on office (seed 8) the
// windows from one node looped back beside it, each gaining on it, and a streak judged that
// way never ended (9,000 windows in a second, no solution).
TEST(BowConnect, GuidedStreakFollowsTheFieldUntilTheFrontStops) {
  const Problem forest = load("forest", "unicycle");
  auto exploring = [&](double streak) {
    long n = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const PlanResult r = run(forest, "bow", seed, {{"deterministic", true}, {"guided_streak", streak}}, 30.0);
      EXPECT_TRUE(r.solved) << r.message;
      EXPECT_TRUE(check_feasibility(forest, r.trajectory).ok);
      const auto& w = r.stats["workers"][0];
      n += w["windows"].get<long>() - w["guided_windows"].get<long>();
    }
    return n;
  };
  EXPECT_LT(2 * exploring(0.5), exploring(0.0));

  const Problem office = load("office", "unicycle");
  const PlanResult r = run(office, "bowconnect", 8, {{"deterministic", true}, {"guided_streak", 0.5}}, 30.0);
  ASSERT_TRUE(r.solved) << r.message;
  EXPECT_TRUE(check_feasibility(office, r.trajectory).ok);
  EXPECT_LT(r.stats["workers"][0]["windows"].get<long>(), 2000);
}

TEST(BowConnect, UnknownPlannerAndBadParamsAreInputErrors) {
  const Problem p = test::make_problem({});
  EXPECT_THROW(run(p, "rrt*", 1), InputError);
  EXPECT_THROW(run(p, "bowconnect", 1, {{"workers", 1000}}), InputError);
  EXPECT_THROW(run(p, "bowconnect", 1, {{"window_s", "long"}}), InputError);
}

}  // namespace
}  // namespace bowc
