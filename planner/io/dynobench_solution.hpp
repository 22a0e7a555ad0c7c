#pragma once
// Solutions in Dynobench's format: YAML with "states" (N + 1 lists of numbers) and "actions"
// (N), angles wrapped into [-pi, pi) as their systems keep them. Their reference solutions
// carry more keys (cost, feasibility flags), which are read past.
#include <filesystem>
#include <vector>

#include "core/trajectory.hpp"

namespace bowc {

struct DynobenchSolution {
  std::vector<State> states;
  std::vector<Control> actions;
};

// Sized by the model; InputError names "states[k]" or "actions[k]".
DynobenchSolution read_dynobench_solution(const std::filesystem::path& file, const MotionModel& model);

// states, actions, and cost (the duration, s) as their checker reads them.
std::string dynobench_solution_yaml(const Trajectory& t, const MotionModel& model);

}  // namespace bowc
