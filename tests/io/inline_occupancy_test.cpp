#include "io/inline_occupancy.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/test_paths.hpp"
#include "util/input_error.hpp"
#include "io/map_loader.hpp"
#include "world/occupancy_map.hpp"
#include "world/world_test_support.hpp"

namespace bowc {
namespace {

namespace fs = std::filesystem;

// The runs of a row-major image (row 0 the top), free first: what the studio sends.
nlohmann::json runs_of(const std::vector<std::uint8_t>& occupied) {
  nlohmann::json runs = nlohmann::json::array();
  std::uint8_t current = 0;
  long long n = 0;
  for (std::uint8_t o : occupied) {
    if (o == current) { ++n; continue; }
    runs.push_back(n);
    current = o;
    n = 1;
  }
  runs.push_back(n);
  return runs;
}

// An inline layer is the ROS map with the same cells: same world, point for point.
TEST(InlineOccupancy, EqualsTheSameCellsAsAFile) {
  const fs::path dir = test::temp_dir("inlineocc");
  const int w = 30, h = 20;
  std::vector<std::uint8_t> px(w * h, 255), occ(w * h, 0);
  std::mt19937 rng(7);
  for (int k = 0; k < 60; ++k) {
    const int c = static_cast<int>(rng() % w), r = static_cast<int>(rng() % h);
    px[r * w + c] = 0;
    occ[r * w + c] = 1;
  }
  for (int r = 0; r < h; ++r) { px[r * w + 12] = 0; occ[r * w + 12] = 1; }  // a wall, so the top row matters
  px[5 * w + 12] = 255; occ[5 * w + 12] = 0;                                   // with a one-cell door
  test::write_pgm(dir / "occ.pgm", w, h, px);
  test::write_ros_yaml(dir / "occ.yaml", "occ.pgm", 0.1, -1.0, 2.0);
  const nlohmann::json bounds = {{"min", {-0.8, 2.1}}, {"max", {1.7, 3.9}}};
  const nlohmann::json circle = {{"type", "circle"}, {"center", {0.0, 3.0}}, {"radius", 0.2}};
  const World from_file = load_map_json({{"bounds", bounds}, {"obstacles", {circle}}, {"occupancy", "occ.yaml"}}, dir);
  const nlohmann::json inline_occ = {{"resolution", 0.1}, {"origin", {-1.0, 2.0}}, {"width", w}, {"height", h},
                                     {"runs", runs_of(occ)}};
  const World inline_world = load_map_json({{"bounds", bounds}, {"obstacles", {circle}}, {"occupancy", inline_occ}}, "/nonexistent");
  std::uniform_real_distribution<double> x(-1.0, 1.9), y(1.9, 4.1);
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p(x(rng), y(rng), 0);
    ASSERT_DOUBLE_EQ(inline_world.clearance_exact(p), from_file.clearance_exact(p)) << p.transpose();
    ASSERT_DOUBLE_EQ(inline_world.clearance(p), from_file.clearance(p)) << p.transpose();
  }
  // The door at image row 5 (from the top) is free; the wall cell above it is not.
  EXPECT_GT(inline_world.clearance_exact(Vec3(-1.0 + 1.25, 2.0 + (h - 5 - 0.5) * 0.1, 0)), 0.0);
  EXPECT_LT(inline_world.clearance_exact(Vec3(-1.0 + 1.25, 2.0 + (h - 4 - 0.5) * 0.1, 0)), 0.0);
}

TEST(InlineOccupancy, AGridReadFromDiskCodesBackToTheSameCells) {
  const fs::path dir = test::temp_dir("inlineback");
  const int w = 7, h = 4;
  std::vector<std::uint8_t> px(w * h, 255);
  px[0] = px[1] = px[w * h - 1] = px[2 * w + 3] = 0;  // leading and trailing occupied runs
  test::write_pgm(dir / "m.pgm", w, h, px);
  test::write_ros_yaml(dir / "m.yaml", "m.pgm", 0.25, -3.0, 1.5);
  const OccupancyGrid g = load_occupancy_grid(dir / "m.yaml", "map");
  const nlohmann::json j = occupancy_grid_to_json(g);
  EXPECT_EQ(j["runs"], nlohmann::json({0, 2, 15, 1, 9, 1}));
  EXPECT_EQ(j["origin"], nlohmann::json({-3.0, 1.5}));
  EXPECT_EQ(j["width"], w);
  const OccupancyGrid back = occupancy_grid_from_json(j, "occ");
  EXPECT_EQ(back.occupied_cells, g.occupied_cells);
  EXPECT_EQ(back.nx, g.nx);
  EXPECT_DOUBLE_EQ(back.origin.x(), g.origin.x());
  EXPECT_DOUBLE_EQ(back.origin.y(), g.origin.y());
}

TEST(InlineOccupancy, LeadingOccupiedRunAndNoRuns) {
  // 3 x 1: occupied, free, free -> runs [0, 1, 2].
  const OccupancyGrid g = occupancy_grid_from_json(
      {{"resolution", 1.0}, {"origin", {0, 0, 0}}, {"width", 3}, {"height", 1}, {"runs", {0, 1, 2}}}, "occ");
  EXPECT_TRUE(g.occupied(1, 1));
  EXPECT_FALSE(g.occupied(2, 1));
  EXPECT_FALSE(g.occupied(3, 1));
  EXPECT_TRUE(g.occupied(4, 1));  // the padding ring
  EXPECT_DOUBLE_EQ(g.origin.x(), -1.0);
}

std::string error_of(nlohmann::json o) {
  try {
    occupancy_grid_from_json(o, "map.occupancy");
  } catch (const InputError& e) {
    return e.field() + ": " + e.what();
  }
  return "no error";
}

TEST(InlineOccupancy, BadInputNamesTheField) {
  const nlohmann::json good = {{"resolution", 0.5}, {"origin", {0, 0}}, {"width", 2}, {"height", 2}, {"runs", {4}}};
  auto with = [&](const std::string& key, nlohmann::json v) { nlohmann::json o = good; o[key] = v; return o; };
  EXPECT_EQ(error_of(good), "no error");
  EXPECT_NE(error_of(with("runs", {3})).find("map.occupancy.runs: map.occupancy.runs covers 3 of the 4 cells"), std::string::npos);
  EXPECT_NE(error_of(with("runs", {3, 2})).find("ends past the last cell"), std::string::npos);
  EXPECT_NE(error_of(with("runs", {0, 4})).find("has no free cell"), std::string::npos);
  EXPECT_NE(error_of(with("runs", {2, -1, 3})).find("map.occupancy.runs[1]"), std::string::npos);
  EXPECT_NE(error_of(with("runs", {1.5, 2.5})).find("map.occupancy.runs[0]"), std::string::npos);
  EXPECT_NE(error_of(with("runs", "4")).find("must be an array"), std::string::npos);
  EXPECT_NE(error_of(with("width", 0)).find("map.occupancy.width"), std::string::npos);
  EXPECT_NE(error_of(with("height", 2.5)).find("map.occupancy.height"), std::string::npos);
  nlohmann::json huge = with("width", 10000);
  huge["height"] = 10000;  // 10^8 cells: refused before a byte is allocated
  EXPECT_NE(error_of(huge).find("map.occupancy: map.occupancy is too large"), std::string::npos);
  EXPECT_NE(error_of(with("resolution", -1)).find("map.occupancy.resolution"), std::string::npos);
  EXPECT_NE(error_of(with("origin", {0, 0, 0.3})).find("(yaw) must be 0"), std::string::npos);
  EXPECT_NE(error_of(with("origin", {0})).find("map.occupancy.origin"), std::string::npos);
  EXPECT_NE(error_of(nlohmann::json::array()).find("must be an object"), std::string::npos);
}

}  // namespace
}  // namespace bowc
