#include "core/reachability.hpp"

#include <cstdio>

#include "world/cost_to_go.hpp"

namespace bowc {

std::optional<std::string> unreachable_goal_hint(const Problem& p) {
  const Vec3 start = p.model->position(p.start_state());
  const auto field = cost_to_go(p.world, p.goal, p.goal_radius, p.robot_radius, start);
  if (!field || field->reachable(start)) return std::nullopt;
  char radius[32];
  std::snprintf(radius, sizeof radius, "%.2f", p.robot_radius);
  return std::string("the goal cannot be reached from the start by a robot of radius ") + radius +
         " m: no way round the obstacles is wide enough (on the map's grid); the planner will use its whole time "
         "limit. Move the goal or the start, or shrink robot_radius";
}

}  // namespace bowc
