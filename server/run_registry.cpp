#include "run_registry.hpp"

#include <malloc.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <system_error>

#include "api_error.hpp"
#include "random_id.hpp"
#include "io/json_text.hpp"
#include "io/plan_json.hpp"
#include "model/motion_model.hpp"
#include "planners/planner_catalog.hpp"

namespace bowc::server {

// ---- PauseGate -------------------------------------------------------------------------

void PauseGate::before_window(int worker) {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] {
    if (released_ || !paused_) return true;
    if (step_open_ && stepping_.count(worker) == 0) {
      // First window of this worker in the current step: let it through once.
      stepping_.insert(worker);
      return true;
    }
    return false;
  });
}

double PauseGate::paused_seconds() const {
  std::lock_guard lock(mutex_);
  return paused_total_ + (paused_ ? std::chrono::duration<double>(Clock::now() - paused_since_).count() : 0.0);
}

void PauseGate::pause() {
  std::lock_guard lock(mutex_);
  if (paused_) return;
  paused_ = true;
  step_open_ = false;
  paused_since_ = Clock::now();
}

void PauseGate::resume() {
  {
    std::lock_guard lock(mutex_);
    if (paused_) paused_total_ += std::chrono::duration<double>(Clock::now() - paused_since_).count();
    paused_ = false;
    step_open_ = false;
  }
  cv_.notify_all();
}

void PauseGate::step() {
  {
    std::lock_guard lock(mutex_);
    step_open_ = true;
    stepping_.clear();
  }
  cv_.notify_all();
}

void PauseGate::release() {
  {
    std::lock_guard lock(mutex_);
    released_ = true;
  }
  cv_.notify_all();
}

bool PauseGate::paused() const {
  std::lock_guard lock(mutex_);
  return paused_;
}

// ---- Run -------------------------------------------------------------------------------

namespace {

// Plans one run, telling `recorder` everything as it goes: the same on the server's thread
// and in a planner process.
RunOutcome perform_run(const std::string& id, const PlanJob& job, RunRecorder& recorder, PauseGate& gate,
                       std::atomic<bool>& cancel) {
  const Problem& p = *job.problem;
  const auto started = std::chrono::steady_clock::now();
  recorder.emit({{"type", "run"},
                 {"id", id},
                 {"planner", job.planner()},
                 {"model", std::string(p.model->name())},
                 {"seed", job.setup.seed},
                 {"time_limit_s", job.setup.time_limit_s},
                 {"paused", job.start_paused},
                 {"problem", job.problem_json}});
  RunOutcome o;
  nlohmann::json done = {{"type", "done"}};
  try {
    // Said before planning; the field it builds is the one a guided planner uses next.
    for (const auto& w : plan_warnings(job)) recorder.emit({{"type", "notice"}, {"code", w["code"]}, {"message", w["message"]}});
    PlanRequest req = job.setup.request(p);
    req.cancel = &cancel;
    if (job.setup.info->observable) req.observer = &recorder;
    if (job.setup.info->supports_gate) req.gate = &gate;
    const PlanResult r = plan(*job.setup.info, *job.setup.planner, req);
    recorder.flush();
    if (r.solved) o.trajectory = plan_result_json(r, p, job.setup.seed);
    o.status = cancel ? "cancelled" : "done";
    o.message = r.solved ? "" : r.message;
    o.planning_time_s = r.trajectory.planning_time_s;
    done["stats"] = r.stats;
  } catch (const std::exception& e) {
    recorder.emit({{"type", "error"}, {"message", std::string("the run failed: ") + e.what()}});
    o.status = "failed";
    o.message = e.what();
  }
  done["status"] = o.status;
  done["solved"] = o.trajectory.is_object();
  done["message"] = o.message;
  o.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  done["planning_time_s"] = o.planning_time_s;
  done["paused_s"] = gate.paused_seconds();
  done["wall_time_s"] = o.wall_time_s;
  done["trajectory"] = o.trajectory.is_object() ? o.trajectory : nlohmann::json(nullptr);
  done["windows_skipped"] = recorder.skipped_windows();
  o.done = std::move(done);  // published by the caller once the result is stored
  return o;
}

nlohmann::json outcome_json(const RunOutcome& o) {
  return {{"status", o.status}, {"trajectory", o.trajectory}, {"message", o.message}, {"planning_time_s", o.planning_time_s},
          {"wall_time_s", o.wall_time_s}};
}

RunOutcome outcome_from_json(const nlohmann::json& j) {
  RunOutcome o;
  o.status = j.at("status").get<std::string>();
  o.trajectory = j.at("trajectory");
  o.message = j.at("message").get<std::string>();
  o.planning_time_s = j.at("planning_time_s").get<double>();
  o.wall_time_s = j.at("wall_time_s").get<double>();
  return o;
}

// The planner process's recorder writes the stream's messages into its channel.
class ChannelSink final : public MessageSink {
 public:
  explicit ChannelSink(ChildChannel& channel) : channel_(channel) {}
  void append(std::string message) override {
    bytes_ += message.size();
    channel_.send(Frame::Event, message);
  }
  std::size_t bytes() const override { return bytes_; }

