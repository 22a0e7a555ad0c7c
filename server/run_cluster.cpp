#include "run_cluster.hpp"

#include <unistd.h>

#include <chrono>
#include <iostream>

#include "api_error.hpp"
#include "io/json_text.hpp"
#include "random_id.hpp"
#include "run_registry.hpp"

namespace bowc::server {

namespace {

std::string run_key(const std::string& id) { return "bowc:run:" + id; }
std::string events_key(const std::string& id) { return "bowc:events:" + id; }
std::string lease_key(const std::string& replica) { return "bowc:lease:" + replica; }
std::string command_key(const std::string& replica) { return "bowc:cmd:" + replica; }
const std::string kActive = "bowc:active";

ApiError unavailable(const RedisUnavailable& e) {
  return ApiError(503, "store_unavailable", std::string("the run store is unavailable (") + e.what() + "); retry shortly", "", 1);
}

bool over(const std::string& state) { return state == "done" || state == "failed" || state == "cancelled"; }

// One field of a stream entry ([id, [field, value, ...]]), or nullptr.
const std::string* entry_field(const RedisReply& entry, const std::string& name) {
  if (entry.elements.size() < 2) return nullptr;
  const auto& fields = entry.elements[1].elements;
  for (std::size_t k = 0; k + 1 < fields.size(); k += 2)
    if (fields[k].str == name) return &fields[k + 1].str;
  return nullptr;
}

// A run another replica owns, as Redis last had it; actions go to the owner.
class RemoteRun final : public RunView {
 public:
  RemoteRun(RunCluster& cluster, std::string id, std::string owner, std::string planner, bool pausable, nlohmann::json status)
      : cluster_(cluster), id_(std::move(id)), owner_(std::move(owner)), planner_(std::move(planner)), pausable_(pausable),
        status_(std::move(status)) {}
  const std::string& id() const override { return id_; }
  std::string state() const override { return status_.value("status", "failed"); }
  bool finished() const override { return over(state()); }
  nlohmann::json status_json() const override { return status_; }
  nlohmann::json tree() const override {
    try {
      return cluster_.command(owner_, id_, "tree").at("workers");
    } catch (const ApiError& e) {
      // A finished run's tree lived on its replica only; its status and history are still here.
      if (e.code != "replica_lost" || !finished()) throw;
      throw ApiError(409, "tree_gone", "run " + id_ + " has " + state() + " and its tree went with replica " + owner_ +
                                           ", which has stopped; its status and its stream are still here");
    }
  }
  std::string planner() const override { return planner_; }
  bool pausable() const override { return pausable_; }
  void cancel() override {
    if (!finished()) act("cancel");
  }
  void pause() override { act("pause"); }
  void resume() override { act("resume"); }
  void step() override { act("step"); }

 private:
  void act(const std::string& action) { status_ = cluster_.command(owner_, id_, action).at("status"); }

