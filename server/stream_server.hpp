#pragma once
// The WebSocket side: ws://HOST:WS_PORT/runs/{id} streams a run's EventLog to each client
// from the beginning (so a late or reconnecting client gets the history first), batched:
// at most `frames_per_second` frames per client, each {"type": "batch", "first": k,
// "messages": [...]} holding every event since the last one (up to 1 MiB). A client whose
// socket is backed up is skipped until it drains, so a slow browser never slows the planner
// and a fast planner never floods a browser. When the run's history is complete and sent,
// the server closes the stream (code 1000). Past `max_clients` streams at once, or
// `max_clients_per_run` on one run, a new client gets an error message and close code 1013
// (try again later): each client may hold some 5 MiB of frames queued.
//
// websocketpp 0.8 does not compile as C++20; this file's implementation is built as C++17
// and its header uses nothing newer.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "event_log.hpp"

namespace bowc::server {

class StreamServer {
 public:
  using Lookup = std::function<std::shared_ptr<EventLog>(const std::string& run_id)>;
  struct Limits {
    std::size_t max_clients = 64;
    std::size_t max_clients_per_run = 32;
  };
  StreamServer(std::string host, int port, Lookup lookup, Limits limits, int frames_per_second = 30);
  ~StreamServer();
  StreamServer(const StreamServer&) = delete;
  StreamServer& operator=(const StreamServer&) = delete;

  void start();  // listens and serves on its own thread; throws std::runtime_error
  void stop();   // closes every stream (1001 going away) and joins
  int port() const;
  std::size_t clients() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bowc::server
