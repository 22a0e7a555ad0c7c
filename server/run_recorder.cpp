#include "run_recorder.hpp"

#include <cmath>

#include "io/json_text.hpp"

namespace bowc::server {

namespace {
double r3(double x) { return std::round(x * 1000.0) / 1000.0; }
}  // namespace

RunRecorder::RunRecorder(EventLog& log, StreamOptions options, int position_dim, std::size_t max_bytes)
    : log_(log), options_(options), dim_(position_dim), max_bytes_(max_bytes), t0_(std::chrono::steady_clock::now()) {}

double RunRecorder::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

nlohmann::json RunRecorder::point(const Vec3& p) const {
  return dim_ == 3 ? nlohmann::json::array({r3(p[0]), r3(p[1]), r3(p[2])}) : nlohmann::json::array({r3(p[0]), r3(p[1])});
}

void RunRecorder::emit(nlohmann::json m) {
  m["t"] = std::round(elapsed() * 1e6) / 1e6;
  log_.append(dump_json(m));
}

void RunRecorder::flush_locked() {
  for (auto& [w, e] : edges_) {
    if (e.pending.empty()) continue;
    emit({{"type", "tree"}, {"worker", w}, {"direction", e.direction}, {"edges", std::move(e.pending)}});
    e.pending = nlohmann::json::array();
  }
}

void RunRecorder::flush() {
  std::lock_guard lock(mutex_);
  flush_locked();
}

void RunRecorder::on_edges(const EdgeEvent& e) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : e.positions) pts.push_back(point(p));
  nlohmann::json edge = {{"parent", e.parent_node}, {"from", point(e.parent_position)}, {"points", std::move(pts)}};
  std::lock_guard lock(mutex_);
  auto& w = edges_[e.worker];
  w.direction = to_string(e.direction);
  w.all.push_back(edge);
  tree_points_ += e.positions.size() + 1;
  w.pending.push_back(std::move(edge));
  if (w.pending.size() >= 64) flush_locked();
}

void RunRecorder::on_window(const WindowEvent& e) {
  // Past the history cap, windows (the bulk of a stream) stop being recorded; the tree,
  // connections and the result still are, and the stream says so once.
  if (log_.bytes() > max_bytes_) {
    std::lock_guard lock(mutex_);
    if (!windows_dropped_) {
      windows_dropped_ = true;
      emit({{"type", "notice"}, {"message", "this run's history reached the server's cap; windows are no longer recorded"}});
    }
    return;
  }
  nlohmann::json cands = nlohmann::json::array();
  for (const auto& c : e.candidates) {
    nlohmann::json z = nlohmann::json::array(), u = nlohmann::json::array(), roll = nlohmann::json::array();
    for (int i = 0; i < c.z.size(); ++i) z.push_back(r3(c.z[i]));
    for (int i = 0; i < c.control.size(); ++i) u.push_back(r3(c.control[i]));
    for (const auto& p : c.rollout) roll.push_back(point(p));
    cands.push_back({{"z", z}, {"control", u}, {"reward", r3(c.reward)}, {"margin", r3(c.margin)},
                     {"feasible", c.feasible}, {"acquired", c.from_acquisition}, {"rollout", roll}});
  }
  nlohmann::json m = {{"type", "window"},      {"worker", e.worker},  {"direction", to_string(e.direction)},
                      {"from", point(e.from)}, {"target", point(e.target)}, {"chosen", e.chosen},
                      {"candidates", cands}};
  if (e.grid.size > 0) {
    auto grid = [](const std::vector<float>& v) {
      nlohmann::json a = nlohmann::json::array();
      for (float x : v) a.push_back(r3(x));
      return a;
    };
    m["grid"] = {{"dims", {e.grid.dim_x, e.grid.dim_y}},
                 {"size", e.grid.size},
                 {"reward_mean", grid(e.grid.reward_mean)},
                 {"reward_sigma", grid(e.grid.reward_sigma)},
                 {"p_feasible", grid(e.grid.p_feasible)},
                 {"acquisition", grid(e.grid.acquisition)}};
  }
  std::lock_guard lock(mutex_);
  flush_locked();
  emit(std::move(m));
}

void RunRecorder::on_connection(const ConnectionEvent& e) {
  nlohmann::json bridge = nlohmann::json::array();
  for (const auto& p : e.bridge) bridge.push_back(point(p));
  std::lock_guard lock(mutex_);
  flush_locked();
  emit({{"type", "connection"},
        {"forward_worker", e.forward_worker},
        {"backward_worker", e.backward_worker},
        {"forward", point(e.forward_position)},
        {"backward", point(e.backward_position)},
        {"accepted", e.accepted},
        {"bridge_error", std::isfinite(e.bridge_error) && e.bridge_error >= 0 ? nlohmann::json(e.bridge_error) : nlohmann::json(nullptr)},
        {"bridge", bridge}});
}

void RunRecorder::on_solution(const std::vector<Vec3>& positions) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : positions) pts.push_back(point(p));
  std::lock_guard lock(mutex_);
  flush_locked();
  emit({{"type", "solution"}, {"positions", pts}});
}

std::size_t RunRecorder::retained_bytes() const {
  std::lock_guard lock(mutex_);
  // A point held as JSON: the array value, its heap block and two or three number values.
  return tree_points_ * 96;
}

nlohmann::json RunRecorder::tree() const {
  std::lock_guard lock(mutex_);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [w, e] : edges_) out.push_back({{"worker", w}, {"direction", e.direction}, {"edges", e.all}});
  return out;
}

}  // namespace bowc::server
