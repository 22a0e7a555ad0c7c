#pragma once
// Builds problems from inline JSON for tests, without files.
#include <string>

#include <nlohmann/json.hpp>

#include "io/problem.hpp"

namespace bowc::test {

// The JSON of a problem on an inline map; `patch` is merged over the defaults (JSON merge patch).
inline nlohmann::json problem_json(const nlohmann::json& patch) {
  nlohmann::json j = {
      {"map", {{"dimension", 2}, {"bounds", {{"min", {-20, -20}}, {"max", {20, 20}}}}, {"obstacles", nlohmann::json::array()}}},
      {"model", "unicycle"},
      {"robot_radius", 0.3},
      {"start", {0, 0, 0}},
      {"goal", {5, 0}},
      {"goal_radius", 0.3},
      {"time_limit_s", 5.0}};
  if (patch.is_object()) j.merge_patch(patch);
  return j;
}

// That problem, validated.
inline Problem make_problem(const nlohmann::json& patch, const std::filesystem::path& base = ".") {
  WorldCache cache;
  return parse_problem(problem_json(patch), base, {}, cache);
}

// A bicycle at rest in a dead end 2.7 m wide, open to the south, near its east wall and
// facing the closed north end (the shape of intel's start pocket): it leaves only by a half
// turn at full left lock (turning circle 1.64 m, disc 0.8 m), passing the west wall with 6 cm
// to spare. `closed` walls the south end too. The goal lies 6 m south.
inline nlohmann::json car_dead_end(bool closed = false) {
  nlohmann::json walls = {{{"type", "rect"}, {"min", {-0.5, -2}}, {"max", {0, 2.5}}},
                          {{"type", "rect"}, {"min", {2.7, -2}}, {"max", {3.2, 2.5}}},
                          {{"type", "rect"}, {"min", {-0.5, 2.0}}, {"max", {3.2, 2.5}}}};
  if (closed) walls.push_back({{"type", "rect"}, {"min", {-0.5, -2.5}}, {"max", {3.2, -2}}});
  return {{"map", {{"bounds", {{"min", {-5, -10}}, {"max", {8, 5}}}}, {"obstacles", walls}}},
          {"model", "bicycle"},
          {"robot_radius", 0.4},
          {"start", {2.2, 0.0, 1.5707963267948966}},
          {"goal", {1.3, -6}},
          {"goal_radius", 0.5}};
}

}  // namespace bowc::test
