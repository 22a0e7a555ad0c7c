#pragma once
// Random valid problems on a map, for measuring what no one tuned on: start and goal where
// the robot fits with room to spare, the goal reachable for the robot's disc (a strict
// cost-to-go field leads there) and at least some path length away, the start at rest facing along its
// way to the goal. Seeded: the same seed gives the same problems.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace bowc {

struct RandomProblemOptions {
  int count = 100;
  std::uint64_t seed = 1;
  // The robot and the rest of each problem come from a template problem when the input is
  // one (its model, radius, goal radius, limits, time limit and params); from these otherwise.
  double robot_radius = 0.3;
  double goal_radius = 0.3;
  double time_limit_s = 10.0;
  std::optional<std::string> model;      // none: every model that fits the map
  std::optional<double> min_path_m;      // none: min(8 m, 40% of the map's diagonal)
  double margin_m = 0.05;                // clearance beyond the robot's radius at start and goal
};

// A problem set ({"problems": [...]}) on the map that `input` is or names (a map file, or a
// problem whose map is used). Map paths in the result are absolute. Throws InputError.
nlohmann::json random_problems(const std::filesystem::path& input, const RandomProblemOptions& options);

}  // namespace bowc
