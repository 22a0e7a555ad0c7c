#pragma once
// The planner's observer for a run: turns its events into the stream's JSON messages and
// appends them to the run's EventLog. Tree edges are batched per worker (flushed with each
// window, connection and at the end); coordinates are rounded to the millimetre and GP maps
// to three decimals, which is what a picture needs. Called from every worker thread.
#include <chrono>
#include <map>
#include <mutex>
#include <vector>

#include <nlohmann/json.hpp>

#include "event_log.hpp"
#include "plan_request.hpp"
#include "plan/observer.hpp"

namespace bowc::server {

class RunRecorder final : public PlanObserver {
 public:
  RunRecorder(EventLog& log, StreamOptions options, int position_dim, std::size_t max_bytes);

  void on_edges(const EdgeEvent& e) override;
  bool wants_windows() const override { return options_.windows; }
  bool wants_window_grid() const override { return options_.windows && options_.grid_size > 0; }
  int window_grid_size() const override { return options_.grid_size; }
  void on_window(const WindowEvent& e) override;
  void on_connection(const ConnectionEvent& e) override;
  void on_solution(const std::vector<Vec3>& positions) override;

  // Appends a message with "t" (seconds since the run started) added.
  void emit(nlohmann::json message);
  void flush();  // pending tree edges
  // Every edge so far, per worker: what GET /api/runs/{id}/tree returns.
  nlohmann::json tree() const;
  std::size_t retained_bytes() const;  // what the tree holds in memory (approximately)
  double elapsed() const;

 private:
  nlohmann::json point(const Vec3& p) const;
  void flush_locked();

  EventLog& log_;
  StreamOptions options_;
  int dim_;
  std::size_t max_bytes_;
  bool windows_dropped_ = false;
  std::chrono::steady_clock::time_point t0_;
  mutable std::mutex mutex_;
  struct WorkerEdges {
    std::string direction;
    nlohmann::json pending = nlohmann::json::array();
    nlohmann::json all = nlohmann::json::array();
  };
  std::map<int, WorkerEdges> edges_;
  std::size_t tree_points_ = 0;
};

}  // namespace bowc::server
