#pragma once
// The World answers the two collision queries every planner needs:
//   clearance(p)            signed distance from p to the nearest obstacle (negative inside),
//   motion_free(a, b, r)    whether a disc/sphere of radius r swept along the segment a-b
//                           touches no obstacle.
//
// Contract (the invariant the feasibility guarantee rests on): both queries are
// *conservative* with respect to the exact geometry of FORMATS.md. clearance(p) never
// exceeds the exact signed distance, and motion_free never accepts a segment whose swept
// disc/sphere touches an obstacle. The fast path is a signed distance field sampled at
// cell centres and read through the 1-Lipschitz bound sd(p) >= sd(c) - |p - c|; where
// that bound is inconclusive, motion_free falls back to the exact geometry.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "util/types.hpp"
#include "world/oriented_box.hpp"
#include "world/sdf_grid.hpp"

namespace bowc {

struct Aabb {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};

// Exact geometry of one obstacle source (a primitive, a mesh, an occupancy image).
// Sources of a 2-D world ignore z.
class ExactGeometry {
 public:
  virtual ~ExactGeometry() = default;
  // Exact signed distance from p to this source's obstacle set.
  virtual double signed_distance(const Vec3& p) const = 0;
  // A box that contains the whole obstacle set (may be infinite for "outside is occupied").
  virtual Aabb bounds() const = 0;
  // What one signed_distance() costs, in primitive evaluations (a polygon: its edges), so
  // that a map's build can be priced before it is paid for.
  virtual double evaluation_cost() const { return 1.0; }
  // Exact signed distance from a rectangle (2-D) to this source's obstacle set, or NaN for a
  // source that cannot say (its callers then keep to a conservative cover of discs).
  virtual double box_signed_distance(const PosedBox&) const { return std::numeric_limits<double>::quiet_NaN(); }
};

class World {
 public:
  World(int dimension, Aabb bounds, std::vector<std::unique_ptr<ExactGeometry>> sources,
        std::unique_ptr<SdfGrid> sdf, std::string name);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  int dimension() const { return dimension_; }
  const Aabb& bounds() const { return bounds_; }
  const std::string& name() const { return name_; }
  const SdfGrid& sdf() const { return *sdf_; }
  double resolution() const { return sdf_->resolution(); }
  std::size_t cell_count() const { return sdf_->cell_count(); }
  const std::vector<std::unique_ptr<ExactGeometry>>& sources() const { return sources_; }
  // One line for logs: name, dimension, extent, grid.
  std::string summary() const;

  // A free margin below this counts as contact: the queries are then stricter than the
  // checker by at most a micrometre, never looser, whatever the floating-point rounding.
  static constexpr double kContactMargin = 1e-6;

  // Conservative signed distance: fast (one grid lookup, inline), never above the exact
  // value, below it by at most sqrt(dimension) * resolution where the grid is exact (and
  // more only in a vector map's far field, where the grid holds its band value).
  // Off the grid it is negative (and still a lower bound).
  double clearance(const Vec3& p) const { return sdf_->lookup(p); }
  // Exact signed distance to the geometry of FORMATS.md (slow; for tests and tie-breaks).
  // For a vector map: the minimum of the sources' signed distances, as the checker has it.
  double clearance_exact(const Vec3& p) const;
  // Exact signed distance from a rectangle to the obstacles of a 2-D world (walls included),
  // or NaN when a source cannot say (meshes, images, polygons, discs).
  double box_clearance_exact(const OrientedBox& box) const { return box_clearance_exact(PosedBox(box)); }
  double box_clearance_exact(const PosedBox& box) const;
  // Whether a disc / sphere of radius r at p is free: the fast bound, else the exact value.
  bool point_free(const Vec3& p, double r) const;
  // Whether a disc (2-D) / sphere (3-D) of radius r swept along the straight segment a-b
  // is free. Conservative; no tunnelling however long the segment. No allocation.
  bool motion_free(const Vec3& a, const Vec3& b, double r) const;

 private:
  // A lower bound of sd(p) - r that is exact (or at least kContactMargin) wherever the
  // fast bound is inconclusive; negative when p is certainly within r of an obstacle.
  double free_margin(const Vec3& p, double r) const;

  int dimension_;
  Aabb bounds_;
  std::vector<std::unique_ptr<ExactGeometry>> sources_;
  std::vector<Aabb> source_boxes_;  // cached: clearance_exact skips sources farther than its best
  std::unique_ptr<SdfGrid> sdf_;
  std::string name_;
};

}  // namespace bowc
