#pragma once
// Dynobench's planar quadrotor (quad2d_v0): state [x, y, theta, xd, yd, thetad], control
// [u1, u2], each rotor's thrust in units of half the weight (1, 1 hovers), one explicit Euler
// step of 0.01 s:
//   f_i = u_i m g / 2;  xdd = -(f1 + f2) sin theta / m;  ydd = (f1 + f2) cos theta / m - g;
//   thetadd = l (f1 - f2) / I.
// Its speeds and tilt rate are state limits, not clamped (step_keeps_limits false). Open loop
// it tips over within a second, so BOW's candidates are velocity targets that a cascaded
// controller tracks (window_control), and it steers to a hover by the same controller.
#include <map>
#include <optional>

#include "model/model_base.hpp"
#include "model/steering.hpp"

namespace bowc {

class Quad2d;

// To a state at rest (a hover: Dynobench's quadrotor goals are), by the position controller:
// simulated until every component is within 1e-6 of the target, or declined.
class HoverSteering final : public SteeringFunction {
 public:
  explicit HoverSteering(const Quad2d& m) : m_(m) {}
  // An estimate of the flight's duration (s), or -1 for a target that is not at rest.
  double score(const State& from, const State& to) const override;
  std::optional<Bridge> steer(const State& from, const State& to, BridgeCounters& counters) const override;
  bool reaches_moving_states() const override { return false; }

 private:
  const Quad2d& m_;
};

class Quad2d final : public MotionModel {
 public:
  static constexpr int kStateDim = 6;
  static constexpr int kControlDim = 2;
  static constexpr double kG = 9.81;
  static const std::array<LimitSpec, 6>& specs();

  explicit Quad2d(const std::map<std::string, double>& overrides = {});
  Quad2d(const Quad2d&) = delete;  // its steering function refers to it
  Quad2d& operator=(const Quad2d&) = delete;

  std::string_view name() const override { return "quad2d_v0"; }
  double dt() const override { return 0.01; }
  int state_dim() const override { return kStateDim; }
  int control_dim() const override { return kControlDim; }
  int position_dim() const override { return 2; }
  int heading_index() const override { return 2; }  // the tilt
  std::span<const int> velocity_indices() const override;
  // Dynobench's weights are for the position, the tilt, the velocity vector and the tilt rate.
  std::vector<std::vector<int>> distance_groups() const override { return {{0, 1}, {2}, {3, 4}, {5}}; }
  std::span<const std::string> state_names() const override;
  std::span<const std::string> control_names() const override;
  std::span<const std::string> control_units() const override;
  std::span<const LimitSpec> limit_specs() const override { return specs(); }
  double limit(std::string_view n) const override { return limits_.get(n); }
  // It moves in any direction by tilting; a hover is exact (u = 1, 1 at zero tilt).
  ModelCapabilities capabilities() const override {
    return {.turns_in_place = true, .min_turning_radius_m = 0.0, .reverses = true, .holonomic = true,
            .rests_exactly = true, .step_keeps_limits = false, .max_speed = cruise_, .max_turn_rate = omega_max_};
  }
  const SteeringFunction* steering() const override { return &*steering_; }

  State step(const State& s, const Control& u) const override;
  // Exact: the earlier tilt rate, tilt, velocities, then position; nullopt past a limit.
  std::optional<ReverseStep> reverse_step(const State& s1, const Control& command) const override;
  // z = a target velocity in [-cruise, cruise]^2 (kCruise, or 0.8 v_max when that is less), tracked with a time constant of
  // kVelocityLag by tilting (backwards in time, the law that converges in reverse time).
  Control window_control(const State& s, const Control& z, bool backward) const override;
  double velocity_lag_s() const override { return kVelocityLag; }
  Control hold_control(const State& s) const override;
  Control control_lower() const override;
  Control control_upper() const override;
  std::pair<State, State> velocity_box() const override;
  std::string state_limit_violation(const State& s, double tol) const override;

  // The rotor thrusts that give acceleration `a` (m/s^2, world frame) from state s, by tilting
  // toward it at the attitude loop's rate; `reverse`: the loop that converges backwards in time.
  Control thrust_for(const State& s, double ax, double ay, bool reverse) const;

 private:
  static constexpr double kCruise = 2.0;       // m/s: the window's velocity targets
  static constexpr double kVelocityLag = 0.5;  // s
  // (xdd, ydd, thetadd) at tilt theta under u: the one statement of its dynamics.
  Vec3 accelerations(double theta, const Control& u) const;
  LimitTable<6> limits_;
  double u_max_, v_max_, omega_max_, mass_, inertia_, arm_, cruise_;
  std::optional<HoverSteering> steering_;
};

}  // namespace bowc
