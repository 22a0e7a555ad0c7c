#include "model/quadrotor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bowc {

const std::array<LimitSpec, 5>& Quadrotor::specs() {
  static const std::array<LimitSpec, 5> s{{
      {"vxy_max", 1.0, "m/s", "largest horizontal speed (and command norm)"},
      {"vz_max", 0.5, "m/s", "largest vertical speed"},
      {"yaw_rate_max", 0.6981, "rad/s", "largest yaw rate"},
      {"a_max", 2.0, "m/s^2", "largest acceleration per axis"},
      {"yaw_accel_max", 2.0472, "rad/s^2", "largest yaw acceleration"},
  }};
  return s;
}

Quadrotor::Quadrotor(const std::map<std::string, double>& overrides) : limits_(specs()) {
  for (const auto& [k, v] : overrides) limits_.set(k, v);
  vxy_max_ = limits_.get("vxy_max");
  vz_max_ = limits_.get("vz_max");
  yaw_rate_max_ = limits_.get("yaw_rate_max");
  a_max_ = limits_.get("a_max");
  yaw_accel_max_ = limits_.get("yaw_accel_max");
}

std::span<const int> Quadrotor::velocity_indices() const {
  static const int idx[] = {4, 5, 6, 7};
  return idx;
}
std::span<const std::string> Quadrotor::state_names() const {
  static const std::string n[] = {"x", "y", "z", "yaw", "vx", "vy", "vz", "yaw_rate"};
  return n;
}
std::span<const std::string> Quadrotor::control_names() const {
  static const std::string n[] = {"vx_cmd", "vy_cmd", "vz_cmd", "yaw_rate_cmd"};
  return n;
}

std::span<const std::string> Quadrotor::control_units() const {
  static const std::string u[] = {"m/s", "m/s", "m/s", "rad/s"};
  return u;
}

State Quadrotor::step(const State& s, const Control& u) const {
  const double c = std::cos(s[3]), sn = std::sin(s[3]);
  const double cx = c * u[0] - sn * u[1], cy = sn * u[0] + c * u[1], cz = u[2], cw = u[3];
  const double a = a_max_, al = yaw_accel_max_;
  const FixedState<8> x0 = s.head<8>();
  const FixedState<8> x1 = rk4<8>(x0, kDt, [&](const FixedState<8>& x) {
    FixedState<8> d;
    d << x[4], x[5], x[6], x[7], clamp((cx - x[4]) / kTauXY, -a, a),
        clamp((cy - x[5]) / kTauXY, -a, a), clamp((cz - x[6]) / kTauZ, -a, a),
        clamp((cw - x[7]) / kTauYaw, -al, al);
    return d;
  });
  return x1;
}

std::optional<MotionModel::ReverseStep> Quadrotor::reverse_step(const State& s1, const Control& command) const {
  // Yaw rate first: the yaw increment depends on it alone, and the earlier yaw is needed to
  // express the horizontal command in the body frame.
  const double rw = rk4_lag_factor(kDt / kTauYaw);
  const double dw = 0.98 * (1.0 - rw) * yaw_accel_max_ * kTauYaw;
  const double w1 = s1[7];
  const double wa = std::max({w1 - dw, -yaw_rate_max_, (w1 - (1 - rw) * yaw_rate_max_) / rw});
  const double wb = std::min({w1 + dw, yaw_rate_max_, (w1 + (1 - rw) * yaw_rate_max_) / rw});
  if (wa > wb) return std::nullopt;
  const double w0 = clamp(command[3], wa, wb);
  Control u(4);
  u << 0.0, 0.0, 0.0, clamp((w1 - rw * w0) / (1 - rw), -yaw_rate_max_, yaw_rate_max_);
  State probe = State::Zero(8);
  probe[7] = w0;
  const double yaw0 = s1[3] - step(probe, u)[3];

  // Vertical: a scalar lag.
  const double rz = rk4_lag_factor(kDt / kTauZ);
  const double dz = 0.98 * (1.0 - rz) * a_max_ * kTauZ;
  const double z1 = s1[6];
  const double za = std::max({z1 - dz, -vz_max_, (z1 - (1 - rz) * vz_max_) / rz});
  const double zb = std::min({z1 + dz, vz_max_, (z1 + (1 - rz) * vz_max_) / rz});
  if (za > zb) return std::nullopt;
  const double vz0 = clamp(command[2], za, zb);
  u[2] = clamp((z1 - rz * vz0) / (1 - rz), -vz_max_, vz_max_);

  // Horizontal: move the earlier world velocity toward the commanded one (rotated by the
  // earlier yaw), shrinking the move until the world command fits the speed disc.
  const double rxy = rk4_lag_factor(kDt / kTauXY);
  const double dxy = 0.98 * (1.0 - rxy) * a_max_ * kTauXY;  // per-axis saturation margin
  const Eigen::Vector2d v1(s1[4], s1[5]);
  const double c0 = std::cos(yaw0), sn0 = std::sin(yaw0);
  const Eigen::Vector2d want(c0 * command[0] - sn0 * command[1], sn0 * command[0] + c0 * command[1]);
  Eigen::Vector2d move = want - v1;
  move = move.cwiseMax(-dxy).cwiseMin(dxy);
  Eigen::Vector2d v0, cw;
  double lambda = 1.0;
  for (int i = 0; i < 40; ++i, lambda *= 0.7) {
    v0 = v1 + lambda * move;
    cw = (v1 - rxy * v0) / (1 - rxy);
    if (cw.norm() <= vxy_max_ * (1 - 1e-12) && v0.norm() <= vxy_max_) break;
    if (i == 39) return std::nullopt;
  }
  u[0] = c0 * cw[0] + sn0 * cw[1];
  u[1] = -sn0 * cw[0] + c0 * cw[1];
  if (std::hypot(u[0], u[1]) > vxy_max_) return std::nullopt;

  State s0 = s1;
  s0[4] = v0[0];
  s0[5] = v0[1];
  s0[6] = vz0;
  s0[7] = w0;
  s0[3] = yaw0;
  const State t = step((State(8) << 0.0, 0.0, 0.0, yaw0, v0[0], v0[1], vz0, w0).finished(), u);
  for (int i = 0; i < 3; ++i) s0[i] = s1[i] - t[i];
  return ReverseStep{s0, u};
}

