#pragma once
// The trajectory of FORMATS.md: states[k] at time k*dt, controls[k] held from states[k] to
// states[k+1]. A Trajectory is only ever built by replaying controls through the model
// (replay()), so its states are the model's own integration by construction.
#include <string>
#include <vector>

#include "model/motion_model.hpp"
#include "util/types.hpp"

namespace bowc {

struct Trajectory {
  bool solved = false;
  std::string planner;
  std::string model;
  double dt = kDt;
  std::vector<State> states;
  std::vector<Control> controls;
  double planning_time_s = 0.0;
};

// Integrates controls from start with the model: the only way planners make trajectories.
Trajectory replay(const MotionModel& model, const State& start, const std::vector<Control>& controls);

}  // namespace bowc
