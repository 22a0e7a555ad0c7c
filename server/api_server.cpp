#include "api_server.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <regex>

#include "api_error.hpp"
#include "map_library.hpp"
#include "metrics/trajectory_metrics.hpp"
#include "model/model_registry.hpp"
#include "plan_request.hpp"
#include "run_registry.hpp"
#include "search/planner.hpp"
#include "stream_server.hpp"

// Last: httplib pulls in <resolv.h>, whose `_res` macro breaks Eigen's headers.
#include <httplib.h>

namespace bowc::server {

namespace {

using Clock = std::chrono::steady_clock;
thread_local Clock::time_point request_started;

void send_json(httplib::Response& res, const nlohmann::json& j, int status = 200) {
  res.status = status;
  res.set_content(j.dump(), "application/json");
}

void send_error(httplib::Response& res, const ApiError& e) {
  if (e.retry_after_s > 0) res.set_header("Retry-After", std::to_string(e.retry_after_s));
  send_json(res, e.body(), e.status);
}

// Every handler runs inside this: ApiErrors become their status, anything else a 500 that
// says so (bad input never reaches here as anything but an ApiError).
template <class F>
httplib::Server::Handler guarded(F f) {
  return [f](const httplib::Request& req, httplib::Response& res) {
    try {
      f(req, res);
    } catch (const ApiError& e) {
      send_error(res, e);
    } catch (const std::exception& e) {
      send_error(res, ApiError(500, "internal", std::string("internal error: ") + e.what()));
    }
  };
}

std::string iso_now() {
  const auto t = std::chrono::system_clock::now();
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  char b[40];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%S", std::gmtime(&tt));
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count() % 1000;
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03dZ", b, static_cast<int>(ms));
  return out;
}

nlohmann::json models_json() {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& name : model_names()) {
    const auto m = make_model(name);
    nlohmann::json limits = nlohmann::json::array();
    for (const auto& l : m->limit_specs())
      limits.push_back({{"name", l.name}, {"default", l.default_value}, {"unit", l.unit}, {"description", l.description}});
    std::vector<std::string> states(m->state_names().begin(), m->state_names().end());
    std::vector<std::string> controls(m->control_names().begin(), m->control_names().end());
    a.push_back({{"name", name},
                 {"state_names", states},
                 {"control_names", controls},
                 {"position_dim", m->position_dim()},
                 {"dt", kDt},
                 {"limits", limits}});
  }
  return a;
}

nlohmann::json planners_json() {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& name : planner_names()) {
    const auto p = make_planner(name);
    a.push_back({{"name", name},
                 {"description", p->description()},
                 {"supports_pause", p->supports_gate()},
                 {"params", to_json(p->param_specs())}});
  }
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
      {"get", "/api/runs/{id}/tree"},  {"get", "/api/openapi.json"},
  };
  return r;
}

ApiServer::ApiServer(ServerConfig config)
    : config_(std::move(config)), http_(std::make_unique<httplib::Server>()),
      maps_(std::make_unique<MapLibrary>(config_.maps_dir)), runs_(std::make_unique<RunRegistry>(config_)) {
  streams_ = std::make_unique<StreamServer>(config_.host, config_.ws_port, [this](const std::string& id) {
    auto run = runs_->find(id);  // watching counts as access: a watched run does not expire
    return run ? run->log() : nullptr;
  });
  routes();
}

ApiServer::~ApiServer() { stop(); }

int ApiServer::ws_port() const { return streams_->port(); }

