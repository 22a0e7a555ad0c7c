#include "model/stop_and_go_steering.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace bowc {

namespace {

// The pose reached by braking (or, backwards, by the approach from rest) along a constant
// steering angle: an arc of length v^2 / (2 a_max). sign -1 walks the arc backwards.
Vec3 rest_pose_estimate(const Vec3& pose, double v, double delta, double wheelbase, double a_max, double sign) {
  const double len = v * v / (2.0 * a_max);
  Vec3 q = pose;
  if (sign < 0) q[2] += std::numbers::pi;  // walk backwards: reverse heading and curvature
  Vec3 e = arc_advance(q, std::tan(delta) / wheelbase * (sign < 0 ? -1.0 : 1.0), len);
  if (sign < 0) e[2] -= std::numbers::pi;
  return e;
}

using CarParams = StopAndGoSteering::Car;

// Steering at rest from delta0 to delta1, in whole steps within the rate limit.
void steer_at_rest(const CarParams& c, double delta0, double delta1, std::vector<Control>& out) {
  const double d = delta1 - delta0;
  if (std::abs(d) < 1e-15) return;
  const int n = static_cast<int>(std::ceil(std::abs(d) / (0.999 * c.rate_max * kDt)));
  const double rate = d / (n * kDt);
  for (int k = 0; k < n; ++k) out.push_back(Eigen::Vector2d(0.0, rate));
}

// Drives `len` metres from rest to rest with the wheels held: k steps at +a, c steps coasting,
// k steps at -a, with a chosen so that the distance is exact (a_max dt^2 k (k + c) = len
// for RK4, which integrates v' = a exactly). The fewest steps within a_max and v_max.
void drive_rest_to_rest(const CarParams& c, double len, std::vector<Control>& out) {
  if (len < 1e-12) return;
  const double a_lim = 0.999 * c.a_max, v_lim = 0.999 * c.v_max;
  int best_k = -1, best_c = 0, best_n = 1 << 30;
  for (int k = 1; k <= 40; ++k) {
    const double need_a = len / (kDt * kDt * k * a_lim) - k;
    const double need_v = len / (kDt * v_lim) - k;
    const int cst = std::max({0, static_cast<int>(std::ceil(need_a - 1e-12)), static_cast<int>(std::ceil(need_v - 1e-12))});
    if (2 * k + cst < best_n) {
      best_n = 2 * k + cst;
      best_k = k;
      best_c = cst;
    }
  }
  const double a = len / (kDt * kDt * best_k * (best_k + best_c));
  for (int i = 0; i < best_k; ++i) out.push_back(Eigen::Vector2d(a, 0.0));
  for (int i = 0; i < best_c; ++i) out.push_back(Eigen::Vector2d(0.0, 0.0));
  for (int i = 0; i < best_k; ++i) out.push_back(Eigen::Vector2d(-a, 0.0));
}

// Rest-to-rest controls along a Dubins path, starting with the wheels at delta0 and ending
// with them at delta_end.
void dubins_controls(const CarParams& c, const DubinsPath& path, double radius, double delta0, double delta_end,
                     std::vector<Control>& out) {
  const double delta_arc = std::atan(c.wheelbase / radius);
  double delta = delta0;
  for (int i = 0; i < 3; ++i) {
    if (path.lengths[static_cast<std::size_t>(i)] < 1e-12) continue;
    const char t = path.types[static_cast<std::size_t>(i)];
    const double want = t == 'L' ? delta_arc : t == 'R' ? -delta_arc : 0.0;
    steer_at_rest(c, delta, want, out);
    delta = want;
    drive_rest_to_rest(c, path.lengths[static_cast<std::size_t>(i)], out);
  }
  steer_at_rest(c, delta, delta_end, out);
}

Vec3 pose_of(const State& s) { return Vec3(s[0], s[1], s[2]); }

}  // namespace

