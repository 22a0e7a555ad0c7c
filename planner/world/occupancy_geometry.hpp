#pragma once
// Exact geometry of an occupancy map: the union of its occupied cells as closed squares.
#include <vector>

#include "world/occupancy_grid.hpp"
#include "world/world.hpp"

namespace bowc {

class OccupancyGeometry : public ExactGeometry {
 public:
  explicit OccupancyGeometry(OccupancyGrid grid);

  // Exact distance to the nearest occupied square; inside one, minus the distance to the
  // nearest free square. Searches square rings of cells outward from p until no unseen cell
  // can be nearer, so its cost grows with |sd(p)| / resolution: cheap near obstacles, where
  // motion checks need it. No allocation.
  double signed_distance(const Vec3& p) const override;
  // Unbounded: everything outside the image is occupied.
  Aabb bounds() const override;

  const OccupancyGrid& grid() const { return grid_; }

 private:
  double far_signed_distance(const Vec3& p) const;

  OccupancyGrid grid_;
  // Free cells with an occupied 4-neighbour: the only candidates for the nearest free square
  // of a point off the lattice.
  std::vector<int> free_border_;
};

// The exact signed distance at the centres of a lattice aligned with the grid: lattice cell
// (a, b) is grid cell (i0 + a, j0 + b). The lattice may extend past the padded image (those
// cells are occupied). Uses square_edt over the union of the lattice and the grid, so the
// values are exact even when the nearest square lies outside the requested lattice.
// Returned row-major, b * nx + a.
std::vector<double> occupancy_signed_distance(const OccupancyGrid& grid, int i0, int j0, int nx,
                                              int ny);

}  // namespace bowc
