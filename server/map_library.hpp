#pragma once
// The built-in maps: every <name>.map.json (or ROS <name>.yaml) in the --maps folder, with
// its default problem <name>.problem.json when there is one. Names are checked against
// [A-Za-z0-9_-]+ and resolved only inside that folder, so no request can reach other files.
// Worlds are loaded once and shared by every request that names them.
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/problem.hpp"
#include "world/world.hpp"

namespace bowc::server {

class MapLibrary {
 public:
  explicit MapLibrary(std::filesystem::path dir);

  std::vector<std::string> names() const;
  // nullopt for an unknown or invalid name.
  std::optional<std::filesystem::path> map_file(const std::string& name) const;
  std::optional<nlohmann::json> default_problem(const std::string& name) const;  // map given by name
  nlohmann::json summary(const std::string& name) const;       // for GET /api/maps
  nlohmann::json details(const std::string& name);             // for GET /api/maps/{name}
  std::shared_ptr<const World> world(const std::string& name);  // throws InputError
  WorldCache& cache() { return cache_; }  // the worlds requests naming built-in maps share
  std::vector<std::uint8_t> image_png(const std::string& name);  // the map drawn over its bounds
  // The triangles of obstacle `index` of a 3-D vector map when it is a mesh (for the studio's
  // 3-D view), nullopt when it is not. Only meshes a built-in map names are ever read.
  std::optional<nlohmann::json> mesh(const std::string& name, std::size_t index);
  // The occupancy cells of a ROS map, or of the ROS map a vector map combines with, as the
  // inline object planner/world/inline_occupancy.hpp reads ({resolution, origin, width,
  // height, runs}), with the map's bounds and vector obstacles: what the studio needs to edit
  // the map as an inline one. nullopt when the map has no occupancy layer.
  std::optional<nlohmann::json> occupancy(const std::string& name);
  const std::filesystem::path& dir() const { return dir_; }

  static bool valid_name(const std::string& name);

 private:
  std::filesystem::path dir_;
  WorldCache cache_;
  std::mutex mutex_;
  std::map<std::string, std::vector<std::uint8_t>> images_;
  std::map<std::pair<std::string, std::size_t>, nlohmann::json> meshes_;
  std::map<std::string, nlohmann::json> occupancy_;
};

}  // namespace bowc::server
