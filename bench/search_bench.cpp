// The planner's inner pieces: one BOW window (rollouts + GP + acquisition) per model, and
// one connection query (hash lookup around a position) on a 10k-node tree, and nearest()
// on the same tree.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "io/problem.hpp"
#include "search/bow_window.hpp"
#include "search/motion_tree.hpp"
#include "util/rng.hpp"

namespace bowc {
namespace {

const Problem& problem(const std::string& name, const std::string& model) {
  static std::map<std::string, Problem> cache;
  const std::string key = name + "/" + model;
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  ProblemOptions o;
  o.model = model;
  auto p = load_problems(std::filesystem::path(BOWC_SOURCE_DIR) / "maps" / (name + ".problem.json"), o);
  return cache.emplace(key, std::move(p.problems.front())).first->second;
}

void BM_BowWindow(benchmark::State& st, const char* map, const char* model) {
  const Problem& p = problem(map, model);
  BowParams params;
  BowWindow window(p, params, Direction::Forward, p.robot_radius);
  Rng rng(1);
  WindowStats stats;
  const State from = p.start_state();
  for (auto _ : st) {
    auto r = window.run(from, p.goal, rng, stats);
    benchmark::DoNotOptimize(r);
  }
  st.SetItemsProcessed(st.iterations());
  st.counters["rollouts/window"] = static_cast<double>(stats.rollout.rollouts) / static_cast<double>(stats.windows);
}
BENCHMARK_CAPTURE(BM_BowWindow, bugtrap_unicycle, "bugtrap", "unicycle");
BENCHMARK_CAPTURE(BM_BowWindow, bugtrap_bicycle, "bugtrap", "bicycle");
BENCHMARK_CAPTURE(BM_BowWindow, quad1_quadrotor, "quad-1", "quadrotor");

// A tree of 10k nodes scattered over a 20 m square (cells of 0.3 m, one robot radius).
MotionTree& tree_10k() {
  static std::unique_ptr<MotionTree> t = [] {
    auto tree = std::make_unique<MotionTree>(Direction::Backward, 0.3, 2);
    Rng rng(5);
    State s = State::Zero(5);
    tree->add_root(s, Vec3::Zero());
    for (int i = 1; i < 10000; ++i) {
      const Vec3 p(rng.uniform(0, 20), rng.uniform(0, 20), 0);
      s[0] = p[0];
      s[1] = p[1];
      tree->add(rng.below(i), s, Control::Zero(2), p);
    }
    return tree;
  }();
  return *t;
}

void BM_ConnectionQuery(benchmark::State& st) {
  MotionTree& t = tree_10k();
  Rng rng(9);
  std::vector<Vec3> qs;
  for (int i = 0; i < 1024; ++i) qs.emplace_back(rng.uniform(0, 20), rng.uniform(0, 20), 0);
  std::size_t i = 0;
  long found = 0;
  for (auto _ : st) {
    t.for_each_near(qs[i++ & 1023], 3, [&](int j) { found += j; });
  }
  benchmark::DoNotOptimize(found);
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_ConnectionQuery);

// The connection query of a 0.2 m quadrotor's tree (10k nodes in a 10 x 10 x 6 m world) for
// a 1 m connection radius, with the paper's robot-radius cells (range(0) = 200 mm: 1331
// cells visited) and with half-radius cells (500 mm: 125 cells), as bowconnect.cpp uses.
void BM_ConnectionQuery3D(benchmark::State& st) {
  const double cell = static_cast<double>(st.range(0)) / 1000.0;
  MotionTree t(Direction::Backward, cell, 3, 1.2);
  Rng rng(7);
  State s = State::Zero(8);
  t.add_root(s, Vec3(5, 5, 3));
  for (int i = 1; i < 10000; ++i) {
    const Vec3 p(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 6));
    t.add(rng.below(i), s, Control::Zero(4), p);
  }
  const int cells = static_cast<int>(std::ceil(1.0 / cell));
  std::vector<Vec3> qs;
  for (int i = 0; i < 1024; ++i) qs.emplace_back(rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 6));
  std::size_t i = 0;
  long found = 0;
  for (auto _ : st) {
    t.for_each_near(qs[i++ & 1023], cells, [&](int j) {
      if ((t.position(j) - qs[(i - 1) & 1023]).squaredNorm() <= 1.0) ++found;
    });
  }
  benchmark::DoNotOptimize(found);
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_ConnectionQuery3D)->Arg(200)->Arg(500);

// nearest() on a tree that has piled up, as trees do along walls (measured on
// narrow-passage-2: 265k nodes, nearest() 16 of 20 s): range(0) nodes in a 20 m square, 80%
// of them within ~0.1 m of 40 pile points, queries anywhere.
void BM_NearestPiledUp(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  MotionTree t(Direction::Forward, 0.3, 2);
  Rng rng(12);
  State s = State::Zero(5);
  std::vector<Vec3> piles;
  for (int i = 0; i < 40; ++i) piles.emplace_back(rng.uniform(0, 20), rng.uniform(0, 20), 0);
  t.add_root(s, piles[0]);
  for (int i = 1; i < n; ++i) {
    Vec3 p(rng.uniform(0, 20), rng.uniform(0, 20), 0);
    if (rng.uniform() < 0.8) p = piles[static_cast<std::size_t>(rng.below(40))] + Vec3(0.1 * rng.normal(), 0.1 * rng.normal(), 0);
    t.add(rng.below(i), s, Control::Zero(2), p);
  }
  std::vector<Vec3> qs;
  for (int i = 0; i < 1024; ++i) qs.emplace_back(rng.uniform(-2, 22), rng.uniform(-2, 22), 0);
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(t.nearest(qs[i++ & 1023]));
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_NearestPiledUp)->Arg(10000)->Arg(100000);

void BM_Nearest(benchmark::State& st) {
  MotionTree& t = tree_10k();
  Rng rng(10);
  std::vector<Vec3> qs;
  for (int i = 0; i < 1024; ++i) qs.emplace_back(rng.uniform(-5, 25), rng.uniform(-5, 25), 0);
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(t.nearest(qs[i++ & 1023]));
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_Nearest);

}  // namespace
}  // namespace bowc
