// The cost-to-go field (world/cost_to_go.hpp) against a brute-force shortest path over the
// same grid (Bellman-Ford relaxation to a fixed point; 8 neighbours in 2-D, 18 in 3-D), and against the
// geometry: straight-line distance on an open map, the way round a wall through its gap,
// nothing from inside a closed room.
#include <gtest/gtest.h>

#include <cmath>

#include "io/map_loader.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {
namespace {

using nlohmann::json;

World map2d(const json& obstacles, double size = 10.0) {
  return load_map_json({{"dimension", 2}, {"bounds", {{"min", {0, 0}}, {"max", {size, size}}}}, {"obstacles", obstacles}}, ".");
}

// Costs over the field's own grid by relaxing every edge until nothing changes: what
// Dijkstra must agree with. The passable rule is the header's: clearance at the centre's
// distance-grid cell at least the radius less half a cell.
std::vector<double> brute_force(const World& w, const CostToGo& f, const Vec3& target, double target_radius,
                                double robot_radius, int n[3]) {
  const SdfGrid& sdf = w.sdf();
  const int dim = w.dimension();
  const int k = static_cast<int>(std::lround(f.cell_size() / sdf.resolution()));
  const int fine[3] = {sdf.nx(), sdf.ny(), sdf.nz()};
  for (int a = 0; a < 3; ++a) n[a] = a < dim ? (fine[a] + k - 1) / k : 1;
  auto idx = [&](int x, int y, int z) { return (static_cast<std::size_t>(z) * n[1] + y) * n[0] + x; };
  auto centre = [&](int x, int y, int z) {
    return Vec3(sdf.origin()[0] + (x + 0.5) * f.cell_size(), sdf.origin()[1] + (y + 0.5) * f.cell_size(),
                dim == 3 ? sdf.origin()[2] + (z + 0.5) * f.cell_size() : 0.0);
  };
  std::vector<char> open(static_cast<std::size_t>(n[0]) * n[1] * n[2], 0);
  std::vector<double> factor(open.size(), 1.0);
  std::vector<double> cost(open.size(), std::numeric_limits<double>::infinity());
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        const Vec3 c = centre(x, y, z);
        bool inside = true;
        for (int a = 0; a < dim; ++a) inside = inside && c[a] >= w.bounds().min[a] && c[a] <= w.bounds().max[a];
        const float v = sdf.value(std::min(fine[0] - 1, x * k + k / 2), std::min(fine[1] - 1, y * k + k / 2),
                                  dim == 3 ? std::min(fine[2] - 1, z * k + k / 2) : 0);
        open[idx(x, y, z)] = inside && v >= static_cast<float>(robot_radius - 0.5 * f.cell_size());
        factor[idx(x, y, z)] = static_cast<float>(tightness_factor(v - robot_radius, robot_radius));
        const double d = (c - target).norm();
        if (open[idx(x, y, z)] && d <= target_radius + f.cell_size()) cost[idx(x, y, z)] = std::max(0.0, d - target_radius);
      }
  for (bool changed = true; changed;) {
    changed = false;
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y)
        for (int x = 0; x < n[0]; ++x) {
          if (!open[idx(x, y, z)]) continue;
          for (int dz = dim == 3 ? -1 : 0; dz <= (dim == 3 ? 1 : 0); ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                const int X = x + dx, Y = y + dy, Z = z + dz;
                if ((!dx && !dy && !dz) || std::abs(dx) + std::abs(dy) + std::abs(dz) > 2 || X < 0 || Y < 0 || Z < 0 || X >= n[0] || Y >= n[1] || Z >= n[2]) continue;
                const double via = cost[idx(X, Y, Z)] + f.cell_size() * std::sqrt(double(dx * dx + dy * dy + dz * dz)) * factor[idx(x, y, z)];
                if (via < cost[idx(x, y, z)] - 1e-6) {
                  cost[idx(x, y, z)] = via;
                  changed = true;
                }
              }
        }
  }
  return cost;
}

