// Steering along Dubins paths, solved on the model's own steps (model/dubins_steering.hpp,
// model/segment_shooting.hpp): the replay lands on the target in every component, within
// bounds and forwards, or the steering says it cannot.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "model/model_registry.hpp"
#include "model/steering.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

State pose(double x, double y, double th) { return Eigen::Vector3d(x, y, th); }

// Random pairs up to about 4 m apart; the trailer's angle within 0.5 rad of the car's, as a
// tree's states have it after a little driving.
TEST(DubinsSteering, ReplaysOntoItsTargetWithinBoundsAndForwards) {
  for (const char* name : {"unicycle1_v1", "unicycle1_v2", "car1_v0"}) {
    auto m = make_model(name);
    const SteeringFunction* steer = m->steering();
    ASSERT_NE(steer, nullptr) << name;
    Rng rng(21);
    auto random_state = [&] {
      State s(m->state_dim());
      s[0] = rng.uniform(-1.5, 1.5);
      s[1] = rng.uniform(-1.5, 1.5);
      s[2] = rng.uniform(-4, 4);
      if (m->state_dim() == 4) s[3] = s[2] + rng.uniform(-0.5, 0.5);
      return s;
    };
    int solved = 0, tried = 0;
    for (int t = 0; t < 400; ++t) {
      const State from = random_state(), to = random_state();
      if (steer->score(from, to) < 0.0) continue;
      ++tried;
      BridgeCounters c;
      auto b = steer->steer(from, to, c);
      if (!b) continue;
      ++solved;
      ASSERT_EQ(b->states.size(), b->controls.size() + 1);
      State s = from;
      for (std::size_t k = 0; k < b->controls.size(); ++k) {
        ASSERT_TRUE(m->control_within_bounds(b->controls[k], 0.0)) << name << " " << t;
        ASSERT_GT(b->controls[k][0], 0.0) << "forwards only";
        s = m->step(s, b->controls[k]);
        ASSERT_EQ(s, b->states[k + 1]) << "the bridge's states are the model's own steps";
      }
      EXPECT_LT(state_distance(*m, s, to), 1e-9) << name << " " << t;
      EXPECT_EQ(c.solved, 1);
    }
    std::printf("[ dubins bridge ] %s: %d scored <= max_path of 400, %d solved\n", name, tried, solved);
    EXPECT_GT(tried, 250) << name;
    // The trailer's angle is the hard part: two thirds of these pairs (a bridge is tried on
    // several pairs a window).
    EXPECT_GE(solved, tried * (m->state_dim() == 4 ? 60 : 95) / 100) << name;
  }
}

// The preview is the first guess's own steps: from `from`, as many as the bridge, ending near
// the target (Newton moves it the rest of the way).
TEST(DubinsSteering, ItsPreviewIsTheFirstGuessNearTheBridge) {
  auto m = make_model("car1_v0");
  const SteeringFunction* steer = m->steering();
  State from(4), to(4);
  from << 0, 0, 0, 0;
  to << 1.5, 1.0, 1.2, 1.0;
  const std::vector<State> preview = steer->preview(from, to);
  BridgeCounters c;
  const auto b = steer->steer(from, to, c);
  ASSERT_TRUE(b);
  ASSERT_EQ(preview.size(), b->states.size());
  EXPECT_EQ(preview.front(), from);
  EXPECT_LT((preview.back().head<2>() - to.head<2>()).norm(), 0.3);
  EXPECT_GT(state_distance(*m, preview.back(), to), 1e-6) << "a first guess, not the answer";
  EXPECT_TRUE(steer->preview(from, (State(4) << 30, 0, 0, 0).finished()).empty()) << "past max_path";
}

// A straight ahead target is one straight segment; a target behind needs a loop (it cannot
// reverse); one past the longest path tried is declined without a step.
TEST(DubinsSteering, StraightLoopsAndTooFar) {
  auto m = make_model("unicycle1_v1");
  const SteeringFunction* steer = m->steering();
  BridgeCounters c;
  auto ahead = steer->steer(pose(0, 0, 0), pose(1, 0, 0), c);
  ASSERT_TRUE(ahead);
  for (const Control& u : ahead->controls) EXPECT_NEAR(u[1], 0.0, 1e-9);
  auto behind = steer->steer(pose(0, 0, 0), pose(-0.5, 0, 0), c);
  ASSERT_TRUE(behind);
  double turned = 0.0;
  for (const Control& u : behind->controls) turned += std::abs(u[1]) * kDt;
  EXPECT_GT(turned, 3.0);
  EXPECT_LT(steer->score(pose(0, 0, 0), pose(20, 0, 0)), 0.0);
  const long steps = c.steps;
  EXPECT_FALSE(steer->steer(pose(0, 0, 0), pose(20, 0, 0), c));
  EXPECT_EQ(c.steps, steps);
}

}  // namespace
}  // namespace bowc
