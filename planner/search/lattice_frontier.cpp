#include "search/lattice_frontier.hpp"

#include <algorithm>
#include <cmath>

#include "util/heading_bin.hpp"

namespace bowc {

namespace {
// Bin sizes, from the breadth-first search over the same setpoints out of intel's start
// pocket with the bicycle (bench/bicycle_reach.cpp, its bins scaled): 0.24 m
// (0.6 robot radii), 15 degrees, 0.375 m/s and 0.42 rad of steering find the way out after
// 5.6k states; 0.32 m, 20 degrees, 0.5 m/s and 0.56 rad merge states the way out needs
// apart, and find nothing. A third of each velocity range is 0.33 m/s and 0.47 rad.
constexpr double kPositionBinRadii = 0.6;
constexpr int kHeadingBins = 24;
constexpr double kVelocityBinShare = 1.0 / 3.0;
}  // namespace

LatticeFrontier::LatticeFrontier(const Problem& problem, Direction direction, double radius, int commit_steps,
                                 int required_steps, const CostToGo* field)
    : problem_(problem),
      direction_(direction),
      radius_(radius),
      required_steps_(std::clamp(required_steps, 1, kMaxWindowSteps)),
      inv_position_bin_(1.0 / (kPositionBinRadii * problem.robot_radius)),
      field_(field),
      inv_speed_(1.0 / std::max(1e-9, problem.model->capabilities().max_speed)),
      rollout_(required_steps_) {
  const MotionModel& m = *problem.model;
  const int commit = std::clamp(commit_steps, 1, required_steps_);
  for (int c : {5, 10, commit})
    if (c <= commit && (child_steps_.empty() || c > child_steps_.back())) child_steps_.push_back(c);
  child_keys_.resize(child_steps_.size());
  // {0, 0.5, 1}^m, in odometer order.
  const int dim = m.control_dim();
  int count = 1;
  for (int d = 0; d < dim; ++d) count *= 3;
  for (int i = 0; i < count; ++i) {
    Control z(dim);
    for (int d = 0, k = i; d < dim; ++d, k /= 3) z[d] = 0.5 * (k % 3);
    setpoints_.push_back(z);
  }
  const auto [lo, hi] = m.velocity_box();
  for (int i : m.velocity_indices()) {
    velocity_lo_.push_back(lo[i]);
    inv_velocity_bin_.push_back(hi[i] > lo[i] ? 1.0 / (kVelocityBinShare * (hi[i] - lo[i])) : 0.0);
  }
}

void LatticeFrontier::push(const MotionTree& tree, int node, double time) {
  // Without a field, in the order queued (breadth first, as before there were fields).
  double priority = 0.0;
  if (field_) {
    priority = time;
    // Off the field (a cell the field's inflation closed): last, but not dropped.
    const double c = field_->at(tree.position(node));
    priority += c < CostToGo::kUnreachable ? c * inv_speed_ : 1e9;
  }
  frontier_.push({priority, time, queued_++, node});
}

std::uint64_t LatticeFrontier::key(const State& s) const {
  const MotionModel& m = *problem_.model;
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the bin indices
  auto mix = [&h](long long v) {
    h ^= static_cast<std::uint64_t>(v);
    h *= 1099511628211ull;
  };
  for (int i = 0; i < m.position_dim(); ++i) mix(std::llround(std::floor(s[i] * inv_position_bin_)));
  mix(heading_bin(s[m.heading_index()], kHeadingBins));
  const auto v = m.velocity_indices();
  for (std::size_t k = 0; k < v.size(); ++k)
    mix(std::llround(std::floor((s[v[k]] - velocity_lo_[k]) * inv_velocity_bin_[k])));
  return h;
}

}  // namespace bowc
