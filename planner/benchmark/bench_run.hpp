#pragma once
// Executing one benchmark job in this process, and the record it leaves: one JSON object
// with the planner, problem, model, seed, outcome, times, trajectory metrics, our own
// feasibility verdict, and the planner's stats. Records are what the tables, the Planner
// Arena log and the plots are made from.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "benchmark/bench_job.hpp"

namespace bowc {

struct RunOptions {
  // When set, the trajectory (and the single problem it solves) are written here as
  // <safe id>.traj.json / .problem.json, so that any checker can be run on them.
  std::optional<std::filesystem::path> trajectory_dir;
  // An external checker run as `verifier PROBLEM TRAJ` on every solution (exit 0 = feasible),
  // e.g. ../shared/tools/verify_traj.py. Requires trajectory_dir.
  std::optional<std::string> verifier;
};

// The job's problem with its model (throws InputError when the file or index is wrong).
struct Problem;
struct DynobenchScene;
// dynobench, when given, receives a Dynobench problem's scene (for their rules).
Problem load_job_problem(const BenchJob& job, std::optional<DynobenchScene>* dynobench = nullptr);

nlohmann::json run_job(const BenchJob& job, const RunOptions& options = {});

// The record of a run that never reported: it crashed or was killed.
nlohmann::json failed_run_record(const BenchJob& job, const std::string& error);

// A file name for a job id.
std::string safe_file_name(const std::string& id);

// Reads a results file of one JSON record per line. Lines that do not parse (a run killed
// mid-write) are skipped, so a resumed benchmark re-runs them.
std::vector<nlohmann::json> read_records(const std::filesystem::path& path);

}  // namespace bowc