 private:
  ChildChannel& channel_;
  std::atomic<std::size_t> bytes_{0};
};

}  // namespace

Run::Run(std::string id, PlanJob job, const ServerConfig& config)
    : id_(std::move(id)), job_(std::move(job)), replica_(config.replica_id), max_history_bytes_(config.max_run_history_bytes),
      log_(std::make_shared<EventLog>()), last_access_(Clock::now()), created_(Clock::now()) {
  if (config.isolate_planners) process_ = std::make_unique<PlannerProcess>();
  else recorder_ = std::make_unique<RunRecorder>(*log_, job_.stream, job_.problem->model->position_dim(), max_history_bytes_);
  if (job_.start_paused) gate_.pause();
}

Run::~Run() {
  cancel();
  join();
}

std::string Run::state() const {
  std::lock_guard lock(mutex_);
  // Created paused, a run is paused from the start, before its thread has begun.
  if ((state_ == "running" || state_ == "queued") && gate_.paused()) return "paused";
  return state_;
}

bool Run::over_locked() const { return state_ == "done" || state_ == "failed" || state_ == "cancelled"; }

bool Run::pausable() const { return job_.setup.info->supports_gate; }

bool Run::finished() const {
  std::lock_guard lock(mutex_);
  return over_locked();
}

nlohmann::json Run::status_json() const {
  nlohmann::json j = {{"id", id_},
                      {"status", state()},
                      {"planner", job_.planner()},
                      {"model", std::string(job_.problem->model->name())},
                      {"seed", job_.setup.seed},
                      {"time_limit_s", job_.setup.time_limit_s},
                      {"stream_path", "/runs/" + id_},
                      {"events", log_->size()},
                      {"age_s", std::chrono::duration<double>(Clock::now() - created_).count()}};
  const pid_t pid = process_ ? process_->pid() : 0;
  j["planner_pid"] = pid > 0 ? nlohmann::json(pid) : nlohmann::json(nullptr);
  if (!replica_.empty()) j["replica"] = replica_;
  std::lock_guard lock(mutex_);
  j["solved"] = result_.is_object();
  j["trajectory"] = result_.is_object() ? result_ : nlohmann::json(nullptr);
  j["message"] = message_;
  j["planning_time_s"] = planning_time_s_;
  j["wall_time_s"] = wall_time_s_;
  j["paused_s"] = gate_.paused_seconds();
  return j;
}

nlohmann::json Run::tree() const {
  if (recorder_) return recorder_->tree();
  std::unique_lock lock(mutex_);
  if (over_locked()) return child_tree_;
  const long wanted = child_trees_ + 1;
  process_->command(Command::Tree);
  // The planner process answers between windows; a paused one at once.
  if (!tree_arrived_.wait_for(lock, std::chrono::seconds(10), [&] { return child_trees_ >= wanted || over_locked(); }))
    throw ApiError(503, "busy", "run " + id_ + "'s planner did not send its tree within 10 s; retry shortly", "", 1);
  return child_tree_;
}

