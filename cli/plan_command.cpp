// bowconnect plan PROBLEM.json [--planner P] [--model M] [--seed N] [--time-limit S]
//                 [--workers K] [--deterministic] [--out T.json]
#include <filesystem>
#include <fstream>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "io/dynobench_solution.hpp"
#include "io/plan_json.hpp"
#include "io/problem.hpp"
#include "param_flags.hpp"
#include "planners/plan_setup.hpp"
#include "planners/planner_catalog.hpp"

namespace bowc::cli {

int plan_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"--planner", "--model", "--seed", "--time-limit", "--workers", "--out", "--param"},
                  {"--deterministic"});
  if (args.positional().size() != 1) throw UsageError("usage: bowconnect plan PROBLEM.json [--planner P] [--out T.json]");
  ProblemOptions po;
  po.model = args.value("--model");
  po.model_flag = "--model";
  LoadedProblems loaded = load_problems(args.positional()[0], po);
  if (loaded.is_set) throw UsageError("plan takes one problem, not a problem set (use bowconnect bench for sets)");
  Problem& p = loaded.problems.front();

  PlanOverrides o;
  o.planner = args.value("--planner");
  if (args.has("--seed")) {
    const long seed = args.integer("--seed", 1);
    if (seed < 0) throw UsageError("--seed must be a non-negative integer");
    o.seed = static_cast<std::uint64_t>(seed);
  }
  if (args.has("--time-limit")) {
    o.time_limit_s = args.number("--time-limit", p.time_limit_s);
    if (!(*o.time_limit_s > 0 && *o.time_limit_s <= 3600))
      throw UsageError("--time-limit must be between 0 and 3600 seconds");
  }
  if (args.has("--workers")) {
    const long k = args.integer("--workers", 0);
    if (k < 1 || k > 64) throw UsageError("--workers must be between 1 and 64");
    o.params["workers"] = param_number(static_cast<double>(k), std::to_string(k));
  }
  if (args.has("--deterministic")) o.params["deterministic"] = param_flag(true);
  for (const auto& [k, v] : params_from_json(param_flags(args), "params")) o.params[k] = v;
  PlanSetup setup = prepare_plan(p, o);  // an unknown planner or parameter fails here, before any work

  const PlanResult r = plan(*setup.info, *setup.planner, setup.request(p));
  const nlohmann::json out = plan_result_json(r, p, setup.seed);
  std::string text = out.dump(1);
  if (auto path = args.value("--out")) {
    const std::string ext = std::filesystem::path(*path).extension().string();
    // Dynobench's format holds a solution only: an unsolved plan writes nothing there.
    if (ext == ".yaml" || ext == ".yml") text = r.solved ? dynobench_solution_yaml(r.trajectory, *p.model) : std::string();
    std::ofstream f(*path);
    if (!f) throw UsageError("cannot write --out " + *path);
    if (!text.empty()) f << text << "\n";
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
