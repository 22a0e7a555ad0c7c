#include "plan_request.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "api_error.hpp"
#include "core/reachability.hpp"
#include "io/json_fields.hpp"
#include "io/json_text.hpp"
#include "io/plan_json.hpp"
#include "planners/planner_catalog.hpp"
#include "util/input_error.hpp"
#include "util/name_list.hpp"
#include "util/utf8.hpp"
#include "world/map_limits.hpp"

namespace bowc::server {

namespace {

// A cell count for a message: it may be far past any integer (a resolution of 1e-100).
std::string format_count(double cells) {
  char b[32];
  std::snprintf(b, sizeof b, cells < 1e15 ? "%.0f" : "%.3g", cells);
  return b;
}

// Cells of a grid at `res` over the map's bounds (its first `axes` axes, `pad` more per axis),
// or 0 when the resolution or the bounds are not there to say (parse_problem will).
double cells_over_bounds(const nlohmann::json& map, double res, int axes, int pad) {
  if (!(res > 0) || !map.contains("bounds") || !map["bounds"].is_object()) return 0;
  const auto& b = map["bounds"];
  if (!b.contains("min") || !b.contains("max") || !b["min"].is_array() || !b["max"].is_array()) return 0;
  double cells = 1.0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(axes) && i < b["min"].size() && i < b["max"].size(); ++i)
    if (b["min"][i].is_number() && b["max"][i].is_number())
      cells *= std::ceil(std::abs(b["max"][i].get<double>() - b["min"][i].get<double>()) / res) + pad;
  return cells;
}

// Inline maps come from the network: they may not name files (meshes would be read from the
// server's disk), and their distance grid must fit the per-request cap.
void check_inline_map(const nlohmann::json& map, const ServerConfig& cfg) {
  if (!map.is_object()) return;  // parse_problem says what is wrong
  if (map.contains("obstacles") && map["obstacles"].is_array())
    for (std::size_t i = 0; i < map["obstacles"].size(); ++i) {
      const auto& o = map["obstacles"][i];
      if (o.is_object() && o.contains("type") && o["type"] == "mesh")
        throw ApiError(422, "inline_mesh", "map.obstacles[" + std::to_string(i) +
                                               "]: inline maps cannot use mesh files; put the map in the server's maps folder",
                       "map.obstacles[" + std::to_string(i) + "]");
    }
  if (map.contains("image"))
    throw ApiError(422, "inline_image", "inline maps cannot reference image files; use a built-in map", "map.image");
  if (map.contains("occupancy") && !map["occupancy"].is_object())
    throw ApiError(422, "inline_occupancy_file",
                   "inline maps cannot name occupancy files; send the cells inline ({resolution, origin, width, "
                   "height, runs}) or use a built-in map",
                   "map.occupancy");
  const int dim = map.contains("dimension") && map["dimension"] == 3 ? 3 : 2;
  const auto number = [](const nlohmann::json& o, const char* k) {
    return o.is_object() && o.contains(k) && o[k].is_number() ? o[k].get<double>() : 0.0;
  };
  // An inline occupancy layer sets the grid's resolution, and the grid spans both the bounds
  // and the layer; otherwise sdf_resolution does, or the automatic size applies.
  const auto cap = [&](double cells, const std::string& what, const std::string& fix, const std::string& field) {
    if (cells > static_cast<double>(cfg.max_map_cells))
      throw ApiError(422, "map_too_large",
                     what + " would need " + format_count(cells) +
                         " grid cells; this server takes at most " + std::to_string(cfg.max_map_cells) + " (" + fix + ")",
                     field);
  };
  if (map.contains("occupancy")) {
    const auto& o = map["occupancy"];
    cap(std::max((number(o, "width") + 2) * (number(o, "height") + 2), cells_over_bounds(map, number(o, "resolution"), 2, 2)),
        "the inline occupancy map", "use a coarser resolution or a smaller map", "map.occupancy");
    return;
  }
  const double cells = cells_over_bounds(map, number(map, "sdf_resolution"), dim, 0);
  cap(cells > 0 ? cells : static_cast<double>(dim == 2 ? kAutoGridCells2d : kAutoGridCells3d), "the map's distance grid",
      "use a coarser sdf_resolution", "map.sdf_resolution");
}

// A built-in map named by the request brings its default problem: what the request leaves out
// (model, start, goal, radii, limits, time limit) is the map's own, as GET /api/maps/{name}
// shows it, and the map's params sit under the request's. A default time limit above this
// server's cap is the cap: the request did not ask for it.
void fill_from_default_problem(nlohmann::json& j, const MapLibrary& maps, const ServerConfig& cfg) {
  if (!j.contains("map") || !j["map"].is_string()) return;
  const auto d = maps.default_problem(j["map"].get<std::string>());
  if (!d || !d->is_object()) return;
  const bool own_limit = j.contains("time_limit_s");
  for (const char* key : {"model", "start", "goal", "robot_radius", "goal_radius", "limits", "time_limit_s"})
    if (!j.contains(key) && d->contains(key)) j[key] = (*d)[key];
  if (!own_limit && j.contains("time_limit_s") && j["time_limit_s"].is_number() &&
      j["time_limit_s"].get<double>() > cfg.max_time_limit_s)
    j["time_limit_s"] = cfg.max_time_limit_s;
  if (d->contains("params") && (*d)["params"].is_object() && !(*d)["params"].empty()) {
    if (!j.contains("params")) j["params"] = nlohmann::json::object();
    if (j["params"].is_object())
      for (const auto& [k, v] : (*d)["params"].items())
        if (!j["params"].contains(k)) j["params"][k] = v;
  }
}

}  // namespace

