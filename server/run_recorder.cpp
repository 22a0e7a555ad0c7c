#include "run_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "io/json_text.hpp"
#include "thread_priority.hpp"

namespace bowc::server {

namespace {
double r3(double x) { return std::round(x * 1000.0) / 1000.0; }

// x rounded to `decimals` places, as JSON, without trailing zeros ("1.5", "-0.25", "3").
void append_fixed(std::string& out, double x, int decimals) {
  static constexpr long long kScale[] = {1, 10, 100, 1000, 10000, 100000, 1000000};
  const long long scale = kScale[decimals];
  long long v = std::llround(x * static_cast<double>(scale));
  if (v < 0) {
    out += '-';
    v = -v;
  }
  char buf[32];
  int n = std::snprintf(buf, sizeof buf, "%lld", v / scale);
  out.append(buf, static_cast<std::size_t>(n));
  long long frac = v % scale;
  if (frac == 0) return;
  int digits = decimals;
  while (frac % 10 == 0) {
    frac /= 10;
    --digits;
  }
  n = std::snprintf(buf, sizeof buf, ".%0*lld", digits, frac);
  out.append(buf, static_cast<std::size_t>(n));
}
// How often the serialiser turns what the workers handed over into messages: often enough
// for a smooth picture (a browser draws at most 60 frames a second), rarely enough that the
// tree's edges go out in batches.
constexpr auto kSerialisePeriod = std::chrono::milliseconds(20);
constexpr std::size_t kEdgesPerMessage = 64;
// A streamed chain keeps a point where it is this far from the last one kept (and always its
// end): a picture needs no more, and the tree's states (2 cm apart at 1 m/s) were most of a
// stream's bytes. GET /api/runs/{id}/tree keeps every state.
constexpr double kStreamPointSpacing = 0.10;
}  // namespace

void RunRecorder::Buffer::clear() {
  records.clear();
  edges.clear();
  points.clear();
  windows.clear();
  skipped.clear();
  connections.clear();
}

RunRecorder::RunRecorder(MessageSink& log, StreamOptions options, int position_dim, std::size_t max_bytes)
    : log_(log), options_(options), dim_(position_dim), max_bytes_(max_bytes), t0_(Clock::now()),
      every_nth_(static_cast<long>(std::ceil(1000.0 / options.windows_per_s))), serialiser_([this] { serialise_loop(); }) {}

RunRecorder::~RunRecorder() {
  {
    std::lock_guard lock(wake_mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  serialiser_.join();
}

double RunRecorder::elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

RunRecorder::Slot& RunRecorder::slot(int worker) {
  const int id = std::clamp(worker, 0, kSlots - 1);
  int used = slots_used_.load(std::memory_order_relaxed);
  while (used <= id && !slots_used_.compare_exchange_weak(used, id + 1)) {
  }
  return slots_[static_cast<std::size_t>(id)];
}

// ---- planner side: copies into the worker's own buffer, nothing else ---------------------

void RunRecorder::on_edges(const EdgeEvent& e) {
  Slot& s = slot(e.worker);
  const double t = elapsed();
  std::lock_guard lock(s.mutex);
  Buffer& b = s.buffer;
  b.records.push_back({seq_.fetch_add(1, std::memory_order_relaxed), t, Kind::Edges, static_cast<int>(b.edges.size())});
  b.edges.push_back({e.parent_node, e.parent_position, static_cast<std::uint32_t>(b.points.size()),
                     static_cast<std::uint32_t>(e.positions.size()), e.direction});
  b.points.insert(b.points.end(), e.positions.begin(), e.positions.end());
}

bool RunRecorder::take_window(int worker) {
  Slot& s = slot(worker);  // only this worker touches next_window_t and skipped
  const long n = s.windows++;
  if (s.take_next.exchange(false)) return true;
  if (options_.by_count) {
    if (n % every_nth_ == 0) return true;
  } else if (const double t = elapsed(); t >= s.next_window_t) {
    // Each worker gets its share of the rate, so all of them together stay within it.
    s.next_window_t = t + slots_used_.load(std::memory_order_relaxed) / options_.windows_per_s;
    return true;
  }
  ++s.skipped;
  s.skipped_total.fetch_add(1, std::memory_order_relaxed);
  return false;
}

void RunRecorder::on_window(const WindowEvent& e) {
  Slot& s = slot(e.worker);
  const double t = elapsed();
  std::lock_guard lock(s.mutex);
  Buffer& b = s.buffer;
  b.records.push_back({seq_.fetch_add(1, std::memory_order_relaxed), t, Kind::Window, static_cast<int>(b.windows.size())});
  b.windows.push_back(e);
  b.skipped.push_back(s.skipped);
  s.skipped = 0;
}

void RunRecorder::on_connection(const ConnectionEvent& e) {
  Slot& s = slot(e.worker);
  const double t = elapsed();
  std::lock_guard lock(s.mutex);
  Buffer& b = s.buffer;
  b.records.push_back({seq_.fetch_add(1, std::memory_order_relaxed), t, Kind::Connection, static_cast<int>(b.connections.size())});
  b.connections.push_back(e);
}

void RunRecorder::on_solution(const std::vector<Vec3>& positions) {
  // Kept aside; the serialiser sends it after every edge and connection handed over before.
  std::lock_guard lock(solution_mutex_);
  solution_ = positions;
  solution_t_ = elapsed();
}

void RunRecorder::record_next_windows() {
  for (auto& s : slots_) s.take_next = true;
}

long RunRecorder::skipped_windows() const {
  long n = 0;
  for (const auto& s : slots_) n += s.skipped_total.load(std::memory_order_relaxed);
  return n;
}

// ---- the serialiser ------------------------------------------------------------------------

void RunRecorder::serialise_loop() {
  lower_this_thread();  // below the workers: the buffers wait, and a run's end flushes them
  std::unique_lock wake(wake_mutex_);
  while (!stopping_) {
    wake_.wait_for(wake, kSerialisePeriod);
    wake.unlock();
    {
      // Only drained: edges go out in batches of kEdgesPerMessage and before each window,
      // connection and solution, never at a drain's whim, so the messages do not depend on
      // when the serialiser woke.
      std::lock_guard lock(drain_mutex_);
      drain_locked();
    }
    wake.lock();
  }
}

void RunRecorder::emit(nlohmann::json message) {
  const double t = elapsed();
  std::lock_guard lock(drain_mutex_);
  drain_locked();
  flush_edges_locked();
  append_locked(std::move(message), t);
}

void RunRecorder::flush() {
  std::lock_guard lock(drain_mutex_);
  drain_locked();
  flush_edges_locked();
}

void RunRecorder::append_locked(nlohmann::json m, double t) {
  // A record stamped just before a drain can be swapped out just after it: "t" never goes back.
  last_t_ = std::max(last_t_, std::round(t * 1e6) / 1e6);
  m["t"] = last_t_;
  log_.append(dump_json(m));
}

void RunRecorder::append_text_locked(std::string m, double t) {
  last_t_ = std::max(last_t_, std::round(t * 1e6) / 1e6);
  m += ",\"t\":";
  append_fixed(m, last_t_, 6);
  m += '}';
  log_.append(std::move(m));
}

bool RunRecorder::over_budget(double seconds) const {
  // A second's worth from the start, so that short runs are streamed in full.
  return static_cast<double>(tree_bytes_) > options_.max_tree_bytes_per_s * std::max(1.0, seconds);
}

void RunRecorder::append_point(std::string& out, const Vec3& p) const {
  out += '[';
  for (int a = 0; a < dim_; ++a) {
    if (a) out += ',';
    append_fixed(out, p[a], 3);
  }
  out += ']';
}

nlohmann::json RunRecorder::point(const Vec3& p) const {
  return dim_ == 3 ? nlohmann::json::array({r3(p[0]), r3(p[1]), r3(p[2])}) : nlohmann::json::array({r3(p[0]), r3(p[1])});
}

void RunRecorder::flush_edges_locked() {
  const int used = slots_used_.load();
  for (int w = 0; w < used; ++w) {
    WorkerTree& tr = trees_[static_cast<std::size_t>(w)];
    if (tr.pending_edges == 0) continue;
    std::string m = "{\"type\":\"tree\",\"worker\":" + std::to_string(w) + ",\"direction\":\"";
    m += to_string(tr.direction);
    m += "\",\"edges\":[";
    m += tr.pending;
    m += ']';
    tree_bytes_ += m.size();
    append_text_locked(std::move(m), tr.pending_t);
    tr.pending.clear();
    tr.pending_edges = 0;
  }
}

void RunRecorder::drain_locked() {
  const int used = slots_used_.load();
  // Looked at before the buffers are swapped: every edge handed over before the solution is
  // then in them, so the solution follows its edges in every run.
  bool solution_ready = false;
  {
    std::lock_guard lock(solution_mutex_);
    solution_ready = solution_ && !solution_sent_;
  }
  std::vector<std::tuple<long, int, int>> order;  // (seq, worker, record)
  for (int w = 0; w < used; ++w) {
    Slot& s = slots_[static_cast<std::size_t>(w)];
    Buffer& mine = spare_[static_cast<std::size_t>(w)];
    {
      std::lock_guard lock(s.mutex);
      std::swap(s.buffer, mine);  // the worker keeps the spare's capacity: no allocation
    }
    for (int k = 0; k < static_cast<int>(mine.records.size()); ++k) order.emplace_back(mine.records[static_cast<std::size_t>(k)].seq, w, k);
  }
  std::sort(order.begin(), order.end());
  for (const auto& [seq, w, k] : order) {
    const Buffer& b = spare_[static_cast<std::size_t>(w)];
    const Record& r = b.records[static_cast<std::size_t>(k)];
    const double t = r.t;
    WorkerTree& tr = trees_[static_cast<std::size_t>(w)];
    switch (r.kind) {
      case Kind::Edges: {
        const Edge& e = b.edges[static_cast<std::size_t>(r.index)];
        if (tr.seen && tr.direction != e.direction) flush_edges_locked();  // one direction per message
        tr.seen = true;
        tr.direction = e.direction;
        tr.points.insert(tr.points.end(), b.points.begin() + e.first, b.points.begin() + e.first + e.count);
        tr.edges.push_back({e.parent, e.from, static_cast<std::uint32_t>(tr.points.size() - e.count), e.count, e.direction});
        tree_points_ += e.count;
        ++tree_edges_;
        // A deterministic run's budget counts hooks (about a thousand a second), not the clock.
        if (over_budget(options_.by_count ? static_cast<double>(seq) / 1000.0 : t)) {
          // Kept for GET /api/runs/{id}/tree, not streamed; the stream says so once.
          if (!edges_thinned_) {
            edges_thinned_ = true;
            append_locked({{"type", "notice"},
                           {"code", "tree_thinned"},
                           {"message", "this run's tree grows faster than its stream may carry; some edges are left out of "
                                       "the stream (GET /api/runs/{id}/tree has them all)"}},
                          t);
          }
          break;
        }
        std::string& out = tr.pending;
        if (tr.pending_edges++ > 0) out += ',';
        out += "{\"parent\":" + std::to_string(e.parent) + ",\"from\":";
        append_point(out, e.from);
        out += ",\"states\":" + std::to_string(e.count) + ",\"points\":[";
        Vec3 last = e.from;
        bool any = false;
        for (std::uint32_t i = 0; i < e.count; ++i) {
          const Vec3& p = b.points[e.first + i];
          if (i + 1 == e.count || (p - last).norm() >= kStreamPointSpacing) {
            if (any) out += ',';
            append_point(out, p);
            any = true;
            last = p;
          }
        }
        out += "]}";
        tr.pending_t = t;
        if (tr.pending_edges >= kEdgesPerMessage) flush_edges_locked();
        break;
      }
      case Kind::Window: {
        // Past the history cap, windows (the bulk of a stream) stop being recorded; the tree,
        // connections and the result still are, and the stream says so once.
        const long skipped = b.skipped[static_cast<std::size_t>(r.index)];
        if (log_.bytes() > max_bytes_) {
          if (!windows_dropped_) {
            windows_dropped_ = true;
            append_locked({{"type", "notice"}, {"message", "this run's history reached the server's cap; windows are no longer recorded"}}, t);
          }
          break;
        }
        flush_edges_locked();  // the window's origin is in the tree before the window is
        append_locked(window_json(b.windows[static_cast<std::size_t>(r.index)], skipped), t);
        break;
      }
      case Kind::Connection:
        flush_edges_locked();
        append_locked(connection_json(b.connections[static_cast<std::size_t>(r.index)]), t);
        break;
    }
  }
  for (int w = 0; w < used; ++w) spare_[static_cast<std::size_t>(w)].clear();
  if (!solution_ready) return;
  // Copied out: the worker that found it must never wait for the sink.
  std::vector<Vec3> positions;
  double t = 0.0;
  {
    std::lock_guard lock(solution_mutex_);
    positions = *solution_;
    t = solution_t_;
    solution_sent_ = true;
  }
  flush_edges_locked();
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : positions) pts.push_back(point(p));
  append_locked({{"type", "solution"}, {"positions", pts}}, t);
}

nlohmann::json RunRecorder::window_json(const WindowEvent& e, long skipped) const {
  nlohmann::json cands = nlohmann::json::array();
  for (const auto& c : e.candidates) {
    nlohmann::json z = nlohmann::json::array(), u = nlohmann::json::array(), roll = nlohmann::json::array();
    for (int i = 0; i < c.z.size(); ++i) z.push_back(r3(c.z[i]));
    for (int i = 0; i < c.control.size(); ++i) u.push_back(r3(c.control[i]));
    for (const auto& p : c.rollout) roll.push_back(point(p));
    cands.push_back({{"z", z}, {"control", u}, {"reward", r3(c.reward)}, {"margin", r3(c.margin)},
                     {"feasible", c.feasible}, {"acquired", c.from_acquisition}, {"aimed", c.aimed},
                     {"rollout", roll}});
  }
  nlohmann::json m = {{"type", "window"},      {"worker", e.worker},  {"direction", to_string(e.direction)},
                      {"from", point(e.from)}, {"target", point(e.target)}, {"chosen", e.chosen},
                      {"skipped", skipped},    {"candidates", cands}};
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
  return m;
}

nlohmann::json RunRecorder::connection_json(const ConnectionEvent& e) const {
  nlohmann::json bridge = nlohmann::json::array();
  for (const auto& p : e.bridge) bridge.push_back(point(p));
  return {{"type", "connection"},
          {"forward_worker", e.forward_worker},
          {"backward_worker", e.backward_worker},
          {"forward", point(e.forward_position)},
          {"backward", point(e.backward_position)},
          {"accepted", e.accepted},
          {"bridge_error", std::isfinite(e.bridge_error) && e.bridge_error >= 0 ? nlohmann::json(e.bridge_error) : nlohmann::json(nullptr)},
          {"bridge", bridge}};
}

nlohmann::json RunRecorder::tree() const {
  std::lock_guard lock(drain_mutex_);
  nlohmann::json out = nlohmann::json::array();
  const int used = slots_used_.load();
  for (int w = 0; w < used; ++w) {
    const WorkerTree& tr = trees_[static_cast<std::size_t>(w)];
    if (!tr.seen) continue;
    nlohmann::json edges = nlohmann::json::array();
    for (const Edge& e : tr.edges) {
      nlohmann::json pts = nlohmann::json::array();
      for (std::uint32_t i = 0; i < e.count; ++i) pts.push_back(point(tr.points[e.first + i]));
      edges.push_back({{"parent", e.parent}, {"from", point(e.from)}, {"points", std::move(pts)}});
    }
    out.push_back({{"worker", w}, {"direction", to_string(tr.direction)}, {"edges", std::move(edges)}});
  }
  return out;
}

std::size_t RunRecorder::retained_bytes() const {
  std::lock_guard lock(drain_mutex_);
  return tree_points_ * sizeof(Vec3) + tree_edges_ * sizeof(Edge);
}

}  // namespace bowc::server