double StopAndGoSteering::score(const State& from, const State& to) const {
  const CarParams& c = c_;
  const StopAndGoOptions& opt = opt_;
  const double radius = c.wheelbase / std::tan(opt.steer_fraction * c.delta_max);
  const Vec3 p = rest_pose_estimate(pose_of(from), from[3], from[4], c.wheelbase, c.a_max, 1.0);
  const Vec3 q = rest_pose_estimate(pose_of(to), to[3], to[4], c.wheelbase, c.a_max, -1.0);
  const auto path = dubins_shortest(p, q, radius);
  if (!path || path->total > opt.max_path) return -1.0;
  return path->total;
}

std::optional<Bridge> StopAndGoSteering::steer(const State& from, const State& to, BridgeCounters& counters) const {
  ++counters.attempts;
  const CarParams& c = c_;
  const StopAndGoOptions& opt = opt_;
  const MotionModel& model = model_;
  const double radius = c.wheelbase / std::tan(opt.steer_fraction * c.delta_max);
  // 1. Brake to rest, wheels held.
  std::vector<Control> head;
  State p = from;
  // Forward, the step's own limiting stops it exactly at 0 under -a_max; a car that may
  // reverse (or is reversing) is given the deceleration that stops it within the step.
  const bool reversible = model.capabilities().reverses;
  for (int k = 0; k < 200 && std::abs(p[3]) > 1e-12; ++k) {
    const double a = !reversible ? -c.a_max : std::clamp(-p[3] / kDt, -c.a_max, c.a_max);
    head.push_back(Eigen::Vector2d(a, 0.0));
    p = model.step(p, head.back());
  }
  // 3b. The target's approach from rest (wheels held), found backwards in time.
  std::vector<Control> tail;  // forward-time order, filled reversed
  State q = to;
  for (int k = 0; k < 200 && std::abs(q[3]) > 1e-12; ++k) {
    // Backwards in time the speed shrinks toward 0 and must not cross it.
    auto r = model.reverse_step(q, Eigen::Vector2d(q[3] > 0.0 ? std::min(c.a_max, q[3] / kDt) : std::max(-c.a_max, q[3] / kDt), 0.0));
    if (!r) return std::nullopt;
    q = r->state;
    tail.push_back(r->control);
  }
  if (std::abs(p[3]) > 1e-9 || std::abs(q[3]) > 1e-9) return std::nullopt;
  std::reverse(tail.begin(), tail.end());
  // 2. The Dubins path from rest to rest, re-aimed until the integration lands on q.
  Vec3 aim = pose_of(q);
  const Vec3 goal = pose_of(q);
  std::vector<Control> mid;
  State e;
  for (int it = 0; it < 8; ++it) {
    const auto path = dubins_shortest(pose_of(p), aim, radius);
    if (!path || path->total > opt.max_path) return std::nullopt;
    mid.clear();
    dubins_controls(c, *path, radius, p[4], q[4], mid);
    e = p;
    for (const auto& u : mid) e = model.step(e, u);
    counters.steps += static_cast<long>(mid.size());
    const Vec3 err(goal[0] - e[0], goal[1] - e[1], std::remainder(goal[2] - e[2], 2.0 * std::numbers::pi));
    if (err.cwiseAbs().maxCoeff() <= 0.1 * opt.tolerance) break;
    aim += err;
  }
  Bridge b;
  b.controls = std::move(head);
  b.controls.insert(b.controls.end(), mid.begin(), mid.end());
  b.controls.insert(b.controls.end(), tail.begin(), tail.end());
  b.states.reserve(b.controls.size() + 1);
  b.states.push_back(from);
  for (const auto& u : b.controls) {
    if (!model.control_within_bounds(u, 0.0)) return std::nullopt;
    b.states.push_back(model.step(b.states.back(), u));
    if (!model.state_limit_violation(b.states.back(), 1e-9).empty()) return std::nullopt;
  }
  counters.steps += static_cast<long>(b.controls.size());
  b.error = state_distance(model, b.states.back(), to);
  if (!(b.error <= opt.tolerance)) return std::nullopt;
  ++counters.solved;
  return b;
}

}  // namespace bowc
