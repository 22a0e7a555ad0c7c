// The three models against the executable spec, their limits, and time reversal.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "model/model_registry.hpp"
#include "util/input_error.hpp"

namespace bowc {
namespace {

struct Fixture {
  const char* model;
  std::vector<double> s, u, expected;
};

// Expected next states computed once with the step() of ../shared/tools/verify_traj.py (the
// executable definition of MODELS.md), default limits. Cases cover saturated and unsaturated
// accelerations, the bicycle's control limiting at v_max / delta_max, and the quadrotor's
// body-to-world rotation.
const Fixture kFixtures[] = {
    {"unicycle", {0, 0, 0, 0, 0}, {1.0, 0.5}, {0.002499945429730001, 1.2794832425175946e-05, 0.010236, 0.05, 0.20472}},
    {"unicycle", {1.2, -3.4, 2.5, 0.7, -0.3}, {0.2, -0.6981}, {1.1466691635154218, -3.358630508161676, 2.459764, 0.6499999999999999, -0.50283}},
    {"unicycle", {0, 0, -1, 0.99, 0.69}, {0.97, 0.69}, {0.05588663771520343, -0.08078314927236013, -0.931, 0.9775, 0.69}},
    {"bicycle", {0, 0, 0, 0, 0}, {0.5, 0.6981}, {0.0024999999916630205, 1.5814847123726045e-07, 0.00016879467560583245, 0.05, 0.06981}},
    {"bicycle", {1.2, -3.4, 2.5, 0.7, -0.3}, {-0.5, 0.2}, {1.1465277055502072, -3.3588097280710603, 2.470793231637766, 0.6499999999999999, -0.27999999999999997}},
    {"bicycle", {0, 0, 1, 0.98, 0.69}, {0.5, 0.6981}, {0.048409539376066506, 0.08628949132488692, 1.1194023987488744, 1.0, 0.6981}},
    {"quadrotor", {0, 0, 1, 0, 0, 0, 0, 0}, {1.0, 0, 0.5, 0.6981}, {0.009366666666666667, 0.0, 1.00576171875, 0.01004838888888889, 0.18126666666666666, 0.0, 0.110595703125, 0.19454203703703707}},
    {"quadrotor", {1, 2, 3, 0.7, 0.3, -0.2, 0.1, 0.2}, {0.6, -0.7, -0.4, -0.5}, {1.0357123337285272, 1.9804790214609804, 3.00423828125, 0.7099322592592592, 0.41054687123036077, -0.19072982667326652, -0.010595703124999994, 0.0049946913580247165}},
};

State to_state(const std::vector<double>& v) {
  State s(static_cast<int>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) s[static_cast<int>(i)] = v[i];
  return s;
}
Control to_control(const std::vector<double>& v) {
  Control u(static_cast<int>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) u[static_cast<int>(i)] = v[i];
  return u;
}

TEST(MotionModel, StepMatchesTheExecutableSpec) {
  for (const auto& f : kFixtures) {
    auto m = make_model(f.model);
    const State next = m->step(to_state(f.s), to_control(f.u));
    for (std::size_t i = 0; i < f.expected.size(); ++i)
      EXPECT_NEAR(next[static_cast<int>(i)], f.expected[i], 1e-13) << f.model << " component " << i;
  }
}

// Random (often saturating) control sequences, as BOW will produce them, must keep every
// state within the limits MODELS.md promises.
TEST(MotionModel, RandomControlsKeepStatesWithinLimits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& name : model_names()) {
    for (const LimitOverrides& limits : {LimitOverrides{}, name == "bicycle"    ? LimitOverrides{{"wheelbase", 0.5}, {"v_max", 0.6}}
                                                       : name == "unicycle" ? LimitOverrides{{"v_max", 0.7}, {"a_max", 1.5}}
                                                       : name == "quadrotor" ? LimitOverrides{{"vxy_max", 2.0}, {"a_max", 3.0}}
                                                                             : LimitOverrides{{"v_max", 0.4}}}) {
      auto m = make_model(name, limits);
      for (int run = 0; run < 200; ++run) {
        std::vector<double> pose(static_cast<std::size_t>(m->pose_dim()), 0.0);
        State s = m->rest_state(pose);
        Control z(m->control_dim());
        for (int k = 0; k < 100; ++k) {
          if (k % 7 == 0)
            for (int i = 0; i < z.size(); ++i) z[i] = unit(rng) < 0.3 ? std::round(unit(rng)) : unit(rng);
          // A model whose limits are constraints keeps to them under BOW's own law.
          const Control u = m->capabilities().step_keeps_limits ? m->control_from_unit(z) : m->window_control(s, z, false);
          ASSERT_TRUE(m->control_within_bounds(u, 1e-12)) << name;
          s = m->step(s, u);
          ASSERT_TRUE(s.allFinite());
          ASSERT_EQ(m->state_limit_violation(s, 1e-9), "") << name << " run " << run << " step " << k;
        }
      }
    }
  }
}

// At rest under a zero command; the planar quadrotor's rest is a hover, at its hold control (1, 1).
TEST(MotionModel, RestStaysAtRestUnderZeroCommand) {
  for (const auto& name : model_names()) {
    auto m = make_model(name);
    const bool quad = name == "quad2d_v0";
    std::vector<double> pose(static_cast<std::size_t>(m->pose_dim()), 0.5);
    if (quad) {
      pose.back() = 0.0;  // its "heading" is its tilt: a hover is upright
    }
    const State s = m->rest_state(pose);
    const Control u = quad ? m->hold_control(s) : Control::Zero(m->control_dim());
    const State next = m->step(s, u);
    EXPECT_LT((next - s).cwiseAbs().maxCoeff(), 1e-15) << name;
  }
}

TEST(MotionModel, UnitCubeMapsOntoTheControlSetAndBack) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& name : model_names()) {
    auto m = make_model(name);
    EXPECT_EQ(m->control_units().size(), static_cast<std::size_t>(m->control_dim())) << name;  // the studio labels axes with them
    for (int t = 0; t < 2000; ++t) {
      Control z(m->control_dim());
      for (int i = 0; i < z.size(); ++i) z[i] = unit(rng);
      const Control u = m->control_from_unit(z);
      EXPECT_TRUE(m->control_within_bounds(u, 1e-12)) << name;
      EXPECT_LT((m->unit_from_control(u) - z).cwiseAbs().maxCoeff(), 1e-9) << name;
    }
  }
}

