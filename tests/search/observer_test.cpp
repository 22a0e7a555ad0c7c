// The observation hooks the server will stream: edges per worker and direction, BOW windows
// with candidates, rollouts and GP grids, connection attempts, and the solution.
#include <mutex>

#include <gtest/gtest.h>

#include "support/plan_support.hpp"
#include "search/planner_params.hpp"
#include "support/problem_builder.hpp"

namespace bowc {
namespace {

struct Recorder : PlanObserver {
  std::mutex mu;
  int edges = 0, forward_edges = 0, backward_edges = 0, windows = 0, grids = 0, connections = 0, solutions = 0;
  int candidates = 0, chosen_feasible = 0, bad_grids = 0, aimed_alone = 0, aimed_misplaced = 0;
  bool wants_windows() const override { return true; }
  bool wants_window_grid() const override { return true; }
  int window_grid_size() const override { return 8; }
  void on_edges(const EdgeEvent& e) override {
    std::lock_guard l(mu);
    ++edges;
    (e.direction == Direction::Forward ? forward_edges : backward_edges) += 1;
  }
  void on_window(const WindowEvent& w) override {
    std::lock_guard l(mu);
    ++windows;
    candidates += static_cast<int>(w.candidates.size());
    for (std::size_t i = 0; i < w.candidates.size(); ++i) aimed_misplaced += w.candidates[i].aimed && i > 0;
    aimed_alone += w.candidates.size() == 1 && w.candidates[0].aimed;
    if (w.chosen >= 0 && w.candidates[static_cast<std::size_t>(w.chosen)].feasible) ++chosen_feasible;
    if (w.grid.size == 8) {
      ++grids;
      for (float p : w.grid.p_feasible)
        if (!(p >= 0.0f && p <= 1.0f)) ++bad_grids;
      if (w.grid.acquisition.size() != 64 || w.grid.reward_sigma.size() != 64) ++bad_grids;
    }
  }
  void on_connection(const ConnectionEvent&) override {
    std::lock_guard l(mu);
    ++connections;
  }
  void on_solution(const std::vector<Vec3>& pts) override {
    std::lock_guard l(mu);
    if (!pts.empty()) ++solutions;
  }
};

TEST(PlanObserver, ReceivesEveryKindOfEvent) {
  const Problem p = test::make_problem({{"goal", {12, 6}}, {"time_limit_s", 20.0}});
  Recorder rec;
  const PlanResult res = test::plan_with(p, "bowconnect", 4, 20, {{"workers", 2}, {"deterministic", true}, {"stagger_windows", 0}}, {.observer = &rec});
  ASSERT_TRUE(res.solved) << res.message;
  EXPECT_GT(rec.forward_edges, 0);
  EXPECT_GT(rec.backward_edges, 0);
  EXPECT_GT(rec.windows, 0);
  EXPECT_EQ(rec.grids, rec.windows);
  EXPECT_EQ(rec.bad_grids, 0);
  // Initial plus acquisition samples, every window, but one where an aimed candidate was
  // committed at once (aim_first).
  const BowParams defaults;
  long aimed = 0;
  for (const auto& w : res.stats.at("workers")) aimed += w.at("aimed_commits").get<long>();
  EXPECT_GT(aimed, 0);
  EXPECT_EQ(rec.aimed_alone, aimed);  // each committed at once, the window's only candidate
  EXPECT_EQ(rec.aimed_misplaced, 0);  // an aimed candidate is always the first
  EXPECT_EQ(rec.candidates, (rec.windows - aimed) * (defaults.initial_samples + defaults.bo_samples) + aimed);
  EXPECT_GT(rec.chosen_feasible, 0);
  EXPECT_EQ(rec.solutions, 1);
  EXPECT_EQ(rec.edges, rec.forward_edges + rec.backward_edges);
}

}  // namespace
}  // namespace bowc