void expect_matches_brute_force(const World& w, const Vec3& target, double target_radius, double robot_radius) {
  const CostToGo f(w, target, target_radius, robot_radius);
  int n[3];
  const auto want = brute_force(w, f, target, target_radius, robot_radius, n);
  const SdfGrid& sdf = w.sdf();
  int reachable = 0;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        const double b = want[(static_cast<std::size_t>(z) * n[1] + y) * n[0] + x];
        if (!std::isfinite(b)) continue;  // blocked cells get the field's two-ring extension instead
        ++reachable;
        const Vec3 c(sdf.origin()[0] + (x + 0.5) * f.cell_size(), sdf.origin()[1] + (y + 0.5) * f.cell_size(),
                     w.dimension() == 3 ? sdf.origin()[2] + (z + 0.5) * f.cell_size() : 0.0);
        ASSERT_NEAR(f.at(c), b, 1e-3 * std::max(1.0, b)) << x << " " << y << " " << z;  // float storage
      }
  EXPECT_GT(reachable, 50);
}

TEST(CostToGo, AgreesWithBruteForceIn2D) {
  const World w = map2d({{{"type", "rect"}, {"min", {4, 0}}, {"max", {4.5, 7}}},
                         {{"type", "circle"}, {"center", {7, 5}}, {"radius", 1.2}},
                         {{"type", "polygon"}, {"points", {{1, 6}, {3, 8}, {1.5, 9}}}}});
  expect_matches_brute_force(w, Vec3(8, 2, 0), 0.4, 0.3);
}

TEST(CostToGo, AgreesWithBruteForceIn3D) {
  const World w = load_map_json({{"dimension", 3},
                                 {"bounds", {{"min", {0, 0, 0}}, {"max", {6, 6, 3}}}},
                                 {"obstacles", {{{"type", "box"}, {"min", {2.5, 0, 0}}, {"max", {3, 6, 2}}},
                                                {{"type", "sphere"}, {"center", {4.5, 3, 1.5}}, {"radius", 0.8}}}}},
                                ".");
  expect_matches_brute_force(w, Vec3(5, 1, 1), 0.4, 0.25);
}

TEST(CostToGo, OpenMapReadsTheStraightLineDistance) {
  const World w = map2d(json::array(), 20.0);
  const Vec3 goal(15, 15, 0);
  const CostToGo f(w, goal, 0.5, 0.3);
  for (const Vec3& p : {Vec3(2, 2, 0), Vec3(2, 15, 0), Vec3(10, 3, 0), Vec3(14, 14.2, 0)}) {
    const double d = std::max(0.0, (p - goal).norm() - 0.5);
    EXPECT_GE(f.at(p), d - f.cell_size()) << p.transpose();
    EXPECT_LE(f.at(p), 1.09 * d + f.cell_size()) << p.transpose();  // 8 neighbours: at most 8% long (no tight spots here)
  }
}

// A target region past every bound (a request's goal_radius of 1e308) or off the map is no
// overflow: everything is in the first, nothing is seeded by the second.
TEST(CostToGo, HugeOrFarTargetsStayOnTheGrid) {
  const World w = map2d(json::array(), 20.0);
  const CostToGo all(w, Vec3(9, 9, 0), 1e308, 0.3);
  EXPECT_EQ(all.at(Vec3(2, 2, 0)), 0.0);
  const CostToGo none(w, Vec3(1e9, -1e9, 0), 0.5, 0.3);
  EXPECT_FALSE(none.reachable(Vec3(2, 2, 0)));
}

