#include "world/cost_to_go.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace bowc {

CostToGo::CostToGo(const World& world, const Vec3& target, double target_radius, double robot_radius, const Vec3* until,
                   bool strict)
    : dim_(world.dimension()) {
  const SdfGrid& sdf = world.sdf();
  // An odd number of distance-grid cells per cost cell, so that its centre is a fine cell's
  // own: about half a robot radius (a robot radius in 3-D), but no more cells than a budget
  // (a map much larger than its robot would otherwise cost more than the planning).
  double volume = 1.0;
  for (int a = 0; a < dim_; ++a) volume *= world.bounds().max[a] - world.bounds().min[a];
  const double budget = dim_ == 3 ? 12000.0 : 40000.0;
  const double want = std::max((dim_ == 3 ? 1.0 : 0.5) * robot_radius, std::pow(volume / budget, 1.0 / dim_));
  int k = std::max(1, static_cast<int>(std::lround(want / sdf.resolution())));
  if (k % 2 == 0) ++k;
  cell_ = k * sdf.resolution();
  origin_ = sdf.origin();
  const int fine[3] = {sdf.nx(), sdf.ny(), sdf.nz()};
  for (int a = 0; a < 3; ++a) n_[a] = a < dim_ ? (fine[a] + k - 1) / k : 1;
  cost_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], kUnreachable);

  // Whether a cell is passable, read at the fine cell at its centre, when the search first
  // reaches it: cells beyond where it stops are never read (the distance grid is large, and
  // its reads are cache misses).
  std::vector<std::uint8_t> known(cost_.size(), 0);  // 0 unknown, 1 passable, 2 blocked
  std::vector<float> factor(cost_.size(), 1.0f);     // what a step into the cell costs per metre
  const float threshold = static_cast<float>(strict ? robot_radius + 0.5 * cell_ * std::sqrt(double(dim_)) : robot_radius - 0.5 * cell_);
  const Aabb& bounds = world.bounds();
  auto open = [&](int x, int y, int z, std::size_t i) {
    if (known[i]) return known[i] == 1;
    const int fx = std::min(fine[0] - 1, x * k + k / 2), fy = std::min(fine[1] - 1, y * k + k / 2);
    const int fz = dim_ == 3 ? std::min(fine[2] - 1, z * k + k / 2) : 0;
    const Vec3 c = centre(x, y, z);
    bool inside = true;
    for (int a = 0; a < dim_; ++a) inside = inside && c[a] >= bounds.min[a] && c[a] <= bounds.max[a];
    const float sd = sdf.value(fx, fy, fz);
    const bool ok = inside && sd >= threshold;
    known[i] = ok ? 1 : 2;
    factor[i] = static_cast<float>(tightness_factor(sd - robot_radius, robot_radius));
    passable_ += ok ? 1 : 0;
    return ok;
  };

  // The neighbour offsets and their lengths.
  struct Step {
    int dx, dy, dz;
    float length;
  };
  std::vector<Step> steps;
  for (int dz = (dim_ == 3 ? -1 : 0); dz <= (dim_ == 3 ? 1 : 0); ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((dx || dy || dz) && std::abs(dx) + std::abs(dy) + std::abs(dz) <= 2)  // 3-D: 18, not 26 (the corners add little)
          steps.push_back({dx, dy, dz, static_cast<float>(cell_ * std::sqrt(double(dx * dx + dy * dy + dz * dz)))});

  // Dijkstra with a bucket queue (Dial's): buckets one cell wide, the shortest step, so every
  // entry of the bucket being drained is final (a step from it lands in a later bucket) and
  // no heap is needed. Entries made stale by a later improvement are skipped.
  const double width = cell_;
  std::vector<std::vector<std::uint32_t>> buckets(16);  // circular; the longest step spans < 16 buckets
  std::size_t first = 0;  // the bucket index of buckets[first % size]
  std::size_t pending = 0;
  auto push = [&](std::uint32_t i, float c) {
    buckets[static_cast<std::size_t>(c / width) % buckets.size()].push_back(i);
    ++pending;
  };

  // Seeds: passable cells whose centre is within the target region (or within a cell of it,
  // so that a target region smaller than a cell still has one).
  const double reach = target_radius + cell_;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = a < dim_ ? std::max(0, static_cast<int>(std::floor((target[a] - reach - origin_[a]) / cell_))) : 0;
    hi[a] = a < dim_ ? std::min(n_[a] - 1, static_cast<int>(std::floor((target[a] + reach - origin_[a]) / cell_))) : 0;
  }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const std::size_t i = index(x, y, z);
        const double d = (centre(x, y, z) - target).norm();
        if (d > reach || !open(x, y, z, i)) continue;
        const float c = static_cast<float>(std::max(0.0, d - target_radius));
        if (c < cost_[i]) {
          cost_[i] = c;
          push(static_cast<std::uint32_t>(i), c);
        }
      }

  // Where to stop: once `until`'s cell is settled at cost C, at 1.3 C + 1 m; farther cells
  // keep kUnreachable (no advice) or the length of some path found to them (an upper bound).
  std::size_t until_cell = SIZE_MAX;
  if (until) {
    int c[3];
    if (cell_of(*until, c)) until_cell = index(c[0], c[1], c[2]);
  }
  double stop_at = std::numeric_limits<double>::infinity();

  const long sx = 1, sy = n_[0], sz = static_cast<long>(n_[0]) * n_[1];
  std::vector<std::uint32_t> drain;
  while (pending > 0) {
    auto& bucket = buckets[first % buckets.size()];
    if (bucket.empty()) {
      ++first;
      continue;
    }
    if (static_cast<double>(first) * width > stop_at) break;
    drain.swap(bucket);
    pending -= drain.size();
    for (const std::uint32_t i : drain) {
      const float c = cost_[i];
      if (static_cast<std::size_t>(c / width) != first) continue;  // stale: improved into an earlier bucket
      if (i == until_cell) stop_at = 1.3 * c + 1.0;
      const int x = static_cast<int>(i % n_[0]), y = static_cast<int>((i / n_[0]) % n_[1]), z = static_cast<int>(i / sz);
      for (const Step& st : steps) {
        const int X = x + st.dx, Y = y + st.dy, Z = z + st.dz;
        if (X < 0 || Y < 0 || Z < 0 || X >= n_[0] || Y >= n_[1] || Z >= n_[2]) continue;
        const std::size_t j = static_cast<std::size_t>(static_cast<long>(i) + st.dx * sx + st.dy * sy + st.dz * sz);
        const bool passable = open(X, Y, Z, j);
        const float nc = c + st.length * factor[j];
        if (nc >= cost_[j]) continue;
        cost_[j] = nc;
        // A blocked neighbour gets the cost but is not expanded: a robot hugging a wall may
        // stand where the grid says blocked, and should still read the way out.
        if (passable) push(static_cast<std::uint32_t>(j), nc);
      }
    }
    drain.clear();
  }
}

