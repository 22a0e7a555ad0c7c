#pragma once
// The benchmark in OMPL's own log format (ompl::tools::Benchmark::saveResultsToStream), one
// log per environment and model, so that ompl_benchmark_statistics.py turns the runs into a
// database Planner Arena (plannerarena.org) can load, next to logs from any other OMPL setup.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bowc {

struct ArenaLog {
  std::string environment, model;
  std::string text;
};

// `host` and `started` (ISO 8601) are written into each log's header.
std::vector<ArenaLog> planner_arena_logs(const std::vector<nlohmann::json>& records, const std::string& host,
                                         const std::string& started);

}  // namespace bowc
