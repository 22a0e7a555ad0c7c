#pragma once
// From run records to the numbers of the paper's table: per environment and model, per
// planner, the success rate and mean ± std of time, length, speed and jerk over the solved
// runs, plus medians (the project reports medians; failures count as the time limit in the
// censored median, so a planner cannot look fast by failing).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bowc {

struct MeanStd {
  int n = 0;
  double mean = 0.0, std = 0.0;  // sample standard deviation (n - 1); 0 for n < 2
};

struct PlannerSummary {
  std::string planner;
  int runs = 0, solved = 0, verified = 0, crashed = 0;
  MeanStd time, length, speed, jerk;
  double median_time = 0.0;           // over solved runs
  double median_first_solution = 0.0; // over solved runs
  double censored_median_time = 0.0;  // over all runs, failures at their time limit
  double success_percent() const { return runs ? 100.0 * solved / runs : 0.0; }
};

struct EnvironmentSummary {
  std::string environment, model;
  std::vector<PlannerSummary> planners;  // in the order planners first appear in the records
};

std::vector<EnvironmentSummary> summarise(const std::vector<nlohmann::json>& records);

// The paper's layout (Environment, Planner, Total Time, Traj. Length, Succ. %, Avg. Velocity,
// Avg. Jerk; mean ± std; best in bold; a dash where nothing was solved), plus the medians.
std::string markdown_table(const std::vector<EnvironmentSummary>& s);

// Per environment: `ours`' censored median against the best OMPL baseline's, and the ratio.
std::string markdown_speedup(const std::vector<EnvironmentSummary>& s, const std::string& ours = "bowconnect");

nlohmann::json to_json(const std::vector<EnvironmentSummary>& s);

}  // namespace bowc