Vec3 CostToGo::centre(int i, int j, int k) const {
  return {origin_[0] + (i + 0.5) * cell_, origin_[1] + (j + 0.5) * cell_, dim_ == 3 ? origin_[2] + (k + 0.5) * cell_ : 0.0};
}

bool CostToGo::cell_of(const Vec3& p, int c[3]) const {
  for (int a = 0; a < 3; ++a) {
    if (a >= dim_) {
      c[a] = 0;
      continue;
    }
    c[a] = static_cast<int>(std::floor((p[a] - origin_[a]) / cell_));
    if (c[a] < 0 || c[a] >= n_[a]) return false;
  }
  return true;
}

double CostToGo::at(const Vec3& p) const {
  // Multilinear between the centres around p, over the reachable ones (weights renormalised);
  // the nearest cell's value where none of them is reachable but that one.
  double f[3];
  int base[3];
  for (int a = 0; a < 3; ++a) {
    if (a >= dim_) {
      base[a] = 0;
      f[a] = 0.0;
      continue;
    }
    const double u = (p[a] - origin_[a]) / cell_ - 0.5;
    base[a] = static_cast<int>(std::floor(u));
    f[a] = u - base[a];
  }
  double sum = 0.0, weight = 0.0;
  const int corners = dim_ == 3 ? 8 : 4;
  for (int k = 0; k < corners; ++k) {
    int c[3] = {0, 0, 0};
    double w = 1.0;
    bool ok = true;
    for (int a = 0; a < dim_; ++a) {
      const int bit = (k >> a) & 1;
      c[a] = base[a] + bit;
      ok = ok && c[a] >= 0 && c[a] < n_[a];
      w *= bit ? f[a] : 1.0 - f[a];
    }
    if (dim_ == 2) c[2] = 0;
    if (!ok) continue;
    const float v = cost_[index(c[0], c[1], c[2])];
    if (v == kUnreachable || w <= 0.0) continue;
    sum += w * v;
    weight += w;
  }
  if (weight <= 0.0) return kUnreachable;
  return sum / weight;
}

