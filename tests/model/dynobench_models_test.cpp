// Dynobench's systems as our models: one Euler step against values computed by hand from
// the equations of ../shared/dynobench/README.md, their bounds, reversing, and the first-order
// unicycle's exact steering.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "model/model_registry.hpp"
#include "model/steering.hpp"
#include "util/input_error.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

State vec(std::initializer_list<double> v) {
  State s(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) s[i++] = x;
  return s;
}
Control ctl(double a, double b) { return Eigen::Vector2d(a, b); }

void expect_state(const State& got, std::initializer_list<double> want, const char* what) {
  ASSERT_EQ(got.size(), static_cast<int>(want.size())) << what;
  int i = 0;
  for (double w : want) EXPECT_NEAR(got[i++], w, 1e-15) << what << " component " << i - 1;
}

TEST(DynobenchModels, OneEulerStepByHand) {
  // x + dt (v cos th, v sin th, w)
  expect_state(make_model("unicycle1_v0")->step(vec({1, 2, 0.5}), ctl(0.4, -0.3)),
               {1.0351033024756149, 2.0191770215441682, 0.47}, "unicycle1_v0");
  // positions move with the step's starting speed and heading
  expect_state(make_model("unicycle2_v0")->step(vec({0, 0, 1, 0.3, -0.2}), ctl(0.2, 0.1)),
               {0.016209069176044193, 0.025244129544236896, 0.98, 0.32, -0.19}, "unicycle2_v0");
  // theta0 += dt v / l tan(phi), theta1 += dt v / d sin(theta0 - theta1), l = 0.25, d = 0.5
  expect_state(make_model("car1_v0")->step(vec({0, 0, 0.2, 0.1}), ctl(0.5, 0.3)),
               {0.04900332889206208, 0.009933466539753062, 0.26186724992192467, 0.10998334166468282}, "car1_v0");
}

// steps(s, u, n) is a shortcut a model may take for n calls of step(): it must give the very
// same bits, since bridges rolled one way are replayed the other.
TEST(MotionModels, SeveralStepsUnderOneControlAreThatManySteps) {
  Rng rng(25);
  for (const std::string& name : model_names()) {
    const auto m = make_model(name);
    for (int trial = 0; trial < 20; ++trial) {
      State s(m->state_dim());
      for (int i = 0; i < s.size(); ++i) s[i] = rng.uniform(-1.0, 1.0);
      const Control u = m->control_from_unit(m->sample_unit(rng));
      const int n = 1 + trial % 7;
      State one = s;
      for (int k = 0; k < n; ++k) one = m->step(one, u);
      const State many = m->steps(s, u, n);
      ASSERT_EQ(many.size(), one.size()) << name;
      for (int i = 0; i < one.size(); ++i) EXPECT_EQ(many[i], one[i]) << name << " component " << i << " after " << n;
    }
  }
}

TEST(DynobenchModels, BoundsAsTheirModelFilesSayAndReversing) {
  struct Want {
    const char* name;
    double lo0, hi0, lo1, hi1;
    bool reverses, in_place;
  };
  for (const Want& w : {Want{"unicycle1_v0", -0.5, 0.5, -0.5, 0.5, true, true}, Want{"unicycle1_v1", 0.25, 0.5, -0.5, 0.5, false, false},
                        Want{"unicycle1_v2", 0.25, 0.5, -0.25, 0.5, false, false},
                        Want{"unicycle2_v0", -0.25, 0.25, -0.25, 0.25, true, true},
                        Want{"car1_v0", -0.1, 0.5, -1.047198, 1.047198, true, false}}) {
    auto m = make_model(w.name);
    EXPECT_DOUBLE_EQ(m->control_lower()[0], w.lo0) << w.name;
    EXPECT_DOUBLE_EQ(m->control_upper()[0], w.hi0) << w.name;
    EXPECT_DOUBLE_EQ(m->control_lower()[1], w.lo1) << w.name;
    EXPECT_DOUBLE_EQ(m->control_upper()[1], w.hi1) << w.name;
    EXPECT_EQ(m->capabilities().reverses, w.reverses) << w.name;
    EXPECT_EQ(m->capabilities().turns_in_place, w.in_place) << w.name;
    EXPECT_TRUE(m->control_within_bounds(m->control_lower())) << w.name;
    EXPECT_FALSE(m->control_within_bounds(m->control_lower() - Control::Constant(2, 0.02))) << w.name;
  }
  // The second-order unicycle's speed and yaw rate are limits of the state.
  auto u2 = make_model("unicycle2_v0");
  EXPECT_EQ(u2->state_limit_violation(vec({0, 0, 0, -0.5, 0.5}), 1e-9), "");
  EXPECT_NE(u2->state_limit_violation(vec({0, 0, 0, 0.51, 0}), 1e-9), "");
  EXPECT_NE(u2->state_limit_violation(vec({0, 0, 0, 0, -0.51}), 1e-9), "");
  // Driving backwards moves against the heading.
  const State back = make_model("unicycle1_v0")->step(vec({0, 0, 0}), ctl(-0.5, 0));
  EXPECT_NEAR(back[0], -0.05, 1e-15);
  const State car_back = make_model("car1_v0")->step(vec({0, 0, 0, 0}), ctl(-0.1, 0));
  EXPECT_NEAR(car_back[0], -0.01, 1e-15);
}

