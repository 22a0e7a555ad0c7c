#include "io/summary.hpp"

#include "world/sdf_grid.hpp"

namespace bowc {

nlohmann::json world_summary(const World& w) {
  const int d = w.dimension();
  std::vector<double> lo, hi, size;
  for (int i = 0; i < d; ++i) {
    lo.push_back(w.bounds().min[i]);
    hi.push_back(w.bounds().max[i]);
    size.push_back(w.bounds().max[i] - w.bounds().min[i]);
  }
  return {{"name", w.name()},
          {"dimension", d},
          {"bounds", {{"min", lo}, {"max", hi}}},
          {"size_m", size},
          {"sdf", {{"resolution_m", w.sdf().resolution()}, {"cells", w.sdf().cell_count()}}}};
}

nlohmann::json limits_json(const MotionModel& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& l : m.limit_specs()) j[l.name] = m.limit(l.name);
  return j;
}

nlohmann::json model_summary(const MotionModel& m) {
  return {{"name", m.name()},
          {"state", std::vector<std::string>(m.state_names().begin(), m.state_names().end())},
          {"control", std::vector<std::string>(m.control_names().begin(), m.control_names().end())},
          {"limits", limits_json(m)}};
}

nlohmann::json problem_summary(const Problem& p) {
  nlohmann::json j;
  if (!p.name.empty()) j["name"] = p.name;
  j["map"] = world_summary(*p.world);
  j["model"] = model_summary(*p.model);
  j["robot_radius"] = p.robot_radius;
  j["start"] = {{"pose", p.start}, {"clearance_m", p.start_clearance}};
  std::vector<double> goal(p.goal.data(), p.goal.data() + p.world->dimension());
  j["goal"] = {{"position", goal}, {"radius", p.goal_radius}, {"clearance_m", p.goal_clearance}};
  j["time_limit_s"] = p.time_limit_s;
  return j;
}

}  // namespace bowc
