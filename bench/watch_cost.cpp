// bowc_watch_cost: what watching a run costs the planner. Each (problem, model) pair of the
// given problem sets is planned over seeds twice, interleaved: unwatched (no observer, as
// the CLI and POST /api/plan plan) and watched (the server's RunRecorder with the stream
// settings the studio sends, and one client thread reading the history as it grows, as the
// stream server's thread does for a browser, at the same priority). Prints, per pair, the
// median planning time of each, their ratio, and the stream's bytes per second of planning;
// then the geometric mean, the worst ratio and how many pairs are over 1.1.
//
// --deterministic plans with params.deterministic (the same work watched or not, so the ratio
// is the observer's cost alone); --volume S then watches a run that cannot succeed for S
// seconds and reports the stream's size, what a browser receives for a run of that length.
// --control plans both arms unwatched: the ratios it prints are the noise floor of the
// comparison (free-running runs race, so their planning times vary from run to run).
//
// Usage: bowc_watch_cost [--seeds N (10)] [--grid-size G (12)] [--deterministic] [--control] [--volume S] SET.json...
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "io/problem.hpp"
#include "planners/planner_catalog.hpp"
#include "planners/plan_setup.hpp"
#include "run_recorder.hpp"
#include "median.hpp"
#include "support/server_process.hpp"
#include "thread_priority.hpp"

namespace {

using bowc::server::EventLog;
using bowc::server::RunRecorder;
using bowc::server::StreamOptions;

using bowc::bench::median;

struct Outcome {
  double time_s;
  bool solved;
  std::size_t bytes;
  std::map<std::string, std::pair<int, std::size_t>> by_type;  // messages and bytes per "type"
};

Outcome run_once(const bowc::Problem& p, std::uint64_t seed, bool watched, const StreamOptions& stream,
                 bool deterministic) {
  bowc::PlanOverrides o;
  o.seed = seed;
  if (deterministic) o.params["deterministic"] = bowc::param_flag(true);
  const bowc::PlanSetup setup = bowc::prepare_plan(p, o);
  bowc::PlanRequest req = setup.request(p);
  EventLog log;
  std::atomic<bool> done{false};
  std::size_t read_bytes = 0;
  std::map<std::string, std::pair<int, std::size_t>> by_type;
  std::thread reader;
  std::unique_ptr<RunRecorder> recorder;
  if (watched && setup.info->observable) {
    recorder = std::make_unique<RunRecorder>(log, stream, p.model->position_dim(), 256u << 20);
    req.observer = recorder.get();
    // One client, reading what is there every few milliseconds, as the stream server does.
    reader = std::thread([&] {
      bowc::server::lower_this_thread();  // as the stream server's thread runs
      std::size_t cursor = 0;
      std::vector<std::string> batch;
      for (bool closed = false; !closed;) {
        batch.clear();
        closed = log.read(cursor, 256, 1u << 20, batch) && done;
        cursor += batch.size();
        for (const auto& m : batch) {
          read_bytes += m.size();
          // A browser parses in its own process; here only the type is read, cheaply.
          const auto at = m.find("\"type\":\"");
          const auto end = at == std::string::npos ? at : m.find('"', at + 8);
          auto& [count, bytes] = by_type[end == std::string::npos ? "?" : m.substr(at + 8, end - at - 8)];
          ++count;
          bytes += m.size();
        }
        if (batch.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
  }
  const bowc::PlanResult r = bowc::plan(*setup.info, *setup.planner, req);
  if (recorder) {
    recorder->flush();
    log.close();
    done = true;
    reader.join();
  }
  return {r.trajectory.planning_time_s, r.solved, read_bytes, by_type};
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  bool deterministic = false, control = false;
  double volume_s = 0.0;
  StreamOptions stream;  // the studio sends none: the server's defaults
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc) seeds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--deterministic")) deterministic = true;
    else if (!std::strcmp(argv[i], "--control")) control = true;
    else if (!std::strcmp(argv[i], "--volume") && i + 1 < argc) volume_s = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--grid-size") && i + 1 < argc) stream.grid_size = std::atoi(argv[++i]);
    else sets.push_back(argv[i]);
  }
  if (sets.empty() || seeds < 1) {
    std::fprintf(stderr, "usage: bowc_watch_cost [--seeds N] [--grid-size G] [--deterministic] [--control] [--volume S] SET.json...\n");
    return 2;
  }
  std::printf("| problem | model | unwatched median (ms) | watched median (ms) | ratio | solved (unwatched / watched) | stream (KB per s of planning) |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|\n");
  double log_sum = 0.0, worst = 0.0;
  int pairs = 0, over = 0;
  for (const auto& set : sets) {
    bowc::ProblemOptions po;
    po.every_fitting_model = true;
    const bowc::LoadedProblems loaded = bowc::load_problems(set, po);
    for (const bowc::Problem& p : loaded.problems) {
      std::vector<double> plain, watched;
      int solved_plain = 0, solved_watched = 0;
      double bytes = 0.0, watched_time = 0.0;
      for (int s = 1; s <= seeds; ++s) {
        // Interleaved, in alternating order, so that load changes and warm caches hit both alike.
        Outcome a, b;
        if (s % 2) {
          a = run_once(p, static_cast<std::uint64_t>(s), false, stream, deterministic);
          b = run_once(p, static_cast<std::uint64_t>(s), !control, stream, deterministic);
        } else {
          b = run_once(p, static_cast<std::uint64_t>(s), !control, stream, deterministic);
          a = run_once(p, static_cast<std::uint64_t>(s), false, stream, deterministic);
        }
        plain.push_back(a.time_s);
        watched.push_back(b.time_s);
        solved_plain += a.solved;
        solved_watched += b.solved;
        bytes += static_cast<double>(b.bytes);
        watched_time += b.time_s;
      }
      const double mp = median(plain), mw = median(watched), ratio = mw / mp;
      log_sum += std::log(ratio);
      worst = std::max(worst, ratio);
      over += ratio > 1.10;
      ++pairs;
      std::printf("| %s | %s | %.1f | %.1f | %.2f | %d / %d | %.0f |\n", p.name.c_str(), std::string(p.model->name()).c_str(),
                  mp * 1e3, mw * 1e3, ratio, solved_plain, solved_watched, bytes / 1024.0 / std::max(1e-9, watched_time));
      std::fflush(stdout);
    }
  }
  std::printf("\n%d pairs, %d seeds each%s%s: geometric mean watched/unwatched %.3f, worst %.2f, %d over 1.10\n", pairs, seeds,
              deterministic ? ", deterministic" : "", control ? ", control (both arms unwatched)" : "",
              std::exp(log_sum / std::max(1, pairs)), worst, over);
  if (volume_s > 0.0) {
    const nlohmann::json j = bowc::test::walled_off_problem(volume_s);
    bowc::WorldCache cache;
    const bowc::Problem p = bowc::parse_problem(j, ".", bowc::ProblemOptions{}, cache);
    const Outcome o = run_once(p, 1, true, stream, false);
    std::printf("a watched %.0f s run that cannot succeed: %.2f MB streamed (%.0f KB/s)\n", volume_s,
                static_cast<double>(o.bytes) / 1e6, static_cast<double>(o.bytes) / 1024.0 / volume_s);
    for (const auto& [type, cb] : o.by_type)
      std::printf("  %-10s %6d messages, %8.1f KB, %6.1f KB each\n", type.c_str(), cb.first, cb.second / 1024.0,
                  cb.second / 1024.0 / cb.first);
  }
  return 0;
}
