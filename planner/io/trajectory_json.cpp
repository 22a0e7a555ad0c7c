#include "io/trajectory_json.hpp"

#include "io/json_fields.hpp"
#include "util/input_error.hpp"

namespace bowc {

Trajectory trajectory_from_json(const nlohmann::json& j, const MotionModel& model) {
  if (!j.is_object()) throw InputError("", "a trajectory must be a JSON object");
  Trajectory t;
  if (j.contains("solved")) {
    if (!j["solved"].is_boolean())
      throw InputError("solved", "solved must be true or false (got " + describe(j["solved"]) + ")", true);
    t.solved = j["solved"].get<bool>();
  }
  if (j.contains("planner") && j["planner"].is_string()) t.planner = j["planner"];
  if (j.contains("model") && j["model"].is_string()) t.model = j["model"];
  if (j.contains("dt")) t.dt = require_finite(j["dt"], "dt");
  if (j.contains("planning_time_s") && j["planning_time_s"].is_number()) t.planning_time_s = j["planning_time_s"];
  auto read_rows = [&](const char* key, int width, auto& out) {
    if (!j.contains(key)) return;
    if (!j[key].is_array()) throw InputError(key, std::string(key) + " must be an array");
    for (std::size_t k = 0; k < j[key].size(); ++k) {
      const auto v = require_finite_array(j[key][k], std::string(key) + "[" + std::to_string(k) + "]",
                                          static_cast<std::size_t>(width));
      typename std::decay_t<decltype(out)>::value_type row(width);
      for (int i = 0; i < width; ++i) row[i] = v[static_cast<std::size_t>(i)];
      out.push_back(row);
    }
  };
  read_rows("states", model.state_dim(), t.states);
  read_rows("controls", model.control_dim(), t.controls);
  return t;
}

nlohmann::json to_json(const Trajectory& t) {
  nlohmann::json states = nlohmann::json::array(), controls = nlohmann::json::array();
  for (const auto& s : t.states) states.push_back(std::vector<double>(s.data(), s.data() + s.size()));
  for (const auto& u : t.controls) controls.push_back(std::vector<double>(u.data(), u.data() + u.size()));
  return {{"solved", t.solved},   {"planner", t.planner}, {"model", t.model},
          {"dt", t.dt},           {"states", states},     {"controls", controls},
          {"planning_time_s", t.planning_time_s}};
}
}  // namespace bowc
