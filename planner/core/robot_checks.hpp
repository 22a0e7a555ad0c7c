#pragma once
// The two questions every planner asks of a problem's robot, answered in one place for
// both kinds of robot: the disc of our own problems and the rectangles of Dynobench's.
#include <vector>

#include "core/problem.hpp"
#include "model/steering.hpp"

namespace bowc {

// The robot swept from state a to state b: its footprint when it has one, else the disc of
// `radius` (the robot's, or more with a growth margin) along the segment between positions.
inline bool robot_motion_free(const Problem& p, const State& a, const State& b, double radius) {
  if (p.footprint) return p.footprint->motion_free(*p.world, a, b);
  return p.world->motion_free(p.model->position(a), p.model->position(b), radius);
}

// The robot along consecutive states (a bridge's): each step as robot_motion_free.
inline bool robot_path_free(const Problem& p, const std::vector<State>& states, double radius) {
  for (std::size_t k = 0; k + 1 < states.size(); ++k)
    if (!robot_motion_free(p, states[k], states[k + 1], radius)) return false;
  return true;
}

// Whether a bridge from a to b is worth steering: its preview (steering.hpp), when the
// steering has one, is free. Counts the pairs it turns down.
inline bool steering_preview_free(const Problem& p, const SteeringFunction& steering, const State& a, const State& b,
                                  double radius, BridgeCounters& counters) {
  const std::vector<State> preview = steering.preview(a, b);
  counters.steps += static_cast<long>(preview.size());
  if (preview.empty() || robot_path_free(p, preview, radius)) return true;
  ++counters.preview_rejections;
  return false;
}

// Whether state s has reached the goal: the goal state within its tolerance, else the goal
// disc (by a hair less than its radius, so that rounding never decides).
inline bool reaches_goal(const Problem& p, const State& s) {
  if (p.goal_state) return reaches(*p.model, *p.goal_state, s);
  return (p.model->position(s) - p.goal).norm() <= p.goal_radius * (1.0 - 1e-9);
}

}  // namespace bowc
