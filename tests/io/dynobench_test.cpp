// Dynobench's files: every problem read (or refused with its reason), their reference
// solutions accepted by their rules with the goal distances they record, tampered ones
// refused, our written solutions read back as written, and the full-state goal's tolerance.
// Skipped when ../shared/dynobench is absent (it is benchmark data, not ours to ship).
#include <cmath>
#include <fstream>
#include <numbers>

#include <unistd.h>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "io/dynobench_problem.hpp"
#include "io/dynobench_solution.hpp"
#include "io/problem.hpp"
#include "metrics/dynobench_rules.hpp"
#include "metrics/feasibility.hpp"
#include "model/steering.hpp"
#include "support/test_paths.hpp"
#include "util/input_error.hpp"

namespace bowc {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> problem_files(const fs::path& root) {
  std::vector<fs::path> out;
  for (const auto& system : fs::directory_iterator(root / "envs"))
    for (const auto& f : fs::directory_iterator(system.path()))
      if (f.path().extension() == ".yaml") out.push_back(f.path());
  std::sort(out.begin(), out.end());
  return out;
}

fs::path reference_of(const fs::path& root, const fs::path& problem) {
  return root / "reference" / problem.parent_path().filename() / problem.stem() / "idbastar_v0_solution_v0.yaml";
}

TEST(Dynobench, ReadsEveryProblemOrSaysWhyNot) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  int read = 0;
  for (const fs::path& f : problem_files(*root)) {
    ASSERT_TRUE(is_dynobench_problem(f)) << f;
    const std::string system = f.parent_path().filename().string();
    const bool quad = system == "quad2d_v0";
    const DynobenchProblem d = read_dynobench_problem(f);
    EXPECT_DOUBLE_EQ(d.dt, quad ? 0.01 : 0.1) << f;
    EXPECT_DOUBLE_EQ(d.problem.model->dt(), d.dt) << f;
    const Problem& p = d.problem;
    EXPECT_EQ(p.model->name(), system);
    ASSERT_TRUE(p.start_full && p.goal_state && p.footprint) << f;
    const YAML::Node y = YAML::LoadFile(f.string());
    for (int i = 0; i < p.model->state_dim(); ++i) {
      EXPECT_DOUBLE_EQ((*p.start_full)[i], y["robots"][0]["start"][i].as<double>()) << f;
      EXPECT_DOUBLE_EQ(p.goal_state->state[i], y["robots"][0]["goal"][i].as<double>()) << f;
    }
    EXPECT_EQ(d.scene.obstacles.size(), y["environment"]["obstacles"].size());
    EXPECT_DOUBLE_EQ(p.goal_state->tolerance, 0.03);
    EXPECT_EQ(p.footprint->parts().size(), system == "car1_v0" ? 2u : 1u) << f;
    EXPECT_DOUBLE_EQ(p.footprint->parts()[0].length, quad ? 0.6 : 0.5);
    EXPECT_DOUBLE_EQ(p.footprint->parts()[0].width, quad ? 0.2 : 0.25);
    // load_problems recognises the file by its content, as the CLI's plan and check do.
    ProblemOptions po;
    const LoadedProblems loaded = load_problems(f, po);
    ASSERT_EQ(loaded.problems.size(), 1u);
    EXPECT_EQ(loaded.json.front()["model"], system);
    ++read;
  }
  EXPECT_EQ(read, 18);
}

