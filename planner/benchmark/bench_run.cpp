#include "benchmark/bench_run.hpp"

#include <fcntl.h>
#include <sys/wait.h>

#include <fstream>
#include <spawn.h>

#include "benchmark/build_info.hpp"
#include "io/dynobench_solution.hpp"
#include "io/json_text.hpp"
#include "io/plan_json.hpp"
#include "io/problem.hpp"
#include "metrics/feasibility.hpp"
#include "metrics/trajectory_metrics.hpp"
#include "planners/plan_setup.hpp"
#include "util/input_error.hpp"

extern char** environ;

namespace bowc {

namespace {

nlohmann::json base_record(const BenchJob& job) {
  return {{"id", job.id},         {"environment", job.environment}, {"planner", job.planner},
          {"model", job.model},   {"seed", job.seed},               {"time_limit_s", job.time_limit_s},
          {"solved", false},      {"time_s", nullptr},              {"first_solution_time_s", nullptr},
          {"length_m", nullptr},  {"duration_s", nullptr},          {"avg_speed", nullptr},
          {"avg_jerk", nullptr},  {"min_clearance_m", nullptr},     {"verified_feasible", false},
          {"build", build_record()}};
}

// The job's problem object as written in its file.
nlohmann::json job_problem_json(const BenchJob& job) {
  const nlohmann::json j = read_json_file(job.problem_file);
  return job.problem_index < 0 ? j : j["problems"][job.problem_index];
}

int run_verifier(const std::string& verifier, const std::filesystem::path& problem, const std::filesystem::path& traj) {
  std::string a0 = verifier, a1 = problem.string(), a2 = traj.string();
  char* argv[] = {a0.data(), a1.data(), a2.data(), nullptr};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, a0.c_str(), &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

Problem load_job_problem(const BenchJob& job, std::optional<DynobenchScene>* dynobench) {
  ProblemOptions o;
  o.model = job.model;
  if (job.problem_index < 0) {
    LoadedProblems loaded = load_problems(job.problem_file, o);
    if (dynobench) *dynobench = std::move(loaded.dynobench_scene);
    return std::move(loaded.problems.front());
  }
  const nlohmann::json j = read_json_file(job.problem_file);
  if (!j.contains("problems") || !j["problems"].is_array() || job.problem_index >= static_cast<int>(j["problems"].size()))
    throw InputError("job.problem_index", "job.problem_index " + std::to_string(job.problem_index) + " is not a problem of " +
                                              job.problem_file.string());
  WorldCache cache;
  return parse_problem(j["problems"][job.problem_index], job.problem_file.parent_path(), o, cache,
                       "problems[" + std::to_string(job.problem_index) + "]");
}

std::string safe_file_name(const std::string& id) {
  std::string s;
  for (char c : id) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
  return s;
}

nlohmann::json failed_run_record(const BenchJob& job, const std::string& error) {
  nlohmann::json r = base_record(job);
  r["error"] = error;
  return r;
}

nlohmann::json run_job(const BenchJob& job, const RunOptions& options) {
  nlohmann::json rec = base_record(job);
  std::optional<DynobenchScene> dynobench;
  const Problem p = load_job_problem(job, &dynobench);
  PlanOverrides o;
  o.planner = job.planner;
  o.seed = job.seed;
  o.time_limit_s = job.time_limit_s;
  o.params = params_from_json(job.params, "job.params");
  const PlanResult r = plan_problem(p, o);

  rec["solved"] = r.solved;
  rec["time_s"] = r.trajectory.planning_time_s;
  rec["stats"] = r.stats;
  if (!r.solved) {
    rec["message"] = r.message;
    return rec;
  }
  rec["first_solution_time_s"] = r.first_solution_time_s;
  const TrajectoryMetrics m = compute_metrics(r.trajectory, *p.model, *p.world, p.robot_radius);
  rec["length_m"] = m.length_m;
  rec["duration_s"] = m.duration_s;
  rec["avg_speed"] = m.avg_speed;
  rec["avg_jerk"] = m.avg_jerk;
  rec["min_clearance_m"] = m.min_clearance_m;
  // Our checker once more, independently of plan()'s own gate.
  rec["verified_feasible"] = check_feasibility(p, r.trajectory).ok;

  // Dynobench's problems are judged by their rules too, and written in their format; the
  // Python checker does not read their files.
  if (dynobench)
    rec["dynobench_rules_ok"] = check_dynobench_rules(p, *dynobench, r.trajectory.states, r.trajectory.controls).accepted;
  if (options.trajectory_dir && dynobench) {
    std::filesystem::create_directories(*options.trajectory_dir);
    const auto base = (*options.trajectory_dir / safe_file_name(job.id)).string();
    std::ofstream(base + ".traj.json") << plan_result_json(r, p, job.seed).dump() << "\n";
    std::ofstream(base + ".yaml") << dynobench_solution_yaml(r.trajectory, *p.model);
    rec["trajectory_file"] = base + ".traj.json";
  } else if (options.trajectory_dir) {
    std::filesystem::create_directories(*options.trajectory_dir);
    const auto base = *options.trajectory_dir / safe_file_name(job.id);
    const auto traj_path = base.string() + ".traj.json", prob_path = base.string() + ".problem.json";
    std::ofstream(traj_path) << plan_result_json(r, p, job.seed).dump() << "\n";
    std::ofstream(prob_path) << standalone_problem_json(job_problem_json(job), job.problem_file.parent_path(),
                                                        std::string(p.model->name())).dump(1)
                             << "\n";
    rec["trajectory_file"] = traj_path;
    if (options.verifier) {
      const int code = run_verifier(*options.verifier, prob_path, traj_path);
      rec["verifier_ok"] = code == 0;
      if (code != 0) rec["verifier_exit"] = code;
    }
  }
  return rec;
}

std::vector<nlohmann::json> read_records(const std::filesystem::path& path) {
  std::vector<nlohmann::json> out;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    try {
      auto j = nlohmann::json::parse(line);
      if (j.is_object() && j.contains("id")) out.push_back(std::move(j));
    } catch (const nlohmann::json::exception&) {
    }
  }
  return out;
}

}  // namespace bowc
