// bowconnect-server: the planner as a service (REST + WebSocket streams + the studio).
#include <malloc.h>

#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>

#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "api_server.hpp"
#include "io/json_text.hpp"

int main(int argc, char** argv) {
  // Every run's threads would otherwise get glibc arenas of their own, which keep what runs
  // freed long after the runs expired (docs/MEASUREMENTS.md, "What watching costs").
  mallopt(M_ARENA_MAX, 2);
  // A descriptor per HTTP connection (--max-connections) and per stream: the soft limit of
  // 1024 would run out before the caps do.
  if (rlimit r{}; getrlimit(RLIMIT_NOFILE, &r) == 0 && r.rlim_cur < r.rlim_max) {
    r.rlim_cur = r.rlim_max;
    setrlimit(RLIMIT_NOFILE, &r);
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  for (const auto& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << bowc::server::server_usage();
      return 0;
    }
  bowc::server::ServerConfig config;
  try {
    config = bowc::server::parse_server_config(args);
  } catch (const std::exception& e) {
    std::cerr << "bowconnect-server: " << e.what() << "\n";
    return 2;
  }
  // SIGTERM / SIGINT go to one thread (sigwait), which shuts down in order: runs cancelled,
  // streams closed, HTTP stopped; main then returns 0. Blocked before any thread starts, so
  // every thread inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  signal(SIGPIPE, SIG_IGN);

  try {
    bowc::server::ApiServer server(config);
    server.bind();
    std::cerr << bowc::dump_json(nlohmann::json({{"event", "listening"},
                                 {"http", "http://" + config.host + ":" + std::to_string(server.http_port())},
                                 {"ws", "ws://" + config.host + ":" + std::to_string(server.ws_port())},
                                 {"maps", config.maps_dir},
                                 {"web", config.web_dir}}))
              << std::endl;
    std::thread waiter([&] {
      int sig = 0;
      sigwait(&signals, &sig);
      std::cerr << nlohmann::json({{"event", "shutdown"}, {"signal", sig}}).dump() << std::endl;
      server.stop();
    });
    server.serve();
    // serve() also returns if listening fails; make sure the waiter can finish.
    pthread_kill(waiter.native_handle(), SIGTERM);
    waiter.join();
  } catch (const std::exception& e) {
    std::cerr << "bowconnect-server: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
