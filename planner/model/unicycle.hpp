#pragma once
// Differential drive with first-order, rate-limited speed and yaw-rate response (MODELS.md).
// state [x, y, theta, v, omega], control [v_cmd, omega_cmd].
#include <map>

#include "model/model_base.hpp"

namespace bowc {

class Unicycle final : public MotionModel {
 public:
  static constexpr int kStateDim = 5;
  static constexpr int kControlDim = 2;
  static constexpr double kTau = 0.1;  // fixed by MODELS.md
  static const std::array<LimitSpec, 4>& specs();

  explicit Unicycle(const std::map<std::string, double>& overrides = {});

  std::string_view name() const override { return "unicycle"; }
  int state_dim() const override { return kStateDim; }
  int control_dim() const override { return kControlDim; }
  int position_dim() const override { return 2; }
  int heading_index() const override { return 2; }
  std::span<const int> velocity_indices() const override;
  std::span<const std::string> state_names() const override;
  std::span<const std::string> control_names() const override;
  std::span<const std::string> control_units() const override;
  std::span<const LimitSpec> limit_specs() const override { return specs(); }
  double limit(std::string_view n) const override { return limits_.get(n); }
  ModelCapabilities capabilities() const override {
    return {.turns_in_place = true, .min_turning_radius_m = 0.0, .reverses = false, .holonomic = false, .rests_exactly = false, .max_speed = v_max_, .max_turn_rate = omega_max_};
  }

  State step(const State& s, const Control& u) const override;
  std::optional<ReverseStep> reverse_step(const State& s1, const Control& command) const override;
  Control hold_control(const State& s) const override;
  double velocity_lag_s() const override { return kTau; }
  Control control_lower() const override;
  Control control_upper() const override;
  std::optional<Control> aim_unit(const State& s, const Vec3& target, bool backward) const override;
  std::pair<State, State> velocity_box() const override;
  std::string state_limit_violation(const State& s, double tol) const override;

 private:
  LimitTable<4> limits_;
  double v_max_, omega_max_, a_max_, alpha_max_;
};

}  // namespace bowc
