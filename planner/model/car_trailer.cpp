#include "model/car_trailer.hpp"

#include <cmath>
#include <stdexcept>

namespace bowc {

const std::array<LimitSpec, 5>& CarTrailer::specs() {
  static const std::array<LimitSpec, 5> s{{
      {"v_min", -0.1, "m/s", "lowest speed (negative: it may reverse)", true},
      {"v_max", 0.5, "m/s", "highest speed"},
      {"phi_max", 1.047198, "rad", "largest steering angle, either way"},
      {"wheelbase", 0.25, "m", "the car's wheelbase l"},
      {"hitch_length", 0.5, "m", "from the car's reference point to the trailer's axle, d"},
  }};
  return s;
}

CarTrailer::CarTrailer(const std::map<std::string, double>& overrides) : limits_(specs()) {
  for (const auto& [k, v] : overrides) limits_.set(k, v);
  v_min_ = limits_.get("v_min");
  v_max_ = limits_.get("v_max");
  phi_max_ = limits_.get("phi_max");
  wheelbase_ = limits_.get("wheelbase");
  hitch_ = limits_.get("hitch_length");
  if (v_min_ > v_max_) throw std::invalid_argument("v_min must not exceed v_max");
  if (phi_max_ >= std::numbers::pi / 2) throw std::invalid_argument("phi_max must be below pi/2");
  if (v_max_ > 0.0 && phi_max_ > 0.0) {
    // Arcs at half the steering lock: a tighter arc folds the trailer (its angle lags the
    // car's over a hitch length), and Newton needs room to meet the trailer's angle.
    DubinsSteeringSpec d;
    d.arc_speed = d.straight_speed = 0.8 * v_max_;
    d.left_radius = d.right_radius = wheelbase_ / std::tan(0.5 * phi_max_);
    d.min_speed = 0.1 * v_max_;
    d.pieces = 3;
    d.control = [l = wheelbase_](double v, double k) { return Control(Eigen::Vector2d(v, std::atan(k * l))); };
    steering_.emplace(*this, std::move(d));
  }
}

std::span<const int> CarTrailer::other_angle_indices() const {
  static const int idx[] = {3};
  return idx;
}
std::span<const std::string> CarTrailer::state_names() const {
  static const std::string n[] = {"x", "y", "theta0", "theta1"};
  return n;
}
std::span<const std::string> CarTrailer::control_names() const {
  static const std::string n[] = {"v", "phi"};
  return n;
}
std::span<const std::string> CarTrailer::control_units() const {
  static const std::string u[] = {"m/s", "rad"};
  return u;
}

State CarTrailer::step(const State& s, const Control& u) const { return steps(s, u, 1); }

State CarTrailer::steps(const State& s, const Control& u, int n) const {
  const double v = u[0], k = std::tan(u[1]) / wheelbase_;
  const auto f = [&](const FixedState<4>& q) {
    FixedState<4> d;
    d << v * std::cos(q[2]), v * std::sin(q[2]), v * k, v / hitch_ * std::sin(q[2] - q[3]);
    return d;
  };
  FixedState<4> x = s.head<4>();
  for (int i = 0; i < n; ++i) x = euler<4>(x, kDt, f);
  return x;
}

std::optional<MotionModel::ReverseStep> CarTrailer::reverse_step(const State& s1, const Control& command) const {
  Control u(2);
  u << clamp(command[0], v_min_, v_max_), clamp(command[1], -phi_max_, phi_max_);
  const double v = u[0];
  State s0(4);
  s0[2] = s1[2] - kDt * v * std::tan(u[1]) / wheelbase_;
  s0[0] = s1[0] - kDt * v * std::cos(s0[2]);
  s0[1] = s1[1] - kDt * v * std::sin(s0[2]);
  // theta1_1 = t + c sin(theta0_0 - t): g(t) = t + c sin(a - t) - theta1_1, g' = 1 - c cos(a - t) >= 1 - |c|.
  const double c = kDt * v / hitch_, a = s0[2];
  if (std::abs(c) >= 0.5) return std::nullopt;
  double t = s1[3];
  for (int i = 0; i < 30; ++i) {
    const double g = t + c * std::sin(a - t) - s1[3];
    t -= g / (1.0 - c * std::cos(a - t));
    if (std::abs(g) < 1e-15) break;
  }
  s0[3] = t;
  return ReverseStep{s0, u};
}

Control CarTrailer::hold_control(const State&) const { return Eigen::Vector2d(clamp(0.0, v_min_, v_max_), 0.0); }

Control CarTrailer::control_lower() const { return Eigen::Vector2d(v_min_, -phi_max_); }
Control CarTrailer::control_upper() const { return Eigen::Vector2d(v_max_, phi_max_); }

std::pair<State, State> CarTrailer::velocity_box() const { return {State::Zero(kStateDim), State::Zero(kStateDim)}; }

}  // namespace bowc
