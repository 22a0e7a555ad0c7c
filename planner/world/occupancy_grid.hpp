#pragma once
// The occupancy of a ROS map as a lattice of square cells, padded with one ring of occupied
// cells because FORMATS.md makes everything outside the image an obstacle. Row j = 0 is the
// lowest y (the image's bottom row); cell (i, j) is the closed square
// [ox + i res, ox + (i+1) res] x [oy + j res, oy + (j+1) res].
#include <cstdint>
#include <vector>

#include "util/types.hpp"
#include "world/world.hpp"

namespace bowc {

struct OccupancyGrid {
  int nx = 0;             // image width + 2
  int ny = 0;             // image height + 2
  double resolution = 0;  // metres per cell
  Vec3 origin = Vec3::Zero();  // outer corner of padded cell (0, 0): the map origin - res
  std::vector<std::uint8_t> occupied_cells;  // 1 = occupied, j * nx + i

  // Anything off the lattice is outside the image, hence occupied.
  bool occupied(long long i, long long j) const {
    if (i < 0 || j < 0 || i >= nx || j >= ny) return true;
    return occupied_cells[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)] != 0;
  }
  // The image itself, without the padding ring.
  Aabb image_extent() const;
};

}  // namespace bowc
