// motion_free against brute force: the exact clearance sampled every millimetre along the
// segment. It must never accept a segment the samples find penetrating, and must accept the
// ones the samples find clearly free.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "io/map_loader.hpp"
#include "world/occupancy_geometry.hpp"
#include "world/synthetic_maps.hpp"

namespace bowc {
namespace {

namespace fs = std::filesystem;

// min over 1 mm samples of clearance_exact - r (the end point included).
double sampled_margin(const World& w, const Vec3& a, const Vec3& b, double r) {
  Vec3 d = b - a;
  if (w.dimension() == 2) d.z() = 0;
  const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / 0.001)));
  double worst = 1e300;
  for (int i = 0; i <= n; ++i) worst = std::min(worst, w.clearance_exact(a + d * (double(i) / n)) - r);
  return worst;
}

struct MotionTally {
  int accepted = 0, rejected = 0, clearly_free = 0, wrongly_accepted = 0, wrongly_rejected = 0;
};

void run_random_segments(const World& w, int count, double max_len, double r_max, unsigned seed,
                         const std::function<Vec3(std::mt19937_64&)>& start, MotionTally& t) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), ang(-M_PI, M_PI);
  for (int k = 0; k < count; ++k) {
    const Vec3 a = start(rng);
    Vec3 dir;
    if (w.dimension() == 2) {
      const double th = ang(rng);
      dir = Vec3(std::cos(th), std::sin(th), 0);
    } else {
      dir = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
    }
    const double len = max_len * u(rng) * u(rng);  // many short ones, some long
    const Vec3 b = a + dir * len;
    const double r = r_max * u(rng);
    const bool ok = w.motion_free(a, b, r);
    const double margin = sampled_margin(w, a, b, r);
    (ok ? t.accepted : t.rejected)++;
    if (ok && margin < 0) {
      ++t.wrongly_accepted;
      ADD_FAILURE() << "accepted a penetrating segment " << a.transpose() << " -> " << b.transpose() << " r " << r
                    << " (sampled margin " << margin << ")";
    }
    // Between 1 mm samples the clearance can dip by at most 0.5 mm.
    if (margin > 0.002) {
      ++t.clearly_free;
      if (!ok) {
        ++t.wrongly_rejected;
        ADD_FAILURE() << "rejected a clearly free segment " << a.transpose() << " -> " << b.transpose() << " r " << r
                      << " (sampled margin " << margin << ")";
      }
    }
  }
  std::cout << "  " << w.name() << ": " << t.accepted << " accepted, " << t.rejected << " rejected, "
            << t.clearly_free << " clearly free\n";
  EXPECT_GT(t.accepted, count / 10);
  EXPECT_GT(t.rejected, count / 10);
}

TEST(WorldMotion, PaperMapsAgainstMillimetreSampling) {
  const auto maps = test::paper_maps_dir();
  if (!maps) GTEST_SKIP() << "paper maps not present";
  for (const char* name : {"bugtrap", "narrow-passage-2", "intel"}) {
    const World w = load_map_file(*maps / (std::string(name) + ".yaml"));
    const OccupancyGrid& g = dynamic_cast<const OccupancyGeometry&>(*w.sources().at(0)).grid();
    std::vector<Vec3> edge;
    for (int j = 0; j < g.ny; j += 2)
      for (int i = 0; i < g.nx; i += 2)
        if (g.occupied(i, j) != g.occupied(i + 1, j))
          edge.emplace_back(g.origin.x() + (i + 1) * g.resolution, g.origin.y() + (j + 0.5) * g.resolution, 0.0);
    auto start = [&](std::mt19937_64& rng) {
      std::uniform_int_distribution<std::size_t> pick(0, edge.size() - 1);
      std::uniform_real_distribution<double> off(-0.8, 0.8);
      return Vec3(edge[pick(rng)] + Vec3(off(rng), off(rng), 0));
    };
    MotionTally t;
    run_random_segments(w, 400, 2.0, 0.45, 21, start, t);
  }
}

TEST(WorldMotion, SyntheticMapsAgainstMillimetreSampling) {
  {
    const test::SyntheticMap m = test::synthetic_2d("motion2d");
    const World w = load_map_file(m.file);
    auto start = [](std::mt19937_64& rng) {
      std::uniform_real_distribution<double> x(0, 10), y(0, 8);
      return Vec3(x(rng), y(rng), 0);
    };
    MotionTally t;
    run_random_segments(w, 600, 3.0, 0.5, 22, start, t);
  }
  {
    const test::SyntheticMap m = test::synthetic_3d("motion3d");
    const World w = load_map_file(m.file);
    auto start = [](std::mt19937_64& rng) {
      std::uniform_real_distribution<double> x(0, 6), y(0, 5), z(0, 4);
      return Vec3(x(rng), y(rng), z(rng));
    };
    MotionTally t;
    run_random_segments(w, 300, 2.0, 0.4, 23, start, t);
  }
}

