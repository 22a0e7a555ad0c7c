#include "model/unicycle2.hpp"

#include <cmath>
#include <limits>
#include <numbers>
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
  steering_.emplace(*this);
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

namespace {

// The shortest bang-coast-bang profile (n steps of +s, m of 0, n of -s) that moves a double
// integrator from rest to rest by `total`, with |s| <= rate and peak |s| n dt <= speed.
struct Profile {
  int n = 0, m = 0;
  double s = 0.0;
};
std::optional<Profile> profile(double total, double rate, double speed) {
  if (std::abs(total) < 1e-15) return Profile{};
  if (!(rate > 0.0) || !(speed > 0.0)) return std::nullopt;
  const double a = std::abs(total);
  // n (n + m) >= a / (dt^2 rate) and n + m >= a / (dt speed); q = n + m.
  const double p = a / (kDt * kDt * rate);
  const int q0 = std::max(1, static_cast<int>(std::ceil(a / (kDt * speed) - 1e-9)));
  Profile best;
  int best_steps = std::numeric_limits<int>::max();
  for (int q = q0; q < q0 + 400; ++q) {
    const int n = std::max(1, static_cast<int>(std::ceil(p / q - 1e-9)));
    if (n > q) continue;
    if (n + q < best_steps) best_steps = n + q, best = {n, q - n, 0.0};
    if (q > best_steps) break;
  }
  if (best.n == 0) return std::nullopt;
  best.s = total / (kDt * kDt * best.n * (best.n + best.m));
  return best;
}

double profile_steps(double total, double rate, double speed) {
  const auto p = profile(total, rate, speed);
  return p ? 2 * p->n + p->m : 1e9;
}

}  // namespace

double StopTurnDriveTurn::score(const State& from, const State& to) const {
  if (std::abs(to[3]) > 1e-12 || std::abs(to[4]) > 1e-12) return -1.0;
  const double d = std::hypot(to[0] - from[0], to[1] - from[1]);
  const double face = d > 1e-9 ? std::atan2(to[1] - from[1], to[0] - from[0]) : from[2];
  const double w = m_.omega_max_, al = m_.alpha_max_;
  return kDt * (profile_steps(wrap_angle(face - from[2]), al, w) + profile_steps(d, m_.a_max_, m_.v_max_) +
                profile_steps(wrap_angle(to[2] - face), al, w)) +
         (std::abs(from[3]) / m_.a_max_ + std::abs(from[4]) / al);
}

std::optional<Bridge> StopTurnDriveTurn::steer(const State& from, const State& to, BridgeCounters& counters) const {
  ++counters.attempts;
  if (std::abs(to[3]) > 1e-12 || std::abs(to[4]) > 1e-12) return std::nullopt;
  Bridge b;
  b.states.push_back(from);
  auto push = [&](double a, double alpha) {
    Control u(2);
    u << a, alpha;
    b.controls.push_back(u);
    b.states.push_back(m_.step(b.states.back(), u));
  };
  // Brake: each rate set to undo the velocity within the step when it can.
  for (int k = 0; k < 400 && (b.states.back()[3] != 0.0 || b.states.back()[4] != 0.0); ++k) {
    const State& s = b.states.back();
    push(clamp(-s[3] / kDt, -m_.a_max_, m_.a_max_), clamp(-s[4] / kDt, -m_.alpha_max_, m_.alpha_max_));
    if (std::abs(b.states.back()[3]) < 1e-15) b.states.back()[3] = 0.0;
    if (std::abs(b.states.back()[4]) < 1e-15) b.states.back()[4] = 0.0;
  }
  const State rest = b.states.back();
  if (rest[3] != 0.0 || rest[4] != 0.0) return std::nullopt;
  const Facing f = facing(rest[0], rest[1], rest[2], to[0], to[1], m_.v_min_ < 0.0);
  const double face = f.heading, sign = f.sign;  // plain names: clang 14 cannot capture structured bindings
  const double d = sign * std::hypot(to[0] - rest[0], to[1] - rest[1]);
  auto leg = [&](double total, bool turning) {
    const double speed = turning ? m_.omega_max_ : (total >= 0.0 ? m_.v_max_ : -m_.v_min_);
    const auto p = profile(total, turning ? m_.alpha_max_ : m_.a_max_, speed);
    if (!p) return false;
    for (int k = 0; k < 2 * p->n + p->m; ++k) {
      const double r = k < p->n ? p->s : k < p->n + p->m ? 0.0 : -p->s;
      turning ? push(0.0, r) : push(r, 0.0);
    }
    // The profile ends at rest up to rounding: snap it, as the next leg assumes.
    b.states.back()[3] = std::abs(b.states.back()[3]) < 1e-12 ? 0.0 : b.states.back()[3];
    b.states.back()[4] = std::abs(b.states.back()[4]) < 1e-12 ? 0.0 : b.states.back()[4];
    return true;
  };
  if (!leg(wrap_angle(face - rest[2]), true) || !leg(d, false) || !leg(wrap_angle(to[2] - b.states.back()[2]), true))
    return std::nullopt;
  counters.steps += static_cast<long>(b.controls.size());
  // Replay from `from` without the snaps: the bridge is the model's own integration.
  State s = from;
  for (std::size_t k = 0; k < b.controls.size(); ++k) b.states[k + 1] = s = m_.step(s, b.controls[k]);
  b.error = state_distance(m_, s, to);
  if (b.controls.empty() || b.error > 1e-9 || !m_.state_limit_violation(s, 1e-9).empty()) return std::nullopt;
  for (const State& st : b.states)
    if (!m_.state_limit_violation(st, 1e-9).empty()) return std::nullopt;
  ++counters.solved;
  return b;
}

}  // namespace bowc