void ApiServer::routes() {
  httplib::Server& s = *http_;
  const int threads = config_.http_threads;
  s.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
  s.set_payload_max_length(config_.max_body_bytes);
  s.set_pre_routing_handler([](const httplib::Request&, httplib::Response&) {
    request_started = Clock::now();
    return httplib::Server::HandlerResponse::Unhandled;
  });
  if (!config_.quiet)
    s.set_logger([](const httplib::Request& req, const httplib::Response& res) {
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - request_started).count();
      const nlohmann::json line = {{"time", iso_now()},       {"method", req.method},
                                   {"path", req.path},        {"status", res.status},
                                   {"ms", std::round(ms * 100) / 100}, {"bytes_in", req.body.size()},
                                   {"bytes_out", res.body.size()}, {"remote", req.remote_addr}};
      std::cout << line.dump() + "\n" << std::flush;
    });
  s.set_error_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;  // a handler already answered
    if (res.status == 413)
      send_error(res, ApiError(413, "too_large", "the request body exceeds " + std::to_string(config_.max_body_bytes) + " bytes"));
    else if (res.status == 404)
      send_error(res, ApiError(404, "not_found", "no such endpoint or file: " + req.method + " " + req.path));
    else if (res.status >= 400)
      send_error(res, ApiError(res.status, "http_error", "the request could not be handled (HTTP " + std::to_string(res.status) + ")"));
  });
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      send_error(res, ApiError(500, "internal", std::string("internal error: ") + e.what()));
    } catch (...) {
      send_error(res, ApiError(500, "internal", "internal error"));
    }
  });

  s.Get("/api/health", guarded([this](const httplib::Request&, httplib::Response& res) {
    send_json(res, {{"status", "ok"}, {"active_runs", runs_->active()}, {"plans_in_flight", plans_in_flight_.load()}});
  }));

  s.Get("/api/config", guarded([this](const httplib::Request& req, httplib::Response& res) {
    std::string ws = config_.public_ws_url;
    if (ws.empty()) {
      // The host the browser used to reach us, with the stream port.
      std::string host = req.get_header_value("Host");
      if (host.empty()) host = config_.host;
      if (host.front() == '[') host = host.substr(0, host.find(']') + 1);
      else if (auto c = host.rfind(':'); c != std::string::npos) host = host.substr(0, c);
      ws = "ws://" + host + ":" + std::to_string(ws_port());
    }
    send_json(res, {{"ws_url", ws},
                    {"stream_path_template", "/runs/{id}"},
                    {"limits",
                     {{"max_body_bytes", config_.max_body_bytes},
                      {"max_workers", config_.max_workers},
                      {"max_time_limit_s", config_.max_time_limit_s},
                      {"max_map_cells", config_.max_map_cells},
                      {"max_active_runs", config_.max_active_runs},
                      {"max_concurrent_plans", config_.max_concurrent_plans},
                      {"run_ttl_s", config_.run_ttl_s}}}});
  }));

  s.Get("/api/maps", guarded([this](const httplib::Request&, httplib::Response& res) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& n : maps_->names()) a.push_back(maps_->summary(n));
    send_json(res, a);
  }));
  auto map_name = [this](const httplib::Request& req) {
    const std::string name = req.matches[1];
    if (!maps_->map_file(name)) throw ApiError(404, "unknown_map", "there is no built-in map '" + name + "'", "name");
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
  s.Get("/api/models", guarded([](const httplib::Request&, httplib::Response& res) { send_json(res, models_json()); }));
  s.Get("/api/planners", guarded([](const httplib::Request&, httplib::Response& res) { send_json(res, planners_json()); }));

  s.Post("/api/plan", guarded([this](const httplib::Request& req, httplib::Response& res) {
    if (stopping_) throw ApiError(503, "shutting_down", "the server is shutting down", "", 5);
    PlanJob job = parse_plan_request(req.body, config_, *maps_, false);
    PlanSlot slot(plans_in_flight_, config_.max_concurrent_plans);
    PlanRequest pr;
    pr.problem = job.problem.get();
    pr.seed = job.seed;
    pr.time_limit_s = job.time_limit_s;
    pr.params = job.params;
    pr.cancel = &stopping_;
    const PlanResult r = plan(job.planner, pr);
    nlohmann::json out = to_json(r.trajectory);
    out["seed"] = job.seed;
    if (r.solved) {
      const Problem& p = *job.problem;
      out["metrics"] = to_json(compute_metrics(r.trajectory, *p.model, *p.world, p.robot_radius));
    } else {
      out["message"] = r.message;
    }
    send_json(res, out);
  }));

  s.Post("/api/runs", guarded([this](const httplib::Request& req, httplib::Response& res) {
    PlanJob job = parse_plan_request(req.body, config_, *maps_, true);
    if (job.start_paused && !make_planner(job.planner)->supports_gate())
      throw ApiError(422, "cannot_pause", "planner '" + job.planner + "' cannot be paused or stepped (bow and bowconnect can)",
                     "paused");
    auto run = runs_->create(std::move(job));
    nlohmann::json j = run->status_json();
    j["status_url"] = "/api/runs/" + run->id();
    res.set_header("Location", "/api/runs/" + run->id());
    send_json(res, j, 201);
  }));
  auto find_run = [this](const httplib::Request& req) {
    auto run = runs_->find(req.matches[1]);
    if (!run) throw ApiError(404, "unknown_run", "there is no run '" + std::string(req.matches[1]) + "' (it may have expired)", "id");
    return run;
  };
  s.Get(R"(/api/runs/([0-9a-f]+))", guarded([find_run](const httplib::Request& req, httplib::Response& res) {
    send_json(res, find_run(req)->status_json());
  }));
  s.Delete(R"(/api/runs/([0-9a-f]+))", guarded([find_run](const httplib::Request& req, httplib::Response& res) {
    auto run = find_run(req);
    run->cancel();
    send_json(res, run->status_json());
  }));
  s.Post(R"(/api/runs/([0-9a-f]+)/(pause|resume|step))", guarded([find_run](const httplib::Request& req, httplib::Response& res) {
    auto run = find_run(req);
    const std::string action = req.matches[2];
    if (run->finished()) throw ApiError(409, "finished", "run " + run->id() + " has finished (" + run->state() + ")");
    if (!make_planner(run->job().planner)->supports_gate())
      throw ApiError(422, "cannot_pause", "planner '" + run->job().planner + "' cannot be paused or stepped");
    if (action == "pause") run->pause();
    else if (action == "resume") run->resume();
    else {
      if (run->state() != "paused") throw ApiError(409, "not_paused", "pause the run before stepping it");
      run->step();
    }
    send_json(res, run->status_json());
  }));
  s.Get(R"(/api/runs/([0-9a-f]+)/tree)", guarded([find_run](const httplib::Request& req, httplib::Response& res) {
    auto run = find_run(req);
    send_json(res, {{"id", run->id()}, {"status", run->state()}, {"workers", run->tree()}});
  }));
  s.Get("/api/openapi.json", guarded([](const httplib::Request&, httplib::Response& res) {
    res.set_content(openapi_text(), "application/json");
  }));

  // The studio. httplib's mount point refuses paths that leave the folder (../).
  if (std::filesystem::is_directory(config_.web_dir)) s.set_mount_point("/", config_.web_dir);
}

void ApiServer::bind() {
  http_port_ = config_.port == 0 ? http_->bind_to_any_port(config_.host) : (http_->bind_to_port(config_.host, config_.port) ? config_.port : -1);
  if (http_port_ < 0) throw std::runtime_error("cannot listen on " + config_.host + ":" + std::to_string(config_.port));
  streams_->start();
}

void ApiServer::serve() { http_->listen_after_bind(); }

void ApiServer::stop() {
  if (stopping_.exchange(true)) return;
  runs_->shutdown();
  streams_->stop();
  http_->stop();
}

}  // namespace bowc::server
