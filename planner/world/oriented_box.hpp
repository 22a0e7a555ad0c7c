#pragma once
// A rectangle in the plane at any heading (a car's or a trailer's footprint), and its exact
// signed distance to another: the gap between them when apart, minus the depth of the
// shallowest push that separates them when they overlap (for two convex polygons the
// smallest overlap over their edge normals, by the separating axis theorem).
#include <array>

#include <Eigen/Core>

namespace bowc {

struct OrientedBox {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double heading = 0.0;  // of the box's length axis (rad)
  double half_length = 0.0, half_width = 0.0;

  // An axis-aligned box from its lower and upper corners.
  static OrientedBox axis_aligned(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
  // Counter-clockwise from the front left.
  std::array<Eigen::Vector2d, 4> corners() const;
};

// A box with its axes and corners worked out once: a footprint's exact check measures one box
// against every obstacle, and the sines and cosines were most of what that cost.
struct PosedBox {
  explicit PosedBox(const OrientedBox& b);
  // With b's unit length axis (cos, sin of its heading) already at hand.
  PosedBox(const OrientedBox& b, const Eigen::Vector2d& axis);
  OrientedBox box;
  Eigen::Vector2d ax, ay;                  // unit vectors along the length and the width
  std::array<Eigen::Vector2d, 4> corners;  // as OrientedBox::corners()
};

double signed_distance(const PosedBox& a, const PosedBox& b);
inline double signed_distance(const OrientedBox& a, const OrientedBox& b) { return signed_distance(PosedBox(a), PosedBox(b)); }

}  // namespace bowc
