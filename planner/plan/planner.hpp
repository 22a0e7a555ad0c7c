#pragma once
// The interface every planning algorithm implements (BOW, BOWConnect, the OMPL baselines),
// and what describes one without building it (PlannerInfo). A planner is made from its
// parameters, already parsed into its own typed struct; a request then says only what to
// solve, for how long, and who watches. planners/planner_catalog.hpp lists them all and
// holds the one boundary every answer passes (plan()).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/param_values.hpp"
#include "core/problem.hpp"
#include "core/trajectory.hpp"
#include "plan/observer.hpp"
#include "plan/param_table.hpp"
#include "plan/run_gate.hpp"

namespace bowc {

struct PlanRequest {
  const Problem* problem = nullptr;
  std::uint64_t seed = 1;
  double time_limit_s = 5.0;
  const std::atomic<bool>* cancel = nullptr;  // checked at least once per window
  PlanObserver* observer = nullptr;           // only for planners whose info says observable
  RunGate* gate = nullptr;  // pause/step (planners whose info says supports_gate); nullptr: never paused
};

struct PlanResult {
  bool solved = false;
  Trajectory trajectory;     // replayed from the start and checked; empty when not solved
  std::string message;       // why not, when not solved
  // What the planner counted (tree sizes, windows, time per phase...): free-form, for
  // people and the benchmark records.
  nlohmann::json stats = nlohmann::json::object();
  double first_solution_time_s = 0.0;
  double solve_time_s = -1.0;  // when set, the planning time (excludes the planner's teardown)
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlanResult solve(const PlanRequest& request) = 0;
};

// A planner as the catalog, the API and the docs see it, without building one.
struct PlannerInfo {
  std::string name;
  std::string description;
  bool supports_gate = false;  // honours PlanRequest::gate (pause and step)
  bool observable = false;     // reports its growth to PlanRequest::observer
  bool baseline = false;       // a comparison planner: gets a problem's baseline_time_limit_s
  std::vector<ParamSpec> params;
  // Builds one from parameter values (this planner's names only are read; the catalog has
  // refused names no planner knows). Throws InputError naming <field>.<name>.
  std::function<std::unique_ptr<Planner>(const ParamValues& params, const std::string& field)> make;
};

}  // namespace bowc