Vec3 CostToGo::ahead(const Vec3& p, double distance) const {
  int c[3];
  if (!cell_of(p, c)) return p;
  const int zr = dim_ == 3 ? 1 : 0;
  double walked = 0.0;
  while (walked < distance) {
    const float here = cost_[index(c[0], c[1], c[2])];
    if (here == kUnreachable || here <= 0.0f) break;
    int best[3] = {c[0], c[1], c[2]};
    float best_cost = here;
    double best_len = 0.0;
    for (int dz = -zr; dz <= zr; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int X = c[0] + dx, Y = c[1] + dy, Z = c[2] + dz;
          if ((!dx && !dy && !dz) || X < 0 || Y < 0 || Z < 0 || X >= n_[0] || Y >= n_[1] || Z >= n_[2]) continue;
          const float v = cost_[index(X, Y, Z)];
          if (v < best_cost) {
            best_cost = v;
            best[0] = X, best[1] = Y, best[2] = Z;
            best_len = cell_ * std::sqrt(double(dx * dx + dy * dy + dz * dz));
          }
        }
    if (best_len == 0.0) break;  // a local minimum: the target region
    c[0] = best[0], c[1] = best[1], c[2] = best[2];
    walked += best_len;
  }
  return centre(c[0], c[1], c[2]);
}

namespace {

struct CacheEntry {
  std::weak_ptr<const World> world;
  Vec3 target;
  double target_radius, robot_radius;
  std::optional<Vec3> until;
  std::shared_ptr<const CostToGo> field;
};

}  // namespace

std::shared_ptr<const CostToGo> cost_to_go(const std::shared_ptr<const World>& world, const Vec3& target,
                                           double target_radius, double robot_radius, const std::optional<Vec3>& until) {
  static std::mutex mutex;
  static std::vector<CacheEntry> cache;  // a few fields: the maps and goals of recent problems
  constexpr std::size_t kKeep = 16;
  {
    std::lock_guard lock(mutex);
    std::erase_if(cache, [](const CacheEntry& e) { return e.world.expired(); });
    for (const auto& e : cache)
      if (e.world.lock() == world && e.target == target && e.target_radius == target_radius && e.robot_radius == robot_radius &&
          e.until == until)
        return e.field;
  }
  auto field = std::make_shared<const CostToGo>(*world, target, target_radius, robot_radius, until ? &*until : nullptr);
  std::lock_guard lock(mutex);
  if (cache.size() >= kKeep) cache.erase(cache.begin());
  cache.push_back({world, target, target_radius, robot_radius, until, field});
  return field;
}

}  // namespace bowc
