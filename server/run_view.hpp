#pragma once
// What the run routes ask of a run, wherever it runs: a Run on this server's threads
// (run_registry.hpp), or, behind a load balancer, a run another replica owns, reached
// through Redis (run_cluster.hpp).
#include <string>

#include <nlohmann/json.hpp>

namespace bowc::server {

class RunView {
 public:
  virtual ~RunView() = default;
  virtual const std::string& id() const = 0;
  virtual std::string state() const = 0;  // queued, running, paused, done, failed or cancelled
  virtual bool finished() const = 0;
  virtual nlohmann::json status_json() const = 0;  // GET /api/runs/{id}
  virtual nlohmann::json tree() const = 0;         // every edge so far, per worker
  virtual std::string planner() const = 0;
  virtual bool pausable() const = 0;  // the planner honours pause and step
  virtual void cancel() = 0;
  virtual void pause() = 0;
  virtual void resume() = 0;
  virtual void step() = 0;
};

}  // namespace bowc::server
