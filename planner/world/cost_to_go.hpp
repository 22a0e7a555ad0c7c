#pragma once
// A cost-to-go field: the length of the shortest path from every point of a map to a target
// region, for a robot of a given radius (lengths where it barely fits count up to three
// times: tightness_factor), on a grid (Dijkstra over 8 neighbours in 2-D, 18 in
// 3-D). It knows walls: where straight-line distance leads into a bugtrap or along the wrong
// side of a zigzag, this leads round. Planners steer by it; it never decides feasibility
// (the swept checks do), so it may be optimistic.
//
// The grid is coarse (about half a robot radius per cell, within a budget of cells; odd
// multiples of the map's distance grid so that every centre is one of its exact samples). A cell is passable when the
// clearance at its centre is at least the radius less half a cell: any gap the robot fits
// through stays open on the grid. Cells just inside obstacles get the cost of their passable
// neighbour plus the step, so points a robot near a wall stands on still read finite values.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "util/types.hpp"
#include "world/world.hpp"

namespace bowc {

// What a metre of path costs where the robot's clearance beyond its radius is `excess`: 1 with
// a radius to spare, up to 1 + kTightWeight where it barely fits, so that the field prefers a
// wide way round to a gap it can only just pass (and a planner's windows rarely thread).
inline constexpr double kTightWeight = 2.0;
inline double tightness_factor(double excess, double robot_radius) {
  return 1.0 + kTightWeight * std::clamp(1.0 - excess / robot_radius, 0.0, 1.0);
}

class CostToGo {
 public:
  static constexpr float kUnreachable = std::numeric_limits<float>::infinity();

  // Shortest-path lengths to the ball (disc) of `target_radius` around `target`. With
  // `until`, only as far as 1.3 times that point's cost plus 1 m; farther cells read
  // kUnreachable, or an upper bound: what a planner starting there needs, for less work.
  // strict: a cell is passable only when every point of it has the robot's clearance, so that
  // a path on the grid is one the robot's disc can follow (for deciding reachability, as the
  // random problems do); otherwise the optimistic rule above (for steering).
  // stop: asked between rounds of the search; once it says true the search ends early and
  // complete() is false (the field is then of no use).
  CostToGo(const World& world, const Vec3& target, double target_radius, double robot_radius,
           const Vec3* until = nullptr, bool strict = false, const std::function<bool()>& stop = {});
  bool complete() const { return complete_; }

  // The cost at p (interpolated between cell centres where all around are reachable);
  // kUnreachable where no path leads to the target.
  double at(const Vec3& p) const;
  // Whether some path leads from p to the target.
  bool reachable(const Vec3& p) const { return at(p) < kUnreachable; }
  // The point about `distance` along the steepest descent from p (the centre of the cell
  // reached), or p's cell centre when p is unreachable or at the target.
  Vec3 ahead(const Vec3& p, double distance) const;

  double cell_size() const { return cell_; }
  std::size_t cell_count() const { return cost_.size(); }
  int passable_cells() const { return passable_; }  // of those the search reached

 private:
  std::size_t index(int i, int j, int k) const { return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i; }
  bool cell_of(const Vec3& p, int c[3]) const;  // false when p is off the grid
  Vec3 centre(int i, int j, int k) const;

  int dim_;
  double cell_;
  Vec3 origin_;
  int n_[3] = {1, 1, 1};
  std::vector<float> cost_;
  int passable_ = 0;
  bool complete_ = true;
};

// The field for (world, target, radii), built once and kept while the world lives: a server
// plans the same built-in map and goal again and again. Thread-safe. nullptr when `stop` ended
// the build (nothing is kept then).
std::shared_ptr<const CostToGo> cost_to_go(const std::shared_ptr<const World>& world, const Vec3& target,
                                           double target_radius, double robot_radius,
                                           const std::optional<Vec3>& until = std::nullopt,
                                           const std::function<bool()>& stop = {});

}  // namespace bowc
