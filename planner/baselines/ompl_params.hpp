#pragma once
// The settings of the OMPL baselines, in one documented table (see param_spec.hpp). They
// match what the paper's baselines had to live with: the model's own 0.1 s control period,
// the problem's control bounds and goal disc, and OMPL's own defaults where the paper is
// silent.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plan/param_table.hpp"

namespace bowc {

struct OmplParams {
  // OMPL propagates in steps of the model's dt (0.1 s, MODELS.md): a control is held for a
  // whole number of steps between these bounds, sampled uniformly by OMPL.
  int min_control_steps = 1;
  int max_control_steps = 20;
  double goal_bias = 0.05;           // OMPL's default for rrt, est, kpiece, pdst and sst
  // KPIECE1, EST and PDST discretise a projection; ours is the robot's position, with
  // this many cells along each axis of the map (OMPL's own default rule is 20).
  int projection_cells = 20;
  double sst_selection_radius = 0.2;  // OMPL's defaults, in the state-space metric
  double sst_pruning_radius = 0.1;
  // Weight of the wrapped heading difference (m per rad) in the state-space metric that
  // nearest-neighbour queries use; velocity components count with weight 1.
  double heading_weight = 0.5;
};

const ParamTable<OmplParams>& ompl_param_table();
OmplParams parse_ompl_params(const ParamValues& params, const std::string& field = "params");
nlohmann::json to_json(const OmplParams& p);  // for the stats

}  // namespace bowc
