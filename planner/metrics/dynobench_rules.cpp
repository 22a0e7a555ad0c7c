#include "metrics/dynobench_rules.hpp"

#include <algorithm>
#include <cmath>

namespace bowc {

DynobenchVerdict check_dynobench_rules(const Problem& p, const DynobenchScene& scene, const std::vector<State>& states,
                                       const std::vector<Control>& actions) {
  DynobenchVerdict v;
  const MotionModel& m = *p.model;
  auto fail = [&](std::string why) { v.reasons.push_back(std::move(why)); };
  if (!p.goal_state || !p.footprint) {
    fail("the problem has no goal state or footprint: Dynobench's rules judge Dynobench's problems");
    return v;
  }
  const std::vector<double>& w = p.goal_state->weights;
  if (states.empty() || actions.size() + 1 != states.size()) {
    fail("a solution needs N + 1 states for N actions (got " + std::to_string(states.size()) + " states, " +
         std::to_string(actions.size()) + " actions)");
    return v;
  }
  for (const State& s : states)
    if (s.size() != m.state_dim() || !s.allFinite()) {
      fail("a state has " + std::to_string(s.size()) + " numbers or is not finite; " + std::string(m.name()) + " has " +
           std::to_string(m.state_dim()));
      return v;
    }
  for (const Control& u : actions)
    if (u.size() != m.control_dim() || !u.allFinite()) {
      fail("an action has " + std::to_string(u.size()) + " numbers or is not finite; " + std::string(m.name()) + " has " +
           std::to_string(m.control_dim()));
      return v;
    }

  v.start_distance = weighted_distance(m, w, states.front(), p.start_state());
  v.goal_distance = weighted_distance(m, w, states.back(), p.goal_state->state);
  std::size_t worst_jump = 0;
  for (std::size_t k = 0; k < actions.size(); ++k) {
    const double j = weighted_distance(m, w, m.step(states[k], actions[k]), states[k + 1]);
    if (j > v.max_jump) v.max_jump = j, worst_jump = k + 1;
  }
  const Control lo = m.control_lower(), hi = m.control_upper();
  for (const Control& u : actions)
    for (int i = 0; i < u.size(); ++i) v.u_bound_distance = std::max({v.u_bound_distance, lo[i] - u[i], u[i] - hi[i]});
  std::size_t worst_collision = 0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const State& s = states[k];
    for (int i = 0; i < 2; ++i)
      v.x_bound_distance = std::max({v.x_bound_distance, scene.min[i] - s[i], s[i] - scene.max[i]});
    // A state limit broken by more than the tolerance counts by how far: found by widening it.
    if (!m.state_limit_violation(s, 0.0).empty()) {
      double lo_t = 0.0, hi_t = 1.0;
      if (!m.state_limit_violation(s, hi_t).empty()) lo_t = hi_t;
      else
        for (int it = 0; it < 40; ++it) {
          const double mid = 0.5 * (lo_t + hi_t);
          (m.state_limit_violation(s, mid).empty() ? hi_t : lo_t) = mid;
        }
      v.x_bound_distance = std::max(v.x_bound_distance, lo_t);
    }
    for (std::size_t part = 0; part < p.footprint->parts().size(); ++part) {
      const OrientedBox b = p.footprint->box(part, s);
      for (const OrientedBox& o : scene.obstacles) {
        const double depth = -signed_distance(b, o);
        if (depth > v.max_collision) v.max_collision = depth, worst_collision = k;
      }
    }
  }

  const double tol = kDynobenchTolerance;
  if (!(v.start_distance <= tol)) fail("the first state is " + std::to_string(v.start_distance) + " from the start");
  if (!(v.goal_distance <= p.goal_state->tolerance))
    fail("the last state is " + std::to_string(v.goal_distance) + " from the goal (tolerance " + std::to_string(p.goal_state->tolerance) + ")");
  if (!(v.max_jump <= tol))
    fail("state " + std::to_string(worst_jump) + " is " + std::to_string(v.max_jump) + " from one Euler step of the state and action before it");
  if (!(v.u_bound_distance <= tol)) fail("an action is " + std::to_string(v.u_bound_distance) + " outside its bounds");
  if (!(v.x_bound_distance <= tol)) fail("a state is " + std::to_string(v.x_bound_distance) + " outside its bounds");
  if (!(v.max_collision <= tol))
    fail("the footprint at state " + std::to_string(worst_collision) + " penetrates an obstacle by " + std::to_string(v.max_collision) + " m");
  v.accepted = v.reasons.empty();
  return v;
}

}  // namespace bowc
