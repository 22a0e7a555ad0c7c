#include "world/sdf_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace bowc {
namespace {

TEST(SdfGrid, RoundDownNeverExceedsTheExactValue) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int i = 0; i < 200000; ++i) {
    const double v = u(rng);
    const float f = sdf_round_down(v);
    ASSERT_LE(static_cast<double>(f), v);
    ASSERT_GT(static_cast<double>(f), v - 1e-5);  // and not needlessly loose
  }
  EXPECT_LE(static_cast<double>(sdf_round_down(0.5)), 0.5);
  EXPECT_EQ(sdf_round_down(1e40), std::numeric_limits<float>::max());
  EXPECT_EQ(sdf_round_down(-std::numeric_limits<double>::infinity()),
            -std::numeric_limits<float>::infinity());
}

TEST(SdfGrid, LookupIsTheCellValueMinusTheDistanceToItsCentre) {
  SdfGrid g(2, Vec3(-1.0, 2.0, 0.0), 0.5, 4, 3, 1, 0.0f);
  g.set(g.index(1, 2, 0), 1.25);
  const Vec3 c = g.centre(1, 2, 0);
  EXPECT_DOUBLE_EQ(c.x(), -0.25);
  EXPECT_DOUBLE_EQ(c.y(), 3.25);
  const Vec3 p = c + Vec3(0.1, -0.2, 7.0);  // z is ignored in 2-D
  EXPECT_NEAR(g.lookup(p), 1.25 - std::hypot(0.1, 0.2), 1e-6);
  EXPECT_LE(g.lookup(p), 1.25 - std::hypot(0.1, 0.2));
  EXPECT_EQ(g.cell_count(), 12u);
}

TEST(SdfGrid, PointsOffTheGridReadTheBorderAndStayBelowIt) {
  SdfGrid g(2, Vec3(0, 0, 0), 1.0, 3, 3, 1, -0.5f);
  g.set(g.index(1, 1, 0), 0.5);
  for (const Vec3& p : {Vec3(-3, 1.5, 0), Vec3(10, 10, 0), Vec3(1.5, -1e9, 0)}) {
    EXPECT_LT(g.lookup(p), -0.5) << p.transpose();
  }
  EXPECT_EQ(g.lookup(Vec3(-std::numeric_limits<double>::infinity(), 1, 0)),
            -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(g.lookup(Vec3(std::nan(""), 1, 0))));
}

TEST(SdfGrid, ThreeDimensionalLookup) {
  SdfGrid g(3, Vec3(0, 0, 0), 0.25, 4, 4, 4, 0.0f);
  g.set(g.index(2, 1, 3), 2.0);
  const Vec3 c = g.centre(2, 1, 3);
  EXPECT_NEAR(c.z(), 0.875, 1e-15);
  EXPECT_NEAR(g.lookup(c + Vec3(0.05, 0.05, 0.05)), 2.0 - std::sqrt(3 * 0.0025), 1e-6);
  g.lower_to(g.index(2, 1, 3), 3.0);  // only ever lowers
  EXPECT_NEAR(g.value(2, 1, 3), 2.0, 1e-6);
}

}  // namespace
}  // namespace bowc