  RunCluster& cluster_;
  std::string id_, owner_, planner_;
  bool pausable_;
  nlohmann::json status_;
};

}  // namespace

RunCluster::RunCluster(RedisAddress redis, std::string replica, RunRegistry& registry, double run_ttl_s)
    : address_(redis), replica_(std::move(replica)), registry_(registry), run_ttl_s_(run_ttl_s), pool_(redis, 1.0),
      blocking_pool_(redis, 15.0) {}

RunCluster::~RunCluster() { stop(); }

void RunCluster::start() {
  // The lease first: another replica must never see a run of this one's without it.
  publish_once(false);
  publisher_ = std::thread([this] { publish_loop(); });
  commands_ = std::thread([this] { command_loop(); });
  reaper_ = std::thread([this] { reap_loop(); });
}

void RunCluster::stop() {
  if (stopping_.exchange(true)) return;
  sleep_cv_.notify_all();
  for (std::thread* t : {&publisher_, &commands_, &reaper_})
    if (t->joinable()) t->join();
  // The runs' last states (a shutdown cancels them) go out, and the lease with them.
  if (publish_once(false)) {
    try {
      pool_.command({"DEL", lease_key(replica_)});
    } catch (const RedisUnavailable&) {
    }
  }
  std::vector<Follower> followers;
  {
    std::lock_guard lock(follow_mutex_);
    followers.swap(followers_);
  }
  for (auto& f : followers) f.thread.join();
}

bool RunCluster::sleep_for(int ms) {
  std::unique_lock lock(sleep_mutex_);
  sleep_cv_.wait_for(lock, std::chrono::milliseconds(ms), [&] { return stopping_.load(); });
  return !stopping_;
}

bool RunCluster::reachable() {
  try {
    return pool_.command({"PING"}).str == "PONG";
  } catch (const RedisUnavailable&) {
    return false;
  }
}

// ---- the owner's side -------------------------------------------------------------------

// The HSET of a run's whole record: what any replica needs to answer for it.
std::vector<std::string> RunCluster::record(const Run& run, const nlohmann::json& status, std::size_t events) const {
  return {"HSET",   run_key(run.id()), "owner", replica_, "planner", run.planner(), "pausable", run.pausable() ? "1" : "0",
          "status", dump_json(status),       "events", std::to_string(events)};
}

void RunCluster::announce(const Run& run) {
  nlohmann::json status = run.status_json();
  try {
    const auto replies = pool_.pipeline({record(run, status, 0),
                                         {"EXPIRE", run_key(run.id()), std::to_string(static_cast<long>(run_ttl_s_) + 60)},
                                         {"SADD", kActive, run.id()}});
    for (const auto& r : replies)
      if (r.error()) throw RedisUnavailable("Redis refused the run's record: " + r.str);
  } catch (const RedisUnavailable& e) {
    throw unavailable(e);
  }
}

void RunCluster::publish_loop() {
  bool reachable = true;
  while (sleep_for(kPublishMs)) {
    const bool ok = publish_once(!reachable);
    if (ok != reachable)
      std::cerr << dump_json({{"event", ok ? "run_store_back" : "run_store_lost"}, {"redis", address_.text()}}) << std::endl;
    reachable = ok;
  }
}

// Idempotent but for the history, which goes out from each run's cursor; after an outage
// (`republish`) every run's history is written again from the start, since Redis may have
// come back empty, and readers skip by index what they already have.
bool RunCluster::publish_once(bool republish) {
  const std::vector<std::shared_ptr<Run>> runs = registry_.all();
  std::lock_guard lock(publish_mutex_);
  std::map<std::string, Published> next;
  for (const auto& run : runs) {
    auto it = published_.find(run->id());
    next[run->id()] = it == published_.end() || republish ? Published{} : it->second;
  }
  published_.swap(next);

  const std::string ttl = std::to_string(static_cast<long>(run_ttl_s_));
  const std::string alive_ttl = std::to_string(static_cast<long>(run_ttl_s_) + 60);
  std::vector<std::vector<std::string>> cmds;
  cmds.push_back({"SET", lease_key(replica_), std::to_string(getpid()), "PX", std::to_string(kLeaseMs)});
  struct Pending {
    std::shared_ptr<Run> run;
    std::size_t cursor;
    bool complete;
    std::size_t reaped_reply;  // index of its EXISTS bowc:reaped:ID reply
  };
  std::vector<Pending> pending;
  for (const auto& run : runs) {
    Published& p = published_[run->id()];
    if (p.complete) continue;
    const std::string id = run->id();
    if (p.cursor == 0) cmds.push_back({"DEL", events_key(id)});
    std::vector<std::string> events;
    // History first, then status: a done event read here was stored after the result, so
    // the status read next is final (Run::finish).
    const bool complete = run->log()->read(p.cursor, 20000, 4 << 20, events);
    nlohmann::json status = run->status_json();
    const std::size_t cursor = p.cursor + events.size();
    cmds.push_back(record(*run, status, cursor));
    if (!events.empty()) {
      std::string joined;
      for (const auto& e : events) {
        if (!joined.empty()) joined += '\n';
        joined += e;  // dumped JSON holds no raw newline
      }
      cmds.push_back({"XADD", events_key(id), "*", "i", std::to_string(p.cursor), "m", std::move(joined)});
    }
    if (complete) {
      cmds.push_back({"XADD", events_key(id), "*", "end", std::to_string(cursor)});
      cmds.push_back({"SREM", kActive, id});
      cmds.push_back({"EXPIRE", run_key(id), ttl});
      cmds.push_back({"EXPIRE", events_key(id), ttl});
    } else {
      cmds.push_back({"SADD", kActive, id});
      cmds.push_back({"EXPIRE", run_key(id), alive_ttl});
      cmds.push_back({"EXPIRE", events_key(id), alive_ttl});
    }
    cmds.push_back({"EXISTS", "bowc:reaped:" + id});
    pending.push_back({run, cursor, complete, cmds.size() - 1});
  }
  std::vector<RedisReply> replies;
  try {
    replies = pool_.pipeline(cmds);
  } catch (const RedisUnavailable&) {
    return false;
  }
  for (const Pending& p : pending) {
    Published& state = published_[p.run->id()];
    state.cursor = p.cursor;
    state.complete = p.complete;
    // Failed by another replica while this one was cut off from Redis: what it still plans
    // nobody will see, so stop it.
    if (replies[p.reaped_reply].integer == 1) {
      p.run->cancel();
      state.complete = true;
    }
  }
  return true;
}

void RunCluster::command_loop() {
  RedisConnection redis(address_, 3.0);
  while (!stopping_) {
    RedisReply r;
    try {
      r = redis.command({"BLPOP", command_key(replica_), "1"});
    } catch (const RedisUnavailable&) {
      sleep_for(250);
      continue;
    }
    if (r.type != RedisReply::Type::Array || r.elements.size() != 2) continue;
    const nlohmann::json request = nlohmann::json::parse(r.elements[1].str, nullptr, false);
    if (!request.is_object()) continue;
    try {
      answer(request, redis);
    } catch (const RedisUnavailable&) {
      // the asker times out and says so
    } catch (const std::exception& e) {
      std::cerr << dump_json({{"event", "cluster_command_failed"}, {"what", e.what()}}) << std::endl;
    }
  }
}

void RunCluster::answer(const nlohmann::json& request, RedisConnection& redis) {
  const std::string id = request.value("id", "");
  const std::string action = request.value("action", "");
  const std::string reply = request.value("reply", "");
  std::shared_ptr<Run> run = registry_.find(id);  // counts as touching it
  if (action == "touch") return;  // asked of a paused run elsewhere: no answer wanted
  if (reply.rfind("bowc:reply:", 0) != 0) return;
  nlohmann::json answer;
  if (!run) {
    answer = ApiError(404, "unknown_run", "there is no run '" + id + "' on replica " + replica_ + " (it may have expired)", "id").body();
  } else if (action == "tree") {
    try {
      answer = {{"workers", run->tree()}};
    } catch (const ApiError& e) {
      answer = e.body();
      answer["status"] = e.status;
    }
  } else {
    std::lock_guard lock(publish_mutex_);
    if (action == "cancel") run->cancel();
    else if (action == "pause") run->pause();
    else if (action == "resume") run->resume();
    else if (action == "step") run->step();
    const nlohmann::json status = run->status_json();
    redis.command({"HSET", run_key(id), "status", dump_json(status)});
    answer = {{"status", status}};
  }
  redis.pipeline({{"RPUSH", reply, dump_json(answer)}, {"PEXPIRE", reply, "10000"}});
}

// ---- any replica's side -------------------------------------------------------------------

std::shared_ptr<RunView> RunCluster::find(const std::string& id) {
  RedisReply r;
  try {
    r = pool_.command({"HMGET", run_key(id), "owner", "planner", "pausable", "status"});
  } catch (const RedisUnavailable& e) {
    throw unavailable(e);
  }
  if (r.elements.size() != 4 || r.elements[0].nil() || r.elements[3].nil()) return nullptr;
  nlohmann::json status = nlohmann::json::parse(r.elements[3].str, nullptr, false);
  if (!status.is_object()) return nullptr;
  if (status.value("status", "") == "paused") touch(r.elements[0].str, id);
  return std::make_shared<RemoteRun>(*this, id, r.elements[0].str, r.elements[1].str, r.elements[2].str == "1",
                                     std::move(status));
}

nlohmann::json RunCluster::command(const std::string& owner, const std::string& id, const std::string& action) {
  const std::string reply = "bowc:reply:" + random_id();
  const int wait_s = action == "tree" ? 12 : 5;  // a planner process sends its tree within 10 s
  RedisReply answer;
  try {
    const auto sent = pool_.pipeline({{"EXISTS", lease_key(owner)},
                                      {"RPUSH", command_key(owner), dump_json({{"id", id}, {"action", action}, {"reply", reply}})},
                                      {"PEXPIRE", command_key(owner), "30000"}});
    if (sent[0].integer == 0)
      throw ApiError(503, "replica_lost",
                     "replica " + owner + ", which runs run " + id + ", has stopped answering; the run is marked failed within " +
                         std::to_string((kLeaseMs + kReapEveryMs) / 1000 + 1) + " s",
                     "", 3);
    answer = blocking_pool_.command({"BLPOP", reply, std::to_string(wait_s)});
  } catch (const RedisUnavailable& e) {
    throw unavailable(e);
  }
  if (answer.type != RedisReply::Type::Array || answer.elements.size() != 2)
    throw ApiError(503, "replica_busy", "replica " + owner + ", which runs run " + id + ", did not answer within " + std::to_string(wait_s) + " s; retry shortly", "", 2);
  nlohmann::json j = nlohmann::json::parse(answer.elements[1].str, nullptr, false);
  if (j.contains("error")) {
    const auto& e = j["error"];
    throw ApiError(j.value("status", 404), e.value("code", "unknown_run"), e.value("message", "the owner refused"), "", 2);
  }
  return j;
}

// A paused run nobody touches for --run-ttl is cancelled by its owner; a look at it from
// another replica counts, as it does on the owner. At most once a second for each run, so
// that a class polling one paused run sends one.
void RunCluster::touch(const std::string& owner, const std::string& id) {
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard lock(touch_mutex_);
    auto [it, fresh] = touched_.try_emplace(id, now);
    if (!fresh && now - it->second < std::chrono::seconds(1)) return;
    it->second = now;
    if (touched_.size() > 4096) std::erase_if(touched_, [&](const auto& t) { return now - t.second > std::chrono::seconds(10); });
  }
  try {
    pool_.pipeline({{"RPUSH", command_key(owner), dump_json({{"id", id}, {"action", "touch"}})}, {"PEXPIRE", command_key(owner), "30000"}});
  } catch (const RedisUnavailable&) {
  }
}

