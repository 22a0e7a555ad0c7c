#pragma once
// The analytic obstacles of a vector map (FORMATS.md) and its bounding walls. Each gives the
// exact signed distance the checker computes; a 2-D primitive ignores z.
#include <vector>

#include "world/world.hpp"

namespace bowc {

// Everything outside the box [lo, hi] (per FORMATS.md, outside the bounds is obstacle).
// Inside: the distance to the nearest face; outside: minus the distance to the box.
class BoundsWalls : public ExactGeometry {
 public:
  BoundsWalls(int dimension, const Vec3& lo, const Vec3& hi) : dim_(dimension), lo_(lo), hi_(hi) {}
  double signed_distance(const Vec3& p) const override;
  Aabb bounds() const override;  // unbounded
  // 2-D: positive while every corner is inside (the nearest point to a wall is a corner).
  double box_signed_distance(const PosedBox& b) const override;

 private:
  int dim_;
  Vec3 lo_, hi_;
};

// "rect" (2-D) and "box" (3-D): a closed axis-aligned box.
class BoxObstacle : public ExactGeometry {
 public:
  BoxObstacle(int dimension, const Vec3& lo, const Vec3& hi)
      : dim_(dimension), lo_(lo), hi_(hi), rect_(OrientedBox::axis_aligned(lo.head<2>(), hi.head<2>())) {}
  double signed_distance(const Vec3& p) const override;
  Aabb bounds() const override { return {lo_, hi_}; }
  double box_signed_distance(const PosedBox& b) const override;  // 2-D only

 private:
  int dim_;
  Vec3 lo_, hi_;
  PosedBox rect_;  // its 2-D footprint, for box_signed_distance
};

// "circle" (2-D) and "sphere" (3-D).
class BallObstacle : public ExactGeometry {
 public:
  BallObstacle(int dimension, const Vec3& centre, double radius)
      : dim_(dimension), c_(centre), r_(radius) {}
  double signed_distance(const Vec3& p) const override;
  Aabb bounds() const override;

 private:
  int dim_;
  Vec3 c_;
  double r_;
};

// "polygon" (2-D): any simple or self-intersecting polygon, closed implicitly; inside is
// decided by the even-odd rule with the checker's crossing test, so both agree on which
// points are inside even for a self-intersecting outline.
class PolygonObstacle : public ExactGeometry {
 public:
  explicit PolygonObstacle(std::vector<Eigen::Vector2d> points);
  double signed_distance(const Vec3& p) const override;
  Aabb bounds() const override { return box_; }
  double evaluation_cost() const override { return static_cast<double>(pts_.size()); }

 private:
  std::vector<Eigen::Vector2d> pts_;
  Aabb box_;
};

}  // namespace bowc
