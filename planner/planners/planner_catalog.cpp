#include "planners/planner_catalog.hpp"

#include <algorithm>
#include <chrono>

#include "baselines/ompl_planner.hpp"
#include "metrics/feasibility.hpp"
#include "search/bowconnect.hpp"
#include "util/input_error.hpp"
#include "util/name_list.hpp"

namespace bowc {

const std::vector<PlannerInfo>& planner_catalog() {
  static const std::vector<PlannerInfo> all = [] {
    std::vector<PlannerInfo> v = bow_planner_infos();
    for (auto& i : ompl_planner_infos()) v.push_back(std::move(i));
    return v;
  }();
  return all;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const auto& i : planner_catalog()) names.push_back(i.name);
  return names;
}

const PlannerInfo& planner_info(const std::string& name, const std::string& field) {
  for (const auto& i : planner_catalog())
    if (i.name == name) return i;
  throw InputError(field, "unknown planner '" + name + "': expected " + name_list(planner_names(), " or "));
}

void check_param_names(const PlannerInfo& planner, const ParamValues& params, const std::string& field) {
  for (const auto& [name, value] : params) {
    if (!planners_taking(name).empty()) continue;
    std::vector<std::string> own;
    for (const auto& spec : planner.params) own.push_back(spec.name);
    throw InputError(field + "." + name, field + "." + name + " is not a parameter of " + planner.name + " (nor of any other planner); " +
                                             planner.name + " takes " + name_list(own, " and "));
  }
}

bool takes(const PlannerInfo& planner, const std::string& param) {
  return std::any_of(planner.params.begin(), planner.params.end(), [&](const ParamSpec& spec) { return spec.name == param; });
}

std::vector<std::string> planners_taking(const std::string& param) {
  std::vector<std::string> takers;
  for (const auto& i : planner_catalog())
    if (takes(i, param)) takers.push_back(i.name);
  return takers;
}

PlanResult plan(const PlannerInfo& info, Planner& planner, const PlanRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r = planner.solve(request);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Time a paused run spent waiting at its gate is not planning time (plan/run_gate.hpp).
  const double paused = request.gate ? request.gate->paused_seconds() : 0.0;
  const double elapsed = std::max(0.0, (r.solve_time_s >= 0 ? r.solve_time_s : wall) - paused);
  const Problem& p = *request.problem;
  r.trajectory.planner = info.name;
  r.trajectory.model = std::string(p.model->name());
  r.trajectory.planning_time_s = elapsed;
  if (r.solved) {
    // The invariant, enforced once more at the boundary: whatever a planner returns must be
    // the replay of its controls and pass every check, or it is not a solution.
    const Trajectory replayed = replay(*p.model, p.start_state(), r.trajectory.controls);
    bool same = replayed.states.size() == r.trajectory.states.size();
    for (std::size_t k = 0; same && k < replayed.states.size(); ++k)
      same = (replayed.states[k] - r.trajectory.states[k]).cwiseAbs().maxCoeff() == 0.0;
    const FeasibilityReport rep = check_feasibility(p, r.trajectory);
    if (!same || !rep.ok) {
      r.solved = false;
      r.message = "planner returned an infeasible trajectory (" +
                  (same ? (rep.reasons.empty() ? std::string("?") : rep.reasons.front()) : std::string("not a replay")) +
                  "); rejected";
      r.trajectory.states.clear();
      r.trajectory.controls.clear();
    }
  }
  r.trajectory.solved = r.solved;
  if (r.solved) r.first_solution_time_s = r.first_solution_time_s > 0 ? r.first_solution_time_s : elapsed;
  r.stats["first_solution_time_s"] = r.solved ? r.first_solution_time_s : 0.0;
  if (!r.solved) r.stats["message"] = r.message;
  return r;
}

}  // namespace bowc
