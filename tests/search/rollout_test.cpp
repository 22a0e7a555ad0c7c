// A rollout (search/rollout.hpp) cut short and then extended is the rollout of the longer
// horizon, state for state: the lattice checks a piece's bins before it pays for the
// lookahead (search/lattice_frontier.hpp), and must grow exactly the tree it grew before.
#include <gtest/gtest.h>

#include "search/rollout.hpp"
#include "support/problem_builder.hpp"
#include "util/rng.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {
namespace {

void expect_same(const Rollout& a, const Rollout& b, const std::string& what) {
  ASSERT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.collided, b.collided) << what;
  EXPECT_EQ(a.cut, b.cut) << what;
  EXPECT_EQ(a.cut_distance, b.cut_distance) << what;
  EXPECT_EQ(a.min_margin, b.min_margin) << what;
  for (int k = 0; k <= a.steps; ++k)
    ASSERT_EQ((a.states[static_cast<std::size_t>(k)] - b.states[static_cast<std::size_t>(k)]).cwiseAbs().maxCoeff(), 0.0)
        << what << ", state " << k;
  for (int k = 0; k < a.steps; ++k)
    ASSERT_EQ((a.controls[static_cast<std::size_t>(k)] - b.controls[static_cast<std::size_t>(k)]).cwiseAbs().maxCoeff(), 0.0)
        << what << ", control " << k;
}

// Forward and backward, on the dead end (where many candidates hit a wall, some within the
// first steps and some only in the lookahead), with and without a field, split anywhere.
TEST(Rollout, CutShortThenExtendedIsTheLongerRollout) {
  const Problem p = test::make_problem(test::car_dead_end());
  const CostToGo field(*p.world, p.goal, p.goal_radius, p.robot_radius, nullptr);
  const int steps = 30, required = 27;
  Rng rng(7);
  int collided = 0, free = 0;
  for (const Direction dir : {Direction::Forward, Direction::Backward})
    for (const CostToGo* f : {static_cast<const CostToGo*>(nullptr), &field})
      for (int trial = 0; trial < 40; ++trial) {
        const Control z = p.model->sample_unit(rng);
        const State from = p.start_state();
        Rollout whole(steps), split(steps);
        RolloutCounters cw, cs;
        roll_out(p, dir, from, z, steps, required, p.robot_radius, p.goal, whole, cw, f);
        (whole.collided ? collided : free) += 1;
        for (int first = 1; first < steps; first += 4) {
          roll_out(p, dir, from, z, first, required, p.robot_radius, p.goal, split, cs, f);
          extend_roll_out(p, dir, z, steps, required, p.robot_radius, p.goal, split, cs, f);
          expect_same(whole, split, "trial " + std::to_string(trial) + ", split at " + std::to_string(first));
        }
      }
  // Both kinds were exercised.
  EXPECT_GT(collided, 10);
  EXPECT_GT(free, 10);
}

}  // namespace
}  // namespace bowc
