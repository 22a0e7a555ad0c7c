#pragma once
// The planner's observer for a run. Watching must not slow the planner, so the hooks (called
// on the worker threads) only copy plain data into that worker's own buffer, behind a lock no
// other worker takes, and windows are sampled at the stream's rate before they are built
// (take_window). A serialiser thread swaps the buffers out every few milliseconds, turns them
// into the stream's JSON messages (tree edges batched per worker, coordinates rounded to the
// millimetre and GP maps to three decimals) and appends them to the run's EventLog.
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "event_log.hpp"
#include "plan_request.hpp"
#include "plan/observer.hpp"

namespace bowc::server {

class RunRecorder final : public PlanObserver {
 public:
  RunRecorder(MessageSink& log, StreamOptions options, int position_dim, std::size_t max_bytes);
  ~RunRecorder() override;
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  // Planner side (worker threads).
  void on_edges(const EdgeEvent& e) override;
  bool wants_windows() const override { return options_.windows; }
  bool wants_window_grid() const override { return options_.windows && options_.grid_size > 0; }
  int window_grid_size() const override { return options_.grid_size; }
  bool take_window(int worker) override;
  void on_window(const WindowEvent& e) override;
  void on_connection(const ConnectionEvent& e) override;
  void on_solution(const std::vector<Vec3>& positions) override;

  // Run side. emit() appends a message (with "t", seconds since the run started) after
  // everything the planner handed over before it; flush() serialises that now.
  void emit(nlohmann::json message);
  void flush();
  // Every worker's next window is recorded whatever the rate (a teacher's step).
  void record_next_windows();
  // Every edge so far, per worker: what GET /api/runs/{id}/tree returns.
  nlohmann::json tree() const;
  std::size_t retained_bytes() const;  // what the tree holds
  double elapsed() const;
  // Windows the planner ran and the stream skipped (sampled out), over all workers.
  long skipped_windows() const;

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr int kSlots = 64;  // workers per run (the server's --max-workers cap)

  enum class Kind : unsigned char { Edges, Window, Connection };
  struct Record {
    long seq;    // the order the hooks were called in (a deterministic run's is the same every time)
    double t;
    Kind kind;
    int index;   // Edges: into Buffer::edges; Window: windows; Connection: connections
  };
  struct Edge {
    int parent;
    Vec3 from;
    std::uint32_t first, count;  // into the buffer's (or the tree's) points
    Direction direction;
  };
  struct Buffer {
    std::vector<Record> records;
    std::vector<Edge> edges;
    std::vector<Vec3> points;
    std::vector<WindowEvent> windows;
    std::vector<long> skipped;  // per window: the worker's windows skipped before it
    std::vector<ConnectionEvent> connections;
    void clear();
  };
  // One per worker, on its own cache lines; only that worker and the serialiser lock it.
  struct alignas(64) Slot {
    std::mutex mutex;
    Buffer buffer;
    double next_window_t = 0.0;  // take_window: the earliest time of the next recorded window
    long windows = 0;            // windows this worker started
    long skipped = 0;            // windows skipped since the last recorded one
    std::atomic<long> skipped_total{0};
    std::atomic<bool> take_next{false};
  };
  struct WorkerTree {
    bool seen = false;
    Direction direction = Direction::Forward;
    std::vector<Edge> edges;
    std::vector<Vec3> points;
    // Edges not yet in a "tree" message, as JSON text: they are most of a stream, and
    // writing them directly costs the serialiser (on a core the workers share) a fraction
    // of building nlohmann::json values and dumping them.
    std::string pending;
    std::size_t pending_edges = 0;
    double pending_t = 0.0;  // when the last of them was added
  };

  void serialise_loop();
  void drain_locked();  // under drain_mutex_
  void append_locked(nlohmann::json message, double t);
  void append_text_locked(std::string object_without_t, double t);  // "{...": gets ,"t":...}
  void flush_edges_locked();
  nlohmann::json point(const Vec3& p) const;
  void append_point(std::string& out, const Vec3& p) const;
  bool over_budget(double seconds) const;  // the tree's messages past max_tree_bytes_per_s  // [x,y] or [x,y,z] to the millimetre
  nlohmann::json window_json(const WindowEvent& e, long skipped) const;
  nlohmann::json connection_json(const ConnectionEvent& e) const;

  MessageSink& log_;
  StreamOptions options_;
  int dim_;
  std::size_t max_bytes_;
  Clock::time_point t0_;
  std::array<Slot, kSlots> slots_;
  std::atomic<int> slots_used_{0};  // highest worker id seen, plus one
  std::atomic<long> seq_{0};
  long every_nth_ = 1;              // by_count: a worker's windows recorded
  Slot& slot(int worker);

  // The serialiser's state.
  mutable std::mutex drain_mutex_;
  std::array<Buffer, kSlots> spare_;  // swapped with the slots' buffers
  std::array<WorkerTree, kSlots> trees_;
  std::size_t tree_points_ = 0, tree_edges_ = 0;
  bool windows_dropped_ = false, edges_thinned_ = false;
  std::size_t tree_bytes_ = 0;  // of the "tree" messages sent
  std::mutex solution_mutex_;
  std::optional<std::vector<Vec3>> solution_;
  double solution_t_ = 0.0;
  bool solution_sent_ = false;
  double last_t_ = 0.0;

  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread serialiser_;
};

}  // namespace bowc::server
