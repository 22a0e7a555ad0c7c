// THE conservativeness test: at many positions near obstacles, the fast clearance never
// exceeds an independent brute-force computation of the exact geometry, clearance_exact
// agrees with that computation, and the fast bound is tight to within the grid's
// Lipschitz slack (sqrt(dimension) * resolution, plus float rounding).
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

struct Tally {
  long samples = 0, above = 0, mismatched = 0, loose = 0;
  double worst_excess = -1e300, worst_mismatch = 0, worst_gap = 0;
  std::string first_problem;
};

bool on_grid(const SdfGrid& g, const Vec3& p) {
  const int n[3] = {g.nx(), g.ny(), g.nz()};
  for (int a = 0; a < g.dimension(); ++a)
    if (p[a] < g.origin()[a] || p[a] > g.origin()[a] + n[a] * g.resolution()) return false;
  return true;
}

// Checks one sample against `exact` (the brute-force value). Off the grid the bound is
// extrapolated from the border cell, so only its conservativeness is checked there.
void check(const World& w, const Vec3& p, double exact, Tally& t) {
  ++t.samples;
  const double fast = w.clearance(p);
  const double slow = w.clearance_exact(p);
  const double lipschitz = std::sqrt(double(w.dimension())) * w.resolution();
  // Float storage rounds |sd| down by up to 2^-23 relative; 1e-5 covers 40 m.
  const double rounding = 1e-5;
  t.worst_excess = std::max(t.worst_excess, fast - exact);
  t.worst_mismatch = std::max(t.worst_mismatch, std::abs(slow - exact));
  t.worst_gap = std::max(t.worst_gap, exact - fast);
  auto note = [&](const char* what) {
    if (t.first_problem.empty()) {
      std::ostringstream os;
      os.precision(17);
      os << what << " at (" << p.x() << ", " << p.y() << ", " << p.z() << "): clearance " << fast
         << ", clearance_exact " << slow << ", brute force " << exact;
      t.first_problem = os.str();
    }
  };
  if (!(fast <= exact + 1e-12)) { ++t.above; note("clearance above the exact value"); }
  if (!(std::abs(slow - exact) <= 1e-9)) { ++t.mismatched; note("clearance_exact differs"); }
  if (on_grid(w.sdf(), p) && !(fast >= exact - lipschitz - rounding)) {
    ++t.loose;
    note("bound looser than sqrt(d)*res");
  }
}

void expect_clean(const Tally& t, const std::string& what, long min_samples) {
  EXPECT_GE(t.samples, min_samples) << what;
  EXPECT_EQ(t.above, 0) << what << ": " << t.first_problem;
  EXPECT_EQ(t.mismatched, 0) << what << ": " << t.first_problem;
  EXPECT_EQ(t.loose, 0) << what << ": " << t.first_problem;
  std::cout << "  " << what << ": " << t.samples << " samples, max(clearance - exact) = " << t.worst_excess
            << ", max |exact - brute| = " << t.worst_mismatch << ", max gap = " << t.worst_gap << "\n";
}

