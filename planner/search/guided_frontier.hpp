#pragma once
// Best-first window starts by a cost-to-go field (world/cost_to_go.hpp): a tree's nodes in
// order of how far they still are from the tree's target (the goal region for a forward
// tree, the start for a backward one). A guided window starts at the best node still
// selectable and steers at the point the field's descent reaches a little ahead of it, so a
// tree follows the corridor round walls instead of pressing into them; a node whose guided
// windows fail or gain nothing retires (MotionTree::record_failure) and the next-best takes
// its turn, which is how the tree backs out of a dead end the field did not foresee.
//
// "How far" is the field's path length plus, for a robot that moves along its heading, the
// turn it still has to make toward the way ahead, priced at its top speed over its top turn
// rate (metres per radian): a node at a wall facing away is not as good as its position.
#include <cmath>
#include <numbers>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

#include "model/motion_model.hpp"
#include "search/motion_tree.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {

class GuidedFrontier {
 public:
  // ahead: how far along the field a guided window steers. backward: the tree grows in
  // reverse time, so its nodes face away from their way ahead.
  GuidedFrontier(const CostToGo& field, const MotionModel& model, double ahead, bool backward)
      : field_(&field), ahead_(ahead), backward_(backward), heading_(model.heading_index()) {
    const ModelCapabilities c = model.capabilities();
    turn_cost_ = c.holonomic || c.max_turn_rate <= 0.0 ? 0.0 : c.max_speed / c.max_turn_rate;
  }

  const CostToGo& field() const { return *field_; }
  double ahead() const { return ahead_; }

  // The point a guided window from p steers at.
  Vec3 target(const Vec3& p) const { return field_->ahead(p, ahead_); }

  // How far a state still is from the tree's target (m); kUnreachable off the field.
  double cost(const State& s, const Vec3& p) const {
    const double c = field_->at(p);
    if (!(c < CostToGo::kUnreachable) || turn_cost_ == 0.0) return c;
    return c + turn_cost_ * turn_left(s, p);
  }
  // The turn (rad, 0 to pi) from state s's heading, at p, to the field's way ahead (0 where
  // there is no way ahead: the target region).
  double turn_left(const State& s, const Vec3& p) const {
    const Vec3 t = target(p) - p;
    if (t.head<2>().squaredNorm() < 1e-12) return 0.0;
    const double bearing = std::atan2(t[1], t[0]) + (backward_ ? std::numbers::pi : 0.0);
    return std::abs(std::remainder(bearing - s[heading_], 2.0 * std::numbers::pi));
  }

  // Records a node as it joins the tree.
  void add(int node, const State& s, const Vec3& p) {
    const double c = cost(s, p);
    if (!(c < CostToGo::kUnreachable)) return;
    if (static_cast<std::size_t>(node) >= base_.size()) base_.resize(static_cast<std::size_t>(node) + 1, CostToGo::kUnreachable);
    base_[static_cast<std::size_t>(node)] = c;
    queue_.push({c + penalty(p), node});
  }
  // The selectable node of least cost, or -1 when none is left. The node stays in the
  // frontier until it retires.
  int best(const MotionTree& tree) {
    while (!queue_.empty()) {
      const auto [c, node] = queue_.top();
      if (!tree.selectable(node)) {
        queue_.pop();
        continue;
      }
      // Failures near it since it was queued: queue it again at its cost now.
      const double now = base_[static_cast<std::size_t>(node)] + penalty(tree.position(node));
      if (now > c + 1e-12) {
        queue_.pop();
        queue_.push({now, node});
        continue;
      }
      return node;
    }
    return -1;
  }
  // A guided window from near p failed or gained nothing: every node around there costs
  // more (kAreaPenalty metres per failure), so that the frontier moves on to other
  // approaches instead of trying each of the thousand nodes piled up in front of a gap it
  // cannot pass at their speed and heading.
  void record_failure(const Vec3& p) { ++area_failures_[area_of(p)]; }

 private:
  static constexpr double kArea = 0.5;         // m: the side of the areas failures are counted in
  static constexpr double kAreaPenalty = 0.25;  // m of cost per failure in the area
  std::uint64_t area_of(const Vec3& p) const {
    auto b = [](double x) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x / kArea)) + (1 << 20)) & 0x1FFFFF; };
    return b(p[0]) | (b(p[1]) << 21) | (b(p[2]) << 42);
  }
  double penalty(const Vec3& p) const {
    const auto it = area_failures_.find(area_of(p));
    return it == area_failures_.end() ? 0.0 : kAreaPenalty * it->second;
  }

  const CostToGo* field_;
  double ahead_;
  bool backward_;
  int heading_;
  double turn_cost_;  // metres per radian still to turn
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue_;
  std::vector<double> base_;  // each queued node's own cost, without penalties
  std::unordered_map<std::uint64_t, int> area_failures_;
};

}  // namespace bowc
