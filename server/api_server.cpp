#include "api_server.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <regex>

#include "api_error.hpp"
#include "io/json_text.hpp"
#include "map_library.hpp"
#include "io/plan_json.hpp"
#include "isolated_plan.hpp"
#include "model/model_registry.hpp"
#include "plan_request.hpp"
#include "planners/planner_catalog.hpp"
#include "run_cluster.hpp"
#include "run_registry.hpp"
#include "stream_server.hpp"
#include "util/input_error.hpp"
#include "util/utf8.hpp"

// Last: httplib pulls in <resolv.h>, whose `_res` macro breaks Eigen's headers.
#include <httplib.h>

#include "http_lobby.hpp"  // includes httplib.h too

namespace bowc::server {

namespace {

using Clock = std::chrono::steady_clock;
thread_local Clock::time_point request_started;

// The process's resident memory (Linux), for /api/health: what a soak watches.
long long resident_bytes() {
  long long pages_total = 0, pages_resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%lld %lld", &pages_total, &pages_resident) != 2) pages_resident = 0;
    std::fclose(f);
  }
  return pages_resident * static_cast<long long>(sysconf(_SC_PAGESIZE));
}
thread_local std::size_t request_body_bytes;  // read through a content reader, for the log

// dump_json: paths and messages may echo bytes a client sent that are not UTF-8.
void send_json(httplib::Response& res, const nlohmann::json& j, int status = 200) {
  res.status = status;
  res.set_content(dump_json(j), "application/json");
}

void send_error(httplib::Response& res, const ApiError& e) {
  if (e.retry_after_s > 0) res.set_header("Retry-After", std::to_string(e.retry_after_s));
  send_json(res, e.body(), e.status);
}

// Every handler runs inside this: whatever it throws becomes an error answer.
template <class F>
void answer(httplib::Response& res, F&& f) {
  try {
    f();
  } catch (...) {
    send_error(res, as_api_error(std::current_exception()));
  }
}

template <class F>
httplib::Server::Handler guarded(F f) {
  return [f](const httplib::Request& req, httplib::Response& res) { answer(res, [&] { f(req, res); }); };
}

std::string iso_now() {
  const auto t = std::chrono::system_clock::now();
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  char b[40];
  std::tm utc{};
  gmtime_r(&tt, &utc);  // std::gmtime shares one buffer between the HTTP threads
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%S", &utc);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count() % 1000;
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03dZ", b, static_cast<int>(ms));
  return out;
}

// By the names parameters' applies_to uses (plan/param_table.hpp).
nlohmann::json capabilities_json(const ModelCapabilities& c) {
  return {{"turns_in_place", c.turns_in_place}, {"reverses", c.reverses}, {"holonomic", c.holonomic},
          {"rests_exactly", c.rests_exactly}, {"min_turning_radius_m", c.min_turning_radius_m}};
}

nlohmann::json models_json() {
  nlohmann::json a = nlohmann::json::array();
  const auto defaults = default_model_names();
  for (const auto& name : model_names()) {
    const auto m = make_model(name);
    nlohmann::json limits = nlohmann::json::array();
    for (const auto& l : m->limit_specs())
      limits.push_back({{"name", l.name}, {"default", l.default_value}, {"unit", l.unit}, {"description", l.description},
                        {"signed", l.signed_value}});  // signed: zero or negative allowed (a lowest speed)
    std::vector<std::string> states(m->state_names().begin(), m->state_names().end());
    std::vector<std::string> controls(m->control_names().begin(), m->control_names().end());
    std::vector<std::string> units(m->control_units().begin(), m->control_units().end());
    const Control lo = m->control_lower(), hi = m->control_upper();
    a.push_back({{"name", name},
                 {"state_names", states},
                 {"control_names", controls},
                 {"control_units", units},
                 {"control_lower", std::vector<double>(lo.data(), lo.data() + lo.size())},
                 {"control_upper", std::vector<double>(hi.data(), hi.data() + hi.size())},
                 {"capabilities", capabilities_json(m->capabilities())},
                 {"position_dim", m->position_dim()},
                 // Dynobench's systems are false: their problems name them (the studio offers the others).
                 {"default_for_maps", std::find(defaults.begin(), defaults.end(), name) != defaults.end()},
                 {"dt", m->dt()},
                 {"limits", limits}});
  }
  return a;
}

nlohmann::json planners_json() {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& info : planner_catalog()) a.push_back(planner_info_json(info));
  return a;
}

