#include "benchmark/random_problems.hpp"

#include <cmath>

#include "io/json_text.hpp"
#include "io/map_loader.hpp"
#include "io/problem.hpp"
#include "util/input_error.hpp"
#include "util/rng.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {

namespace {

// A position where the robot fits with the margin to spare, drawn uniformly over the bounds.
std::optional<Vec3> free_point(const World& w, Rng& rng, double clearance) {
  for (int tries = 0; tries < 20000; ++tries) {
    Vec3 p = Vec3::Zero();
    for (int a = 0; a < w.dimension(); ++a) p[a] = rng.uniform(w.bounds().min[a] + clearance, w.bounds().max[a] - clearance);
    if (w.clearance(p) >= clearance && w.clearance_exact(p) >= clearance) return p;
  }
  return std::nullopt;
}

std::vector<double> coords(const Vec3& p, int dim) { return std::vector<double>(p.data(), p.data() + dim); }

}  // namespace

nlohmann::json random_problems(const std::filesystem::path& input, const RandomProblemOptions& o) {
  namespace fs = std::filesystem;
  if (o.count < 1 || o.count > 100000) throw InputError("--random", "--random must be between 1 and 100000");
  const fs::path file = fs::absolute(input);
  // A problem file lends its robot and settings; a map file only its map.
  nlohmann::json base = nlohmann::json::object();
  fs::path map_file = file;
  std::string ext = file.extension().string();
  if (ext == ".json") {
    const nlohmann::json j = read_json_file(file, "MAP");
    if (j.is_object() && j.contains("problems"))
      throw InputError("MAP", "give a map or a single problem, not a problem set");
    if (j.is_object() && j.contains("map")) {
      if (!j["map"].is_string()) throw InputError("MAP", "the template problem's map must be a file (inline maps have no path to share)");
      base = j;
      map_file = fs::weakly_canonical(file.parent_path() / j["map"].get<std::string>());
    }
  }
  const auto shared_world = std::make_shared<const World>(load_map_file(map_file));
  const World& world = *shared_world;
  const int dim = world.dimension();
  const double robot = base.contains("robot_radius") ? base["robot_radius"].get<double>() : o.robot_radius;
  const double goal_radius = base.contains("goal_radius") ? base["goal_radius"].get<double>() : o.goal_radius;
  const double clearance = robot + o.margin_m;
  double diagonal = 0.0;
  for (int a = 0; a < dim; ++a) diagonal += std::pow(world.bounds().max[a] - world.bounds().min[a], 2);
  const double min_path = o.min_path_m.value_or(std::min(8.0, 0.4 * std::sqrt(diagonal)));

  Rng rng(o.seed * 0x9E3779B97F4A7C15ull + 7);
  nlohmann::json problems = nlohmann::json::array();
  int attempts = 0;
  while (static_cast<int>(problems.size()) < o.count) {
    if (++attempts > 200 * o.count)
      throw InputError("MAP", "found only " + std::to_string(problems.size()) + " problems with a path of at least " +
                                  std::to_string(min_path) + " m for a robot of radius " + std::to_string(robot) +
                                  " m on this map; ask for a shorter --min-path");
    const auto goal = free_point(world, rng, clearance);
    const auto start = free_point(world, rng, clearance);
    if (!goal || !start) throw InputError("MAP", "the map has no room for a robot of radius " + std::to_string(robot) + " m");
    // The goal's field is built once per goal; a few starts are tried against it.
    const CostToGo field(world, *goal, goal_radius, robot, nullptr, /*strict=*/true);
    const double path = field.at(*start);
    if (!(path < CostToGo::kUnreachable) || path < min_path) continue;
    // Facing along the way to the goal.
    const Vec3 ahead = field.ahead(*start, 1.0) - *start;
    const double heading = std::atan2(ahead[1], ahead[0]);
    nlohmann::json p = base;
    p.erase("name");
    p.erase("description");
    p.erase("seed");
    // Named after the input file (a template problem names its set) and the model, so that
    // sets made from several inputs can run in one bench.
    p["name"] = file.stem().stem().string() + (o.model ? "-" + *o.model : std::string()) + "-random-" +
                std::to_string(o.seed) + "-" + std::to_string(problems.size());
    p["map"] = map_file.string();
    p["robot_radius"] = robot;
    p["goal_radius"] = goal_radius;
    std::vector<double> s = coords(*start, dim);
    s.push_back(heading);
    p["start"] = s;
    p["goal"] = coords(*goal, dim);
    if (!base.contains("time_limit_s")) p["time_limit_s"] = o.time_limit_s;
    if (o.model) {
      p["model"] = *o.model;
      p.erase("models");
    }
    p["field_cost_m"] = std::round(path * 1000.0) / 1000.0;  // the cost-to-go from the start (path length, tight spots weighted)
    problems.push_back(p);
  }
  return {{"problems", problems}, {"generated", {{"map", map_file.string()}, {"seed", o.seed}, {"count", o.count},
                                                 {"robot_radius", robot}, {"min_path_m", min_path}}}};
}

}  // namespace bowc
