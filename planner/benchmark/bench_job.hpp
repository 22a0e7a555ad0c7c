#pragma once
// One benchmark run as an independent job: which problem (a file, and an index when the file
// is a problem set), which model, planner and seed, and the time it gets. A job is a JSON
// line, so a sweep can be listed once and its jobs executed anywhere (a Slurm array task, a
// Kubernetes indexed job) and their records gathered into one results file.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bowc {

struct BenchJob {
  std::string id;            // environment|model|planner|seed: unique within a sweep
  std::string environment;   // the problem's name (prefixed by its folder when names clash)
  std::filesystem::path problem_file;  // absolute
  int problem_index = -1;    // index in the file's "problems", or -1 for a single problem
  std::string model;
  std::string planner;
  std::uint64_t seed = 1;
  double time_limit_s = 5.0;
  nlohmann::json params = nlohmann::json::object();  // extra planner parameters
};

nlohmann::json to_json(const BenchJob& j);
BenchJob bench_job_from_json(const nlohmann::json& j);  // throws InputError

struct BenchSweep {
  std::vector<std::filesystem::path> problem_files;  // single problems or problem sets
  std::vector<std::string> planners;
  std::vector<std::string> models;                   // empty: every model each problem fits
  int trials = 5;                                    // seeds 1..trials
  std::optional<double> time_limit_s;                // else the problem's (baselines: its baseline limit)
  nlohmann::json params = nlohmann::json::object();
};

struct EnumeratedJobs {
  std::vector<BenchJob> jobs;
  std::vector<std::string> skipped;  // human-readable: missing files, models that do not fit
};

// Validates every problem (maps are loaded once each) before any run starts, so that bad
// input fails the whole command up front. A problem file that does not exist is skipped
// with a message (the paper's maps are optional); one that exists but is invalid throws.
EnumeratedJobs enumerate_jobs(const BenchSweep& sweep);

}  // namespace bowc
