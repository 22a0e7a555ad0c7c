#pragma once
// Vector maps (FORMATS.md): JSON with "dimension" (2 or 3, default 2), "bounds", "obstacles"
// (2-D: rect, circle, polygon; 3-D: box, sphere, mesh), optionally "name", "occupancy" (a ROS
// YAML to combine with, or the same cells inline: inline_occupancy.hpp; 2-D only) and "sdf_resolution" (metres; otherwise chosen from the
// map's size). Outside the bounds is obstacle.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "world/world.hpp"

namespace bowc {

// base_dir resolves relative mesh and occupancy paths; errors name fields under
// field_prefix; default_name is used when the map has no "name".
// max_work > 0: a map whose distance grid would cost more primitive evaluations than this is
// refused before it is built (an InputError naming the obstacles): the server's cap on what
// one request's inline map may cost.
World load_vector_map(const nlohmann::json& map, const std::filesystem::path& base_dir,
                      const std::string& field_prefix, const std::string& default_name, double max_work = 0.0);

// The automatic SDF resolution for a map of this extent (metres).
double auto_sdf_resolution(int dimension, const Vec3& size);

}  // namespace bowc
