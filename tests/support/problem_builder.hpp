#pragma once
// Builds problems from inline JSON for tests, without files.
#include <string>

#include <nlohmann/json.hpp>

#include "io/problem.hpp"

namespace bowc::test {

// A problem on an inline map; `patch` is merged over the defaults (JSON merge patch).
inline Problem make_problem(const nlohmann::json& patch, const std::filesystem::path& base = ".") {
  nlohmann::json j = {
      {"map", {{"dimension", 2}, {"bounds", {{"min", {-20, -20}}, {"max", {20, 20}}}}, {"obstacles", nlohmann::json::array()}}},
      {"model", "unicycle"},
      {"robot_radius", 0.3},
      {"start", {0, 0, 0}},
      {"goal", {5, 0}},
      {"goal_radius", 0.3},
      {"time_limit_s", 5.0}};
  if (patch.is_object()) j.merge_patch(patch);
  WorldCache cache;
  return parse_problem(j, base, {}, cache);
}

}  // namespace bowc::test
