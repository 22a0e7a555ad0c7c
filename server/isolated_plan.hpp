#pragma once
// POST /api/plan in a planner process of its own (planner_process.hpp).
#include <atomic>
#include <string>

#include "plan_request.hpp"

namespace bowc::server {

// The answer's JSON text. The request's own errors arrive as the ApiError they would be on the
// server's thread; a planner process that dies or hangs is an ApiError 500 naming how it ended
// (a bug in the planner, the one 500 the API gives). `stop` (the server shutting down)
// cancels the plan, which then answers with what it has.
std::string plan_isolated(const PlanJob& job, const std::atomic<bool>& stop);

}  // namespace bowc::server
