#pragma once
// A plan in one call for tests: the planner by name, its parameters as JSON (as a problem
// file writes them), through the same prepare_plan() and plan() as the CLI and the server.
#include <atomic>
#include <string>

#include <nlohmann/json.hpp>

#include "io/problem.hpp"
#include "planners/plan_setup.hpp"
#include "planners/planner_catalog.hpp"

namespace bowc::test {

struct Watch {
  PlanObserver* observer = nullptr;
  const std::atomic<bool>* cancel = nullptr;
  RunGate* gate = nullptr;
};

// limit <= 0: the problem's own time limit.
inline PlanResult plan_with(const Problem& p, const std::string& planner, std::uint64_t seed, double limit,
                            const nlohmann::json& params = nlohmann::json::object(), Watch watch = {}) {
  PlanOverrides o;
  o.planner = planner;
  o.seed = seed;
  if (limit > 0) o.time_limit_s = limit;
  o.params = params_from_json(params.is_null() ? nlohmann::json::object() : params);
  PlanSetup s = prepare_plan(p, o);
  PlanRequest r = s.request(p);
  r.observer = watch.observer;
  r.cancel = watch.cancel;
  r.gate = watch.gate;
  return plan(*s.info, *s.planner, r);
}

}  // namespace bowc::test
