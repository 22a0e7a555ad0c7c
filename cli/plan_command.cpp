// bowconnect plan PROBLEM.json [--planner P] [--model M] [--seed N] [--time-limit S]
//                 [--workers K] [--deterministic] [--out T.json]
#include <fstream>
#include <iostream>

#include "args.hpp"
#include "baselines/ompl_planner.hpp"
#include "commands.hpp"
#include "param_flags.hpp"
#include "io/problem.hpp"
#include "metrics/trajectory_metrics.hpp"
#include "search/planner.hpp"

namespace bowc::cli {

int plan_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"--planner", "--model", "--seed", "--time-limit", "--workers", "--out", "--param"},
                  {"--deterministic"});
  if (args.positional().size() != 1) throw UsageError("usage: bowconnect plan PROBLEM.json [--planner P] [--out T.json]");
  ProblemOptions po;
  po.model = args.value("--model");
  LoadedProblems loaded = load_problems(args.positional()[0], po);
  if (loaded.is_set) throw UsageError("plan takes one problem, not a problem set (use bowconnect bench for sets)");
  Problem& p = loaded.problems.front();

  const std::string planner = args.value("--planner").value_or(p.planner);
  make_planner(planner);  // an unknown name fails here, before any work
  PlanRequest req;
  req.problem = &p;
  req.seed = p.seed.value_or(1);
  if (args.has("--seed")) {
    const long seed = args.integer("--seed", 1);
    if (seed < 0) throw UsageError("--seed must be a non-negative integer");
    req.seed = static_cast<std::uint64_t>(seed);
  }
  // The paper gave its baselines their own, longer budgets (problems.json carries them).
  req.time_limit_s = is_ompl_planner(planner) && p.baseline_time_limit_s ? *p.baseline_time_limit_s : p.time_limit_s;
  if (args.has("--time-limit")) {
    req.time_limit_s = args.number("--time-limit", req.time_limit_s);
    if (!(req.time_limit_s > 0 && req.time_limit_s <= 3600))
      throw UsageError("--time-limit must be between 0 and 3600 seconds");
  }
  req.params = p.params;
  if (args.has("--workers")) {
    const long k = args.integer("--workers", 0);
    if (k < 1 || k > 64) throw UsageError("--workers must be between 1 and 64");
    req.params["workers"] = k;
  }
  if (args.has("--deterministic")) req.params["deterministic"] = true;
  const nlohmann::json extra = param_flags(args);
  for (auto& [k, v] : extra.items()) req.params[k] = v;

  const PlanResult r = plan(planner, req);
  nlohmann::json out = to_json(r.trajectory);
  if (r.solved) out["metrics"] = to_json(compute_metrics(r.trajectory, *p.model, *p.world, p.robot_radius));
  out["seed"] = req.seed;
  const std::string text = out.dump(1);
  if (auto path = args.value("--out")) {
    std::ofstream f(*path);
    if (!f) throw UsageError("cannot write --out " + *path);
    f << text << "\n";
  } else {
    std::cout << text << "\n";
  }
  std::cerr << (r.solved ? "solved" : "not solved") << " in " << r.trajectory.planning_time_s << " s";
  if (r.solved) std::cerr << ", " << r.trajectory.states.size() << " states, " << out["metrics"]["length_m"] << " m";
  else std::cerr << ": " << r.message;
  std::cerr << "\n";
  return r.solved ? 0 : 1;
}

}  // namespace bowc::cli