Control Quadrotor::hold_control(const State& s) const {
  const double c = std::cos(s[3]), sn = std::sin(s[3]);
  double bx = c * s[4] + sn * s[5], by = -sn * s[4] + c * s[5];
  const double n = std::hypot(bx, by);
  if (n > vxy_max_) bx *= vxy_max_ / n, by *= vxy_max_ / n;
  Control u(4);
  u << bx, by, clamp(s[6], -vz_max_, vz_max_), clamp(s[7], -yaw_rate_max_, yaw_rate_max_);
  return u;
}

Control Quadrotor::control_lower() const {
  Control u(4);
  u << -vxy_max_, -vxy_max_, -vz_max_, -yaw_rate_max_;
  return u;
}
Control Quadrotor::control_upper() const { return -control_lower(); }

bool Quadrotor::control_within_bounds(const Control& u, double tol) const {
  return MotionModel::control_within_bounds(u, tol) && std::hypot(u[0], u[1]) <= vxy_max_ + tol;
}

Control Quadrotor::control_from_unit(const Control& z) const {
  const double x = 2.0 * z[0] - 1.0, y = 2.0 * z[1] - 1.0;
  Control u(4);
  u[0] = vxy_max_ * x * std::sqrt(std::max(0.0, 1.0 - 0.5 * y * y));
  u[1] = vxy_max_ * y * std::sqrt(std::max(0.0, 1.0 - 0.5 * x * x));
  u[2] = vz_max_ * (2.0 * z[2] - 1.0);
  u[3] = yaw_rate_max_ * (2.0 * z[3] - 1.0);
  return u;
}

Control Quadrotor::unit_from_control(const Control& u) const {
  const double a = u[0] / vxy_max_, b = u[1] / vxy_max_;
  const double r2 = 2.0 * std::sqrt(2.0);
  const double t = 2.0 + a * a - b * b, w = 2.0 - a * a + b * b;
  const double x = 0.5 * std::sqrt(std::max(0.0, t + r2 * a)) - 0.5 * std::sqrt(std::max(0.0, t - r2 * a));
  const double y = 0.5 * std::sqrt(std::max(0.0, w + r2 * b)) - 0.5 * std::sqrt(std::max(0.0, w - r2 * b));
  Control z(4);
  z << 0.5 * (x + 1.0), 0.5 * (y + 1.0), 0.5 * (u[2] / vz_max_ + 1.0), 0.5 * (u[3] / yaw_rate_max_ + 1.0);
  return z;
}

Control Quadrotor::sample_unit(Rng& rng) const {
  // Half the draws uniform over the speed disc, half slow (radius U^2).
  const bool slow = rng.uniform() < 0.5;
  const double w = rng.uniform();
  const double r = vxy_max_ * (slow ? w * w : std::sqrt(w));
  const double phi = 2.0 * std::numbers::pi * rng.uniform();
  Control u(4);
  u << r * std::cos(phi), r * std::sin(phi), vz_max_ * (2.0 * rng.uniform() - 1.0),
      yaw_rate_max_ * (2.0 * rng.uniform() - 1.0);
  // The clamp only removes rounding at the square's edges.
  return unit_from_control(u).cwiseMax(0.0).cwiseMin(1.0);
}

std::optional<Control> Quadrotor::aim_unit(const State& s, const Vec3& target, bool backward) const {
  // Along the straight line to the target, as fast as both speed limits allow, holding the
  // yaw; backwards in time the velocity points away from it, a little below the speed limit
  // (reverse_step finds no earlier state for a command on the limit).
  Vec3 d = target - position(s);
  if (backward) d = -d;
  const double dxy = std::hypot(d[0], d[1]), dz = std::abs(d[2]);
  if (dxy < 1e-9 && dz < 1e-9) return std::nullopt;
  const double k = (backward ? 0.98 : 1.0) * std::min(dxy > 1e-9 ? vxy_max_ / dxy : 1e300, dz > 1e-9 ? vz_max_ / dz : 1e300);
  const double c = std::cos(s[3]), sn = std::sin(s[3]);
  Control u(4);
  u << k * (c * d[0] + sn * d[1]), k * (-sn * d[0] + c * d[1]), k * d[2], 0.0;
  return unit_from_control(u).cwiseMax(0.0).cwiseMin(1.0);
}

std::pair<State, State> Quadrotor::velocity_box() const {
  State lo = State::Zero(kStateDim), hi = State::Zero(kStateDim);
  for (int i : {4, 5}) {
    lo[i] = -vxy_max_;
    hi[i] = vxy_max_;
  }
  lo[6] = -vz_max_;
  hi[6] = vz_max_;
  lo[7] = -yaw_rate_max_;
  hi[7] = yaw_rate_max_;
  return {lo, hi};
}

std::string Quadrotor::state_limit_violation(const State& s, double tol) const {
  if (std::hypot(s[4], s[5]) > vxy_max_ + tol) return "horizontal speed out of limits";
  if (std::abs(s[6]) > vz_max_ + tol) return "vertical speed out of limits";
  if (std::abs(s[7]) > yaw_rate_max_ + tol) return "yaw rate out of limits";
  return {};
}

}  // namespace bowc
