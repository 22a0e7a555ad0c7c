#pragma once
// Replicas behind a load balancer (--redis HOST:PORT): any replica answers for any run.
// A run still plans on the replica that created it (its owner); the owner publishes the run
// to Redis and every other replica reads it there:
//   bowc:run:ID     hash: owner, planner, pausable, status (the GET /api/runs/ID JSON), events
//   bowc:events:ID  stream: the run's history, in batches {i: first index, m: messages
//                   joined by newlines}, then {end: count} once it is complete
//   bowc:active     set: the ids of unfinished runs
//   bowc:lease:R    replica R is alive (it expires kLeaseMs after R last renewed it)
//   bowc:cmd:R      list: pause, resume, step, cancel and tree requests for R's runs,
//                   each answered on the list its `reply` names; touch (a look at a paused
//                   run from elsewhere, which keeps it from being cancelled as forgotten)
// A replica that stops renewing its lease (killed, or cut off from Redis) has its unfinished
// runs failed by whichever replica notices first. Finished runs' keys expire --run-ttl after
// they finish. Without --redis none of this exists and the server is exactly one process.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "event_log.hpp"
#include "redis_client.hpp"
#include "run_view.hpp"

namespace bowc::server {

class Run;
class RunRegistry;

class RunCluster {
 public:
  static constexpr int kLeaseMs = 3000;      // a replica silent this long is taken for gone
  static constexpr int kPublishMs = 100;     // how often a replica publishes its runs (and renews its lease)
  static constexpr int kReapEveryMs = 1000;  // how often each replica looks for runs of gone replicas

  RunCluster(RedisAddress redis, std::string replica, RunRegistry& registry, double run_ttl_s);
  ~RunCluster();
  void start();
  void stop();
  const std::string& replica() const { return replica_; }
  bool reachable();  // Redis answers PING (for /api/health)

  // Before a run created here starts: its record, so that every replica finds it at once.
  // Throws ApiError 503 (Retry-After) when Redis cannot be reached; the run is then not made.
  void announce(const Run& run);
  // A run another replica owns, or nullptr when Redis has none by that id. Throws ApiError 503.
  std::shared_ptr<RunView> find(const std::string& id);
  // The history of a run another replica owns, filled as it reaches Redis; nullptr when
  // there is no such run. Readers on this replica share one copy.
  std::shared_ptr<EventLog> follow(const std::string& id);
  // Asks the owner to act on its run and waits for its answer: {"status": ...} (or
  // {"workers": ...} for "tree"). Throws ApiError: 503 when the owner does not answer.
  nlohmann::json command(const std::string& owner, const std::string& id, const std::string& action);

 private:
  struct Published {
    std::size_t cursor = 0;  // history messages in Redis
    bool complete = false;   // everything, the end marker included, is there
  };
  std::vector<std::string> record(const Run& run, const nlohmann::json& status, std::size_t events) const;
  void publish_loop();
  bool publish_once(bool republish);  // false when Redis could not be reached
  void command_loop();
  void answer(const nlohmann::json& request, RedisConnection& redis);
  void reap_loop();
  void reap_once();
  void touch(const std::string& owner, const std::string& id);
  void follow_loop(const std::string& id, std::shared_ptr<EventLog> log);
  bool unwatched(const std::string& id, const std::shared_ptr<EventLog>& log);
  bool sleep_for(int ms);  // false once stopping

  RedisAddress address_;
  std::string replica_;
  RunRegistry& registry_;
  double run_ttl_s_;
  RedisPool pool_;           // short commands from the HTTP threads
  RedisPool blocking_pool_;  // waits on a reply list
  std::mutex publish_mutex_;  // a command's status and the publisher's are written in order
  std::map<std::string, Published> published_;  // under publish_mutex_
  std::mutex touch_mutex_;
  std::map<std::string, std::chrono::steady_clock::time_point> touched_;  // when each run was last touched from here
  std::mutex follow_mutex_;
  std::map<std::string, std::weak_ptr<EventLog>> followed_;
  struct Follower {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };
  std::vector<Follower> followers_;  // under follow_mutex_; finished ones are joined by the next follow()
  std::atomic<bool> stopping_{false};
  std::mutex sleep_mutex_;
  std::condition_variable sleep_cv_;
  std::thread publisher_, commands_, reaper_;
};

}  // namespace bowc::server