std::shared_ptr<EventLog> RunCluster::follow(const std::string& id) {
  {
    std::lock_guard lock(follow_mutex_);
    std::erase_if(followers_, [](Follower& f) {
      if (!*f.done) return false;
      f.thread.join();
      return true;
    });
  }
  std::string owner;
  try {
    const RedisReply r = pool_.command({"HGET", run_key(id), "owner"});
    if (r.nil()) return nullptr;
    owner = r.str;
  } catch (const RedisUnavailable&) {
    return nullptr;
  }
  touch(owner, id);  // watching a paused run counts as touching it, as on its owner
  std::lock_guard lock(follow_mutex_);
  if (auto it = followed_.find(id); it != followed_.end())
    if (auto log = it->second.lock()) return log;
  auto log = std::make_shared<EventLog>();
  followed_[id] = log;
  auto done = std::make_shared<std::atomic<bool>>(false);
  followers_.push_back({std::thread([this, id, log, done]() mutable {
                          follow_loop(id, std::move(log));
                          *done = true;
                        }),
                        done});
  return log;
}

// Whether no reader on this replica holds `log` any more; if so, it is forgotten, so that
// the next reader starts a new copy rather than one about to stop.
bool RunCluster::unwatched(const std::string& id, const std::shared_ptr<EventLog>& log) {
  std::lock_guard lock(follow_mutex_);
  if (log.use_count() > 1) return false;
  followed_.erase(id);
  return true;
}

