// The MotionTree's spatial hash against brute force: neighbourhood scans find exactly the
// nodes of the cell box, nearest cells first (so an early stop keeps the nearest), nearest()
// is the true nearest among nodes not retired, and paths come back in time order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "search/motion_tree.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

// (A MotionTree holds a mutex: it is filled in place, not returned.)
void fill_random(MotionTree& t, int n, Rng& rng) {
  State s = State::Zero(5);
  t.add_root(s, Vec3::Zero());
  for (int i = 1; i < n; ++i) {
    const Vec3 p(rng.uniform(-5, 5), rng.uniform(-5, 5), 0);
    s[0] = p[0];
    s[1] = p[1];
    t.add(rng.below(i), s, Control::Constant(2, i), p);
  }
}

int chebyshev_cells(const Vec3& a, const Vec3& b, double cell) {
  return std::max(std::abs(static_cast<int>(std::floor(a[0] / cell)) - static_cast<int>(std::floor(b[0] / cell))),
                  std::abs(static_cast<int>(std::floor(a[1] / cell)) - static_cast<int>(std::floor(b[1] / cell))));
}

TEST(MotionTree, NeighbourhoodScanIsTheCellBoxNearestRingsFirst) {
  Rng rng(3);
  const double cell = 0.3;
  MotionTree t(Direction::Forward, cell, 2);
  fill_random(t, 3000, rng);
  for (int q = 0; q < 50; ++q) {
    const Vec3 p(rng.uniform(-5, 5), rng.uniform(-5, 5), 0);
    const int cells = 1 + q % 4;
    std::vector<int> seen;
    t.for_each_near(p, cells, [&](int i) { seen.push_back(i); });
    std::set<int> expected;
    for (int i = 0; i < t.size(); ++i)
      if (chebyshev_cells(t.position(i), p, cell) <= cells) expected.insert(i);
    EXPECT_EQ(std::set<int>(seen.begin(), seen.end()), expected);
    EXPECT_EQ(seen.size(), expected.size()) << "a node was visited twice";
    for (std::size_t k = 1; k < seen.size(); ++k)
      ASSERT_LE(chebyshev_cells(t.position(seen[k - 1]), p, cell), chebyshev_cells(t.position(seen[k]), p, cell));
    // An early stop after 10 visits has the 10 first of that order.
    std::vector<int> first;
    t.for_each_near(p, cells, [&](int i) {
      first.push_back(i);
      return first.size() < 10;
    });
    ASSERT_EQ(first.size(), std::min<std::size_t>(10, seen.size()));
    EXPECT_TRUE(std::equal(first.begin(), first.end(), seen.begin()));
  }
}

// Records `n` window failures on nodes drawn at random; returns each node's count, so a
// test knows which nodes are retired (kMaxFailures or more).
std::vector<int> fail_at_random(MotionTree& t, int n, Rng& rng) {
  std::vector<int> failures(static_cast<std::size_t>(t.size()), 0);
  for (int i = 0; i < n; ++i) {
    const int k = rng.below(t.size());
    t.record_failure(k);
    ++failures[static_cast<std::size_t>(k)];
  }
  return failures;
}

TEST(MotionTree, NearestIsTheTrueNearestAmongNodesNotRetired) {
  Rng rng(4);
  MotionTree t(Direction::Forward, 0.3, 2);
  fill_random(t, 2000, rng);
  const std::vector<int> failures = fail_at_random(t, 1500, rng);
  int retired = 0;
  for (int f : failures) retired += f >= MotionTree::kMaxFailures;
  ASSERT_GT(retired, 10);  // the case under test occurs
  for (int q = 0; q < 300; ++q) {
    const Vec3 p(rng.uniform(-8, 8), rng.uniform(-8, 8), 0);
    double best = INFINITY;
    for (int i = 0; i < t.size(); ++i)
      if (failures[static_cast<std::size_t>(i)] < MotionTree::kMaxFailures) best = std::min(best, (t.position(i) - p).norm());
    const int got = t.nearest(p);
    ASSERT_GE(got, 0);
    EXPECT_LT(failures[static_cast<std::size_t>(got)], MotionTree::kMaxFailures) << "a retired node was returned";
    EXPECT_NEAR((t.position(got) - p).norm(), best, 1e-12);
  }
}

