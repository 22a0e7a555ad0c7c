#include "baselines/ompl_params.hpp"

#include "util/input_error.hpp"

namespace bowc {

const ParamTable<OmplParams>& ompl_param_table() {
  using P = OmplParams;
  static const ParamTable<OmplParams> table({
      {"min_control_steps", &P::min_control_steps, 1, 100, "shortest time a sampled control is held, in 0.1 s steps"},
      {"max_control_steps", &P::max_control_steps, 1, 100, "longest time a sampled control is held, in 0.1 s steps"},
      {"goal_bias", &P::goal_bias, 0.0, 1.0, "probability of sampling the goal region as the target"},
      {"projection_cells", &P::projection_cells, 2, 1000, "cells along each map axis of the position projection (kpiece, est, pdst)"},
      {"sst_selection_radius", &P::sst_selection_radius, 0.0, 100.0, "SST's selection radius (state metric)"},
      {"sst_pruning_radius", &P::sst_pruning_radius, 0.0, 100.0, "SST's pruning radius (state metric)"},
      {"heading_weight", &P::heading_weight, 0.0, 10.0, "metres per radian of heading in the state metric"},
  });
  return table;
}

OmplParams parse_ompl_params(const ParamValues& params, const std::string& field) {
  OmplParams p = ompl_param_table().parse(params, field);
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
