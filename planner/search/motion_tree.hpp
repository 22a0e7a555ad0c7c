#pragma once
// A tree of states joined by single control steps, with a spatial hash on position.
//
// Forward tree:  node = step(parent, control)   (the root is the start state)
// Backward tree: parent = step(node, control)   (the root is at rest in the goal region)
// so in both, following parents walks toward the root and the controls read in that order
// (backward) or reversed (forward) are a forward-time control sequence.
//
// Two hashes on position: fine cells of one robot radius (as in the paper) answer "which
// nodes are near this position" for connection queries in O(1); coarse cells serve
// nearest(), a ring search that stops once no unvisited ring can hold anything nearer, so
// tree growth does not scan 100k-node trees linearly. A coarse cell that fills up (trees
// pile up along walls) is split into buckets, and buckets that cannot hold anything nearer
// than the best so far are skipped. Nodes whose windows keep failing
// (pressed against a wall) are retired from nearest() so that samples stop picking them.
// Other workers read a tree while its owner grows it: the owner takes the lock exclusively
// only to append.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <shared_mutex>
#include <unordered_map>
#include <type_traits>
#include <vector>

#include "plan/direction.hpp"
#include "util/types.hpp"

namespace bowc {

struct TreeNode {
  State state;
  Control control;  // see the header comment; empty for the root
  int parent = -1;
  int depth = 0;    // steps from the root
};

class MotionTree {
 public:
  // cell_size: the fine hash's cell; coarse_cell: nearest()'s cells (0: max(1 m, 6 cells)).
  MotionTree(Direction direction, double cell_size, int dimension, double coarse_cell = 0.0);

  Direction direction() const { return direction_; }
  // Empties the tree and makes it grow in `direction` from its next root (under its lock:
  // other workers may be reading it).
  void reset(Direction direction);
  int add_root(const State& s, const Vec3& position);
  int add(int parent, const State& s, const Control& u, const Vec3& position);

  // At most this many nodes per fine cell take part in nearest()/nearest_by() (0: all; the
  // root always does); every node stays in the tree and in for_each_near(). A tree piling up
  // in a room otherwise makes nearest() scan ten thousand nodes per coarse cell.
  // Beyond those n, a cell admits up to per_heading more per 45-degree facet of the heading
  // state[heading_index] (0: none), so that a cell full of nodes driving along a wall still
  // takes one facing its gap (docs/MEASUREMENTS.md, "Room for other headings").
  void set_selectable_per_cell(int n, int per_heading = 0, int heading_index = -1) {
    selectable_per_cell_ = n;
    per_heading_ = heading_index >= 0 ? per_heading : 0;
    heading_index_ = heading_index;
  }

  int size() const { return static_cast<int>(nodes_.size()); }
  const TreeNode& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  const Vec3& position(int i) const { return positions_[static_cast<std::size_t>(i)]; }

  // The node whose position is nearest p (Euclidean), among those not retired. -1 if none.
  int nearest(const Vec3& p) const;
  // The node minimising cost(i, d) among those not retired, where d is node i's Euclidean
  // distance to p and cost(i, d) >= d (so the same ring search stays exact). -1 if none.
  // Cars use it to prefer nodes that face the target (search/bowconnect.cpp).
  template <class Cost>
  int nearest_by(const Vec3& p, Cost&& cost) const;
  // Records a failed window from node i; after kMaxFailures it is no longer nearest().
  void record_failure(int i);
  // Whether node i may start a window: within its cell's cap and not retired.
  bool selectable(int i) const {
    return selectable_[static_cast<std::size_t>(i)] && failures_[static_cast<std::size_t>(i)] < kMaxFailures;
  }
  static constexpr int kMaxFailures = 3;
  // Calls f(index) for every node in the cells within `cells` of p's cell (3x3 or 3x3x3 for 1),
  // ring by ring outwards; an f returning bool stops the scan by returning false.
  template <class F>
  void for_each_near(const Vec3& p, int cells, F&& f) const;

  // Forward-time controls from the root to node i (forward tree), or from node i to the
  // root (backward tree).
  std::vector<Control> controls_along(int i) const;
  // The states in the same order (the root last for a backward tree).
  std::vector<State> states_along(int i) const;

  std::shared_mutex& mutex() const { return mutex_; }

 private:
  std::uint64_t key(int cx, int cy, int cz) const;
  void cell_of(const Vec3& p, int& cx, int& cy, int& cz) const;
  void coarse_of(const Vec3& p, int c[3]) const;
  // The selectable nodes in rings (Chebyshev shells of coarse cells) around p's cell, nearest
  // rings first: visit(i) for each, until stop(bound) is true, where bound is how far (m)
  // every node of the coming ring is at least. Shared by nearest() and nearest_by().
  template <class Visit, class Stop>
  void scan_rings(const Vec3& p, Visit&& visit, Stop&& stop) const;

