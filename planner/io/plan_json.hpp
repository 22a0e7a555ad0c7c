#pragma once
// Plans as JSON: what a planner takes (its parameter table, for `GET /api/planners` and the
// docs) and what it answers (the trajectory with its metrics and stats, as the CLI, the API
// and the benchmark all write it).
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/problem.hpp"
#include "metrics/trajectory_metrics.hpp"
#include "plan/planner.hpp"

namespace bowc {

nlohmann::json to_json(const TrajectoryMetrics& m);
nlohmann::json to_json(const std::vector<ParamSpec>& specs);
// {name, description, supports_pause, params}
nlohmann::json planner_info_json(const PlannerInfo& info);

// The trajectory JSON (io/trajectory_json.hpp) with "stats" and "seed", plus "metrics" when
// solved or "message" when not.
nlohmann::json plan_result_json(const PlanResult& result, const Problem& problem, std::uint64_t seed);

}  // namespace bowc
