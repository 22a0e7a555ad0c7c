#include "model/bicycle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bowc {

const std::array<LimitSpec, 6>& Bicycle::specs() {
  static const std::array<LimitSpec, 6> s{{
      {"wheelbase", 0.69, "m", "distance between the axles"},
      {"v_max", 1.0, "m/s", "largest forward speed"},
      {"a_max", 0.5, "m/s^2", "largest acceleration command magnitude"},
      {"delta_max", 0.6981, "rad", "largest steering angle"},
      {"delta_rate_max", 0.6981, "rad/s", "largest steering-rate command magnitude"},
      {"v_min", 0.0, "m/s", "lowest speed: 0 drives forward only, a negative value lets it reverse", true},
  }};
  return s;
}

Bicycle::Bicycle(const std::map<std::string, double>& overrides) : limits_(specs()) {
  for (const auto& [k, v] : overrides) limits_.set(k, v);
  wheelbase_ = limits_.get("wheelbase");
  v_max_ = limits_.get("v_max");
  a_max_ = limits_.get("a_max");
  delta_max_ = limits_.get("delta_max");
  delta_rate_max_ = limits_.get("delta_rate_max");
  v_min_ = limits_.get("v_min");
  if (v_min_ > 0.0) throw std::invalid_argument("v_min must not be above 0 (the car must be able to stop)");
  steering_.emplace(*this, StopAndGoSteering::Car{wheelbase_, a_max_, delta_max_, delta_rate_max_, v_max_});
}

std::span<const int> Bicycle::velocity_indices() const {
  static const int idx[] = {3, 4};  // at rest: v = 0 and the wheels straight (MODELS.md, checker)
  return idx;
}
std::span<const std::string> Bicycle::state_names() const {
  static const std::string n[] = {"x", "y", "theta", "v", "delta"};
  return n;
}
std::span<const std::string> Bicycle::control_names() const {
  static const std::string n[] = {"a", "delta_rate"};
  return n;
}

std::span<const std::string> Bicycle::control_units() const {
  static const std::string u[] = {"m/s²", "rad/s"};
  return u;
}

State Bicycle::step(const State& s, const Control& u) const {
  const double a = clamp(u[0], (v_min_ - s[3]) / kDt, (v_max_ - s[3]) / kDt);
  const double dr = clamp(u[1], (-delta_max_ - s[4]) / kDt, (delta_max_ - s[4]) / kDt);
  const double inv_l = 1.0 / wheelbase_;
  const FixedState<5> x0 = s.head<5>();
  const FixedState<5> x1 = rk4<5>(x0, kDt, [&](const FixedState<5>& x) {
    FixedState<5> d;
    d << x[3] * std::cos(x[2]), x[3] * std::sin(x[2]), x[3] * std::tan(x[4]) * inv_l, a, dr;
    return d;
  });
  return x1;
}

// The bicycle has no lag (v' = a, delta' = delta_rate), so a constant control integrates
// backwards stably; it is only trimmed so that the earlier v and delta stay in their limits,
// which also keeps the forward step's own control limiting inactive.
std::optional<MotionModel::ReverseStep> Bicycle::reverse_step(const State& s1, const Control& command) const {
  Control u(2);
  u[0] = clamp(clamp(command[0], -a_max_, a_max_), (s1[3] - v_max_) / kDt, (s1[3] - v_min_) / kDt);
  u[1] = clamp(clamp(command[1], -delta_rate_max_, delta_rate_max_), (s1[4] - delta_max_) / kDt,
               (s1[4] + delta_max_) / kDt);
  State s0 = s1;
  s0[3] = clamp(s1[3] - kDt * u[0], v_min_, v_max_);
  s0[4] = clamp(s1[4] - kDt * u[1], -delta_max_, delta_max_);
  s0 = recover_pose(s1, s0, 2, 2, [&](const State& x) { return step(x, u); });
  return ReverseStep{s0, u};
}

Control Bicycle::window_control(const State& s, const Control& z, bool backward) const {
  const double v_t = v_min_ + (v_max_ - v_min_) * z[0], d_t = delta_max_ * (2.0 * z[1] - 1.0);
  const double sign = backward ? -1.0 : 1.0;  // backwards in time, approaching the target means the opposite rate
  return Eigen::Vector2d(clamp(sign * (v_t - s[3]) / 0.5, -a_max_, a_max_),
                         clamp(sign * (d_t - s[4]) / 0.3, -delta_rate_max_, delta_rate_max_));
}

std::optional<Control> Bicycle::aim_unit(const State& s, const Vec3& target, bool backward) const {
  // Top forward speed on the arc through the target, the steering clamped to its lock.
  const auto k = curvature_through(s[0], s[1], s[2], target, backward);
  if (!k || v_max_ <= 0.0) return std::nullopt;
  const double delta = std::clamp(std::atan(wheelbase_ * *k), -delta_max_, delta_max_);
  return Eigen::Vector2d(1.0, std::clamp(0.5 * (delta / delta_max_ + 1.0), 0.0, 1.0));
}

Control Bicycle::hold_control(const State&) const { return Eigen::Vector2d(0.0, 0.0); }

Control Bicycle::control_lower() const { return Eigen::Vector2d(-a_max_, -delta_rate_max_); }
Control Bicycle::control_upper() const { return Eigen::Vector2d(a_max_, delta_rate_max_); }

std::pair<State, State> Bicycle::velocity_box() const {
  State lo = State::Zero(kStateDim), hi = State::Zero(kStateDim);
  lo[3] = v_min_;
  lo[4] = -delta_max_;
  hi[3] = v_max_;
  hi[4] = delta_max_;
  return {lo, hi};
}

std::string Bicycle::state_limit_violation(const State& s, double tol) const {
  if (s[3] < v_min_ - tol || s[3] > v_max_ + tol) return "speed out of limits";
  if (std::abs(s[4]) > delta_max_ + tol) return "steering angle out of limits";
  return {};
}

}  // namespace bowc
