// The forward-only unicycle's steering: a Dubins path whose segments' controls are solved on
// the Euler steps, so that the model's own replay lands on the target exactly, within bounds,
// or the steering says it cannot.
#include <cstdio>

#include <gtest/gtest.h>

#include "model/dubins.hpp"
#include "model/model_registry.hpp"
#include "model/steering.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

State pose(double x, double y, double th) { return Eigen::Vector3d(x, y, th); }

// Random pose pairs up to 3 m apart, for both of Dynobench's forward-only unicycles (v2 turns
// right at half its left rate).
TEST(DubinsEulerSteering, ReplaysOntoItsTargetWithinBounds) {
  for (const char* name : {"unicycle1_v1", "unicycle1_v2"}) {
    auto m = make_model(name);
    const SteeringFunction* steer = m->steering();
    ASSERT_NE(steer, nullptr) << name;
    Rng rng(21);
    int solved = 0, tried = 0;
    for (int t = 0; t < 400; ++t) {
      const State from = pose(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-4, 4));
      const State to = pose(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-4, 4));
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
        ASSERT_GE(b->controls[k][0], 0.25) << "never slower than v_min";
        s = m->step(s, b->controls[k]);
        ASSERT_EQ(s, b->states[k + 1]) << "the bridge's states are the model's own steps";
      }
      EXPECT_LT(state_distance(*m, s, to), 1e-9) << name << " " << t;
      EXPECT_EQ(c.solved, 1);
    }
    std::printf("[ dubins bridge ] %s: %d scored <= max_path of 400, %d solved\n", name, tried, solved);
    EXPECT_GT(tried, 350) << name;
    EXPECT_GE(solved, tried * 95 / 100) << name << ": Newton on the Euler steps should nearly always converge";
  }
}

// A straight ahead target is a single straight segment; a target behind it needs a loop, and
// one past the longest path tried is declined without steps.
TEST(DubinsEulerSteering, StraightLoopsAndTooFar) {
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
  EXPECT_GT(turned, 3.0) << "it cannot reverse, so it turns round";
  EXPECT_LT(steer->score(pose(0, 0, 0), pose(20, 0, 0)), 0.0);
  const long steps = c.steps;
  EXPECT_FALSE(steer->steer(pose(0, 0, 0), pose(20, 0, 0), c));
  EXPECT_EQ(c.steps, steps);
}

}  // namespace
}  // namespace bowc