void RunCluster::follow_loop(const std::string& id, std::shared_ptr<EventLog> log) {
  RedisConnection redis(address_, 3.0);
  std::string last = "0-0";
  std::size_t have = 0;
  auto end_with = [&](const std::string& message) {
    if (!message.empty()) log->append(dump_json({{"type", "error"}, {"message", message}}));
    log->close();
    std::lock_guard lock(follow_mutex_);
    if (auto it = followed_.find(id); it != followed_.end() && it->second.lock() == log) followed_.erase(it);
  };
  auto lost_since = std::chrono::steady_clock::now();
  bool lost = false;
  while (!stopping_) {
    RedisReply r;
    try {
      r = redis.command({"XREAD", "COUNT", "100", "BLOCK", "1000", "STREAMS", events_key(id), last});
      lost = false;
    } catch (const RedisUnavailable&) {
      if (!lost) lost_since = std::chrono::steady_clock::now();
      lost = true;
      if (std::chrono::steady_clock::now() - lost_since > std::chrono::seconds(10))
        return end_with("the run store (Redis) has been unreachable for 10 s; reconnect to replay the run");
      sleep_for(250);
      continue;
    }
    if (r.nil()) {
      // Nobody on this replica reads it any more: stop; a later reader starts a new copy.
      if (unwatched(id, log)) return end_with("");
      try {
        if (redis.command({"EXISTS", run_key(id)}).integer == 0) return end_with("the run expired before its history was complete");
      } catch (const RedisUnavailable&) {
      }
      continue;
    }
    if (r.elements.empty() || r.elements[0].elements.size() < 2) continue;
    for (const RedisReply& entry : r.elements[0].elements[1].elements) {
      if (entry.elements.empty()) continue;
      last = entry.elements[0].str;
      if (entry_field(entry, "end")) return end_with("");
      const std::string* first = entry_field(entry, "i");
      const std::string* messages = entry_field(entry, "m");
      if (!first || !messages) continue;
      std::size_t index = std::stoull(*first);
      if (index > have) return end_with("part of the run's history was lost from the run store; reconnect to replay it");
      std::size_t start = 0;
      while (start <= messages->size()) {
        std::size_t stop = messages->find('\n', start);
        if (stop == std::string::npos) stop = messages->size();
        if (index++ >= have) {
          log->append(messages->substr(start, stop - start));
          ++have;
        }
        start = stop + 1;
      }
    }
  }
  end_with("the server is shutting down");
}

