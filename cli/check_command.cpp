// bowconnect check PROBLEM.json: validate and summarise a problem or a problem set.
#include <iostream>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "io/problem.hpp"
#include "io/summary.hpp"

namespace bowc::cli {

int check_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"--model"});
  if (args.positional().size() != 1) throw UsageError("usage: bowconnect check PROBLEM.json [--model M]");
  ProblemOptions options;
  options.model = args.value("--model");
  options.model_flag = "--model";
  const LoadedProblems loaded = load_problems(args.positional()[0], options);
  nlohmann::json out;
  if (loaded.is_set) {
    out["valid"] = true;
    out["count"] = loaded.problems.size();
    out["problems"] = nlohmann::json::array();
    for (const auto& p : loaded.problems) out["problems"].push_back(problem_summary(p));
  } else {
    out = problem_summary(loaded.problems.front());
    out["valid"] = true;
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace bowc::cli
