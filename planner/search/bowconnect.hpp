#pragma once
// BOWConnect (and BOW, its one-tree special case).
//
// Workers each own a MotionTree grown RRT-style with BOW windows as the steering function:
// half grow forward from the exact start, half backward (reverse time) from rest states
// sampled in the goal region with random headings. After each window a worker looks up its
// new states in the opposite trees' spatial hashes; a pair that passes a kinematic gate is
// bridged by the model's steering function or the BVP solver (bridge_solver.hpp), and the
// merged controls are replayed from the start and checked before they are accepted
// (solution.hpp). A forward tree entering the goal region is the unidirectional fallback; a
// backward tree reaching the start is just a bridge to the forward root.
//
// Threads: one per worker, or, with deterministic: true, all workers interleaved one window
// at a time on the calling thread, so that a seed fixes the result bit for bit.
#include "plan/planner.hpp"
#include "search/planner_params.hpp"

namespace bowc {

class BowConnectPlanner final : public Planner {
 public:
  // one_tree: the plain BOW planner (a single forward tree, whatever `workers` says).
  BowConnectPlanner(bool one_tree, const BowParams& params) : one_tree_(one_tree), params_(params) {}
  PlanResult solve(const PlanRequest& request) override;

 private:
  bool one_tree_;
  BowParams params_;
};

// BOWConnect and BOW as the catalog lists them.
std::vector<PlannerInfo> bow_planner_infos();

}  // namespace bowc
