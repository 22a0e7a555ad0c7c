#include "model/quad2d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bowc {

namespace {
// The cascade's gains: an attitude loop (a tilt-rate target kTiltGain x the tilt error, within
// kMaxTiltRate, tracked at kRateGain: critically damped at 15 rad/s) well inside the velocity
// loop (kVelocityLag) and the hover's position loop (critically damped at 3 rad/s). The rate
// target keeps a quadrotor turning over (Dynobench's recovery problems start upside down)
// within its tilt-rate limit.
constexpr double kTiltGain = 7.5, kRateGain = 30.0, kMaxTiltRate = 7.6;
constexpr double kMaxTilt = 0.6;                    // rad: the controller never asks for more
constexpr double kMaxAx = 3.0, kMinAy = -3.0, kMaxAy = 2.6;  // m/s^2: within the thrust at that tilt
constexpr double kHoverP = 9.0, kHoverD = 6.0;
constexpr int kMaxHoverSteps = 1500;  // 15 s
constexpr double kHoverTolerance = 1e-6;
}  // namespace

const std::array<LimitSpec, 6>& Quad2d::specs() {
  static const std::array<LimitSpec, 6> s{{
      {"u_max", 1.3, "", "largest rotor thrust, in units of half the weight"},
      {"v_max", 4.0, "m/s", "largest speed along x and along y"},
      {"omega_max", 8.0, "rad/s", "largest tilt rate, either way"},
      {"mass", 0.034, "kg", "mass m"},
      {"inertia", 1e-4, "kg m^2", "moment of inertia I"},
      {"arm", 0.1, "m", "rotor arm l"},
  }};
  return s;
}

Quad2d::Quad2d(const std::map<std::string, double>& overrides) : limits_(specs()) {
  for (const auto& [k, v] : overrides) limits_.set(k, v);
  u_max_ = limits_.get("u_max");
  v_max_ = limits_.get("v_max");
  omega_max_ = limits_.get("omega_max");
  mass_ = limits_.get("mass");
  inertia_ = limits_.get("inertia");
  arm_ = limits_.get("arm");
  cruise_ = std::min(kCruise, 0.8 * v_max_);
  if (u_max_ <= 1.0) throw std::invalid_argument("u_max must exceed 1 (it could not hover)");
  steering_.emplace(*this);
}

std::span<const int> Quad2d::velocity_indices() const {
  static const int idx[] = {3, 4, 5};
  return idx;
}
std::span<const std::string> Quad2d::state_names() const {
  static const std::string n[] = {"x", "y", "theta", "xd", "yd", "thetad"};
  return n;
}
std::span<const std::string> Quad2d::control_names() const {
  static const std::string n[] = {"u1", "u2"};
  return n;
}
std::span<const std::string> Quad2d::control_units() const {
  static const std::string u[] = {"mg/2", "mg/2"};
  return u;
}

Vec3 Quad2d::accelerations(double theta, const Control& u) const {
  const double f1 = u[0] * mass_ * kG / 2.0, f2 = u[1] * mass_ * kG / 2.0;
  return Vec3(-(f1 + f2) * std::sin(theta) / mass_, (f1 + f2) * std::cos(theta) / mass_ - kG, arm_ * (f1 - f2) / inertia_);
}

State Quad2d::step(const State& s, const Control& u) const {
  FixedState<6> x = euler<6>(s.head<6>(), dt(), [&](const FixedState<6>& q) {
    FixedState<6> d;
    d << q[3], q[4], q[5], accelerations(q[2], u);
    return d;
  });
  return x;
}

std::optional<MotionModel::ReverseStep> Quad2d::reverse_step(const State& s1, const Control& command) const {
  Control u(2);
  u << clamp(command[0], 0.0, u_max_), clamp(command[1], 0.0, u_max_);
  const double h = dt();
  State s0(6);
  s0[5] = s1[5] - h * accelerations(0.0, u)[2];  // the tilt acceleration does not depend on the tilt
  s0[2] = s1[2] - h * s0[5];
  const Vec3 a = accelerations(s0[2], u);
  s0[3] = s1[3] - h * a[0];
  s0[4] = s1[4] - h * a[1];
  s0[0] = s1[0] - h * s0[3];
  s0[1] = s1[1] - h * s0[4];
  if (!state_limit_violation(s0, 0.0).empty()) return std::nullopt;
  return ReverseStep{s0, u};
}