// Counts synchronous plans; past the cap the request is refused, not queued without bound.
struct PlanSlot {
  std::atomic<int>& n;
  PlanSlot(std::atomic<int>& count, int cap) : n(count) {
    if (n.fetch_add(1) >= cap) {
      n.fetch_sub(1);
      throw ApiError(503, "busy", "the server is planning " + std::to_string(cap) + " requests at once, its maximum; retry shortly",
                     "", 1);
    }
  }
  ~PlanSlot() { n.fetch_sub(1); }
};

}  // namespace

const std::vector<RouteInfo>& api_routes() {
  static const std::vector<RouteInfo> r = {
      {"get", "/api/health"},          {"get", "/api/config"},
      {"get", "/api/maps"},            {"get", "/api/maps/{name}"},
      {"get", "/api/maps/{name}/image.png"}, {"get", "/api/maps/{name}/obstacles/{index}/mesh"},
      {"get", "/api/maps/{name}/occupancy"},
      {"get", "/api/models"},
      {"get", "/api/planners"},        {"post", "/api/plan"},
      {"post", "/api/runs"},           {"get", "/api/runs/{id}"},
      {"delete", "/api/runs/{id}"},    {"post", "/api/runs/{id}/pause"},
      {"post", "/api/runs/{id}/resume"}, {"post", "/api/runs/{id}/step"},
      {"post", "/api/runs/{id}/cancel"},
      {"get", "/api/runs/{id}/tree"},  {"get", "/api/openapi.json"},
  };
  return r;
}

ApiServer::ApiServer(ServerConfig config)
    : config_(std::move(config)),
      http_(std::make_unique<LobbyServer>(LobbyLimits{.max_connections = config_.max_connections,
                                                      .max_header_bytes = config_.max_header_bytes,
                                                      .max_body_bytes = config_.max_body_bytes,
                                                      .request_timeout_s = config_.request_timeout_s,
                                                      .idle_timeout_s = config_.idle_timeout_s,
                                                      .threads = config_.http_threads})),
      maps_(std::make_unique<MapLibrary>(config_.maps_dir)), runs_(std::make_unique<RunRegistry>(config_)) {
  if (config_.redis.empty()) {
    config_.replica_id.clear();
  } else {
    if (config_.replica_id.empty()) {
      char host[256] = "replica";
      gethostname(host, sizeof host - 1);
      config_.replica_id = std::string(host) + "-" + std::to_string(getpid());
    }
    cluster_ = std::make_unique<RunCluster>(parse_redis_address(config_.redis), config_.replica_id, *runs_, config_.run_ttl_s);
  }
  streams_ = std::make_unique<StreamServer>(
      config_.host, config_.ws_port,
      [this](const std::string& id) -> std::shared_ptr<EventLog> {
        if (auto run = runs_->find(id)) return run->log();  // watching a paused run counts as touching it
        return cluster_ ? cluster_->follow(id) : nullptr;
      },
      StreamServer::Limits{config_.max_stream_clients, config_.max_run_watchers});
  routes();
}

ApiServer::~ApiServer() { stop(); }

int ApiServer::ws_port() const { return streams_->port(); }

void ApiServer::routes() {
  install_limits_and_logging();
  install_information_routes();
  install_map_routes();
  install_planning_routes();
  install_run_routes();
  // The studio. httplib's mount point refuses paths that leave the folder (../).
  if (std::filesystem::is_directory(config_.web_dir)) http_->set_mount_point("/", config_.web_dir);
}

// Framing checks, the request log, and the answers for errors httplib itself finds (404,
// 413, 400 on a broken request). Threads and connections are the lobby's (http_lobby.hpp).
void ApiServer::install_limits_and_logging() {
  httplib::Server& s = *http_;
  s.set_payload_max_length(config_.max_body_bytes);
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    request_started = Clock::now();
    request_body_bytes = 0;
    bool handled = false;
    answer(res, [&] { handled = pre_route(req, res); });
    return handled || res.status >= 400 ? httplib::Server::HandlerResponse::Handled : httplib::Server::HandlerResponse::Unhandled;
  });
  if (!config_.quiet)
    s.set_logger([](const httplib::Request& req, const httplib::Response& res) {
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - request_started).count();
      const nlohmann::json line = {{"time", iso_now()},       {"method", clip_utf8(req.method, 16)},
                                   {"path", clip_utf8(req.path, 512)}, {"status", res.status},
                                   {"ms", std::round(ms * 100) / 100}, {"bytes_in", req.body.size() + request_body_bytes},
                                   {"bytes_out", res.body.size()}, {"remote", req.remote_addr}};
      std::cout << dump_json(line) + "\n" << std::flush;
    });
  s.set_error_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;  // a handler already answered
    if (res.status == 413)
      send_error(res, ApiError(413, "too_large", "the request body exceeds " + std::to_string(config_.max_body_bytes) + " bytes"));
    else if (res.status == 404)
      send_error(res, ApiError(404, "not_found", "no such endpoint or file: " + clip_utf8(req.method, 16) + " " + clip_utf8(req.path, 200)));
    else if (res.status >= 400)
      send_error(res, ApiError(res.status, "http_error", "the request could not be handled (HTTP " + std::to_string(res.status) + ")"));
  });
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    send_error(res, as_api_error(ep));
  });
}

