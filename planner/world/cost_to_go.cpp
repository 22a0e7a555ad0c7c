#include "world/cost_to_go.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace bowc {

CostToGo::CostToGo(const World& world, const Vec3& target, double target_radius, double robot_radius, const Vec3* until,
                   bool strict, const std::function<bool()>& stop)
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
  // The grid is padded by one blocked cell on every side (its costs stay kUnreachable), so
  // that no step of the search needs a bounds check.
  const int fine[3] = {sdf.nx(), sdf.ny(), sdf.nz()};
  int inner[3];
  for (int a = 0; a < 3; ++a) {
    inner[a] = a < dim_ ? (fine[a] + k - 1) / k : 1;
    n_[a] = a < dim_ ? inner[a] + 2 : 1;
    origin_[a] = a < dim_ ? sdf.origin()[a] - cell_ : 0.0;
  }
  const int zp = dim_ == 3 ? 1 : 0;  // the padding's offset along z
  cost_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], kUnreachable);

  // Per cell, what a step into it costs per metre in units of 1/kFactorScale, negated where it
  // is blocked; 16 bits, since fresh memory is what a first plan pays for most. Read at the
  // fine cell at its centre, row by row: in the order the distance grid is laid out, so that
  // its reads stream (read in the search's order they were cache misses, and cost twice the
  // search itself).
  constexpr float kFactorScale = 10000.0f;  // factors up to 1 + kTightWeight fit in 16 bits
  static_assert(kFactorScale * (1.0f + static_cast<float>(kTightWeight)) < 32767.0f);
  std::vector<std::int16_t> factor(cost_.size(), static_cast<std::int16_t>(-kFactorScale));
  const float threshold = static_cast<float>(strict ? robot_radius + 0.5 * cell_ * std::sqrt(double(dim_)) : robot_radius - 0.5 * cell_);
  const Aabb& bounds = world.bounds();
  auto inside = [&](int a, int c) {
    const double x = origin_[a] + (c + 0.5) * cell_;
    return x >= bounds.min[a] && x <= bounds.max[a];
  };
  for (int z = 0; z < inner[2]; ++z) {
    const int fz = dim_ == 3 ? std::min(fine[2] - 1, z * k + k / 2) : 0;
    const bool in_z = dim_ < 3 || inside(2, z + zp);
    for (int y = 0; y < inner[1]; ++y) {
      const int fy = std::min(fine[1] - 1, y * k + k / 2);
      const bool in_yz = in_z && inside(1, y + 1);
      std::int16_t* row = &factor[index(1, y + 1, z + zp)];
      for (int x = 0; x < inner[0]; ++x) {
        const float sd = sdf.value(std::min(fine[0] - 1, x * k + k / 2), fy, fz);
        const auto f = static_cast<std::int16_t>(std::lround(kFactorScale * tightness_factor(sd - robot_radius, robot_radius)));
        row[x] = in_yz && inside(0, x + 1) && sd >= threshold ? f : static_cast<std::int16_t>(-f);
      }
    }
  }

  // The neighbour offsets and their lengths (per factor unit).
  struct Step {
    long offset;
    float length;
  };
  const long sx = 1, sy = n_[0], sz = static_cast<long>(n_[0]) * n_[1];
  std::vector<Step> steps;
  for (int dz = (dim_ == 3 ? -1 : 0); dz <= (dim_ == 3 ? 1 : 0); ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((dx || dy || dz) && std::abs(dx) + std::abs(dy) + std::abs(dz) <= 2)  // 3-D: 18, not 26 (the corners add little)
          steps.push_back({dx * sx + dy * sy + dz * sz,
                           static_cast<float>(cell_ * std::sqrt(double(dx * dx + dy * dy + dz * dz)) / kFactorScale)});

  // Dijkstra with a bucket queue (Dial's): buckets one cell wide, the shortest step, so every
  // entry of the bucket being drained is final (a step from it lands in a later bucket) and
  // no heap is needed. Entries made stale by a later improvement are skipped.
  const float inv_width = static_cast<float>(1.0 / cell_);
  auto bucket_of = [&](float c) { return static_cast<std::size_t>(c * inv_width); };
  std::vector<std::vector<std::uint32_t>> buckets(16);  // circular; the longest step spans < 16 buckets
  std::size_t first = 0;  // the bucket index of buckets[first % size]
  std::size_t pending = 0;
  auto push = [&](std::size_t i, float c) {
    buckets[bucket_of(c) % buckets.size()].push_back(static_cast<std::uint32_t>(i));
    ++pending;
  };

  // Seeds: passable cells whose centre is within the target region (or within a cell of it,
  // so that a target region smaller than a cell still has one).
  const double reach = target_radius + cell_;
  // Clamped to the grid before the cast: a radius of 1e308 must not overflow an int.
  const auto cell_index = [&](double v, int a) {
    const double i = std::floor((v - origin_[a]) / cell_);
    return static_cast<int>(std::min(std::max(i, 1.0), std::max(1.0, static_cast<double>(n_[a] - 2))));
  };
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = a < dim_ ? cell_index(target[a] - reach, a) : 0;
    hi[a] = a < dim_ ? cell_index(target[a] + reach, a) : 0;
  }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const std::size_t i = index(x, y, z);
        const double d = (centre(x, y, z) - target).norm();
        if (d > reach || factor[i] < 0) continue;
        const float c = static_cast<float>(std::max(0.0, d - target_radius));
        if (c < cost_[i]) {
          cost_[i] = c;
          push(i, c);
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

  std::vector<std::uint32_t> drain;
  while (pending > 0) {
    auto& bucket = buckets[first % buckets.size()];
    if (bucket.empty()) {
      ++first;
      continue;
    }
    if (static_cast<double>(first) * cell_ > stop_at) break;
    if (stop && stop()) {
      complete_ = false;
      break;
    }
    drain.swap(bucket);
    pending -= drain.size();
    for (const std::uint32_t i : drain) {
      const float c = cost_[i];
      if (bucket_of(c) != first) continue;  // stale: improved into an earlier bucket
      if (i == until_cell) stop_at = 1.3 * c + 1.0;
      for (const Step& st : steps) {
        const std::size_t j = static_cast<std::size_t>(static_cast<long>(i) + st.offset);
        const int f = factor[j];
        const float nc = c + st.length * static_cast<float>(f < 0 ? -f : f);
        if (nc >= cost_[j]) continue;
        cost_[j] = nc;
        // A blocked neighbour gets the cost but is not expanded: a robot hugging a wall may
        // stand where the grid says blocked, and should still read the way out.
        if (f > 0) push(j, nc);
      }
    }
    drain.clear();
  }
  // The padding read no cost: it is off the map.
  for (int z = 0; z < n_[2]; ++z)
    for (int y = 0; y < n_[1]; ++y) {
      const bool face = (dim_ == 3 && (z == 0 || z == n_[2] - 1)) || y == 0 || y == n_[1] - 1;
      for (int x = 0; x < n_[0]; x += face ? 1 : n_[0] - 1) cost_[index(x, y, z)] = kUnreachable;
    }
  for (std::size_t i = 0; i < cost_.size(); ++i) passable_ += factor[i] > 0 && cost_[i] < kUnreachable ? 1 : 0;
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
                                           double target_radius, double robot_radius, const std::optional<Vec3>& until,
                                           const std::function<bool()>& stop) {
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
  auto field = std::make_shared<const CostToGo>(*world, target, target_radius, robot_radius, until ? &*until : nullptr, false, stop);
  if (!field->complete()) return nullptr;
  std::lock_guard lock(mutex);
  if (cache.size() >= kKeep) cache.erase(cache.begin());
  cache.push_back({world, target, target_radius, robot_radius, until, field});
  return field;
}

}  // namespace bowc
