#include "io/plan_json.hpp"

#include "io/trajectory_json.hpp"

namespace bowc {

nlohmann::json to_json(const TrajectoryMetrics& m) {
  return {{"length_m", m.length_m},
          {"duration_s", m.duration_s},
          {"avg_speed", m.avg_speed},
          {"avg_jerk", m.avg_jerk},
          {"min_clearance_m", m.min_clearance_m}};
}

nlohmann::json to_json(const std::vector<ParamSpec>& specs) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& s : specs) {
    nlohmann::json d = s.type == "boolean" ? nlohmann::json(s.default_value != 0.0)
                       : s.type == "integer" ? nlohmann::json(static_cast<long>(s.default_value))
                                             : nlohmann::json(s.default_value);
    nlohmann::json applies = nlohmann::json::object();
    for (const auto& [capability, value] : s.applies_to) applies[capability] = value;
    a.push_back({{"name", s.name}, {"type", s.type}, {"default", d}, {"min", s.min}, {"max", s.max},
                 {"description", s.description}, {"applies_to", applies}});
  }
  return a;
}

nlohmann::json planner_info_json(const PlannerInfo& info) {
  return {{"name", info.name},
          {"description", info.description},
          {"supports_pause", info.supports_gate},
          {"observable", info.observable},
          {"baseline", info.baseline},
          {"params", to_json(info.params)}};
}

nlohmann::json plan_result_json(const PlanResult& r, const Problem& p, std::uint64_t seed) {
  nlohmann::json out = to_json(r.trajectory);
  out["stats"] = r.stats;
  out["seed"] = seed;
  if (r.solved) {
    out["metrics"] = to_json(compute_metrics(r.trajectory, *p.model, *p.world, p.robot_radius));
  } else {
    // The same keys, null: a program reading an answer's metrics need not ask first whether it solved.
    out["metrics"] = to_json(TrajectoryMetrics{});
    for (auto& [k, v] : out["metrics"].items()) v = nullptr;
    out["message"] = r.message;
  }
  return out;
}

}  // namespace bowc
