#pragma once
// BOW, the local planner: constrained Bayesian optimisation over the control cube [0,1]^m
// for one window.
//
//   1. initial_samples random controls, drawn by the model (MotionModel::sample_unit), are
//      rolled out (rollout.hpp); in a guided window (aim_first) the first is instead the
//      model's control aimed at the target (MotionModel::aim_unit), and when that one is free
//      and gains aim_accept of the window's reach it is committed at once, skipping 2-3;
//   2. a reward GP learns progress toward the local target at the rollout's closest point
//      (normalised by the window's reach), and a constraint GP learns the window's minimum
//      clearance margin (a signed distance, capped), which says far more than a 0/1 label;
//   3. bo_samples more controls are chosen by maximising constrained EI (acquisition.hpp)
//      over acquisition_candidates random points plus acquisition_refine local perturbations
//      of the best (cheap: GP queries, not rollouts);
//   4. the best collision-free rollout commits up to its state closest to the target, at
//      least 0.5 s and at most commit() (or, when it arrives at the target, everything up
//      to that state).
// A candidate is feasible only if it is collision-free for commit() + lookahead_s (capped
// at the window), so what is committed always has a free continuation; requiring the whole
// 3 s of a constant control to be free (the reference implementation) starves narrow
// passages, where few constant controls survive that long.
#include <optional>
#include <vector>

#include "gp/acquisition.hpp"
#include "gp/gaussian_process.hpp"
#include "plan/observer.hpp"
#include "search/planner_params.hpp"
#include "search/rollout.hpp"
#include "util/rng.hpp"

namespace bowc {

struct WindowStats {
  long windows = 0;
  long gp_evaluations = 0;  // GP predictions (acquisition maximisation and grids)
  long aimed_commits = 0;   // windows that committed their aimed first candidate (aim_first)
  RolloutCounters rollout;
};

struct WindowResult {
  bool ok = false;
  int chosen = -1;  // candidate index
  int commit = 0;   // states to commit: rollout(chosen).states[1..commit]
};

class BowWindow {
 public:
  BowWindow(const Problem& problem, const BowParams& params, Direction direction, double radius);

  // arrival_radius: when the chosen rollout's closest state is this near the target (the
  // goal region, for a forward tree steering at the goal), everything up to it is committed,
  // not just commit(): stopping a second short of the goal would only make the next window
  // find it again.
  // field: judge progress by a cost-to-go field instead of the distance to `target` (which
  // then only labels the window for observers).
  WindowResult run(const State& from, const Vec3& target, Rng& rng, WindowStats& stats,
                   PlanObserver* observer = nullptr, int worker = 0, double arrival_radius = 0.0,
                   const CostToGo* field = nullptr);
  const Rollout& rollout(int i) const { return rollouts_[static_cast<std::size_t>(i)]; }
  int commit_steps() const { return commit_steps_; }
  int required_steps() const { return required_steps_; }

 private:
  Control maximise_acquisition(Rng& rng, const ConstrainedEi& acq, WindowStats& stats) const;
  void fill_grid(WindowEvent& ev, const ConstrainedEi& acq, const Control& at, int size, WindowStats& stats) const;

  const Problem& problem_;
  BowParams params_;
  Direction direction_;
  double radius_;
  int window_steps_, commit_steps_, required_steps_;
  int m_;
  double reach_speed_;  // the model's top speed: rewards are progress over speed x window
  // The clearance beyond the robot's radius a window's start needs before it aims (aim_room).
  double aim_room_;
  GaussianProcess reward_gp_, constraint_gp_;
  std::vector<Rollout> rollouts_;  // one per candidate, allocated once
  std::vector<Control> zs_;
};

}  // namespace bowc
