#pragma once
// The one way a planning request is put together, for the CLI, the server's synchronous and
// asynchronous routes and the benchmark alike: which planner, with which parameters (the
// problem's, then the caller's on top, parsed once into the planner's own struct), which seed
// and how long. Rules that used to be written at each of those places live here only.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/problem.hpp"
#include "plan/planner.hpp"

namespace bowc {

struct PlanOverrides {
  std::optional<std::string> planner;  // else the problem's
  std::optional<std::uint64_t> seed;   // else the problem's, else 1
  // Else the problem's time_limit_s; a baseline planner gets the problem's
  // baseline_time_limit_s when it has one (the paper gave its baselines longer budgets).
  std::optional<double> time_limit_s;
  ParamValues params;                  // over the problem's own
  // A server's cap on workers: more is refused, and "0" (every hardware thread) becomes at
  // most this many.
  std::optional<int> max_workers;
};

struct PlanSetup {
  const PlannerInfo* info = nullptr;
  std::unique_ptr<Planner> planner;
  ParamValues params;  // what the planner was made from: the problem's with the overrides
  std::uint64_t seed = 1;
  double time_limit_s = 5.0;

  // The request for this setup; the caller adds cancel, observer and gate.
  PlanRequest request(const Problem& problem) const;
};

// Throws InputError: an unknown planner ("planner"), an unknown parameter name or a value a
// planner refuses ("params.<name>"), workers over the cap.
PlanSetup prepare_plan(const Problem& problem, const PlanOverrides& overrides = {});

// prepare_plan, then plan() (planner_catalog.hpp): the whole of a plain run.
PlanResult plan_problem(const Problem& problem, const PlanOverrides& overrides = {});

}  // namespace bowc
