#include "search/planner_params.hpp"

#include "util/input_error.hpp"

namespace bowc {

const std::vector<ParamSpec>& bow_param_specs() {
  const BowParams d;  // the defaults live in one place: BowParams' initialisers
  static const std::vector<ParamSpec> specs = {
      {"window_s", "number", d.window_s, 0.3, 10.0, "BOW horizon: how long each candidate control is held (s)"},
      {"commit_s", "number", d.commit_s, 0.0, 5.0, "how much of the best rollout joins the tree per window (s); 0 = a third of window_s"},
      {"lookahead_s", "number", d.lookahead_s, 0.0, 10.0, "collision-free motion a candidate needs beyond the committed part (s)"},
      {"initial_samples", "integer", static_cast<double>(d.initial_samples), 1, 32, "random controls per window before the GP steers"},
      {"bo_samples", "integer", static_cast<double>(d.bo_samples), 0, 32, "acquisition-chosen controls per window"},
      {"acquisition_candidates", "integer", static_cast<double>(d.acquisition_candidates), 8, 5000, "random points the acquisition is maximised over"},
      {"acquisition_refine", "integer", static_cast<double>(d.acquisition_refine), 0, 1000, "local perturbations of the best acquisition point"},
      {"length_scale", "number", d.length_scale, 0.02, 5.0, "SE kernel length-scale in the unit control cube"},
      {"clearance_cap", "number", d.clearance_cap, 0.05, 5.0, "the constraint GP learns min(clearance margin, cap) (m)"},
      {"safety_margin", "number", d.safety_margin, 0.0, 0.5, "extra radius while growing trees (m)"},
      {"goal_bias", "number", d.goal_bias, 0.0, 1.0, "probability of steering at the goal (backward trees: the start)"},
      {"connect_bias", "number", d.connect_bias, 0.0, 1.0, "probability of steering at another tree's node"},
      {"workers", "integer", static_cast<double>(d.workers), 0, 64, "worker trees; 0 = the hardware threads (at least 2); 1 = one forward tree"},
      {"backward_share", "number", d.backward_share, 0.0, 1.0, "fraction of the workers that grow backward trees from the goal (rounded down; at least one tree grows forward); 0 = every worker grows its own forward tree"},
      {"deterministic", "boolean", d.deterministic ? 1.0 : 0.0, 0, 1, "interleave the workers on one thread so that a seed fixes the result"},
      {"connect_radius", "number", d.connect_radius, 0.0, 10.0, "how near two trees' states must be to try a bridge (m); 0 = max(1 m, three robot radii)"},
      {"car_heading_weight", "number", d.car_heading_weight, 0.0, 10.0, "bicycle only: windows start from the node minimising distance + weight * turning radius * bearing error to the target; 0 = nearest by distance"},
      {"car_cell_cap", "integer", static_cast<double>(d.car_cell_cap), 0, 1000, "bicycle only: at most this many nodes per robot-radius cell are window starts (0 = all)"},
      {"car_cell_cap_per_heading", "integer", static_cast<double>(d.car_cell_cap_per_heading), 0, 100, "bicycle only: beyond car_cell_cap, this many more window starts per cell for each 45-degree facet of the heading (0 = none)"},
      {"car_retire_no_progress", "boolean", d.car_retire_no_progress ? 1.0 : 0.0, 0, 1, "bicycle only: a window that commits motion but gets no nearer its target counts as a failure of its node"},
      {"car_lattice", "boolean", d.car_lattice ? 1.0 : 0.0, 0, 1, "bicycle only: once every window start of the forward tree has retired, it grows breadth first by the setpoints {0, 0.5, 1}^2 (stop/half/full speed x right lock/straight/left lock) instead of from its root alone"},
  };
  return specs;
}

BowParams parse_bow_params(const nlohmann::json& params, const std::string& field) {
  BowParams p;
  for (const auto& [n, x] : read_params(params, bow_param_specs(), field)) {
    if (n == "window_s") p.window_s = x;
    else if (n == "commit_s") p.commit_s = x;
    else if (n == "lookahead_s") p.lookahead_s = x;
    else if (n == "initial_samples") p.initial_samples = static_cast<int>(x);
    else if (n == "bo_samples") p.bo_samples = static_cast<int>(x);
    else if (n == "acquisition_candidates") p.acquisition_candidates = static_cast<int>(x);
    else if (n == "acquisition_refine") p.acquisition_refine = static_cast<int>(x);
    else if (n == "length_scale") p.length_scale = x;
    else if (n == "clearance_cap") p.clearance_cap = x;
    else if (n == "safety_margin") p.safety_margin = x;
    else if (n == "goal_bias") p.goal_bias = x;
    else if (n == "connect_bias") p.connect_bias = x;
    else if (n == "workers") p.workers = static_cast<int>(x);
    else if (n == "backward_share") p.backward_share = x;
    else if (n == "deterministic") p.deterministic = x != 0.0;
    else if (n == "connect_radius") p.connect_radius = x;
    else if (n == "car_heading_weight") p.car_heading_weight = x;
    else if (n == "car_cell_cap") p.car_cell_cap = static_cast<int>(x);
    else if (n == "car_cell_cap_per_heading") p.car_cell_cap_per_heading = static_cast<int>(x);
    else if (n == "car_retire_no_progress") p.car_retire_no_progress = x != 0.0;
    else if (n == "car_lattice") p.car_lattice = x != 0.0;
  }
  if (p.commit() > p.window_s)
    throw InputError(field + ".commit_s", field + ".commit_s must not exceed " + field + ".window_s");
  if (p.initial_samples + p.bo_samples > 48)
    throw InputError(field + ".bo_samples", "initial_samples + bo_samples must be at most 48 (the GP's capacity)");
  return p;
}

}  // namespace bowc
