// World query speed: the fast clearance lookup (target >= 50 M queries/s/core on a 2-D
// grid), the exact fallback, and motion_free on 0.1 m segments. Query points are drawn
// before the timed loop; each iteration runs a batch so the loop's own cost is negligible.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <random>

#include <nlohmann/json.hpp>

#include "io/map_loader.hpp"

namespace bowc {
namespace {

namespace fs = std::filesystem;
constexpr int kBatch = 4096;

// bugtrap from ../shared/paper-maps when present, else a synthetic 2-D map of the same
// size with random discs and boxes.
const World& map_2d() {
  static const std::unique_ptr<World> w = [] {
    const fs::path paper = fs::path(BOWC_SOURCE_DIR).parent_path() / "shared" / "paper-maps" / "bugtrap.yaml";
    if (fs::exists(paper)) return std::make_unique<World>(load_map_file(paper));
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> x(-17, -1), y(-19, -1), r(0.2, 0.8);
    nlohmann::json j = {{"name", "synthetic-2d"}, {"bounds", {{"min", {-18, -20}}, {"max", {0, 0}}}}};
    for (int i = 0; i < 60; ++i) {
      j["obstacles"].push_back({{"type", "circle"}, {"center", {x(rng), y(rng)}}, {"radius", r(rng)}});
      const double a = x(rng), b = y(rng);
      j["obstacles"].push_back({{"type", "rect"}, {"min", {a, b}}, {"max", {a + r(rng), b + r(rng)}}});
    }
    return std::make_unique<World>(load_map_json(j, fs::temp_directory_path()));
  }();
  return *w;
}

// 20 m x 20 m x 5 m with 40 boxes and 40 spheres.
const World& map_3d() {
  static const std::unique_ptr<World> w = [] {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> x(1, 19), z(0.5, 4.5), r(0.2, 1.0);
    nlohmann::json j = {{"name", "synthetic-3d"}, {"dimension", 3},
                        {"bounds", {{"min", {0, 0, 0}}, {"max", {20, 20, 5}}}}};
    for (int i = 0; i < 40; ++i) {
      j["obstacles"].push_back({{"type", "sphere"}, {"center", {x(rng), x(rng), z(rng)}}, {"radius", r(rng)}});
      const double a = x(rng), b = x(rng), c = z(rng) - 0.5;
      j["obstacles"].push_back({{"type", "box"}, {"min", {a, b, c}}, {"max", {a + r(rng), b + r(rng), c + r(rng)}}});
    }
    return std::make_unique<World>(load_map_json(j, fs::temp_directory_path()));
  }();
  return *w;
}

std::vector<Vec3> random_points(const World& w, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> pts(n);
  std::uniform_real_distribution<double> u(0, 1);
  const Vec3 lo = w.bounds().min, hi = w.bounds().max;
  for (auto& p : pts) {
    p = lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    if (w.dimension() == 2) p.z() = 0;
  }
  return pts;
}

// Rollout-like query streams: random walks with 5 cm steps, the access pattern of a planner
// (uniform random points measure the memory system instead, once the grid outgrows the cache).
std::vector<Vec3> walk_points(const World& w, std::size_t n, unsigned seed) {
  std::vector<Vec3> pts = random_points(w, n / 64, seed);
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> g(0.0, 0.05 / std::sqrt(3.0));
  std::vector<Vec3> out;
  for (const Vec3& start : pts) {
    Vec3 p = start;
    for (int k = 0; k < 64; ++k) {
      p += Vec3(g(rng), g(rng), w.dimension() == 3 ? g(rng) : 0.0);
      out.push_back(p);
    }
  }
  return out;
}

void run_clearance(benchmark::State& state, const World& w, bool coherent) {
  const std::vector<Vec3> pts = coherent ? walk_points(w, 1 << 20, 3) : random_points(w, 1 << 20, 3);
  std::size_t i = 0;
  for (auto _ : state) {
    double sum = 0;
    for (int k = 0; k < kBatch; ++k) sum += w.clearance(pts[(i + k) & (pts.size() - 1)]);
    i += kBatch;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.SetLabel(w.name());
}

void BM_Clearance2d(benchmark::State& state) { run_clearance(state, map_2d(), state.range(0) != 0); }
void BM_Clearance3d(benchmark::State& state) { run_clearance(state, map_3d(), state.range(0) != 0); }

void BM_ClearanceExact2d(benchmark::State& state) {
  const World& w = map_2d();
  const std::vector<Vec3> pts = random_points(w, 1 << 14, 4);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(w.clearance_exact(pts[i++ & (pts.size() - 1)]));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(w.name());
}

// 0.1 m segments from random points in the map, random headings; the radius is bugtrap's
// robot. Reports the share accepted, since rejections are cheap and acceptances are not.
void run_motion(benchmark::State& state, const World& w, double r) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<Vec3> starts = random_points(w, 1 << 14, 6);
  std::vector<Vec3> ends(starts.size());
  for (std::size_t k = 0; k < starts.size(); ++k) {
    Vec3 d(u(rng), u(rng), w.dimension() == 3 ? u(rng) : 0.0);
    ends[k] = starts[k] + 0.1 * d.normalized();
  }
  std::size_t i = 0, accepted = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (starts.size() - 1);
    const bool ok = w.motion_free(starts[k], ends[k], r);
    accepted += ok;
    benchmark::DoNotOptimize(ok);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["accepted"] = benchmark::Counter(double(accepted) / double(std::max<std::size_t>(i, 1)));
  state.SetLabel(w.name());
}

void BM_MotionFree2d(benchmark::State& state) { run_motion(state, map_2d(), 0.3375); }
void BM_MotionFree3d(benchmark::State& state) { run_motion(state, map_3d(), 0.3); }

void BM_LoadMap(benchmark::State& state) {
  const fs::path dir = fs::path(BOWC_SOURCE_DIR).parent_path() / "shared" / "paper-maps";
  const fs::path file = dir / (state.range(0) == 0 ? "bugtrap.yaml" : "narrow-passage-2.yaml");
  if (!fs::exists(file)) {
    state.SkipWithError("paper maps not present");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(load_map_file(file).cell_count());
  state.SetLabel(file.stem().string());
}

// Arg 0: uniform random points; 1: random walks.
BENCHMARK(BM_Clearance2d)->Arg(0)->Arg(1);
BENCHMARK(BM_Clearance3d)->Arg(0)->Arg(1);
BENCHMARK(BM_ClearanceExact2d);
BENCHMARK(BM_MotionFree2d);
BENCHMARK(BM_MotionFree3d);
BENCHMARK(BM_LoadMap)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bowc
