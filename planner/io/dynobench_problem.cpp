#include "io/dynobench_problem.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <utility>
#include <vector>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "io/vector_map.hpp"
#include "model/model_registry.hpp"
#include "util/input_error.hpp"

namespace bowc {

namespace {

YAML::Node load_yaml(const std::filesystem::path& file, const std::string& field) {
  std::ifstream in(file);
  if (!in) throw InputError(field, "cannot read '" + file.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw InputError(field, "'" + file.string() + "' is not valid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
}

double number(const YAML::Node& n, const std::string& field) {
  try {
    const double v = n.as<double>();
    if (std::isfinite(v)) return v;
  } catch (const YAML::Exception&) {
  }
  throw InputError(field, field + " must be a finite number");
}

std::vector<double> numbers(const YAML::Node& n, const std::string& field, std::size_t size = 0) {
  if (!n || !n.IsSequence()) throw InputError(field, field + " must be a list of numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) v.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
  if (size && v.size() != size)
    throw InputError(field, field + " must have " + std::to_string(size) + " numbers (got " + std::to_string(v.size()) + ")");
  return v;
}

YAML::Node required(const YAML::Node& parent, const char* key, const std::string& field) {
  const YAML::Node n = parent[key];
  if (!n) throw InputError(field, field + " is missing");
  return n;
}

// Their parameter names -> our limits; applied where the model has the limit (a car's
// max_angular_vel bounds nothing of its state, for one).
// Their parameter names, ours for them (a name goes to whichever of ours the model has).
const std::vector<std::pair<std::string, std::string>>& limit_names() {
  static const std::vector<std::pair<std::string, std::string>> m = {
      {"max_vel", "v_max"},           {"min_vel", "v_min"},       {"max_angular_vel", "omega_max"},
      {"min_angular_vel", "omega_min"}, {"max_acc_abs", "a_max"}, {"max_angular_acc", "alpha_max"},
      {"max_steering_abs", "phi_max"}, {"l", "wheelbase"},        {"l", "arm"},
      {"max_f", "u_max"},             {"m", "mass"},              {"I", "inertia"},
  };
  return m;
}

}  // namespace

bool is_dynobench_problem(const std::filesystem::path& file) {
  try {
    const YAML::Node n = load_yaml(file, "");
    return n.IsMap() && n["environment"] && n["robots"];
  } catch (const std::exception&) {
    return false;
  }
}

DynobenchProblem read_dynobench_problem(const std::filesystem::path& file) {
  const YAML::Node root = load_yaml(file, "problem");
  if (!root.IsMap()) throw InputError("problem", "'" + file.string() + "' is not a Dynobench problem (a YAML mapping)");
  DynobenchProblem out;
  Problem& p = out.problem;
  p.name = root["name"] && root["name"].IsScalar() ? root["name"].as<std::string>() : file.stem().string();

  // The environment, as one of our vector maps of rects.
  const YAML::Node env = required(root, "environment", "environment");
  const auto lo = numbers(required(env, "min", "environment.min"), "environment.min", 2);
  const auto hi = numbers(required(env, "max", "environment.max"), "environment.max", 2);
  out.scene.min = {lo[0], lo[1]};
  out.scene.max = {hi[0], hi[1]};
  nlohmann::json map = {{"name", p.name}, {"dimension", 2}, {"bounds", {{"min", lo}, {"max", hi}}}, {"obstacles", nlohmann::json::array()}};
  if (const YAML::Node obs = env["obstacles"]) {
    if (!obs.IsSequence()) throw InputError("environment.obstacles", "environment.obstacles must be a list");
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const std::string f = "environment.obstacles[" + std::to_string(i) + "]";
      const YAML::Node type = obs[i]["type"];
      if (!type || type.as<std::string>("") != "box")
        throw InputError(f + ".type", f + ".type must be 'box' (the only obstacle Dynobench's 2-D problems use)");
      const auto c = numbers(required(obs[i], "center", f + ".center"), f + ".center", 2);
      const auto s = numbers(required(obs[i], "size", f + ".size"), f + ".size", 2);
      if (!(s[0] > 0 && s[1] > 0)) throw InputError(f + ".size", f + ".size must be positive");
      const Eigen::Vector2d a(c[0] - 0.5 * s[0], c[1] - 0.5 * s[1]), b(c[0] + 0.5 * s[0], c[1] + 0.5 * s[1]);
      out.scene.obstacles.push_back(OrientedBox::axis_aligned(a, b));
      map["obstacles"].push_back({{"type", "rect"}, {"min", {a[0], a[1]}}, {"max", {b[0], b[1]}}});
    }
  }
  p.world = std::make_shared<const World>(load_vector_map(map, file.parent_path(), "environment", p.name));

  // The robot: its system, then the system's model file.
  const YAML::Node robots = required(root, "robots", "robots");
  if (!robots.IsSequence() || robots.size() != 1)
    throw InputError("robots", "robots must list exactly one robot (multi-robot problems are not supported)");
  const YAML::Node robot = robots[0];
  const YAML::Node type = required(robot, "type", "robots[0].type");
  out.system = type.as<std::string>("");
  out.model_file = file.parent_path() / ".." / ".." / "models" / (out.system + ".yaml");
  if (!std::filesystem::exists(out.model_file))
    throw InputError("robots[0].type", "no model file for '" + out.system + "': expected " +
                                           out.model_file.lexically_normal().string() + " (Dynobench's layout: envs/SYSTEM/ beside models/)");
  const YAML::Node params = load_yaml(out.model_file, out.model_file.filename().string());
  const std::string mf = out.model_file.filename().string();
  LimitOverrides limits;
  auto model = make_model(out.system, {}, "robots[0].type");
  out.dt = params["dt"] ? number(params["dt"], mf + ": dt") : model->dt();
  if (std::abs(out.dt - model->dt()) > 1e-12)
    throw InputError(mf + ": dt", mf + " says dt = " + std::to_string(out.dt) + " s, but our " + out.system +
                                      " steps at " + std::to_string(model->dt()) + " s");
  for (const auto& [theirs, ours] : limit_names()) {
    if (!params[theirs]) continue;
    bool has = false;
    for (const auto& s : model->limit_specs()) has = has || s.name == ours;
    if (has) limits[ours] = number(params[theirs], mf + ": " + theirs);
  }
  if (const YAML::Node h = params["hitch_lengths"]) limits["hitch_length"] = numbers(h, mf + ": hitch_lengths", 1)[0];
  p.model = make_model(out.system, limits, "robots[0].type", mf);

  // The footprint: the body's rectangle, and a trailer's behind the hitch.
  if (params["shape"] && params["shape"].as<std::string>("") != "box")
    throw InputError(mf + ": shape", "only box footprints are supported (" + mf + " says '" + params["shape"].as<std::string>("") + "')");
  const auto size = numbers(required(params, "size", mf + ": size"), mf + ": size", 2);
  std::vector<Footprint::Part> parts{{p.model->heading_index(), 0.0, size[0], size[1]}};
  if (const YAML::Node trailer = params["size_trailer"]) {
    const auto ts = numbers(trailer, mf + ": size_trailer", 2);
    const auto angles = p.model->other_angle_indices();
    if (angles.empty()) throw InputError(mf + ": size_trailer", out.system + " has no trailer angle in its state");
    parts.push_back({angles[0], -p.model->limit("hitch_length"), ts[0], ts[1]});
  }
  try {
    p.footprint = std::make_shared<const Footprint>(parts);
  } catch (const std::invalid_argument& e) {
    throw InputError(mf + ": size", e.what());
  }
  p.robot_radius = p.footprint->inscribed_radius();

  // Start and goal, whole states.
  const int n = p.model->state_dim();
  auto state = [&](const char* key) {
    const std::string f = std::string("robots[0].") + key;
    const auto v = numbers(required(robot, key, f), f, static_cast<std::size_t>(n));
    State s(n);
    for (int i = 0; i < n; ++i) s[i] = v[static_cast<std::size_t>(i)];
    return s;
  };
  const State start = state("start"), goal = state("goal");
  p.start_full = start;
  p.start.assign(start.data(), start.data() + p.model->position_dim());
  p.start.push_back(start[p.model->heading_index()]);
  out.distance_weights = numbers(required(params, "distance_weights", mf + ": distance_weights"), mf + ": distance_weights");
  if (out.distance_weights.size() != p.model->distance_groups().size())
    throw InputError(mf + ": distance_weights", mf + ": distance_weights must have " + std::to_string(p.model->distance_groups().size()) +
                                                    " weights for " + out.system);
  p.goal_state = GoalState{goal, out.distance_weights, kDynobenchGoalTolerance};
  p.goal = p.model->position(goal);
  // Every state within the tolerance has its position within this disc.
  p.goal_radius = kDynobenchGoalTolerance / out.distance_weights[0];
  p.time_limit_s = 10.0;

  for (const auto& [key, s] : {std::pair{"start", start}, std::pair{"goal", goal}}) {
    const std::string f = std::string("robots[0].") + key;
    const double c = p.footprint->clearance_exact(*p.world, s);
    if (!(c > 0.0))
      throw InputError(f, f + ": the robot's footprint there overlaps an obstacle or leaves the environment (by " + std::to_string(-c) + " m)");
    if (auto v = p.model->state_limit_violation(s, 1e-9); !v.empty()) throw InputError(f, f + ": " + v);
    (std::string(key) == "start" ? p.start_clearance : p.goal_clearance) = c;
  }
  return out;
}

}  // namespace bowc
