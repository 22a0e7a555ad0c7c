// Rectangle footprints (world/footprint.hpp): free exactly when no rectangle meets an
// obstacle, where the world can say; never looser than a dense exact check along a motion;
// conservative (the cover) where the world cannot say.
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/vector_map.hpp"
#include "util/rng.hpp"
#include "world/footprint.hpp"

namespace bowc {
namespace {

World boxes_world() {
  return load_vector_map(nlohmann::json::parse(R"({"bounds": {"min": [0, 0], "max": [6, 6]}, "obstacles": [
      {"type": "rect", "min": [2.9, 1.4], "max": [3.1, 4.6]}, {"type": "rect", "min": [1.0, 1.0], "max": [2.0, 1.2]},
      {"type": "rect", "min": [4.0, 4.0], "max": [4.4, 5.5]}]})"),
                         ".", "map", "boxes");
}

// The car and trailer of Dynobench's car1_v0: 0.5 x 0.25 on (x, y), 0.3 x 0.25 half a metre behind.
Footprint car_and_trailer() { return Footprint({{2, 0.0, 0.5, 0.25}, {3, -0.5, 0.3, 0.25}}); }

State random_state(Rng& rng) {
  State s(4);
  s << rng.uniform(0.2, 5.8), rng.uniform(0.2, 5.8), rng.uniform(-4, 4), 0.0;
  s[3] = s[2] + rng.uniform(-1.2, 1.2);
  return s;
}

TEST(Footprint, FreeExactlyWhenNoRectangleMeetsABox) {
  const World w = boxes_world();
  const Footprint f = car_and_trailer();
  Rng rng(3);
  int free = 0, hit = 0;
  for (int t = 0; t < 3000; ++t) {
    const State s = random_state(rng);
    // Independent truth: each rectangle against each obstacle and the walls, corners inside the bounds.
    bool truth = true;
    for (std::size_t p = 0; p < f.parts().size(); ++p) {
      const OrientedBox b = f.box(p, s);
      for (const auto& c : b.corners()) truth = truth && c[0] > 0 && c[0] < 6 && c[1] > 0 && c[1] < 6;
      for (const auto& [lo, hi] : {std::pair{Eigen::Vector2d(2.9, 1.4), Eigen::Vector2d(3.1, 4.6)},
                                   std::pair{Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(2.0, 1.2)},
                                   std::pair{Eigen::Vector2d(4.0, 4.0), Eigen::Vector2d(4.4, 5.5)}})
        truth = truth && signed_distance(b, OrientedBox::axis_aligned(lo, hi)) > 1e-6;
    }
    EXPECT_EQ(f.state_free(w, s), truth) << t;
    (truth ? free : hit)++;
  }
  EXPECT_GT(free, 500);
  EXPECT_GT(hit, 500);
}

// A car with a bar 1 cm wide ahead of it: the bar is too thin for a coarser cover than its
// fine one, and the coarse cover must still cover it.
Footprint car_with_a_thin_bar() { return Footprint({{2, 0.0, 0.5, 0.25}, {2, 0.45, 0.4, 0.01}}); }

TEST(Footprint, MotionFreeIsNeverLooserThanADenseExactCheck) {
  const World w = boxes_world();
  for (const Footprint& f : {car_and_trailer(), car_with_a_thin_bar()}) {
    Rng rng(8);
    int accepted = 0, refused = 0;
    for (int t = 0; t < 2000; ++t) {
      const State a = random_state(rng);
      State b = a;
      b[0] += rng.uniform(-0.3, 0.3);
      b[1] += rng.uniform(-0.3, 0.3);
      b[2] += rng.uniform(-0.4, 0.4);
      b[3] += rng.uniform(-0.4, 0.4);
      const bool ok = f.motion_free(w, a, b);
      bool dense = true;
      for (int k = 0; k <= 400 && dense; ++k) {
        const double u = k / 400.0;
        State s = a + u * (b - a);
        dense = f.clearance_exact(w, s) > 0.0;
      }
      if (ok) {
        EXPECT_TRUE(dense) << t;
      }
      // Exact where the world can say: a motion clear by a margin is accepted.
      if (dense && f.state_free(w, a) && f.state_free(w, b)) {
        double least = 1e9;
        for (int k = 0; k <= 400; ++k) least = std::min(least, f.clearance_exact(w, State(a + (k / 400.0) * (b - a))));
        if (least > 1e-3) {
          EXPECT_TRUE(ok) << t;
        }
      }
      (ok ? accepted : refused)++;
    }
    EXPECT_GT(accepted, 300);
    EXPECT_GT(refused, 300);
  }
}