// nearest_by with a cost >= the distance (the car's heading-aware choice) is the true
// argmin among nodes not retired, and with the cost = the distance it is nearest().
TEST(MotionTree, NearestByIsTheTrueArgminOfItsCost) {
  Rng rng(5);
  MotionTree t(Direction::Forward, 0.3, 2);
  fill_random(t, 2000, rng);
  const std::vector<int> failures = fail_at_random(t, 1500, rng);
  std::vector<double> extra(static_cast<std::size_t>(t.size()));
  for (auto& e : extra) e = rng.uniform(0.0, 3.0);
  auto cost = [&](int i, double d) { return d + extra[static_cast<std::size_t>(i)]; };
  for (int q = 0; q < 300; ++q) {
    const Vec3 p(rng.uniform(-8, 8), rng.uniform(-8, 8), 0);
    const int near = t.nearest(p);
    EXPECT_EQ(t.nearest_by(p, [](int, double d) { return d; }), near);
    // brute force over the nodes nearest() may return
    double best = INFINITY;
    for (int i = 0; i < t.size(); ++i)
      if (failures[static_cast<std::size_t>(i)] < MotionTree::kMaxFailures)
        best = std::min(best, cost(i, (t.position(i) - p).norm()));
    const int got = t.nearest_by(p, cost);
    ASSERT_GE(got, 0);
    EXPECT_LT(failures[static_cast<std::size_t>(got)], MotionTree::kMaxFailures);
    EXPECT_NEAR(cost(got, (t.position(got) - p).norm()), best, 1e-12);
  }
}

// Trees pile up (along walls), and full coarse cells are split into buckets that nearest()
// may skip: nearest and nearest_by stay exact there, in 2-D and 3-D, with retired nodes.
TEST(MotionTree, NearestStaysExactWherePiledUpCellsAreSplit) {
  for (int dim : {2, 3}) {
    Rng rng(8 + dim);
    MotionTree t(Direction::Forward, 0.3, dim);
    State s = State::Zero(8);
    std::vector<Vec3> piles;
    for (int i = 0; i < 6; ++i) piles.emplace_back(rng.uniform(-3, 3), rng.uniform(-3, 3), dim == 3 ? rng.uniform(-1, 1) : 0);
    t.add_root(s, piles[0]);
    for (int i = 1; i < 6000; ++i) {
      const Vec3& c = piles[static_cast<std::size_t>(rng.below(6))];
      const Vec3 p = c + Vec3(0.4 * rng.normal(), 0.4 * rng.normal(), dim == 3 ? 0.4 * rng.normal() : 0.0);
      t.add(rng.below(i), s, Control::Zero(2), p);
    }
    const std::vector<int> failures = fail_at_random(t, 9000, rng);
    std::vector<double> extra(static_cast<std::size_t>(t.size()));
    for (auto& e : extra) e = rng.uniform(0.0, 0.5);
    auto cost = [&](int i, double d) { return d + extra[static_cast<std::size_t>(i)]; };
    for (int q = 0; q < 300; ++q) {
      const Vec3 p(rng.uniform(-5, 5), rng.uniform(-5, 5), dim == 3 ? rng.uniform(-2, 2) : 0);
      double best = INFINITY, best_cost = INFINITY;
      for (int i = 0; i < t.size(); ++i)
        if (failures[static_cast<std::size_t>(i)] < MotionTree::kMaxFailures) {
          const double d = (t.position(i) - p).norm();
          best = std::min(best, d);
          best_cost = std::min(best_cost, cost(i, d));
        }
      const int got = t.nearest(p), by = t.nearest_by(p, cost);
      ASSERT_GE(got, 0);
      ASSERT_GE(by, 0);
      EXPECT_LT(failures[static_cast<std::size_t>(got)], MotionTree::kMaxFailures);
      EXPECT_NEAR((t.position(got) - p).norm(), best, 1e-12) << dim << "-D";
      EXPECT_NEAR(cost(by, (t.position(by) - p).norm()), best_cost, 1e-12) << dim << "-D";
    }
  }
}

