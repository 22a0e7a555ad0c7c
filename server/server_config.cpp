#include "server_config.hpp"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <stdexcept>

#include "redis_client.hpp"

namespace bowc::server {

namespace {

struct Flag {
  std::string help;
  std::function<void(ServerConfig&, const std::string&)> set;
};

long to_long(const std::string& flag, const std::string& v, long lo, long hi) {
  std::size_t used = 0;
  long n = 0;
  try {
    n = std::stol(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty() || n < lo || n > hi)
    throw std::invalid_argument(flag + " must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                                " (got '" + v + "')");
  return n;
}

double to_double(const std::string& flag, const std::string& v, double lo, double hi) {
  std::size_t used = 0;
  double d = 0;
  try {
    d = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty() || !std::isfinite(d) || d < lo || d > hi)
    throw std::invalid_argument(flag + " must be a number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                                " (got '" + v + "')");
  return d;
}

const std::map<std::string, Flag>& flags() {
  static const std::map<std::string, Flag> f = {
      {"--host", {"address to listen on (127.0.0.1; the Docker image uses 0.0.0.0)", [](ServerConfig& c, const std::string& v) { c.host = v; }}},
      {"--port", {"HTTP port (8080)", [](ServerConfig& c, const std::string& v) { c.port = static_cast<int>(to_long("--port", v, 0, 65535)); }}},
      {"--ws-port", {"WebSocket port (8081)", [](ServerConfig& c, const std::string& v) { c.ws_port = static_cast<int>(to_long("--ws-port", v, 0, 65535)); }}},
      {"--public-ws-url", {"stream base URL reported to browsers, behind a proxy or port mapping", [](ServerConfig& c, const std::string& v) { c.public_ws_url = v; }}},
      {"--maps", {"folder of built-in maps (maps)", [](ServerConfig& c, const std::string& v) { c.maps_dir = v; }}},
      {"--web", {"folder of the static front-end (web)", [](ServerConfig& c, const std::string& v) { c.web_dir = v; }}},
      {"--max-body-bytes", {"largest request body (8 MiB); 413 past it", [](ServerConfig& c, const std::string& v) { c.max_body_bytes = static_cast<std::size_t>(to_long("--max-body-bytes", v, 1024, 1L << 30)); }}},
      {"--max-header-bytes", {"largest request line and headers together (64 KiB); 431 past it", [](ServerConfig& c, const std::string& v) { c.max_header_bytes = static_cast<std::size_t>(to_long("--max-header-bytes", v, 1024, 1L << 24)); }}},
      {"--max-workers", {"most workers per request (16); 422 past it", [](ServerConfig& c, const std::string& v) { c.max_workers = static_cast<int>(to_long("--max-workers", v, 1, 64)); }}},
      {"--max-time-limit", {"longest time limit per request in s (120); 422 past it", [](ServerConfig& c, const std::string& v) { c.max_time_limit_s = to_double("--max-time-limit", v, 0.01, 3600); }}},
      {"--max-map-cells", {"most distance-grid cells of an inline map (8e6); 422 past it", [](ServerConfig& c, const std::string& v) { c.max_map_cells = static_cast<std::size_t>(to_long("--max-map-cells", v, 1000, 50'000'000)); }}},
      {"--max-map-work", {"most distance evaluations an inline map's grid may cost to build (1e8, about 2 s on 2 cores); 422 past it", [](ServerConfig& c, const std::string& v) { c.max_map_work = to_double("--max-map-work", v, 1e5, 1e12); }}},
      {"--max-runs", {"most active asynchronous runs (8); 429 past it", [](ServerConfig& c, const std::string& v) { c.max_active_runs = static_cast<int>(to_long("--max-runs", v, 1, 1024)); }}},
      {"--max-plans", {"most synchronous plans at once (8); 503 past it", [](ServerConfig& c, const std::string& v) { c.max_concurrent_plans = static_cast<int>(to_long("--max-plans", v, 1, 1024)); }}},
      {"--max-stream-clients", {"most WebSocket streams at once, each up to ~5 MiB queued (64); close code 1013 past it", [](ServerConfig& c, const std::string& v) { c.max_stream_clients = static_cast<std::size_t>(to_long("--max-stream-clients", v, 1, 100000)); }}},
      {"--max-run-watchers", {"most streams of one run at once (32); close code 1013 past it", [](ServerConfig& c, const std::string& v) { c.max_run_watchers = static_cast<std::size_t>(to_long("--max-run-watchers", v, 1, 100000)); }}},
      {"--http-threads", {"HTTP requests answered at once (16); connections wait for theirs to arrive without holding one", [](ServerConfig& c, const std::string& v) { c.http_threads = static_cast<int>(to_long("--http-threads", v, 1, 1024)); }}},
      {"--max-connections", {"HTTP connections open at once (1024); past it the longest-idle one is closed, or the new one gets 503", [](ServerConfig& c, const std::string& v) { c.max_connections = static_cast<std::size_t>(to_long("--max-connections", v, 1, 1000000)); }}},
      {"--request-timeout", {"seconds from a request's first byte to its last (10); 408 past it", [](ServerConfig& c, const std::string& v) { c.request_timeout_s = to_double("--request-timeout", v, 0.1, 3600); }}},
      {"--idle-timeout", {"seconds an idle keep-alive connection stays open (5)", [](ServerConfig& c, const std::string& v) { c.idle_timeout_s = to_double("--idle-timeout", v, 0.1, 3600); }}},
      {"--run-ttl", {"seconds a finished run is kept after it finished, and an untouched paused run before it is cancelled (600)", [](ServerConfig& c, const std::string& v) { c.run_ttl_s = to_double("--run-ttl", v, 1, 86400 * 7); }}},
      {"--max-finished-runs", {"most finished runs kept; the oldest go first (64)", [](ServerConfig& c, const std::string& v) { c.max_finished_runs = static_cast<int>(to_long("--max-finished-runs", v, 1, 100000)); }}},
      {"--max-retained-bytes", {"most bytes of finished runs' histories and trees kept; the oldest go first (536870912)", [](ServerConfig& c, const std::string& v) { c.max_retained_bytes = static_cast<std::size_t>(to_long("--max-retained-bytes", v, 1 << 20, 1L << 40)); }}},
      {"--isolation", {"where plans run: process (each plan and run in a process of its own, so that a planner crash fails only that plan) or thread (on the server's threads, for a debugger or ThreadSanitizer) (process)", [](ServerConfig& c, const std::string& v) {
         if (v != "process" && v != "thread") throw std::invalid_argument("--isolation must be process or thread (got '" + v + "')");
         c.isolate_planners = v == "process";
       }}},
      {"--redis", {"HOST:PORT of the Redis through which replicas behind a load balancer share their runs (none: this process alone; deploy/README.md)", [](ServerConfig& c, const std::string& v) {
         parse_redis_address(v);
         c.redis = v;
       }}},
      {"--replica-id", {"this replica's name among those sharing a --redis: letters, digits, '.', '_', '-' (HOSTNAME-PID)", [](ServerConfig& c, const std::string& v) {
         const bool ok = !v.empty() && v.size() <= 64 && v.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") == std::string::npos;
         if (!ok) throw std::invalid_argument("--replica-id must be 1 to 64 letters, digits, '.', '_' or '-' (got '" + v + "')");
         c.replica_id = v;
       }}},
      {"--quiet", {"no request log", [](ServerConfig& c, const std::string& v) { c.quiet = v != "0" && v != "false"; }}},
  };
  return f;
}

std::string env_name(const std::string& flag) {
  std::string n = "BOWC_";
  for (char ch : flag.substr(2)) n += ch == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return n;
}

}  // namespace

ServerConfig parse_server_config(const std::vector<std::string>& args) {
  ServerConfig c;
  for (const auto& [flag, f] : flags())
    if (const char* v = std::getenv(env_name(flag).c_str())) f.set(c, v);
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i], v;
    if (auto eq = a.find('='); eq != std::string::npos) {
      v = a.substr(eq + 1);
      a = a.substr(0, eq);
    } else if (a == "--quiet") {
      v = "1";
    } else {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      v = args[++i];
    }
    auto it = flags().find(a);
    if (it == flags().end()) throw std::invalid_argument("unknown option " + a + " (see --help)");
    it->second.set(c, v);
  }
  return c;
}

std::string server_usage() {
  std::string s = "usage: bowconnect-server [--flag VALUE]...\n\nEvery flag can also be set from the environment as BOWC_<FLAG>.\n\n";
  for (const auto& [flag, f] : flags()) s += "  " + flag + std::string(flag.size() < 18 ? 18 - flag.size() : 1, ' ') + f.help + "  [" + env_name(flag) + "]\n";
  return s;
}

}  // namespace bowc::server