TEST(DynobenchModels, ContradictoryBoundsAreRefusedByName) {
  try {
    make_model("unicycle1_v0", {{"v_min", 0.6}}, "model", "limits.unicycle1_v0");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "limits.unicycle1_v0");
    EXPECT_NE(std::string(e.what()).find("v_min must not exceed v_max"), std::string::npos) << e.what();
  }
  // A lowest speed may be negative (reversing) or zero; a wheelbase may not.
  EXPECT_DOUBLE_EQ(make_model("car1_v0", {{"v_min", -0.3}})->limit("v_min"), -0.3);
  EXPECT_DOUBLE_EQ(make_model("unicycle1_v1", {{"v_min", 0.0}})->limit("v_min"), 0.0);
  EXPECT_THROW(make_model("car1_v0", {{"wheelbase", -0.25}}), InputError);
}

TEST(DynobenchModels, OnlyOurOwnModelsPlanProblemsThatNameNone) {
  const auto names = default_model_names();
  EXPECT_EQ(names, (std::vector<std::string>{"unicycle", "bicycle", "quadrotor"}));
}

// Rotate, drive, rotate (or a Dubins path, where that is faster: fastest_steering_test.cpp):
// Euler steps land on the target pose (to rounding), forwards or reversing, within the bounds;
// a model that cannot turn in place has no such steering.
TEST(DynobenchModels, TurnDriveTurnReachesItsTargetExactly) {
  auto m = make_model("unicycle1_v0");
  const SteeringFunction* steer = m->steering();
  ASSERT_NE(steer, nullptr);
  Rng rng(9);
  int reversed = 0;
  for (int t = 0; t < 300; ++t) {
    const State from = vec({rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-4, 4)});
    const State to = vec({rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-4, 4)});
    BridgeCounters c;
    auto b = steer->steer(from, to, c);
    ASSERT_TRUE(b) << t;
    ASSERT_EQ(b->states.size(), b->controls.size() + 1);
    State s = from;
    for (const Control& u : b->controls) {
      ASSERT_TRUE(m->control_within_bounds(u, 1e-12));
      reversed += u[0] < 0.0;
      s = m->step(s, u);
    }
    EXPECT_LT(state_distance(*m, s, to), 1e-9) << t;
    EXPECT_GT(steer->score(from, to), 0.0);
  }
  EXPECT_GT(reversed, 0);  // it drives backwards when that turns less
  // Forward-only, it has the Dubins steering instead (dubins_euler_steering_test.cpp); turning
  // one way only, none.
  EXPECT_EQ(make_model("unicycle1_v0", {{"v_min", 0.1}, {"omega_min", 0.0}})->steering(), nullptr);
}

// Brake, turn, drive, turn: the second-order unicycle comes to rest exactly at a target at
// rest, from any moving state, within its accelerations and its speed limits; it will not
// steer to a moving target.
TEST(DynobenchModels, StopTurnDriveTurnEndsAtRestOnItsTarget) {
  auto m = make_model("unicycle2_v0");
  const SteeringFunction* steer = m->steering();
  ASSERT_NE(steer, nullptr);
  Rng rng(13);
  for (int t = 0; t < 200; ++t) {
    const State from = vec({rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-4, 4), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)});
    const State to = vec({rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-4, 4), 0, 0});
    BridgeCounters c;
    auto b = steer->steer(from, to, c);
    ASSERT_TRUE(b) << t;
    State s = from;
    for (const Control& u : b->controls) {
      ASSERT_TRUE(m->control_within_bounds(u, 1e-12));
      s = m->step(s, u);
      ASSERT_EQ(m->state_limit_violation(s, 1e-9), "") << t;
    }
    EXPECT_LT(state_distance(*m, s, to), 1e-9) << t;
    EXPECT_GT(steer->score(from, to), 0.0);
  }
  BridgeCounters c;
  EXPECT_FALSE(steer->steer(vec({0, 0, 0, 0, 0}), vec({1, 0, 0, 0.2, 0}), c));
  EXPECT_LT(steer->score(vec({0, 0, 0, 0, 0}), vec({1, 0, 0, 0.2, 0})), 0.0);
}

// Our bicycle may reverse when its v_min is negative (issue 20): the step's limiting then
// stops at v_min instead of 0, its window law targets speeds down to v_min, and its
// stop-and-go steering brakes a reversing car to rest too. The default stays forward only.
TEST(BicycleReversing, VMinBelowZeroLetsItDriveBackwards) {
  auto forward = make_model("bicycle");
  EXPECT_FALSE(forward->capabilities().reverses);
  EXPECT_DOUBLE_EQ(forward->step(vec({0, 0, 0, 0, 0}), ctl(-0.5, 0))[3], 0.0);  // stays at rest
  auto car = make_model("bicycle", {{"v_min", -0.5}});
  EXPECT_TRUE(car->capabilities().reverses);
  State s = vec({0, 0, 0, 0, 0});
  for (int k = 0; k < 20; ++k) s = car->step(s, ctl(-0.5, 0));
  EXPECT_DOUBLE_EQ(s[3], -0.5);  // limited at v_min
  EXPECT_LT(s[0], -0.3);         // and moved backwards
  EXPECT_EQ(car->state_limit_violation(s, 1e-9), "");
  EXPECT_NE(car->state_limit_violation(vec({0, 0, 0, -0.6, 0}), 1e-9), "");
  EXPECT_THROW(make_model("bicycle", {{"v_min", 0.2}}), InputError);
  // Steering from a reversing state to a forward one ends on it exactly.
  BridgeCounters c;
  auto b = car->steering()->steer(vec({0, 0, 0, -0.3, 0.1}), vec({3, 1, 0.5, 0.4, 0}), c);
  ASSERT_TRUE(b);
  State x = vec({0, 0, 0, -0.3, 0.1});
  for (const Control& u : b->controls) x = car->step(x, u);
  EXPECT_LT(state_distance(*car, x, vec({3, 1, 0.5, 0.4, 0})), 1e-6);
}

}  // namespace
}  // namespace bowc
