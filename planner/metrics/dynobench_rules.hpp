#pragma once
// Dynobench's rules for a solution (their check_trajectory, as ../shared/dynobench/README.md
// states them), our `--rules dynobench`: looser than ours (metrics/feasibility.hpp), which
// replay exactly and sweep the footprint between states.
//   start:     the first state is the start (weighted distance <= 0.01);
//   goal:      the last is within the goal's tolerance (0.03, weighted);
//   dynamics:  each state is one Euler step of the one before under its action, within 0.01;
//   bounds:    actions within their bounds, states within theirs and x, y within the
//              environment, each to 0.01;
//   collision: no state's footprint penetrates an obstacle by more than 0.01 (states only).
// Distances are the goal's weighted distance (core/goal_state.hpp).
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "world/oriented_box.hpp"

namespace bowc {

// What their checker sees of a problem besides our Problem: the environment's bounds and boxes.
struct DynobenchScene {
  Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Zero();
  std::vector<OrientedBox> obstacles;
};

struct DynobenchVerdict {
  bool accepted = false;
  std::vector<std::string> reasons;
  // Named as their reports name them.
  double start_distance = 0.0, goal_distance = 0.0, max_jump = 0.0, max_collision = 0.0;
  double x_bound_distance = 0.0, u_bound_distance = 0.0;
};

inline constexpr double kDynobenchTolerance = 0.01;

// `problem` needs its goal_state and footprint (io/dynobench_problem.hpp makes both).
DynobenchVerdict check_dynobench_rules(const Problem& problem, const DynobenchScene& scene, const std::vector<State>& states,
                                       const std::vector<Control>& actions);

}  // namespace bowc