// Before httplib reads a body: refuses ambiguous framing (two lengths, or a length beside
// chunking: the way requests are smuggled past proxies) and oversized headers, and answers
// a POST or DELETE that has no body at all, which cpp-httplib 0.11 would otherwise wait for
// until its read timeout (RFC 9112: no Content-Length and no Transfer-Encoding is an empty
// body). Returns whether it answered.
bool ApiServer::pre_route(const httplib::Request& req, httplib::Response& res) {
  const std::size_t lengths = req.get_header_value_count("Content-Length");
  const bool chunked = req.has_header("Transfer-Encoding");
  if (lengths > 1 || (lengths == 1 && chunked)) {
    res.set_header("Connection", "close");
    throw ApiError(400, "bad_framing", "the request has more than one body length (Content-Length twice, or beside Transfer-Encoding)");
  }
  std::size_t header_bytes = req.method.size() + req.target.size();
  for (const auto& [k, v] : req.headers) header_bytes += k.size() + v.size() + 4;
  if (header_bytes > config_.max_header_bytes) {
    res.set_header("Connection", "close");
    throw ApiError(431, "headers_too_large", "the request's headers take " + std::to_string(header_bytes) +
                                                  " bytes; this server takes at most " + std::to_string(config_.max_header_bytes));
  }
  if ((req.method != "POST" && req.method != "DELETE") || lengths > 0 || chunked) return false;
  for (const auto& r : body_routes_) {
    std::smatch m;
    if (r.method != req.method || !std::regex_match(req.path, m, r.pattern)) continue;
    r.handle(std::vector<std::string>(m.begin(), m.end()), std::string(), res);
    return true;
  }
  throw ApiError(404, "not_found", "no such endpoint: " + req.method + " " + clip_utf8(req.path, 200));
}

// A route that takes a body, registered with httplib through its content reader so that the
// byte cap applies to what arrives after de-chunking and inflation (cpp-httplib 0.11 applies
// its own only to a Content-Length), and kept for pre_route's body-less requests.
void ApiServer::body_route(const std::string& method, const std::string& pattern, BodyHandler handle) {
  body_routes_.push_back({method, std::regex(pattern), handle});
  const std::size_t cap = config_.max_body_bytes;
  auto with_reader = [handle, cap](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    answer(res, [&] {
      std::string body;
      bool over = false;
      const bool ok = reader([&](const char* data, std::size_t n) {
        if (body.size() + n > cap) return !(over = true);
        body.append(data, n);
        request_body_bytes = body.size();
        return true;
      });
      if (over || res.status == 413) {
        res.set_header("Connection", "close");
        throw ApiError(413, "too_large", "the request body exceeds " + std::to_string(cap) + " bytes (after decompression)");
      }
      if (!ok) {
        res.set_header("Connection", "close");
        throw ApiError(400, "unreadable_body", "the request body could not be read (cut short, or a broken chunked or gzip encoding)");
      }
      handle(std::vector<std::string>(req.matches.begin(), req.matches.end()), body, res);
    });
  };
  if (method == "POST") http_->Post(pattern, with_reader);
  else http_->Delete(pattern, with_reader);
}

