#pragma once
// The JSON summary of a validated problem (what `bowconnect check` prints and what the API
// will show): the map's size and dimension, the clearances of start and goal, the model.
#include <nlohmann/json.hpp>

#include "io/problem.hpp"

namespace bowc {

nlohmann::json world_summary(const World& world);
nlohmann::json model_summary(const MotionModel& model);
nlohmann::json problem_summary(const Problem& problem);

}  // namespace bowc
