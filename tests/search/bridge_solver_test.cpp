// The bridge is a real BVP solution: its end matches the target state in every component.
#include <gtest/gtest.h>

#include "model/model_registry.hpp"
#include "search/bridge_solver.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

// Targets are made reachable by construction: run a random control sequence from `from`
// for a short while, then ask the solver to find its own way to where that ended.
TEST(BridgeSolver, ReachesReachableTargetsInEveryComponent) {
  for (const auto& name : model_names()) {
    auto m = make_model(name);
    if (m->dt() < kDt) {
      // The planar quadrotor: its solver horizons (at most 40 steps) would be 0.4 s, and its
      // trees are joined by its own steering, never by this solver.
      EXPECT_NE(m->steering(), nullptr) << name;
      continue;
    }
    Rng rng(41);
    int solved = 0, tried = 0;
    double worst = 0.0;
    for (int t = 0; t < 40; ++t) {
      std::vector<double> pose(static_cast<std::size_t>(m->pose_dim()), 0.0);
      State from = m->rest_state(pose);
      Control z(m->control_dim());
      for (int i = 0; i < z.size(); ++i) z[i] = 0.3 + 0.5 * rng.uniform();
      for (int k = 0; k < 20; ++k) from = m->step(from, m->control_from_unit(z));  // moving
      State to = from;
      for (int k = 0; k < 12; ++k) {
        if (k % 4 == 0)
          for (int i = 0; i < z.size(); ++i) z[i] = 0.25 + 0.5 * rng.uniform();
        to = m->step(to, m->control_from_unit(z));
      }
      ++tried;
      BridgeCounters c;
      auto b = solve_bridge_auto(*m, from, to, BridgeOptions{}, c);
      if (!b) continue;
      ++solved;
      ASSERT_EQ(b->states.size(), b->controls.size() + 1);
      EXPECT_LT(state_distance(*m, b->states.back(), to), 1e-6) << name;
      worst = std::max(worst, state_distance(*m, b->states.back(), to));
      // The bridge is the model's own integration of its controls, within bounds.
      State s = from;
      for (std::size_t k = 0; k < b->controls.size(); ++k) {
        ASSERT_TRUE(m->control_within_bounds(b->controls[k], 1e-12));
        s = m->step(s, b->controls[k]);
        ASSERT_EQ((s - b->states[k + 1]).cwiseAbs().maxCoeff(), 0.0);
        ASSERT_EQ(m->state_limit_violation(s, 1e-9), "") << name;
      }
    }
    std::printf("[ bridge ] %s: %d/%d solved, worst end error %.2e\n", name.c_str(), solved, tried, worst);
    EXPECT_GE(solved, tried / 2) << name;
  }
}

// Pairs like those the connection gate passes: 0.5-1 m apart, velocities within 0.3 per
// component, yaw within 1 rad, but not one reachable from the other along a short random
// motion. The quadrotor's velocities lag their commands by 0.5 s, so a bridge as long as
// the pair's distance over its speed must match pose and velocity at once and rarely can;
// the settling horizons (8 lags) join most of them.
TEST(BridgeSolver, LaggedModelsGetHorizonsLongEnoughToSettle) {
  auto m = make_model("quadrotor");
  Rng rng(5);
  BridgeOptions settling, speed_only;
  speed_only.settle_lags = 0.0;
  int with = 0, without = 0;
  const int n = 30;
  for (int t = 0; t < n; ++t) {
    State from = m->rest_state(std::vector<double>{0, 0, 2, rng.uniform(-3, 3)});
    Control z(m->control_dim());
    for (int i = 0; i < z.size(); ++i) z[i] = 0.2 + 0.6 * rng.uniform();
    for (int k = 0; k < 30; ++k) from = m->step(from, m->control_from_unit(z));
    State to = from;
    Vec3 dir(rng.normal(), rng.normal(), 0.3 * rng.normal());
    dir = dir.normalized() * rng.uniform(0.5, 1.0);
    for (int i = 0; i < 3; ++i) to[i] += dir[i];
    to[3] += rng.uniform(-1.0, 1.0);
    for (int i = 4; i < 8; ++i) to[i] += rng.uniform(-0.3, 0.3);
    if (!m->state_limit_violation(to).empty()) {
      --t;
      continue;
    }
    BridgeCounters c;
    if (auto b = solve_bridge_auto(*m, from, to, settling, c)) {
      ++with;
      EXPECT_LT(state_distance(*m, b->states.back(), to), 1e-6);
    }
    without += solve_bridge_auto(*m, from, to, speed_only, c).has_value();
  }
  std::printf("[ bridge ] quadrotor gate-like pairs: %d/%d joined with settling horizons, %d without\n", with, n, without);
  EXPECT_GE(with, n / 2);
  EXPECT_GE(with, without + n / 3);  // measured: 29 and 13 of 30
}

TEST(BridgeSolver, RefusesWhatItCannotReach) {
  auto m = make_model("unicycle");
  const State from = m->rest_state(std::vector<double>{0, 0, 0});
  // 30 m away at rest, then asked to arrive within 4 s: impossible at 1 m/s.
  State to = m->rest_state(std::vector<double>{30, 0, 0});
  BridgeCounters c;
  EXPECT_FALSE(solve_bridge(*m, from, to, 40, BridgeOptions{}, c).has_value());
}

}  // namespace
}  // namespace bowc
