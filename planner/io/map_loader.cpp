#include "io/map_loader.hpp"

#include <cctype>

#include "io/json_text.hpp"
#include "util/input_error.hpp"
#include "world/occupancy_map.hpp"
#include "io/vector_map.hpp"

namespace bowc {

World load_map_file(const std::filesystem::path& path, const std::string& field_prefix) {
  const std::string field = field_prefix.empty() ? "map" : field_prefix;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(field, "map file '" + path.string() + "' not found");
  std::string ext = path.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".yaml" || ext == ".yml") return load_occupancy_world(path, field_prefix);
  if (ext != ".json")
    throw InputError(field, "map file '" + path.filename().string() +
                                "' has an unknown extension: expected .yaml or .yml (ROS occupancy map) "
                                "or .json (vector map)");
  nlohmann::json j;
  try {
    j = read_json_file(path, field);
  } catch (const InputError& e) {
    throw InputError(e.field().empty() ? field : field + "." + e.field(), e.what());
  }
  return load_vector_map(j, path.parent_path(), field_prefix, path.stem().string());
}

World load_map_json(const nlohmann::json& map, const std::filesystem::path& base_dir,
                    const std::string& field_prefix, double max_work) {
  return load_vector_map(map, base_dir, field_prefix, "inline map", max_work);
}

}  // namespace bowc
