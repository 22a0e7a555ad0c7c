#pragma once
// Whether a problem's goal can be reached at all, said before planning: on the cost-to-go
// grid at the robot's radius (world/cost_to_go.hpp), whose passable cells keep open every gap
// the robot fits through. No path there means none anywhere: a planner would only use up its
// time limit. The field is the one the guided planners build, and it is kept with the world.
#include <optional>
#include <string>

#include "core/problem.hpp"

namespace bowc {

// A message a person can act on when the goal cannot be reached from the start; nothing when
// it may be (the grid is optimistic, so the planner may still fail).
std::optional<std::string> unreachable_goal_hint(const Problem& problem);

}  // namespace bowc
