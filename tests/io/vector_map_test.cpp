#include "io/vector_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "util/input_error.hpp"
#include "io/map_loader.hpp"
#include "world/synthetic_maps.hpp"

namespace bowc {
namespace {

namespace fs = std::filesystem;

TEST(VectorMap, TwoDimensionalMapMatchesItsAnalyticTwin) {
  const test::SyntheticMap m = test::synthetic_2d("vec2d");
  const World w = load_map_file(m.file);
  EXPECT_EQ(w.name(), "synthetic-2d");
  EXPECT_EQ(w.dimension(), 2);
  EXPECT_EQ(w.sources().size(), 1u + 2 + 1 + 2);  // walls + 2 rects + circle + 2 polygons
  EXPECT_NEAR(w.resolution(), 0.025, 1e-12);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> x(-0.5, 10.5), y(-0.5, 8.5);
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p(x(rng), y(rng), 0.3);
    const double want = m.exact(p);
    ASSERT_NEAR(w.clearance_exact(p), want, 1e-9) << p.transpose();
    ASSERT_LE(w.clearance(p), want) << p.transpose();
  }
  // Spot values: inside the U's notch (free), inside its arm, in the bow tie's two lobes and
  // at its crossing, where even-odd makes the middle free.
  EXPECT_NEAR(w.clearance_exact(Vec3(7, 3, 0)), 1.0, 1e-12);
  EXPECT_NEAR(w.clearance_exact(Vec3(5.5, 3, 0)), -0.5, 1e-12);
  EXPECT_LT(w.clearance_exact(Vec3(1.2, 6.75, 0)), 0.0);
  EXPECT_GT(w.clearance_exact(Vec3(1.9, 6.2, 0)), 0.0);
  EXPECT_NEAR(w.clearance_exact(Vec3(-1, 4, 0)), -1.0, 1e-12);  // outside the bounds
}

// An obstacle far off the map (the fuzzer's find: its grid cells overflowed an int, undefined
// behaviour) is simply outside it: the map loads, and the obstacle's clearance is still exact.
TEST(VectorMap, AnObstacleFarOffTheMapLoads) {
  const nlohmann::json j = {{"dimension", 2},
                            {"bounds", {{"min", {0, 0}}, {"max", {21, 21}}}},
                            {"obstacles", {{{"type", "rect"}, {"min", {6.0e9, 1}}, {"max", {6.1e9, 2}}},
                                           {{"type", "rect"}, {"min", {-6.1e9, -5.0e9}}, {"max", {-6.0e9, -4.9e9}}}}}};
  const World w = load_vector_map(j, ".", "map", "far", 1e8);
  EXPECT_GT(w.clearance(Vec3(10, 10, 0)), 0.0);
  EXPECT_NEAR(w.clearance_exact(Vec3(10, 10, 0)), 10.0, 1e-9);  // the bounds' walls are nearest
}

TEST(VectorMap, ResolutionOverrideAndAutomaticCap) {
  nlohmann::json j = {{"bounds", {{"min", {0, 0}}, {"max", {4, 3}}}}, {"sdf_resolution", 0.1}};
  const World w = load_map_json(j, fs::temp_directory_path());
  EXPECT_DOUBLE_EQ(w.resolution(), 0.1);
  EXPECT_EQ(w.sdf().nx(), 42);
  EXPECT_EQ(w.sdf().ny(), 32);
  EXPECT_EQ(w.name(), "inline map");
  // 200 m x 200 m at 2.5 cm would be 64M cells: the resolution grows instead.
  nlohmann::json big = {{"bounds", {{"min", {0, 0}}, {"max", {200, 200}}}}};
  const World wb = load_map_json(big, fs::temp_directory_path());
  EXPECT_LE(wb.cell_count(), 4'000'000u);
  EXPECT_GT(wb.resolution(), 0.09);
}

TEST(VectorMap, ThreeDimensionalMapWithMeshesMatchesItsTwin) {
  const test::SyntheticMap m = test::synthetic_3d("vec3d");
  const World w = load_map_file(m.file);
  EXPECT_EQ(w.dimension(), 3);
  EXPECT_NEAR(w.resolution(), 0.05, 1e-12);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> x(-0.3, 6.3), y(-0.3, 5.3), z(-0.3, 4.3);
  for (int i = 0; i < 5000; ++i) {
    const Vec3 p(x(rng), y(rng), z(rng));
    const double want = m.exact(p);
    ASSERT_NEAR(w.clearance_exact(p), want, 1e-9) << p.transpose();
    ASSERT_LE(w.clearance(p), want) << p.transpose();
  }
  EXPECT_NEAR(w.clearance_exact(Vec3(4, 1, 1)), -0.5, 1e-12);   // cube centre
  EXPECT_NEAR(w.clearance_exact(Vec3(4, 1, 2)), 0.5, 1e-6);     // above the cube (float STL)
}

TEST(VectorMap, OccupancyLayerIsCombined) {
  const fs::path dir = test::temp_dir("veccombo");
  // 20 x 10 px at 0.1 m from (0, 0): an occupied column at image x 1.0-1.1 m.
  std::vector<std::uint8_t> px(20 * 10, 255);
  for (int r = 0; r < 10; ++r) px[r * 20 + 10] = 0;
  test::write_pgm(dir / "occ.pgm", 20, 10, px);
  test::write_ros_yaml(dir / "occ.yaml", "occ.pgm", 0.1, 0.0, 0.0);
  nlohmann::json j = {{"bounds", {{"min", {0.2, 0.2}}, {"max", {2.5, 0.9}}}},
                      {"obstacles", {{{"type", "circle"}, {"center", {0.5, 0.5}}, {"radius", 0.1}}}},
                      {"occupancy", "occ.yaml"}};
  test::write_json(dir / "combo.json", j);
  const World w = load_map_file(dir / "combo.json");
  EXPECT_DOUBLE_EQ(w.resolution(), 0.1);
  // The occupancy map: outside the image (x > 2) is occupied, and the column at [1, 1.1].
  EXPECT_NEAR(w.clearance_exact(Vec3(1.3, 0.55, 0)), 0.2, 1e-12);
  EXPECT_NEAR(w.clearance_exact(Vec3(1.9, 0.6, 0)), 0.1, 1e-12);
  EXPECT_NEAR(w.clearance_exact(Vec3(0.75, 0.5, 0)), 0.15, 1e-12);  // circle edge at x = 0.6
  EXPECT_LT(w.clearance_exact(Vec3(2.2, 0.5, 0)), 0.0);
  // The grid follows the image lattice: exact at its centres.
  const SdfGrid& g = w.sdf();
  for (int j2 = 0; j2 < g.ny(); ++j2)
    for (int i = 0; i < g.nx(); ++i) {
      const Vec3 c = g.centre(i, j2, 0);
      ASSERT_LE(g.value(i, j2, 0), w.clearance_exact(c) + 1e-12) << c.transpose();
      if (g.value(i, j2, 0) < g.cap()) {
        ASSERT_GT(g.value(i, j2, 0), w.clearance_exact(c) - 1e-6) << c.transpose();
      }
    }
}

TEST(VectorMapBuildCost, AMapPastTheCapIsRefusedNamingItsObstacles) {
  // 200 x 200 cells, each circle's band covering them all: 5 x 40,000 evaluations.
  nlohmann::json map = {{"dimension", 2}, {"bounds", {{"min", {0, 0}}, {"max", {20, 20}}}}, {"sdf_resolution", 0.1},
                        {"obstacles", nlohmann::json::array()}};
  for (int i = 0; i < 4; ++i) map["obstacles"].push_back({{"type", "circle"}, {"center", {10, 10}}, {"radius", 8.0 + i}});
  try {
    load_map_json(map, ".", "map", 1e5);
    FAIL() << "a map of 2e5 evaluations was built under a cap of 1e5";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "map.obstacles");
    EXPECT_NE(std::string(e.what()).find("distance evaluations"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(load_map_json(map, ".", "map", 0.0));  // no cap: built
}

}  // namespace
}  // namespace bowc
