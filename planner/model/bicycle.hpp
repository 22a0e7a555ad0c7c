#pragma once
// Kinematic bicycle with front steering (MODELS.md): state [x, y, theta, v, delta], control
// [a, delta_rate]. The control is limited at the start of each step so that v and delta end
// the step within their limits; the returned control is the one given. Forward only by
// default; a negative v_min lets it reverse.
#include <map>
#include <optional>

#include "model/model_base.hpp"
#include "model/stop_and_go_steering.hpp"

namespace bowc {

class Bicycle final : public MotionModel {
 public:
  static constexpr int kStateDim = 5;
  static constexpr int kControlDim = 2;
  static const std::array<LimitSpec, 6>& specs();

  explicit Bicycle(const std::map<std::string, double>& overrides = {});
  Bicycle(const Bicycle&) = delete;  // its steering function refers to it
  Bicycle& operator=(const Bicycle&) = delete;

  std::string_view name() const override { return "bicycle"; }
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
  // A car: no turning in place, forward only, and its control limiting stops it exactly.
  ModelCapabilities capabilities() const override {
    return {.turns_in_place = false, .min_turning_radius_m = wheelbase_ / std::tan(delta_max_), .reverses = v_min_ < 0.0,
            .holonomic = false, .rests_exactly = true, .max_speed = std::max(v_max_, -v_min_),
            .max_turn_rate = std::max(v_max_, -v_min_) * std::tan(delta_max_) / wheelbase_};
  }
  const SteeringFunction* steering() const override { return &*steering_; }

  State step(const State& s, const Control& u) const override;
  std::optional<ReverseStep> reverse_step(const State& s1, const Control& command) const override;
  Control hold_control(const State& s) const override;
  // z = (target speed, target steering angle) in the unit square, tracked with time
  // constants of 0.5 s and 0.3 s: a constant (a, delta_rate) held for a 3 s window only
  // ramps into the speed and steering limits.
  Control window_control(const State& s, const Control& z, bool backward) const override;
  std::optional<Control> aim_unit(const State& s, const Vec3& target, bool backward) const override;
  Control control_lower() const override;
  Control control_upper() const override;
  std::pair<State, State> velocity_box() const override;
  std::string state_limit_violation(const State& s, double tol) const override;

 private:
  LimitTable<6> limits_;
  double wheelbase_, v_max_, a_max_, delta_max_, delta_rate_max_;
  double v_min_ = 0.0;  // below 0: it may reverse
  std::optional<StopAndGoSteering> steering_;  // made once the limits are known
};

}  // namespace bowc
