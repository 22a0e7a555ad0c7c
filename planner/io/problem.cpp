#include "io/problem.hpp"

#include <cmath>
#include <sstream>

#include "io/dynobench_problem.hpp"
#include "io/json_fields.hpp"
#include "io/json_text.hpp"
#include "model/model_registry.hpp"
#include "util/input_error.hpp"
#include "util/name_list.hpp"
#include "io/map_loader.hpp"

namespace bowc {

namespace {

// The default models that move in `dim` dimensions.
std::vector<std::string> models_of_dimension(int dim) {
  std::vector<std::string> out;
  for (const auto& name : default_model_names())
    if (make_model(name)->position_dim() == dim) out.push_back(name);
  return out;
}

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string fmt(double v, int precision = 3) {
  std::ostringstream ss;
  ss.setf(std::ios::fixed);
  ss.precision(precision);
  ss << v;
  return ss.str();
}

std::string point_text(const Vec3& p, int dim) {
  std::string s = "(" + fmt(p[0]) + ", " + fmt(p[1]);
  if (dim == 3) s += ", " + fmt(p[2]);
  return s + ")";
}

bool inside_bounds(const World& w, const Vec3& p) {
  for (int i = 0; i < w.dimension(); ++i)
    if (p[i] < w.bounds().min[i] || p[i] > w.bounds().max[i]) return false;
  return true;
}

std::string bounds_text(const World& w) {
  std::string s;
  for (int i = 0; i < w.dimension(); ++i) {
    if (i) s += " x ";
    s += "[" + fmt(w.bounds().min[i]) + ", " + fmt(w.bounds().max[i]) + "]";
  }
  return s;
}

// Where a robot of radius r at p stands: off the map, in collision, or free.
double check_placement(const World& w, const Vec3& p, double r, const std::string& what,
                       const std::string& field) {
  if (!inside_bounds(w, p))
    throw InputError(field, what + " is off the map: " + point_text(p, w.dimension()) +
                                " is outside the bounds " + bounds_text(w));
  const double c = w.clearance_exact(p) - r;
  if (c < 0.0)
    throw InputError(field, what + " is inside an obstacle (clearance " + fmt(c, 2) +
                                " m for a robot of radius " + fmt(r) + " m); move it or shrink robot_radius");
  return c;
}

void reject_unknown_keys(const nlohmann::json& j, const std::string& prefix) {
  static const char* known[] = {"name", "map", "model", "models", "robot_radius", "start", "goal",
                                "goal_radius", "time_limit_s", "planner", "seed", "params",
                                "limits", "baseline_time_limit_s", "note", "description"};
  for (const auto& [key, v] : j.items()) {
    (void)v;
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    // Unknown fields are allowed by FORMATS.md ("fields not listed here may be added"), but
    // a misspelt required one is the classic mistake: catch the near misses only.
    if (!ok && (key == "robot_raduis" || key == "radius" || key == "time_limit" || key == "goal_raduis"))
      throw InputError(join(prefix, key), "unknown field '" + key + "' in " +
                                              (prefix.empty() ? "the problem" : prefix) +
                                              ": did you mean robot_radius, goal_radius or time_limit_s?");
  }
}

}  // namespace

std::shared_ptr<const World> WorldCache::file(const std::filesystem::path& path) {
  std::error_code ec;  // a name the system refuses (too long, say) is the user's to fix
  const auto key = std::filesystem::weakly_canonical(path, ec);
  if (ec) throw InputError("map", "map file '" + path.filename().string() + "' cannot be read: " + ec.message());
  std::lock_guard lock(mutex_);  // one load at a time: concurrent requests for a map share it
  if (auto it = worlds_.find(key); it != worlds_.end()) return it->second;
  auto w = std::make_shared<const World>(load_map_file(path));
  worlds_[key] = w;
  return w;
}

std::vector<std::string> candidate_models(const nlohmann::json& problem, int map_dimension) {
  if (problem.contains("model") && problem["model"].is_string()) return {problem["model"].get<std::string>()};
  std::vector<std::string> out;
  if (problem.contains("models") && problem["models"].is_array()) {
    for (const auto& m : problem["models"])
      if (m.is_string()) out.push_back(m.get<std::string>());
    if (!out.empty()) return out;
  }
  return models_of_dimension(map_dimension);
}

Problem parse_problem(const nlohmann::json& j, const std::filesystem::path& base_dir,
                      const ProblemOptions& options, WorldCache& cache, const std::string& prefix) {
  if (!j.is_object())
    throw InputError(prefix, (prefix.empty() ? std::string("the problem") : prefix) +
                                 " must be a JSON object (got " + describe(j) + ")", true);
  reject_unknown_keys(j, prefix);
  Problem p;
  if (j.contains("name")) p.name = require_string(j["name"], join(prefix, "name"));

  // Map: a path relative to the problem file, or an inline map object.
  const std::string map_field = join(prefix, "map");
  if (!j.contains("map")) throw InputError(map_field, map_field + " is missing: give a map file path or an inline map object");
  if (j["map"].is_string()) {
    p.world = cache.file(base_dir / j["map"].get<std::string>());
  } else if (j["map"].is_object()) {
    p.world = std::make_shared<const World>(load_map_json(j["map"], base_dir, map_field, options.max_inline_map_work));
  } else {
    throw InputError(map_field, map_field + " must be a file path or a map object (got " + describe(j["map"]) + ")");
  }
  const int dim = p.world->dimension();

  // Model and its limit overrides.
  const std::string model_field = join(prefix, "model");
  std::string model_name;
  if (options.model) {
    model_name = *options.model;
  } else if (j.contains("model")) {
    model_name = require_string(j["model"], model_field);
  } else {
    throw InputError(model_field, model_field + " is missing: name one of " + name_list(model_names(), " or ") +
                                      (options.model_flag.empty() ? "" : " (or pass " + options.model_flag + ")"));
  }
  std::map<std::string, double> limits;
  const std::string limits_field = join(prefix, "limits");
  if (j.contains("limits")) {
    if (!j["limits"].is_object())
      throw InputError(limits_field, limits_field + " must be an object keyed by model name (got " + describe(j["limits"]) + ")");
    const auto names = model_names();
    for (const auto& [key, v] : j["limits"].items()) {
      (void)v;
      if (std::find(names.begin(), names.end(), key) == names.end())
        throw InputError(limits_field + "." + key, "unknown model '" + key + "' in " + limits_field +
                                                       ": expected " + name_list(names, " or "));
    }
    if (j["limits"].contains(model_name)) {
      const std::string own = limits_field + "." + model_name;
      const auto& l = j["limits"][model_name];
      if (!l.is_object()) throw InputError(own, own + " must be an object of limit names to numbers");
      for (const auto& [key, value] : l.items()) limits[key] = require_finite(value, own + "." + key);
    }
  }
  p.model = make_model(model_name, limits, options.model ? "model" : model_field,
                       limits_field + "." + model_name);
  if (p.model->position_dim() != dim)
    throw InputError(model_field, "model '" + model_name + "' moves in " + std::to_string(p.model->position_dim()) +
                                      "-D but the map is " + std::to_string(dim) + "-D: use " +
                                      name_list(models_of_dimension(dim), " or "));

  const std::string rr = join(prefix, "robot_radius");
  if (!j.contains("robot_radius")) throw InputError(rr, rr + " is missing: the robot's disc/sphere radius in metres");
  p.robot_radius = require_positive(j["robot_radius"], rr);

  const std::string sf = join(prefix, "start"), gf = join(prefix, "goal");
  if (!j.contains("start")) throw InputError(sf, sf + " is missing: give the start pose");
  if (!j.contains("goal")) throw InputError(gf, gf + " is missing: give the goal position");
  p.start = require_finite_array(j["start"], sf, static_cast<std::size_t>(p.model->pose_dim()));
  const auto goal = require_finite_array(j["goal"], gf, static_cast<std::size_t>(dim));
  for (int i = 0; i < dim; ++i) p.goal[i] = goal[i];
  const std::string grf = join(prefix, "goal_radius");
  if (!j.contains("goal_radius")) throw InputError(grf, grf + " is missing: the goal region's radius in metres");
  p.goal_radius = require_positive(j["goal_radius"], grf);

  const std::string tf = join(prefix, "time_limit_s");
  if (j.contains("time_limit_s")) p.time_limit_s = require_positive(j["time_limit_s"], tf);
  if (p.time_limit_s > options.max_time_limit_s)
    throw InputError(tf, tf + " is " + fmt(p.time_limit_s, 1) + " s, above the cap of " +
                             fmt(options.max_time_limit_s, 0) + " s: ask for less");
  if (j.contains("baseline_time_limit_s"))
    p.baseline_time_limit_s = require_positive(j["baseline_time_limit_s"], join(prefix, "baseline_time_limit_s"));
  if (j.contains("planner")) p.planner = require_string(j["planner"], join(prefix, "planner"));
  if (j.contains("seed")) p.seed = require_seed(j["seed"], join(prefix, "seed"));
  if (j.contains("params")) p.params = params_from_json(j["params"], join(prefix, "params"));

  Vec3 start_pos = Vec3::Zero();
  for (int i = 0; i < dim; ++i) start_pos[i] = p.start[i];
  p.start_clearance = check_placement(*p.world, start_pos, p.robot_radius, sf.empty() ? "start" : sf, sf);
  p.goal_clearance = check_placement(*p.world, p.goal, p.robot_radius, gf.empty() ? "goal" : gf, gf);
  return p;
}

LoadedProblems load_problems(const std::filesystem::path& path, const ProblemOptions& options) {
  if (!opens_with_brace(path)) {
    if (is_dynobench_problem(path)) {
      DynobenchProblem d = read_dynobench_problem(path);
      if (options.model && *options.model != d.system)
        throw InputError("model", "a Dynobench problem is planned with its own system (" + d.system + "), not " +
                                      (options.model_flag.empty() ? std::string("model") : options.model_flag) + " " +
                                      *options.model);
      LoadedProblems out;
      out.json.push_back({{"name", d.problem.name}, {"model", d.system},
                          {"dynobench", std::filesystem::absolute(path).lexically_normal().string()}});
      out.problems.push_back(std::move(d.problem));
      out.set_index.push_back(-1);
      out.dynobench_scene = std::move(d.scene);
      return out;
    }
    const std::string ext = path.extension().string();
    if ((ext == ".yaml" || ext == ".yml") && std::filesystem::exists(path))
      throw InputError("problem", "'" + path.filename().string() +
                                      "' is YAML but not a Dynobench problem (no environment and robots): our problems are "
                                      "JSON (docs/FORMATS.md), and a ROS map's YAML is a map, named by a problem's \"map\"");
  }
  const nlohmann::json j = read_json_file(path);
  const auto base = path.parent_path();
  WorldCache cache;
  LoadedProblems out;
  // One problem, once with its own model (or the given one), else once per model it fits.
  auto add = [&](const nlohmann::json& pj, int index, const std::string& f, bool expand) {
    if (options.model || !expand || (pj.is_object() && pj.contains("model"))) {
      out.problems.push_back(parse_problem(pj, base, options, cache, f));
      out.set_index.push_back(index);
      out.json.push_back(pj);
      return;
    }
    int dim = 2;
    if (pj.is_object() && pj.contains("map") && pj["map"].is_string())
      dim = cache.file(base / pj["map"].get<std::string>())->dimension();
    else if (pj.is_object() && pj.contains("map") && pj["map"].is_object() && pj["map"].contains("dimension") &&
             pj["map"]["dimension"] == 3)
      dim = 3;
    for (const auto& m : candidate_models(pj, dim)) {
      ProblemOptions o = options;
      o.model = m;
      out.problems.push_back(parse_problem(pj, base, o, cache, f));
      out.set_index.push_back(index);
      out.json.push_back(pj);
    }
  };
  if (j.is_object() && j.contains("problems")) {
    out.is_set = true;
    if (!j["problems"].is_array() || j["problems"].empty())
      throw InputError("problems", "problems must be a non-empty array of problems");
    for (std::size_t i = 0; i < j["problems"].size(); ++i)
      add(j["problems"][i], static_cast<int>(i), "problems[" + std::to_string(i) + "]", true);
  } else {
    add(j, -1, "", options.every_fitting_model);
  }
  return out;
}

ParamValues params_from_json(const nlohmann::json& params, const std::string& field) {
  ParamValues out;
  if (params.is_null()) return out;
  if (!params.is_object()) throw InputError(field, field + " must be an object (got " + describe(params) + ")", true);
  for (const auto& [key, v] : params.items()) {
    const std::string f = field + "." + key;
    if (v.is_boolean()) {
      out[key] = param_flag(v.get<bool>());
    } else if (!v.is_number()) {
      // Which of the two the parameter takes is its planner's to say; both are named here.
      throw InputError(f, f + " must be a number, or true or false (got " + describe(v) + ")", true);
    } else {
      const double x = require_finite(v, f);
      out[key] = ParamValue{x, false, describe(v)};
    }
  }
  return out;
}

nlohmann::json to_json(const ParamValues& params) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : params) j[k] = v.boolean ? nlohmann::json(v.number != 0.0) : nlohmann::json(v.number);
  return j;
}

nlohmann::json standalone_problem_json(nlohmann::json j, const std::filesystem::path& base_dir, const std::string& model) {
  if (j.contains("map") && j["map"].is_string()) j["map"] = (base_dir / j["map"].get<std::string>()).string();
  j.erase("models");
  j["model"] = model;
  return j;
}

}  // namespace bowc