// World::box_clearance_exact skips sources whose boxes are too far to matter; what it
// returns is still exactly the least over every source (and the walls), near and far.
TEST(Footprint, BoxClearanceIsTheLeastOverEverySource) {
  nlohmann::json obstacles = nlohmann::json::array();
  Rng layout(11);
  for (int i = 0; i < 40; ++i) {
    const double x = layout.uniform(0.0, 19.0), y = layout.uniform(0.0, 19.0);
    obstacles.push_back({{"type", "rect"}, {"min", {x, y}}, {"max", {x + layout.uniform(0.1, 1.0), y + layout.uniform(0.1, 1.0)}}});
  }
  const World w = load_vector_map({{"bounds", {{"min", {0, 0}}, {"max", {20, 20}}}}, {"obstacles", obstacles}}, ".", "map", "many");
  Rng rng(12);
  int hits = 0;
  for (int t = 0; t < 3000; ++t) {
    const OrientedBox b{Eigen::Vector2d(rng.uniform(-1, 21), rng.uniform(-1, 21)), rng.uniform(-4, 4), rng.uniform(0.05, 1.0),
                        rng.uniform(0.05, 0.5)};
    double least = std::numeric_limits<double>::infinity();
    for (const auto& source : w.sources()) least = std::min(least, source->box_signed_distance(PosedBox(b)));
    ASSERT_EQ(w.box_clearance_exact(b), least) << t;
    hits += least <= 0.0;
  }
  EXPECT_GT(hits, 300);
}

TEST(Footprint, ConservativeWhereTheWorldCannotSay) {
  // A circle: no exact rectangle distance, so only the cover decides, and it never admits contact.
  const World w = load_vector_map(nlohmann::json::parse(R"({"bounds": {"min": [0, 0], "max": [4, 4]},
      "obstacles": [{"type": "circle", "center": [2, 2], "radius": 0.5}]})"), ".", "map", "disc");
  const Footprint f({{2, 0.0, 0.5, 0.25}});
  EXPECT_TRUE(std::isnan(f.clearance_exact(w, State(Eigen::Vector3d(1, 1, 0)))));
  Rng rng(4);
  for (int t = 0; t < 2000; ++t) {
    State s(3);
    s << rng.uniform(0.3, 3.7), rng.uniform(0.3, 3.7), rng.uniform(-4, 4);
    if (!f.state_free(w, s)) continue;
    const OrientedBox b = f.box(0, s);
    // Sample the rectangle densely: no point of it within the circle.
    for (int i = 0; i <= 20; ++i)
      for (int j = 0; j <= 10; ++j) {
        const Eigen::Vector2d local(-b.half_length + i * b.half_length / 10, -b.half_width + j * b.half_width / 5);
        const Eigen::Vector2d p = b.centre + Eigen::Rotation2Dd(b.heading) * local;
        EXPECT_GT((p - Eigen::Vector2d(2, 2)).norm(), 0.5) << t;
      }
  }
  EXPECT_NEAR(f.inscribed_radius(), 0.125, 1e-15);
  EXPECT_NEAR(f.bounding_radius(), std::hypot(0.25, 0.125), 1e-15);
  EXPECT_THROW(Footprint({}), std::invalid_argument);
  EXPECT_THROW(Footprint({{2, 0.0, 0.0, 0.25}}), std::invalid_argument);
}

}  // namespace
}  // namespace bowc