void ApiServer::install_information_routes() {
  httplib::Server& s = *http_;
  s.Get("/api/health", guarded([this](const httplib::Request&, httplib::Response& res) {
    const RunRegistry::Retained kept = runs_->retained();
    const LobbyServer::Stats lobby = http_->stats();
    nlohmann::json health = {{"status", "ok"},
                             {"active_runs", runs_->active()},
                             {"plans_in_flight", plans_in_flight_.load()},
                             {"finished_runs", kept.runs},
                             {"retained_bytes", kept.bytes},
                             {"rss_bytes", resident_bytes()},
                             {"http_connections", {{"open", lobby.connections}, {"waiting", lobby.waiting}, {"timed_out", lobby.timed_out},
                                                   {"refused", lobby.refused}}}};
    // Still "ok" without Redis: plans and this replica's own runs go on.
    if (cluster_) health["cluster"] = {{"replica", cluster_->replica()}, {"redis", cluster_->reachable() ? "ok" : "unreachable"}};
    send_json(res, health);
  }));

  s.Get("/api/config", guarded([this](const httplib::Request& req, httplib::Response& res) {
    send_json(res, {{"ws_url", stream_url(req.get_header_value("Host"))},
                    {"stream_path_template", "/runs/{id}"},
                    {"isolation", config_.isolate_planners ? "process" : "thread"},
                    {"limits",
                     {{"max_body_bytes", config_.max_body_bytes},
                      {"max_workers", config_.max_workers},
                      {"max_time_limit_s", config_.max_time_limit_s},
                      {"max_map_cells", config_.max_map_cells},
                      {"max_active_runs", config_.max_active_runs},
                      {"max_concurrent_plans", config_.max_concurrent_plans},
                      {"max_map_work", config_.max_map_work},
                      {"max_finished_runs", config_.max_finished_runs},
                      {"max_stream_clients", config_.max_stream_clients},
                      {"max_run_watchers", config_.max_run_watchers},
                      {"max_retained_bytes", config_.max_retained_bytes},
                      {"run_ttl_s", config_.run_ttl_s}}}});
  }));
  s.Get("/api/models", guarded([](const httplib::Request&, httplib::Response& res) { send_json(res, models_json()); }));
  s.Get("/api/planners", guarded([](const httplib::Request&, httplib::Response& res) { send_json(res, planners_json()); }));
  s.Get("/api/openapi.json", guarded([](const httplib::Request&, httplib::Response& res) {
    res.set_content(openapi_text(), "application/json");
  }));
}

// The stream URL for a browser that reached us as `host`: that host with the stream port.
// A Host header that is not a plain host name or address is not echoed back.
std::string ApiServer::stream_url(std::string host) const {
  if (!config_.public_ws_url.empty()) return config_.public_ws_url;
  static const std::regex plain_host(R"((\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9.-]{1,253})(:[0-9]{1,5})?)");
  if (!std::regex_match(host, plain_host)) host = config_.host;
  if (host.front() == '[') host = host.substr(0, host.find(']') + 1);
  else if (auto c = host.rfind(':'); c != std::string::npos) host = host.substr(0, c);
  return "ws://" + host + ":" + std::to_string(ws_port());
}

void ApiServer::install_map_routes() {
  httplib::Server& s = *http_;
  s.Get("/api/maps", guarded([this](const httplib::Request&, httplib::Response& res) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& n : maps_->names()) a.push_back(maps_->summary(n));
    send_json(res, a);
  }));
  auto map_name = [this](const httplib::Request& req) {
    const std::string name = req.matches[1];
    if (!maps_->map_file(name))
      throw ApiError(404, "unknown_map", "there is no built-in map '" + clip_utf8(name, 100) + "'", "name");
    return name;
  };
  s.Get(R"(/api/maps/([^/]+)/image\.png)", guarded([this, map_name](const httplib::Request& req, httplib::Response& res) {
    const auto png = maps_->image_png(map_name(req));
    res.set_content(std::string(png.begin(), png.end()), "image/png");
  }));
  s.Get(R"(/api/maps/([^/]+)/obstacles/([0-9]{1,6})/mesh)", guarded([this, map_name](const httplib::Request& req, httplib::Response& res) {
    const std::string name = map_name(req), index = req.matches[2];
    auto mesh = maps_->mesh(name, std::stoul(index));
    if (!mesh) throw ApiError(404, "not_a_mesh", "obstacle " + index + " of map '" + name + "' is not a mesh", "index");
    send_json(res, *mesh);
  }));
  s.Get(R"(/api/maps/([^/]+)/occupancy)", guarded([this, map_name](const httplib::Request& req, httplib::Response& res) {
    const std::string name = map_name(req);
    auto occ = maps_->occupancy(name);
    if (!occ) throw ApiError(404, "no_occupancy", "map '" + name + "' has no occupancy cells (it is a vector map)", "name");
    send_json(res, *occ);
  }));
  s.Get(R"(/api/maps/([^/]+))", guarded([this, map_name](const httplib::Request& req, httplib::Response& res) {
    send_json(res, maps_->details(map_name(req)));
  }));
}