// BOW's initial candidates: every model's draws lie in the unit cube and map to admissible
// controls; the wheeled models draw uniformly (each coordinate's mean near 1/2, a quarter of
// the draws in [0, 1/4)); the quadrotor draws half its horizontal speeds uniformly over the
// disc and half as vxy_max * U^2, so P(speed < 0.15 vxy_max) = (0.0225 + sqrt(0.15)) / 2.
TEST(MotionModel, SampleUnitDrawsTheModelsCandidateDistribution) {
  for (const auto& name : model_names()) {
    auto m = make_model(name);
    Rng rng(11);
    const int n = 20000;
    int slow = 0, low_first = 0;
    double vz_mean = 0.0;
    for (int t = 0; t < n; ++t) {
      const Control z = m->sample_unit(rng);
      ASSERT_EQ(z.size(), m->control_dim()) << name;
      ASSERT_TRUE((z.array() >= 0.0).all() && (z.array() <= 1.0).all()) << name;
      const Control u = m->control_from_unit(z);
      ASSERT_TRUE(m->control_within_bounds(u, 1e-12)) << name;
      if (name == "quadrotor") {
        slow += std::hypot(u[0], u[1]) < 0.15 * m->limit("vxy_max");
        vz_mean += u[2] / n;
      } else {
        low_first += z[0] < 0.25;
      }
    }
    if (name == "quadrotor") {
      EXPECT_NEAR(static_cast<double>(slow) / n, 0.5 * (0.0225 + std::sqrt(0.15)), 0.015);
      EXPECT_NEAR(vz_mean, 0.0, 0.01);  // climbing and descending alike
    } else {
      EXPECT_NEAR(static_cast<double>(low_first) / n, 0.25, 0.015) << name;
    }
  }
}

