#pragma once
// A planning problem, validated (io/problem.hpp reads one from FORMATS.md's JSON): every field
// has been checked, the map is loaded, the model is built with its limit overrides, and start
// and goal are known to be on the map and collision-free. Nothing downstream re-validates.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/goal_state.hpp"
#include "core/param_values.hpp"
#include "model/motion_model.hpp"
#include "util/types.hpp"
#include "world/footprint.hpp"
#include "world/world.hpp"

namespace bowc {

struct Problem {
  std::string name;
  std::shared_ptr<const World> world;
  std::shared_ptr<const MotionModel> model;
  double robot_radius = 0.0;
  std::vector<double> start;           // pose: [x, y, theta] or [x, y, z, yaw]
  Vec3 goal = Vec3::Zero();
  double goal_radius = 0.0;
  double time_limit_s = 5.0;
  std::string planner = "bowconnect";
  std::optional<std::uint64_t> seed;
  ParamValues params;
  std::optional<double> baseline_time_limit_s;  // the budget of baseline planners, when it differs
  double start_clearance = 0.0;        // exact clearance of the robot at start / goal (m)
  double goal_clearance = 0.0;
  // Dynobench's problems (io/dynobench_problem.hpp) start from a whole state, may end at one
  // (goal and goal_radius then hold its position and a disc around it), and have rectangles
  // for a footprint (the robot is otherwise the disc of robot_radius).
  std::optional<State> start_full;
  std::optional<GoalState> goal_state;
  std::shared_ptr<const Footprint> footprint;

  State start_state() const { return start_full ? *start_full : model->rest_state(start); }
};

}  // namespace bowc
