#include "search/motion_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "util/heading_bin.hpp"

namespace bowc {

MotionTree::MotionTree(Direction direction, double cell_size, int dimension, double coarse_cell)
    : direction_(direction),
      inv_cell_(1.0 / cell_size),
      dimension_(dimension),
      coarse_cell_(coarse_cell > 0.0 ? coarse_cell : std::max(1.0, 6.0 * cell_size)),
      inv_coarse_(1.0 / coarse_cell_) {}

void MotionTree::coarse_of(const Vec3& p, int c[3]) const {
  for (int i = 0; i < 3; ++i) c[i] = i < dimension_ ? static_cast<int>(std::floor(p[i] * inv_coarse_)) : 0;
}

void MotionTree::record_failure(int i) {
  auto& f = failures_[static_cast<std::size_t>(i)];
  if (f < 255) ++f;
}

void MotionTree::cell_of(const Vec3& p, int& cx, int& cy, int& cz) const {
  cx = static_cast<int>(std::floor(p[0] * inv_cell_));
  cy = static_cast<int>(std::floor(p[1] * inv_cell_));
  cz = dimension_ == 3 ? static_cast<int>(std::floor(p[2] * inv_cell_)) : 0;
}

std::uint64_t MotionTree::key(int cx, int cy, int cz) const {
  // 21 bits per axis (offset to unsigned): +-1M cells, far beyond any map we accept.
  auto b = [](int c) { return static_cast<std::uint64_t>(c + (1 << 20)) & 0x1FFFFF; };
  return b(cx) | (b(cy) << 21) | (b(cz) << 42);
}

void MotionTree::reset(Direction direction) {
  std::unique_lock lock(mutex_);
  direction_ = direction;
  nodes_.clear();
  positions_.clear();
  hash_.clear();
  coarse_.clear();
  failures_.clear();
  selectable_.clear();
  facet_extra_.clear();
  for (int i = 0; i < 3; ++i) coarse_lo_[i] = 0, coarse_hi_[i] = -1;
}

int MotionTree::add_root(const State& s, const Vec3& position) {
  return add(-1, s, Control(), position);
}

int MotionTree::add(int parent, const State& s, const Control& u, const Vec3& position) {
  const int idx = size();
  TreeNode n;
  n.state = s;
  n.control = u;
  n.parent = parent;
  n.depth = parent < 0 ? 0 : node(parent).depth + 1;
  int cx, cy, cz;
  cell_of(position, cx, cy, cz);
  int c[3];
  coarse_of(position, c);
  std::unique_lock lock(mutex_);
  nodes_.push_back(n);
  positions_.push_back(position);
  failures_.push_back(0);
  const std::uint64_t cell = key(cx, cy, cz);
  auto& fine = hash_[cell];
  fine.push_back(idx);
  bool selectable = selectable_per_cell_ <= 0 || idx == 0 || static_cast<int>(fine.size()) <= selectable_per_cell_;
  if (!selectable && per_heading_ > 0) {
    const int f = heading_bin(s[heading_index_], kHeadingFacets);
    auto& extra = facet_extra_[cell][static_cast<std::size_t>(f)];  // value-initialised: zeros
    if (extra < per_heading_) {
      ++extra;
      selectable = true;
    }
  }
  selectable_.push_back(selectable ? 1 : 0);
  if (selectable) add_to_coarse(idx, position, c);
  for (int i = 0; i < 3; ++i) {
    if (idx == 0 || c[i] < coarse_lo_[i]) coarse_lo_[i] = c[i];
    if (idx == 0 || c[i] > coarse_hi_[i]) coarse_hi_[i] = c[i];
  }
  return idx;
}

int MotionTree::bucket_of(const Vec3& p, const int c[3]) const {
  const int k = sub_per_axis();
  int b[3] = {0, 0, 0};
  for (int a = 0; a < dimension_; ++a)
    b[a] = std::clamp(static_cast<int>(std::floor((p[a] * inv_coarse_ - c[a]) * k)), 0, k - 1);
  return (b[2] * k + b[1]) * k + b[0];
}

void MotionTree::add_to_coarse(int idx, const Vec3& p, const int c[3]) {
  CoarseCell& cell = coarse_[key(c[0], c[1], c[2])];
  if (!cell.buckets.empty()) {
    cell.buckets[static_cast<std::size_t>(bucket_of(p, c))].push_back(idx);
    return;
  }
  cell.nodes.push_back(idx);
  if (static_cast<int>(cell.nodes.size()) < kSplitAt) return;
  const int k = sub_per_axis();
  cell.buckets.resize(static_cast<std::size_t>(dimension_ == 3 ? k * k * k : k * k));
  for (int i : cell.nodes)
    cell.buckets[static_cast<std::size_t>(bucket_of(positions_[static_cast<std::size_t>(i)], c))].push_back(i);
  cell.nodes.clear();
  cell.nodes.shrink_to_fit();
}

int MotionTree::nearest(const Vec3& p) const {
  if (nodes_.empty()) return -1;
  // Squared distances here: nearest_by's cost needs the distance itself, this needs no sqrt
  // per node (13% of the query, BM_Nearest).
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  scan_rings(
      p,
      [&](int i) {
        const double d = (positions_[static_cast<std::size_t>(i)] - p).squaredNorm();
        if (d < bd) {
          bd = d;
          best = i;
        }
      },
      [&](double bound) { return best >= 0 && bound > std::sqrt(bd); });
  return best;
}

std::vector<Control> MotionTree::controls_along(int i) const {
  std::vector<Control> out;
  for (int k = i; k >= 0 && node(k).parent >= 0; k = node(k).parent) out.push_back(node(k).control);
  if (direction_ == Direction::Forward) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<State> MotionTree::states_along(int i) const {
  std::vector<State> out;
  for (int k = i; k >= 0; k = node(k).parent) out.push_back(node(k).state);
  if (direction_ == Direction::Forward) std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace bowc
