#pragma once
// Shared plumbing for the concrete models: the named limits with their overrides, and the
// classical RK4 step over a fixed-size state. The concrete model supplies only its ODE.
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "model/motion_model.hpp"

namespace bowc {

inline double clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

template <int N>
using FixedState = Eigen::Matrix<double, N, 1>;

// One classical RK4 step of size h for s' = f(s); f is called four times, nothing allocates.
template <int N, class F>
inline FixedState<N> rk4(const FixedState<N>& s, double h, F&& f) {
  const FixedState<N> k1 = f(s);
  const FixedState<N> k2 = f(s + 0.5 * h * k1);
  const FixedState<N> k3 = f(s + 0.5 * h * k2);
  const FixedState<N> k4 = f(s + h * k3);
  return s + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// One explicit Euler step of size h for s' = f(s) (the integrator of Dynobench's systems).
template <int N, class F>
inline FixedState<N> euler(const FixedState<N>& s, double h, F&& f) {
  return s + h * f(s);
}

// An angle in [-pi, pi), as Dynobench's systems keep theirs.
inline double wrap_angle(double a) { return a - 2.0 * std::numbers::pi * std::floor((a + std::numbers::pi) / (2.0 * std::numbers::pi)); }

// The signed curvature (1/m, positive turning left) of the arc from a pose through a point
// (2 sin(bearing) / distance; behind the pose, the half circle toward the point's side, as the
// chord's arc would lead away), for a model that moves along its heading and aims at the point
// (MotionModel::aim_unit). Backwards in time the pose is retraced with its heading reversed:
// the curvature returned is then the one to apply forward. nullopt at the point itself.
inline std::optional<double> curvature_through(double x, double y, double heading, const Vec3& target, bool backward) {
  const double dx = target[0] - x, dy = target[1] - y;
  const double dist = std::hypot(dx, dy);
  if (dist < 1e-9) return std::nullopt;
  const double facing = heading + (backward ? std::numbers::pi : 0.0);
  const double bearing = wrap_angle(std::atan2(dy, dx) - facing);
  const double sine = std::abs(bearing) > 0.5 * std::numbers::pi ? std::copysign(1.0, bearing) : std::sin(bearing);
  return (backward ? -2.0 : 2.0) * sine / dist;
}

// How a robot that turns in place drives straight from pose (x, y, heading) to the point
// (tx, ty): facing it, or, when it may reverse and that turns less, facing away with a
// negative speed. A point on the pose keeps the heading.
struct Facing {
  double heading;
  double sign;  // +1 forwards, -1 reversing
};
inline Facing facing(double x, double y, double heading, double tx, double ty, bool may_reverse) {
  const double face = std::hypot(tx - x, ty - y) > 1e-12 ? std::atan2(ty - y, tx - x) : heading;
  if (may_reverse && std::abs(wrap_angle(face + std::numbers::pi - heading)) < std::abs(wrap_angle(face - heading)))
    return {wrap_angle(face + std::numbers::pi), -1.0};
  return {face, 1.0};
}

// Limit values in the order of the model's LimitSpec table.
template <std::size_t K>
class LimitTable {
 public:
  explicit LimitTable(const std::array<LimitSpec, K>& specs) : specs_(specs) {
    for (std::size_t i = 0; i < K; ++i) values_[i] = specs[i].default_value;
  }
  double get(std::string_view name) const { return values_[index(name)]; }
  void set(std::string_view name, double v) { values_[index(name)] = v; }
  const std::array<LimitSpec, K>& specs() const { return specs_; }

 private:
  std::size_t index(std::string_view name) const {
    for (std::size_t i = 0; i < K; ++i)
      if (specs_[i].name == name) return i;
    throw std::out_of_range("unknown limit " + std::string(name));
  }
  std::array<LimitSpec, K> specs_;
  std::array<double, K> values_{};
};

}  // namespace bowc

namespace bowc {

// The RK4 amplification of a first-order lag x' = (c - x) / tau over one step h with no
// saturation: x1 = c + rho (x0 - c), rho = sum_{k<=4} (-h/tau)^k / k!.
inline double rk4_lag_factor(double h_over_tau) {
  const double r = -h_over_tau;
  return 1.0 + r + r * r / 2.0 + r * r * r / 6.0 + r * r * r * r / 24.0;
}

// Pose recovery for models whose heading rate does not depend on the heading, and whose
// dynamics are invariant under translation: given the earlier state's velocity part (already
// in `s0`, pose ignored) and the control, finds the earlier pose so that step(s0, u) reaches
// s1's pose exactly. Two steps: one to learn the heading increment, one at the true earlier
// heading for the position increment.
template <class StepFn>
inline State recover_pose(const State& s1, State s0, int position_dim, int heading_index, StepFn&& step) {
  for (int i = 0; i < position_dim; ++i) s0[i] = 0.0;
  s0[heading_index] = 0.0;
  const double dheading = step(s0)[heading_index];
  s0[heading_index] = s1[heading_index] - dheading;
  const State t = step(s0);
  for (int i = 0; i < position_dim; ++i) s0[i] = s1[i] - t[i];
  return s0;
}

}  // namespace bowc
