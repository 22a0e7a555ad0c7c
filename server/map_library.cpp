#include "map_library.hpp"

#include <algorithm>
#include <fstream>

#include "io/json_text.hpp"
#include "render/map_render.hpp"
#include "io/inline_occupancy.hpp"
#include "world/mesh_io.hpp"
#include "world/occupancy_map.hpp"
#include "util/input_error.hpp"

namespace bowc::server {

namespace fs = std::filesystem;

MapLibrary::MapLibrary(fs::path dir) : dir_(fs::weakly_canonical(std::move(dir))) {}

bool MapLibrary::valid_name(const std::string& name) {
  if (name.empty() || name.size() > 100) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  });
}

std::vector<std::string> MapLibrary::names() const {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string f = e.path().filename().string();
    std::string n;
    if (f.size() > 9 && f.substr(f.size() - 9) == ".map.json") n = f.substr(0, f.size() - 9);
    else if (f.size() > 5 && f.substr(f.size() - 5) == ".yaml") n = f.substr(0, f.size() - 5);
    if (valid_name(n) && std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<fs::path> MapLibrary::map_file(const std::string& name) const {
  if (!valid_name(name)) return std::nullopt;
  for (const char* ext : {".map.json", ".yaml"}) {
    const fs::path p = dir_ / (name + ext);
    if (fs::is_regular_file(p)) return p;
  }
  return std::nullopt;
}

std::optional<nlohmann::json> MapLibrary::default_problem(const std::string& name) const {
  if (!map_file(name)) return std::nullopt;
  const fs::path p = dir_ / (name + ".problem.json");
  if (!fs::is_regular_file(p)) return std::nullopt;
  nlohmann::json j = read_json_file(p);
  j["map"] = name;  // clients send built-in maps by name
  return j;
}

nlohmann::json MapLibrary::summary(const std::string& name) const {
  nlohmann::json s = {{"name", name}, {"url", "/api/maps/" + name}, {"image_url", "/api/maps/" + name + "/image.png"}};
  const auto f = map_file(name);
  if (f && f->extension() == ".json") {
    const nlohmann::json m = read_json_file(*f);
    s["dimension"] = m.value("dimension", 2);
    s["description"] = m.value("description", "");
    s["bounds"] = m.contains("bounds") ? m["bounds"] : nlohmann::json(nullptr);
  } else {
    s["dimension"] = 2;
  }
  s["has_default_problem"] = default_problem(name).has_value();
  return s;
}

nlohmann::json MapLibrary::details(const std::string& name) {
  nlohmann::json d = summary(name);
  const auto f = map_file(name);
  d["map"] = f->extension() == ".json" ? read_json_file(*f) : nlohmann::json{{"format", "ros-yaml"}};
  if (d["bounds"].is_null()) {
    // A ROS map's extent is its image's: the world (cached) knows it.
    const Aabb b = world(name)->bounds();
    d["bounds"] = {{"min", {b.min.x(), b.min.y()}}, {"max", {b.max.x(), b.max.y()}}};
  }
  d["problem"] = default_problem(name).value_or(nlohmann::json(nullptr));
  return d;
}

std::shared_ptr<const World> MapLibrary::world(const std::string& name) {
  const auto f = map_file(name);
  if (!f) throw InputError("map", "unknown map '" + name + "'");
  return cache_.file(*f);
}

std::vector<std::uint8_t> MapLibrary::image_png(const std::string& name) {
  const auto w = world(name);
  {
    std::lock_guard lock(mutex_);
    if (auto it = images_.find(name); it != images_.end()) return it->second;
  }
  RenderOptions o;
  o.max_pixels = 1024;
  o.scale_bar = false;  // the studio draws its own, labelled, in its legend
  auto png = render_world(*w, RenderScene{}, o).encode_png();
  std::lock_guard lock(mutex_);
  images_[name] = png;
  return png;
}

std::optional<nlohmann::json> MapLibrary::mesh(const std::string& name, std::size_t index) {
  const auto f = map_file(name);
  if (!f || f->extension() != ".json") return std::nullopt;
  {
    std::lock_guard lock(mutex_);
    if (auto it = meshes_.find({name, index}); it != meshes_.end()) return it->second;
  }
  const nlohmann::json m = read_json_file(*f);
  const auto& obstacles = m.value("obstacles", nlohmann::json::array());
  if (m.value("dimension", 2) != 3 || index >= obstacles.size() || obstacles[index].value("type", "") != "mesh")
    return std::nullopt;
  const std::string rel = obstacles[index].at("path").get<std::string>();
  const std::string field = "obstacles[" + std::to_string(index) + "].path";
  // Relative to the map file, as the planner resolves it (vector_map.cpp).
  const auto tris = read_mesh(f->parent_path() / rel, field);
  std::vector<double> xyz;
  xyz.reserve(tris.size() * 9);
  for (const auto& t : tris)
    for (const auto& v : t) xyz.insert(xyz.end(), {v[0], v[1], v[2]});
  nlohmann::json out = {{"map", name}, {"obstacle", index}, {"path", rel}, {"triangles", tris.size()}, {"positions", xyz}};
  std::lock_guard lock(mutex_);
  meshes_[{name, index}] = out;
  return out;
}

std::optional<nlohmann::json> MapLibrary::occupancy(const std::string& name) {
  const auto f = map_file(name);
  if (!f) return std::nullopt;
  {
    std::lock_guard lock(mutex_);
    if (auto it = occupancy_.find(name); it != occupancy_.end()) return it->second;
  }
  nlohmann::json out;
  if (f->extension() == ".yaml") {
    const OccupancyGrid g = load_occupancy_grid(*f, "map");
    const Aabb e = g.image_extent();
    out = {{"bounds", {{"min", {e.min.x(), e.min.y()}}, {"max", {e.max.x(), e.max.y()}}}},
           {"obstacles", nlohmann::json::array()},
           {"occupancy", occupancy_grid_to_json(g)}};
  } else {
    const nlohmann::json m = read_json_file(*f);
    if (!m.contains("occupancy") || !m["occupancy"].is_string()) return std::nullopt;
    // Relative to the map file, as the planner resolves it (vector_map.cpp).
    out = {{"bounds", m["bounds"]},
           {"obstacles", m.value("obstacles", nlohmann::json::array())},
           {"occupancy", occupancy_grid_to_json(load_occupancy_grid(f->parent_path() / m["occupancy"].get<std::string>(), "occupancy"))}};
  }
  out["map"] = name;
  out["dimension"] = 2;
  std::lock_guard lock(mutex_);
  occupancy_[name] = out;
  return out;
}

}  // namespace bowc::server
