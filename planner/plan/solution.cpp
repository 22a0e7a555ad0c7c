#include "plan/solution.hpp"

#include "core/robot_checks.hpp"
#include "model/steering.hpp"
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

std::optional<Trajectory> shorten_by_steering(const Problem& problem, const Trajectory& t) {
  const MotionModel& m = *problem.model;
  const SteeringFunction* steering = m.steering();
  if (!problem.goal_state || !steering || t.controls.empty()) return std::nullopt;
  const std::size_t n = t.controls.size();
  // Greedy, from the start: at every third state, the farthest later state (every third, and
  // the goal state itself) that the steering reaches in fewer steps, in sight and free of
  // obstacles, is jumped to. Targets the steering declines (a moving state, for a model that
  // steers only to rest) are skipped by their score.
  std::vector<Control> out;
  State cur = t.states[0];
  bool changed = false;
  for (std::size_t i = 0; i < n;) {
    bool jumped = false;
    for (std::size_t j = n; i % 3 == 0 && j >= i + 3 && !jumped; j = (j == n ? (n - 1) / 3 * 3 : j - 3)) {
      const State& target = j == n ? problem.goal_state->state : t.states[j];
      // The budget first (scoring is cheaper than a look along the way), then in sight, then
      // the fastest bridge that is free: a slower kind may pass where a faster one hits a wall.
      const double budget = m.dt() * static_cast<double>(j - i) - 1e-9;
      if (steering->alternatives(cur, target, budget).empty()) continue;
      if (!problem.world->motion_free(m.position(cur), m.position(target), problem.robot_radius)) continue;
      BridgeCounters counters;
      SteeredBridge bridge = steer_free(problem, *steering, cur, target, problem.robot_radius, counters,
                                        {.budget = budget, .max_controls = j - i});
      if (!bridge.free) continue;
      out.insert(out.end(), bridge.free->controls.begin(), bridge.free->controls.end());
      cur = bridge.free->states.back();
      i = j;
      jumped = changed = true;
    }
    if (jumped) continue;
    out.push_back(t.controls[i]);
    cur = m.step(cur, t.controls[i]);
    ++i;
  }
  if (!changed || out.size() >= n) return std::nullopt;
  auto shorter = assemble_solution(problem, std::move(out));
  if (!shorter) return std::nullopt;
  shorter->planner = t.planner;
  shorter->planning_time_s = t.planning_time_s;
  return shorter;
}

}  // namespace bowc
