#include "search/motion_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace bowc {

MotionTree::MotionTree(Direction direction, double cell_size, int dimension)
    : direction_(direction), inv_cell_(1.0 / cell_size), dimension_(dimension) {}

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
  std::unique_lock lock(mutex_);
  nodes_.push_back(n);
  positions_.push_back(position);
  hash_[key(cx, cy, cz)].push_back(idx);
  return idx;
}

int MotionTree::nearest(const Vec3& p) const {
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  const std::size_t n = positions_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (positions_[i] - p).squaredNorm();
    if (d < bd) {
      bd = d;
      best = static_cast<int>(i);
    }
  }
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