std::size_t Run::retained_bytes() const {
  if (recorder_) return log_->bytes() + recorder_->retained_bytes();
  std::lock_guard lock(mutex_);
  return log_->bytes() + child_tree_bytes_;
}

void Run::start() {
  thread_ = std::thread([this] {
    {
      std::lock_guard lock(mutex_);
      if (state_ == "queued") state_ = "running";
    }
    if (process_) execute_isolated();
    else execute_here();
  });
}

void Run::finish(RunOutcome o, const std::function<void()>& publish_done) {
  {
    std::lock_guard lock(mutex_);
    result_ = std::move(o.trajectory);
    message_ = std::move(o.message);
    planning_time_s_ = o.planning_time_s;
    wall_time_s_ = o.wall_time_s;
    state_ = o.status;
    finished_at_ = Clock::now();
    tree_arrived_.notify_all();
  }
  if (publish_done) publish_done();
  log_->close();
}

void Run::execute_here() {
  RunOutcome o = perform_run(id_, job_, *recorder_, gate_, cancel_);
  const nlohmann::json done = o.done;
  finish(std::move(o), [&] { recorder_->emit(done); });
}

// In the planner process: touches only what the run was made with (job_, id_) and what it
// makes itself, never the server's objects (a server thread may have held their locks at the
// fork).
void Run::plan_in_child(ChildChannel& channel) const {
  ChannelSink sink(channel);
  RunRecorder recorder(sink, job_.stream, job_.problem->model->position_dim(), max_history_bytes_);
  PauseGate gate;
  if (job_.start_paused) gate.pause();
  std::atomic<bool> cancel{false};
  RunOutcome o;
  {
    CommandThread commands(channel, [&](Command c) {
      switch (c) {
        case Command::Cancel: cancel = true; gate.release(); break;
        case Command::Pause: gate.pause(); break;
        case Command::Resume: gate.resume(); break;
        case Command::Step: recorder.record_next_windows(); gate.step(); break;
        case Command::Tree: channel.send(Frame::Tree, dump_json(recorder.tree())); break;
      }
    });
    o = perform_run(id_, job_, recorder, gate, cancel);
    recorder.emit(o.done);  // the server holds it back until the result frame is stored
  }
  channel.send(Frame::Tree, dump_json(recorder.tree()));
  channel.send(Frame::Result, dump_json(outcome_json(o)));
}

