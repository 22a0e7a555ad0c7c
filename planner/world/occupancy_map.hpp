#pragma once
// ROS map_server occupancy maps: a YAML file naming a PNG or PGM image.
//
//   image: bugtrap.png       # relative to the YAML file (or absolute)
//   resolution: 0.0225       # metres per pixel
//   origin: [x, y, yaw]      # world pose of the lower-left pixel; yaw must be 0
//   negate: 0                # optional; 1 flips p -> 1 - p
//   occupied_thresh: 0.65    # optional; occupied when p = (255 - v) / 255 > occupied_thresh
//   free_thresh: 0.196       # optional; validated, otherwise unused (unknown counts as free)
//   mode: trinary            # optional; trinary or scale (same obstacles); raw is refused
//
// Image row 0 is the top (largest y). Outside the image is occupied.
#include <filesystem>
#include <string>

#include "world/occupancy_grid.hpp"
#include "world/world.hpp"

namespace bowc {

// Parses and validates the YAML and its image. Errors are InputErrors whose field starts
// with field_prefix ("map" -> "map.resolution").
OccupancyGrid load_occupancy_grid(const std::filesystem::path& yaml_path,
                                  const std::string& field_prefix);

// The World of an occupancy map: its exact geometry and an SDF on the padded image lattice.
World load_occupancy_world(const std::filesystem::path& yaml_path, const std::string& field_prefix);

}  // namespace bowc
