#pragma once
// Filling a vector map's SDF grid with exact signed distances at cell centres.
//
// Evaluating every obstacle at every cell would cost cells x obstacles (and a mesh query is
// microseconds), so each obstacle is evaluated only in a band around its AABB. A cell
// farther than `band` from an obstacle's box cannot be nearer than `band` to the obstacle,
// so every cell is first set to min(walls, band): the far field keeps a valid lower bound,
// and the grid's cap() records that values at or above `band` may be such bounds.
#include <memory>
#include <vector>

#include "world/sdf_grid.hpp"
#include "world/world.hpp"

namespace bowc {

struct SdfLayout {
  int dimension = 2;
  Vec3 origin = Vec3::Zero();
  double resolution = 0.05;
  int n[3] = {1, 1, 1};
};

// walls is evaluated at every cell; each obstacle within band of its AABB; `exact_layer`,
// when given, holds exact signed distances of a further source at every cell (an occupancy
// map aligned with the grid) and is min-ed in. Uses all cores for the heavy part.
std::unique_ptr<SdfGrid> build_sdf(const SdfLayout& layout, const ExactGeometry& walls,
                                   const std::vector<const ExactGeometry*>& obstacles,
                                   const std::vector<double>* exact_layer, double band);

// What build_sdf would cost, in primitive evaluations (each cell's walls, and each obstacle
// over the cells of its band times its evaluation_cost()): for refusing a map before building it.
double sdf_build_work(const SdfLayout& layout, const std::vector<const ExactGeometry*>& obstacles, double band);

}  // namespace bowc
