// Deterministic plans, bit for bit: every maps/ and paper problem with every model that fits,
// BOWConnect and BOW, seed 1, `deterministic: true`, planned here and compared with digests
// of the controls stored in plan_digests.json. A change meant to keep behaviour (a
// refactoring) must leave every digest as it is; a change meant to alter plans regenerates the
// file and says so in its commit:
//   BOWC_WRITE_PLAN_DIGESTS=1 build/tests/bowc_tests --gtest_filter='PlanDigestWrite*'
// (The paper's problems are skipped when ../shared/paper-maps is absent. Pairs no planner can
// solve are stored as "unsolved" and checked with a short time limit.)
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>

#include <gtest/gtest.h>

#include "benchmark/bench_job.hpp"
#include "benchmark/bench_run.hpp"
#include "io/json_text.hpp"
#include "io/problem.hpp"
#include "support/plan_support.hpp"
#include "support/test_paths.hpp"

namespace bowc {
namespace {

namespace fs = std::filesystem;

fs::path digest_file() { return fs::path(BOWC_SOURCE_DIR) / "tests" / "search" / "plan_digests.json"; }
fs::path paper_problems() { return fs::path(BOWC_SOURCE_DIR) / ".." / "shared" / "paper-maps" / "problems.json"; }

// FNV-1a over the bytes of every control component, in order.
std::string controls_digest(const std::vector<Control>& controls) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<const unsigned char*>(p)[i]) * 1099511628211ull;
  };
  for (const auto& u : controls)
    for (int i = 0; i < u.size(); ++i) {
      const double x = u[i];
      mix(&x, sizeof x);
    }
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

const nlohmann::json& stored() {
  static const nlohmann::json j = fs::exists(digest_file()) ? read_json_file(digest_file()) : nlohmann::json::object();
  return j;
}

std::vector<std::string> stored_ids() {
  std::vector<std::string> ids;
  for (const auto& [id, entry] : stored().items()) ids.push_back(id);
  return ids;
}

// Plans one job as the digests are made: the job's own problem and parameters, a generous
// time limit (a deterministic plan depends on the clock only through its limit), or a short
// one where the stored answer is that no plan exists.
std::string plan_digest(const BenchJob& job, double time_limit_s, std::size_t& controls) {
  const Problem p = load_job_problem(job);
  const PlanResult r = test::plan_with(p, job.planner, job.seed, time_limit_s, job.params);
  controls = r.trajectory.controls.size();
  return r.solved ? controls_digest(r.trajectory.controls) : "unsolved";
}

class PlanDigest : public ::testing::TestWithParam<std::string> {};

TEST_P(PlanDigest, DeterministicControlsAreUnchanged) {
  const nlohmann::json& want = stored()[GetParam()];
  nlohmann::json j = want["job"];
  const fs::path file = fs::path(BOWC_SOURCE_DIR) / j["problem_file"].get<std::string>();
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent";
  j["problem_file"] = file.string();
  const BenchJob job = bench_job_from_json(j);
  std::size_t controls = 0;
#if defined(__clang__)
  // The digests are of the reference build's floating point (GCC 12, scripts/build), and
  // clang's differs in the last bits (Eigen's code paths among others). Its builds (the
  // sanitizer stage) plan the same problems and check what does not depend on those bits.
  if (want["digest"] == "unsolved") GTEST_SKIP() << "no plan exists; only the reference build checks that";
  EXPECT_NE(plan_digest(job, 120.0, controls), "unsolved") << job.id;
#else
  const std::string digest = plan_digest(job, want["digest"] == "unsolved" ? 2.0 : 120.0, controls);
  EXPECT_EQ(digest, want["digest"].get<std::string>()) << job.id << ": " << controls << " controls, stored " << want["controls"];
#endif
}

INSTANTIATE_TEST_SUITE_P(EveryProblem, PlanDigest, ::testing::ValuesIn(stored_ids()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n;
                           for (char c : info.param) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

// Regenerates plan_digests.json (only with BOWC_WRITE_PLAN_DIGESTS set): each (problem,
// model) of both problem files, BOWConnect and BOW, seed 1, twice: with the default
// parameters, and as the paper's planner (no guidance, the split fixed, every worker
// connecting its own nodes, all starting at once; "|paper-planner" in the id), whose digests are those of the planner before guidance existed.
TEST(PlanDigestWrite, RegeneratesTheStoredDigests) {
  if (!std::getenv("BOWC_WRITE_PLAN_DIGESTS")) GTEST_SKIP() << "set BOWC_WRITE_PLAN_DIGESTS=1 to regenerate";
  nlohmann::json all = nlohmann::json::object();
  for (const bool paper : {false, true}) {
    BenchSweep sweep;
    sweep.problem_files = {fs::path(BOWC_SOURCE_DIR) / "maps" / "problems.json", paper_problems()};
    sweep.planners = {"bowconnect", "bow"};
    sweep.trials = 1;
    sweep.params = {{"deterministic", true}};
    if (paper) sweep.params.update({{"guidance", false}, {"adaptive_split", false}, {"backward_connects", false}, {"stagger_windows", 0}});
    for (const BenchJob& job : enumerate_jobs(sweep).jobs) {
      std::size_t controls = 0;
      const std::string digest = plan_digest(job, 60.0, controls);
      nlohmann::json j = to_json(job);
      j["problem_file"] = fs::relative(job.problem_file, fs::path(BOWC_SOURCE_DIR)).string();
      const std::string id = job.id + (paper ? "|paper-planner" : "");
      all[id] = {{"job", j}, {"digest", digest}, {"controls", controls}};
      std::cerr << id << " " << digest << "\n";
    }
  }
  std::ofstream(digest_file()) << all.dump(1) << "\n";
}

}  // namespace
}  // namespace bowc