void rethrow_input_error(const std::exception& e) {
  if (auto* ie = dynamic_cast<const InputError*>(&e))
    throw ApiError(ie->wrong_type() ? 400 : 422, ie->wrong_type() ? "bad_request" : "invalid_value", ie->what(),
                   ie->field());
  if (dynamic_cast<const nlohmann::json::exception*>(&e))
    throw ApiError(400, "bad_request", std::string("a value in the request has the wrong type: ") + e.what());
  throw ApiError(422, "invalid_value", e.what());
}

nlohmann::json plan_warnings(const PlanJob& job) {
  nlohmann::json w = nlohmann::json::array();
  if (const auto hint = unreachable_goal_hint(*job.problem)) w.push_back({{"code", "goal_unreachable"}, {"message", *hint}});
  for (const std::string& name : job.ignored_params) {
    const std::vector<std::string> takers = planners_taking(name);
    w.push_back({{"code", "param_ignored"},
                 {"field", "params." + name},
                 {"message", "params." + name + " is not a parameter of " + job.planner() + " (" + name_list(takers, " and ") +
                                 (takers.size() == 1 ? " takes" : " take") + " it), so it changes nothing"}});
  }
  return w;
}

nlohmann::json plan_answer_json(const PlanResult& result, const PlanJob& job) {
  nlohmann::json out = plan_result_json(result, *job.problem, job.setup.seed);
  out["warnings"] = plan_warnings(job);
  return out;
}

PlanJob parse_plan_request(const std::string& body, const ServerConfig& cfg, MapLibrary& maps, bool run) {
  nlohmann::json j;
  try {
    j = parse_json_text(body, "the request body");
  } catch (const InputError& e) {
    throw ApiError(400, "malformed_json", e.what(), e.field());
  }
  if (!j.is_object()) throw ApiError(400, "bad_request", "the request body must be a JSON object (a problem)");
  PlanJob job;
  if (run) {
    if (j.contains("paused")) {
      if (!j["paused"].is_boolean()) throw ApiError(400, "bad_request", "paused must be true or false", "paused");
      job.start_paused = j["paused"].get<bool>();
      j.erase("paused");
    }
    if (j.contains("stream")) {
      const auto& s = j["stream"];
      if (!s.is_object()) throw ApiError(400, "bad_request", "stream must be an object", "stream");
      for (const auto& [k, v] : s.items()) {
        if (k == "windows" && v.is_boolean()) job.stream.windows = v.get<bool>();
        else if (k == "grid_size" && v.is_number_integer() && v.get<std::int64_t>() >= 0 && v.get<std::int64_t>() <= 32)
          job.stream.grid_size = static_cast<int>(v.get<std::int64_t>());
        else if (k == "windows_per_s" && v.is_number() && v.get<double>() >= 1.0 && v.get<double>() <= 1000.0)
          job.stream.windows_per_s = v.get<double>();
        else if (k == "max_tree_bytes_per_s" && v.is_number() && v.get<double>() >= 1e4 && v.get<double>() <= 1e9)
          job.stream.max_tree_bytes_per_s = v.get<double>();
        else
          throw ApiError(422, "invalid_value",
                         "stream." + k + " is not an option here (windows: true/false, grid_size: 0 to 32, windows_per_s: 1 to 1000, max_tree_bytes_per_s: 1e4 to 1e9)",
                         "stream." + k);
      }
      j.erase("stream");
    }
  }
  // The request's own parameter names, before the map's defaults join them.
  std::vector<std::string> asked;
  if (j.contains("params") && j["params"].is_object())
    for (const auto& [k, v] : j["params"].items()) asked.push_back(k);
  fill_from_default_problem(j, maps, cfg);
  job.problem_json = j;

  // The map: a built-in name, resolved inside --maps only, or an inline object.
  std::filesystem::path base = maps.dir();
  if (j.contains("map") && j["map"].is_string()) {
    const std::string name = j["map"].get<std::string>();
    const auto file = maps.map_file(name);
    if (!file) throw ApiError(404, "unknown_map", "there is no built-in map '" + clip_utf8(name, 100) + "' (GET /api/maps lists them)", "map");
    j["map"] = file->filename().string();
  }

  ProblemOptions po;
  po.max_time_limit_s = cfg.max_time_limit_s;
  po.max_inline_map_work = cfg.max_map_work;
  try {
    if (j.contains("map") && !j["map"].is_string()) check_inline_map(j["map"], cfg);
    job.problem = std::make_shared<Problem>(parse_problem(j, base, po, maps.cache()));
    PlanOverrides o;
    o.max_workers = cfg.max_workers;
    job.setup = prepare_plan(*job.problem, o);
    for (const std::string& name : asked)
      if (!takes(*job.setup.info, name)) job.ignored_params.push_back(name);
    const auto det = job.setup.params.find("deterministic");
    job.stream.by_count = det != job.setup.params.end() && det->second.number != 0.0;
  } catch (const ApiError&) {
    throw;
  } catch (const std::exception& e) {
    rethrow_input_error(e);
  }
  return job;
}

}  // namespace bowc::server
