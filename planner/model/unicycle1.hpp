#pragma once
// Dynobench's first-order unicycle (unicycle1_v0, _v1, _v2): state [x, y, theta], control
// [v, omega] applied directly, one explicit Euler step of 0.1 s (angles are not wrapped,
// as for our other models; io/dynobench wraps them on the way out). The three
// variants differ only in their bounds, which are this model's limits (v_min below zero
// lets it reverse; v_min above zero means it cannot turn in place).
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "model/dubins_steering.hpp"
#include "model/model_base.hpp"
#include "model/steering.hpp"

namespace bowc {

class Unicycle1;

// Unicycle1's steering: turn in place to face the goal (or away from it, reversing, when
// that turns less), drive straight, turn in place to the goal's heading. Each leg splits its
// angle or distance into equal steps within the bounds, so that Euler steps land on it.
class TurnDriveTurn final : public SteeringFunction {
 public:
  explicit TurnDriveTurn(const Unicycle1& m) : m_(m) {}
  // The bridge's duration (s).
  double score(const State& from, const State& to) const override;
  std::optional<Bridge> steer(const State& from, const State& to, BridgeCounters& counters) const override;

 private:
  const Unicycle1& m_;
};

class Unicycle1 final : public MotionModel {
 public:
  static constexpr int kStateDim = 3;
  static constexpr int kControlDim = 2;
  // The limits with a variant's defaults (v_min, v_max, omega_min, omega_max).
  static std::array<LimitSpec, 4> specs(double v_min, double v_max, double omega_min, double omega_max);

  // Throws std::invalid_argument when a lower bound lies above its upper one.
  Unicycle1(std::string name, const std::array<LimitSpec, 4>& specs, const std::map<std::string, double>& overrides = {});
  Unicycle1(const Unicycle1&) = delete;  // its steering function refers to it
  Unicycle1& operator=(const Unicycle1&) = delete;

  std::string_view name() const override { return name_; }
  int state_dim() const override { return kStateDim; }
  int control_dim() const override { return kControlDim; }
  int position_dim() const override { return 2; }
  int heading_index() const override { return 2; }
  std::span<const int> velocity_indices() const override { return {}; }
  std::span<const std::string> state_names() const override;
  std::span<const std::string> control_names() const override;
  std::span<const std::string> control_units() const override;
  std::span<const LimitSpec> limit_specs() const override { return limits_.specs(); }
  double limit(std::string_view n) const override { return limits_.get(n); }
  // No velocity in the state, so every pose is a state it can start from ("at rest").
  ModelCapabilities capabilities() const override;
  // Rotate, drive straight, rotate, when it can turn in place (or a Dubins path near full
  // speed, whichever is faster); a Dubins path solved on the Euler steps when it cannot turn
  // in place and only drives forwards (or one with tighter arcs where that sweeps a wall).
  const SteeringFunction* steering() const override { return steering_.get(); }

  State step(const State& s, const Control& u) const override;
  // Exact: the earlier heading from omega, then the position from the earlier heading.
  std::optional<ReverseStep> reverse_step(const State& s1, const Control& command) const override;
  Control hold_control(const State& s) const override;
  Control control_lower() const override;
  Control control_upper() const override;
  std::pair<State, State> velocity_box() const override;
  std::string state_limit_violation(const State&, double) const override { return {}; }

 private:
  friend class TurnDriveTurn;
  // Arcs at arc_speed and turn_share of each side's turn rate.
  DubinsSteeringSpec dubins_spec(double arc_speed, double min_speed, double turn_share = 0.9) const;
  static constexpr double kTightTurnShare = 0.95;  // the tighter arcs' (unicycle1.cpp)
  std::string name_;
  LimitTable<4> limits_;
  double v_min_, v_max_, omega_min_, omega_max_;
  bool in_place_;  // stops and turns both ways: it turns in place
  std::unique_ptr<const SteeringFunction> steering_;
};
}  // namespace bowc
