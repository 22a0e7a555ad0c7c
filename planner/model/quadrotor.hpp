#pragma once
// Velocity-commanded multirotor (MODELS.md): state [x, y, z, yaw, vx, vy, vz, yaw_rate] with
// world-frame velocities; control [vx_cmd, vy_cmd, vz_cmd, yaw_rate_cmd] with the horizontal
// part in the body frame, rotated into the world by the yaw at the start of the step.
#include <map>

#include "model/model_base.hpp"

namespace bowc {

class Quadrotor final : public MotionModel {
 public:
  static constexpr int kStateDim = 8;
  static constexpr int kControlDim = 4;
  static constexpr double kTauXY = 0.5, kTauZ = 0.4, kTauYaw = 0.3;  // fixed by MODELS.md
  static const std::array<LimitSpec, 5>& specs();

  explicit Quadrotor(const std::map<std::string, double>& overrides = {});

  std::string_view name() const override { return "quadrotor"; }
  int state_dim() const override { return kStateDim; }
  int control_dim() const override { return kControlDim; }
  int position_dim() const override { return 3; }
  int heading_index() const override { return 3; }
  std::span<const int> velocity_indices() const override;
  std::span<const std::string> state_names() const override;
  std::span<const std::string> control_names() const override;
  std::span<const std::string> control_units() const override;
  std::span<const LimitSpec> limit_specs() const override { return specs(); }
  double limit(std::string_view n) const override { return limits_.get(n); }
  ModelCapabilities capabilities() const override {
    return {.turns_in_place = true, .min_turning_radius_m = 0.0, .reverses = true, .holonomic = true, .rests_exactly = false, .max_speed = vxy_max_, .max_turn_rate = yaw_rate_max_};
  }

  State step(const State& s, const Control& u) const override;
  std::optional<ReverseStep> reverse_step(const State& s1, const Control& command) const override;
  Control hold_control(const State& s) const override;
  double velocity_lag_s() const override { return kTauXY; }
  Control control_lower() const override;
  Control control_upper() const override;
  bool control_within_bounds(const Control& u, double tol) const override;
  // The horizontal command lives in a disc; the unit square maps onto it by the elliptical
  // grid mapping, a smooth bijection, so that BOW's GP sees a smooth objective.
  Control control_from_unit(const Control& z) const override;
  Control unit_from_control(const Control& u) const override;
  // Half the draws uniform over the horizontal speed disc, half slow (speed vxy_max * U^2,
  // direction uniform); vertical speed and yaw rate uniform: climbing through a hole in a
  // floor needs a near-vertical command, 2% of a uniform draw and 20% of this one
  // (docs/MEASUREMENTS.md, "Slow candidates for the quadrotor").
  Control sample_unit(Rng& rng) const override;
  std::optional<Control> aim_unit(const State& s, const Vec3& target, bool backward) const override;
  std::pair<State, State> velocity_box() const override;
  std::string state_limit_violation(const State& s, double tol) const override;

 private:
  LimitTable<5> limits_;
  double vxy_max_, vz_max_, yaw_rate_max_, a_max_, yaw_accel_max_;
};

}  // namespace bowc
