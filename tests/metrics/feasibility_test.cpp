// Our checker and the independent Python checker agree on random trajectories of every
// model: both accept honest replays, both reject tampered ones.
#include <cstdlib>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "core/trajectory.hpp"
#include "io/trajectory_json.hpp"
#include "metrics/feasibility.hpp"
#include "metrics/trajectory_metrics.hpp"
#include "support/problem_builder.hpp"
#include "support/test_paths.hpp"

namespace bowc {
namespace {

nlohmann::json open_map(int dim) {
  if (dim == 3)
    return {{"dimension", 3}, {"bounds", {{"min", {-40, -40, -40}}, {"max", {40, 40, 40}}}},
            {"obstacles", {{{"type", "box"}, {"min", {30, 30, 30}}, {"max", {31, 31, 31}}}}}};
  return {{"dimension", 2}, {"bounds", {{"min", {-40, -40}}, {"max", {40, 40}}}},
          {"obstacles", {{{"type", "circle"}, {"center", {35, 35}}, {"radius", 1.0}}}}};
}

struct Case {
  Problem problem;
  Trajectory traj;
  nlohmann::json problem_json;  // what the problem was made from, for the Python checker
};

// A random control sequence (piecewise constant, often saturating) replayed from rest; the
// goal is put where it ends so that the trajectory is feasible by construction.
Case random_case(const std::string& model, std::mt19937_64& rng, int steps) {
  const int dim = model == "quadrotor" ? 3 : 2;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> start = dim == 3 ? std::vector<double>{1.0, -2.0, 0.5, 0.3} : std::vector<double>{1.0, -2.0, 0.3};
  nlohmann::json pj = {{"map", open_map(dim)}, {"model", model}, {"start", start}, {"goal", std::vector<double>(dim, 0.0)}};
  if (model == "bicycle") pj["limits"] = {{"bicycle", {{"wheelbase", 0.5}}}};
  Problem p = test::make_problem(pj);
  std::vector<Control> controls;
  Control z(p.model->control_dim());
  for (int k = 0; k < steps; ++k) {
    if (k % 8 == 0)
      for (int i = 0; i < z.size(); ++i) z[i] = unit(rng) < 0.3 ? std::round(unit(rng)) : unit(rng);
    controls.push_back(p.model->control_from_unit(z));
  }
  Trajectory t = replay(*p.model, p.start_state(), controls);
  t.solved = true;
  t.planner = "test";
  const Vec3 end = p.model->position(t.states.back());
  pj["goal"] = std::vector<double>(end.data(), end.data() + dim);
  p = test::make_problem(pj);
  return {std::move(p), std::move(t), test::problem_json(pj)};
}

int run_verifier(const Case& c, const std::string& tag) {
  auto v = test::verifier();
  const auto dir = test::temp_dir(tag);
  std::ofstream(dir / "problem.json") << c.problem_json.dump();
  std::ofstream(dir / "traj.json") << to_json(c.traj).dump();
  const std::string cmd = v->string() + " " + (dir / "problem.json").string() + " " + (dir / "traj.json").string() +
                          " > " + (dir / "out.json").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::filesystem::remove_all(dir);
  return WEXITSTATUS(rc);
}

TEST(Feasibility, RandomReplaysPassBothCheckers) {
  std::mt19937_64 rng(2024);
  const bool have_verifier = test::verifier().has_value();
  for (const std::string model : {"unicycle", "bicycle", "quadrotor"}) {
    for (int run = 0; run < 4; ++run) {
      const Case c = random_case(model, rng, 60 + 20 * run);
      const auto rep = check_feasibility(c.problem, c.traj);
      EXPECT_TRUE(rep.ok) << model << ": " << (rep.reasons.empty() ? "" : rep.reasons.front());
      if (have_verifier) {
        EXPECT_EQ(run_verifier(c, "feas-ok"), 0) << model << " run " << run;
      }
    }
  }
  if (!have_verifier) GTEST_SKIP() << "verify_traj.py or Debian python3 with numpy/yaml/PIL not available";
}

TEST(Feasibility, TamperedTrajectoriesFailBothCheckers) {
  std::mt19937_64 rng(99);
  const bool have_verifier = test::verifier().has_value();
  for (const std::string model : {"unicycle", "bicycle", "quadrotor"}) {
    const Case base = random_case(model, rng, 80);
    std::vector<std::pair<std::string, Case>> bad;
    {
      Case c = base;  // a jump in one state
      c.traj.states[40][0] += 1e-3;
      bad.emplace_back("state jump", c);
    }
    {
      Case c = base;  // a control outside its bounds, states replayed honestly
      c.traj.controls[10][0] = c.problem.model->control_upper()[0] * 1.5;
      c.traj = replay(*c.problem.model, c.problem.start_state(), c.traj.controls);
      c.traj.solved = true;
      bad.emplace_back("control bound", c);
    }
    {
      Case c = base;  // ends outside the goal region: cut to its first 20 steps
      c.traj.states.resize(21);
      c.traj.controls.resize(20);
      bad.emplace_back("goal", c);
    }
    {
      Case c = base;  // not at rest at the start
      c.traj.states[0][c.problem.model->velocity_indices()[0]] = 0.1;
      bad.emplace_back("rest", c);
    }
    for (const auto& [what, c] : bad) {
      const auto rep = check_feasibility(c.problem, c.traj);
      EXPECT_FALSE(rep.ok) << model << " " << what;
      if (have_verifier) {
        EXPECT_NE(run_verifier(c, "feas-bad"), 0) << model << " " << what;
      }
    }
  }
}

TEST(Feasibility, CollisionIsRejected) {
  // Drive straight at 1 m/s through a wall at x = 3.
  nlohmann::json pj = test::problem_json(
      {{"map", {{"obstacles", {{{"type", "rect"}, {"min", {3.0, -2.0}}, {"max", {3.2, 2.0}}}}}}}, {"goal", {1, 0}}});
  Problem p = test::make_problem(pj);
  std::vector<Control> controls(80, Control(Eigen::Vector2d(1.0, 0.0)));
  Trajectory t = replay(*p.model, p.start_state(), controls);
  t.solved = true;
  const Vec3 end = p.model->position(t.states.back());
  pj["goal"] = {end[0], end[1]};
  p = test::make_problem(pj);
  const auto rep = check_feasibility(p, t);
  ASSERT_FALSE(rep.ok);
  EXPECT_NE(rep.reasons.front().find("collision"), std::string::npos) << rep.reasons.front();
}

TEST(TrajectoryMetrics, StraightLineAtConstantSpeed) {
  // A post whose edge is 0.8 m from the path's end at (1, 0).
  Problem p = test::make_problem(
      {{"goal", {1, 0}}, {"map", {{"obstacles", {{{"type", "circle"}, {"center", {1.0, 1.3}}, {"radius", 0.5}}}}}}});
  // Positions 0, 0.1, 0.2, ... along x: length 1, duration 1, speed 1, zero jerk.
  Trajectory t;
  for (int k = 0; k <= 10; ++k) {
    State s = State::Zero(5);
    s[0] = 0.1 * k;
    s[3] = 1.0;
    t.states.push_back(s);
  }
  const auto m = compute_metrics(t, *p.model, *p.world, p.robot_radius);
  EXPECT_NEAR(m.length_m, 1.0, 1e-12);
  EXPECT_NEAR(m.duration_s, 1.0, 1e-12);
  EXPECT_NEAR(m.avg_speed, 1.0, 1e-12);
  EXPECT_NEAR(m.avg_jerk, 0.0, 1e-6);
  // Nearest: the post, 1.3 - 0.5 = 0.8 m from (1, 0), less the robot's 0.3 m.
  EXPECT_NEAR(m.min_clearance_m, 0.5, 1e-9);
}

TEST(TrajectoryMetrics, JerkIsTheMeanNormOfTheThirdDifference) {
  Problem p = test::make_problem({{"goal", {1, 0}}});
  // x = t^3 sampled at dt: the third difference of t^3 is 6 dt^3, so jerk is exactly 6.
  Trajectory t;
  for (int k = 0; k <= 20; ++k) {
    State s = State::Zero(5);
    const double tt = 0.1 * k;
    s[0] = tt * tt * tt / 10.0;
    t.states.push_back(s);
  }
  const auto m = compute_metrics(t, *p.model, *p.world, p.robot_radius);
  EXPECT_NEAR(m.avg_jerk, 0.6, 1e-9);
}

}  // namespace
}  // namespace bowc