// A model file whose dt is not the step of our model of that system is refused by name.
TEST(Dynobench, AModelFileWithAnotherDtIsRefused) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const fs::path dir = fs::temp_directory_path() / ("bowc_dyno_dt_" + std::to_string(::getpid()));
  fs::create_directories(dir / "envs" / "quad2d_v0");
  fs::create_directories(dir / "models");
  fs::copy_file(*root / "envs" / "quad2d_v0" / "empty_0.yaml", dir / "envs" / "quad2d_v0" / "empty_0.yaml");
  {
    YAML::Node m = YAML::LoadFile((*root / "models" / "quad2d_v0.yaml").string());
    m["dt"] = 0.05;
    std::ofstream(dir / "models" / "quad2d_v0.yaml") << m;
  }
  try {
    read_dynobench_problem(dir / "envs" / "quad2d_v0" / "empty_0.yaml");
    ADD_FAILURE() << "a dt of 0.05 s should be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "quad2d_v0.yaml: dt");
    EXPECT_NE(std::string(e.what()).find("steps at 0.01"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Dynobench, TheirReferenceSolutionsPassTheirRulesWithTheGoalDistancesTheyRecord) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  int checked = 0;
  for (const fs::path& f : problem_files(*root)) {
    const DynobenchProblem d = read_dynobench_problem(f);
    const fs::path ref = reference_of(*root, f);
    const DynobenchSolution s = read_dynobench_solution(ref, *d.problem.model);
    const DynobenchVerdict v = check_dynobench_rules(d.problem, d.scene, s.states, s.actions);
    EXPECT_TRUE(v.accepted) << f << ": " << (v.reasons.empty() ? "" : v.reasons.front());
    // Their stored states have six significant digits, so the distances agree to about that.
    const YAML::Node y = YAML::LoadFile(ref.string());
    EXPECT_NEAR(v.goal_distance, y["goal_distance"].as<double>(), 2e-5) << f;
    EXPECT_LT(v.max_jump, 1e-4) << f;
    EXPECT_EQ(v.max_collision, 0.0) << f;
    // Ours are stricter: six printed digits are not an exact replay.
    Trajectory t;
    t.solved = true;
    t.states = s.states;
    t.controls = s.actions;
    EXPECT_FALSE(check_feasibility(d.problem, t).ok) << f;
    ++checked;
  }
  EXPECT_EQ(checked, 18);
}

TEST(Dynobench, TamperedSolutionsAreRefused) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const fs::path f = *root / "envs" / "unicycle1_v0" / "bugtrap_0.yaml";
  const DynobenchProblem d = read_dynobench_problem(f);
  const DynobenchSolution s = read_dynobench_solution(reference_of(*root, f), *d.problem.model);
  ASSERT_TRUE(check_dynobench_rules(d.problem, d.scene, s.states, s.actions).accepted);

  DynobenchSolution nudged = s;
  nudged.states[40][1] += 0.05;  // a state off its Euler step
  DynobenchVerdict v = check_dynobench_rules(d.problem, d.scene, nudged.states, nudged.actions);
  EXPECT_FALSE(v.accepted);
  EXPECT_GT(v.max_jump, 0.04);

  DynobenchSolution fast = s;
  fast.actions[10][0] = 0.52;  // past v_max 0.5 by more than 0.01 (states replayed so only the bound fails)
  for (std::size_t k = 10; k < fast.actions.size(); ++k) fast.states[k + 1] = d.problem.model->step(fast.states[k], fast.actions[k]);
  v = check_dynobench_rules(d.problem, d.scene, fast.states, fast.actions);
  EXPECT_FALSE(v.accepted);
  EXPECT_NEAR(v.u_bound_distance, 0.02, 1e-12);

  DynobenchSolution short_of_goal = s;
  short_of_goal.states.pop_back();
  short_of_goal.actions.pop_back();
  short_of_goal.states.pop_back();
  short_of_goal.actions.pop_back();
  EXPECT_FALSE(check_dynobench_rules(d.problem, d.scene, short_of_goal.states, short_of_goal.actions).accepted);

  DynobenchSolution into_wall = s;  // the footprint shifted into the trap's wall (x 4.4-4.6)
  for (auto& st : into_wall.states) st[0] = 4.35;
  v = check_dynobench_rules(d.problem, d.scene, into_wall.states, into_wall.actions);
  EXPECT_GT(v.max_collision, 0.01);
}

TEST(Dynobench, AWrittenSolutionReadsBackAsWritten) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const fs::path f = *root / "envs" / "car1_v0" / "kink_0.yaml";
  const DynobenchProblem d = read_dynobench_problem(f);
  const MotionModel& m = *d.problem.model;
  // Their controls replayed by our model from the start: an exact trajectory whose angles leave [-pi, pi).
  const DynobenchSolution ref = read_dynobench_solution(reference_of(*root, f), m);
  std::vector<Control> controls;
  for (const Control& u : ref.actions) controls.push_back(u.cwiseMax(m.control_lower()).cwiseMin(m.control_upper()));
  Trajectory t = replay(m, d.problem.start_state(), controls);
  t.solved = true;
  const fs::path out = test::temp_dir("dynobench_write") / "solution.yaml";
  std::ofstream(out) << dynobench_solution_yaml(t, m);
  const DynobenchSolution back = read_dynobench_solution(out, m);
  ASSERT_EQ(back.states.size(), t.states.size());
  ASSERT_EQ(back.actions.size(), t.controls.size());
  for (std::size_t k = 0; k < t.states.size(); ++k) {
    EXPECT_LT(state_distance(m, back.states[k], t.states[k]), 1e-15) << k;
    for (int a : {2, 3}) EXPECT_LT(std::abs(back.states[k][a]), std::numbers::pi + 1e-12);  // wrapped
  }
  for (std::size_t k = 0; k < t.controls.size(); ++k) EXPECT_EQ(back.actions[k], t.controls[k]) << k;
  EXPECT_DOUBLE_EQ(YAML::LoadFile(out.string())["cost"].as<double>(), 0.1 * static_cast<double>(t.controls.size()));
  EXPECT_TRUE(check_dynobench_rules(d.problem, d.scene, back.states, back.actions).max_jump < 1e-12);
}

TEST(Dynobench, AGoalStateIsReachedAtItsToleranceAndNotJustPast) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const DynobenchProblem d = read_dynobench_problem(*root / "envs" / "unicycle2_v0" / "kink_0.yaml");
  const MotionModel& m = *d.problem.model;
  const GoalState& g = *d.problem.goal_state;
  // weights [1, 0.5, 0.25, 0.25] over position, heading, speed, yaw rate
  State s = g.state;
  s[0] += 0.01;                  // 0.01
  s[2] += 0.02 + 2 * std::numbers::pi;  // 0.01, a turn away
  s[3] += 0.02;                  // 0.005
  s[4] -= 0.02;                  // 0.005
  EXPECT_NEAR(weighted_distance(m, g.weights, s, g.state), 0.03, 1e-12);
  GoalState at = g;
  at.tolerance = weighted_distance(m, g.weights, s, g.state);
  EXPECT_TRUE(reaches(m, at, s));
  s[0] += 1e-9;
  EXPECT_FALSE(reaches(m, at, s));
}

}  // namespace
}  // namespace bowc
