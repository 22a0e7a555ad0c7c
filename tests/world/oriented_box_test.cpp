// The exact signed distance between two rectangles (world/oriented_box.hpp) against FCL's
// box-box distance where they are apart, and against a brute-force minimum over 7200
// separating directions where they overlap, on random poses.
#include <cmath>
#include <numbers>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include "util/rng.hpp"
#include "world/oriented_box.hpp"

namespace bowc {
namespace {

OrientedBox random_box(Rng& rng) {
  return {Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1)), rng.uniform(-4, 4), rng.uniform(0.05, 0.6),
          rng.uniform(0.05, 0.4)};
}

double fcl_distance(const OrientedBox& a, const OrientedBox& b) {
  auto object = [](const OrientedBox& x) {
    auto shape = std::make_shared<fcl::Boxd>(2 * x.half_length, 2 * x.half_width, 1.0);
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.translation() = fcl::Vector3d(x.centre[0], x.centre[1], 0.0);
    t.linear() = Eigen::AngleAxisd(x.heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return fcl::CollisionObjectd(shape, t);
  };
  const fcl::CollisionObjectd oa = object(a), ob = object(b);
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  return result.min_distance;
}

// The shallowest push that separates two convex sets: min over directions of how far one
// projection must move to clear the other.
double brute_depth(const OrientedBox& a, const OrientedBox& b) {
  const auto ca = a.corners(), cb = b.corners();
  double best = 1e300;
  for (int k = 0; k < 7200; ++k) {
    const double t = std::numbers::pi * k / 7200;
    const Eigen::Vector2d n(std::cos(t), std::sin(t));
    double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
    for (const auto& p : ca) amin = std::min(amin, n.dot(p)), amax = std::max(amax, n.dot(p));
    for (const auto& p : cb) bmin = std::min(bmin, n.dot(p)), bmax = std::max(bmax, n.dot(p));
    best = std::min(best, std::min(amax - bmin, bmax - amin));
  }
  return best;
}

TEST(OrientedBox, SignedDistanceMatchesFclApartAndBruteForceOverlapping) {
  Rng rng(21);
  int apart = 0, overlapping = 0;
  for (int t = 0; t < 600; ++t) {
    const OrientedBox a = random_box(rng), b = random_box(rng);
    const double d = signed_distance(a, b);
    EXPECT_NEAR(d, signed_distance(b, a), 1e-12);
    if (d > 1e-6) {
      ++apart;
      EXPECT_NEAR(d, fcl_distance(a, b), 1e-6) << t;
    } else if (d < -1e-6) {
      ++overlapping;
      const double brute = brute_depth(a, b);
      EXPECT_LE(-d, brute + 1e-12) << t;  // the edge normals are among the directions...
      EXPECT_NEAR(-d, brute, 2e-3) << t;  // ...and nothing between them does better
    }
  }
  EXPECT_GT(apart, 100);
  EXPECT_GT(overlapping, 100);
}

TEST(OrientedBox, TouchingAndNestedBoxes) {
  const OrientedBox a = OrientedBox::axis_aligned({0, 0}, {1, 1});
  EXPECT_NEAR(signed_distance(a, OrientedBox::axis_aligned({1, 0}, {2, 1})), 0.0, 1e-15);
  EXPECT_NEAR(signed_distance(a, OrientedBox::axis_aligned({1.5, 0}, {2, 1})), 0.5, 1e-15);
  EXPECT_NEAR(signed_distance(a, OrientedBox::axis_aligned({0.4, 0.4}, {0.6, 0.6})), -0.6, 1e-15);
  // Corner to corner, diagonally apart.
  EXPECT_NEAR(signed_distance(a, OrientedBox::axis_aligned({2, 2}, {3, 3})), std::sqrt(2.0), 1e-15);
  // A box turned by 45 degrees whose corner pokes 0.1 into the unit square's right side.
  const double h = std::sqrt(0.5);
  const OrientedBox diamond{{0.9 + h, 0.5}, std::numbers::pi / 4, 0.5, 0.5};
  EXPECT_NEAR(signed_distance(a, diamond), -0.1, 1e-12);
}

}  // namespace
}  // namespace bowc
