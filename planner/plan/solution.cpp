#include "plan/solution.hpp"

#include "core/robot_checks.hpp"
#include "metrics/feasibility.hpp"

namespace bowc {

std::optional<Trajectory> assemble_solution(const Problem& problem, std::vector<Control> controls,
                                            std::string* why) {
  const MotionModel& m = *problem.model;
  Trajectory t = replay(m, problem.start_state(), controls);
  // Cut at the first state inside the goal region: the rest is motion nobody asked for.
  std::size_t end = t.states.size();
  for (std::size_t k = 1; k < t.states.size(); ++k)
    if (reaches_goal(problem, t.states[k])) {
      end = k + 1;
      break;
    }
  t.states.resize(end);
  t.controls.resize(end - 1);
  t.solved = true;
  const FeasibilityReport rep = check_feasibility(problem, t);
  if (!rep.ok) {
    if (why) *why = rep.reasons.empty() ? "infeasible" : rep.reasons.front();
    return std::nullopt;
  }
  return t;
}

}  // namespace bowc