TEST(CostToGo, LeadsRoundAWallThroughItsGap) {
  // A wall across x = 5 with one gap at y in [8, 9].
  const World w = map2d({{{"type", "rect"}, {"min", {5, 0}}, {"max", {5.4, 8}}}, {{"type", "rect"}, {"min", {5, 9}}, {"max", {5.4, 10}}}});
  const Vec3 start(2, 2, 0), goal(8, 2, 0);
  const CostToGo f(w, goal, 0.3, 0.3);
  // Through the gap: start -> (5.2, 8.5) -> goal, about 14.1 m, against 6 m straight.
  const double via = (Vec3(5.2, 8.5, 0) - start).norm() + (goal - Vec3(5.2, 8.5, 0)).norm() - 0.3;
  EXPECT_GT(f.at(start), 0.95 * via);
  EXPECT_LT(f.at(start), 1.1 * via + 2.0 * kTightWeight * 0.4);  // the gap, 0.4 m long, where it barely fits
  // Following the field from the start passes the wall through the gap.
  Vec3 p = start;
  bool through_gap = false;
  for (int i = 0; i < 200 && f.at(p) > 0.0; ++i) {
    const Vec3 q = f.ahead(p, 0.5);
    if ((p.x() - 5.2) * (q.x() - 5.2) <= 0 && q.x() != p.x()) {
      const double y = p.y() + (q.y() - p.y()) * (5.2 - p.x()) / (q.x() - p.x());  // where it crosses the wall
      through_gap = through_gap || (y > 8.0 && y < 9.0);
    }
    EXPECT_GE(w.clearance(q), 0.0) << "the way ahead runs through a wall at " << q.transpose();
    if (q == p) break;
    p = q;
  }
  EXPECT_TRUE(through_gap);
  EXPECT_LT((p - goal).norm(), 0.3 + 2 * f.cell_size());
}

TEST(CostToGo, NothingLeadsOutOfAClosedRoom) {
  const World w = map2d({{{"type", "rect"}, {"min", {6, 6}}, {"max", {9, 6.3}}}, {{"type", "rect"}, {"min", {6, 8.7}}, {"max", {9, 9}}},
                         {{"type", "rect"}, {"min", {6, 6}}, {"max", {6.3, 9}}}, {{"type", "rect"}, {"min", {8.7, 6}}, {"max", {9, 9}}}});
  const CostToGo f(w, Vec3(1, 1, 0), 0.3, 0.3);
  EXPECT_FALSE(f.reachable(Vec3(7.5, 7.5, 0)));
  EXPECT_TRUE(f.reachable(Vec3(3, 8, 0)));
}

TEST(CostToGo, TheCacheReturnsOneFieldPerWorldAndTarget) {
  const auto w = std::make_shared<const World>(map2d(json::array()));
  const auto a = cost_to_go(w, Vec3(5, 5, 0), 0.3, 0.3);
  EXPECT_EQ(cost_to_go(w, Vec3(5, 5, 0), 0.3, 0.3), a);
  EXPECT_NE(cost_to_go(w, Vec3(5, 6, 0), 0.3, 0.3), a);
  EXPECT_NE(cost_to_go(w, Vec3(5, 5, 0), 0.3, 0.4), a);
}

// A build asked to stop ends early and says so; the cache keeps nothing of it, so the next
// plan on that map and goal builds the whole field.
TEST(CostToGo, AStoppedBuildIsIncompleteAndNotKept) {
  const auto w = std::make_shared<const World>(map2d(json::array()));
  int asked = 0;
  const CostToGo stopped(*w, Vec3(5, 5, 0), 0.3, 0.3, nullptr, false, [&] { return ++asked > 2; });
  EXPECT_FALSE(stopped.complete());
  EXPECT_EQ(asked, 3);
  EXPECT_FALSE(stopped.reachable(Vec3(9, 9, 0)));
  EXPECT_EQ(cost_to_go(w, Vec3(2, 2, 0), 0.3, 0.3, std::nullopt, [] { return true; }), nullptr);
  const auto whole = cost_to_go(w, Vec3(2, 2, 0), 0.3, 0.3, std::nullopt, [] { return false; });
  ASSERT_NE(whole, nullptr);
  EXPECT_TRUE(whole->complete());
  EXPECT_TRUE(whole->reachable(Vec3(9, 9, 0)));
  EXPECT_EQ(cost_to_go(w, Vec3(2, 2, 0), 0.3, 0.3), whole);
}

}  // namespace
}  // namespace bowc
