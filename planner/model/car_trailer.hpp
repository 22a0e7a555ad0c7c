#pragma once
// Dynobench's car with one trailer (car1_v0): state [x, y, theta0, theta1] (the car's and
// the trailer's headings), control [v, phi] (speed, steering angle) applied directly, one
// explicit Euler step of 0.1 s:
//   x' = v cos theta0, y' = v sin theta0, theta0' = v / l tan phi, theta1' = v / d sin(theta0 - theta1),
// angles not wrapped (io/dynobench wraps them on the way out). It reverses when v_min < 0.
#include <map>
#include <optional>

#include "model/dubins_steering.hpp"
#include "model/model_base.hpp"

namespace bowc {

class CarTrailer final : public MotionModel {
 public:
  static constexpr int kStateDim = 4;
  static constexpr int kControlDim = 2;
  static const std::array<LimitSpec, 5>& specs();

  // Throws std::invalid_argument when v_min lies above v_max.
  explicit CarTrailer(const std::map<std::string, double>& overrides = {});
  CarTrailer(const CarTrailer&) = delete;  // its steering function refers to it
  CarTrailer& operator=(const CarTrailer&) = delete;

  std::string_view name() const override { return "car1_v0"; }
  int state_dim() const override { return kStateDim; }
  int control_dim() const override { return kControlDim; }
  int position_dim() const override { return 2; }
  int heading_index() const override { return 2; }
  std::span<const int> velocity_indices() const override { return {}; }
  std::span<const int> other_angle_indices() const override;
  std::span<const std::string> state_names() const override;
  std::span<const std::string> control_names() const override;
  std::span<const std::string> control_units() const override;
  std::span<const LimitSpec> limit_specs() const override { return specs(); }
  double limit(std::string_view n) const override { return limits_.get(n); }
  ModelCapabilities capabilities() const override {
    return {.turns_in_place = false, .min_turning_radius_m = wheelbase_ / std::tan(phi_max_), .reverses = v_min_ < 0.0,
            .holonomic = false, .rests_exactly = true, .max_speed = std::max(std::abs(v_min_), v_max_),
            .max_turn_rate = v_max_ * std::tan(phi_max_) / wheelbase_};
  }

  // Forwards along a Dubins path, the trailer's angle met by the segments' controls.
  const SteeringFunction* steering() const override { return steering_ ? &*steering_ : nullptr; }

  State step(const State& s, const Control& u) const override;
  State steps(const State& s, const Control& u, int n) const override;
  // Exact but for the trailer's angle, which solves t + c sin(theta0 - t) = theta1 by Newton
  // (|c| = dt |v| / d is small, so it converges in a few iterations).
  std::optional<ReverseStep> reverse_step(const State& s1, const Control& command) const override;
  Control hold_control(const State& s) const override;
  Control control_lower() const override;
  Control control_upper() const override;
  std::pair<State, State> velocity_box() const override;
  std::string state_limit_violation(const State&, double) const override { return {}; }

  double hitch_length() const { return hitch_; }

 private:
  LimitTable<5> limits_;
  double v_min_, v_max_, phi_max_, wheelbase_, hitch_;
  std::optional<DubinsSteering> steering_;
};

}  // namespace bowc
