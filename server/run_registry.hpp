#pragma once
// Asynchronous runs. A run is an id, a state (queued, running, paused, done, failed,
// cancelled), a cancel flag, a pause gate and an event history; it has a thread of its own,
// so the HTTP threads only ever start, inspect or signal it. That thread plans, or (the
// default, --isolation process) waits for a planner process that plans (planner_process.hpp).
// A failure inside one run, a crash of its planner process included, becomes its "failed"
// state. Finished runs expire --run-ttl after
// they finish, and the oldest go first past --max-finished-runs or --max-retained-bytes.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "event_log.hpp"
#include "plan_request.hpp"
#include "planner_process.hpp"
#include "run_recorder.hpp"
#include "run_view.hpp"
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

// What a run came to, however it ran.
struct RunOutcome {
  std::string status = "failed";  // done, cancelled or failed
  nlohmann::json trajectory;       // null unless solved
  std::string message;
  double planning_time_s = 0.0;  // excludes time paused
  double wall_time_s = 0.0;      // from the planner's start to its answer, pauses included
  nlohmann::json done;           // the stream's done event, published after the result is stored (not sent between processes)
};

class Run final : public RunView {
 public:
  Run(std::string id, PlanJob job, const ServerConfig& config);
  ~Run() override;

  const std::string& id() const override { return id_; }
  std::string state() const override;
  bool finished() const override;
  nlohmann::json status_json() const override;
  nlohmann::json tree() const override;
  std::string planner() const override { return job_.planner(); }
  bool pausable() const override;
  std::shared_ptr<EventLog> log() const { return log_; }
  const PlanJob& job() const { return job_; }

  void start();
  void cancel() override;
  void pause() override;
  void resume() override;
  void step() override;
  void join();

  void touch() { last_access_ = Clock::now(); }
  double idle_seconds() const { return std::chrono::duration<double>(Clock::now() - last_access_.load()).count(); }
  // Seconds since the run finished; negative while it has not.
  double finished_seconds_ago() const;
  // What keeping this run costs: its event history and its tree.
  std::size_t retained_bytes() const;

 private:
  using Clock = std::chrono::steady_clock;
  void execute_here();      // --isolation thread: plans on this run's thread
  void execute_isolated();  // --isolation process: a planner process plans, this thread reads it
  void plan_in_child(ChildChannel& channel) const;  // in the planner process
  void read_child();        // execute_isolated's loop over the child's frames
  // Stores the outcome, then publishes the done event (held back so that a client who sees
  // it finds the result in GET /api/runs/ID), then closes the history.
  void finish(RunOutcome outcome, const std::function<void()>& publish_done = {});
  void fail_without_child(std::string message, const std::string& error, Clock::time_point since);
  bool over_locked() const;  // done, failed or cancelled; under mutex_

  std::string id_;
  PlanJob job_;
  std::string replica_;  // the replica it runs on, when replicas share runs
  std::size_t max_history_bytes_;
  std::shared_ptr<EventLog> log_;
  std::unique_ptr<RunRecorder> recorder_;    // thread isolation
  std::unique_ptr<PlannerProcess> process_;  // process isolation
  // In process isolation this gate only mirrors the child's (what state() and paused_s say).
  PauseGate gate_;
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  mutable std::condition_variable tree_arrived_;
  std::string state_ = "queued";
  nlohmann::json result_;  // the trajectory JSON (with metrics) once done
  std::string message_;
  double planning_time_s_ = 0.0;
  double wall_time_s_ = 0.0;
  nlohmann::json child_tree_ = nlohmann::json::array();  // the planner process's latest tree
  std::size_t child_tree_bytes_ = 0;
  long child_trees_ = 0;  // trees received
  std::atomic<Clock::time_point> last_access_;
  Clock::time_point created_, finished_at_;
  std::thread thread_;
};

class RunRegistry {
 public:
  explicit RunRegistry(const ServerConfig& config);
  ~RunRegistry();

  // Throws ApiError 429 (with Retry-After) when max_active_runs are active. `announce`, when
  // given, is told of the run before it starts; if it throws, the run never starts.
  std::shared_ptr<Run> create(PlanJob job, const std::function<void(Run&)>& announce = {});
  void check_capacity() const;  // the same test, before a request is parsed
  // nullptr when unknown (or expired); a hit counts as access.
  std::shared_ptr<Run> find(const std::string& id);
  std::size_t active() const;
  std::vector<std::shared_ptr<Run>> all() const;  // every run kept, finished or not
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
