// One BOW window (search/bow_window.hpp) with aim_first: in open space a guided window
// commits the model's aimed candidate after one rollout; where the aim is blocked, or a car
// has no room to aim, it optimises over its whole sample budget as without it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <utility>

#include "search/bow_window.hpp"
#include "support/problem_builder.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {
namespace {

struct Window {
  explicit Window(Problem p) : problem(std::move(p)) {}
  Problem problem;
  BowParams params;
  std::shared_ptr<const CostToGo> field;
  std::optional<BowWindow> window;
  WindowStats stats;
  WindowResult result;
  State start;
};

// Runs one guided window from the problem's start pose (at `speed` along its heading),
// judged on the field to the goal and steering at `target` (default: the field's way ahead,
// 1.5 m along it).
void run_guided(Window& w, std::optional<Vec3> target = std::nullopt, double speed = 0.0) {
  const Problem& p = w.problem;
  const double radius = p.robot_radius + w.params.safety_margin;
  w.field = std::make_shared<const CostToGo>(*p.world, p.goal, p.goal_radius, radius);
  w.window.emplace(p, w.params, Direction::Forward, radius);
  State start = p.start_state();
  const auto v = p.model->velocity_indices();
  if (p.model->position_dim() == 3) {
    start[v[0]] = speed * std::cos(start[p.model->heading_index()]);
    start[v[1]] = speed * std::sin(start[p.model->heading_index()]);
  } else {
    start[v[0]] = speed;
  }
  w.start = start;
  if (!target) target = w.field->ahead(p.model->position(start), 1.5);
  Rng rng(1);
  w.result = w.window->run(start, *target, rng, w.stats, nullptr, 0, 1e-9, w.field.get());
}

const int kBudget = BowParams{}.initial_samples + BowParams{}.bo_samples;

TEST(BowWindow, InOpenSpaceCommitsItsAimedCandidateAfterOneRollout) {
  for (const std::string model : {"unicycle", "bicycle", "quadrotor"}) {
    nlohmann::json patch = {{"model", model}, {"goal", {8, 1}}};
    if (model == "quadrotor")
      patch = {{"model", model}, {"map", {{"dimension", 3}, {"bounds", {{"min", {-20, -20, 0}}, {"max", {20, 20, 4}}}}}},
               {"start", {0, 0, 1, 0}}, {"goal", {8, 1, 1.5}}};
    Window w{test::make_problem(patch)};
    run_guided(w, std::nullopt, 0.8);  // under way, as most window starts are
    ASSERT_TRUE(w.result.ok) << model;
    EXPECT_EQ(w.stats.aimed_commits, 1) << model;
    EXPECT_EQ(w.stats.rollout.rollouts, 1) << model;
    EXPECT_EQ(w.stats.gp_evaluations, 0) << model;
    // A second's motion brought it most of a second's travel nearer the goal.
    const Rollout& r = w.window->rollout(w.result.chosen);
    const Vec3 end = w.problem.model->position(r.states[static_cast<std::size_t>(w.result.commit)]);
    EXPECT_LT(w.field->at(end), w.field->at(w.problem.model->position(w.start)) - 0.6) << model;

    Window off{test::make_problem(patch)};
    off.params.aim_first = false;
    run_guided(off, std::nullopt, 0.8);
    EXPECT_EQ(off.stats.aimed_commits, 0) << model;
    EXPECT_EQ(off.stats.rollout.rollouts, kBudget) << model;
  }
}

TEST(BowWindow, AnAimIntoAWallFallsBackOnTheOptimisation) {
  // A wall 1 m ahead with its gap far to the side, the target straight through it.
  Window w{test::make_problem({{"goal", {4, 0}},
                               {"map", {{"obstacles", {{{"type", "rect"}, {"min", {0.9, -4}}, {"max", {1.3, 4}}}}}}}})};
  run_guided(w, Vec3(3.0, 0.0, 0.0));
  EXPECT_EQ(w.stats.aimed_commits, 0);
  EXPECT_EQ(w.stats.rollout.rollouts, kBudget);
}

TEST(BowWindow, ACarAimsOnlyWithRoomToTurn) {
  // A corridor 0.9 m wide (the car's disc 0.6 m): the clearance beyond its radius, 0.15 m, is
  // under a quarter of its 0.82 m turning radius, so it does not aim there; with aim_room 0
  // it does.
  const nlohmann::json patch = {{"model", "bicycle"}, {"robot_radius", 0.3}, {"goal", {8, 0}},
                                {"map", {{"obstacles", {{{"type", "rect"}, {"min", {-5, 0.45}}, {"max", {15, 1}}},
                                                         {{"type", "rect"}, {"min", {-5, -1}}, {"max", {15, -0.45}}}}}}}};
  Window w{test::make_problem(patch)};
  run_guided(w);
  EXPECT_EQ(w.stats.aimed_commits, 0);
  EXPECT_EQ(w.stats.rollout.rollouts, kBudget);
  Window room{test::make_problem(patch)};
  room.params.aim_room = 0.0;
  run_guided(room);
  EXPECT_EQ(room.stats.aimed_commits, 1);
}

}  // namespace
}  // namespace bowc
