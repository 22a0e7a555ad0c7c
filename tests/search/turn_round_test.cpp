// Turning round by steering (search/turn_round.hpp): out of unicycle1_v1's kink pocket in one
// bridge that is the model's own replay, within its limits, sweeping no wall, ending at a pose
// that faces the field's way ahead; nothing when no pose may be tried, or none is free.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/robot_checks.hpp"
#include "io/dynobench_problem.hpp"
#include "search/planner_params.hpp"
#include "search/turn_round.hpp"
#include "support/test_paths.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {
namespace {

struct Kink {
  Problem problem;
  double radius;
  std::unique_ptr<CostToGo> field;
};

std::optional<Kink> kink() {
  const auto root = test::dynobench_dir();
  if (!root) return std::nullopt;
  Kink k{read_dynobench_problem(*root / "envs" / "unicycle1_v1" / "kink_0.yaml").problem, 0.0, nullptr};
  k.radius = k.problem.robot_radius + BowParams{}.safety_margin;
  k.field = std::make_unique<CostToGo>(*k.problem.world, k.problem.goal, k.problem.goal_radius, k.radius);
  return k;
}

TEST(TurnRound, SteersOutOfAPocketThatOnlyAUTurnLeaves) {
  const auto k = kink();
  if (!k) GTEST_SKIP() << "../shared/dynobench is absent";
  const Problem& p = k->problem;
  const MotionModel& m = *p.model;
  const State start = p.start_state();
  // The start faces north, the way out is south: more than a right angle away.
  const Vec3 at = m.position(start);
  const Vec3 way = k->field->ahead(at, 0.75) - at;
  ASSERT_GT(std::abs(std::remainder(std::atan2(way[1], way[0]) - start[2], 2.0 * std::numbers::pi)),
            0.5 * std::numbers::pi);

  BridgeCounters counters;
  const auto r = turn_round(p, *m.steering(), *k->field, start, k->radius, 0.75, counters);
  ASSERT_TRUE(r.has_value());
  EXPECT_GE(r->tried, 1);
  EXPECT_LE(r->tried, TurnRoundLimits{}.max_tries);
  const Bridge& b = r->bridge;
  ASSERT_EQ(b.states.size(), b.controls.size() + 1);
  ASSERT_EQ(b.states.front(), start);
  for (std::size_t i = 0; i < b.controls.size(); ++i) {
    EXPECT_TRUE(m.control_within_bounds(b.controls[i], 1e-9)) << i;
    EXPECT_EQ(m.step(b.states[i], b.controls[i]), b.states[i + 1]) << i;  // the model's own replay
  }
  EXPECT_TRUE(robot_path_free(p, b.states, k->radius));
  // It has turned round: the end faces within a right angle of the field's way there.
  const State& end = b.states.back();
  const Vec3 there = m.position(end);
  const Vec3 on = k->field->ahead(there, 0.75) - there;
  EXPECT_LT(std::abs(std::remainder(std::atan2(on[1], on[0]) - end[2], 2.0 * std::numbers::pi)),
            0.5 * std::numbers::pi);
}

TEST(TurnRound, NothingWhenNoPoseMayBeTriedOrNoneIsInReach) {
  const auto k = kink();
  if (!k) GTEST_SKIP() << "../shared/dynobench is absent";
  const Problem& p = k->problem;
  const State start = p.start_state();
  BridgeCounters counters;
  EXPECT_FALSE(turn_round(p, *p.model->steering(), *k->field, start, k->radius, 0.75, counters, {.max_tries = 0}));
  // Within 0.3 m of the start no pose is far enough round to be steered to free.
  EXPECT_FALSE(turn_round(p, *p.model->steering(), *k->field, start, k->radius, 0.75, counters,
                          {.reach = 0.3, .spacing = 0.1}));
}

}  // namespace
}  // namespace bowc