Control Quad2d::thrust_for(const State& s, double ax, double ay, bool reverse) const {
  ax = clamp(ax, -kMaxAx, kMaxAx);
  ay = clamp(ay, kMinAy, kMaxAy);
  const double fx = mass_ * ax, fy = mass_ * (ay + kG);
  const double tilt = clamp(std::atan2(-fx, fy), -kMaxTilt, kMaxTilt);
  const double thrust = std::max(0.0, -fx * std::sin(s[2]) + fy * std::cos(s[2]));
  // Backwards in time the tilt rate's sign flips: so does the rate the loop tracks.
  const double rate_max = std::min(kMaxTiltRate, 0.95 * omega_max_);
  const double rate = clamp(kTiltGain * wrap_angle(tilt - s[2]), -rate_max, rate_max);
  const double alpha = kRateGain * (rate + (reverse ? s[5] : -s[5]));
  // The rotors' split keeps the torque and gives up thrust where one would leave [0, u_max]:
  // upside down, where thrust is no use, the whole torque still turns it over.
  const double unit = mass_ * kG / 2.0, f_max = u_max_ * unit;
  const double diff = clamp(inertia_ * alpha / arm_, -f_max, f_max);
  double f1 = (thrust + diff) / 2.0, f2 = (thrust - diff) / 2.0;
  const double low = std::min(f1, f2), high = std::max(f1, f2);
  if (low < 0.0) f1 -= low, f2 -= low;
  else if (high > f_max) f1 -= high - f_max, f2 -= high - f_max;
  return Eigen::Vector2d(clamp(f1 / unit, 0.0, u_max_), clamp(f2 / unit, 0.0, u_max_));
}

Control Quad2d::window_control(const State& s, const Control& z, bool backward) const {
  const double vx = cruise_ * (2.0 * z[0] - 1.0), vy = cruise_ * (2.0 * z[1] - 1.0);
  const double sign = backward ? -1.0 : 1.0;  // as for unicycle2: approaching the target in reverse time
  return thrust_for(s, sign * (vx - s[3]) / kVelocityLag, sign * (vy - s[4]) / kVelocityLag, backward);
}

Control Quad2d::hold_control(const State&) const { return Eigen::Vector2d(1.0, 1.0); }
Control Quad2d::control_lower() const { return Eigen::Vector2d(0.0, 0.0); }
Control Quad2d::control_upper() const { return Eigen::Vector2d(u_max_, u_max_); }

std::pair<State, State> Quad2d::velocity_box() const {
  State lo = State::Zero(kStateDim), hi = State::Zero(kStateDim);
  lo.segment<3>(3) << -v_max_, -v_max_, -omega_max_;
  hi.segment<3>(3) << v_max_, v_max_, omega_max_;
  return {lo, hi};
}

std::string Quad2d::state_limit_violation(const State& s, double tol) const {
  if (std::abs(s[3]) > v_max_ + tol || std::abs(s[4]) > v_max_ + tol) return "speed out of limits";
  if (std::abs(s[5]) > omega_max_ + tol) return "tilt rate out of limits";
  return {};
}

namespace {
bool at_rest(const State& s) {
  return std::abs(s[3]) < 1e-12 && std::abs(s[4]) < 1e-12 && std::abs(s[5]) < 1e-12 && std::abs(wrap_angle(s[2])) < 1e-12;
}
}  // namespace

double HoverSteering::score(const State& from, const State& to) const {
  if (!at_rest(to)) return -1.0;
  // A critically damped approach takes about 3 / omega per e-fold of the way; the speed's
  // own braking distance counts as way too.
  const double d = std::hypot(to[0] - from[0], to[1] - from[1]) + std::hypot(from[3], from[4]) / kHoverD;
  return 2.0 + d;
}

std::optional<Bridge> HoverSteering::steer(const State& from, const State& to, BridgeCounters& counters) const {
  ++counters.attempts;
  if (!at_rest(to)) return std::nullopt;
  Bridge b;
  b.states.push_back(from);
  State s = from;
  for (int k = 0; k < kMaxHoverSteps; ++k) {
    if (state_distance(m_, s, to) <= kHoverTolerance) break;
    const double ax = kHoverP * (to[0] - s[0]) - kHoverD * s[3], ay = kHoverP * (to[1] - s[1]) - kHoverD * s[4];
    b.controls.push_back(m_.thrust_for(s, ax, ay, false));
    s = m_.step(s, b.controls.back());
    if (!m_.state_limit_violation(s, 0.0).empty()) return std::nullopt;
    b.states.push_back(s);
  }
  counters.steps += static_cast<long>(b.controls.size());
  b.error = state_distance(m_, s, to);
  if (b.controls.empty() || b.error > kHoverTolerance) return std::nullopt;
  ++counters.solved;
  return b;
}

}  // namespace bowc
