#include "model/unicycle2.hpp"

#include <cmath>
#include <stdexcept>

namespace bowc {

const std::array<LimitSpec, 5>& Unicycle2::specs() {
  static const std::array<LimitSpec, 5> s{{
      {"v_min", -0.5, "m/s", "lowest speed (negative: it may reverse)", true},
      {"v_max", 0.5, "m/s", "highest speed"},
      {"omega_max", 0.5, "rad/s", "largest yaw rate, either way"},
      {"a_max", 0.25, "m/s^2", "largest linear acceleration, either way"},
      {"alpha_max", 0.25, "rad/s^2", "largest yaw acceleration, either way"},
  }};
  return s;
}

Unicycle2::Unicycle2(const std::map<std::string, double>& overrides) : limits_(specs()) {
  for (const auto& [k, v] : overrides) limits_.set(k, v);
  v_min_ = limits_.get("v_min");
  v_max_ = limits_.get("v_max");
  omega_max_ = limits_.get("omega_max");
  a_max_ = limits_.get("a_max");
  alpha_max_ = limits_.get("alpha_max");
  if (v_min_ > v_max_) throw std::invalid_argument("v_min must not exceed v_max");
}

std::span<const int> Unicycle2::velocity_indices() const {
  static const int idx[] = {3, 4};
  return idx;
}
std::span<const std::string> Unicycle2::state_names() const {
  static const std::string n[] = {"x", "y", "theta", "v", "omega"};
  return n;
}
std::span<const std::string> Unicycle2::control_names() const {
  static const std::string n[] = {"a", "omega_dot"};
  return n;
}
std::span<const std::string> Unicycle2::control_units() const {
  static const std::string u[] = {"m/s^2", "rad/s^2"};
  return u;
}

State Unicycle2::step(const State& s, const Control& u) const {
  const double a = u[0], alpha = u[1];
  FixedState<5> x = euler<5>(s.head<5>(), kDt, [&](const FixedState<5>& q) {
    FixedState<5> d;
    d << q[3] * std::cos(q[2]), q[3] * std::sin(q[2]), q[4], a, alpha;
    return d;
  });
  return x;
}

std::optional<MotionModel::ReverseStep> Unicycle2::reverse_step(const State& s1, const Control& command) const {
  // The earlier speed v0 = v1 - dt a must lie within [v_min, v_max]: that bounds a as well.
  const double a_lo = std::max(-a_max_, (s1[3] - v_max_) / kDt), a_hi = std::min(a_max_, (s1[3] - v_min_) / kDt);
  const double w_lo = std::max(-alpha_max_, (s1[4] - omega_max_) / kDt), w_hi = std::min(alpha_max_, (s1[4] + omega_max_) / kDt);
  if (a_lo > a_hi || w_lo > w_hi) return std::nullopt;
  Control u(2);
  u << clamp(command[0], a_lo, a_hi), clamp(command[1], w_lo, w_hi);
  State s0(5);
  s0[3] = s1[3] - kDt * u[0];
  s0[4] = s1[4] - kDt * u[1];
  s0[2] = s1[2] - kDt * s0[4];
  s0[0] = s1[0] - kDt * s0[3] * std::cos(s0[2]);
  s0[1] = s1[1] - kDt * s0[3] * std::sin(s0[2]);
  return ReverseStep{s0, u};
}

Control Unicycle2::window_control(const State& s, const Control& z, bool backward) const {
  const double v_t = v_min_ + (v_max_ - v_min_) * z[0], w_t = omega_max_ * (2.0 * z[1] - 1.0);
  const double sign = backward ? -1.0 : 1.0;  // backwards in time, approaching the target means the opposite rate
  return Eigen::Vector2d(clamp(sign * (v_t - s[3]) / 0.5, -a_max_, a_max_), clamp(sign * (w_t - s[4]) / 0.5, -alpha_max_, alpha_max_));
}

Control Unicycle2::hold_control(const State&) const { return Eigen::Vector2d(0.0, 0.0); }

Control Unicycle2::control_lower() const { return Eigen::Vector2d(-a_max_, -alpha_max_); }
Control Unicycle2::control_upper() const { return Eigen::Vector2d(a_max_, alpha_max_); }

std::pair<State, State> Unicycle2::velocity_box() const {
  State lo = State::Zero(kStateDim), hi = State::Zero(kStateDim);
  lo[3] = v_min_;
  lo[4] = -omega_max_;
  hi[3] = v_max_;
  hi[4] = omega_max_;
  return {lo, hi};
}

std::string Unicycle2::state_limit_violation(const State& s, double tol) const {
  if (s[3] < v_min_ - tol || s[3] > v_max_ + tol) return "speed out of limits";
  if (std::abs(s[4]) > omega_max_ + tol) return "yaw rate out of limits";
  return {};
}

}  // namespace bowc
