#include "world/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bowc {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

double BoundsWalls::signed_distance(const Vec3& p) const {
  double inside = kInf, outside2 = 0.0;
  for (int a = 0; a < dim_; ++a) {
    inside = std::min({inside, p[a] - lo_[a], hi_[a] - p[a]});
    const double g = std::max({lo_[a] - p[a], 0.0, p[a] - hi_[a]});
    outside2 += g * g;
  }
  return outside2 > 0.0 ? -std::sqrt(outside2) : inside;
}

Aabb BoundsWalls::bounds() const { return {Vec3::Constant(-kInf), Vec3::Constant(kInf)}; }

double BoundsWalls::box_signed_distance(const PosedBox& b) const {
  if (dim_ != 2) return std::numeric_limits<double>::quiet_NaN();
  double inside = kInf, outside = 0.0;
  for (const auto& c : b.corners)
    for (int a = 0; a < 2; ++a) {
      inside = std::min({inside, c[a] - lo_[a], hi_[a] - c[a]});
      outside = std::max({outside, lo_[a] - c[a], c[a] - hi_[a]});
    }
  return outside > 0.0 ? -outside : inside;
}

double BoxObstacle::box_signed_distance(const PosedBox& b) const {
  if (dim_ != 2) return std::numeric_limits<double>::quiet_NaN();
  return bowc::signed_distance(rect_, b);
}

double BoxObstacle::signed_distance(const Vec3& p) const {
  double depth = kInf, outside2 = 0.0;
  for (int a = 0; a < dim_; ++a) {
    depth = std::min({depth, p[a] - lo_[a], hi_[a] - p[a]});
    const double g = std::max({lo_[a] - p[a], 0.0, p[a] - hi_[a]});
    outside2 += g * g;
  }
  return outside2 > 0.0 ? std::sqrt(outside2) : -depth;
}

double BallObstacle::signed_distance(const Vec3& p) const {
  return (p - c_).head(dim_).norm() - r_;
}

Aabb BallObstacle::bounds() const {
  Aabb b{c_ - Vec3::Constant(r_), c_ + Vec3::Constant(r_)};
  if (dim_ == 2) b.min.z() = b.max.z() = 0.0;
  return b;
}

PolygonObstacle::PolygonObstacle(std::vector<Eigen::Vector2d> points) : pts_(std::move(points)) {
  box_.min = Vec3(kInf, kInf, 0.0);
  box_.max = Vec3(-kInf, -kInf, 0.0);
  for (const auto& q : pts_) {
    box_.min.head<2>() = box_.min.head<2>().cwiseMin(q);
    box_.max.head<2>() = box_.max.head<2>().cwiseMax(q);
  }
}

double PolygonObstacle::signed_distance(const Vec3& p3) const {
  const Eigen::Vector2d p = p3.head<2>();
  double best2 = kInf;
  bool inside = false;
  const std::size_t n = pts_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = pts_[i];
    const Eigen::Vector2d& b = pts_[(i + 1) % n];
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best2 = std::min(best2, (p - (a + t * ab)).squaredNorm());
    // The checker's crossing test, term for term (its 1e-18 guard never fires here: the
    // first condition already excludes horizontal edges).
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * ab.x() / ab.y())
      inside = !inside;
  }
  const double d = std::sqrt(best2);
  return inside ? -d : d;
}

}  // namespace bowc
