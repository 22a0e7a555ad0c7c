#include "world/sdf_builder.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace bowc {
namespace {

// Runs body(k) for k in [0, n) on all cores; rows are independent cells, so no locking.
template <typename F>
void parallel_rows(int n, std::size_t work, F&& body) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const unsigned threads = work < 200'000 ? 1u : std::min<unsigned>(hw, static_cast<unsigned>(n));
  if (threads <= 1) {
    for (int k = 0; k < n; ++k) body(k);
    return;
  }
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int k; (k = next.fetch_add(1)) < n;) body(k);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

// The cells (inclusive ranges) within `band` of an obstacle's box; false when none are.
bool band_cells(const SdfLayout& L, const Aabb& box, double band, int lo[3], int hi[3]) {
  for (int a = 0; a < 3; ++a) lo[a] = hi[a] = 0;
  for (int a = 0; a < L.dimension; ++a) {
    const double l = (box.min[a] - band - L.origin[a]) / L.resolution - 0.5;
    const double h = (box.max[a] + band - L.origin[a]) / L.resolution - 0.5;
    // Compared before the casts: a box far off the grid has bounds no int holds.
    const double lo_cell = std::max(0.0, std::ceil(l)), hi_cell = std::min(double(L.n[a] - 1), std::floor(h));
    if (!(lo_cell <= hi_cell)) return false;
    lo[a] = static_cast<int>(lo_cell);
    hi[a] = static_cast<int>(hi_cell);
  }
  return true;
}

}  // namespace

double sdf_build_work(const SdfLayout& L, const std::vector<const ExactGeometry*>& obstacles, double band) {
  double work = static_cast<double>(L.n[0]) * L.n[1] * L.n[2];
  for (const ExactGeometry* obs : obstacles) {
    int lo[3], hi[3];
    if (!band_cells(L, obs->bounds(), band, lo, hi)) continue;
    work += obs->evaluation_cost() * (hi[0] - lo[0] + 1.0) * (hi[1] - lo[1] + 1.0) * (hi[2] - lo[2] + 1.0);
  }
  return work;
}

std::unique_ptr<SdfGrid> build_sdf(const SdfLayout& L, const ExactGeometry& walls,
                                   const std::vector<const ExactGeometry*>& obstacles,
                                   const std::vector<double>* exact_layer, double band) {
  auto grid = std::make_unique<SdfGrid>(L.dimension, L.origin, L.resolution, L.n[0], L.n[1], L.n[2]);
  SdfGrid& g = *grid;
  const int nx = L.n[0], ny = L.n[1], nz = L.n[2];
  // Rows are (j, k) pairs: plenty of them for load balancing in 2-D and 3-D alike.
  parallel_rows(ny * nz, g.cell_count(), [&](int row) {
    const int j = row % ny, k = row / ny;
    for (int i = 0; i < nx; ++i) {
      const std::size_t idx = g.index(i, j, k);
      double v = std::min(band, walls.signed_distance(g.centre(i, j, k)));
      if (exact_layer) v = std::min(v, (*exact_layer)[idx]);
      g.set(idx, v);
    }
  });
  for (const ExactGeometry* obs : obstacles) {
    int lo[3], hi[3];  // inclusive cell ranges
    if (!band_cells(L, obs->bounds(), band, lo, hi)) continue;
    const int rows_y = hi[1] - lo[1] + 1, rows_z = hi[2] - lo[2] + 1;
    const std::size_t work = static_cast<std::size_t>(hi[0] - lo[0] + 1) * rows_y * rows_z;
    parallel_rows(rows_y * rows_z, work, [&](int row) {
      const int j = lo[1] + row % rows_y, k = lo[2] + row / rows_y;
      for (int i = lo[0]; i <= hi[0]; ++i) g.lower_to(g.index(i, j, k), obs->signed_distance(g.centre(i, j, k)));
    });
  }
  g.set_cap(sdf_round_down(band));
  return grid;
}

}  // namespace bowc
