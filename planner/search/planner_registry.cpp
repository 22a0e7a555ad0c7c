#include <chrono>

#include "baselines/ompl_planner.hpp"

#include "metrics/feasibility.hpp"
#include "metrics/trajectory_metrics.hpp"
#include "search/bowconnect.hpp"
#include "search/planner.hpp"
#include "util/input_error.hpp"

namespace bowc {

std::vector<std::string> planner_names() {
  std::vector<std::string> names = {"bowconnect", "bow"};
  for (const auto& n : ompl_planner_names()) names.push_back(n);
  return names;
}

std::unique_ptr<Planner> make_planner(const std::string& name) {
  if (name == "bowconnect") return std::make_unique<BowConnectPlanner>(false);
  if (name == "bow") return std::make_unique<BowConnectPlanner>(true);
  if (is_ompl_planner(name)) return std::make_unique<OmplPlanner>(name);
  std::string all;
  const auto names = planner_names();
  for (std::size_t i = 0; i < names.size(); ++i) all += (i ? (i + 1 == names.size() ? " or " : ", ") : "") + names[i];
  throw InputError("planner", "unknown planner '" + name + "': expected " + all);
}

PlanResult plan(const std::string& planner_name, const PlanRequest& request) {
  auto planner = make_planner(planner_name);
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r = planner->solve(request);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double elapsed = r.solve_time_s >= 0 ? r.solve_time_s : wall;
  const Problem& p = *request.problem;
  r.trajectory.planner = planner_name;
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
  r.trajectory.stats = r.stats;
  r.trajectory.stats["first_solution_time_s"] = r.solved ? r.first_solution_time_s : 0.0;
  if (!r.solved) r.trajectory.stats["message"] = r.message;
  return r;
}

}  // namespace bowc
