#pragma once
// The planning server: REST on cpp-httplib (routes stay thin: parse, validate, call the
// planner library, answer), WebSocket streams on websocketpp, static files from --web.
#include <atomic>
#include <functional>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "server_config.hpp"

namespace httplib {
class Server;
struct Request;
struct Response;
}

namespace bowc::server {

class LobbyServer;
class MapLibrary;
class RunCluster;
class RunRegistry;
class RunView;
class StreamServer;

// What the API serves, as openapi.json names it (a test keeps the two equal).
struct RouteInfo {
  std::string method;  // lower case, as in OpenAPI
  std::string path;    // OpenAPI template, e.g. /api/runs/{id}
};
const std::vector<RouteInfo>& api_routes();
const std::string& openapi_text();

class ApiServer {
 public:
  explicit ApiServer(ServerConfig config);
  ~ApiServer();
  // Binds both ports (throws std::runtime_error), then serves until stop().
  void bind();
  void serve();
  void stop();  // cancels runs, closes streams, stops listening
  int http_port() const { return http_port_; }
  int ws_port() const;

 private:
  using Captures = std::vector<std::string>;  // the path's regex groups, [0] the whole path
  using BodyHandler = std::function<void(const Captures&, const std::string& body, httplib::Response&)>;
  struct BodyRoute {
    std::string method;
    std::regex pattern;
    BodyHandler handle;
  };

  void routes();
  void install_limits_and_logging();
  void install_information_routes();
  void install_map_routes();
  void install_planning_routes();
  void install_run_routes();
  void body_route(const std::string& method, const std::string& pattern, BodyHandler handle);
  bool pre_route(const httplib::Request& req, httplib::Response& res);
  std::string stream_url(std::string host) const;
  std::shared_ptr<RunView> find_run(const std::string& id);  // here or, with --redis, on another replica

  ServerConfig config_;
  std::unique_ptr<LobbyServer> http_;
  std::unique_ptr<MapLibrary> maps_;
  std::unique_ptr<RunRegistry> runs_;
  std::unique_ptr<RunCluster> cluster_;  // with --redis only
  std::unique_ptr<StreamServer> streams_;
  std::vector<BodyRoute> body_routes_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> plans_in_flight_{0};
  int http_port_ = 0;
};

}  // namespace bowc::server
