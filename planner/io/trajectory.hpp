#pragma once
// The trajectory of FORMATS.md: states[k] at time k*dt, controls[k] held from states[k] to
// states[k+1]. A Trajectory is only ever built by replaying controls through the model
// (replay()), so its states are the model's own integration by construction.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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
  nlohmann::json stats = nlohmann::json::object();
};

// Integrates controls from start with the model: the only way planners make trajectories.
Trajectory replay(const MotionModel& model, const State& start, const std::vector<Control>& controls);

// Reads a trajectory JSON; states and controls are sized by the model. Throws InputError.
Trajectory trajectory_from_json(const nlohmann::json& j, const MotionModel& model);

}  // namespace bowc

namespace bowc {
// The trajectory JSON of FORMATS.md, without "metrics" (the caller adds them).
nlohmann::json to_json(const Trajectory& t);
}  // namespace bowc