void Run::execute_isolated() {
  std::string why;
  try {
    process_->start([this](ChildChannel& channel) { plan_in_child(channel); });
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (why.empty()) read_child();
  else fail_without_child("the run could not start: " + why, "the run could not start: " + why, created_);
}

// The history ends as the stream's contract says, with an error and done, when no planner
// process is there to say it.
void Run::fail_without_child(std::string message, const std::string& error, Clock::time_point since) {
  const double t = std::chrono::duration<double>(Clock::now() - since).count();
  log_->append(dump_json({{"type", "error"}, {"message", error}, {"t", t}}));
  log_->append(dump_json({{"type", "done"}, {"status", "failed"}, {"solved", false}, {"message", message},
                          {"planning_time_s", 0.0}, {"paused_s", 0.0}, {"wall_time_s", 0.0}, {"trajectory", nullptr}, {"windows_skipped", 0}, {"t", t}}));
  RunOutcome o;
  o.message = std::move(message);
  finish(std::move(o));
}

void Run::read_child() {
  const Clock::time_point started = Clock::now();
  Watchdog watchdog(job_.setup.time_limit_s);
  std::optional<RunOutcome> outcome;
  std::string hung;
  Frame kind{};
  std::string payload;
  // The done event is held until the result is stored (finish()): a client that reads it and
  // then asks for the run must find its trajectory there, however loaded the machine.
  std::string done_event;
  for (;;) {
    const PlannerProcess::Read r = process_->read(kind, payload, 250);
    if (r == PlannerProcess::Read::End) break;
    if (r == PlannerProcess::Read::Timeout) {
      if (!(hung = watchdog.overdue(cancel_, gate_.paused_seconds())).empty()) break;
      continue;
    }
    if (kind == Frame::Event) {
      if (!done_event.empty()) log_->append(std::move(done_event));  // not the last after all
      done_event.clear();
      if (payload.find("\"type\":\"done\"") != std::string::npos) done_event = std::move(payload);
      else log_->append(std::move(payload));
    } else if (kind == Frame::Tree) {
      nlohmann::json tree = nlohmann::json::parse(payload, nullptr, false);
      std::lock_guard lock(mutex_);
      if (!tree.is_discarded()) child_tree_ = std::move(tree);
      child_tree_bytes_ = payload.size();
      ++child_trees_;
      tree_arrived_.notify_all();
    } else if (kind == Frame::Result) {
      const nlohmann::json j = nlohmann::json::parse(payload, nullptr, false);
      try {
        outcome = outcome_from_json(j);
      } catch (const std::exception&) {
      }
    }
    payload = std::string();
  }
  const std::string ended = process_->wait(!hung.empty());
  if (outcome && hung.empty() && ended.empty()) return finish(std::move(*outcome), [&] {
      if (!done_event.empty()) log_->append(std::move(done_event));
    });
  if (!done_event.empty()) log_->append(std::move(done_event));
  const std::string what = describe_failure(hung, ended, "ended without a result");
  std::cerr << dump_json({{"event", "planner_process_failed"}, {"run", id_}, {"what", what}}) << std::endl;
  fail_without_child(what, "the run failed: " + what, started);
}

double Run::finished_seconds_ago() const {
  std::lock_guard lock(mutex_);
  return over_locked() ? std::chrono::duration<double>(Clock::now() - finished_at_).count() : -1.0;
}

void Run::cancel() {
  cancel_ = true;
  gate_.release();
  if (process_) process_->command(Command::Cancel);
}
void Run::pause() {
  gate_.pause();
  if (process_) process_->command(Command::Pause);
}
void Run::resume() {
  gate_.resume();
  if (process_) process_->command(Command::Resume);
}
void Run::step() {
  if (recorder_) recorder_->record_next_windows();  // a stepped window is always shown, whatever the rate
  gate_.step();
  if (process_) process_->command(Command::Step);
}
void Run::join() {
  if (thread_.joinable()) thread_.join();
}

// ---- RunRegistry -----------------------------------------------------------------------

RunRegistry::RunRegistry(const ServerConfig& config) : config_(config), janitor_([this] { janitor(); }) {}

RunRegistry::~RunRegistry() { shutdown(); }

std::size_t RunRegistry::active() const {
  std::lock_guard lock(mutex_);
  std::size_t n = 0;
  for (const auto& [id, r] : runs_) n += r->finished() ? 0 : 1;
  return n;
}

namespace {
void refuse_past(std::size_t active, int cap) {
  if (static_cast<int>(active) >= cap)
    throw ApiError(429, "too_many_runs",
                   "the server is running " + std::to_string(active) + " runs, its maximum; try again shortly or cancel one",
                   "", 2);
}
}  // namespace

void RunRegistry::check_capacity() const {
  if (stopping_) throw ApiError(503, "shutting_down", "the server is shutting down", "", 5);
  refuse_past(active(), config_.max_active_runs);
}

std::shared_ptr<Run> RunRegistry::create(PlanJob job, const std::function<void(Run&)>& announce) {
  if (stopping_) throw ApiError(503, "shutting_down", "the server is shutting down", "", 5);
  std::shared_ptr<Run> run;
  {
    std::lock_guard lock(mutex_);
    std::size_t n = 0;
    for (const auto& [id, r] : runs_) n += r->finished() ? 0 : 1;
    refuse_past(n, config_.max_active_runs);
    try {
      run = std::make_shared<Run>(random_id(), std::move(job), config_);
    } catch (const std::system_error& e) {  // no socket for a planner process: capacity, not the request
      throw ApiError(503, "no_planner_process", std::string("the server could not prepare a planner process (") + e.what() + "); retry shortly", "", 2);
    }
    runs_[run->id()] = run;
  }
  try {
    if (announce) announce(*run);  // outside the lock: it may wait on the network
  } catch (...) {
    std::lock_guard lock(mutex_);
    runs_.erase(run->id());
    throw;
  }
  run->start();
  return run;
}

std::shared_ptr<Run> RunRegistry::find(const std::string& id) {
  std::lock_guard lock(mutex_);
  auto it = runs_.find(id);
  if (it == runs_.end()) return nullptr;
  it->second->touch();
  return it->second;
}

std::vector<std::shared_ptr<Run>> RunRegistry::all() const {
  std::lock_guard lock(mutex_);
  std::vector<std::shared_ptr<Run>> v;
  v.reserve(runs_.size());
  for (const auto& [id, r] : runs_) v.push_back(r);
  return v;
}

RunRegistry::Retained RunRegistry::retained() const {
  std::lock_guard lock(mutex_);
  Retained r;
  for (const auto& [id, run] : runs_)
    if (run->finished_seconds_ago() >= 0.0) {
      ++r.runs;
      r.bytes += run->retained_bytes();
    }
  return r;
}

std::vector<std::shared_ptr<Run>> RunRegistry::take_evicted() {
  std::vector<std::shared_ptr<Run>> evicted;
  struct Kept {
    double age;
    std::size_t bytes;
    std::string id;
  };
  std::vector<Kept> kept;
  std::size_t bytes = 0;
  for (auto it = runs_.begin(); it != runs_.end();) {
    auto& r = it->second;
    const double age = r->finished_seconds_ago();
    if (age > config_.run_ttl_s) {
      evicted.push_back(r);
      it = runs_.erase(it);
      continue;
    }
    if (age >= 0.0) {
      kept.push_back({age, r->retained_bytes(), it->first});
      bytes += kept.back().bytes;
    } else if (r->idle_seconds() > config_.run_ttl_s && r->state() == "paused") {
      r->cancel();  // nobody is stepping it any more
    }
    ++it;
  }
  std::sort(kept.begin(), kept.end(), [](const Kept& a, const Kept& b) { return a.age > b.age; });  // oldest first
  std::size_t count = kept.size();
  for (const Kept& k : kept) {
    const bool too_many = static_cast<int>(count) > config_.max_finished_runs;
    // The newest finished run stays whatever it holds, so its client can fetch its result.
    if (!too_many && (bytes <= config_.max_retained_bytes || count == 1)) break;
    auto it = runs_.find(k.id);
    evicted.push_back(it->second);
    runs_.erase(it);
    --count;
    bytes -= k.bytes;
  }
  return evicted;
}

void RunRegistry::janitor() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    cv_.wait_for(lock, std::chrono::milliseconds(250));
    std::vector<std::shared_ptr<Run>> evicted = take_evicted();
    if (evicted.empty()) continue;
    lock.unlock();
    evicted.clear();  // joins finished threads and frees their histories outside the lock
    // glibc keeps freed arenas mapped; a run's history can be hundreds of MB, so give the
    // memory back to the system (a stream client still reading an evicted run keeps its log).
    malloc_trim(0);
    lock.lock();
  }
}

void RunRegistry::shutdown() {
  if (stopping_.exchange(true)) return;
  cv_.notify_all();
  if (janitor_.joinable()) janitor_.join();
  std::map<std::string, std::shared_ptr<Run>> runs;
  {
    std::lock_guard lock(mutex_);
    runs = runs_;
  }
  for (auto& [id, r] : runs) r->cancel();
  for (auto& [id, r] : runs) r->join();
}

}  // namespace bowc::server
