#pragma once
// Dynobench's problem files (envs/<system>/<problem>.yaml: "environment" with "min", "max"
// and axis-aligned "box" obstacles given by "center" and "size"; "robots" with the system's
// "type", a whole "start" state and a whole "goal" state) as our Problems, recognised by
// their content. The system's parameters come from its model file, models/<system>.yaml two
// folders up, as in Dynobench's own layout: its bounds become the model's limits, its "size"
// (and a trailer's "size_trailer" and "hitch_lengths") the rectangles of the footprint, its
// "distance_weights" the goal's weighted distance, reached within 0.03 as their checker asks.
#include <filesystem>
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "metrics/dynobench_rules.hpp"

namespace bowc {

struct DynobenchProblem {
  Problem problem;
  std::string system;                  // robots[0].type, e.g. "unicycle1_v0"
  std::filesystem::path model_file;    // where its parameters were read
  DynobenchScene scene;                // their bounds and boxes, for their rules
  std::vector<double> distance_weights;
  double dt = 0.1;
};

inline constexpr double kDynobenchGoalTolerance = 0.03;

// Whether the file is a Dynobench problem: YAML whose top level has "environment" and "robots".
bool is_dynobench_problem(const std::filesystem::path& file);

// Reads and validates one; InputError names the field ("robots[0].start", "environment.obstacles[2].size",
// or the model file's key) and what to do about it.
DynobenchProblem read_dynobench_problem(const std::filesystem::path& file);

}  // namespace bowc
