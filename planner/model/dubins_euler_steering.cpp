#include "model/dubins_euler_steering.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace bowc {

namespace {

constexpr int kMaxParams = 6;  // (v, omega) for each of three segments
using Jacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxParams>;
using Params = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParams, 1>;

// Steps per segment; the controls are held in the parameter vector as (v_i, omega_i).
struct Segments {
  std::array<int, 3> steps{};
  int count = 0;
};

// The pose after the segments' Euler steps (heading not wrapped) and, when J is given, its
// derivatives by each segment's v and omega: a step moves by v dt along the heading, and a
// segment's omega turns every later step's heading by dt per step of that segment taken.
Vec3 roll(const Vec3& q0, const Segments& seg, const Params& p, Jacobian* J) {
  double x = q0[0], y = q0[1], th = q0[2];
  if (J) J->setZero(3, 2 * seg.count);
  for (int s = 0; s < seg.count; ++s) {
    const double v = p[2 * s], w = p[2 * s + 1];
    for (int k = 0; k < seg.steps[static_cast<std::size_t>(s)]; ++k) {
      const double c = std::cos(th), sn = std::sin(th);
      const double dx = kDt * (v * c), dy = kDt * (v * sn);
      if (J) {
        (*J)(0, 2 * s) += kDt * c;
        (*J)(1, 2 * s) += kDt * sn;
        for (int i = 0; i < s; ++i) {
          const double turned = kDt * seg.steps[static_cast<std::size_t>(i)];
          (*J)(0, 2 * i + 1) -= dy * turned;
          (*J)(1, 2 * i + 1) += dx * turned;
        }
        (*J)(0, 2 * s + 1) -= dy * kDt * k;
        (*J)(1, 2 * s + 1) += dx * kDt * k;
      }
      x += dx;
      y += dy;
      th += kDt * w;
    }
    if (J) (*J)(2, 2 * s + 1) = kDt * seg.steps[static_cast<std::size_t>(s)];
  }
  return Vec3(x, y, th);
}

}  // namespace

DubinsEulerSteering::DubinsEulerSteering(const MotionModel& model, UnicycleBounds bounds, double max_path)
    : model_(model), b_(bounds), max_path_(max_path) {
  // Arcs start a little above the least speed at 90% of the smaller turn rate, which leaves
  // Newton room on every side of each arc's controls.
  arc_speed_ = b_.v_min + 0.1 * (b_.v_max - b_.v_min);
  left_radius_ = arc_speed_ / (0.9 * b_.omega_max);
  both_radius_ = arc_speed_ / (0.9 * std::min(-b_.omega_min, b_.omega_max));
  if (max_path_ < 0.0) max_path_ = 6.0 + 2.0 * std::numbers::pi * both_radius_;
}

// Dubins paths have one radius. When the right turns are the slower (unicycle1_v2), a path
// that turns left only may use the tighter left radius.
std::optional<DubinsPath> DubinsEulerSteering::path(const State& from, const State& to, double* radius) const {
  const Vec3 a(from[0], from[1], from[2]), b(to[0], to[1], to[2]);
  if (left_radius_ < both_radius_) {
    auto left = dubins_shortest(a, b, left_radius_);
    if (left && left->types[0] != 'R' && left->types[1] != 'R' && left->types[2] != 'R' && left->total <= max_path_) {
      *radius = left_radius_;
      return left;
    }
  }
  *radius = both_radius_;
  auto p = dubins_shortest(a, b, both_radius_);
  if (!p || p->total > max_path_) return std::nullopt;
  return p;
}

double DubinsEulerSteering::score(const State& from, const State& to) const {
  double radius;
  const auto p = path(from, to, &radius);
  return p ? p->total : -1.0;
}

std::optional<Bridge> DubinsEulerSteering::steer(const State& from, const State& to, BridgeCounters& counters) const {
  ++counters.attempts;
  const Vec3 q0(from[0], from[1], from[2]);
  double radius;
  const auto path = this->path(from, to, &radius);
  if (!path) return std::nullopt;

  // The first guess: each segment's length in whole steps at its nominal speed.
  const double straight_speed = b_.v_max - 0.1 * (b_.v_max - b_.v_min);
  Segments seg;
  Params p(kMaxParams), lo(kMaxParams), hi(kMaxParams);
  double heading = q0[2];  // the target's heading along the path, not wrapped
  for (int i = 0; i < 3; ++i) {
    const double len = path->lengths[static_cast<std::size_t>(i)];
    if (len < 1e-9) continue;
    const double k = dubins_curvature(path->types[static_cast<std::size_t>(i)], radius);
    heading += k * len;
    const int n = std::max(1, static_cast<int>(std::lround(len / ((k == 0.0 ? straight_speed : arc_speed_) * kDt))));
    const double v = len / (n * kDt);
    const int s = seg.count++;
    seg.steps[static_cast<std::size_t>(s)] = n;
    lo.segment<2>(2 * s) << b_.v_min, b_.omega_min;
    hi.segment<2>(2 * s) << b_.v_max, b_.omega_max;
    p.segment<2>(2 * s) << v, k * v;
  }
  if (seg.count == 0) return std::nullopt;
  const int np = 2 * seg.count;
  p.conservativeResize(np);
  lo.conservativeResize(np);
  hi.conservativeResize(np);
  // Strictly inside the bounds, so that every control can still move both ways.
  const Params margin = 0.02 * (hi - lo);
  p = p.cwiseMax(lo + margin).cwiseMin(hi - margin);

  // Newton's method, each step the least change that zeroes the linearised error, weighted
  // by each control's room to its bounds and cut short of them (an interior-point step).
  const Vec3 target(to[0], to[1], heading);
  Jacobian J;
  bool converged = false;
  for (int it = 0; it < 40; ++it) {
    const Vec3 r = target - roll(q0, seg, p, &J);
    counters.steps += seg.steps[0] + seg.steps[1] + seg.steps[2];
    if (r.cwiseAbs().maxCoeff() < 1e-12) {
      converged = true;
      break;
    }
    const Params room = (p - lo).cwiseMin(hi - p).cwiseQuotient(hi - lo);
    const Jacobian JD = J * room.asDiagonal();
    const Eigen::Matrix3d A = JD * JD.transpose();
    Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
    if (ldlt.info() != Eigen::Success || !(std::abs(A.determinant()) > 1e-18)) return std::nullopt;
    const Params dp = room.asDiagonal() * (JD.transpose() * ldlt.solve(r));
    double alpha = 1.0;
    for (int j = 0; j < np; ++j) {
      if (dp[j] > 0.0) alpha = std::min(alpha, 0.9 * (hi[j] - p[j]) / dp[j]);
      if (dp[j] < 0.0) alpha = std::min(alpha, 0.9 * (lo[j] - p[j]) / dp[j]);
    }
    p += alpha * dp;
  }
  if (!converged) return std::nullopt;

  Bridge b;
  b.states.push_back(from);
  for (int s = 0; s < seg.count; ++s)
    for (int k = 0; k < seg.steps[static_cast<std::size_t>(s)]; ++k) {
      b.controls.push_back(p.segment<2>(2 * s));
      if (!model_.control_within_bounds(b.controls.back(), 0.0)) return std::nullopt;
      b.states.push_back(model_.step(b.states.back(), b.controls.back()));
    }
  counters.steps += static_cast<long>(b.controls.size());
  b.error = state_distance(model_, b.states.back(), to);
  if (!(b.error <= 1e-9)) return std::nullopt;
  ++counters.solved;
  return b;
}

}  // namespace bowc
