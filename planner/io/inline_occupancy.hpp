#pragma once
// An occupancy layer written inline in a vector map, for maps that travel over the network
// (the studio's uploaded ROS maps and painted cells) and so cannot name an image file:
//
//   "occupancy": {"resolution": 0.05, "origin": [x, y], "width": W, "height": H,
//                 "runs": [free, occupied, free, ...]}
//
// It means what a ROS map with that resolution and origin means (FORMATS.md): the cells are
// the image's pixels, row 0 the top (largest y), `origin` the lower-left pixel's corner.
// `runs` run-length-codes the W x H cells row by row from the top row, alternating free and
// occupied and starting with free (a leading 0 when the first cell is occupied), so a
// 1000 x 1000 map of rooms is a few kilobytes rather than a megabyte.
#include <string>

#include <nlohmann/json.hpp>

#include "world/occupancy_grid.hpp"

namespace bowc {

// Errors are InputErrors naming the field under `field` ("map.occupancy.runs").
OccupancyGrid occupancy_grid_from_json(const nlohmann::json& occupancy, const std::string& field);

// The inverse: a grid (a ROS map read from disk) as that object, for clients that edit it.
nlohmann::json occupancy_grid_to_json(const OccupancyGrid& grid);

}  // namespace bowc