  Direction direction_;
  double inv_cell_;
  int dimension_;
  std::vector<TreeNode> nodes_;
  std::vector<Vec3> positions_;
  std::unordered_map<std::uint64_t, std::vector<int>> hash_;
  double coarse_cell_, inv_coarse_;
  // A coarse cell's selectable nodes: a plain list until it holds kSplitAt, then one bucket
  // per sub-cell (sub_per_axis() per axis).
  struct CoarseCell {
    std::vector<int> nodes;
    std::vector<std::vector<int>> buckets;
  };
  static constexpr int kSplitAt = 96;
  int sub_per_axis() const { return dimension_ == 3 ? 4 : 8; }
  int bucket_of(const Vec3& p, const int c[3]) const;
  void add_to_coarse(int idx, const Vec3& p, const int c[3]);
  std::unordered_map<std::uint64_t, CoarseCell> coarse_;
  int coarse_lo_[3] = {0, 0, 0}, coarse_hi_[3] = {-1, -1, -1};  // occupied coarse-cell box
  std::vector<std::uint8_t> failures_;
  std::vector<std::uint8_t> selectable_;  // within its cell's cap when added
  int selectable_per_cell_ = 0;
  int per_heading_ = 0, heading_index_ = -1;
  static constexpr int kHeadingFacets = 8;
  // Per fine cell: how many nodes past the cap each heading facet has made selectable.
  std::unordered_map<std::uint64_t, std::array<std::uint8_t, kHeadingFacets>> facet_extra_;
  mutable std::shared_mutex mutex_;
};

template <class F>
void MotionTree::for_each_near(const Vec3& p, int cells, F&& f) const {
  int cx, cy, cz;
  cell_of(p, cx, cy, cz);
  // Ring by ring outwards (Chebyshev distance r in cells), so that a caller stopping early
  // (f returning false) has seen the nearest cells first.
  for (int r = 0; r <= cells; ++r) {
    const int zr = dimension_ == 3 ? r : 0;
    for (int dz = -zr; dz <= zr; ++dz)
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
          auto it = hash_.find(key(cx + dx, cy + dy, cz + dz));
          if (it == hash_.end()) continue;
          for (int i : it->second) {
            if constexpr (std::is_same_v<decltype(f(i)), bool>) {
              if (!f(i)) return;
            } else {
              f(i);
            }
          }
        }
  }
}

template <class Visit, class Stop>
void MotionTree::scan_rings(const Vec3& p, Visit&& visit, Stop&& stop) const {
  int c[3];
  coarse_of(p, c);
  // A cell in ring r is at least (r - 1) cells from p; the occupied box bounds how far rings
  // need to go at all.
  int rmax = 0;
  for (int i = 0; i < dimension_; ++i)
    rmax = std::max({rmax, std::abs(coarse_lo_[i] - c[i]), std::abs(coarse_hi_[i] - c[i])});
  const int k = sub_per_axis();
  const double sub_cell = coarse_cell_ / k;
  // The distance from p to a box (0 inside), less a hair for rounding: a box that far or
  // farther is skipped when stop() says nothing there can beat the best so far.
  auto box_distance = [&](const double lo[3], double size) {
    double d2 = 0.0;
    for (int a = 0; a < dimension_; ++a) {
      const double g = p[a] < lo[a] ? lo[a] - p[a] : (p[a] > lo[a] + size ? p[a] - lo[a] - size : 0.0);
      d2 += g * g;
    }
    return d2 > 0.0 ? std::sqrt(d2) - 1e-9 : 0.0;
  };
  auto scan = [&](int x, int y, int z) {
    auto it = coarse_.find(key(x, y, z));
    if (it == coarse_.end()) return;
    const CoarseCell& cell = it->second;
    const int cc[3] = {x, y, z};
    const double cell_lo[3] = {x * coarse_cell_, y * coarse_cell_, z * coarse_cell_};
    if (stop(box_distance(cell_lo, coarse_cell_))) return;
    if (cell.buckets.empty()) {
      for (int i : cell.nodes)
        if (failures_[static_cast<std::size_t>(i)] < kMaxFailures) visit(i);
      return;
    }
    const int kz = dimension_ == 3 ? k : 1;
    auto visit_bucket = [&](int bi) {
      const auto& b = cell.buckets[static_cast<std::size_t>(bi)];
      if (b.empty()) return;
      const int bx = bi % k, by = (bi / k) % k, bz = bi / (k * k);
      const double lo[3] = {cell_lo[0] + bx * sub_cell, cell_lo[1] + by * sub_cell, cell_lo[2] + bz * sub_cell};
      if (stop(box_distance(lo, sub_cell))) return;
      for (int i : b)
        if (failures_[static_cast<std::size_t>(i)] < kMaxFailures) visit(i);
    };
    // The bucket p falls in (or is nearest to) first, so that the rest can be pruned.
    const int first = bucket_of(p, cc);
    visit_bucket(first);
    for (int bi = 0; bi < k * k * kz; ++bi)
      if (bi != first) visit_bucket(bi);
  };
  const bool is3 = dimension_ == 3;
  for (int r = 0; r <= rmax; ++r) {
    if (stop((r - 1) * coarse_cell_)) break;
    const int zr = is3 ? r : 0;
    for (int dz = -zr; dz <= zr; ++dz)
      for (int dy = -r; dy <= r; ++dy) {
        const bool shell = std::abs(dz) == r || std::abs(dy) == r;
        if (shell) {
          for (int dx = -r; dx <= r; ++dx) scan(c[0] + dx, c[1] + dy, c[2] + dz);
        } else {
          scan(c[0] - r, c[1] + dy, c[2] + dz);
          if (r > 0) scan(c[0] + r, c[1] + dy, c[2] + dz);
        }
      }
  }
}

template <class Cost>
int MotionTree::nearest_by(const Vec3& p, Cost&& cost) const {
  if (nodes_.empty()) return -1;
  int best = -1;
  double bc = std::numeric_limits<double>::infinity();
  scan_rings(
      p,
      [&](int i) {
        const double d = (positions_[static_cast<std::size_t>(i)] - p).norm();
        if (d >= bc) return;  // cost >= d: cannot win
        const double k = cost(i, d);
        if (k < bc) {
          bc = k;
          best = i;
        }
      },
      [&](double bound) { return best >= 0 && bound > bc; });  // every cost there exceeds bc
  return best;
}

}  // namespace bowc