// step_back inverts one RK4 step by Newton's method: away from saturation switches it
// recovers the earlier state to 1e-9.
TEST(MotionModel, StepBackInvertsOneStep) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& name : model_names()) {
    auto m = make_model(name);
    int converged = 0, tried = 0;
    double worst = 0.0;
    for (int t = 0; t < 500; ++t) {
      std::vector<double> pose(static_cast<std::size_t>(m->pose_dim()), 0.0);
      pose.back() = 6.0 * unit(rng);
      State s = m->rest_state(pose);
      Control z(m->control_dim());
      for (int i = 0; i < z.size(); ++i) z[i] = unit(rng);
      const int warm = 1 + static_cast<int>(20 * unit(rng));
      for (int k = 0; k < warm; ++k) s = m->step(s, m->control_from_unit(z));
      for (int i = 0; i < z.size(); ++i) z[i] = unit(rng);
      const Control u = m->control_from_unit(z);
      const State s1 = m->step(s, u);
      ++tried;
      auto back = m->step_back(s1, u);
      if (!back) continue;
      ++converged;
      EXPECT_LT((m->step(back->state, u) - s1).cwiseAbs().maxCoeff(), 1e-12) << name;
      // Where the bicycle's control limiting pins v or delta to a limit, many earlier states
      // lead to the same later one; any of them is a correct inverse.
      const bool pinned = name == "bicycle" && (s1[3] < 1e-9 || s1[3] > m->limit("v_max") - 1e-9 ||
                                                std::abs(s1[4]) > m->limit("delta_max") - 1e-9);
      if (!pinned) worst = std::max(worst, (back->state - s).cwiseAbs().maxCoeff());
    }
    EXPECT_GT(converged, tried * 8 / 10) << name;
    EXPECT_LT(worst, 1e-9) << name;
    std::printf("[ inverse ] %s step_back: %d/%d converged, worst state error %.2e\n", name.c_str(), converged,
                tried, worst);
  }
}

TEST(ModelRegistry, RejectsUnknownModelsAndLimitsWithActionableMessages) {
  try {
    make_model("tank");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown model 'tank': expected unicycle, bicycle, quadrotor, unicycle1_v0, unicycle1_v1, unicycle1_v2, "
                 "unicycle2_v0, car1_v0 or quad2d_v0");
    EXPECT_EQ(e.field(), "model");
  }
  try {
    make_model("bicycle", {{"wheelbse", 0.5}}, "model", "limits.bicycle");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "limits.bicycle.wheelbse");
    EXPECT_NE(std::string(e.what()).find("wheelbase"), std::string::npos);
  }
  EXPECT_THROW(make_model("unicycle", {{"v_max", -1}}), InputError);
  EXPECT_DOUBLE_EQ(make_model("bicycle", {{"wheelbase", 0.5}})->limit("wheelbase"), 0.5);
}

}  // namespace
}  // namespace bowc

namespace bowc {
namespace {

// reverse_step grows backward branches: every step it returns must be an exact forward step
// (within 1e-12), within bounds and limits, and a 5 s branch replays forward without drift.
TEST(MotionModel, ReverseStepIsAnExactForwardStepBackwards) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& name : model_names()) {
    auto m = make_model(name);
    double worst_step = 0.0, worst_drift = 0.0;
    int steps = 0;
    for (int branch = 0; branch < 50; ++branch) {
      std::vector<double> pose(static_cast<std::size_t>(m->pose_dim()), 0.0);
      pose.back() = 6.0 * unit(rng);
      State s = m->rest_state(pose);  // backward trees start at rest in the goal region
      std::vector<State> states{s};
      std::vector<Control> controls;
      Control z(m->control_dim());
      for (int k = 0; k < 50; ++k) {
        if (k % 10 == 0)
          for (int i = 0; i < z.size(); ++i) z[i] = unit(rng);
        // A model whose limits are constraints grows backwards under BOW's own law.
        const Control command = m->capabilities().step_keeps_limits ? m->control_from_unit(z) : m->window_control(states.back(), z, true);
        auto r = m->reverse_step(states.back(), command);
        if (!r) break;
        ASSERT_TRUE(m->control_within_bounds(r->control, 1e-12)) << name;
        ASSERT_EQ(m->state_limit_violation(r->state, 1e-12), "") << name;
        worst_step = std::max(worst_step, (m->step(r->state, r->control) - states.back()).cwiseAbs().maxCoeff());
        states.push_back(r->state);
        controls.push_back(r->control);
        ++steps;
      }
      State x = states.back();
      for (int k = static_cast<int>(controls.size()) - 1; k >= 0; --k) {
        x = m->step(x, controls[static_cast<std::size_t>(k)]);
        worst_drift = std::max(worst_drift, (x - states[static_cast<std::size_t>(k)]).cwiseAbs().maxCoeff());
      }
    }
    EXPECT_GT(steps, 50 * 45) << name << ": reverse steps should rarely be impossible";
    EXPECT_LT(worst_step, 1e-12) << name;
    EXPECT_LT(worst_drift, 1e-9) << name;
    std::printf("[ drift ] %s reverse_step: %d steps, worst one-step error %.2e, 5 s replay drift %.2e\n",
                name.c_str(), steps, worst_step, worst_drift);
  }
}

