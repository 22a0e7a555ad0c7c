#include "baselines/ompl_params.hpp"

#include "util/input_error.hpp"

namespace bowc {

const std::vector<ParamSpec>& ompl_param_specs() {
  const OmplParams d;
  static const std::vector<ParamSpec> specs = {
      {"min_control_steps", "integer", static_cast<double>(d.min_control_steps), 1, 100,
       "shortest time a sampled control is held, in 0.1 s steps"},
      {"max_control_steps", "integer", static_cast<double>(d.max_control_steps), 1, 100,
       "longest time a sampled control is held, in 0.1 s steps"},
      {"goal_bias", "number", d.goal_bias, 0.0, 1.0, "probability of sampling the goal region as the target"},
      {"projection_cells", "integer", static_cast<double>(d.projection_cells), 2, 1000,
       "cells along each map axis of the position projection (kpiece, est, pdst)"},
      {"sst_selection_radius", "number", d.sst_selection_radius, 0.0, 100.0, "SST's selection radius (state metric)"},
      {"sst_pruning_radius", "number", d.sst_pruning_radius, 0.0, 100.0, "SST's pruning radius (state metric)"},
      {"heading_weight", "number", d.heading_weight, 0.0, 10.0, "metres per radian of heading in the state metric"},
  };
  return specs;
}

OmplParams parse_ompl_params(const nlohmann::json& params, const std::string& field) {
  OmplParams p;
  for (const auto& [n, x] : read_params(params, ompl_param_specs(), field)) {
    if (n == "min_control_steps") p.min_control_steps = static_cast<int>(x);
    else if (n == "max_control_steps") p.max_control_steps = static_cast<int>(x);
    else if (n == "goal_bias") p.goal_bias = x;
    else if (n == "projection_cells") p.projection_cells = static_cast<int>(x);
    else if (n == "sst_selection_radius") p.sst_selection_radius = x;
    else if (n == "sst_pruning_radius") p.sst_pruning_radius = x;
    else if (n == "heading_weight") p.heading_weight = x;
  }
  if (p.min_control_steps > p.max_control_steps)
    throw InputError(field + ".min_control_steps", field + ".min_control_steps must not exceed " + field + ".max_control_steps");
  return p;
}

nlohmann::json to_json(const OmplParams& p) {
  return {{"min_control_steps", p.min_control_steps}, {"max_control_steps", p.max_control_steps},
          {"propagation_step_s", 0.1}, {"goal_bias", p.goal_bias}, {"projection", "position"},
          {"projection_cells", p.projection_cells}, {"sst_selection_radius", p.sst_selection_radius},
          {"sst_pruning_radius", p.sst_pruning_radius}, {"heading_weight", p.heading_weight}};
}

}  // namespace bowc
