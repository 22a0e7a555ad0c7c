#pragma once
// Dynobench's second-order unicycle (unicycle2_v0): state [x, y, theta, v, omega], control
// [a, omega_dot], one explicit Euler step of 0.1 s (positions move with the step's starting
// speed and heading; the angle is not wrapped, as for our other models, and io/dynobench
// wraps it on the way out). Speed and yaw rate are state limits, not clamped.
#include <map>
#include <optional>

#include "model/model_base.hpp"
#include "model/steering.hpp"

namespace bowc {

class Unicycle2;

// Unicycle2's steering to a state at rest (its goals are): brake to a stop, turn in place to
// face the target (or away, reversing, when that turns less), drive straight, turn to the
// target's heading. Each leg is a bang-coast-bang profile of the acceleration, scaled so that
// Euler steps land on its angle or distance: from rest, n steps of +s, m of 0 and n of -s
// move a double integrator by exactly s dt^2 n (n + m) and end it at rest.
class StopTurnDriveTurn final : public SteeringFunction {
 public:
  explicit StopTurnDriveTurn(const Unicycle2& m) : m_(m) {}
  // The bridge's duration (s), or -1 for a target that is not at rest.
  double score(const State& from, const State& to) const override;
  std::optional<Bridge> steer(const State& from, const State& to, BridgeCounters& counters) const override;
  bool reaches_moving_states() const override { return false; }

 private:
  const Unicycle2& m_;
};

class Unicycle2 final : public MotionModel {
 public:
  static constexpr int kStateDim = 5;
  static constexpr int kControlDim = 2;
  static const std::array<LimitSpec, 5>& specs();

  // Throws std::invalid_argument when a lower bound lies above its upper one.
  explicit Unicycle2(const std::map<std::string, double>& overrides = {});
  Unicycle2(const Unicycle2&) = delete;  // its steering function refers to it
  Unicycle2& operator=(const Unicycle2&) = delete;

  std::string_view name() const override { return "unicycle2_v0"; }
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
  // Within a step of rest it can stop exactly (|v| <= a_max dt).
  ModelCapabilities capabilities() const override {
    return {.turns_in_place = true, .min_turning_radius_m = 0.0, .reverses = v_min_ < 0.0, .holonomic = false,
            .rests_exactly = true, .step_keeps_limits = false, .max_speed = std::max(std::abs(v_min_), v_max_), .max_turn_rate = omega_max_};
  }

  const SteeringFunction* steering() const override { return &*steering_; }

  State step(const State& s, const Control& u) const override;
  // Exact: the earlier velocities from the accelerations, then heading, then position.
  std::optional<ReverseStep> reverse_step(const State& s1, const Control& command) const override;
  Control hold_control(const State& s) const override;
  // z = (target speed, target yaw rate), tracked with a time constant of 0.5 s: it never
  // overshoots its target, so a window's states stay within the speed and yaw-rate limits.
  Control window_control(const State& s, const Control& z, bool backward) const override;
  Control control_lower() const override;
  Control control_upper() const override;
  std::pair<State, State> velocity_box() const override;
  std::string state_limit_violation(const State& s, double tol) const override;

 private:
  friend class StopTurnDriveTurn;
  LimitTable<5> limits_;
  double v_min_, v_max_, omega_max_, a_max_, alpha_max_;
  std::optional<StopTurnDriveTurn> steering_;
};

}  // namespace bowc
