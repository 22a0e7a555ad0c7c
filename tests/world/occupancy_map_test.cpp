#include "world/occupancy_map.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "support/test_paths.hpp"
#include "util/input_error.hpp"
#include "io/map_loader.hpp"
#include "world/occupancy_geometry.hpp"
#include "world/world_test_support.hpp"

namespace bowc {
namespace {

namespace fs = std::filesystem;

const OccupancyGrid& grid_of(const World& w) {
  return dynamic_cast<const OccupancyGeometry&>(*w.sources().at(0)).grid();
}

TEST(OccupancyMap, RowZeroIsTheTop) {
  const fs::path dir = test::temp_dir("rowzero");
  std::vector<std::uint8_t> px(4 * 3, 255);
  px[0] = 0;  // the top-left pixel
  test::write_grey_png(dir / "m.png", 4, 3, px);
  test::write_ros_yaml(dir / "m.yaml", "m.png", 0.5, 10.0, 20.0);
  const World w = load_map_file(dir / "m.yaml");
  const OccupancyGrid& g = grid_of(w);
  EXPECT_EQ(g.nx, 6);
  EXPECT_EQ(g.ny, 5);
  EXPECT_TRUE(g.occupied(1, 3));   // image column 0, image row 0 -> padded (1, H)
  EXPECT_FALSE(g.occupied(1, 1));  // image row 2 (bottom)
  // The occupied square is [10, 10.5] x [21, 21.5]: top-left of the 2 m x 1.5 m image.
  EXPECT_NEAR(w.clearance_exact(Vec3(10.25, 21.25, 0)), -0.25, 1e-12);
  EXPECT_NEAR(w.clearance_exact(Vec3(10.75, 21.25, 0)), 0.25, 1e-12);
  EXPECT_NEAR(w.clearance_exact(Vec3(11.25, 20.25, 0)), 0.25, 1e-12);  // nearest: the padding ring
  EXPECT_NEAR(w.clearance_exact(Vec3(10.75, 20.5, 0)), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(w.bounds().min.x(), 10.0);
  EXPECT_DOUBLE_EQ(w.bounds().max.y(), 21.5);
  EXPECT_EQ(w.name(), "m");
  EXPECT_EQ(w.dimension(), 2);
}

// One pixel per value, in a row between free columns; which of them are occupied.
std::vector<bool> occupied_of(const std::vector<std::uint8_t>& values, const std::string& extra,
                              bool pgm) {
  const fs::path dir = test::temp_dir("thresh");
  const int w = static_cast<int>(values.size());
  std::vector<std::uint8_t> px(values);
  if (pgm)
    test::write_pgm(dir / "m.pgm", w, 1, px);
  else
    test::write_grey_png(dir / "m.png", w, 1, px);
  test::write_ros_yaml(dir / "m.yaml", pgm ? "m.pgm" : "m.png", 0.1, 0.0, 0.0, extra);
  const OccupancyGrid g = load_occupancy_grid(dir / "m.yaml", "map");
  std::vector<bool> out;
  for (int c = 0; c < w; ++c) out.push_back(g.occupied(c + 1, 1));
  return out;
}

TEST(OccupancyMap, DefaultThresholdAndNegate) {
  // occupied when (255 - v) / 255 > 0.65, i.e. v <= 89
  EXPECT_EQ(occupied_of({0, 89, 90, 255, 255}, "", false), (std::vector<bool>{true, true, false, false, false}));
  // negate: p = v / 255 > 0.65, i.e. v >= 166
  EXPECT_EQ(occupied_of({0, 165, 166, 255, 0}, "negate: 1\n", false),
            (std::vector<bool>{false, false, true, true, false}));
  EXPECT_EQ(occupied_of({0, 165, 166, 255, 0}, "negate: true\n", false),
            (std::vector<bool>{false, false, true, true, false}));
}

TEST(OccupancyMap, CustomThresholdAndMode) {
  // (255 - v) / 255 > 0.5 <=> v < 127.5
  EXPECT_EQ(occupied_of({127, 128, 255}, "occupied_thresh: 0.5\nfree_thresh: 0.1\nmode: scale\n", false),
            (std::vector<bool>{true, false, false}));
  EXPECT_EQ(occupied_of({127, 128, 255}, "occupied_thresh: 0.5\nmode: trinary\n", false),
            (std::vector<bool>{true, false, false}));
}

TEST(OccupancyMap, PgmImagesLoad) {
  EXPECT_EQ(occupied_of({0, 89, 90, 255}, "", true), (std::vector<bool>{true, true, false, false}));
  const fs::path dir = test::temp_dir("pgm2");
  test::write_text(dir / "a.pgm", "P2\n3 2\n255\n0 255 255\n255 255 0\n");
  test::write_ros_yaml(dir / "a.yaml", "a.pgm", 1.0, 0.0, 0.0);
  const World w = load_map_file(dir / "a.yaml");
  const OccupancyGrid& g = grid_of(w);
  EXPECT_TRUE(g.occupied(1, 2));   // top-left
  EXPECT_TRUE(g.occupied(3, 1));   // bottom-right
  EXPECT_FALSE(g.occupied(2, 1));
  EXPECT_NEAR(w.clearance_exact(Vec3(1.5, 0.5, 0)), 0.5, 1e-12);
}

TEST(OccupancyMap, GridHoldsTheExactDistanceAtCentres) {
  const fs::path dir = test::temp_dir("exactgrid");
  std::mt19937 rng(5);
  std::bernoulli_distribution occ(0.15);
  const int w = 37, h = 23;
  std::vector<std::uint8_t> px(w * h);
  for (auto& v : px) v = occ(rng) ? 0 : 255;
  test::write_grey_png(dir / "m.png", w, h, px);
  test::write_ros_yaml(dir / "m.yaml", "m.png", 0.07, -1.3, 2.1);
  const World world = load_map_file(dir / "m.yaml");
  const OccupancyGrid& g = grid_of(world);
  const SdfGrid& sdf = world.sdf();
  ASSERT_EQ(sdf.nx(), g.nx);
  for (int j = 0; j < sdf.ny(); ++j)
    for (int i = 0; i < sdf.nx(); ++i) {
      const double want = test::brute_occupancy_sd(g, sdf.centre(i, j, 0), std::max(g.nx, g.ny));
      ASSERT_LE(sdf.value(i, j, 0), want) << i << "," << j;
      ASSERT_GT(sdf.value(i, j, 0), want - 1e-6) << i << "," << j;
    }
}

// Reference values: verify_traj.py's OccupancyWorld(bugtrap.yaml).clearance((x, y)), computed
// once with python3 at points drawn near obstacle edges. Outside obstacles the checker is
// exact, so we must agree to rounding; inside, the checker reports the depth into the square
// it is in (at most res/2) while we report the true penetration, which is never less.
TEST(OccupancyMap, BugtrapAgreesWithTheCheckerOccupancyWorld) {
  const auto maps = test::paper_maps_dir();
  if (!maps) GTEST_SKIP() << "paper maps not present";
  const World w = load_map_file(*maps / "bugtrap.yaml");
  const double free_points[][3] = {
      {-11.1672, -12.3045, 0.38969999999999816}, {-11.2758, -12.6672, 0.4982999999999991},
      {-2.0348, -14.9103, 0.03520000000000055},  {-17.804, -4.4851, 0.17350000000000107},
      {-17.841, -12.9107, 0.13649999999999848},  {-15.0475, -6.2543, 0.10749999999999858},
      {-17.6545, -12.325, 0.32300000000000084},  {-0.2603, -16.0731, 0.23779999999999954},
      {-8.9913, -8.62, 0.5261999999999998},      {-1.9245, -11.2067, 0.1455000000000006},
  };
  for (const auto& q : free_points) {
    const Vec3 p(q[0], q[1], 0);
    EXPECT_NEAR(w.clearance_exact(p), q[2], 1e-9) << p.transpose();
    EXPECT_LE(w.clearance(p), q[2]) << p.transpose();
  }
  const double inside_points[][3] = {{-14.5124, -4.218, -0.00010000000000111656},
                                     {-13.1191, -3.8152, -0.001599999999999397},
                                     {-8.6942, -17.0334, -0.0008990000000000005},
                                     {0.0656, -6.8321, -0.0225},
                                     {-18.5438, -11.6334, -0.0225}};
  for (const auto& q : inside_points) {
    const Vec3 p(q[0], q[1], 0);
    EXPECT_LE(w.clearance_exact(p), q[2] + 1e-12) << p.transpose();
    EXPECT_LE(w.clearance(p), q[2]) << p.transpose();
  }
}

TEST(OccupancyMap, PaperMapsLoadQuickly) {
  const auto maps = test::paper_maps_dir();
  if (!maps) GTEST_SKIP() << "paper maps not present";
  int n = 0;
  for (const auto& e : fs::directory_iterator(*maps)) {
    if (e.path().extension() != ".yaml") continue;
    const auto t0 = std::chrono::steady_clock::now();
    const World w = load_map_file(e.path());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "  " << w.summary() << ": loaded in " << s << " s\n";
    EXPECT_LT(s, 3.0) << e.path();  // ~0.1 s on the 2-core dev machine; slack for loaded CI
    ++n;
  }
  EXPECT_EQ(n, 7);
}

}  // namespace
}  // namespace bowc
