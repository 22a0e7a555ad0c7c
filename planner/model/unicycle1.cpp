#include "model/unicycle1.hpp"

#include "model/dubins_steering.hpp"
#include "model/fastest_steering.hpp"

#include <cmath>
#include <stdexcept>

namespace bowc {

std::array<LimitSpec, 4> Unicycle1::specs(double v_min, double v_max, double omega_min, double omega_max) {
  return {{
      {"v_min", v_min, "m/s", "lowest speed (negative: it may reverse)", true},
      {"v_max", v_max, "m/s", "highest speed", true},
      {"omega_min", omega_min, "rad/s", "lowest yaw rate (negative: clockwise)", true},
      {"omega_max", omega_max, "rad/s", "highest yaw rate", true},
  }};
}

Unicycle1::Unicycle1(std::string name, const std::array<LimitSpec, 4>& specs, const std::map<std::string, double>& overrides)
    : name_(std::move(name)), limits_(specs) {
  for (const auto& [k, v] : overrides) limits_.set(k, v);
  v_min_ = limits_.get("v_min");
  v_max_ = limits_.get("v_max");
  omega_min_ = limits_.get("omega_min");
  omega_max_ = limits_.get("omega_max");
  if (v_min_ > v_max_) throw std::invalid_argument("v_min must not exceed v_max");
  if (omega_min_ > omega_max_) throw std::invalid_argument("omega_min must not exceed omega_max");
  const bool turns_both_ways = omega_min_ < 0.0 && omega_max_ > 0.0;
  in_place_ = turns_both_ways && v_min_ <= 0.0 && v_max_ >= 0.0;
  if (in_place_ && v_max_ > 0.0) {
    // Turning in place is slow: a Dubins path near full speed and turn rate turns as it
    // drives, and where it fits (parallel parking) it takes less time.
    std::vector<std::unique_ptr<const SteeringFunction>> options;
    options.push_back(std::make_unique<TurnDriveTurn>(*this));
    options.push_back(std::make_unique<DubinsSteering>(*this, dubins_spec(0.9 * v_max_, 0.1 * v_max_)));
    steering_ = std::make_unique<FastestSteering>(std::move(options));
  } else if (in_place_) {
    steering_ = std::make_unique<TurnDriveTurn>(*this);
  } else if (turns_both_ways && v_min_ > 0.0) {
    // Arcs a little above the least speed leave Newton room every way; where they sweep a
    // wall, arcs at the least speed and nearly full turn rate turn tighter (a U-turn in a
    // pocket 1.5 m wide: unicycle1_v1's kink).
    std::vector<std::unique_ptr<const SteeringFunction>> options;
    options.push_back(std::make_unique<DubinsSteering>(*this, dubins_spec(v_min_ + 0.1 * (v_max_ - v_min_), v_min_)));
    options.push_back(std::make_unique<DubinsSteering>(*this, dubins_spec(v_min_, v_min_, kTightTurnShare)));
    steering_ = std::make_unique<FastestSteering>(std::move(options));
  }
}

std::span<const std::string> Unicycle1::state_names() const {
  static const std::string n[] = {"x", "y", "theta"};
  return n;
}
std::span<const std::string> Unicycle1::control_names() const {
  static const std::string n[] = {"v", "omega"};
  return n;
}
std::span<const std::string> Unicycle1::control_units() const {
  static const std::string u[] = {"m/s", "rad/s"};
  return u;
}

// Arcs at arc_speed and turn_share (90% by default) of each side's turn rate, straights near
// the top speed: room for the segments' controls to move every way. A forward-only unicycle's
// arcs are a little above its least speed.
DubinsSteeringSpec Unicycle1::dubins_spec(double arc_speed, double min_speed, double turn_share) const {
  DubinsSteeringSpec d;
  d.arc_speed = arc_speed;
  d.straight_speed = v_max_ - 0.1 * (v_max_ - std::max(0.0, v_min_));
  d.left_radius = d.arc_speed / (turn_share * omega_max_);
  d.right_radius = d.arc_speed / (turn_share * -omega_min_);
  d.min_speed = min_speed;
  d.max_path = 6.0 + 2.0 * std::numbers::pi * std::max(d.left_radius, d.right_radius);  // and one full turn
  d.control = [](double v, double k) { return Control(Eigen::Vector2d(v, k * v)); };
  return d;
}

ModelCapabilities Unicycle1::capabilities() const {
  const bool in_place = in_place_;
  const double turn = std::max(std::abs(omega_min_), std::abs(omega_max_));
  return {.turns_in_place = in_place,
          .min_turning_radius_m = in_place || turn == 0.0 ? 0.0 : std::min(std::abs(v_min_), std::abs(v_max_)) / turn,
          .reverses = v_min_ < 0.0,
          .holonomic = false,
          .rests_exactly = true,
          .max_speed = std::max(std::abs(v_min_), std::abs(v_max_)),
          .max_turn_rate = turn};
}

State Unicycle1::step(const State& s, const Control& u) const {
  const double v = u[0], w = u[1];
  FixedState<3> x = euler<3>(s.head<3>(), kDt, [&](const FixedState<3>& q) {
    FixedState<3> d;
    d << v * std::cos(q[2]), v * std::sin(q[2]), w;
    return d;
  });
  return x;
}

std::optional<MotionModel::ReverseStep> Unicycle1::reverse_step(const State& s1, const Control& command) const {
  Control u(2);
  u << clamp(command[0], v_min_, v_max_), clamp(command[1], omega_min_, omega_max_);
  State s0(3);
  s0[2] = s1[2] - kDt * u[1];
  s0[0] = s1[0] - kDt * u[0] * std::cos(s0[2]);
  s0[1] = s1[1] - kDt * u[0] * std::sin(s0[2]);
  return ReverseStep{s0, u};
}

Control Unicycle1::hold_control(const State&) const {
  return Eigen::Vector2d(clamp(0.0, v_min_, v_max_), clamp(0.0, omega_min_, omega_max_));
}

Control Unicycle1::control_lower() const { return Eigen::Vector2d(v_min_, omega_min_); }
Control Unicycle1::control_upper() const { return Eigen::Vector2d(v_max_, omega_max_); }

std::pair<State, State> Unicycle1::velocity_box() const { return {State::Zero(kStateDim), State::Zero(kStateDim)}; }

namespace {
// n equal steps of `total` (an angle or a distance), each within [lo, hi] * dt (lo < 0 < hi).
int legs(double total, double lo, double hi) {
  const double rate = total >= 0.0 ? hi : -lo;
  if (total == 0.0) return 0;
  return static_cast<int>(std::ceil(std::abs(total) / (rate * kDt) - 1e-9));
}
}  // namespace

double TurnDriveTurn::score(const State& from, const State& to) const {
  const double dx = to[0] - from[0], dy = to[1] - from[1];
  const double d = std::hypot(dx, dy);
  const double face = d > 1e-9 ? std::atan2(dy, dx) : from[2];
  const double turn = std::max(std::abs(m_.omega_min_), m_.omega_max_);
  const double speed = m_.v_max_;
  return (std::abs(wrap_angle(face - from[2])) + std::abs(wrap_angle(to[2] - face))) / turn + d / speed;
}

std::optional<Bridge> TurnDriveTurn::steer(const State& from, const State& to, BridgeCounters& counters) const {
  ++counters.attempts;
  const double d = std::hypot(to[0] - from[0], to[1] - from[1]);
  const Facing f = facing(from[0], from[1], from[2], to[0], to[1], m_.v_min_ < 0.0);
  const double face = f.heading, sign = f.sign;  // plain names: clang 14 cannot capture structured bindings
  Bridge b;
  b.states.push_back(from);
  auto leg = [&](double total, double lo, double hi, bool turning) {
    const int n = legs(total, lo, hi);
    for (int k = 0; k < n; ++k) {
      Control u(2);
      if (turning)
        u << 0.0, total / (n * kDt);
      else
        u << sign * total / (n * kDt), 0.0;
      b.controls.push_back(u);
      b.states.push_back(m_.step(b.states.back(), u));
    }
  };
  leg(wrap_angle(face - from[2]), m_.omega_min_, m_.omega_max_, true);
  if (sign > 0.0)
    leg(d, m_.v_min_, m_.v_max_, false);
  else
    leg(d, -m_.v_max_, -m_.v_min_, false);  // |v| within -v_min when reversing
  leg(wrap_angle(to[2] - b.states.back()[2]), m_.omega_min_, m_.omega_max_, true);
  counters.steps += static_cast<long>(b.controls.size());
  b.error = state_distance(m_, b.states.back(), to);
  if (b.controls.empty() || b.error > 1e-9) return std::nullopt;
  ++counters.solved;
  return b;
}

}  // namespace bowc
