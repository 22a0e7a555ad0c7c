#pragma once
// Asynchronous runs. A run is an id, a state (queued, running, paused, done, failed,
// cancelled), a cancel flag, a pause gate and an event history; it plans on its own thread,
// so the HTTP threads only ever start, inspect or signal it. A failure inside one run is
// caught in that run and becomes its "failed" state. Finished runs expire --run-ttl after
// they finish, and the oldest go first past --max-finished-runs or --max-retained-bytes.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "event_log.hpp"
#include "plan_request.hpp"
#include "run_recorder.hpp"
#include "plan/run_gate.hpp"
#include "server_config.hpp"

namespace bowc::server {

// Pause / resume / step for one run (see search/run_gate.hpp).
class PauseGate final : public RunGate {
 public:
  void before_window(int worker) override;
  double paused_seconds() const override;
  void pause();
  void resume();
  void step();        // one window per worker, then paused again
  void release();     // cancelled: never block again
  bool paused() const;

 private:
  using Clock = std::chrono::steady_clock;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool paused_ = false, released_ = false;
  std::set<int> stepping_;  // workers still allowed one window in this step
  bool step_open_ = false;
  Clock::time_point paused_since_;
  double paused_total_ = 0.0;
};

class Run {
 public:
  Run(std::string id, PlanJob job, const ServerConfig& config);
  ~Run();

  const std::string& id() const { return id_; }
  std::string state() const;
  bool finished() const;
  nlohmann::json status_json() const;  // GET /api/runs/{id}
  nlohmann::json tree() const { return recorder_.tree(); }
  std::shared_ptr<EventLog> log() const { return log_; }
  const PlanJob& job() const { return job_; }

  void start();
  void cancel();
  void pause();
  void resume();
  void step();
  void join();

  void touch() { last_access_ = Clock::now(); }
  double idle_seconds() const { return std::chrono::duration<double>(Clock::now() - last_access_.load()).count(); }
  // Seconds since the run finished; negative while it has not.
  double finished_seconds_ago() const;
  // What keeping this run costs: its event history and its tree.
  std::size_t retained_bytes() const { return log_->bytes() + recorder_.retained_bytes(); }

 private:
  using Clock = std::chrono::steady_clock;
  void execute();
  bool over_locked() const;  // done, failed or cancelled; under mutex_

  std::string id_;
  PlanJob job_;
  std::shared_ptr<EventLog> log_;
  RunRecorder recorder_;
  PauseGate gate_;
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  std::string state_ = "queued";
  nlohmann::json result_;  // the trajectory JSON (with metrics) once done
  std::string message_;
  double planning_time_s_ = 0.0;
  std::atomic<Clock::time_point> last_access_;
  Clock::time_point created_, finished_at_;
  std::thread thread_;
};

class RunRegistry {
 public:
  explicit RunRegistry(const ServerConfig& config);
  ~RunRegistry();

  // Throws ApiError 429 (with Retry-After) when max_active_runs are active.
  std::shared_ptr<Run> create(PlanJob job);
  void check_capacity() const;  // the same test, before a request is parsed
  // nullptr when unknown (or expired); a hit counts as access.
  std::shared_ptr<Run> find(const std::string& id);
  std::size_t active() const;
  struct Retained {
    std::size_t runs = 0, bytes = 0;
  };
  Retained retained() const;  // finished runs kept, and what they hold
  void shutdown();  // cancel every run and wait for them

 private:
  void janitor();
  // Takes out of runs_ what has expired or is past the caps (oldest finished first).
  std::vector<std::shared_ptr<Run>> take_evicted();

  const ServerConfig& config_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Run>> runs_;
  std::atomic<bool> stopping_{false};
  std::condition_variable cv_;
  std::thread janitor_;
};

}  // namespace bowc::server
