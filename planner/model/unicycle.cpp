#include "model/unicycle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bowc {

const std::array<LimitSpec, 4>& Unicycle::specs() {
  static const std::array<LimitSpec, 4> s{{
      {"v_max", 1.0, "m/s", "largest forward speed (and speed command)"},
      {"omega_max", 0.6981, "rad/s", "largest yaw rate (and yaw-rate command)"},
      {"a_max", 0.5, "m/s^2", "largest linear acceleration"},
      {"alpha_max", 2.0472, "rad/s^2", "largest yaw acceleration"},
  }};
  return s;
}

Unicycle::Unicycle(const std::map<std::string, double>& overrides) : limits_(specs()) {
  for (const auto& [k, v] : overrides) limits_.set(k, v);
  v_max_ = limits_.get("v_max");
  omega_max_ = limits_.get("omega_max");
  a_max_ = limits_.get("a_max");
  alpha_max_ = limits_.get("alpha_max");
}

std::span<const int> Unicycle::velocity_indices() const {
  static const int idx[] = {3, 4};
  return idx;
}
std::span<const std::string> Unicycle::state_names() const {
  static const std::string n[] = {"x", "y", "theta", "v", "omega"};
  return n;
}
std::span<const std::string> Unicycle::control_names() const {
  static const std::string n[] = {"v_cmd", "omega_cmd"};
  return n;
}

std::span<const std::string> Unicycle::control_units() const {
  static const std::string u[] = {"m/s", "rad/s"};
  return u;
}

State Unicycle::step(const State& s, const Control& u) const {
  const double vc = u[0], wc = u[1];
  const FixedState<5> x0 = s.head<5>();
  const FixedState<5> x1 = rk4<5>(x0, kDt, [&](const FixedState<5>& x) {
    FixedState<5> d;
    d << x[3] * std::cos(x[2]), x[3] * std::sin(x[2]), x[4],
        clamp((vc - x[3]) / kTau, -a_max_, a_max_), clamp((wc - x[4]) / kTau, -alpha_max_, alpha_max_);
    return d;
  });
  return x1;
}

namespace {
// One lagged velocity component, backwards: the earlier value x0 (moved from x1 toward
// `want`) and the command c that carries x0 to x1 in one unsaturated RK4 step. The step
// stays unsaturated when |c - x0| <= rate * tau; x0 and c must lie in [lo, hi].
std::optional<std::pair<double, double>> lag_back(double x1, double want, double rho, double rate_tau,
                                                  double lo, double hi) {
  const double dmax = 0.98 * (1.0 - rho) * rate_tau;  // 2% off the saturation boundary
  // c = (x1 - rho x0) / (1 - rho) lies in [lo, hi] iff x0 in [(x1 - (1-rho) hi)/rho, (x1 - (1-rho) lo)/rho].
  const double a = std::max({x1 - dmax, lo, (x1 - (1.0 - rho) * hi) / rho});
  const double b = std::min({x1 + dmax, hi, (x1 - (1.0 - rho) * lo) / rho});
  if (a > b) return std::nullopt;
  const double x0 = clamp(want, a, b);
  const double c = clamp((x1 - rho * x0) / (1.0 - rho), lo, hi);
  return std::make_pair(x0, c);
}
}  // namespace

std::optional<MotionModel::ReverseStep> Unicycle::reverse_step(const State& s1, const Control& command) const {
  const double rho = rk4_lag_factor(kDt / kTau);
  const auto v = lag_back(s1[3], command[0], rho, a_max_ * kTau, 0.0, v_max_);
  const auto w = lag_back(s1[4], command[1], rho, alpha_max_ * kTau, -omega_max_, omega_max_);
  if (!v || !w) return std::nullopt;
  Control u(2);
  u << v->second, w->second;
  State s0 = s1;
  s0[3] = v->first;
  s0[4] = w->first;
  s0 = recover_pose(s1, s0, 2, 2, [&](const State& x) { return step(x, u); });
  return ReverseStep{s0, u};
}

Control Unicycle::hold_control(const State& s) const {
  return Eigen::Vector2d(clamp(s[3], 0.0, v_max_), clamp(s[4], -omega_max_, omega_max_));
}

Control Unicycle::control_lower() const { return Eigen::Vector2d(0.0, -omega_max_); }
Control Unicycle::control_upper() const { return Eigen::Vector2d(v_max_, omega_max_); }

std::optional<Control> Unicycle::aim_unit(const State& s, const Vec3& target, bool backward) const {
  // The constant command on the arc through the target, at top speed unless the turn needs a
  // slower one.
  const auto k = curvature_through(s[0], s[1], s[2], target, backward);
  if (!k) return std::nullopt;
  const double v = std::abs(*k) * v_max_ > omega_max_ ? omega_max_ / std::abs(*k) : v_max_;
  return unit_from_control(Eigen::Vector2d(v, std::clamp(v * *k, -omega_max_, omega_max_))).cwiseMax(0.0).cwiseMin(1.0);
}

std::pair<State, State> Unicycle::velocity_box() const {
  State lo = State::Zero(kStateDim), hi = State::Zero(kStateDim);
  lo[4] = -omega_max_;
  hi[3] = v_max_;
  hi[4] = omega_max_;
  return {lo, hi};
}

std::string Unicycle::state_limit_violation(const State& s, double tol) const {
  if (s[3] < -tol || s[3] > v_max_ + tol) return "speed out of limits";
  if (std::abs(s[4]) > omega_max_ + tol) return "yaw rate out of limits";
  return {};
}

}  // namespace bowc
