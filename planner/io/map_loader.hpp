#pragma once
// Entry points for loading a map, whatever its format (FORMATS.md):
//   .yaml / .yml  a ROS map_server occupancy map (occupancy_map.hpp),
//   .json         a vector map (vector_map.hpp).
// Every rejection is an InputError naming the offending field under field_prefix, e.g.
// "map.obstacles[3].radius must be a positive number (got -1)".
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "world/world.hpp"

namespace bowc {

World load_map_file(const std::filesystem::path& path, const std::string& field_prefix = "map");

// An inline vector map; relative paths inside it resolve against base_dir. max_work: see
// load_vector_map.
World load_map_json(const nlohmann::json& map, const std::filesystem::path& base_dir,
                    const std::string& field_prefix = "map", double max_work = 0.0);

}  // namespace bowc
