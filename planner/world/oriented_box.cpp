#include "world/oriented_box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bowc {

OrientedBox OrientedBox::axis_aligned(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return {0.5 * (lo + hi), 0.0, 0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1])};
}

std::array<Eigen::Vector2d, 4> OrientedBox::corners() const { return PosedBox(*this).corners; }

PosedBox::PosedBox(const OrientedBox& b) : PosedBox(b, Eigen::Vector2d(std::cos(b.heading), std::sin(b.heading))) {}

PosedBox::PosedBox(const OrientedBox& b, const Eigen::Vector2d& axis) : box(b), ax(axis), ay(-ax[1], ax[0]) {
  const Eigen::Vector2d l = b.half_length * ax, w = b.half_width * ay;
  corners = {b.centre + l + w, b.centre - l + w, b.centre - l - w, b.centre + l - w};
}

namespace {

// Squared: the least of them is rooted once.
double point_segment2(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).squaredNorm();
}

// How far one box must move along axis n to clear the other's projection (negative: a gap).
double overlap_on(const Eigen::Vector2d& n, const std::array<Eigen::Vector2d, 4>& a, const std::array<Eigen::Vector2d, 4>& b) {
  double amin = std::numeric_limits<double>::infinity(), amax = -amin, bmin = amin, bmax = -amin;
  for (const auto& p : a) amin = std::min(amin, n.dot(p)), amax = std::max(amax, n.dot(p));
  for (const auto& p : b) bmin = std::min(bmin, n.dot(p)), bmax = std::max(bmax, n.dot(p));
  return std::min(amax - bmin, bmax - amin);
}

}  // namespace

double signed_distance(const PosedBox& a, const PosedBox& b) {
  const auto &ca = a.corners, &cb = b.corners;
  double depth = std::numeric_limits<double>::infinity();
  bool apart = false;
  for (const Eigen::Vector2d* n : {&a.ax, &a.ay, &b.ax, &b.ay}) {
    const double o = overlap_on(*n, ca, cb);
    if (o < 0.0) apart = true;
    depth = std::min(depth, o);
  }
  if (!apart) return -depth;
  // Apart: the nearest points are a corner of one and an edge of the other.
  double d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      d2 = std::min(d2, point_segment2(ca[i], cb[j], cb[(j + 1) % 4]));
      d2 = std::min(d2, point_segment2(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  return std::sqrt(d2);
}

}  // namespace bowc