void ApiServer::install_planning_routes() {
  body_route("POST", "/api/plan", [this](const Captures&, const std::string& body, httplib::Response& res) {
    if (stopping_) throw ApiError(503, "shutting_down", "the server is shutting down", "", 5);
    // The slot first: building an inline map is part of what a plan costs.
    PlanSlot slot(plans_in_flight_, config_.max_concurrent_plans);
    PlanJob job = parse_plan_request(body, config_, *maps_, false);
    if (config_.isolate_planners) {
      res.set_content(plan_isolated(job, stopping_), "application/json");
      return;
    }
    PlanRequest pr = job.setup.request(*job.problem);
    pr.cancel = &stopping_;
    const PlanResult r = plan(*job.setup.info, *job.setup.planner, pr);
    send_json(res, plan_answer_json(r, job));
  });
}

void ApiServer::install_run_routes() {
  body_route("POST", "/api/runs", [this](const Captures&, const std::string& body, httplib::Response& res) {
    runs_->check_capacity();  // before the problem's map is built, not only after
    PlanJob job = parse_plan_request(body, config_, *maps_, true);
    if (job.start_paused && !job.setup.info->supports_gate)
      throw ApiError(422, "cannot_pause", "planner '" + job.planner() + "' cannot be paused or stepped (bow and bowconnect can)",
                     "paused");
    std::function<void(Run&)> announce;
    if (cluster_) announce = [this](Run& r) { cluster_->announce(r); };
    auto run = runs_->create(std::move(job), announce);
    nlohmann::json j = run->status_json();
    j["status_url"] = "/api/runs/" + run->id();
    res.set_header("Location", "/api/runs/" + run->id());
    send_json(res, j, 201);
  });
  auto find_run = [this](const std::string& id) { return this->find_run(id); };
  httplib::Server& s = *http_;
  s.Get(R"(/api/runs/([^/]{1,200}))", guarded([find_run](const httplib::Request& req, httplib::Response& res) {
    send_json(res, find_run(req.matches[1])->status_json());
  }));
  body_route("DELETE", R"(/api/runs/([^/]{1,200}))", [find_run](const Captures& m, const std::string&, httplib::Response& res) {
    auto run = find_run(m[1]);
    run->cancel();
    send_json(res, run->status_json());
  });
  // POST .../cancel is DELETE for clients that only POST (curl -X POST, an HTML form).
  body_route("POST", R"(/api/runs/([^/]{1,200})/(pause|resume|step|cancel))", [find_run](const Captures& m, const std::string&, httplib::Response& res) {
    auto run = find_run(m[1]);
    const std::string& action = m[2];
    if (action == "cancel") {
      run->cancel();
      return send_json(res, run->status_json());
    }
    if (run->finished()) throw ApiError(409, "finished", "run " + run->id() + " has finished (" + run->state() + ")");
    if (!run->pausable()) throw ApiError(422, "cannot_pause", "planner '" + run->planner() + "' cannot be paused or stepped");
    if (action == "pause") run->pause();
    else if (action == "resume") run->resume();
    else {
      if (run->state() != "paused") throw ApiError(409, "not_paused", "pause the run before stepping it");
      run->step();
    }
    send_json(res, run->status_json());
  });
  s.Get(R"(/api/runs/([^/]{1,200})/tree)", guarded([find_run](const httplib::Request& req, httplib::Response& res) {
    auto run = find_run(req.matches[1]);
    send_json(res, {{"id", run->id()}, {"status", run->state()}, {"workers", run->tree()}});
  }));
}

std::shared_ptr<RunView> ApiServer::find_run(const std::string& id) {
  std::shared_ptr<RunView> run = runs_->find(id);
  if (!run && cluster_) run = cluster_->find(id);
  if (!run) throw ApiError(404, "unknown_run", "there is no run '" + clip_utf8(id, 100) + "' (it may have expired)", "id");
  return run;
}

void ApiServer::bind() {
  http_port_ = config_.port == 0 ? http_->bind_to_any_port(config_.host) : (http_->bind_to_port(config_.host, config_.port) ? config_.port : -1);
  if (http_port_ < 0) throw std::runtime_error("cannot listen on " + config_.host + ":" + std::to_string(config_.port) +
                             " (is another server on that port? choose one with --port or BOWC_PORT)");
  streams_->start();
  if (cluster_) cluster_->start();
}

void ApiServer::serve() { http_->listen_after_bind(); }

void ApiServer::stop() {
  if (stopping_.exchange(true)) return;
  runs_->shutdown();
  if (cluster_) cluster_->stop();  // after the runs: their cancelled states are published
  streams_->stop();
  http_->shutdown();
}

}  // namespace bowc::server