// A model's aimed candidate (MotionModel::aim_unit), held as BOW holds it, passes near its
// target: from rest and at speed, forwards and (states running back in time) backwards, for a
// target ahead of the robot within 60 degrees of its heading (behind, a robot that moves
// along its heading has to come round first).
TEST(MotionModel, AimedCandidatePassesNearItsTarget) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int models_aiming = 0;
  for (const auto& name : model_names()) {
    auto m = make_model(name);
    const bool holonomic = m->capabilities().holonomic;
    bool aims = false;
    for (const bool backward : {false, true}) {
      std::vector<double> approach;  // closest approach over the distance, per trial
      for (int trial = 0; trial < 40; ++trial) {
        std::vector<double> pose(static_cast<std::size_t>(m->pose_dim()), 0.0);
        pose.back() = 6.0 * unit(rng) - 3.0;
        State s = m->rest_state(pose);
        const auto vel = m->velocity_indices();
        // Moving along its heading on every other trial, and always backwards for a model whose
        // lag never reaches rest (its backward roots cruise: a state at rest has no past).
        if ((trial % 2 == 1 || (backward && !m->capabilities().rests_exactly)) && !vel.empty() && m->position_dim() == 2)
          s[vel[0]] = 0.5 * m->capabilities().max_speed;
        const double facing = pose.back() + (backward ? std::numbers::pi : 0.0);
        const double bearing = facing + (holonomic ? 2.0 * std::numbers::pi * unit(rng) : (unit(rng) - 0.5) * 2.0 * std::numbers::pi / 3.0);
        const double dist = 1.0 + 1.5 * unit(rng);
        Vec3 target = m->position(s) + dist * Vec3(std::cos(bearing), std::sin(bearing), 0.0);
        if (m->position_dim() == 3) target[2] += 0.5 * (unit(rng) - 0.5);
        const auto z = m->aim_unit(s, target, backward);
        if (!z) break;
        aims = true;
        ASSERT_TRUE(((z->array() >= 0.0) && (z->array() <= 1.0)).all()) << name;
        double closest = (m->position(s) - target).norm();
        for (int k = 0; k < 80; ++k) {
          const Control u = m->window_control(s, *z, backward);
          if (backward) {
            auto r = m->reverse_step(s, u);
            if (!r) break;
            s = r->state;
          } else {
            s = m->step(s, u);
          }
          closest = std::min(closest, (m->position(s) - target).norm());
        }
        approach.push_back(closest / dist);
      }
      if (!aims) break;
      std::sort(approach.begin(), approach.end());
      const double median = approach[approach.size() / 2], worst = approach.back();
      std::printf("[ aim ] %s %s: closest approach, median %.2f and worst %.2f of the distance\n", name.c_str(),
                  backward ? "backward" : "forward", median, worst);
      // The arc assumes the speed and steering it commands; from rest they lag behind it.
      EXPECT_LT(median, 0.1) << name << (backward ? " backward" : " forward");
      EXPECT_LT(worst, 0.7) << name << (backward ? " backward" : " forward");
    }
    models_aiming += aims ? 1 : 0;
  }
  EXPECT_GE(models_aiming, 3);  // the unicycle, the bicycle and the quadrotor aim
}

}  // namespace
}  // namespace bowc
