#pragma once
// A planning request body, validated: a problem (FORMATS.md) whose map is inline or the
// name of a built-in map, with the server's per-request caps applied. Everything wrong
// becomes an ApiError: 400 for malformed JSON or a wrong type, 404 for an unknown built-in
// map, 422 for well-formed values the planner cannot accept.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/problem.hpp"
#include "planners/plan_setup.hpp"
#include "map_library.hpp"
#include "server_config.hpp"

namespace bowc::server {

struct StreamOptions {
  bool windows = true;     // record BOW windows (candidates, rollouts, chosen control)
  int grid_size = 12;      // GP maps per recorded window, grid_size^2 queries each; 0: none
  // Windows recorded per second over all workers (what a browser can show); the others are
  // counted in the next recorded window's "skipped", never built. A stepped window always is.
  double windows_per_s = 30.0;
  // Past this many bytes of tree messages a second of the run (on average since it started),
  // new edges are left out of the stream (GET /api/runs/{id}/tree keeps them): with the
  // windows' share this is what a browser can take.
  double max_tree_bytes_per_s = 600e3;
  // A deterministic run's stream is the same every time too (a shared link's timeline is an
  // event count): windows are sampled by count, every ceil(1000 / windows_per_s)-th of each
  // worker (a worker runs about a thousand windows a second here), not by the clock.
  bool by_count = false;
};

struct PlanJob {
  std::shared_ptr<Problem> problem;
  PlanSetup setup;              // the planner (made from its parameters), seed and time limit
  nlohmann::json problem_json;  // the request's problem, as the run's first event shows it
  // The request's own params that this planner does not take (another planner's: accepted, so
  // that a client may keep one set across planners, but said, since they change nothing).
  std::vector<std::string> ignored_params;
  bool start_paused = false;    // runs only
  StreamOptions stream;         // runs only

  const std::string& planner() const { return setup.info->name; }
};

// `run`: the body is for POST /api/runs (which also takes "paused" and "stream").
PlanJob parse_plan_request(const std::string& body, const ServerConfig& config, MapLibrary& maps, bool run);

// What to say before planning, as {"code", "message"} objects: a goal no path reaches, and
// each of the request's params this planner ignores. It builds the cost-to-go field the guided
// planners then reuse, so it runs where the planner does (in the planner process: the field
// cache's lock must never be taken by the server, which forks).
nlohmann::json plan_warnings(const PlanJob& job);

// A synchronous plan's answer: the trajectory JSON with its metrics and stats, and the warnings.
nlohmann::json plan_answer_json(const PlanResult& result, const PlanJob& job);

// Maps an InputError to the API's error (400 for wrong types, 422 otherwise).
[[noreturn]] void rethrow_input_error(const std::exception& e);

}  // namespace bowc::server
