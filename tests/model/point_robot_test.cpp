// A new motion model is one file: this one. A holonomic point robot (state [x, y, theta, vx,
// vy], control [ax, ay] in the world frame, speed limited per axis) declares what it can do,
// registers itself, and BOWConnect, BOW and RRT plan for it through the same catalog, checks
// and formats as for the built-in robots: nothing in the planner names it.
#include <gtest/gtest.h>

#include "metrics/feasibility.hpp"
#include "model/model_base.hpp"
#include "model/model_registry.hpp"
#include "support/plan_support.hpp"
#include "support/problem_builder.hpp"

namespace bowc {
namespace {

class PointRobot final : public MotionModel {
 public:
  static const std::array<LimitSpec, 2>& specs() {
    static const std::array<LimitSpec, 2> s{{{"v_max", 0.8, "m/s", "largest speed along each axis"},
                                            {"a_max", 0.6, "m/s^2", "largest acceleration along each axis"}}};
    return s;
  }
  explicit PointRobot(const LimitOverrides& o) : limits_(specs()) {
    for (const auto& [k, v] : o) limits_.set(k, v);
    v_max_ = limits_.get("v_max");
    a_max_ = limits_.get("a_max");
  }

  std::string_view name() const override { return "point"; }
  int state_dim() const override { return 5; }
  int control_dim() const override { return 2; }
  int position_dim() const override { return 2; }
  int heading_index() const override { return 2; }
  std::span<const int> velocity_indices() const override {
    static const int idx[] = {3, 4};
    return idx;
  }
  std::span<const std::string> state_names() const override {
    static const std::string n[] = {"x", "y", "theta", "vx", "vy"};
    return n;
  }
  std::span<const std::string> control_names() const override {
    static const std::string n[] = {"ax", "ay"};
    return n;
  }
  std::span<const std::string> control_units() const override {
    static const std::string u[] = {"m/s²", "m/s²"};
    return u;
  }
  std::span<const LimitSpec> limit_specs() const override { return specs(); }
  double limit(std::string_view n) const override { return limits_.get(n); }
  ModelCapabilities capabilities() const override {
    return {.turns_in_place = true, .min_turning_radius_m = 0.0, .reverses = true, .holonomic = true,
            .rests_exactly = false, .max_speed = v_max_, .max_turn_rate = 0.0};
  }

  // The acceleration is limited at the start of the step so that each velocity ends within
  // its limit (as the bicycle's); the heading never changes.
  State step(const State& s, const Control& u) const override {
    const double ax = clamp(u[0], (-v_max_ - s[3]) / kDt, (v_max_ - s[3]) / kDt);
    const double ay = clamp(u[1], (-v_max_ - s[4]) / kDt, (v_max_ - s[4]) / kDt);
    const FixedState<5> x1 = rk4<5>(s.head<5>(), kDt, [&](const FixedState<5>& x) {
      FixedState<5> d;
      d << x[3], x[4], 0.0, ax, ay;
      return d;
    });
    return x1;
  }
  Control hold_control(const State&) const override { return Control::Zero(2); }
  Control control_lower() const override { return Eigen::Vector2d(-a_max_, -a_max_); }
  Control control_upper() const override { return Eigen::Vector2d(a_max_, a_max_); }
  std::pair<State, State> velocity_box() const override {
    State lo = State::Zero(5), hi = State::Zero(5);
    lo[3] = lo[4] = -v_max_;
    hi[3] = hi[4] = v_max_;
    return {lo, hi};
  }
  std::string state_limit_violation(const State& s, double tol) const override {
    return std::abs(s[3]) > v_max_ + tol || std::abs(s[4]) > v_max_ + tol ? "speed out of limits" : "";
  }

 private:
  LimitTable<2> limits_;
  double v_max_, a_max_;
};

TEST(PointRobot, OneFileAddsAModelThatEveryPlannerPlansFor) {
  const ModelRegistration registered({"point", PointRobot::specs(), [](const LimitOverrides& o) {
                                        return std::make_unique<PointRobot>(o);
                                      }});
  // A wall with a gap, and a limit override as any problem may carry.
  const Problem p = test::make_problem(
      {{"model", "point"},
       {"limits", {{"point", {{"v_max", 0.7}}}}},
       {"map", {{"obstacles", {{{"type", "rect"}, {"min", {2.5, -20}}, {"max", {3.0, -0.8}}},
                               {{"type", "rect"}, {"min", {2.5, 0.8}}, {"max", {3.0, 20}}}}}}},
       {"goal", {6, 1}},
       {"goal_radius", 0.4},
       {"time_limit_s", 20.0}});
  EXPECT_DOUBLE_EQ(p.model->limit("v_max"), 0.7);
  for (const std::string planner : {"bowconnect", "bow", "rrt"}) {
    int solved = 0;
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const PlanResult r = test::plan_with(p, planner, seed, 20.0, {{"deterministic", planner != "rrt"}});
      if (!r.solved) continue;
      ++solved;
      EXPECT_EQ(r.trajectory.model, "point");
      const auto rep = check_feasibility(p, r.trajectory);
      EXPECT_TRUE(rep.ok) << planner << ": " << (rep.reasons.empty() ? "" : rep.reasons.front());
    }
    EXPECT_EQ(solved, 2) << planner;
  }
  // Problems name it like any other model; a map fits it by dimension.
  const auto fits = candidate_models(nlohmann::json::object(), 2);
  EXPECT_NE(std::find(fits.begin(), fits.end(), "point"), fits.end());
}

TEST(PointRobot, UnregisteredWhenItsRegistrationEnds) {
  { const ModelRegistration r({"point", PointRobot::specs(), [](const LimitOverrides& o) { return std::make_unique<PointRobot>(o); }}); }
  const auto names = model_names();
  EXPECT_EQ(std::find(names.begin(), names.end(), "point"), names.end());
}

}  // namespace
}  // namespace bowc
