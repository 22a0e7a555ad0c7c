// bowconnect verify PROBLEM TRAJECTORY [--rules ours|dynobench]: judge a trajectory.
#include <iostream>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "io/dynobench_solution.hpp"
#include "io/json_text.hpp"
#include "io/problem.hpp"
#include "io/trajectory_json.hpp"
#include "metrics/dynobench_rules.hpp"
#include "metrics/feasibility.hpp"

namespace bowc::cli {

int verify_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"--rules"});
  if (args.positional().size() != 2)
    throw UsageError("usage: bowconnect verify PROBLEM TRAJECTORY [--rules ours|dynobench]");
  const std::string rules = args.value("--rules").value_or("ours");
  if (rules != "ours" && rules != "dynobench") throw UsageError("--rules must be ours or dynobench (got '" + rules + "')");
  const std::string& problem_file = args.positional()[0];
  const std::string& trajectory_file = args.positional()[1];
  ProblemOptions po;
  LoadedProblems loaded = load_problems(problem_file, po);
  if (loaded.is_set) throw UsageError("verify takes one problem, not a problem set");
  const Problem& p = loaded.problems.front();
  const MotionModel& m = *p.model;

  // Our trajectory JSON, or Dynobench's states and actions (YAML).
  Trajectory t;
  if (opens_with_brace(trajectory_file)) {
    t = trajectory_from_json(read_json_file(trajectory_file, "trajectory"), m);
  } else {
    DynobenchSolution s = read_dynobench_solution(trajectory_file, m);
    t.states = std::move(s.states);
    t.controls = std::move(s.actions);
    t.model = std::string(m.name());
    t.dt = m.dt();
  }
  t.solved = true;

  nlohmann::json out = {{"rules", rules}, {"problem", p.name}, {"model", m.name()}, {"states", t.states.size()}};
  bool accepted = false;
  if (rules == "dynobench") {
    if (!loaded.dynobench_scene)
      throw UsageError("--rules dynobench judges Dynobench problems (YAML with environment and robots); " + problem_file +
                       " is one of ours: use --rules ours");
    const DynobenchVerdict v = check_dynobench_rules(p, *loaded.dynobench_scene, t.states, t.controls);
    accepted = v.accepted;
    out["reasons"] = v.reasons;
    out["start_distance"] = v.start_distance;
    out["goal_distance"] = v.goal_distance;
    out["max_jump"] = v.max_jump;
    out["max_collision"] = v.max_collision;
    out["x_bound_distance"] = v.x_bound_distance;
    out["u_bound_distance"] = v.u_bound_distance;
  } else {
    const FeasibilityReport r = check_feasibility(p, t);
    accepted = r.ok;
    out["reasons"] = r.reasons;
    out["max_replay_error"] = r.max_replay_error;
  }
  out["accepted"] = accepted;
  std::cout << out.dump(2) << "\n";
  return accepted ? 0 : 1;
}

}  // namespace bowc::cli
