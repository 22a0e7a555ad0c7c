// The lattice a stalled car tree grows by (search/lattice_frontier.hpp): its pieces are the
// model's own collision-free motion, it finds the full-lock turn out of a pocket, it is
// deterministic, in a closed room it runs out instead of growing forever, and on a field it
// reaches a goal through a pocket and a kink that breadth first never leaves.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "io/dynobench_problem.hpp"
#include "search/bow_window.hpp"
#include "search/lattice_frontier.hpp"
#include "search/motion_tree.hpp"
#include "support/problem_builder.hpp"
#include "support/test_paths.hpp"
#include "world/cost_to_go.hpp"

namespace bowc {
namespace {

struct Grown {
  MotionTree tree{Direction::Forward, 0.4, 2};
  long expansions = 0;
  bool exhausted = false;
  bool found = false;
};

// Expands until `done` holds for a node, the lattice is exhausted, or `limit` expansions.
template <class Done>
void grow(const Problem& p, int limit, Done&& done, Grown& g, const CostToGo* field = nullptr) {
  const BowParams params;
  const double radius = p.robot_radius + params.safety_margin;
  const BowWindow window(p, params, Direction::Forward, radius);
  LatticeFrontier lattice(p, Direction::Forward, radius, window.commit_steps(), window.required_steps(), field);
  const State start = p.start_state();
  g.tree.add_root(start, p.model->position(start));
  RolloutCounters counters;
  bool found = false;
  while (!found && g.expansions < limit) {
    const bool more = lattice.expand(g.tree, counters, [&](int parent, const Rollout& r, int count) {
      const int first = g.tree.size();
      for (int k = 1; k <= count; ++k)
        parent = g.tree.add(parent, r.states[static_cast<std::size_t>(k)], r.controls[static_cast<std::size_t>(k - 1)],
                            p.model->position(r.states[static_cast<std::size_t>(k)]));
      for (int i = first; i < g.tree.size() && !found; ++i) found = done(g.tree.node(i).state);
      return found ? -1 : first;
    });
    if (!more) {
      g.exhausted = true;
      break;
    }
    ++g.expansions;
  }
  g.found = found;
  EXPECT_EQ(lattice.expansions(), g.expansions);
}

TEST(LatticeFrontier, LeavesAPocketOnlyAFullLockTurnLeaves) {
  const Problem p = test::make_problem(test::car_dead_end());
  const MotionModel& m = *p.model;
  Grown g;
  grow(p, 5000, [](const State& s) { return s[1] < -2.5; }, g);
  ASSERT_FALSE(g.exhausted);
  ASSERT_LT(g.expansions, 5000) << "no way out of the pocket found";
  // The way out turned the car round: it leaves facing south.
  int out = g.tree.size() - 1;
  while (out >= 0 && g.tree.node(out).state[1] >= -2.5) --out;
  ASSERT_GE(out, 0);
  EXPECT_LT(std::sin(g.tree.node(out).state[2]), -0.5);
  double min_steer = 1.0;
  for (int i = out; i > 0; i = g.tree.node(i).parent) {
    const TreeNode& n = g.tree.node(i);
    const TreeNode& parent = g.tree.node(n.parent);
    // Every piece is the model's own step from its parent, and sweeps no wall.
    ASSERT_EQ((m.step(parent.state, n.control) - n.state).cwiseAbs().maxCoeff(), 0.0) << i;
    ASSERT_TRUE(p.world->motion_free(m.position(parent.state), m.position(n.state), p.robot_radius)) << i;
    min_steer = std::min(min_steer, m.limit("delta_max") - n.state[4]);
  }
  EXPECT_LT(min_steer, 0.01) << "the way out runs at full left lock";
}

TEST(LatticeFrontier, IsDeterministic) {
  const Problem p = test::make_problem(test::car_dead_end());
  Grown a, b;
  grow(p, 300, [](const State&) { return false; }, a);
  grow(p, 300, [](const State&) { return false; }, b);
  ASSERT_EQ(a.tree.size(), b.tree.size());
  ASSERT_GT(a.tree.size(), 1000);
  for (int i = 0; i < a.tree.size(); ++i) {
    ASSERT_EQ(a.tree.node(i).parent, b.tree.node(i).parent) << i;
    ASSERT_EQ((a.tree.node(i).state - b.tree.node(i).state).cwiseAbs().maxCoeff(), 0.0) << i;
  }
}

TEST(LatticeFrontier, RunsOutInAClosedRoom) {
  // The bins are finite in a closed room, so the search ends; its states never leave it.
  const Problem p = test::make_problem(test::car_dead_end(true));
  Grown g;
  grow(p, 200000, [](const State&) { return false; }, g);
  EXPECT_TRUE(g.exhausted);
  EXPECT_GT(g.expansions, 100);
  for (int i = 0; i < g.tree.size(); ++i) {
    const State& s = g.tree.node(i).state;
    EXPECT_TRUE(s[0] > 0.4 && s[0] < 2.3 && s[1] > -1.6 && s[1] < 1.6) << i;
  }
}

// unicycle1_v1's kink starts in a pocket 1.5 m wide, facing away from its way out: it must
// turn round at full lock, then thread the kink. Breadth first, the lattice's coarse bins
// are taken by the first states to reach them, which face the wrong way, and it runs out
// in the pocket; best-first on the field, it reaches the goal. Every piece is the model's
// own motion.
TEST(LatticeFrontier, OnAFieldReachesAGoalBreadthFirstNeverDoes) {
  const auto root = test::dynobench_dir();
  if (!root) GTEST_SKIP() << "../shared/dynobench is absent";
  const Problem p = read_dynobench_problem(*root / "envs" / "unicycle1_v1" / "kink_0.yaml").problem;
  const BowParams params;
  const CostToGo field(*p.world, p.goal, p.goal_radius, p.robot_radius + params.safety_margin);
  auto near_goal = [&](const State& s) { return std::hypot(s[0] - p.goal[0], s[1] - p.goal[1]) < 0.5; };
  Grown breadth, best;
  grow(p, 50000, near_goal, breadth);
  grow(p, 50000, near_goal, best, &field);
  EXPECT_TRUE(best.found) << "best-first never reached the goal";
  EXPECT_TRUE(breadth.exhausted);
  EXPECT_FALSE(breadth.found);
  const MotionModel& m = *p.model;
  for (int i = 1; i < best.tree.size(); ++i) {
    const TreeNode& n = best.tree.node(i);
    ASSERT_EQ((m.step(best.tree.node(n.parent).state, n.control) - n.state).cwiseAbs().maxCoeff(), 0.0) << i;
  }
}

}  // namespace
}  // namespace bowc
