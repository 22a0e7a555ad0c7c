#include "planners/plan_setup.hpp"

#include <algorithm>
#include <thread>

#include "planners/planner_catalog.hpp"
#include "util/input_error.hpp"

namespace bowc {

PlanRequest PlanSetup::request(const Problem& problem) const {
  PlanRequest r;
  r.problem = &problem;
  r.seed = seed;
  r.time_limit_s = time_limit_s;
  return r;
}

PlanSetup prepare_plan(const Problem& problem, const PlanOverrides& o) {
  PlanSetup s;
  s.info = &planner_info(o.planner.value_or(problem.planner));
  s.seed = o.seed.value_or(problem.seed.value_or(1));
  s.time_limit_s = o.time_limit_s.value_or(s.info->baseline && problem.baseline_time_limit_s ? *problem.baseline_time_limit_s
                                                                                             : problem.time_limit_s);
  s.params = problem.params;
  for (const auto& [k, v] : o.params) s.params[k] = v;
  check_param_names(*s.info, s.params);
  const bool has_workers =
      std::any_of(s.info->params.begin(), s.info->params.end(), [](const ParamSpec& p) { return p.name == "workers"; });
  if (o.max_workers && has_workers) {
    const auto it = s.params.find("workers");
    const double asked = it == s.params.end() ? 0.0 : it->second.number;
    if (asked > *o.max_workers)
      throw InputError("params.workers", "params.workers must be at most " + std::to_string(*o.max_workers) + " on this server");
    if (asked == 0.0 && (it == s.params.end() || !it->second.boolean)) {
      const int all = std::min<int>(*o.max_workers, std::max(2u, std::thread::hardware_concurrency()));
      s.params["workers"] = param_number(all, std::to_string(all));
    }
  }
  s.planner = s.info->make(s.params, "params");
  return s;
}

PlanResult plan_problem(const Problem& problem, const PlanOverrides& overrides) {
  PlanSetup s = prepare_plan(problem, overrides);
  return plan(*s.info, *s.planner, s.request(problem));
}

}  // namespace bowc
