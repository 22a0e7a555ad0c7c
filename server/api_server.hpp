#pragma once
// The planning server: REST on cpp-httplib (routes stay thin: parse, validate, call the
// planner library, answer), WebSocket streams on websocketpp, static files from --web.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "server_config.hpp"

namespace httplib {
class Server;
}

namespace bowc::server {

class MapLibrary;
class RunRegistry;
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
  void routes();

  ServerConfig config_;
  std::unique_ptr<httplib::Server> http_;
  std::unique_ptr<MapLibrary> maps_;
  std::unique_ptr<RunRegistry> runs_;
  std::unique_ptr<StreamServer> streams_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> plans_in_flight_{0};
  int http_port_ = 0;
};

}  // namespace bowc::server
