#pragma once
// Reading planning problems (FORMATS.md) into validated Problems (core/problem.hpp).
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/problem.hpp"
#include "metrics/dynobench_rules.hpp"
#include "world/world.hpp"

namespace bowc {

struct ProblemOptions {
  std::optional<std::string> model;    // overrides/provides "model" (CLI --model)
  std::string model_flag;              // the caller's option that provides a model, named when it is missing
  double max_time_limit_s = 3600.0;    // longer budgets are refused, not silently clipped
  double max_inline_map_work = 0.0;    // > 0: an inline map costlier to build is refused (load_vector_map)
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

// Validates one problem object. `field` prefixes messages ("problems[3]" in a set). Relative
// map paths resolve against base_dir.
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
  std::vector<nlohmann::json> json;  // each problem's object as written
  std::optional<DynobenchScene> dynobench_scene;  // a Dynobench problem's bounds and boxes, for their rules
};
LoadedProblems load_problems(const std::filesystem::path& path, const ProblemOptions& options);

// The "params" object of a problem (or of a request) as ParamValues: each value a number or
// true/false, else an InputError naming <field>.<key>.
ParamValues params_from_json(const nlohmann::json& params, const std::string& field = "params");
nlohmann::json to_json(const ParamValues& params);

// A problem object made self-contained: a relative map path made absolute against base_dir,
// and the model fixed (a problem of a set may fit several).
nlohmann::json standalone_problem_json(nlohmann::json problem, const std::filesystem::path& base_dir,
                                       const std::string& model);

}  // namespace bowc
