// bowconnect problems MAP --random N [--seed S] [--model M] [--robot-radius R]
//                     [--goal-radius R] [--min-path M] [--time-limit S] [--out FILE]
// Random valid problems on a map (benchmark/random_problems.hpp), as a problem set.
#include <fstream>
#include <iostream>

#include "args.hpp"
#include "benchmark/random_problems.hpp"
#include "commands.hpp"

namespace bowc::cli {

int problems_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"--random", "--seed", "--model", "--robot-radius", "--goal-radius", "--min-path", "--time-limit", "--out"});
  if (args.positional().size() != 1 || !args.has("--random"))
    throw UsageError("usage: bowconnect problems MAP|PROBLEM.json --random N [--seed S] [--out FILE]");
  RandomProblemOptions o;
  o.count = static_cast<int>(args.integer("--random", 100));
  const long seed = args.integer("--seed", 1);
  if (seed < 0) throw UsageError("--seed must be a non-negative integer");
  o.seed = static_cast<std::uint64_t>(seed);
  o.model = args.value("--model");
  o.robot_radius = args.number("--robot-radius", o.robot_radius);
  o.goal_radius = args.number("--goal-radius", o.goal_radius);
  o.time_limit_s = args.number("--time-limit", o.time_limit_s);
  if (args.has("--min-path")) o.min_path_m = args.number("--min-path", 0.0);
  if (!(o.robot_radius > 0 && o.goal_radius > 0)) throw UsageError("--robot-radius and --goal-radius must be positive");
  if (!(o.time_limit_s > 0 && o.time_limit_s <= 3600)) throw UsageError("--time-limit must be between 0 and 3600 seconds");
  const std::string text = random_problems(args.positional()[0], o).dump(1);
  if (auto out = args.value("--out")) {
    std::ofstream f(*out);
    if (!f) throw UsageError("cannot write --out " + *out);
    f << text << "\n";
  } else {
    std::cout << text << "\n";
  }
  return 0;
}

}  // namespace bowc::cli
