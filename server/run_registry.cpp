#include "run_registry.hpp"

#include <malloc.h>

#include <algorithm>
#include <random>

#include "api_error.hpp"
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

Run::Run(std::string id, PlanJob job, const ServerConfig& config)
    : id_(std::move(id)), job_(std::move(job)), log_(std::make_shared<EventLog>()),
      recorder_(*log_, job_.stream, job_.problem->model->position_dim(), config.max_run_history_bytes),
      last_access_(Clock::now()), created_(Clock::now()) {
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
  std::lock_guard lock(mutex_);
  j["solved"] = result_.is_object();
  j["trajectory"] = result_.is_object() ? result_ : nlohmann::json(nullptr);
  j["message"] = message_;
  j["planning_time_s"] = planning_time_s_;
  j["paused_s"] = gate_.paused_seconds();
  return j;
}

void Run::start() {
  thread_ = std::thread([this] { execute(); });
}

void Run::execute() {
  {
    std::lock_guard lock(mutex_);
    if (state_ == "queued") state_ = "running";
  }
  const Problem& p = *job_.problem;
  recorder_.emit({{"type", "run"},
                  {"id", id_},
                  {"planner", job_.planner()},
                  {"model", std::string(p.model->name())},
                  {"seed", job_.setup.seed},
                  {"time_limit_s", job_.setup.time_limit_s},
                  {"paused", job_.start_paused},
                  {"problem", job_.problem_json}});
  std::string status = "failed";
  nlohmann::json done = {{"type", "done"}};
  try {
    PlanRequest req = job_.setup.request(p);
    req.cancel = &cancel_;
    if (job_.setup.info->observable) req.observer = &recorder_;
    if (job_.setup.info->supports_gate) req.gate = &gate_;
    const PlanResult r = plan(*job_.setup.info, *job_.setup.planner, req);
    recorder_.flush();
    nlohmann::json traj;
    if (r.solved) traj = plan_result_json(r, p, job_.setup.seed);
    status = cancel_ ? "cancelled" : "done";
    std::lock_guard lock(mutex_);
    result_ = traj;
    message_ = r.solved ? "" : r.message;
    planning_time_s_ = r.trajectory.planning_time_s;
    done["solved"] = r.solved;
    done["message"] = message_;
    done["planning_time_s"] = planning_time_s_;
    done["trajectory"] = r.solved ? traj : nlohmann::json(nullptr);
    done["stats"] = r.stats;
  } catch (const std::exception& e) {
    recorder_.emit({{"type", "error"}, {"message", std::string("the run failed: ") + e.what()}});
    std::lock_guard lock(mutex_);
    message_ = e.what();
    done["solved"] = false;
    done["message"] = message_;
  }
  done["status"] = status;
  done["windows_skipped"] = recorder_.skipped_windows();
  recorder_.emit(done);
  log_->close();
  std::lock_guard lock(mutex_);
  state_ = status;
  finished_at_ = Clock::now();
}

double Run::finished_seconds_ago() const {
  std::lock_guard lock(mutex_);
  return over_locked() ? std::chrono::duration<double>(Clock::now() - finished_at_).count() : -1.0;
}

void Run::cancel() {
  cancel_ = true;
  gate_.release();
}
void Run::pause() { gate_.pause(); }
void Run::resume() { gate_.resume(); }
void Run::step() {
  recorder_.record_next_windows();  // a stepped window is always shown, whatever the rate
  gate_.step();
}
void Run::join() {
  if (thread_.joinable()) thread_.join();
}

// ---- RunRegistry -----------------------------------------------------------------------

namespace {
std::string new_id() {
  static std::mutex m;
  static std::mt19937_64 rng{std::random_device{}()};
  std::lock_guard lock(m);
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(rng()));
  return b;
}
}  // namespace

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

std::shared_ptr<Run> RunRegistry::create(PlanJob job) {
  if (stopping_) throw ApiError(503, "shutting_down", "the server is shutting down", "", 5);
  std::shared_ptr<Run> run;
  {
    std::lock_guard lock(mutex_);
    std::size_t n = 0;
    for (const auto& [id, r] : runs_) n += r->finished() ? 0 : 1;
    refuse_past(n, config_.max_active_runs);
    run = std::make_shared<Run>(new_id(), std::move(job), config_);
    runs_[run->id()] = run;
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