// ---- failing the runs of replicas that are gone ---------------------------------------------

void RunCluster::reap_loop() {
  while (sleep_for(kReapEveryMs)) {
    try {
      reap_once();
    } catch (const RedisUnavailable&) {
    } catch (const std::exception& e) {
      std::cerr << dump_json({{"event", "cluster_reap_failed"}, {"what", e.what()}}) << std::endl;
    }
  }
}

void RunCluster::reap_once() {
  const RedisReply active = pool_.command({"SMEMBERS", kActive});
  for (const RedisReply& member : active.elements) {
    const std::string& id = member.str;
    const auto rec = pool_.command({"HMGET", run_key(id), "owner", "status", "events"});
    if (rec.elements.size() != 3 || rec.elements[0].nil()) {
      pool_.command({"SREM", kActive, id});  // its record expired
      continue;
    }
    const std::string& owner = rec.elements[0].str;
    if (owner == replica_ || pool_.command({"EXISTS", lease_key(owner)}).integer == 1) continue;
    // One replica fails it, whichever claims it first.
    // The mark outlives the run's record, so that an owner back from a long silence learns of it.
    const std::string mark_ms = std::to_string(static_cast<long>(run_ttl_s_ + 60) * 1000);
    if (pool_.command({"SET", "bowc:reaped:" + id, replica_, "NX", "PX", mark_ms}).nil()) continue;
    nlohmann::json status = nlohmann::json::parse(rec.elements[1].str, nullptr, false);
    if (!status.is_object()) status = {{"id", id}};
    const std::string was = status.value("status", "running");
    const std::string message = "replica " + owner + ", which ran this run, stopped while it was " + was;
    status["status"] = "failed";
    status["message"] = message;
    status["solved"] = false;
    status["trajectory"] = nullptr;
    const std::string n = rec.elements[2].nil() ? "0" : rec.elements[2].str;
    const std::string history = dump_json({{"type", "error"}, {"message", "the run failed: " + message}}) + "\n" +
                                dump_json({{"type", "done"}, {"status", "failed"}, {"solved", false}, {"message", message},
                                           {"trajectory", nullptr}});
    const std::string ttl = std::to_string(static_cast<long>(run_ttl_s_));
    pool_.pipeline({{"HSET", run_key(id), "status", dump_json(status), "events", std::to_string(std::stoull(n) + 2)},
                    {"XADD", events_key(id), "*", "i", n, "m", history},
                    {"XADD", events_key(id), "*", "end", std::to_string(std::stoull(n) + 2)},
                    {"SREM", kActive, id},
                    {"EXPIRE", run_key(id), ttl},
                    {"EXPIRE", events_key(id), ttl}});
    std::cerr << dump_json({{"event", "run_of_lost_replica_failed"}, {"run", id}, {"replica", owner}}) << std::endl;
  }
}

}  // namespace bowc::server
