// The steering of a unicycle that turns in place, made of two kinds (model/fastest_steering.hpp):
// turn-drive-turn, which always reaches its target, and Dubins paths driven at speed, which
// turn as they move. Every alternative reaches its target within the bounds; the fastest comes
// first; and where a Dubins path fits, the bridge is much shorter than turning in place.
#include <limits>

#include <gtest/gtest.h>

#include "model/model_registry.hpp"
#include "model/steering.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

constexpr double kNoBudget = std::numeric_limits<double>::infinity();

State pose(double x, double y, double th) {
  State s(3);
  s << x, y, th;
  return s;
}

// Replays a bridge from `from`: its controls within the bounds, its end on `to`.
void expect_reaches(const MotionModel& m, const State& from, const State& to, const Bridge& b, int t) {
  ASSERT_EQ(b.states.size(), b.controls.size() + 1) << t;
  State s = from;
  for (const Control& u : b.controls) {
    ASSERT_TRUE(m.control_within_bounds(u, 1e-12)) << t;
    s = m.step(s, u);
  }
  EXPECT_LT(state_distance(m, s, to), 1e-6) << t;
}

TEST(FastestSteering, EveryAlternativeReachesItsTargetAndTheFastestComesFirst) {
  auto m = make_model("unicycle1_v0");
  const SteeringFunction* steering = m->steering();
  ASSERT_NE(steering, nullptr);
  Rng rng(21);
  int several = 0;
  for (int t = 0; t < 100; ++t) {
    const State from = pose(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-4, 4));
    const State to = pose(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-4, 4));
    const auto options = steering->alternatives(from, to, kNoBudget);
    ASSERT_FALSE(options.empty()) << t;  // turning in place reaches anything
    several += options.size() > 1;
    EXPECT_DOUBLE_EQ(steering->score(from, to), options.front()->score(from, to)) << t;
    EXPECT_LE(steering->least_score(from, to), steering->score(from, to)) << t;
    for (std::size_t k = 1; k < options.size(); ++k)
      EXPECT_LE(options[k - 1]->score(from, to), options[k]->score(from, to)) << t;
    // A budget leaves out the options that would not beat it, and only those.
    const double budget = options.back()->score(from, to);
    EXPECT_EQ(steering->alternatives(from, to, budget).size(), options.size() - 1) << t;
    bool any = false;
    for (const SteeringFunction* o : options) {
      BridgeCounters c;
      if (auto b = o->steer(from, to, c)) {
        expect_reaches(*m, from, to, *b, t);
        any = true;
      }
    }
    EXPECT_TRUE(any) << t;
    BridgeCounters c;
    auto b = steering->steer(from, to, c);
    ASSERT_TRUE(b) << t;
    expect_reaches(*m, from, to, *b, t);
  }
  EXPECT_GT(several, 50);
}

// Dynobench's parallel parking, start to goal: a Dubins S-curve, driven while it turns, against
// two turns in place at 0.5 rad/s.
TEST(FastestSteering, TurningWhileDrivingParksFasterThanTurningInPlace) {
  auto m = make_model("unicycle1_v0");
  const SteeringFunction* steering = m->steering();
  const State from = pose(0.7, 0.8, 0.0), to = pose(1.9, 0.3, 0.0);
  const auto options = steering->alternatives(from, to, kNoBudget);
  ASSERT_GE(options.size(), 2u);
  BridgeCounters c;
  auto fastest = steering->steer(from, to, c);
  auto in_place = options.back()->steer(from, to, c);
  ASSERT_TRUE(fastest && in_place);
  EXPECT_LT(static_cast<double>(fastest->controls.size()), 0.85 * static_cast<double>(in_place->controls.size()));
}

}  // namespace
}  // namespace bowc