TEST(WorldMotion, LongSegmentsDoNotTunnelThroughThinWalls) {
  // A vector wall 1 mm thick, far below the 2.5 cm grid, and a point robot.
  nlohmann::json j = {{"bounds", {{"min", {0, 0}}, {"max", {40, 4}}}},
                      {"obstacles", {{{"type", "rect"}, {"min", {20.0, 0.0}}, {"max", {20.001, 4.0}}}}}};
  const World w = load_map_json(j, fs::temp_directory_path());
  EXPECT_FALSE(w.motion_free(Vec3(0.5, 2, 0), Vec3(39.5, 2, 0), 0.0));
  EXPECT_FALSE(w.motion_free(Vec3(19.0, 2, 0), Vec3(20.0005, 2.1, 0), 0.0));  // ends in the wall
  EXPECT_FALSE(w.motion_free(Vec3(19.0, 2, 0), Vec3(19.6, 2, 0), 0.4005));    // grazes it
  EXPECT_TRUE(w.motion_free(Vec3(19.0, 2, 0), Vec3(19.59, 2, 0), 0.4));       // stops 1 cm short
  EXPECT_TRUE(w.motion_free(Vec3(0.5, 2, 0), Vec3(19.5, 2, 0), 0.3));
  EXPECT_TRUE(w.motion_free(Vec3(21, 1, 0), Vec3(39, 3, 0), 0.5));
  // The same, each way round: the march advances from both ends, and neither may skip the wall.
  EXPECT_FALSE(w.motion_free(Vec3(39.5, 2, 0), Vec3(0.5, 2, 0), 0.0));
  EXPECT_FALSE(w.motion_free(Vec3(20.0005, 2.1, 0), Vec3(19.0, 2, 0), 0.0));  // starts in the wall
  EXPECT_FALSE(w.motion_free(Vec3(19.6, 2, 0), Vec3(19.0, 2, 0), 0.4005));
  EXPECT_TRUE(w.motion_free(Vec3(19.59, 2, 0), Vec3(19.0, 2, 0), 0.4));
  EXPECT_FALSE(w.motion_free(Vec3(30.0, 2, 0), Vec3(10.0, 2.5, 0), 0.0));   // wall off-centre

  // A one-pixel wall in an occupancy map, crossed by a 20 m segment.
  const fs::path dir = test::temp_dir("thinwall");
  const int W = 400, H = 40;
  std::vector<std::uint8_t> px(W * H, 255);
  for (int r = 0; r < H; ++r) px[r * W + 200] = 0;
  test::write_grey_png(dir / "wall.png", W, H, px);
  test::write_ros_yaml(dir / "wall.yaml", "wall.png", 0.05, 0.0, 0.0);
  const World occ = load_map_file(dir / "wall.yaml");
  EXPECT_FALSE(occ.motion_free(Vec3(0.2, 1, 0), Vec3(19.8, 1, 0), 0.0));
  EXPECT_FALSE(occ.motion_free(Vec3(0.2, 1, 0), Vec3(19.8, 1.5, 0), 0.1));
  EXPECT_TRUE(occ.motion_free(Vec3(0.2, 1, 0), Vec3(9.8, 1, 0), 0.1));
  // Touching at exactly r counts as contact.
  EXPECT_FALSE(occ.motion_free(Vec3(9.0, 1, 0), Vec3(9.9, 1, 0), 0.1));
}

TEST(WorldMotion, DegenerateInputs) {
  nlohmann::json j = {{"bounds", {{"min", {0, 0}}, {"max", {4, 4}}}}};
  const World w = load_map_json(j, fs::temp_directory_path());
  EXPECT_TRUE(w.motion_free(Vec3(2, 2, 0), Vec3(2, 2, 0), 0.5));    // zero length = point check
  EXPECT_FALSE(w.motion_free(Vec3(2, 2, 0), Vec3(2, 2, 0), 2.0));   // touches all walls
  EXPECT_FALSE(w.motion_free(Vec3(2, 2, 0), Vec3(6, 2, 0), 0.1));   // leaves the bounds
  EXPECT_FALSE(w.motion_free(Vec3(-3, 2, 0), Vec3(-1, 2, 0), 0.1)); // entirely outside
  EXPECT_FALSE(w.motion_free(Vec3(2, 2, 0), Vec3(std::nan(""), 2, 0), 0.1));
  EXPECT_FALSE(w.motion_free(Vec3(2, 2, 0), Vec3(3, 2, 0), -1.0));
  EXPECT_FALSE(w.motion_free(Vec3(2, 2, 0), Vec3(3, 2, 0), std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(w.motion_free(Vec3(2, 2, -50), Vec3(3, 2, 80), 0.5));  // 2-D ignores z
  EXPECT_TRUE(w.point_free(Vec3(1, 1, 0), 0.9));
  EXPECT_FALSE(w.point_free(Vec3(1, 1, 0), 1.0));
  EXPECT_FALSE(w.point_free(Vec3(1, std::nan(""), 0), 0.1));
}

}  // namespace
}  // namespace bowc
