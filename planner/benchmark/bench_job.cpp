#include "benchmark/bench_job.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "io/json_fields.hpp"
#include "io/problem.hpp"
#include "model/model_registry.hpp"
#include "planners/planner_catalog.hpp"
#include "util/input_error.hpp"

namespace bowc {

nlohmann::json to_json(const BenchJob& j) {
  return {{"id", j.id},           {"environment", j.environment}, {"problem_file", j.problem_file.string()},
          {"problem_index", j.problem_index}, {"model", j.model},   {"planner", j.planner},
          {"seed", j.seed},       {"time_limit_s", j.time_limit_s}, {"params", j.params}};
}

BenchJob bench_job_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw InputError("job", "a job must be a JSON object (got " + describe(j) + ")");
  BenchJob b;
  try {
    b.id = j.at("id").get<std::string>();
    b.environment = j.at("environment").get<std::string>();
    b.problem_file = j.at("problem_file").get<std::string>();
    b.problem_index = j.value("problem_index", -1);
    b.model = j.at("model").get<std::string>();
    b.planner = j.at("planner").get<std::string>();
    b.seed = j.at("seed").get<std::uint64_t>();
    b.time_limit_s = j.at("time_limit_s").get<double>();
    b.params = j.value("params", nlohmann::json::object());
  } catch (const nlohmann::json::exception& e) {
    throw InputError("job", std::string("a job needs id, environment, problem_file, model, planner, seed and "
                                        "time_limit_s (as bench --list prints them): ") + e.what());
  }
  if (!(b.time_limit_s > 0 && b.time_limit_s <= 3600))
    throw InputError("job.time_limit_s", "job.time_limit_s must be between 0 and 3600 seconds");
  return b;
}

namespace {

struct Env {
  std::string name;
  std::filesystem::path file;
  int index;
  std::vector<std::string> models;
  double time_limit_s;
  std::optional<double> baseline_time_limit_s;
};

}  // namespace

EnumeratedJobs enumerate_jobs(const BenchSweep& sweep) {
  EnumeratedJobs out;
  if (sweep.planners.empty()) throw InputError("planner", "give at least one --planner");
  for (const auto& p : sweep.planners) planner_info(p, "--planner");  // unknown names fail here
  for (const auto& m : sweep.models) make_model(m);
  if (sweep.trials < 1 || sweep.trials > 10000) throw InputError("trials", "--trials must be between 1 and 10000");

  std::vector<Env> envs;
  for (const auto& f : sweep.problem_files) {
    if (!std::filesystem::exists(f)) {
      out.skipped.push_back("skipped " + f.string() + ": no such file");
      continue;
    }
    const auto file = std::filesystem::absolute(f).lexically_normal();
    // Load (and so validate) every problem with every model it fits, once.
    ProblemOptions po;
    po.every_fitting_model = true;
    const LoadedProblems loaded = load_problems(file, po);
    std::map<int, Env> by_index;
    for (std::size_t k = 0; k < loaded.problems.size(); ++k) {
      const Problem& p = loaded.problems[k];
      const int index = loaded.is_set ? loaded.set_index[k] : -1;
      auto [it, fresh] = by_index.try_emplace(index);
      Env& e = it->second;
      if (fresh) {
        e.name = !p.name.empty() ? p.name : file.stem().string();
        if (e.name.size() > 8 && e.name.substr(e.name.size() - 8) == ".problem") e.name.resize(e.name.size() - 8);
        e.file = file;
        e.index = index;
        e.time_limit_s = p.time_limit_s;
        e.baseline_time_limit_s = p.baseline_time_limit_s;
      }
      e.models.emplace_back(p.model->name());
    }
    for (auto& [i, e] : by_index) envs.push_back(std::move(e));
  }

  // Names must identify environments: where two files share a name, prefix the folder.
  std::map<std::string, int> count;
  for (const auto& e : envs) ++count[e.name];
  for (auto& e : envs)
    if (count[e.name] > 1) e.name = e.file.parent_path().filename().string() + "/" + e.name;

  std::set<std::string> ids;
  for (const auto& e : envs) {
    std::vector<std::string> models;
    for (const auto& m : e.models)
      if (sweep.models.empty() || std::find(sweep.models.begin(), sweep.models.end(), m) != sweep.models.end())
        models.push_back(m);
    // A map fits a model by its dimension: a 2-D problem asked for the quadrotor is skipped.
    for (const auto& m : sweep.models)
      if (std::find(e.models.begin(), e.models.end(), m) == e.models.end())
        out.skipped.push_back("skipped " + e.name + " with " + m + ": the problem does not fit that model");
    for (const auto& m : models)
      for (const auto& planner : sweep.planners)
        for (int t = 1; t <= sweep.trials; ++t) {
          BenchJob b;
          b.environment = e.name;
          b.problem_file = e.file;
          b.problem_index = e.index;
          b.model = m;
          b.planner = planner;
          b.seed = static_cast<std::uint64_t>(t);
          b.time_limit_s = sweep.time_limit_s ? *sweep.time_limit_s
                           : planner_info(planner).baseline && e.baseline_time_limit_s ? *e.baseline_time_limit_s
                                                                                 : e.time_limit_s;
          b.params = sweep.params;
          b.id = e.name + "|" + m + "|" + planner + "|" + std::to_string(t);
          if (!ids.insert(b.id).second) throw InputError("problem", "two problems are both called " + e.name);
          out.jobs.push_back(std::move(b));
        }
  }
  return out;
}

}  // namespace bowc
