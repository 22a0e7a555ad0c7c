#pragma once
// Trajectories as FORMATS.md's JSON, both ways.
#include <nlohmann/json.hpp>

#include "core/trajectory.hpp"

namespace bowc {

// Reads a trajectory JSON; states and controls are sized by the model. Throws InputError.
Trajectory trajectory_from_json(const nlohmann::json& j, const MotionModel& model);

// The trajectory JSON, without "stats" or "metrics" (plan results add them: io/plan_result_json.hpp).
nlohmann::json to_json(const Trajectory& t);

}  // namespace bowc
