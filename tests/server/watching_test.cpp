// Watching a run, in process: the run's recorder with the studio's stream settings. A watched
// deterministic run returns the unwatched one's trajectory bit for bit and streams the same
// messages every time; windows past the stream's rate are counted, not built; and a reader
// that stalls never holds up the planner.
#include <gtest/gtest.h>

#include <condition_variable>
#include <future>

#include "io/problem.hpp"
#include "planners/plan_setup.hpp"
#include "planners/planner_catalog.hpp"
#include "run_recorder.hpp"
#include "support/server_process.hpp"
#include "support/test_paths.hpp"

namespace bowc {
namespace {

using server::EventLog;
using server::RunRecorder;
using server::StreamOptions;

Problem load(const std::string& file, const std::string& model) {
  ProblemOptions o;
  o.model = model;
  return std::move(load_problems(test::maps_dir() / file, o).problems.at(0));
}

struct Watched {
  PlanResult result;
  std::vector<nlohmann::json> messages;  // without their "t"
  long skipped = 0;
};

PlanOverrides with_seed(std::uint64_t seed, bool deterministic) {
  PlanOverrides o;
  o.seed = seed;
  o.params["deterministic"] = param_flag(deterministic);
  return o;
}

PlanResult unwatched(const Problem& p, std::uint64_t seed, bool deterministic) { return plan_problem(p, with_seed(seed, deterministic)); }

// The messages of a log, without their "t".
std::vector<nlohmann::json> messages_of(const EventLog& log) {
  std::vector<nlohmann::json> out;
  std::vector<std::string> text;
  log.read(0, 1u << 30, std::size_t{1} << 40, text);
  for (const auto& m : text) {
    nlohmann::json j = nlohmann::json::parse(m);
    j.erase("t");
    out.push_back(std::move(j));
  }
  return out;
}

Watched watched(const Problem& p, std::uint64_t seed, bool deterministic, StreamOptions stream = {}) {
  const PlanSetup setup = prepare_plan(p, with_seed(seed, deterministic));
  stream.by_count = deterministic;  // as the server sets it
  EventLog log;
  Watched w;
  {
    RunRecorder recorder(log, stream, p.model->position_dim(), 256u << 20);
    PlanRequest req = setup.request(p);
    req.observer = &recorder;
    w.result = plan(*setup.info, *setup.planner, req);
    recorder.flush();
    w.skipped = recorder.skipped_windows();
  }
  w.messages = messages_of(log);
  return w;
}

std::vector<std::vector<double>> controls_of(const PlanResult& r) {
  std::vector<std::vector<double>> out;
  for (const auto& c : r.trajectory.controls) out.emplace_back(c.data(), c.data() + c.size());
  return out;
}

TEST(Watching, AWatchedDeterministicRunReturnsTheUnwatchedTrajectoryBitForBit) {
  for (const auto& [file, model] : std::vector<std::pair<std::string, std::string>>{
           {"bugtrap.problem.json", "unicycle"}, {"bugtrap.problem.json", "bicycle"}, {"quad-1.problem.json", "quadrotor"}}) {
    const Problem p = load(file, model);
    const PlanResult a = unwatched(p, 3, true);
    const Watched b = watched(p, 3, true);
    ASSERT_TRUE(a.solved) << file << " " << model;
    ASSERT_TRUE(b.result.solved) << file << " " << model;
    EXPECT_EQ(controls_of(a), controls_of(b.result)) << file << " " << model;
    EXPECT_FALSE(b.messages.empty());
  }
}

TEST(Watching, ADeterministicRunStreamsTheSameMessagesEveryTime) {
  const Problem p = load("bugtrap.problem.json", "unicycle");
  const Watched a = watched(p, 5, true), b = watched(p, 5, true);
  ASSERT_EQ(a.messages.size(), b.messages.size());
  for (std::size_t i = 0; i < a.messages.size(); ++i) ASSERT_EQ(a.messages[i], b.messages[i]) << "message " << i;
  int windows = 0;
  for (const auto& m : a.messages) windows += m["type"] == "window";
  EXPECT_GT(windows, 0);
}

TEST(Watching, WindowsPastTheStreamsRateAreCountedNotSent) {
  const nlohmann::json j = test::walled_off_problem(1.0);
  WorldCache cache;
  const Problem p = parse_problem(j, ".", ProblemOptions{}, cache);
  StreamOptions stream;
  stream.windows_per_s = 10;
  const Watched w = watched(p, 1, false, stream);
  ASSERT_FALSE(w.result.solved);
  long sent = 0, counted = 0;
  for (const auto& m : w.messages)
    if (m["type"] == "window") {
      ++sent;
      counted += 1 + m["skipped"].get<long>();
      EXPECT_TRUE(m.contains("grid"));  // the GP maps of the windows that are sent
    }
  long planned = 0;
  for (const auto& ws : w.result.stats["workers"]) planned += ws["windows"].get<long>();
  // 10 a second over the workers, each worker's first at once; a few of slack for the clock.
  EXPECT_LE(sent, 10 + 2 + 4);
  EXPECT_GT(planned, 20 * sent) << "the run was too slow to need sampling";
  EXPECT_EQ(sent + w.skipped, planned);  // every window is either sent or counted
  EXPECT_LE(counted, planned);
}

// A reader that stops reading: every append waits until the test lets it through, as a
// serialiser stuck behind a slow client would.
class StalledSink final : public server::MessageSink {
 public:
  void append(std::string message) override {
    std::unique_lock lock(mutex_);
    ++waiting_;
    changed_.notify_all();
    changed_.wait(lock, [&] { return !stalled_; });
    --waiting_;
    log_.append(std::move(message));
  }
  std::size_t bytes() const override { return log_.bytes(); }
  void release() {
    std::lock_guard lock(mutex_);
    stalled_ = false;
    changed_.notify_all();
  }
  int waiting() {
    std::lock_guard lock(mutex_);
    return waiting_;
  }
  const EventLog& log() const { return log_; }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool stalled_ = true;
  int waiting_ = 0;
  EventLog log_;
};

// The run is planned on another thread while the sink holds the serialiser: the planner must
// finish with nothing delivered, and once released the stream is the one a reader that never
// stalled gets.
TEST(Watching, AStalledReaderNeverHoldsUpThePlanner) {
  const Problem p = load("bugtrap.problem.json", "unicycle");
  const Watched free = watched(p, 5, true);
  const PlanSetup setup = prepare_plan(p, with_seed(5, true));
  StreamOptions stream;
  stream.by_count = true;
  StalledSink sink;
  {
    RunRecorder recorder(sink, stream, p.model->position_dim(), 256u << 20);
    PlanRequest req = setup.request(p);
    req.observer = &recorder;
    auto planning = std::async(std::launch::async, [&] { return plan(*setup.info, *setup.planner, req); });
    // Generous: the run takes well under a second; a worker waiting on the sink never ends.
    const bool finished = planning.wait_for(std::chrono::seconds(120)) == std::future_status::ready;
    const std::size_t delivered = sink.log().size();
    const int stuck = sink.waiting();
    sink.release();
    ASSERT_TRUE(finished) << "the planner waited for a stalled reader";
    EXPECT_EQ(delivered, 0u);
    EXPECT_LE(stuck, 1);  // the serialiser, on its first message
    const PlanResult r = planning.get();
    ASSERT_TRUE(r.solved);
    EXPECT_EQ(controls_of(r), controls_of(free.result));
    recorder.flush();
  }
  const auto messages = messages_of(sink.log());
  ASSERT_EQ(messages.size(), free.messages.size());
  for (std::size_t i = 0; i < messages.size(); ++i) ASSERT_EQ(messages[i], free.messages[i]) << "message " << i;
}

}  // namespace
}  // namespace bowc
