#pragma once
// A planning problem (FORMATS.md), validated: every field has been checked, the map is
// loaded, the model is built with its limit overrides, and start and goal are known to be
// on the map and collision-free. Nothing downstream re-validates.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/motion_model.hpp"
#include "util/types.hpp"
#include "world/world.hpp"

namespace bowc {

struct Problem {
  std::string name;
  nlohmann::json raw;                  // the problem JSON as given
  std::filesystem::path base_dir;      // the folder relative map paths resolve against
  std::shared_ptr<const World> world;
  std::shared_ptr<const MotionModel> model;
  double robot_radius = 0.0;
  std::vector<double> start;           // pose: [x, y, theta] or [x, y, z, yaw]
  Vec3 goal = Vec3::Zero();
  double goal_radius = 0.0;
  double time_limit_s = 5.0;
  std::string planner = "bowconnect";
  std::optional<std::uint64_t> seed;
  nlohmann::json params = nlohmann::json::object();
  std::optional<double> baseline_time_limit_s;
  double start_clearance = 0.0;        // exact clearance of the robot at start / goal (m)
  double goal_clearance = 0.0;

  State start_state() const { return model->rest_state(start); }
};

struct ProblemOptions {
  std::optional<std::string> model;    // overrides/provides "model" (CLI --model)
  double max_time_limit_s = 3600.0;    // longer budgets are refused, not silently clipped
  // A single problem without a model: load it once per model its map fits (as problems of
  // a set always are) instead of refusing it.
  bool every_fitting_model = false;
};

// Loaded worlds shared between the problems of a set, or a server's requests (maps are
// expensive to build). Thread-safe.
class WorldCache {
 public:
  std::shared_ptr<const World> file(const std::filesystem::path& path);

 private:
  std::mutex mutex_;
  std::map<std::filesystem::path, std::shared_ptr<const World>> worlds_;
};

// Validates one problem object. `field` prefixes messages ("problems[3]" in a set).
Problem parse_problem(const nlohmann::json& j, const std::filesystem::path& base_dir,
                      const ProblemOptions& options, WorldCache& cache,
                      const std::string& field = "");

// The models a problem may be planned with: its own "model", else those its map fits.
std::vector<std::string> candidate_models(const nlohmann::json& problem, int map_dimension);

// One problem, or every (problem, model) pair of a problem set, from a file. A problem of a
// set without a model fits every model its map allows.
struct LoadedProblems {
  std::vector<Problem> problems;
  bool is_set = false;
  std::vector<int> set_index;  // for a set: each problem's index in "problems"
};
LoadedProblems load_problems(const std::filesystem::path& path, const ProblemOptions& options);

}  // namespace bowc
