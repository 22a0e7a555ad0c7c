#pragma once
// The two questions every planner asks of a problem's robot, answered in one place for
// both kinds of robot: the disc of our own problems and the rectangles of Dynobench's.
#include <limits>
#include <optional>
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

// What a caller of steer_free() will accept of an alternative, besides being free.
struct SteerLimits {
  double budget = std::numeric_limits<double>::infinity();  // its score below this (s)
  std::size_t max_controls = std::numeric_limits<std::size_t>::max();  // fewer controls than this
  // Its preview within this of b in every component (m or rad): a bridge Newton moves far
  // from the preview that was checked for walls may sweep them.
  double max_preview_error = std::numeric_limits<double>::infinity();
};

// What steering from a to b gave: the first of the steering's alternatives within the limits
// (fastest first) whose preview (when it has one) is free and whose bridge is free; else the
// last bridge that steered but sweeps a wall (an observer is shown it). Counts the previews
// turned down.
struct SteeredBridge {
  std::optional<Bridge> free;
  std::optional<Bridge> blocked;
  int tried = 0;  // alternatives steered (0: every one turned down on its preview, or none would try)
};
inline SteeredBridge steer_free(const Problem& p, const SteeringFunction& steering, const State& a, const State& b,
                                double radius, BridgeCounters& counters, const SteerLimits& limits = {}) {
  SteeredBridge out;
  for (const SteeringFunction* option : steering.alternatives(a, b, limits.budget)) {
    const std::vector<State> preview = option->preview(a, b);
    counters.steps += static_cast<long>(preview.size());
    if (!preview.empty() && (preview.size() > limits.max_controls ||
                             state_distance(*p.model, preview.back(), b) > limits.max_preview_error ||
                             !robot_path_free(p, preview, radius))) {
      ++counters.preview_rejections;
      continue;
    }
    ++out.tried;
    auto bridge = option->steer(a, b, counters);
    if (!bridge || bridge->controls.size() >= limits.max_controls) continue;
    if (robot_path_free(p, bridge->states, radius)) {
      out.free = std::move(bridge);
      return out;
    }
    out.blocked = std::move(bridge);
  }
  return out;
}

// Whether state s has reached the goal: the goal state within its tolerance, else the goal
// disc (by a hair less than its radius, so that rounding never decides).
inline bool reaches_goal(const Problem& p, const State& s) {
  if (p.goal_state) return reaches(*p.model, *p.goal_state, s);
  return (p.model->position(s) - p.goal).norm() <= p.goal_radius * (1.0 - 1e-9);
}

}  // namespace bowc