TEST(WorldConservative, PaperMapsNearObstacles) {
  const auto maps = test::paper_maps_dir();
  if (!maps) GTEST_SKIP() << "paper maps not present";
  long total = 0;
  for (const char* name : {"bugtrap", "narrow-passage-1", "narrow-passage-2", "nonconvex", "intel",
                           "clutter-1", "clutter-2"}) {
    const World w = load_map_file(*maps / (std::string(name) + ".yaml"));
    const OccupancyGrid& g = dynamic_cast<const OccupancyGeometry&>(*w.sources().at(0)).grid();
    // Cells on an obstacle edge (occupied next to free), padding ring included.
    std::vector<std::pair<int, int>> edge;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        if (g.occupied(i, j) != g.occupied(i + 1, j) || g.occupied(i, j) != g.occupied(i, j + 1))
          edge.emplace_back(i, j);
    ASSERT_FALSE(edge.empty());
    const double res = g.resolution, reach = 0.25;
    // Every square within |sd| of p is inside this window, and |sd| <= reach*sqrt2 + 2 res.
    const int window = static_cast<int>(std::ceil((reach * std::sqrt(2.0) + 2 * res) / res)) + 2;
    std::mt19937_64 rng(std::hash<std::string>{}(name));
    std::uniform_int_distribution<std::size_t> pick(0, edge.size() - 1);
    std::uniform_real_distribution<double> off(-reach, reach);
    std::uniform_int_distribution<int> half(-8, 8);
    Tally t;
    for (int s = 0; s < 16000; ++s) {
      const auto [i, j] = edge[pick(rng)];
      Vec3 p(g.origin.x() + (i + 0.5) * res + off(rng), g.origin.y() + (j + 0.5) * res + off(rng), 0.0);
      if (s % 8 == 0)  // on cell edges and corners, where the squares meet
        p = Vec3(g.origin.x() + (i + 0.5 * half(rng)) * res, g.origin.y() + (j + 0.5 * half(rng)) * res, 0.0);
      const double exact = test::brute_occupancy_sd(g, p, window);
      ASSERT_FALSE(std::isnan(exact)) << name << " " << p.transpose();
      check(w, p, exact, t);
    }
    expect_clean(t, name, 16000);
    total += t.samples;
  }
  EXPECT_GE(total, 100000);
}

// Rejection-samples points with |exact| < near inside the box [lo, hi].
void sample_vector_map(const World& w, const test::SyntheticMap& m, Vec3 lo, Vec3 hi, double near,
                       long want, unsigned seed, const std::string& what) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally t;
  while (t.samples < want) {
    Vec3 p = lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    if (m.dim == 2) p.z() = 0.0;
    const double exact = m.exact(p);
    if (std::abs(exact) >= near) continue;
    check(w, p, exact, t);
  }
  expect_clean(t, what, want);
}

TEST(WorldConservative, SyntheticTwoDimensionalVectorMap) {
  const test::SyntheticMap m = test::synthetic_2d("cons2d");
  const World w = load_map_file(m.file);
  sample_vector_map(w, m, Vec3(-0.3, -0.3, 0), Vec3(10.3, 8.3, 0), 0.5, 40000, 11, "synthetic 2-D");
}

TEST(WorldConservative, SyntheticTwoDimensionalAtCoarseResolution) {
  // A coarse grid makes the thin wall and the polygon's spikes sub-cell features.
  test::SyntheticMap m = test::synthetic_2d("cons2dcoarse");
  nlohmann::json j = nlohmann::json::parse(std::ifstream(m.file));
  j["sdf_resolution"] = 0.37;
  test::write_json(m.file, j);
  const World w = load_map_file(m.file);
  sample_vector_map(w, m, Vec3(-0.5, -0.5, 0), Vec3(10.5, 8.5, 0), 1.0, 15000, 12, "synthetic 2-D at 0.37 m");
}

TEST(WorldConservative, SyntheticThreeDimensionalVectorMapWithMeshes) {
  const test::SyntheticMap m = test::synthetic_3d("cons3d");
  const World w = load_map_file(m.file);
  sample_vector_map(w, m, Vec3(-0.2, -0.2, -0.2), Vec3(6.2, 5.2, 4.2), 0.4, 20000, 13, "synthetic 3-D");
  // Around the meshes specifically (STL binary, STL ascii, OBJ).
  sample_vector_map(w, m, Vec3(3.2, 0.2, 0.2), Vec3(4.8, 1.8, 1.8), 0.3, 4000, 14, "binary STL cube");
  sample_vector_map(w, m, Vec3(0.6, 2.6, 0.6), Vec3(2.4, 4.4, 2.4), 0.3, 4000, 15, "ASCII STL rotated cube");
  sample_vector_map(w, m, Vec3(4.2, 3.2, 0.0), Vec3(5.8, 4.9, 1.6), 0.3, 4000, 16, "OBJ tetrahedron");
}

}  // namespace
}  // namespace bowc