// With a per-cell cap, only the first nodes of each fine cell are window starts, but every
// node stays in the tree and in neighbourhood scans.
TEST(MotionTree, SelectableCapLimitsNearestButNotTheTree) {
  MotionTree t(Direction::Forward, 1.0, 2);
  t.set_selectable_per_cell(2);
  State s = State::Zero(5);
  t.add_root(s, Vec3(0.5, 0.5, 0));
  for (int i = 1; i < 10; ++i) t.add(i - 1, s, Control::Constant(2, i), Vec3(0.5 + 0.01 * i, 0.5, 0));
  EXPECT_EQ(t.size(), 10);
  int seen = 0;
  t.for_each_near(Vec3(0.5, 0.5, 0), 0, [&](int) { ++seen; });
  EXPECT_EQ(seen, 10);
  // the nodes nearest (0.6, 0.5) are 9, 8, ...; only 0 and 1 are selectable
  EXPECT_EQ(t.nearest(Vec3(0.6, 0.5, 0)), 1);
  MotionTree u(Direction::Forward, 1.0, 2);
  u.add_root(s, Vec3(0.5, 0.5, 0));
  for (int i = 1; i < 10; ++i) u.add(i - 1, s, Control::Constant(2, i), Vec3(0.5 + 0.01 * i, 0.5, 0));
  EXPECT_EQ(u.nearest(Vec3(0.6, 0.5, 0)), 9);  // uncapped: the true nearest
}

// Past the cap, each 45-degree heading facet of a cell admits its own few: a cell full of
// nodes driving east still takes a node facing north as a window start, but not a third
// east-facing one nor a second north-facing one.
TEST(MotionTree, PerHeadingRoomPastTheCap) {
  MotionTree t(Direction::Forward, 1.0, 2);
  t.set_selectable_per_cell(2, 1, 2);
  auto car = [](double heading) {
    State s = State::Zero(5);
    s[2] = heading;
    return s;
  };
  // Each new node lies nearer the query point (1, 0.5) than every earlier one.
  int n = 0;
  auto add = [&](double heading) {
    const Vec3 p(0.1 + 0.05 * n, 0.5, 0);
    const int i = n == 0 ? t.add_root(car(heading), p) : t.add(n - 1, car(heading), Control::Constant(2, 0), p);
    ++n;
    return i;
  };
  const Vec3 q(1.0, 0.5, 0);
  add(0.0);
  add(0.0);
  EXPECT_EQ(t.nearest(q), 1);
  add(0.1);                       // east again, past the cap: its facet's one extra
  EXPECT_EQ(t.nearest(q), 2);
  add(-0.1 + 2.0 * M_PI);         // also east (mod 2 pi) but in the facet below: its own extra
  EXPECT_EQ(t.nearest(q), 3);
  add(0.2);                       // east's facet is used up
  EXPECT_EQ(t.nearest(q), 3);
  const int north = add(M_PI / 2);
  EXPECT_EQ(t.nearest(q), north);
  add(M_PI / 2 + 0.1);            // north's facet is used up too
  EXPECT_EQ(t.nearest(q), north);
  const int west = add(-M_PI);    // negative headings wrap
  EXPECT_EQ(t.nearest(q), west);
  // Without per-heading room the cap alone holds.
  MotionTree u(Direction::Forward, 1.0, 2);
  u.set_selectable_per_cell(2);
  u.add_root(car(0.0), Vec3(0.1, 0.5, 0));
  u.add(0, car(0.0), Control::Constant(2, 0), Vec3(0.15, 0.5, 0));
  u.add(1, car(M_PI / 2), Control::Constant(2, 0), Vec3(0.2, 0.5, 0));
  EXPECT_EQ(u.nearest(q), 1);
}

TEST(MotionTree, ControlsAlongAPathComeInTimeOrder) {
  MotionTree fwd(Direction::Forward, 0.3, 2), bwd(Direction::Backward, 0.3, 2);
  State s = State::Zero(5);
  for (MotionTree* t : {&fwd, &bwd}) {
    int parent = t->add_root(s, Vec3::Zero());
    for (int k = 1; k <= 4; ++k) parent = t->add(parent, s, Control::Constant(2, k), Vec3(k, 0, 0));
  }
  // Forward: root to node, in the order the controls were applied.
  const auto f = fwd.controls_along(4);
  ASSERT_EQ(f.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(f[static_cast<std::size_t>(k)][0], k + 1);
  // Backward trees grow in reverse time: from the node to the root, the newest first.
  const auto b = bwd.controls_along(4);
  ASSERT_EQ(b.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(b[static_cast<std::size_t>(k)][0], 4 - k);
}

}  // namespace
}  // namespace bowc
