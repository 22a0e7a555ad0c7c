// Dynobench's planar quadrotor: one Euler step of 0.01 s against the README's equations by
// hand, its exact reverse step, the tracking law that makes BOW's candidates velocity targets
// (within the state limits, forwards and backwards in time), and its steering to a hover.
#include <cmath>

#include <gtest/gtest.h>

#include "model/model_registry.hpp"
#include "model/steering.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

State quad(std::initializer_list<double> v) {
  State s(6);
  int i = 0;
  for (double x : v) s[i++] = x;
  return s;
}

TEST(Quad2d, OneEulerStepByHandAndItsOwnDt) {
  auto m = make_model("quad2d_v0");
  EXPECT_DOUBLE_EQ(m->dt(), 0.01);
  // f_i = u_i m g / 2 = 0.2 * 0.034 * 9.81 / 2 and 0.1 * ...; xdd = -(f1 + f2) sin(th) / m,
  // ydd = (f1 + f2) cos(th) / m - g, thdd = l (f1 - f2) / I.
  const double m_ = 0.034, g = 9.81, f1 = 1.2 * m_ * g / 2, f2 = 0.8 * m_ * g / 2, th = 0.3;
  const State s = m->step(quad({1, 2, th, 0.5, -0.4, 2.0}), Eigen::Vector2d(1.2, 0.8));
  const double want[] = {1 + 0.01 * 0.5, 2 - 0.01 * 0.4, th + 0.01 * 2.0, 0.5 + 0.01 * (-(f1 + f2) * std::sin(th) / m_),
                         -0.4 + 0.01 * ((f1 + f2) * std::cos(th) / m_ - g), 2.0 + 0.01 * (0.1 * (f1 - f2) / 1e-4)};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(s[i], want[i], 1e-13) << i;
  // (1, 1) at zero tilt hovers.
  const State hover = quad({1, 1, 0, 0, 0, 0});
  EXPECT_LT((m->step(hover, m->hold_control(hover)) - hover).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Quad2d, ReverseStepsAreExactAndKeepTheLimits) {
  auto m = make_model("quad2d_v0");
  Rng rng(4);
  for (int t = 0; t < 200; ++t) {
    const State s1 = quad({rng.uniform(0, 5), rng.uniform(0, 5), rng.uniform(-1, 1), rng.uniform(-2, 2), rng.uniform(-2, 2),
                           rng.uniform(-5, 5)});
    const Control c = Eigen::Vector2d(rng.uniform(-0.2, 1.5), rng.uniform(-0.2, 1.5));
    const auto r = m->reverse_step(s1, c);
    ASSERT_TRUE(r);
    EXPECT_TRUE(m->control_within_bounds(r->control, 0.0));
    EXPECT_LT((m->step(r->state, r->control) - s1).cwiseAbs().maxCoeff(), 1e-13) << t;
  }
  // An earlier tilt rate past 8 rad/s would be needed: refused.
  EXPECT_FALSE(m->reverse_step(quad({0, 0, 0, 0, 0, 7.99}), Eigen::Vector2d(0.0, 1.3)));
}

// A candidate z is a velocity target: held for 4 s from rest (or upside down, as Dynobench's
// recovery problems start), the law reaches it upright and never leaves the state limits;
// backwards in time the reverse law converges too.
TEST(Quad2d, TheWindowLawTracksAVelocityWithinTheLimits) {
  auto m = make_model("quad2d_v0");
  for (bool backward : {false, true})
    for (const State& start : {quad({0, 0, 0, 0, 0, 0}), quad({0, 0, 3.1, 0, 0, 0})})
      for (const Control& z : {Control(Eigen::Vector2d(0.9, 0.5)), Control(Eigen::Vector2d(0.2, 0.8))}) {
        State s = start;
        for (int k = 0; k < 400; ++k) {
          const Control u = m->window_control(s, z, backward);
          ASSERT_TRUE(m->control_within_bounds(u, 0.0));
          if (backward) {
            const auto r = m->reverse_step(s, u);
            ASSERT_TRUE(r) << "step " << k;
            s = r->state;
          } else {
            s = m->step(s, u);
          }
          ASSERT_TRUE(m->state_limit_violation(s, 0.0).empty()) << "step " << k << (backward ? " backward " : " ") << s.transpose() << " from " << start.transpose() << " z " << z.transpose();
        }
        // Forwards the velocity approaches the target; backwards in time, states run back,
        // so the forward-time velocity there is the target too.
        EXPECT_NEAR(s[3], 2.0 * (2.0 * z[0] - 1.0), 0.05) << backward;  // [-2, 2] m/s
        EXPECT_NEAR(s[4], 2.0 * (2.0 * z[1] - 1.0), 0.05) << backward;
        EXPECT_NEAR(std::remainder(s[2], 2.0 * std::numbers::pi), 0.0, 0.5) << backward;
      }
}

TEST(Quad2d, SteersToAHoverAndOnlyToAHover) {
  auto m = make_model("quad2d_v0");
  const SteeringFunction* steer = m->steering();
  ASSERT_NE(steer, nullptr);
  Rng rng(8);
  for (int t = 0; t < 50; ++t) {
    const State from = quad({rng.uniform(0, 3), rng.uniform(0, 3), rng.uniform(-0.3, 0.3), rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0});
    const State to = quad({rng.uniform(0, 3), rng.uniform(0, 3), 0, 0, 0, 0});
    ASSERT_GT(steer->score(from, to), 0.0);
    BridgeCounters c;
    const auto b = steer->steer(from, to, c);
    ASSERT_TRUE(b) << t;
    State s = from;
    for (const Control& u : b->controls) {
      ASSERT_TRUE(m->control_within_bounds(u, 0.0));
      s = m->step(s, u);
      ASSERT_TRUE(m->state_limit_violation(s, 0.0).empty());
    }
    EXPECT_LE(state_distance(*m, s, to), 1e-6) << t;
  }
  EXPECT_LT(steer->score(quad({0, 0, 0, 0, 0, 0}), quad({1, 1, 0, 0.5, 0, 0})), 0.0);
}

}  // namespace
}  // namespace bowc
