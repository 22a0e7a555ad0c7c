#pragma once
// The planner interface every algorithm implements (BOW, BOWConnect, the OMPL baselines),
// and the registry that names them.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/problem.hpp"
#include "io/trajectory.hpp"
#include "search/observer.hpp"
#include "search/param_spec.hpp"
#include "search/run_gate.hpp"

namespace bowc {

struct PlanRequest {
  const Problem* problem = nullptr;
  std::uint64_t seed = 1;
  double time_limit_s = 5.0;
  nlohmann::json params = nlohmann::json::object();
  const std::atomic<bool>* cancel = nullptr;  // checked at least once per window
  PlanObserver* observer = nullptr;
  RunGate* gate = nullptr;  // pause/step (BOW planners); nullptr: never paused
};

struct PlanResult {
  bool solved = false;
  Trajectory trajectory;     // replayed from the start and checked; empty when not solved
  std::string message;       // why not, when not solved
  nlohmann::json stats = nlohmann::json::object();
  double first_solution_time_s = 0.0;
  double solve_time_s = -1.0;  // when set, the planning time (excludes the planner's teardown)
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  virtual const std::vector<ParamSpec>& param_specs() const = 0;
  virtual bool supports_gate() const { return false; }  // honours PlanRequest::gate
  // Throws InputError (naming params.<key>) for parameters solve() would refuse.
  virtual void check_params(const nlohmann::json& params) const = 0;
  virtual PlanResult solve(const PlanRequest& request) = 0;
};

std::vector<std::string> planner_names();
// Throws InputError("planner", "unknown planner 'x': expected ...").
std::unique_ptr<Planner> make_planner(const std::string& name);

// Runs a planner and enforces the project's invariant on its answer: a solved result is
// the replay of its controls from the start and passes check_feasibility, or it is turned
// into a failure. Adds planning time and "metrics".
PlanResult plan(const std::string& planner, const PlanRequest& request);

}  // namespace bowc
