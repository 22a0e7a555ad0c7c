#pragma once
// The server's settings: every flag also comes from the environment (BOWC_<FLAG>, e.g.
// BOWC_PORT=9000, BOWC_MAX_WORKERS=4); flags win over the environment.
#include <string>
#include <vector>

namespace bowc::server {

struct ServerConfig {
  std::string host = "127.0.0.1";
  int port = 8080;
  int ws_port = 8081;
  std::string public_ws_url;       // what /api/config reports; default ws://<request host>:<ws_port>
  std::string maps_dir = "maps";
  std::string web_dir = "web";
  // Per request (422 past them).
  std::size_t max_body_bytes = 8 * 1024 * 1024;  // after de-chunking and inflation
  std::size_t max_header_bytes = 64 * 1024;
  int max_workers = 16;
  double max_time_limit_s = 120.0;
  std::size_t max_map_cells = 8'000'000;
  double max_map_work = 1e8;       // distance evaluations an inline map's grid may cost to build (~2 s here)
  // Capacity (429 / 503 with Retry-After past it).
  int max_active_runs = 8;         // queued, running or paused asynchronous runs
  int max_concurrent_plans = 8;    // synchronous POST /api/plan at once
  int http_threads = 16;           // requests answered at once (http_lobby.hpp)
  std::size_t max_connections = 1024;  // HTTP connections open at once
  double request_timeout_s = 10.0;  // from a request's first byte to its last (408 past it)
  double idle_timeout_s = 5.0;      // an idle keep-alive connection
  std::size_t max_stream_clients = 64;  // WebSocket streams at once (1013 past it)
  std::size_t max_run_watchers = 32;    // streams of one run at once (a class, each on its own screen)
  // Finished runs are dropped this long after they finish (fetching one does not extend
  // it), and paused runs nobody touches for this long are cancelled.
  double run_ttl_s = 600.0;
  // Finished runs kept at once, and the bytes of their histories and trees: past either, the
  // oldest finished runs are dropped first.
  int max_finished_runs = 64;
  std::size_t max_retained_bytes = 512 * 1024 * 1024;
  std::size_t max_run_history_bytes = 256 * 1024 * 1024;  // a run's stream stops recording past this
  bool quiet = false;              // no request log
  // Each plan and run in a process of its own (planner_process.hpp), so that a planner crash
  // fails only that plan; false: on the server's threads (for a debugger or ThreadSanitizer).
  bool isolate_planners = true;
  // Replicas behind a load balancer share runs through this Redis (run_cluster.hpp); empty:
  // this process alone, as always.
  std::string redis;
  std::string replica_id;  // empty: HOSTNAME-PID, chosen at start
};

// Parses argv (without the program name) over the environment's BOWC_* values. Throws
// std::invalid_argument with a message naming the flag.
ServerConfig parse_server_config(const std::vector<std::string>& args);
std::string server_usage();

}  // namespace bowc::server
